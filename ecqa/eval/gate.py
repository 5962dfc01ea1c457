"""The accuracy gate: floors on a report's metrics (``ecqa eval --floors FILE.yaml``).

A floors file is a YAML mapping of metric to floor, each floor in [0, 1]:

    exact_match: 0.90                  # over every question
    exact_match.human_test: 0.85       # METRIC.SPLIT
    exact_match.family.small_state: 0.8  # METRIC.family.FAMILY (and METRIC.group.GROUP)
    valid: 1.0
    perception: 0.97                   # perception accuracy (and perception.SPLIT)

METRIC is one of the report's: exact_match, valid, step_precision, step_recall, step_f1,
target_accuracy. The keys are checked against the data before the model answers anything: a key
naming a split, family or group the data has not, or a floor outside [0, 1], is a
:class:`~ecqa.eval.data.DataError` (exit 2). Then every floor must hold (exit 0) or the report
lists those under (exit 1).
"""

from __future__ import annotations

import difflib
from pathlib import Path
from typing import Any

import yaml

from ecqa.config import StrictLoader
from ecqa.io import DataError

PARSE_METRICS = ("exact_match", "valid", "step_precision", "step_recall", "step_f1", "target_accuracy")


def load_floors(path: str | Path) -> dict[str, float]:
    """The floors of a YAML file, checked for shape and range (not yet against the data)."""

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such floors file")
    try:
        floors = yaml.load(path.read_text(encoding="utf-8"), Loader=StrictLoader)  # noqa: S506 - a SafeLoader
    except UnicodeDecodeError as e:
        raise DataError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    except yaml.YAMLError as e:  # a duplicate key too
        raise DataError(f"{path}: not a floors file: {' '.join(str(e).split())}") from None
    if not isinstance(floors, dict) or not floors:
        raise DataError(f"{path}: a mapping of metric to floor (exact_match: 0.9), not {type(floors).__name__}")
    for key, floor in floors.items():
        if not isinstance(key, str):
            raise DataError(f"{path}: key {key!r} is not a metric name")
        if isinstance(floor, bool) or not isinstance(floor, (int, float)) or not 0 <= floor <= 1:
            raise DataError(f"{path}: {key}: the floor {floor!r} is not a number in [0, 1] (rates are fractions: 0.9)")
    return {k: float(v) for k, v in floors.items()}


def known_metrics(parse_rows: list[dict], perc_rows: list[dict]) -> set[str]:
    """Every key a floors file may name for this data."""
    keys: set[str] = set()
    if parse_rows:
        scopes = [""]
        scopes += sorted({f".{r['split']}" for r in parse_rows})
        scopes += sorted({f".family.{r['family']}" for r in parse_rows})
        scopes += sorted({f".group.{r['group']}" for r in parse_rows})
        keys |= {m + s for m in PARSE_METRICS for s in scopes}
    if perc_rows:
        keys |= {"perception", *(f"perception.{r['split']}" for r in perc_rows)}
    return keys


def check_floors(floors: dict[str, float], parse_rows: list[dict], perc_rows: list[dict], where: str) -> None:
    """Every key names a metric this data has (else a DataError that suggests the nearest ones)."""
    known = known_metrics(parse_rows, perc_rows)
    for key in floors:
        if key not in known:
            near = difflib.get_close_matches(key, sorted(known), n=3)
            hint = f"; did you mean {', '.join(near)}?" if near else \
                f"; keys are METRIC, METRIC.SPLIT, METRIC.family.FAMILY, METRIC.group.GROUP with METRIC one of " \
                f"{', '.join(PARSE_METRICS)}, or perception[.SPLIT]"
            raise DataError(f"{where}: unknown metric {key!r} for this data{hint}")


def measured(result: dict[str, Any]) -> dict[str, float]:
    """Every metric of a report under its floors-file key."""
    out: dict[str, float] = {}
    parse, perc = result.get("parse"), result.get("perception")
    if parse:
        for m in PARSE_METRICS:
            out[m] = parse["overall"][m]
            out.update({f"{m}.{split}": v[m] for split, v in parse["by_split"].items()})
            out.update({f"{m}.family.{fam}": v[m] for fam, v in parse["by_family"].items()})
            out.update({f"{m}.group.{g}": v[m] for g, v in parse["by_group"].items()})
    if perc:
        out["perception"] = perc["accuracy"]
        out.update({f"perception.{split}": v["accuracy"] for split, v in perc["by_split"].items()})
    return out


def gate(result: dict[str, Any], floors: dict[str, float]) -> dict[str, Any]:
    """``{"passed", "floors": [{"metric", "measured", "floor", "passed"}, ...]}``, in the file's order."""
    got = measured(result)
    rows = [{"metric": k, "measured": got[k], "floor": floor, "passed": got[k] >= floor} for k, floor in floors.items()]
    return {"passed": all(r["passed"] for r in rows), "floors": rows}


def format_gate(verdict: dict[str, Any]) -> str:
    """A table of the floors not held, or one line saying all held."""
    under = [r for r in verdict["floors"] if not r["passed"]]
    if not under:
        return f"gate: all {len(verdict['floors'])} floors hold"
    width = max(len("metric"), *(len(r["metric"]) for r in under))
    lines = [f"gate: {len(under)} of {len(verdict['floors'])} floors not held",
             f"  {'metric':<{width}}  measured  floor", f"  {'-' * width}  --------  -----"]
    lines += [f"  {r['metric']:<{width}}  {100 * r['measured']:7.1f}%  {100 * r['floor']:4.1f}%" for r in under]
    return "\n".join(lines)
