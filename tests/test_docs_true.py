"""Documentation that stays true (docs/DECISIONS.md#status-table and its neighbours).

* the status table in ``tractorlib/results.py``'s docstring lists every word of
  ``results.STATUS``, each with the exception class a scalar result raises;
* no comment or docstring points to an issue tracker (it is not in the repository): they
  cite ``docs/DECISIONS.md#<name>``, and every cited name is a heading there;
* no docstring or comment of the library quotes a timing of "this machine" or "here"
  (timings belong to ``benchmarks/``).
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from tractorlib import results

ROOT = Path(__file__).resolve().parent.parent
DECISIONS = ROOT / "docs" / "DECISIONS.md"

#: A reference into a tracker: the word issue (or issues) followed by a number, with or
#: without '#' (this pattern's own text does not match itself).
TRACKER = re.compile(r"\bissues?\s*#?\s*[0-9]", re.IGNORECASE)
CITATION = re.compile(r"DECISIONS\.md#([a-z0-9-]+)")
#: A timing of the machine the text was written on: "1.5 s here", "on this machine".
MACHINE_TIMING = re.compile(
    r"[0-9]\s*(?:ms|s|µs|us)\b[^.\n]{0,25}\bhere\b|\b(?:on|of) this machine\b", re.IGNORECASE
)
TEXT = {".py", ".md", ".toml", ".txt", ".ipynb", ".js", ".css", ".cfg", ".bib", ""}


def _tracked_files() -> list[Path]:
    """The repository's text files (git's list when available, else a walk of the tree)."""
    try:
        out = subprocess.run(
            ["git", "ls-files", "-co", "--exclude-standard"],
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.split("\n")
        files = [ROOT / f for f in out if f]
    except (OSError, subprocess.CalledProcessError):
        skip = {".git", ".venv", ".venv-oldest", "_build", "node_modules", "__pycache__"}
        files = [p for p in ROOT.rglob("*") if not skip & set(p.relative_to(ROOT).parts)]
    return [p for p in files if p.is_file() and p.suffix in TEXT]


def _status_rows() -> dict[str, str]:
    """status word -> the error column, from the docstring's reST table."""
    rows = {}
    for line in results.__doc__.splitlines():
        m = re.match(r'^``"([a-z_]+)"``\s+.*?\s{2,}(\S+)\s*$', line)
        if m:
            rows[m.group(1)] = m.group(2)
    return rows


def test_the_status_table_lists_every_status_word_with_its_error():
    rows = _status_rows()
    assert set(rows) == set(results.STATUS), (
        f"missing: {sorted(set(results.STATUS) - set(rows))}, "
        f"unknown: {sorted(set(rows) - set(results.STATUS))}"
    )
    for word, (_message, error) in results.STATUS.items():
        assert rows[word] == (error.__name__ if error is not None else "--"), word


def test_the_status_table_parser_sees_a_missing_row():
    """The check above can fail: drop a row from the table and it notices."""
    doc = results.__doc__
    try:
        results.__doc__ = "\n".join(
            line for line in doc.splitlines() if not line.startswith('``"windup"``')
        )
        assert "windup" not in _status_rows()
    finally:
        results.__doc__ = doc


def test_no_reference_to_an_issue_tracker_remains():
    found = []
    for path in _tracked_files():
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            if TRACKER.search(line):
                found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()[:100]}")
    assert found == [], "cite docs/DECISIONS.md#<name> instead:\n" + "\n".join(found)


def test_every_cited_decision_exists():
    names = set(re.findall(r"^## ([a-z0-9-]+)\s*$", DECISIONS.read_text(), re.MULTILINE))
    assert len(names) >= 10
    cited = {}
    for path in _tracked_files():
        for name in CITATION.findall(path.read_text(errors="replace")):
            cited.setdefault(name, str(path.relative_to(ROOT)))
    assert cited, "nothing cites docs/DECISIONS.md"
    missing = {name: where for name, where in cited.items() if name not in names}
    assert missing == {}, missing


@pytest.mark.parametrize(
    "text, machine",
    [
        ("100 000 evaluations take about 1.5 s here", True),
        ("about 0.1 ms per glyph here: the labels", True),
        ("the frame came later on this machine", True),
        ("a deadline of 60 s guards against a hang", False),
        ("the 14.20 solution here", False),
    ],
)
def test_the_machine_timing_pattern(text, machine):
    assert bool(MACHINE_TIMING.search(text)) is machine


def test_no_machine_timings_in_the_library():
    found = []
    for path in sorted((ROOT / "tractorlib").rglob("*.py")):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if MACHINE_TIMING.search(line):
                found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()[:100]}")
    assert found == [], "timings belong to benchmarks/:\n" + "\n".join(found)
