"""The human-written questions (data/eval/human.jsonl): frozen, labelled by the spec, and split
into human_dev (looked at while working) and human_test (scored only when reporting).

They were written by hand the way people talk to a home robot, never by the generator, and
nothing trained on is derived from them (docs/dataset.md, "Human-written questions")."""

from collections import Counter
from pathlib import Path

from ecqa.datagen.families import FAMILIES
from ecqa.io import read_jsonl, sha256_file
from ecqa.pattern import Attribute, from_json, parse

EVAL = Path(__file__).resolve().parents[1] / "data" / "eval"
ROWS = read_jsonl(EVAL / "human.jsonl")


def test_sha256_is_the_recorded_one():
    # To change the set on purpose (a label fixed by the spec): update human.sha256 in the same
    # commit and say why in its message. Never add questions made from the generator.
    assert sha256_file(EVAL / "human.jsonl") == (EVAL / "human.sha256").read_text().strip()


def test_size_and_splits():
    assert len(ROWS) >= 300
    splits = Counter(r["split"] for r in ROWS)
    assert set(splits) == {"human_dev", "human_test"}
    assert 0.25 <= splits["human_test"] / len(ROWS) <= 0.36, splits  # about a third
    assert len({" ".join(r["question"].lower().split()) for r in ROWS}) == len(ROWS)
    assert len({r["id"] for r in ROWS}) == len(ROWS) and all(r["id"].startswith(r["split"]) for r in ROWS)


def test_every_gold_pattern_is_valid_and_labelled():
    for r in ROWS:
        p = parse(r["pattern"])
        assert from_json(r["pattern_json"]) == p.with_perception(r["perception"]), r["id"]
        assert (r["perception"] in ("remote", "close")) == isinstance(p.target, Attribute), r["id"]
        assert FAMILIES[r["family"]].group == r["group"], r["id"]


def test_covers_every_family_and_the_constructions_people_use():
    # small_relation, person_worn and tpl_text came after the set was frozen; their questions are
    # labelled multi_relation, person_clothing and multi_step
    assert {r["family"] for r in ROWS} == set(FAMILIES) - {"small_relation", "person_worn", "tpl_text"}
    tags = Counter(t for r in ROWS for t in r["tags"])
    for tag in ("generic_head", "relation_query", "with_qualifier", "storey_modifier", "room_modifier",
                "quantified", "alternative", "plural", "possessive", "terse", "british", "typo", "of_name",
                "compound_name", "unknown_word", "part", "ordinal", "side", "relative_clause",
                "indirect", "two_locations", "post_description", "plural_only", "no_article", "command"):
        assert tags[tag] >= 5, (tag, tags[tag])
    relations = Counter(getattr(parse(r["pattern"]).target, "relation", None) for r in ROWS)
    assert {"on", "in", "under", "above", "below", "behind", "in front of", "next to", "near", "left of",
            "right of"} <= set(relations)
