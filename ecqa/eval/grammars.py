"""Exact match of one GGUF under each decoding grammar, side by side, on the same questions.

    python benchmarks/grammar_accuracy.py --model checkpoints/demo/export/ecqa-Q8_0.gguf
    python benchmarks/grammar_accuracy.py --model BASE-Q4_K_M.gguf --lora ADAPTER.gguf --threads 2

Rows: "none" (the model alone, what ``ecqa eval`` reports by default), "free" (the pattern
grammar, any words), "question" (the pattern grammar over each question's own words) and
"question+readings" (that, with the answer redone where it breaks a reading: what the server
runs, ``ecqa.readings``). Per row: exact match overall and per split, validity, perception accuracy,
seconds, and against "none" how many questions it turned right and how many it turned wrong.
Decoding is greedy, so each row is exact, not a sample. Writes
benchmarks/results/grammar_accuracy.json and prints a table.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from ecqa.eval.data import load_rows
from ecqa.eval.run import evaluate
from ecqa.eval.sources import ChatSource
from ecqa.inference.llama import GRAMMARS, LlamaModel
from ecqa.io import atomic_write_text

DEFAULT_OUT = Path("benchmarks/results/grammar_accuracy.json")
# row name -> (grammar, readings)
DECODINGS = {**{g: (g, "none") for g in GRAMMARS}, "question+readings": ("question", "all")}


def compare(model: str | Path, data: str | Path, lora: str | Path | None = None, threads: int | None = None,
            limit: int | None = None, progress: bool = True) -> dict:
    parse_rows, perc_rows, _ = load_rows(data, limit)
    rows, preds = {}, {}
    for name, (grammar, readings) in DECODINGS.items():
        gen = ChatSource(LlamaModel(model, n_threads=threads, lora=lora, grammar=grammar, readings=readings))
        try:
            result = evaluate(gen, parse_rows, perc_rows, progress)
        finally:
            gen.close()
        p = result["parse"]
        preds[name] = result["predictions"]["parse"]
        rows[name] = {"exact_match": p["overall"]["exact_match"], "valid": p["overall"]["valid"],
                         "by_split": {k: v["exact_match"] for k, v in p["by_split"].items()},
                         "perception": result["perception"]["accuracy"] if result["perception"] else None,
                         "seconds": result["meta"]["seconds"]}
    gold = {r["id"]: r["pattern"] for r in parse_rows}
    for grammar, row in rows.items():
        right = {i for i, t in preds[grammar].items() if t == gold[i]}
        base = {i for i, t in preds["none"].items() if t == gold[i]}
        row["fixed"], row["broken"] = len(right - base), len(base - right)
    return {"model": str(model), "lora": str(lora) if lora else None, "data": str(data),
            "questions": len(parse_rows), "threads": threads, "cpus": os.cpu_count(), "rows": rows}


def format_table(result: dict) -> str:
    splits = list(next(iter(result["rows"].values()))["by_split"])
    head = ["grammar", "exact", *splits, "valid", "perception", "fixed", "broken", "seconds"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, r in result["rows"].items():
        perc = "-" if r["perception"] is None else f"{r['perception']:.1%}"
        cells = [name, f"{r['exact_match']:.2%}", *(f"{r['by_split'][s]:.1%}" for s in splits), f"{r['valid']:.1%}",
                 perc, str(r["fixed"]), str(r["broken"]), str(r["seconds"])]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", required=True, help="a GGUF file")
    p.add_argument("--lora", help="a GGUF LoRA adapter on top of --model")
    p.add_argument("--data", default="data/eval/regression.jsonl")
    p.add_argument("--threads", type=int, help="llama.cpp threads (default: half the cores)")
    p.add_argument("--limit", type=int, help="only the first N questions (and perception pairs)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = p.parse_args(argv)
    result = compare(args.model, args.data, args.lora, args.threads, args.limit)
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(format_table(result))
    print(f"wrote {args.out}")
    return 0
