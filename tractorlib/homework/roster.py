"""Class rosters as people export them, and matching returned notebooks to students.

**Reading a roster** (:func:`read_roster`). The file is CSV text in UTF-8, with or without
a byte-order mark (Excel's "CSV UTF-8"), with ``\\n`` or ``\\r\\n`` line ends, and ``,``
or ``;`` between the fields (Excel in many locales writes ``;``; the delimiter of the
header line decides). The student id is the first column whose header is, in any case and
ignoring spaces, ``-`` and ``_``: ``student``, ``student id``, ``id``, ``email``,
``email address`` or ``username``. Other columns are kept: the LMS files of
:mod:`~tractorlib.homework.gradebook` read ``ID``, ``SIS User ID``, ``SIS Login ID``,
``Section`` (Canvas) and ``ID number``, ``Email address`` (Moodle) from them. A Canvas
export's "Points Possible" row is skipped. Names may hold any letters (``Zoë Ng``).

**Matching rule** (:func:`match_key`). A returned notebook belongs to a student when the
file name, less ``.ipynb`` and a copy suffix that downloads and file managers add
(``" (1)"``, ``"(2)"``, ``" - Copy"``, ``" copy"``), has the same key as the student id:

1. Unicode NFKD, accents dropped (``ë`` -> ``e``), case folded (``ß`` -> ``ss``), and the
   letters without a separable accent written plainly (``ł`` -> ``l``, ``ø`` -> ``o``,
   ``æ`` -> ``ae``);
2. every run of characters other than letters and digits becomes one ``_``; ``_`` at
   either end is dropped.

So ``Zoë Ng.ipynb``, ``zoe_ng (1).ipynb`` and ``ZOË-NG.ipynb`` all belong to "Zoë Ng".
Two roster ids with the same key are refused (naming both), since no file could tell
them apart. When several files belong to one student the most recently modified one is
graded and the others are listed.

>>> match_key("Zoë Ng"), match_key("alice (1)"), file_stem("Ann O'Neil/2")
('zoe_ng', 'alice', 'Ann_O_Neil_2')
"""

from __future__ import annotations

import csv
import os
import re
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from ..errors import DataFileError, InputError
from .checking import check_student

__all__ = [
    "Student",
    "read_roster",
    "match_key",
    "file_stem",
    "match_submissions",
    "ID_COLUMNS",
]

#: headers accepted for the student id column, in order of preference (normalised:
#: lower case, without spaces, ``-`` and ``_``)
ID_COLUMNS = ("student", "studentid", "id", "email", "emailaddress", "username")

_COPY = re.compile(r"(?:\s*\(\d+\)|\s+-\s+copy(?:\s*\(\d+\))?|\s+copy(?:\s+\d+)?)$", re.I)


#: letters that carry no separable accent (NFKD leaves them whole), written plainly
_PLAIN = str.maketrans({"ł": "l", "ø": "o", "đ": "d", "ħ": "h", "ı": "i", "æ": "ae",
                        "œ": "oe", "þ": "th", "ð": "d"})  # fmt: skip


def _header(text):
    return re.sub(r"[\s_-]+", "", text.strip().lower())


@dataclass(frozen=True)
class Student:
    """One roster row.

    Attributes
    ----------
    id : str -- the student id as written in the roster (stripped)
    line : int -- its line in the roster file
    fields : mapping -- every column of the row, by normalised header (read-only)
    """

    id: str
    line: int
    fields: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))

    def get(self, *headers):
        """The first non-empty value among the columns ``headers`` (any spelling), or ''."""
        for h in headers:
            value = self.fields.get(_header(h), "")
            if value:
                return value
        return ""


def match_key(name):
    """The key a file name and a student id are matched by (see the module notes).

    >>> match_key("ZOË-NG"), match_key("Alice - Copy"), match_key("bob(2)")
    ('zoe_ng', 'alice', 'bob')
    """
    if not isinstance(name, str):
        raise InputError("name", repr(name)[:60], "text (a student id or a file name)")
    text = _COPY.sub("", name.strip())
    text = "".join(
        c for c in unicodedata.normalize("NFKD", text) if not unicodedata.combining(c)
    ).casefold()
    text = text.translate(_PLAIN)
    return re.sub(r"[\W_]+", "_", text).strip("_")


def file_stem(student):
    """The notebook file name (without ``.ipynb``) ``assign`` writes for a student id:
    letters of any alphabet, digits, ``.`` and ``-`` kept, other runs become ``_``.

    >>> file_stem("Zoë Ng")
    'Zoë_Ng'
    """
    text = unicodedata.normalize("NFC", check_student(student))
    return re.sub(r"[^\w.-]+", "_", text).strip("_.") or "student"


def _sniff_delimiter(first_line):
    return ";" if first_line.count(";") > first_line.count(",") else ","


