"""The training mix: parse examples and perception pairs from both sources."""

import json
from collections import Counter

import pytest

from ecqa.io import DataError
from ecqa.prompts import PERCEIVE_INSTRUCTION
from ecqa.training.data import load_examples, load_real_examples


def _attributes(examples):
    return Counter(e["prompt"][1]["content"].split(" of ")[0] for e in examples if e["task"] == "perceive")


def test_counts_and_sources(dataset_dir):
    only_table = load_examples(dataset_dir, "train", 50, 40, seed=0)
    mixed = load_examples(dataset_dir, "train", 50, 40, seed=0, perceive_from_questions=60)
    assert Counter(e["task"] for e in only_table) == {"parse": 50, "perceive": 40}
    assert Counter(e["task"] for e in mixed) == {"parse": 50, "perceive": 100}
    assert all(e["prompt"][0]["content"] == PERCEIVE_INSTRUCTION for e in mixed if e["task"] == "perceive")
    # the pairs from questions follow what people ask: the question attributes lead
    from_questions = _attributes(mixed) - _attributes(only_table)
    assert sum(from_questions.values()) == 60
    assert set(from_questions) <= {"color", "state", "count", "existence", "material", "activity", "expression",
                                   "size", "clothing", "shape", "texture", "pattern", "title", "contents", "brand",
                                   "writing", "label", "number shown", "time shown", "colour"}  # as said
    assert from_questions.most_common(1)[0][0] in {"color", "state", "count", "existence"}


@pytest.mark.slow
def test_seeded_and_all_means_all(dataset_dir):
    a = load_examples(dataset_dir, "train", 30, 10, seed=1, perceive_from_questions=10)
    b = load_examples(dataset_dir, "train", 30, 10, seed=1, perceive_from_questions=10)
    c = load_examples(dataset_dir, "train", 30, 10, seed=2, perceive_from_questions=10)
    assert a == b and a != c
    every = load_examples(dataset_dir, "train", 0, 0, seed=0, perceive_from_questions=None)
    assert every and all(e["task"] == "perceive" for e in every)


def _real_file(tmp_path, splits):
    rows = [{"question": f"is my mug {i} on the desk?", "pattern": f"V3 desk > V4 mug{i} > A existence",
             "perception": "remote", "split": s, "source": "x"} for i, s in enumerate(splits)]
    path = tmp_path / "real.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    return path


def test_real_questions_are_mixed_in_and_a_quarter_is_a_prefix_of_all(dataset_dir, tmp_path):
    path = _real_file(tmp_path, ["real_train"] * 8)
    quarter = load_real_examples(path, 2, repeat=3, seed=0)
    everything = load_real_examples(path, None, repeat=1, seed=0)
    assert len(quarter) == 6 and len(everything) == 8
    assert [e["completion"] for e in quarter[::3]] == [e["completion"] for e in everything[:2]]
    assert quarter[0]["prompt"] == everything[0]["prompt"]  # a smaller share is the start of the same order
    mixed = load_examples(dataset_dir, "train", 50, 0, seed=0, real=quarter)
    plain = load_examples(dataset_dir, "train", 50, 0, seed=0)
    key = lambda e: e["prompt"][1]["content"]  # noqa: E731
    assert len(mixed) == 56 and sum("is my mug" in key(e) for e in mixed) == 6
    # the generated sample is the same with or without them
    assert sorted(map(key, plain)) == sorted(key(e) for e in mixed if "is my mug" not in key(e))


@pytest.mark.parametrize("split", ["real_test", "real_dev", "human_test"])
def test_a_held_out_row_is_refused_not_skipped(tmp_path, split):
    path = _real_file(tmp_path, ["real_train", split])
    with pytest.raises(DataError, match=f"split {split}; training takes only real_train"):
        load_real_examples(path, None, repeat=1, seed=0)


def test_more_real_questions_than_the_file_has_is_an_error(tmp_path):
    with pytest.raises(DataError, match="real_examples is 5, but the file has 2"):
        load_real_examples(_real_file(tmp_path, ["real_train"] * 2), 5, repeat=1, seed=0)
