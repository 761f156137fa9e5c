"""The README stays true: its Python example runs and prints what its comment says, and
every make target it names exists."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text()


def test_readme_python_example_runs_and_matches_its_comment():
    block = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    out = subprocess.run(
        [sys.executable, "-c", block], capture_output=True, text=True, cwd=ROOT, check=True
    ).stdout.split()
    rf, slip, speed = (float(x) for x in out[:3])
    assert round(rf, 2) == 34.18 and round(slip, 3) == 0.074 and round(speed, 3) == 1.977


def test_make_targets_named_in_readme_exist():
    makefile = (ROOT / "Makefile").read_text()
    for target in set(re.findall(r"`make (\w+)`", README)) | {"lab", "test"}:
        assert re.search(rf"^{target}:", makefile, re.M), target


def test_readme_figure_exists():
    assert (ROOT / "docs" / "readme.png").stat().st_size > 10_000
