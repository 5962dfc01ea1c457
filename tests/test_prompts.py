"""The prompts every stage builds (ecqa.prompts): the question is read normalized."""

from __future__ import annotations

from ecqa.io import read_jsonl
from ecqa.pattern import parse
from ecqa.prompts import PARSE_INSTRUCTION, normalize_question, parse_messages
from ecqa.training.data import parse_example
from ecqa.words import question_words, unsaid


def test_normalize_folds_case_quotes_widths_and_whitespace():
    assert normalize_question("HOW MANY CUPS ARE ON THE TABLE?") == "how many cups are on the table?"
    assert normalize_question("What\u2019s on the \u201ccoffee\u201d table?") == "what's on the \"coffee\" table?"
    assert normalize_question("\uff37hat color is the \ufb01ling cabinet?") == "what color is the filing cabinet?"
    assert normalize_question("  where is\u00a0the\t\tmug ?\n") == "where is the mug ?"
    assert normalize_question("Is the TV on?") == "is the tv on?"
    assert normalize_question(" \t\n ") == ""


def test_normalize_corrects_obvious_misspellings_only():
    assert normalize_question("How many SINNKS do we have in the kitchen?") == "how many sinks do we have in the kitchen?"
    assert normalize_question("Wherre is the cusihon?") == "where is the cushion?"
    # two real words one edit away (amber, number): left for the model; real words and short ones stay
    assert normalize_question("What is the nmber of lambs on the mat?") == "what is the nmber of lambs on the mat?"
    assert normalize_question("don't count the non-stikc pots") == "don't count the non-stikc pots"


def test_normalize_is_idempotent_and_keeps_the_words_of_every_gold_pattern():
    """Normalizing twice changes nothing, and every name and qualifier of a gold pattern is
    still made of the normalized question's words (the served grammar's set)."""
    for row in read_jsonl("data/eval/regression.jsonl"):
        once = normalize_question(row["question"])
        assert normalize_question(once) == once
        assert not unsaid(parse(row["pattern"]), question_words(once)), row["question"]


def test_training_evaluation_and_serving_read_the_same_prompt():
    """parse_messages is the one place the prompt is built: a training example holds exactly the
    messages the server sends for the same question."""
    row = {"question": "WHERE is the  Red Mug?", "pattern": "V4 mug (red) > V3 ?", "family": "small_location"}
    messages = parse_messages(row["question"])
    assert messages == [{"role": "system", "content": PARSE_INSTRUCTION},
                        {"role": "user", "content": "where is the red mug?"}]
    assert parse_example(row)["prompt"] == messages
