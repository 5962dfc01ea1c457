"""The frozen regression set: it never changes silently, and it covers what it must."""

from collections import Counter
from pathlib import Path

from ecqa.datagen.families import FAMILIES
from ecqa.io import read_jsonl, sha256_file
from ecqa.pattern import from_json, parse

EVAL = Path(__file__).resolve().parents[1] / "data" / "eval"


def test_sha256_is_the_recorded_one():
    # To change the set on purpose: `ecqa data regression DIR`, then update regression.sha256
    # in the same commit, and say why in its message.
    assert sha256_file(EVAL / "regression.jsonl") == (EVAL / "regression.sha256").read_text().strip()


def test_covers_every_family_and_both_held_out_kinds():
    rows = read_jsonl(EVAL / "regression.jsonl")
    assert len(rows) >= 600
    by_split = Counter(r["split"] for r in rows)
    assert by_split["test_unseen_phrasing"] >= 100 and by_split["test_unseen_vocab"] >= 100
    for split in ("test", "test_unseen_phrasing", "test_unseen_vocab"):
        # every family but small_relation, person_worn and tpl_text, written after the set was frozen
        assert {r["family"] for r in rows if r["split"] == split} == \
            set(FAMILIES) - {"small_relation", "person_worn", "tpl_text"}, split
    assert len({r["question"] for r in rows}) == len(rows)


def test_every_gold_pattern_is_valid():
    for r in read_jsonl(EVAL / "regression.jsonl"):
        p = parse(r["pattern"])
        assert from_json(r["pattern_json"]) == p.with_perception(r["perception"])
