"""What changed between two evaluations (``ecqa eval diff OLD NEW``): the questions that went
right -> wrong (regressed) and wrong -> right (fixed), counted per split and family, each with
its gold and both answers.

OLD and NEW are eval.json files or the report directories that hold them. Rows are matched by
id (a row of a question file without an id is known by its question text, see
``ecqa.eval.data``); a row in one report only is listed as such, never dropped, and a row whose
gold changed between the two is listed apart (relabelled, it is neither regressed nor fixed).
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Any

from ecqa.io import DataError

# (task, the row field that says right or wrong, what a row's text is)
TASKS = (("parse", "exact", "question"), ("perception", "correct", "attribute"))


def load_report(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    file = path / "eval.json" if path.is_dir() else path
    if not file.is_file():
        raise FileNotFoundError(f"{path}: no eval.json (an `ecqa eval` report directory or its eval.json)")
    try:
        report = json.loads(file.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise DataError(f"{file}: not JSON: {e}") from None
    if not isinstance(report, dict) or not any(isinstance(report.get(t), dict) for t, _, _ in TASKS):
        raise DataError(f"{file}: not an `ecqa eval` report (no parse or perception section)")
    for task, _, _ in TASKS:
        if isinstance(report.get(task), dict) and "rows" not in report[task]:
            raise DataError(f"{file}: its {task} section has no per-question rows (written before ecqa eval "
                            "kept them): evaluate the model again")
        rows = report[task].get("rows") if isinstance(report.get(task), dict) else []
        if not isinstance(rows, list) or not all(isinstance(r, dict) and "id" in r for r in rows):
            raise DataError(f"{file}: its {task} rows are not a list of per-question objects with an 'id'; "
                            "not an `ecqa eval` report")
    report["_file"] = str(file)
    return report


def _entry(task: str, old: dict | None, new: dict | None) -> dict[str, Any]:
    row = new or old
    text = row["question"] if task == "parse" else f"{row['attribute']} of {row['object']}"
    return {"id": row["id"], "task": task, "split": row["split"], "family": row.get("family", "perception"),
            "question": text, "gold": row["gold"], "old": None if old is None else old["predicted"],
            "new": None if new is None else new["predicted"]}


def diff(old: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """``{"regressed", "fixed", "only_old", "only_new", "gold_changed"}`` (entries: id, task, split,
    family, question, gold, old and new answers), ``"counts"`` per split and family, and the
    number of rows compared and still wrong."""
    out: dict[str, Any] = {k: [] for k in ("regressed", "fixed", "only_old", "only_new", "gold_changed")}
    compared = still_wrong = 0
    for task, ok, _ in TASKS:
        a = {r["id"]: r for r in (old.get(task) or {}).get("rows", [])}
        b = {r["id"]: r for r in (new.get(task) or {}).get("rows", [])}
        for rid in a.keys() - b.keys():
            out["only_old"].append(_entry(task, a[rid], None))
        for rid in b.keys() - a.keys():
            out["only_new"].append(_entry(task, None, b[rid]))
        for rid in a.keys() & b.keys():
            compared += 1
            ra, rb = a[rid], b[rid]
            if ra["gold"] != rb["gold"]:  # relabelled: not the model's change, so neither regressed nor fixed
                out["gold_changed"].append({**_entry(task, ra, rb), "old_gold": ra["gold"]})
            elif ra[ok] and not rb[ok]:
                out["regressed"].append(_entry(task, ra, rb))
            elif rb[ok] and not ra[ok]:
                out["fixed"].append(_entry(task, ra, rb))
            elif not ra[ok]:
                still_wrong += 1
    for rows in out.values():
        rows.sort(key=lambda e: (e["task"], e["split"], e["family"], str(e["id"])))
    out["counts"] = {kind: {"total": len(out[kind]),
                            "by_split": dict(sorted(Counter(e["split"] for e in out[kind]).items())),
                            "by_family": dict(sorted(Counter(e["family"] for e in out[kind]).items()))}
                     for kind in ("regressed", "fixed")}
    out["compared"], out["still_wrong"] = compared, still_wrong
    out["old"], out["new"] = _side(old), _side(new)
    return out


def _side(report: dict[str, Any]) -> dict[str, Any]:
    parse = report.get("parse") or {}
    return {"file": report.get("_file"), "model": report.get("model"),
            "exact_match": (parse.get("overall") or {}).get("exact_match")}


def summary_json(d: dict[str, Any]) -> dict[str, Any]:
    """What ``--json`` prints: the ids of each kind, the counts, and every entry."""
    return {"regressed": [e["id"] for e in d["regressed"]], "fixed": [e["id"] for e in d["fixed"]],
            "only_old": [e["id"] for e in d["only_old"]], "only_new": [e["id"] for e in d["only_new"]],
            "gold_changed": [e["id"] for e in d["gold_changed"]], "counts": d["counts"],
            "compared": d["compared"], "still_wrong": d["still_wrong"], "old": d["old"], "new": d["new"],
            "entries": {k: d[k] for k in ("regressed", "fixed", "only_old", "only_new", "gold_changed")}}


def format_diff(d: dict[str, Any]) -> str:
    def pct(side):
        return "" if side["exact_match"] is None else f" (exact {100 * side['exact_match']:.1f}%)"

    lines = [f"old: {d['old']['model']}{pct(d['old'])}", f"new: {d['new']['model']}{pct(d['new'])}",
             f"{d['compared']} rows in both: {len(d['regressed'])} regressed, {len(d['fixed'])} fixed, "
             f"{d['still_wrong']} wrong in both"]
    for kind in ("regressed", "fixed"):
        c = d["counts"][kind]
        if c["total"]:
            lines.append(f"{kind} by split: " + ", ".join(f"{k} {n}" for k, n in c["by_split"].items()))
            lines.append(f"{kind} by family: " + ", ".join(f"{k} {n}" for k, n in c["by_family"].items()))
    titles = {"regressed": "Regressed (right -> wrong)", "fixed": "Fixed (wrong -> right)",
              "only_old": "Only in the old report", "only_new": "Only in the new report",
              "gold_changed": "Gold changed (relabelled: neither regressed nor fixed)"}
    for kind, title in titles.items():
        if not d[kind]:
            continue
        lines += ["", f"{title}: {len(d[kind])}"]
        for e in d[kind]:
            lines.append(f"  [{e['split']}/{e['family']}] {e['id']}: {e['question']}")
            if kind == "gold_changed":
                lines.append(f"      gold {e['old_gold']!r} -> {e['gold']!r}")
            else:
                lines.append(f"      gold {e['gold']!r}")
            if e["old"] is not None:
                lines.append(f"      old  {e['old']!r}")
            if e["new"] is not None:
                lines.append(f"      new  {e['new']!r}")
    return "\n".join(lines)
