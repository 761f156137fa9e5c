"""Install MathJax 3 for the offline book from the npm registry (the build's only download).

The book must render equations without network access, so MathJax is served from the book's
own ``_static/mathjax/`` folder instead of a CDN.  This script runs ``npm install mathjax@3``
into a cache directory (``book/_build/mathjax`` by default; not committed, about 30 MB) and does
nothing when the cache already holds the right major version.  ``book/conf.py`` then copies
the package's ``es5/`` folder (the browser build: ``tex-chtml.js``, the TeX extensions loaded
on demand and the CHTML web fonts) into the built book.

Usage::

    python book/fetch_mathjax.py [CACHE_DIR]

It prints the path of the ``es5`` folder.  A PyPI wheel would do as well; npm is used because
the ``mathjax`` package there is the upstream release.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

#: npm package spec; 3.x honours ``\tag{14.17}`` and serves its fonts relative to the script.
MATHJAX_SPEC = "mathjax@3"
DEFAULT_CACHE = Path(__file__).resolve().parent / "_build" / "mathjax"


def es5_dir(cache: Path = DEFAULT_CACHE) -> Path:
    """Return the ``es5`` folder of the cached MathJax package (it may not exist yet)."""
    return Path(cache) / "node_modules" / "mathjax" / "es5"


def installed_version(cache: Path = DEFAULT_CACHE) -> str | None:
    """Return the cached MathJax version, or None when it is missing or not 3.x."""
    package_json = Path(cache) / "node_modules" / "mathjax" / "package.json"
    if not package_json.is_file() or not (es5_dir(cache) / "tex-chtml.js").is_file():
        return None
    version = json.loads(package_json.read_text()).get("version", "")
    return version if version.startswith("3.") else None


def fetch(cache: Path = DEFAULT_CACHE) -> Path:
    """Install MathJax 3 into *cache* with npm unless it is already there; return es5 dir."""
    cache = Path(cache)
    if installed_version(cache) is None:
        npm = shutil.which("npm")
        if npm is None:
            raise SystemExit(
                "npm not found: install Node.js/npm (Debian: apt-get install -y npm) so that "
                "MathJax can be installed for the offline book"
            )
        cache.mkdir(parents=True, exist_ok=True)
        subprocess.run(
            [
                npm,
                "install",
                "--no-audit",
                "--no-fund",
                "--no-save",
                "--prefix",
                str(cache),
                MATHJAX_SPEC,
            ],
            check=True,
        )
        if installed_version(cache) is None:
            raise SystemExit(f"npm install {MATHJAX_SPEC} did not produce {es5_dir(cache)}")
    return es5_dir(cache)


if __name__ == "__main__":
    print(fetch(Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_CACHE))