def read_roster(roster):
    """The students of a roster file (see the module notes), in file order.

    Parameters
    ----------
    roster : path -- a CSV file

    Returns
    -------
    tuple of Student

    Raises
    ------
    DataFileError
        The file is missing, not UTF-8, has no id column, lists no student, or lists two
        ids that match the same files (both named, with their lines).

    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "r.csv"
    >>> _ = p.write_bytes("\\ufeffStudent;Email\\r\\nZoë Ng;z@x\\r\\n".encode())
    >>> [(s.id, s.get("email")) for s in read_roster(p)]
    [('Zoë Ng', 'z@x')]
    """
    if not isinstance(roster, (str, os.PathLike)) or not str(roster).strip():
        raise InputError("roster", repr(roster)[:60], "a path (text or a pathlib.Path)")
    path = Path(roster)
    if not path.is_file():
        raise DataFileError.not_found(path, "roster")
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError:
        raise DataFileError(
            path, "(file)", "UTF-8 text", message=f"{path}: roster is not UTF-8 text"
        ) from None
    except OSError as err:
        raise DataFileError(
            path, "(file)", "a readable file", message=f"{path}: cannot read the roster: {err}"
        ) from None
    lines = text.splitlines()
    first = next((ln for ln in lines if ln.strip()), "")
    try:
        rows = list(csv.reader(lines, delimiter=_sniff_delimiter(first)))
    except csv.Error as err:
        raise DataFileError(
            path, "(file)", "a CSV file", message=f"{path}: roster is not valid CSV ({err})"
        ) from None
    numbered = [(k, r) for k, r in enumerate(rows, start=1) if any(c.strip() for c in r)]
    if not numbered:
        raise DataFileError(
            path, "(header)", "a header line", message=f"{path}: the roster is empty"
        )
    (_, header), body = numbered[0], numbered[1:]
    names = [_header(h) for h in header]
    col = next((names.index(c) for c in ID_COLUMNS if c in names), None)
    if col is None:
        raise DataFileError(
            path,
            "(header)",
            "a student id column",
            message=f"{path}: the roster needs the column 'student' (or 'Student', "
            f"'student_id', 'id', 'email', 'username'); its header is {header!r}",
        )
    students = []
    for line, row in body:
        sid = row[col].strip() if col < len(row) else ""
        if not sid or sid.lower() == "points possible":
            continue
        try:
            check_student(sid)
        except InputError as err:
            raise DataFileError(
                path, f"line {line}", "student ids", message=f"{path}: line {line}: {err}"
            ) from None
        fields = {n: (row[i].strip() if i < len(row) else "") for i, n in enumerate(names) if n}
        students.append(Student(sid, line, MappingProxyType(fields)))
    if not students:
        raise DataFileError(
            path,
            "student",
            "at least one student id",
            message=f"{path}: the roster lists no student",
        )
    seen, clashes = {}, []
    for s in students:
        other = seen.setdefault(match_key(s.id), s)
        if other is not s:
            clashes.append(f"{other.id!r} (line {other.line}) and {s.id!r} (line {s.line})")
    if clashes:
        raise DataFileError(
            path,
            "student",
            "unique ids",
            message=f"{path}: student ids must be unique (after ignoring case, accents and "
            f"punctuation, as returned files are matched): {'; '.join(clashes)}",
        )
    return tuple(students)


def match_submissions(students, folder):
    """Which ``*.ipynb`` files of ``folder`` belong to which student (module notes).

    Parameters
    ----------
    students : list of str -- student ids
    folder : path -- a directory

    Returns
    -------
    (dict, list) -- student id -> list of paths, most recently modified first; and the
    paths that belong to no student (sorted by name)
    """
    ok = isinstance(students, (list, tuple)) and all(isinstance(s, str) for s in students)
    if not ok:
        raise InputError("students", repr(students)[:60], "a list of student ids (text)")
    if not isinstance(folder, (str, os.PathLike)) or not str(folder).strip():
        raise InputError("folder", repr(folder)[:60], "a path (text or a pathlib.Path)")
    folder = Path(folder)
    if not folder.is_dir():
        raise DataFileError.not_found(folder, "folder of returned notebooks")
    by_key = {match_key(s): s for s in students}
    found = {s: [] for s in by_key.values()}
    unmatched = []
    for path in sorted(folder.iterdir()):
        if not path.is_file() or path.suffix.lower() != ".ipynb" or path.name.startswith("."):
            continue
        owner = by_key.get(match_key(path.name[: -len(path.suffix)]))
        (found[owner] if owner is not None else unmatched).append(path)
    for paths in found.values():
        paths.sort(key=lambda p: (-p.stat().st_mtime_ns, p.name))
    return found, unmatched
