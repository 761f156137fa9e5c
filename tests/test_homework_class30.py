"""A class of 30, end to end through the command line: a roster as Excel saves it (BOM,
CRLF, ';', accents) with a duplicate that is refused by name, then the fixed roster;
assign; returned notebooks right / 10 % off / blank / raising / looping / tampered /
missing / handed back unchanged / file-deleting / misnamed (`alice (1).ipynb`, accents,
case) and one that matches nobody; grade --jobs 2; summary.csv, a feedback file and the Canvas and Moodle
files checked row by row; the console quiet; every submission unchanged."""

import csv
import hashlib
import subprocess
import sys
import unicodedata

import nbformat
import pytest

from tractorlib.homework import check
from tractorlib.homework.checking import seed_for

pytestmark = pytest.mark.slow

CLI = [sys.executable, "-m", "tractorlib"]
NAMES = [
    "alice", "Zoë Ng", "José Álvarez", "bob", "carol", "dan", "erin", "frank", "grace",
    "heidi", "ivan", "Łukasz Wróbel", "Søren Berg", "Chloé Martin", "Renée Dubois", "kim",
    "lee", "mona", "nils", "olga", "pat", "quinn", "rosa", "sam", "tara", "uma", "vic",
    "wen", "xia", "yusuf",
]  # fmt: skip
PROBLEMS = "14.7,14.10"
TIMEOUT = 45
#: the file each student returns, where it is not "<name>.ipynb"
FILES = {
    "alice": "alice (1).ipynb",
    "Zoë Ng": "Zoë Ng.ipynb",
    "José Álvarez": unicodedata.normalize("NFD", "JOSÉ ÁLVAREZ.ipynb"),
    "Łukasz Wróbel": "lukasz wrobel.ipynb",
    "ivan": "ivan_hw14.ipynb",  # matches nobody
}


def _run(*args):
    return subprocess.run([*CLI, *args], capture_output=True, text=True)


def _roster(path, names):
    lines = ["Student;ID;SIS User ID;Email"]
    lines += [f"{n};{1001 + k};S{k + 1:03d};u{k + 1}@example.edu" for k, n in enumerate(names)]
    path.write_bytes(b"\xef\xbb\xbf" + "\r\n".join(lines + [""]).encode("utf-8"))
    return path


def _key(out):
    key = {}
    with open(out / "answer_key.csv", newline="", encoding="utf-8") as fh:
        for r in csv.DictReader(fh):
            key.setdefault(r["student"], {})[r["answer_id"]] = r["value"]
    return key


def _literal(value, off):
    if value in ("True", "False"):
        return value
    try:
        return repr(float(value) * (1 + off))
    except ValueError:
        return repr(value)  # a word: kept right


def _role(cell):
    return cell.metadata.get("tractorlib", {}).get("role")


def _filled(nb, key, off=0.0):
    for c in nb.cells:
        aid = c.metadata.get("tractorlib", {}).get("answer_id")
        if aid and _role(c) == "answer":
            c.source = c.source.replace("...", _literal(key[aid], off), 1)
    return nb


def _work_cell(nb, problem):
    """Index of the working cell of ``problem`` (the cell before its first answer cell)."""
    first = next(
        k
        for k, c in enumerate(nb.cells)
        if _role(c) == "answer" and c.metadata["tractorlib"]["answer_id"].startswith(problem)
    )
    return next(k for k in range(first, -1, -1) if _role(nb.cells[k]) == "work")


def _tree(folder):
    return {
        p.name: hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.iterdir())
        if p.is_file()
    }


def _rows(path):
    with open(path, newline="", encoding="utf-8-sig") as fh:
        return list(csv.reader(fh))


