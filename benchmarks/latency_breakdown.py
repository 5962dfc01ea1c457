"""Where a served answer's time goes, against the floor of ``ecqa bench serve``: in process (no
HTTP), the served engine answers each question as ``/v1/parse`` does (parse, then perception
for an attribute target), and every llama.cpp pass it runs is timed. Prints, per question
(medians): the whole answer, the time inside llama.cpp's passes and their count, the rest
(grammar, choosing, Python), and the floor's one pass over prompt + pattern; then what a pass
over n tokens costs on this host, which is what decides how close to the floor one-token
passes can get. Writes JSON.

    python benchmarks/latency_breakdown.py --model checkpoints/demo/export/ecqa-Q8_0.gguf
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

from ecqa.io import atomic_write_text, read_jsonl
from ecqa.prompts import parse_messages
from ecqa.serving.bench import engine_here, floor_pass
from ecqa.serving.engine import ModelOutputError, parse_question

PASS_SIZES = (1, 2, 3, 4, 8, 16, 32)


def timed_passes(slot, log: list):
    """``slot.eval`` that appends (tokens, seconds) of each pass to ``log``: llama.cpp's pass
    and the little around it (filling the batch, copying the logits)."""
    plain = slot.eval

    def timed_eval(tokens, n_logits=1):
        t = time.perf_counter()
        try:
            return plain(tokens, n_logits)
        finally:
            log.append((len(tokens), time.perf_counter() - t))

    slot.eval = timed_eval


def pass_cost_ms(slot, prompt: list[int], repeats: int = 9) -> dict[int, float]:
    """Median ms of one pass over n tokens after ``prompt`` (one row of logits, as a forced
    run or a prompt asks)."""
    out = {}
    for n in PASS_SIZES:
        times = []
        for _ in range(repeats):
            slot.keep(0)
            slot.eval(prompt)
            t = time.perf_counter()
            slot.eval((prompt * n)[:n])
            times.append(time.perf_counter() - t)
        out[n] = round(1000 * statistics.median(times), 1)
    slot.keep(0)
    return out


def median(rows: list[dict], key: str) -> float | None:
    return round(statistics.median(r[key] for r in rows), 1) if rows else None


def run(model: str, data: str, n: int, threads: int, config: str | None) -> dict:
    questions = [r["question"] for r in read_jsonl(data)][:n]
    engine = engine_here(model, config, threads, None)
    try:
        log: list = []
        for slot in engine.slots.values():
            timed_passes(slot, log)
        parse_question(engine, questions[0], time.monotonic() + 600)  # warm: the instructions' prefixes cached
        rows = []
        for q in questions:
            log.clear()
            counted = sum(s.passes for s in engine.slots.values())
            t = time.perf_counter()
            try:
                result = parse_question(engine, q, time.monotonic() + 600)
            except ModelOutputError:  # cut off at the token limit (a random test model): no answer to time
                continue
            total = time.perf_counter() - t
            in_passes, n_passes, pass_tokens = sum(s for _, s in log), len(log), sum(k for k, _ in log)
            counted = sum(s.passes for s in engine.slots.values()) - counted  # the slots' own count
            floor, floor_tokens = floor_pass(engine, q, result.pattern.to_text())
            rows.append({"total_ms": 1000 * total, "passes_ms": 1000 * in_passes, "rest_ms": 1000 * (total - in_passes),
                         "passes": n_passes, "passes_counted": counted, "pass_tokens": pass_tokens,
                         "floor_ms": 1000 * floor, "floor_tokens": floor_tokens,
                         "perception": "perceive" in result.timing_ms})
        costs = pass_cost_ms(engine.slots["parse"], engine.prompt_tokens(parse_messages(questions[0])))
    finally:
        engine.close()
    summary = {k: median(rows, k) for k in ("total_ms", "passes_ms", "rest_ms", "passes", "pass_tokens",
                                             "floor_ms", "floor_tokens")}
    summary["total_over_floor"] = round(summary["total_ms"] / summary["floor_ms"], 2) if rows else None
    return {"model": model, "data": data, "questions": len(questions), "answered": len(rows), "threads": threads,
            "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
            "median": summary, "pass_ms": costs, "rows": [{k: (round(v, 2) if isinstance(v, float) else v)
                                                           for k, v in r.items()} for r in rows]}


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", required=True, help="a GGUF")
    p.add_argument("--config", default="configs/serve/demo.yaml", help="the serve config whose settings are used")
    p.add_argument("--data", default="data/eval/regression.jsonl", help="questions JSONL")
    p.add_argument("--questions", type=int, default=48)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--out", default="benchmarks/results/latency_breakdown.json")
    args = p.parse_args(argv)
    result = run(args.model, args.data, args.questions, args.threads, args.config)
    m = result["median"]
    print(f"{result['answered']} of {result['questions']} questions answered, {args.threads} thread(s), "
          "medians per question")
    print(f"| served answer (parse + perception) | {m['total_ms']} ms |")
    print(f"| inside llama.cpp passes | {m['passes_ms']} ms ({m['passes']} passes, {m['pass_tokens']} tokens) |")
    print(f"| the rest (grammar, choosing, Python) | {m['rest_ms']} ms |")
    print(f"| floor: one pass over prompt + pattern | {m['floor_ms']} ms ({m['floor_tokens']} tokens) |")
    print(f"| answer / floor | {m['total_over_floor']}x |")
    print("a pass over n tokens (ms): " + ", ".join(f"{k}: {v}" for k, v in result["pass_ms"].items()))
    atomic_write_text(args.out, json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
