"""Scores of pattern predictions and perception predictions, on the real regression set and on hand-built cases."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecqa.eval.score import MAX_ERRORS, score_parse, score_perception
from ecqa.io import read_jsonl

REGRESSION = Path(__file__).resolve().parents[2] / "data" / "eval" / "regression.jsonl"
RATES = ("exact_match", "valid", "step_precision", "step_recall", "step_f1", "target_accuracy")


@pytest.fixture(scope="module")
def rows() -> list[dict]:
    return read_jsonl(REGRESSION)


def row(pattern: str, family: str = "fam", split: str = "test", group: str = "grp", id: str = "r0") -> dict:
    return {"id": id, "question": f"question for {pattern}?", "pattern": pattern, "family": family,
            "group": group, "split": split}


def one(pattern: str, prediction: str) -> dict:
    return score_parse([row(pattern)], [prediction])


# -- the real regression set ---------------------------------------------------------------
def test_gold_as_prediction_scores_one_everywhere(rows):
    result = score_parse(rows, [r["pattern"] for r in rows])
    tables = [result["overall"], *result["by_split"].values(), *result["by_family"].values(),
              *result["by_group"].values()]
    for metrics in tables:
        assert all(metrics[k] == 1.0 for k in RATES), metrics
    assert result["n"] == len(rows) == result["overall"]["n"]
    assert result["invalid_examples"] == 0 and result["errors"] == []


def test_group_keys_cover_the_rows_and_counts_add_up(rows):
    result = score_parse(rows, [r["pattern"] for r in rows])
    for key, table in (("family", "by_family"), ("split", "by_split"), ("group", "by_group")):
        assert list(result[table]) == sorted({r[key] for r in rows})
        assert sum(m["n"] for m in result[table].values()) == len(rows)
    for fam, metrics in result["by_family"].items():
        assert metrics["group"] == next(r["group"] for r in rows if r["family"] == fam)


def test_one_broken_family_shows_in_that_family_only(rows):
    victim = rows[0]["family"]
    preds = ["nonsense" if r["family"] == victim else r["pattern"] for r in rows]
    result = score_parse(rows, preds)
    assert result["by_family"][victim]["valid"] == 0.0 and result["by_family"][victim]["exact_match"] == 0.0
    assert all(m["exact_match"] == 1.0 for f, m in result["by_family"].items() if f != victim)
    n_victim = sum(r["family"] == victim for r in rows)
    assert result["invalid_examples"] == n_victim
    assert result["overall"]["exact_match"] == pytest.approx(1 - n_victim / len(rows))
    assert len(result["errors"]) == min(n_victim, MAX_ERRORS)
    assert {e["family"] for e in result["errors"]} == {victim}


def test_errors_are_capped(rows):
    result = score_parse(rows, [""] * len(rows))
    assert len(result["errors"]) == MAX_ERRORS
    assert result["invalid_examples"] == len(rows)
    assert result["overall"]["step_precision"] == 0.0 and result["overall"]["step_f1"] == 0.0


def test_output_is_deterministic_and_json(rows):
    preds = [r["pattern"] if i % 3 else "V3 sofa > A color" for i, r in enumerate(rows)]
    a, b = score_parse(rows, preds), score_parse(list(rows), list(preds))
    assert json.dumps(a) == json.dumps(b)
    assert json.loads(json.dumps(a)) == a  # only JSON types: eval.json round-trips


# -- hand-built cases ----------------------------------------------------------------------
GOLD = "V2 living room > V3 table > V4 book (open) > A title"


def test_dropped_step_lowers_recall_keeps_precision():
    m = one(GOLD, "V3 table > V4 book (open) > A title")["overall"]
    assert m["step_precision"] == 1.0
    assert m["step_recall"] == pytest.approx(2 / 3)
    assert m["step_f1"] == pytest.approx(0.8)
    assert m["exact_match"] == 0.0 and m["valid"] == 1.0 and m["target_accuracy"] == 1.0


def test_swapped_qualifier_is_a_wrong_step():
    result = score_parse([row("V4 person (black shirt, sitting) > A activity")],
                         ["V4 person (sitting, black shirt) > A activity"])
    m = result["overall"]
    assert m["exact_match"] == 0.0 and m["step_precision"] == 0.0 and m["step_recall"] == 0.0
    assert m["target_accuracy"] == 1.0 and m["valid"] == 1.0
    assert result["errors"][0]["reason"] == "mismatch"
    assert result["invalid_examples"] == 0


def test_repeated_step_is_counted_as_a_multiset():
    # Gold has "V4 person" once; predicting it twice matches one of the two.
    m = one("V4 person > V4 phone > A color", "V4 person > V4 person > V4 phone > A color")["overall"]
    assert m["step_precision"] == pytest.approx(2 / 3) and m["step_recall"] == 1.0


def test_invalid_prediction_counts_as_invalid_not_exact():
    result = one(GOLD, "V2 living room > V3 table >")
    m = result["overall"]
    assert m["valid"] == 0.0 and m["exact_match"] == 0.0 and m["target_accuracy"] == 0.0
    assert m["step_precision"] == 0.0 and m["step_recall"] == 0.0
    assert result["invalid_examples"] == 1
    err = result["errors"][0]
    assert err["reason"].startswith("invalid: column ")
    assert err["predicted"] == "V2 living room > V3 table >" and err["gold"] == GOLD
    assert set(err) == {"id", "question", "gold", "predicted", "family", "split", "reason"}


def test_rule_breaking_prediction_is_invalid():
    # Grammatical step by step but coarse after fine (rule 2): the parser, and so the scorer, rejects it.
    result = one("V2 kitchen > V3 counter > A color", "V3 counter > V2 kitchen > A color")
    assert result["overall"]["valid"] == 0.0
    assert "rule 2" in result["errors"][0]["reason"]


@pytest.mark.parametrize("variant", [f"  {GOLD}", f"{GOLD}\n", f"\t{GOLD} \r\n", f"\n\n{GOLD}   "])
def test_surrounding_whitespace_is_still_exact(variant):
    result = one(GOLD, variant)
    assert result["overall"]["exact_match"] == 1.0 and result["errors"] == []


def test_inner_spacing_is_held_to_the_grammar():
    # The contract fixes one space around " > "; the server would reject this, so the score does too.
    assert one(GOLD, GOLD.replace(" > ", "  >  ", 1))["overall"]["valid"] == 0.0


def test_target_accuracy_when_only_steps_differ():
    m = one(GOLD, "V2 kitchen > V3 table > V4 book > A title")["overall"]
    assert m["target_accuracy"] == 1.0 and m["exact_match"] == 0.0
    assert m["step_precision"] == pytest.approx(1 / 3)


@pytest.mark.parametrize("gold, pred", [
    ("V2 kitchen > V3 counter > V4 ? (on)", "V2 kitchen > V3 counter > V4 ? (in)"),  # relation
    ("V2 kitchen > V3 counter > V4 ? (on)", "V2 kitchen > V3 counter > V3 ? (on)"),  # level
    ("V2 kitchen > V3 counter > A color", "V2 kitchen > V3 counter > A material"),  # attribute
    ("V4 remote > V3 ?", "V4 remote > V2 ?"),  # location level
    ("V4 remote > V3 ?", "V4 remote > A position"),  # kind
])
def test_wrong_target_with_right_steps(gold, pred):
    m = one(gold, pred)["overall"]
    assert m["target_accuracy"] == 0.0 and m["exact_match"] == 0.0
    assert m["step_precision"] == 1.0 and m["step_recall"] == 1.0


def test_micro_average_pools_steps():
    rows = [row("V3 sofa > A color", id="a"), row("V2 bedroom > V3 bed > V4 pillow > A color", id="b")]
    # Row a: 1 of 1 right; row b: nothing predicted (invalid). Pooled recall 1/4, not the mean of 1 and 0.
    m = score_parse(rows, ["V3 sofa > A color", "garbage"])["overall"]
    assert m["step_recall"] == pytest.approx(1 / 4) and m["step_precision"] == 1.0
    assert m["exact_match"] == 0.5 and m["valid"] == 0.5


def test_splits_and_families_are_scored_apart():
    rows = [row("V3 sofa > A color", family="f1", split="test", id="a"),
            row("V3 sofa > A color", family="f2", split="test_unseen_vocab", id="b")]
    result = score_parse(rows, ["V3 sofa > A color", "V3 couch > A color"])
    assert result["by_split"]["test"]["exact_match"] == 1.0
    assert result["by_split"]["test_unseen_vocab"]["exact_match"] == 0.0
    assert result["by_family"]["f1"]["exact_match"] == 1.0 and result["by_family"]["f2"]["exact_match"] == 0.0
    assert [e["id"] for e in result["errors"]] == ["b"]


def test_parse_input_errors():
    with pytest.raises(ValueError, match="2 rows but 1 predictions"):
        score_parse([row(GOLD), row(GOLD)], [GOLD])
    with pytest.raises(ValueError, match="lacks required keys \\['family'\\]"):
        score_parse([{k: v for k, v in row(GOLD).items() if k != "family"}], [GOLD])
    with pytest.raises(ValueError, match="invalid gold pattern"):
        score_parse([row("V3 table")], ["V3 table > A color"])
    with pytest.raises(ValueError, match="no rows"):
        score_parse([], [])
    with pytest.raises(TypeError, match="not text"):
        score_parse([row(GOLD)], [None])


# -- perception ----------------------------------------------------------------------------
def prow(perception: str, split: str = "test", id: str = "p0", attribute: str = "color") -> dict:
    return {"id": id, "attribute": attribute, "object": "mug", "perception": perception, "split": split}


def test_perception_confusion_with_other():
    rows = [prow("remote", id="a"), prow("remote", id="b"), prow("close", id="c"), prow("close", id="d"),
            prow("close", id="e", split="test_unseen"), prow("remote", id="f", split="test_unseen")]
    preds = ["remote", " Remote\n", "close", "remote", "close.", "CLOSE"]
    result = score_perception(rows, preds)
    assert result["confusion"] == {"remote": {"remote": 2, "close": 1, "other": 0},
                                   "close": {"remote": 1, "close": 1, "other": 1}}
    assert result["n"] == 6 and result["accuracy"] == pytest.approx(3 / 6)
    assert result["by_split"] == {"test": {"n": 4, "accuracy": 0.75}, "test_unseen": {"n": 2, "accuracy": 0.0}}
    assert [e["id"] for e in result["errors"]] == ["d", "e", "f"]
    assert result["errors"][1] == {"id": "e", "attribute": "color", "object": "mug", "gold": "close",
                                   "predicted": "close.", "split": "test_unseen"}


def test_perception_all_right_and_errors_capped():
    rows = [prow("close", id=str(i)) for i in range(MAX_ERRORS + 10)]
    assert score_perception(rows, ["close"] * len(rows))["accuracy"] == 1.0
    wrong = score_perception(rows, ["remote"] * len(rows))
    assert wrong["accuracy"] == 0.0 and len(wrong["errors"]) == MAX_ERRORS
    assert wrong["confusion"]["close"]["remote"] == len(rows) and wrong["confusion"]["remote"]["remote"] == 0


def test_perception_input_errors():
    with pytest.raises(ValueError, match="1 rows but 2 predictions"):
        score_perception([prow("close")], ["close", "remote"])
    with pytest.raises(ValueError, match="lacks required keys \\['object'\\]"):
        score_perception([{k: v for k, v in prow("close").items() if k != "object"}], ["close"])
    with pytest.raises(ValueError, match="has gold None"):
        score_perception([prow(None)], ["close"])


def test_a_held_out_split_is_scored_but_none_of_its_misses_is_listed():
    rows = [row("V4 cup > A color", split="real_test", id="t1"), row("V4 cup > A color", split="real_dev", id="d1"),
            row("V4 cup > A color", split="human_test", id="t2")]
    result = score_parse(rows, ["V4 mug > A color"] * 3)
    assert {s: m["exact_match"] for s, m in result["by_split"].items()} == {"real_test": 0.0, "real_dev": 0.0,
                                                                              "human_test": 0.0}
    assert [e["id"] for e in result["errors"]] == ["d1"]
    assert len(result["rows"]) == 3  # every verdict is kept: `ecqa eval diff` and --junit count them
    perception = score_perception([{"id": "p", "attribute": "color", "object": "cup", "perception": "remote",
                                    "split": "real_test"}], ["close"])
    assert perception["accuracy"] == 0.0 and perception["errors"] == []
