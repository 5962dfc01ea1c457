"""The questions an evaluation scores: question files (JSONL) and dataset directories, checked line by line.

A question file holds one JSON object a line. The minimal form is what a user writes by hand:

    {"question": "What colour is the sofa upstairs?", "pattern": "V1 upstairs > V3 sofa > A colour"}

with optional ``perception`` (remote | close: the gold class of an attribute target, which also
makes the row a perception question), ``id``, ``split``, ``family`` and ``tags``. Our own files
(data/eval/regression.jsonl, human.jsonl) are the same form with more fields, which are kept and
not checked. A row without an ``id`` is known by its question text (``ecqa eval diff`` matches
rows by id), a row without a ``split`` is in the split named after its file, and a row without a
``family`` is in the family ``all``.

Every line is checked before anything is scored: a line that is not JSON, lacks a field or gives
one the wrong type, or whose gold pattern breaks PATTERNS.md is a :class:`DataError` that names
the file, the line and the field (the CLI exits 2). One bad line and nothing is scored.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

from ecqa.io import DataError
from ecqa.pattern import PERCEPTIONS, Attribute, PatternError, parse
from ecqa.prompts import perception_pairs_from_patterns

TEST_SPLITS = ("test", "test_unseen_phrasing", "test_unseen_vocab")
PERCEPTION_TEST_SPLITS = ("test", "test_unseen")
DEFAULT_FAMILY = "all"
# Optional fields of the minimal form and their types; anything else on a row is kept unchecked.
OPTIONAL = {"id": str, "split": str, "family": str, "group": str, "perception": (str, type(None)), "tags": list}


def data_name(data) -> str:
    """A report's name for its data: the file or directory stem, joined with '+' for several."""
    paths = [data] if isinstance(data, (str, Path)) else list(data)
    return "+".join(Path(p).stem for p in paths)


def _check_question_row(row: dict, where: str, split: str) -> dict:
    for key in ("question", "pattern"):
        if key not in row:
            raise DataError(f"{where}: no {key!r} field (a question row needs 'question' and 'pattern')")
        if not isinstance(row[key], str) or not row[key].strip():
            raise DataError(f"{where}: field {key!r} must be non-empty text, not {row[key]!r}")
    for key, kind in OPTIONAL.items():
        if key in row and not isinstance(row[key], kind):
            raise DataError(f"{where}: field {key!r} has the wrong type ({type(row[key]).__name__}): {row[key]!r}")
    if "tags" in row and not all(isinstance(t, str) for t in row["tags"]):
        raise DataError(f"{where}: field 'tags' must be a list of text")
    try:
        gold = parse(row["pattern"].strip())
    except PatternError as e:
        rule = "the grammar" if e.rule == "grammar" else e.rule
        raise DataError(f"{where}: field 'pattern': the gold pattern breaks {rule} of PATTERNS.md: "
                        f"{e.message} (column {e.position + 1} of {row['pattern']!r})") from None
    perception = row.get("perception")
    if perception is not None:
        if perception not in PERCEPTIONS:
            raise DataError(f"{where}: field 'perception' is {perception!r}, not one of {list(PERCEPTIONS)}")
        if not isinstance(gold.target, Attribute):
            raise DataError(f"{where}: field 'perception' is set, but the pattern asks no attribute "
                            "(perception is the class of an attribute target)")
        gold = gold.with_perception(perception)
    out = {**row, "question": row["question"], "pattern": row["pattern"].strip(), "pattern_json": gold.to_json(),
           "perception": perception, "split": row.get("split", split), "family": row.get("family", DEFAULT_FAMILY)}
    out["id"] = row.get("id", row["question"])
    out["group"] = row.get("group", out["family"])
    return out


def _check_perception_row(row: dict, where: str, split: str) -> dict:
    if not isinstance(row.get("attribute"), str) or not row["attribute"].strip():
        raise DataError(f"{where}: field 'attribute' must be non-empty text")
    if row.get("perception") not in PERCEPTIONS:
        raise DataError(f"{where}: field 'perception' is {row.get('perception')!r}, not one of {list(PERCEPTIONS)}")
    for key in ("object", "id", "split"):
        if key in row and not isinstance(row[key], str if key != "object" else (str, type(None))):
            raise DataError(f"{where}: field {key!r} has the wrong type ({type(row[key]).__name__}): {row[key]!r}")
    return {**row, "object": row.get("object"), "split": row.get("split", split),
            "id": row.get("id", f"{row['attribute']} of {row.get('object')}")}