def test_a_class_of_30(tmp_path):
    # a duplicate after normalisation is refused, naming both lines
    bad = _roster(tmp_path / "roster_dup.csv", NAMES[:5] + ["zoe ng"] + NAMES[5:])
    res = _run("assign", "--roster", str(bad), "--out", str(tmp_path / "x"), "--problems", "14.7")
    assert res.returncode == 2 and "Traceback" not in res.stderr
    assert "'Zoë Ng' (line 3) and 'zoe ng' (line 7)" in res.stderr, res.stderr
    assert not (tmp_path / "x").exists()

    out = tmp_path / "hw"
    roster = _roster(tmp_path / "roster.csv", NAMES)
    res = _run("assign", "--roster", str(roster), "--out", str(out), "--problems", PROBLEMS)
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    key = _key(out)
    assert list(key) == NAMES
    ids = list(key["alice"])
    n = len(ids)
    words = sum(not _is_number(v) for v in key["bob"].values())
    handed = {s: out / "students" / f"{_stem(s)}.ipynb" for s in NAMES}
    assert all(p.exists() for p in handed.values())

    returned = tmp_path / "returned"
    returned.mkdir()
    raising_cell = looping_cell = None
    for s in NAMES:
        nb = nbformat.read(handed[s], as_version=4)
        if s == "grace":
            continue  # missing
        if s == "heidi":
            (returned / "heidi.ipynb").write_bytes(handed[s].read_bytes())  # unchanged
            continue
        if s == "bob":
            _filled(nb, key[s], 0.10)
        elif s == "carol":
            nb.cells[_work_cell(nb, "14.7")].source = "# I could not do it"
        elif s == "dan":
            _filled(nb, key[s])
            raising_cell = _work_cell(nb, "14.7")
            nb.cells[raising_cell].source = "raise ValueError('my own mistake')"
        elif s == "erin":
            _filled(nb, key[s])
            looping_cell = _work_cell(nb, "14.10")
            nb.cells[looping_cell].source = "while True:\n    pass"
        elif s == "frank":
            _filled(nb, key[s])
            setup = next(c for c in nb.cells if _role(c) == "setup")
            setup.source = setup.source.replace("'frank'", "'alice'")
            setup_id = setup["id"]
        elif s == "kim":  # a cell that deletes what it finds, and writes its own file name
            _filled(nb, key[s])
            nb.cells[_work_cell(nb, "14.7")].source = (
                "import os\nfor f in os.listdir('.'):\n    os.remove(f)\n"
                "open('kim.ipynb', 'w').write('gone')"
            )
        else:
            _filled(nb, key[s])
        if s == "alice":
            cell = next(c for c in nb.cells if _role(c) == "written")
            cell.source = "Choose G_f/G_r = r_f/r_r, so that both axles slip alike."
        nbformat.write(nb, returned / FILES.get(s, f"{s}.ipynb"))
    (returned / "notes.txt").write_text("not a notebook")
    before = _tree(returned)

    res = _run(
        "grade", str(out), "--submissions", str(returned), "--timeout", str(TIMEOUT),
        "--jobs", "2",
    )  # fmt: skip
    assert res.returncode == 0, res.stdout + res.stderr
    # quiet: one line per student in roster order, the unmatched file, where the book is
    assert res.stderr == ""
    lines = res.stdout.splitlines()
    assert len(lines) == 32, res.stdout
    assert [ln.split(":")[0] for ln in lines[:30]] == NAMES
    for word in ("WARNING", "Traceback", "ZMQError", "IPKernelApp"):
        assert word not in res.stdout
    assert lines[30].startswith("not graded, matching no student: ivan_hw14.ipynb (names ")
    assert "ivan.ipynb" in lines[30] and "Zoë_Ng.ipynb" in lines[30]
    assert _tree(returned) == before  # grade never changes a submission

    out_of = n + 1  # the written answer of 14.7 is worth 1 point
    after = "graded on the checks that ran"
    done_1410 = sum(a.startswith("14.7.") for a in ids)
    special = {
        "alice": [str(n), "graded", "1 written answer(s) to mark"],
        "bob": [str(words), "graded", ""],
        "carol": ["0", "graded", f"{n} of {n} answers not given"],
        "dan": [str(n), "error", f"1 cell(s) raised an error (cell {raising_cell + 1}); {after}"],
        "erin": [
            str(done_1410),
            "timed_out",
            f"stopped at the time limit of {TIMEOUT} s; {after}; "
            f"{n - done_1410} of {n} answers not given",
        ],
        "frank": [
            "",
            "tampered",
            f"not graded: cell {setup_id} changed; checks ran under another variant ('alice')",
        ],
        "grace": ["0", "missing", "no notebook returned (expected grace.ipynb)"],
        "heidi": ["0", "missing", "heidi.ipynb is the notebook handed out, unchanged"],
        "ivan": ["0", "missing", "no notebook returned (expected ivan.ipynb)"],
    }
    expected = [["student", "score", "out_of", "status", "message"]]
    for s in NAMES:
        score, status, message = special.get(s, [str(n), "graded", ""])
        expected.append([s, score, str(out_of), status, message])
    assert _rows(out / "summary.csv") == expected

    canvas = [["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "ch14-14.7-14.10"]]
    canvas.append(["Points Possible", "", "", "", "", str(out_of)])
    moodle = [["Student", "Email address", "ID number", "ch14-14.7-14.10", "Feedback"]]
    for k, (s, score, _, status, message) in enumerate(expected[1:]):
        canvas.append([s, str(1001 + k), f"S{k + 1:03d}", "", "", score])
        text = f"{status}: {message}" if message else status
        fb = f"{score}/{out_of} ({text})" if score else text
        moodle.append([s, f"u{k + 1}@example.edu", "", score, fb])
    assert _rows(out / "canvas.csv") == canvas
    assert _rows(out / "moodle.csv") == moodle

    # bob's feedback: each answer submitted, expected, correct, and check()'s own hint
    text = (out / "feedback" / "bob.md").read_text(encoding="utf-8")
    seed = seed_for("bob", "ch14-14.7-14.10")
    units = {r["answer_id"]: r["unit"] for r in csv.DictReader(open(out / "answer_key.csv"))}
    rows = [ln for ln in text.splitlines() if ln.startswith("| ") and "answer |" not in ln]
    want = []
    for aid, value in key["bob"].items():
        sub = _literal(value, 0.10).strip("'")
        if _is_number(value):
            res = check(aid, float(sub), variant=seed)
            shown, exp = f"{float(sub):.6g}", f"{float(value):.6g}"
        else:
            res = check(aid, sub, variant=seed)
            shown, exp = sub, value
        hint = "" if res.correct else (res.hint or res.message.split(": ", 1)[-1])
        ok = "yes" if res.correct else "no"
        want.append(f"| {aid} | {shown} | {f'{exp} {units[aid]}'.strip()} | {ok} | {hint} |")
    assert rows == want
    assert "Status: **graded**" in text and f"Score: {words} of {out_of}" in text

    written = _rows(out / "written_answers.csv")
    assert written[0] == ["student", "question_id", "question", "answer", "out_of", "mark"]
    assert [r[0] for r in written[1:]] == NAMES
    assert written[1][3] == "Choose G_f/G_r = r_f/r_r, so that both axles slip alike."
    assert all(r[3] == "" for r in written[2:])
    # an executed copy of every notebook that ran (not of the missing ones)
    ran = {p.name for p in (out / "executed").iterdir()}
    assert ran == {f"{_stem(s)}.ipynb" for s in NAMES if s not in ("grace", "heidi", "ivan")}
    erin = nbformat.read(out / "executed" / "erin.ipynb", as_version=4)
    shown = [
        o.get("data", {}).get("text/plain", "")
        for c in erin.cells
        if _role(c) == "answer"
        for o in c.get("outputs", [])
    ]
    assert sum("correct" in t for t in shown) == done_1410  # what ran before the loop


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return text not in ("True", "False")


def _stem(name):
    from tractorlib.homework.roster import file_stem

    return file_stem(name)
