"""What `ecqa eval` reads: question files (the minimal form and ours), dataset directories, and
every way a file can be wrong (a clear error naming file, line and field; exit 2)."""

from __future__ import annotations

import json

import pytest
from conftest import REPO

from ecqa.cli import main
from ecqa.eval.data import DataError, load_rows
from ecqa.io import dumps_jsonl

REGRESSION = REPO / "data/eval/regression.jsonl"
HUMAN = REPO / "data/eval/human.jsonl"


def test_a_questions_file_also_gates_perception():
    parse_rows, perc_rows, source = load_rows(REGRESSION)
    assert len(parse_rows) == 672
    attribute_rows = [r for r in parse_rows if r["pattern_json"]["target"]["kind"] == "attribute"]
    assert len(perc_rows) == len(attribute_rows) > 50
    assert "attribute targets" in source
    for row, pair in zip(attribute_rows, perc_rows):
        assert pair["attribute"] == row["pattern_json"]["target"]["name"]
        assert pair["object"] == row["pattern_json"]["steps"][-1]["name"]
        assert pair["perception"] == row["perception"] in ("remote", "close")


def test_splits_keep_their_rows_and_a_missing_split_is_named():
    rows, perc, _ = load_rows([REGRESSION, HUMAN], splits=["human_test", "test"])
    assert {r["split"] for r in rows} == {"human_test", "test"}
    assert len(rows) == 104 + 336
    assert perc and {p["split"] for p in perc} <= {"human_test", "test"}
    with pytest.raises(DataError, match="no question of split human_tset .*its splits: human_dev, human_test"):
        load_rows(HUMAN, splits=["human_tset"])


def test_our_files_read_as_written():
    """The checked rows keep every field of ours, and the JSON form they rebuild is the one stored."""
    for path in (REGRESSION, HUMAN):
        raw = [json.loads(line) for line in path.read_text().splitlines()]
        rows = load_rows(path)[0]
        assert [r["id"] for r in rows] == [r["id"] for r in raw]
        for got, want in zip(rows, raw):
            assert got == want


def test_the_minimal_form_gets_defaults(tmp_path):
    f = tmp_path / "mine.jsonl"
    f.write_text(dumps_jsonl([
        {"question": "What colour is the sofa upstairs?", "pattern": "V1 upstairs > V3 sofa > A colour",
         "perception": "remote"},
        {"question": "Where are my keys?", "pattern": " V4 keys > V2 ? ", "split": "spoken", "family": "where",
         "id": "k1", "tags": ["possessive"]},
        {"question": "Is the door open?", "pattern": "V3 door > A state"},
    ]) + "\n\n")  # a blank line is no row
    rows, perc, _ = load_rows(f)
    assert [r["id"] for r in rows] == ["What colour is the sofa upstairs?", "k1", "Is the door open?"]
    assert [r["split"] for r in rows] == ["mine", "spoken", "mine"]  # the file's stem by default
    assert [(r["family"], r["group"]) for r in rows] == [("all", "all"), ("where", "where"), ("all", "all")]
    assert rows[1]["pattern"] == "V4 keys > V2 ?"
    # only the attribute target with a gold class is a perception question
    assert [(p["attribute"], p["object"], p["perception"]) for p in perc] == [("colour", "sofa", "remote")]


@pytest.mark.parametrize(("line", "message"), [
    ("not json", r"bad.jsonl:2: not a JSON object: Expecting value"),
    ('["a list"]', r"bad.jsonl:2: a list, not a JSON object"),
    ('{"question": "Where is it?"}', r"bad.jsonl:2: no 'pattern' field"),
    ('{"pattern": "V4 cup > V2 ?"}', r"bad.jsonl:2: no 'question' field"),
    ('{"question": "", "pattern": "V4 cup > V2 ?"}', r"bad.jsonl:2: field 'question' must be non-empty text"),
    ('{"question": "Where?", "pattern": 3}', r"bad.jsonl:2: field 'pattern' must be non-empty text"),
    ('{"question": "Where?", "pattern": "V4 cup > V2 ?", "split": 1}', r"bad.jsonl:2: field 'split' has the wrong type"),
    ('{"question": "Where?", "pattern": "V4 cup > V2 ?", "tags": [1]}', r"bad.jsonl:2: field 'tags' must be a list of text"),
    ('{"question": "Where?", "pattern": "V3 sofa > > A color"}',
     r"bad.jsonl:2: field 'pattern': the gold pattern breaks the grammar of PATTERNS.md"),
    ('{"question": "Where?", "pattern": "V4 cup > V3 table > V2 ?"}',
     r"bad.jsonl:2: field 'pattern': the gold pattern breaks rule \d of PATTERNS.md"),
    ('{"question": "Color?", "pattern": "V3 sofa > A color", "perception": "far"}',
     r"bad.jsonl:2: field 'perception' is 'far', not one of"),
    ('{"question": "Where?", "pattern": "V4 cup > V2 ?", "perception": "close"}',
     r"bad.jsonl:2: field 'perception' is set, but the pattern asks no attribute"),
    ('{"question": "Is the door open?", "pattern": "V3 door > A state"}',
     r"bad.jsonl:2: the same question \(the row has no id\) as line 1"),
])
def test_a_bad_line_is_an_error_that_names_file_line_and_field(tmp_path, line, message):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"question": "Is the door open?", "pattern": "V3 door > A state"}\n' + line + "\n")
    with pytest.raises(DataError, match=message):
        load_rows(bad)
    assert main(["eval", "--model", "unused", "--data", str(bad), "--quiet"]) == 2  # before any model loads


