"""Fast forward on and off, side by side: the same questions decoded on one served engine with the
tokens the grammar forces written in the next pass (on) and each in a pass of its own (off), in
turn question by question in one process, so both see the same host and the same load; and what
``fast_forward: auto`` (the default) chose at load from the passes it timed. Before each decode
the cache is cut back to the instruction every prompt shares, as a new question finds it on a
server. The default path is no slower than fast forward off where auto's choice is the faster
of the two, or the two are within the noise (the paired ratios' spread, printed).

    python benchmarks/fast_forward_cost.py --model checkpoints/demo/export/ecqa-Q8_0.gguf

Dev questions only (``human_dev``, ``real_dev``): this measures time. Prints a table; writes
benchmarks/results/fast_forward_cost.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

from ecqa.decoding.loop import common_prefix
from ecqa.eval.data import load_rows
from ecqa.inference.llama import LlamaModel
from ecqa.io import atomic_write_text
from ecqa.prompts import parse_messages

DEFAULT_OUT = Path("benchmarks/results/fast_forward_cost.json")


def simd() -> str:
    """The widest x86 vector extension this CPU lists (the engine is built for the flags it lists):
    fast forward's pass costs differ most between AVX2 and AVX-512 hosts."""
    try:
        flags = next((line.split() for line in Path("/proc/cpuinfo").read_text().splitlines()
                      if line.startswith("flags")), [])
    except OSError:
        return "unknown"
    return "avx512" if "avx512f" in flags else "avx2" if "avx2" in flags else "other"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--data", nargs="+", default=["data/eval/human.jsonl", "data/eval/real.jsonl"])
    ap.add_argument("--questions", type=int, default=120)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)

    rows, _, _ = load_rows(args.data, splits=["human_dev", "real_dev"])
    rows = rows[::max(1, len(rows) // args.questions)][:args.questions]
    model = LlamaModel(args.model, n_threads=args.threads)  # the served defaults: fast_forward auto
    auto, pass_ms = model.fast_forward, dict(model.fast_forward_ms)  # ms, as timed at load
    slot = model.slots["parse"]
    prefix = common_prefix(model.prompt_tokens(parse_messages(rows[0]["question"])),
                           model.prompt_tokens(parse_messages(rows[1]["question"])))
    times: dict[bool, list[float]] = {True: [], False: []}
    texts: dict[bool, list[str]] = {True: [], False: []}
    try:
        for _ in range(args.repeats):
            for i, r in enumerate(rows):
                for on in ((True, False) if i % 2 == 0 else (False, True)):  # each first as often
                    model.fast_forward = on
                    slot.keep(min(prefix, len(slot.tokens)))
                    t0 = time.perf_counter()
                    texts[on].append(model.complete("parse", parse_messages(r["question"])).text)
                    times[on].append(time.perf_counter() - t0)
    finally:
        model.close()
    pairs = sorted(a / b for a, b in zip(times[True], times[False]))  # on over off, question by question
    quartiles = statistics.quantiles(pairs, n=4)
    p50 = {on: round(1000 * statistics.median(t), 2) for on, t in times.items()}
    result = {"host": {"machine": platform.machine(), "processor": platform.processor() or platform.machine(),
                       "simd": simd(), "cpus": os.cpu_count(), "threads": args.threads},
              "date": time.strftime("%Y-%m-%d"), "model": str(args.model), "questions": len(rows),
              "repeats": args.repeats, "auto_chose": "on" if auto else "off", "pass_ms": pass_ms,
              "pass_2_over_1": round(pass_ms[2] / pass_ms[1], 3) if pass_ms.get(1) else None,
              "on_p50_ms": p50[True], "off_p50_ms": p50[False],
              "on_over_off": {"p50_of_pairs": round(statistics.median(pairs), 4),
                              "quartiles_of_pairs": [round(q, 4) for q in quartiles],
                              "of_p50s": round(p50[True] / p50[False], 4)},
              "default_over_off": round((p50[True] if auto else p50[False]) / p50[False], 4),
              "same_answers": sum(a == b for a, b in zip(texts[True], texts[False])), "answers": len(texts[True])}
    print(f"fast_forward auto chose {result['auto_chose']} (a pass over 1, 2 tokens, one row of logits: {pass_ms.get(1)}, "
          f"{pass_ms.get(2)} ms; {result['pass_2_over_1']}x)")
    print("| fast forward | p50 ms |\n|---|---|")
    print(f"| on | {p50[True]} |\n| off | {p50[False]} |")
    print(f"on / off, the median of paired ratios: {result['on_over_off']['p50_of_pairs']} (quartiles "
          f"{result['on_over_off']['quartiles_of_pairs'][0]}-{result['on_over_off']['quartiles_of_pairs'][2]}); "
          f"the default / off: {result['default_over_off']}; the same answer {result['same_answers']} of "
          f"{result['answers']}")
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
