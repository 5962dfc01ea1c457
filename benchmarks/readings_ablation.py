"""What each reading is worth, as served: exact match with all the readings, with none, and with
each one left off, per split (``ecqa.readings``; the table of docs/pattern-readings.md).

    python benchmarks/readings_ablation.py --model checkpoints/demo/export/ecqa-Q8_0.gguf \\
        --data data/eval/regression.jsonl data/eval/human.jsonl data/eval/real.jsonl \\
        --splits test human_test real_test human_dev real_dev

Exact, not a sample, and cheap. Decoding is greedy, and a reading changes an answer only by a fix
it makes: a question that no reading fixes with all of them on gets the same answer under any
choice of them (every reading that fired there failed to redo it, and fails the same way with
fewer beside it); and with one reading off, only the answers that reading fixed can change. So
the questions are decoded once with all the readings, then again only where it can matter: those
any reading fixed (with none), those each reading fixed (with it off).

Prints counts only, never a question: the held-out splits (``human_test``, ``real_test``) are
scored to report, not searched for misses. Writes benchmarks/results/readings_ablation.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections import Counter
from pathlib import Path

from tqdm import tqdm

from ecqa.eval.data import load_rows
from ecqa.eval.score import score_parse
from ecqa.inference.llama import LlamaModel
from ecqa.io import atomic_write_text
from ecqa.prompts import parse_messages
from ecqa.readings import NAMES, select

DEFAULT_OUT = Path("benchmarks/results/readings_ablation.json")
HELD_OUT = ("human_test", "real_test")  # the human-written and the real test splits: what decides


def _right(rows: list[dict], predictions: list[str]) -> dict[str, int]:
    """Exact answers per split, and over the held-out splits together."""
    verdicts = score_parse(rows, predictions)["rows"]
    right = Counter(r["split"] for r in verdicts if r["exact"])
    right["held-out"] = sum(right[s] for s in HELD_OUT)
    return dict(right)


def answers(gen: LlamaModel, rows: list[dict], progress: bool = True) -> tuple[list[list[str]], dict[str, list[str]]]:
    """(the fixes made in each answer with all the readings, the answers by choice of readings:
    "all", "none" and each "-NAME"), decoding again only the questions the readings left off fixed."""

    def answer(i: int) -> str:
        return gen.complete("parse", parse_messages(rows[i]["question"])).text

    gen.readings = NAMES
    made, preds = [], []
    for i in tqdm(range(len(rows)), desc="all readings", disable=not progress):
        before = Counter(gen.fixes)
        preds.append(answer(i))
        made.append(sorted((gen.fixes - before).elements()))
    variants = {"all": preds}
    for spec in ("none", *(f"-{n}" for n in NAMES)):
        gen.readings = select(spec)  # the same model, its readings chosen anew
        off = set(NAMES) - set(gen.readings)
        redo = [i for i, m in enumerate(made) if off & set(m)]
        again = {i: answer(i) for i in tqdm(redo, desc=spec, disable=not progress, leave=False)}
        variants[spec] = [again.get(i, p) for i, p in enumerate(preds)]
    gen.readings = NAMES
    return made, variants


def ablate(model: str | Path, data: list[str], splits: list[str], threads: int | None = None,
           progress: bool = True) -> dict:
    rows, _, _ = load_rows(data, splits=splits)
    t0 = time.perf_counter()
    gen = LlamaModel(model, n_threads=threads, grammar="question", readings="all")
    try:
        made, variants = answers(gen, rows, progress)
    finally:
        gen.close()
    n = Counter(r["split"] for r in rows)
    n["held-out"] = sum(n[s] for s in HELD_OUT)
    fixes_made = Counter(name for m in made for name in m)
    return {
        "what": "exact match as served (the question's-words grammar) with all the readings, none, and each one "
                "off; only the questions fixed with all of them decoded again (benchmarks/readings_ablation.py)",
        "model": str(model), "data": list(data), "date": time.strftime("%Y-%m-%d"),
        "host": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
        "seconds": round(time.perf_counter() - t0, 1),
        "questions": dict(n), "fixed_with_all": sum(bool(m) for m in made),
        "fixes_made": {name: fixes_made[name] for name in NAMES},
        "right": {spec: _right(rows, p) for spec, p in variants.items()},
    }


def table(result: dict) -> str:
    splits = [s for s in result["questions"] if s != "held-out"] + ["held-out"]
    n, right = result["questions"], result["right"]
    head = "| readings | fixes made | " + " | ".join(f"`{s}` ({n[s]})" for s in splits) + " | held-out: what it gains |"
    lines = [head, "|" + "---|" * (len(splits) + 3)]
    for spec, got in right.items():
        made = result["fixes_made"].get(spec[1:], "") if spec.startswith("-") else ""
        cells = [f"{100 * got.get(s, 0) / n[s]:.1f}%" if n[s] else "-" for s in splits]
        gain = right["all"].get("held-out", 0) - got.get("held-out", 0)
        lines.append(f"| {spec} | {made} | " + " | ".join(cells) + f" | {gain:+d} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", required=True, help="the served GGUF (ecqa export)")
    parser.add_argument("--data", nargs="+", required=True, help="question files (data/eval/*.jsonl)")
    parser.add_argument("--splits", nargs="+", required=True, help="the splits to score (each must have rows)")
    parser.add_argument("--threads", type=int, help="llama.cpp threads (default: half the cores)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args(argv)
    result = ablate(args.model, args.data, args.splits, args.threads, progress=not args.quiet)
    print(table(result))
    atomic_write_text(args.out, json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