@pytest.mark.parametrize(("line", "message"), [
    ('{"attribute": "colour", "perception": "far"}', r"bad.jsonl:2: field 'perception' is 'far'"),
    ('{"attribute": "", "perception": "remote"}', r"bad.jsonl:2: field 'attribute' must be non-empty text"),
    ('{"attribute": "colour", "perception": "remote", "id": [1]}', r"bad.jsonl:2: field 'id' has the wrong type"),
    ('{"attribute": "colour", "perception": "remote", "split": 3}', r"bad.jsonl:2: field 'split' has the wrong type"),
    ('{"attribute": "colour", "object": 4, "perception": "remote"}', r"bad.jsonl:2: field 'object' has the wrong type"),
    ('{"attribute": "size", "object": "cup", "perception": "remote", "id": "p1"}', r"bad.jsonl:2: the same perception id as line 1"),
])
def test_a_bad_perception_line_is_an_error_too(tmp_path, line, message):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"attribute": "size", "object": "cup", "perception": "remote", "id": "p1"}\n' + line + "\n")
    with pytest.raises(DataError, match=message):
        load_rows(bad)


def test_text_that_is_not_utf8_is_an_error_and_a_bom_is_not(tmp_path):
    row = '{"question": "Is the door open?", "pattern": "V3 door > A state"}\n'
    (tmp_path / "bom.jsonl").write_bytes(b"\xef\xbb\xbf" + row.encode())
    assert len(load_rows(tmp_path / "bom.jsonl")[0]) == 1
    (tmp_path / "latin1.jsonl").write_bytes(row.encode() + '{"question": "caf\xe9?", "pattern": "V3 door > A state"}'
                                            .encode("latin-1"))
    with pytest.raises(DataError, match=r"latin1.jsonl:2: not UTF-8 text"):
        load_rows(tmp_path / "latin1.jsonl")


def test_a_file_with_both_kinds_of_perception_question_keeps_both(tmp_path):
    f = tmp_path / "both.jsonl"
    f.write_text(dumps_jsonl([
        {"id": "q1", "question": "What colour is the sofa?", "pattern": "V3 sofa > A colour", "perception": "remote"},
        {"id": "p1", "attribute": "texture", "object": "towel", "perception": "close"}]))
    parse_rows, perc_rows, source = load_rows(f)
    assert [r["id"] for r in parse_rows] == ["q1"]
    assert sorted(r["id"] for r in perc_rows) == ["p1", "q1-perceive"] and "attribute targets" in source


def test_repeated_ids_across_files_and_missing_inputs(tmp_path):
    a, b = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    for f in (a, b):
        f.write_text(dumps_jsonl([{"id": "q1", "question": "Is it open?", "pattern": "V3 door > A state"}]))
    with pytest.raises(DataError, match="question id 'q1' is in more than one of"):
        load_rows([a, b])
    with pytest.raises(FileNotFoundError, match="no such file"):
        load_rows(tmp_path / "missing.jsonl")
    (tmp_path / "empty").mkdir()
    with pytest.raises(FileNotFoundError, match="not a dataset directory"):
        load_rows(tmp_path / "empty")
    (tmp_path / "blank.jsonl").write_text("\n")
    with pytest.raises(DataError, match="no question rows"):
        load_rows(tmp_path / "blank.jsonl")


def test_a_dataset_directory_gives_every_test_split(dataset_dir):
    parse_rows, perc_rows, _ = load_rows(dataset_dir)
    assert {r["split"] for r in parse_rows} == {"test", "test_unseen_phrasing", "test_unseen_vocab"}
    assert {r["split"] for r in perc_rows} == {"test", "test_unseen"}
    assert not any(r["split"] == "train" for r in parse_rows)


def test_limit_takes_the_first_rows():
    parse_rows, perc_rows, _ = load_rows(REGRESSION, limit=5)
    assert [r["id"] for r in parse_rows] == [json.loads(line)["id"] for line in REGRESSION.read_text().splitlines()[:5]]
    assert len(perc_rows) <= 5
