"""Scores for the model's two tasks: question -> standard pattern, and (attribute, object) -> perception class.

Pure Python on purpose: the scores are computed from text that any engine produced (transformers, llama.cpp,
a server log), so nothing here imports torch or an engine.

A prediction is judged as the server would judge it: surrounding whitespace is stripped and the rest must parse
with :func:`ecqa.pattern.parse`. The parser is strict about the spacing inside a pattern (exactly one space around
" > "), so a prediction with a doubled inner space is invalid, not a near miss.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from ecqa.confidence import coverage_curve, measures
from ecqa.eval import HELD_OUT_SPLITS
from ecqa.pattern import PERCEPTIONS, Attribute, Pattern, PatternError, parse

PARSE_KEYS = ("id", "question", "pattern", "family", "group", "split")
PERCEPTION_KEYS = ("id", "attribute", "object", "perception", "split")
PERCEPTION_LABELS = (*PERCEPTIONS, "other")  # the columns of the confusion table
MAX_ERRORS = 50  # failure examples kept: enough to read, small enough for eval.json
# (none of a held-out split: HELD_OUT_SPLITS are scored only to report, and nobody reads their misses)

StepKey = tuple[int, str, tuple[str, ...]]


# ---------------------------------------------------------------------------------------
# Input checks shared by both tasks.
# ---------------------------------------------------------------------------------------
def _check_inputs(rows: Sequence[dict], predictions: Sequence[str], keys: tuple[str, ...], task: str) -> None:
    if len(rows) != len(predictions):
        raise ValueError(f"{task}: {len(rows)} rows but {len(predictions)} predictions; they must pair one to one")
    if not rows:
        raise ValueError(f"{task}: no rows to score")
    for i, (row, pred) in enumerate(zip(rows, predictions)):
        if not isinstance(row, dict):
            raise ValueError(f"{task}: row {i} is a {type(row).__name__}, not a dict")
        missing = [k for k in keys if k not in row]
        if missing:
            raise ValueError(f"{task}: row {i} (id {row.get('id')!r}) lacks required keys {missing}")
        # Grouping keys become JSON object keys and are sorted: they must be strings.
        for k in ("family", "group", "split"):
            if k in keys and not isinstance(row[k], str):
                raise ValueError(f"{task}: row {i} (id {row['id']!r}): {k} must be a string, not {row[k]!r}")
        if not isinstance(pred, str):
            raise TypeError(f"{task}: prediction {i} (id {row['id']!r}) is a {type(pred).__name__}, not text")


def _rate(num: int, den: int) -> float:
    # An empty denominator (no predicted steps at all) scores 0: nothing right was predicted.
    return num / den if den else 0.0


def _grouped(rows: Sequence[dict], items: Sequence[Any], key: str,
             metrics: Callable[[list[Any]], dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """``metrics`` of the items of each value of ``rows[i][key]``, in sorted key order."""
    groups: dict[str, list[Any]] = defaultdict(list)
    for row, item in zip(rows, items):
        groups[row[key]].append(item)
    return {k: metrics(groups[k]) for k in sorted(groups)}


# ---------------------------------------------------------------------------------------
# Parsing: question -> pattern.
# ---------------------------------------------------------------------------------------
@dataclass
class _Verdict:
    """One prediction judged against its gold pattern."""

    gold_steps: Counter[StepKey]
    pred_steps: Counter[StepKey] = field(default_factory=Counter)  # empty when the prediction is invalid
    valid: bool = False
    exact: bool = False
    target_ok: bool = False
    error: PatternError | None = None


def _steps(p: Pattern) -> Counter[StepKey]:
    return Counter((n.level, n.name, tuple(n.qualifiers)) for n in p.steps)


def _target_key(p: Pattern) -> tuple:
    # Perception is not part of the text form the model writes, so it never counts here.
    t = p.target
    if isinstance(t, Attribute):
        return ("attribute", t.name)
    return ("query", t.level, t.relation)


def _parse_gold(i: int, row: dict) -> Pattern:
    try:
        return parse(row["pattern"])
    except (PatternError, TypeError) as e:
        raise ValueError(f"parse: row {i} (id {row['id']!r}) has an invalid gold pattern: {e}") from None


def _judge(gold: Pattern, text: str) -> _Verdict:
    verdict = _Verdict(gold_steps=_steps(gold))
    try:
        pred = parse(text.strip())
    except PatternError as e:
        verdict.error = e
        return verdict
    verdict.valid = True
    verdict.pred_steps = _steps(pred)
    # Canonical text forms: equal exactly when the patterns are equal, perception aside.
    verdict.exact = pred.to_text() == gold.to_text()
    verdict.target_ok = _target_key(pred) == _target_key(gold)
    return verdict


def _parse_metrics(verdicts: list[_Verdict]) -> dict[str, Any]:
    """Rates over a set of verdicts; step scores are micro-averaged (pooled over all steps)."""
    n = len(verdicts)
    hits = sum(sum((v.pred_steps & v.gold_steps).values()) for v in verdicts)  # multiset intersection
    n_pred = sum(v.pred_steps.total() for v in verdicts)
    n_gold = sum(v.gold_steps.total() for v in verdicts)
    precision, recall = _rate(hits, n_pred), _rate(hits, n_gold)
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {
        "n": n,
        "exact_match": _rate(sum(v.exact for v in verdicts), n),
        "valid": _rate(sum(v.valid for v in verdicts), n),
        "step_precision": precision,
        "step_recall": recall,
        "step_f1": f1,
        "target_accuracy": _rate(sum(v.target_ok for v in verdicts), n),
    }


def _family_groups(rows: Sequence[dict]) -> dict[str, str]:
    groups: dict[str, set[str]] = defaultdict(set)
    for row in rows:
        groups[row["family"]].add(row["group"])
    # A family belongs to one group in the generator; join them if a hand-made set says otherwise.
    return {fam: "+".join(sorted(g)) for fam, g in groups.items()}


def _parse_errors(rows: Sequence[dict], predictions: Sequence[str], verdicts: list[_Verdict]) -> list[dict]:
    errors = []
    for row, pred, v in zip(rows, predictions, verdicts):
        if v.exact or row["split"] in HELD_OUT_SPLITS:
            continue
        if v.error is not None:
            reason = f"invalid: column {v.error.position + 1}: {v.error.message}"
        else:
            reason = "mismatch"
        errors.append({"id": row["id"], "question": row["question"], "gold": row["pattern"], "predicted": pred,
                       "family": row["family"], "split": row["split"], "reason": reason})
        if len(errors) == MAX_ERRORS:
            break
    return errors


def _parse_rows(rows: Sequence[dict], predictions: Sequence[str], verdicts: list[_Verdict]) -> list[dict]:
    # every question's verdict: what `ecqa eval diff` compares and `--junit` writes, one case each
    return [{"id": row["id"], "split": row["split"], "family": row["family"], "question": row["question"],
             "gold": row["pattern"], "predicted": pred, "exact": v.exact, "valid": v.valid}
            for row, pred, v in zip(rows, predictions, verdicts)]


def score_parse(rows: list[dict], predictions: list[str]) -> dict[str, Any]:
    """Score predicted pattern texts against gold rows (as in ``data/eval/regression.jsonl``).

    Returns ``{"n", "invalid_examples", "overall", "by_split", "by_family", "by_group", "errors", "rows"}``:
    each metrics dict has ``n``, ``exact_match``, ``valid``, ``step_precision``, ``step_recall``, ``step_f1``
    and ``target_accuracy``; ``by_family`` entries also carry the family's ``group``; ``rows`` has one
    verdict per question (id, split, family, question, gold, predicted, exact, valid).
    """
    _check_inputs(rows, predictions, PARSE_KEYS, "parse")
    golds = [_parse_gold(i, row) for i, row in enumerate(rows)]
    verdicts = [_judge(gold, pred) for gold, pred in zip(golds, predictions)]
    by_family = _grouped(rows, verdicts, "family", _parse_metrics)
    for fam, group in _family_groups(rows).items():
        by_family[fam]["group"] = group
    return {
        "n": len(rows),
        "invalid_examples": sum(not v.valid for v in verdicts),
        "overall": _parse_metrics(verdicts),
        "by_split": _grouped(rows, verdicts, "split", _parse_metrics),
        "by_family": by_family,
        "by_group": _grouped(rows, verdicts, "group", _parse_metrics),
        "errors": _parse_errors(rows, predictions, verdicts),
        "rows": _parse_rows(rows, predictions, verdicts),
    }


# ---------------------------------------------------------------------------------------
# Perception: (attribute, object) -> remote | close.
# ---------------------------------------------------------------------------------------
def _label(prediction: str) -> str:
    norm = prediction.strip().lower()
    return norm if norm in PERCEPTIONS else "other"


def _accuracy(pairs: list[tuple[str, str]]) -> dict[str, Any]:
    return {"n": len(pairs), "accuracy": _rate(sum(g == p for g, p in pairs), len(pairs))}


def score_perception(rows: list[dict], predictions: list[str]) -> dict[str, Any]:
    """Score predicted perception classes against gold rows (as in ``DIR/perception/*.jsonl``).

    Returns ``{"n", "accuracy", "by_split", "confusion", "errors", "rows"}``: ``by_split`` maps a split to
    ``{"n", "accuracy"}``; ``confusion[gold][pred]`` counts, with gold in remote/close and pred in
    remote/close/other (anything that is not one of the two classes after ``strip().lower()``);
    ``rows`` has one verdict per pair (id, split, attribute, object, gold, predicted, correct).
    """
    _check_inputs(rows, predictions, PERCEPTION_KEYS, "perception")
    for i, row in enumerate(rows):
        if row["perception"] not in PERCEPTIONS:
            raise ValueError(f"perception: row {i} (id {row['id']!r}) has gold {row['perception']!r}, "
                             f"not one of {list(PERCEPTIONS)}")
    pairs = [(row["perception"], _label(pred)) for row, pred in zip(rows, predictions)]
    # Every cell is present, zeros included, so the table and the heatmap always have their full shape.
    confusion = {g: dict.fromkeys(PERCEPTION_LABELS, 0) for g in sorted(PERCEPTIONS)}
    for gold, pred in pairs:
        confusion[gold][pred] += 1
    errors = [{"id": row["id"], "attribute": row["attribute"], "object": row["object"], "gold": gold,
               "predicted": raw, "split": row["split"]}
              for row, raw, (gold, pred) in zip(rows, predictions, pairs)
              if gold != pred and row["split"] not in HELD_OUT_SPLITS][:MAX_ERRORS]
    return {
        **_accuracy(pairs),
        "by_split": _grouped(rows, pairs, "split", _accuracy),
        "confusion": confusion,
        "errors": errors,
        "rows": [{"id": row["id"], "split": row["split"], "attribute": row["attribute"], "object": row["object"],
                  "gold": gold, "predicted": raw, "correct": gold == pred}
                 for row, raw, (gold, pred) in zip(rows, predictions, pairs)],
    }


# ---------------------------------------------------------------------------------------
# Confidence: how well each answer's confidence tells the right answers from the wrong.
# ---------------------------------------------------------------------------------------
def score_confidence(verdicts: Sequence[dict], confidences: Sequence[float | None]) -> dict[str, Any]:
    """``ecqa.confidence.measures`` of the answers' confidences against their verdicts (the
    ``rows`` of :func:`score_parse`), by split and pooled over the held-out splits
    (``held_out``: the questions nobody tunes to, what a confidence must be judged on) and over
    the others (``tuned``), with the coverage-accuracy curve of each pool (100 points at most).
    Answers without a confidence are left out, and counted."""

    if len(verdicts) != len(confidences):
        raise ValueError(f"confidence: {len(verdicts)} verdicts but {len(confidences)} confidences")
    pairs = [(v, c) for v, c in zip(verdicts, confidences) if c is not None]
    out: dict[str, Any] = {"n": len(pairs), "without": len(verdicts) - len(pairs), "by_split": {}, "pooled": {},
                           "curves": {}}
    if not pairs:
        return out
    out["by_split"] = _grouped([v for v, _ in pairs], pairs, "split",
                               lambda ps: measures([c for _, c in ps], [v["exact"] for v, _ in ps]))
    for pool, keep in (("held_out", lambda s: s in HELD_OUT_SPLITS), ("tuned", lambda s: s not in HELD_OUT_SPLITS)):
        members = [(v, c) for v, c in pairs if keep(v["split"])]
        if members:
            conf, right = [c for _, c in members], [v["exact"] for v, _ in members]
            out["pooled"][pool] = measures(conf, right)
            curve = coverage_curve(conf, right)
            step = max(1, len(curve) // 100)
            out["curves"][pool] = [[round(k, 4), round(a, 4)] for k, a in curve[step - 1::step]]
    return out