def _lines(path: Path):
    """(line number, text) of the non-blank lines; text that is not UTF-8 is a DataError."""
    for lineno, raw in enumerate(path.read_bytes().splitlines(), 1):
        try:
            line = raw.decode("utf-8-sig" if lineno == 1 else "utf-8")
        except UnicodeDecodeError as e:
            raise DataError(f"{path}:{lineno}: not UTF-8 text ({e.reason} at byte {e.start})") from None
        if line.strip():
            yield lineno, line


def read_questions(path: str | Path) -> tuple[list[dict], list[dict]]:
    """(question rows, perception rows) of one JSONL file, every line checked (see the module doc).
    A row with ``attribute`` and no ``question`` is a perception question as the dataset's
    perception files hold them: ``{"attribute", "object", "perception"}`` (optional id, split)."""
    path = Path(path)
    question_rows, perception_rows, lines = [], [], {}
    for lineno, line in _lines(path):
        where = f"{path}:{lineno}"
        try:
            row = json.loads(line)
        except json.JSONDecodeError as e:
            raise DataError(f"{where}: not a JSON object: {e.msg} (column {e.colno})") from None
        if not isinstance(row, dict):
            raise DataError(f"{where}: a {type(row).__name__}, not a JSON object")
        if "question" not in row and "attribute" in row:
            row, kind, rows = _check_perception_row(row, where, path.stem), "perception", perception_rows
        else:
            row, kind, rows = _check_question_row(row, where, path.stem), "question", question_rows
        key = (kind, row["id"])
        if key in lines:
            what = f"{kind} id" if "id" in row and (kind == "perception" or row["id"] != row["question"]) \
                else "question (the row has no id)"
            raise DataError(f"{where}: the same {what} as line {lines[key]}: {row['id']!r}")
        lines[key] = lineno
        rows.append(row)
    if not question_rows and not perception_rows:
        raise DataError(f"{path}: no question rows")
    return question_rows, perception_rows


def load_rows(data, limit: int | None = None, splits=None) -> tuple[list[dict], list[dict], str]:
    """(parse rows, perception rows, where the perception rows came from). ``data`` is one
    questions file or dataset directory, or a list of them (their rows in order; ids must not
    repeat). A file without perception rows gates perception by its attribute targets.
    ``splits``: keep only the rows of these splits (each must have some)."""
    paths = [data] if isinstance(data, (str, Path)) else list(data)
    if not paths:
        raise DataError("no question files given")
    parse_rows, perc_rows, sources = [], [], []
    for path in map(Path, paths):
        if path.is_dir():
            p_rows, c_rows = _dataset_dir(path)
            source = f"{path}/perception"
        elif path.exists():
            p_rows, c_rows = read_questions(path)
            derived = perception_pairs_from_patterns(p_rows)  # every attribute target with a gold class
            source = str(path) if not derived else f"{path} and the attribute targets of its questions" if c_rows \
                else f"the attribute targets of {path}"
            c_rows = c_rows + derived
        else:
            raise FileNotFoundError(f"{path}: no such file or directory")
        parse_rows += p_rows
        perc_rows += c_rows
        sources.append(source)
    for kind, rows in (("question", parse_rows), ("perception", perc_rows)):
        dup = next((i for i, n in Counter(r["id"] for r in rows).items() if n > 1), None)
        if dup is not None:
            raise DataError(f"{kind} id {dup!r} is in more than one of {', '.join(map(str, paths))}")
    if splits:
        missing = [s for s in splits if not any(r.get("split") == s for r in parse_rows)]
        if missing:
            have = sorted({str(r.get("split")) for r in parse_rows})
            raise DataError(f"no question of split {', '.join(missing)} in {', '.join(map(str, paths))} "
                            f"(its splits: {', '.join(have)})")
        parse_rows = [r for r in parse_rows if r.get("split") in splits]
        perc_rows = [r for r in perc_rows if r.get("split") in splits]
    if limit:
        parse_rows, perc_rows = parse_rows[:limit], perc_rows[:limit]
    return parse_rows, perc_rows, "; ".join(sources)


def _dataset_dir(path: Path) -> tuple[list[dict], list[dict]]:
    """A generated dataset directory: its test splits and perception test splits."""
    parse_rows, perc_rows = [], []
    for split in TEST_SPLITS:
        if (path / f"{split}.jsonl").exists():
            parse_rows += read_questions(path / f"{split}.jsonl")[0]
    for split in PERCEPTION_TEST_SPLITS:
        if (path / "perception" / f"{split}.jsonl").exists():
            perc_rows += read_questions(path / "perception" / f"{split}.jsonl")[1]
    if not parse_rows:
        raise FileNotFoundError(f"{path}: no {'/'.join(TEST_SPLITS)}.jsonl; not a dataset directory")
    return parse_rows, perc_rows
