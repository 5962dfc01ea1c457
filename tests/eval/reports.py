"""Reports made by the real scorer from chosen answers: the inputs of the gate, diff and JUnit tests."""

from __future__ import annotations

from conftest import REPO

from ecqa.eval.data import load_rows
from ecqa.eval.score import score_parse, score_perception

REGRESSION = REPO / "data/eval/regression.jsonl"


def rows(n: int = 40) -> tuple[list[dict], list[dict]]:
    parse_rows, perc_rows, _ = load_rows(REGRESSION)
    return parse_rows[:n], perc_rows[:n // 2]


def report(wrong: set[int], perc_wrong: set[int] = frozenset(), n: int = 40, model: str = "m") -> dict:
    """A report whose answers are gold except at the indices in ``wrong`` (a valid wrong pattern
    at even ones, text that is no pattern at odd ones) and ``perc_wrong``."""
    parse_rows, perc_rows = rows(n)
    answers = [r["pattern"] if i not in wrong else ("V3 wrong > A thing" if i % 2 == 0 else "no pattern")
               for i, r in enumerate(parse_rows)]
    classes = [r["perception"] if i not in perc_wrong else ("close" if r["perception"] == "remote" else "remote")
               for i, r in enumerate(perc_rows)]
    return {"model": model, "parse": score_parse(parse_rows, answers),
            "perception": score_perception(perc_rows, classes), "meta": {}}
