"""What an answer's confidence costs on the served path: the same questions decoded with the
choice as it was before confidences (the grammar's mask unpacked only when the model's best
token is not allowed, nothing noted) and as it is now (``ecqa.decoding.grammars.Choices``: the
mask unpacked and a softmax over the allowed logits at every choice), and with ``n_best`` 3 (the
answer and up to two other readings), in turn question by question in one process, so all see
the same host and the same load. Before each decode the cache is cut back to the instruction
every prompt shares, as a new question finds it on a server: the second decode of a question
would otherwise find its whole prompt cached, and seem faster.

    python benchmarks/confidence_cost.py --model checkpoints/demo/export/ecqa-Q8_0.gguf

Dev questions only (``human_dev``, ``real_dev``): this measures time, and no held-out question is
needed for that. Prints a table; writes benchmarks/results/confidence_cost.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

from ecqa.decoding.grammars import GrammarError, GreedyGrammar
from ecqa.decoding.loop import common_prefix
from ecqa.eval.data import load_rows
from ecqa.inference.llama import LlamaModel
from ecqa.io import atomic_write_text
from ecqa.prompts import parse_messages

DEFAULT_OUT = Path("benchmarks/results/confidence_cost.json")
NOW = GreedyGrammar.choose


def choose_before(self, logits: np.ndarray) -> int:
    """GreedyGrammar.choose before confidences: no mask unpacked where the best token is allowed."""
    bits = self._bits()
    best = int(np.argmax(logits))
    if bits[best >> 5] >> (best & 31) & 1:
        return best
    allowed = np.unpackbits(bits.view(np.uint8), bitorder="little")[:len(logits)].astype(bool)
    if not allowed.any():
        raise GrammarError("the grammar allows no token here")
    return int(np.argmax(np.where(allowed, logits, -np.inf)))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--data", nargs="+", default=["data/eval/human.jsonl", "data/eval/real.jsonl"])
    ap.add_argument("--questions", type=int, default=120)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)

    rows, _, _ = load_rows(args.data, splits=["human_dev", "real_dev"])
    rows = rows[::max(1, len(rows) // args.questions)][:args.questions]
    model = LlamaModel(args.model, n_threads=args.threads)  # the served defaults
    slot = model.slots["parse"]
    prefix = common_prefix(model.prompt_tokens(parse_messages(rows[0]["question"])),
                           model.prompt_tokens(parse_messages(rows[1]["question"])))
    modes = ("before", "now", "n_best 3")
    times: dict[str, list[float]] = {m: [] for m in modes}
    texts: dict[str, list[str]] = {m: [] for m in modes}
    try:
        for _ in range(args.repeats):
            for i, r in enumerate(rows):
                for mode in modes[i % 3:] + modes[:i % 3]:  # each mode first as often as the others
                    GreedyGrammar.choose = choose_before if mode == "before" else NOW
                    slot.keep(min(prefix, len(slot.tokens)))
                    t0 = time.perf_counter()
                    gen = model.complete("parse", parse_messages(r["question"]), n_best=3 if mode == "n_best 3" else 1)
                    times[mode].append(time.perf_counter() - t0)
                    texts[mode].append(gen.text)
    finally:
        GreedyGrammar.choose = NOW
        model.close()
    same = sum(a == b for a, b in zip(texts["before"], texts["now"]))
    stats = {mode: {"p50_ms": round(1000 * statistics.median(t), 2), "mean_ms": round(1000 * statistics.fmean(t), 2)}
             for mode, t in times.items()}
    pairs = [b / a for a, b in zip(times["before"], times["now"])]
    result = {"host": {"machine": platform.machine(), "processor": platform.processor() or platform.machine(),
                       "cpus": os.cpu_count(), "threads": args.threads},
              "date": time.strftime("%Y-%m-%d"), "model": str(args.model), "questions": len(rows),
              "repeats": args.repeats, "fast_forward": model.fast_forward, "draft_tokens": model.draft_tokens,
              "same_answers": same, "answers": len(texts["now"]), **stats,
              "ratio_now_over_before": {"p50_of_pairs": round(statistics.median(pairs), 4),
                                        "of_p50s": round(stats["now"]["p50_ms"] / stats["before"]["p50_ms"], 4)},
              "n_best_3_over_now": round(stats["n_best 3"]["p50_ms"] / stats["now"]["p50_ms"], 3),
              "n_best_3_same_answer": sum(a == b for a, b in zip(texts["now"], texts["n_best 3"]))}
    print("| choice | p50 ms | mean ms |\n|---|---|---|")
    for mode in modes:
        print(f"| {mode} | {stats[mode]['p50_ms']} | {stats[mode]['mean_ms']} |")
    print(f"now / before, the median of paired ratios: {result['ratio_now_over_before']['p50_of_pairs']}; "
          f"the same answer {same} of {len(texts['now'])}; n_best 3 / now (p50): {result['n_best_3_over_now']}")
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
