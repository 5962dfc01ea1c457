"""Reports of an evaluation: eval.json (the numbers), eval.md (for people) and PNG charts.

``result`` is ``{"model": str, "parse": score_parse(...) or None, "perception": score_perception(...) or None,
"meta": {...}}``. matplotlib is imported inside the plotting functions only: it comes with the ``train`` extra,
and scoring and the markdown report must work without it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from ecqa.eval import HELD_OUT_SPLITS
from ecqa.io import atomic_savefig, atomic_write_text

PARSE_COLUMNS = (("n", "n"), ("exact_match", "exact"), ("valid", "valid"), ("step_precision", "step P"),
                 ("step_recall", "step R"), ("step_f1", "step F1"), ("target_accuracy", "target"))
PERCEPTION_GOLD = ("remote", "close")
PERCEPTION_PRED = ("remote", "close", "other")
EXAMPLES_SHOWN = 10  # failure examples in eval.md; eval.json keeps all that the scorer kept


# ---------------------------------------------------------------------------------------
# Markdown.
# ---------------------------------------------------------------------------------------
def _cell(value: Any) -> str:
    """A table cell: rates as percentages, text with pipes and line breaks escaped so the row stays one row."""
    if isinstance(value, float):
        return f"{100 * value:.1f}"
    text = str(value)
    if text == "":
        return "(empty)"
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("\r", "\\r").replace("\n", "\\n")


def _table(header: list[str], rows: list[list[Any]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(_cell(v) for v in row) + " |" for row in rows]
    return lines


def _metric_row(name: str, metrics: dict[str, Any]) -> list[Any]:
    return [name, *(metrics[key] for key, _ in PARSE_COLUMNS)]


def _parse_section(parse: dict[str, Any]) -> list[str]:
    header = ["", *(label for _, label in PARSE_COLUMNS)]
    lines = ["## Question -> pattern", "",
             "Rates in %. exact: the canonical pattern equals the gold one; valid: it parses; step P/R/F1: "
             "nodes (level, name, qualifiers) matched as multisets, micro-averaged; target: the last step "
             "matches, perception aside.", ""]
    rows = [_metric_row("**overall**", parse["overall"])]
    rows += [_metric_row(split, m) for split, m in parse["by_split"].items()]
    lines += _table(header, rows)
    lines += ["", f"Invalid predictions: {parse['invalid_examples']} of {parse['n']}.", "", "### By group", ""]
    lines += _table(header, [_metric_row(g, m) for g, m in parse["by_group"].items()])
    # Worst first: the families that need work are the first thing one reads.
    families = sorted(parse["by_family"].items(), key=lambda kv: (kv[1]["exact_match"], kv[0]))
    lines += ["", "### By family (worst exact match first)", ""]
    lines += _table(["family", "group", *(label for _, label in PARSE_COLUMNS)],
                    [[fam, m["group"], *(m[key] for key, _ in PARSE_COLUMNS)] for fam, m in families])
    errors = parse["errors"][:EXAMPLES_SHOWN]  # none of a held-out split (ecqa.eval.score)
    held = [s for s in parse["by_split"] if s in HELD_OUT_SPLITS]
    if errors:
        failures = sum(m["n"] - round(m["exact_match"] * m["n"])  # exact_match is k / n
                       for s, m in parse["by_split"].items() if s not in HELD_OUT_SPLITS)
        lines += ["", f"### Failures (first {len(errors)} of {failures}"
                  + (f"; none of {', '.join(held)}: held out, scored only to report" if held else "") + ")", ""]
        lines += _table(["id", "family", "split", "question", "gold", "predicted", "reason"],
                        [[e["id"], e["family"], e["split"], e["question"], e["gold"], e["predicted"], e["reason"]]
                         for e in errors])
    return lines


def _perception_section(perc: dict[str, Any]) -> list[str]:
    lines = ["## Perception class", ""]
    rows = [["**overall**", perc["n"], perc["accuracy"]]]
    rows += [[split, m["n"], m["accuracy"]] for split, m in perc["by_split"].items()]
    lines += _table(["", "n", "accuracy (%)"], rows)
    lines += ["", "Confusion (rows: gold, columns: predicted):", ""]
    conf = perc["confusion"]
    lines += _table(["gold \\ predicted", *PERCEPTION_PRED],
                    [[g, *(conf.get(g, {}).get(p, 0) for p in PERCEPTION_PRED)] for g in PERCEPTION_GOLD])
    errors = perc["errors"][:EXAMPLES_SHOWN]  # none of a held-out split (ecqa.eval.score)
    if errors:
        lines += ["", f"### Failures (first {len(errors)})", ""]
        lines += _table(["id", "split", "attribute", "object", "gold", "predicted"],
                        [[e["id"], e["split"], e["attribute"], e["object"], e["gold"], e["predicted"]]
                         for e in errors])
    return lines


def _confidence_section(conf: dict[str, Any]) -> list[str]:
    lines = ["## Confidence", "",
             "How well each answer's confidence (ecqa.confidence) tells the right answers from the wrong: the ROC "
             "area, the expected calibration error (ECE), and the accuracy of the 80% most confident answers.", ""]
    header = ["set", "n", "accuracy", "ROC area", "ECE", "accuracy of the 80% most confident", "mean confidence"]
    rows = [[name, m["n"], m["accuracy"], m["roc_auc"], m["ece"], m["accuracy_at_80"], m["mean_confidence"]]
            for name, m in [*((f"pooled: {k}", v) for k, v in conf["pooled"].items()), *conf["by_split"].items()]]
    return lines + _table(header, rows)


def format_markdown(result: dict[str, Any]) -> str:
    """eval.md: headline per split, per group, per family (worst first), perception, failure examples."""
    lines = [f"# Evaluation of {result.get('model', '(unnamed model)')}", ""]
    meta = result.get("meta") or {}
    for key in sorted(meta):
        value = meta[key]
        shown = value if isinstance(value, str) else json.dumps(value, sort_keys=True)
        lines.append(f"- {key}: {shown}")
    if meta:
        lines.append("")
    sections = []
    if result.get("parse") is not None:
        sections.append(_parse_section(result["parse"]))
    if result.get("perception") is not None:
        sections.append(_perception_section(result["perception"]))
    if result.get("confidence") and result["confidence"]["n"]:
        sections.append(_confidence_section(result["confidence"]))
    if not sections:
        sections.append(["Nothing was scored."])
    for section in sections:
        lines += section + [""]
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------
# Charts.
# ---------------------------------------------------------------------------------------
def _new_figure(width: float, height: float):
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError as e:
        raise ImportError("the eval charts need matplotlib (pip install 'ecqa[train]')") from e
    # A Figure with its own Agg canvas, not pyplot: no global state, no GUI backend, nothing to close.
    fig = Figure(figsize=(width, height), dpi=100)
    FigureCanvasAgg(fig)
    return fig


def _save_png(fig, path: str | Path) -> None:
    atomic_savefig(fig, path, bbox_inches="tight")


def _section(result: dict[str, Any], name: str) -> dict[str, Any]:
    section = result.get(name)
    if section is None:
        raise ValueError(f"the result has no {name!r} section to plot")
    return section


def plot_family_accuracy(result: dict[str, Any], path: str | Path) -> None:
    """Horizontal bars of exact match per family, worst at the top, one colour per group."""
    by_family = _section(result, "parse")["by_family"]
    families = sorted(by_family, key=lambda f: (by_family[f]["exact_match"], f), reverse=True)  # barh draws bottom up
    groups = sorted({by_family[f]["group"] for f in families})
    fig = _new_figure(8, 1.2 + 0.28 * len(families))
    ax = fig.add_subplot()
    colors = {g: f"C{i % 10}" for i, g in enumerate(groups)}  # the default cycle: tab10
    values = [by_family[f]["exact_match"] for f in families]
    ax.barh(range(len(families)), values, color=[colors[by_family[f]["group"]] for f in families])
    for y, v in enumerate(values):
        ax.text(min(v, 1.0) + 0.01, y, f"{100 * v:.0f}%", va="center", fontsize=7)
    ax.set_yticks(range(len(families)), families, fontsize=8)
    ax.set_xlim(0, 1.1)
    ax.set_xlabel("exact match")
    ax.set_title(f"exact match per family: {result.get('model', '')}")
    from matplotlib.patches import Patch  # importable: _new_figure has checked matplotlib

    # Outside the axes, so it never hides a bar.
    ax.legend(handles=[Patch(color=colors[g], label=g) for g in groups], title="group", fontsize=7,
              loc="upper left", bbox_to_anchor=(1.01, 1))
    _save_png(fig, path)


def plot_perception_confusion(result: dict[str, Any], path: str | Path) -> None:
    """2x3 heatmap: gold remote/close against predicted remote/close/other, counts written in the cells."""
    perc = _section(result, "perception")
    conf = perc["confusion"]
    counts = [[conf.get(g, {}).get(p, 0) for p in PERCEPTION_PRED] for g in PERCEPTION_GOLD]
    top = max(max(row) for row in counts) or 1
    fig = _new_figure(5, 3)
    ax = fig.add_subplot()
    ax.imshow(counts, cmap="Blues", vmin=0, vmax=top)
    for i, row in enumerate(counts):
        for j, count in enumerate(row):
            # White text on the dark cells, black on the light ones.
            ax.text(j, i, str(count), ha="center", va="center", color="white" if count > top / 2 else "black")
    ax.set_xticks(range(len(PERCEPTION_PRED)), PERCEPTION_PRED)
    ax.set_yticks(range(len(PERCEPTION_GOLD)), PERCEPTION_GOLD)
    ax.set_xlabel("predicted")
    ax.set_ylabel("gold")
    ax.set_title(f"perception class: accuracy {100 * perc['accuracy']:.1f}% of {perc['n']}")
    _save_png(fig, path)


def plot_coverage_accuracy(result: dict[str, Any], path: str | Path) -> None:
    """The accuracy of the answers kept against the share kept, most confident first: one line
    per pool (held-out, tuned), the 80% mark drawn."""
    conf = _section(result, "confidence")
    fig = _new_figure(5.5, 3.5)
    ax = fig.add_subplot()
    for pool, curve in conf["curves"].items():
        m = conf["pooled"][pool]
        ax.plot([k for k, _ in curve], [a for _, a in curve],
                label=f"{pool.replace('_', '-')} (n={m['n']}, ROC area {m['roc_auc']})")
    ax.axvline(0.8, color="grey", linestyle=":", linewidth=1)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("share of answers kept (most confident first)")
    ax.set_ylabel("accuracy of those kept")
    ax.set_title(f"coverage and accuracy: {result.get('model', '')}", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    _save_png(fig, path)


# ---------------------------------------------------------------------------------------
# All of it.
# ---------------------------------------------------------------------------------------
def write_report(result: dict[str, Any], out_dir: str | Path) -> dict[str, Path]:
    """Write eval.json, eval.md and the charts of the sections present into ``out_dir``; each file atomically.

    Returns the paths written under the keys ``json``, ``markdown``, ``family_accuracy``,
    ``perception_confusion`` and ``coverage_accuracy`` (the last three only when their section is there).
    """
    out = Path(out_dir)
    paths = {"json": out / "eval.json", "markdown": out / "eval.md"}
    atomic_write_text(paths["json"], json.dumps(result, indent=2, sort_keys=True) + "\n")
    atomic_write_text(paths["markdown"], format_markdown(result))
    if result.get("parse") is not None:
        paths["family_accuracy"] = out / "family_accuracy.png"
        plot_family_accuracy(result, paths["family_accuracy"])
    if result.get("perception") is not None:
        paths["perception_confusion"] = out / "perception_confusion.png"
        plot_perception_confusion(result, paths["perception_confusion"])
    if result.get("confidence") and result["confidence"]["curves"]:
        paths["coverage_accuracy"] = out / "coverage_accuracy.png"
        plot_coverage_accuracy(result, paths["coverage_accuracy"])
    return paths
