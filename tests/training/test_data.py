"""The training mix: parse examples and perception pairs from both sources."""

from collections import Counter

import pytest

from ecqa.prompts import PERCEIVE_INSTRUCTION
from ecqa.training.data import load_examples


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
