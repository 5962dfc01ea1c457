"""Parallel decoding against one request at a time, in process: the same GGUF answers the
regression and human questions with one decoder, then with ``parallel`` decoders of one batched
context on as many threads (``ecqa.decoding.contexts.BatchedContext``). Prints the wall time each way,
the passes the decoders asked for against those that ran, the answers that differ and exact
match per split both ways; writes JSON.

    python benchmarks/parallel_decoding.py --model checkpoints/demo/export/ecqa-Q8_0.gguf

No HTTP here (``ecqa bench serve`` has the server rows): this is the decoding alone.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

from ecqa.eval import DEFAULT_DATA
from ecqa.inference.llama import LlamaModel, check_gguf, complete_all
from ecqa.io import atomic_write_text, read_jsonl
from ecqa.prompts import parse_messages


def run(model: str, data: list[str], parallel: int, threads: int, flash_attn: bool) -> dict:
    rows = [r for path in data for r in read_jsonl(path)]
    conversations = [parse_messages(r["question"]) for r in rows]
    alone = LlamaModel(model, n_threads=threads, draft=0, flash_attn=flash_attn)
    try:
        alone.complete("parse", conversations[0])  # warm: the instruction's prefix in the cache
        t = time.perf_counter()
        want = [alone.complete("parse", c).text for c in conversations]
        alone_s = time.perf_counter() - t
    finally:
        alone.close()
    first = LlamaModel(model, n_threads=threads, draft=0, flash_attn=flash_attn, parallel=parallel)
    decoders = [first]
    try:
        decoders += [first.fork() for _ in range(parallel - 1)]
        complete_all(decoders, conversations[:1] * parallel)  # warm: each decoder's prefix in the cache
        t = time.perf_counter()
        got = complete_all(decoders, conversations)
        parallel_s = time.perf_counter() - t
        asked = sum(d.slots["parse"].passes for d in decoders)
        ran = first.shared.passes
    finally:
        for d in reversed(decoders):
            d.close()
    splits = sorted({r.get("split", "all") for r in rows})
    exact = {s: {"alone": sum(a == r["pattern"] for a, r in zip(want, rows) if r.get("split", "all") == s),
                 "parallel": sum(a == r["pattern"] for a, r in zip(got, rows) if r.get("split", "all") == s),
                 "n": sum(r.get("split", "all") == s for r in rows)} for s in splits}
    return {"model": model, "data": data, "questions": len(rows), "parallel": parallel, "threads": threads,
            "flash_attn": flash_attn, "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
            "alone_s": round(alone_s, 1), "parallel_s": round(parallel_s, 1), "speedup": round(alone_s / parallel_s, 2),
            "passes_asked": asked, "passes_run": ran,
            "differ": [{"id": r["id"], "alone": a, "parallel": b} for r, a, b in zip(rows, want, got) if a != b],
            "exact": exact}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--model", required=True, help="a GGUF")
    parser.add_argument("--data", nargs="+", default=[str(p) for p in DEFAULT_DATA])
    parser.add_argument("--parallel", type=int, default=8)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--no-flash-attn", dest="flash_attn", action="store_false")
    parser.add_argument("--out", default="benchmarks/results/parallel_decoding.json")
    args = parser.parse_args(argv)
    check_gguf(args.model, "--model")
    if not 2 <= args.parallel <= 64:
        parser.error("--parallel: 2 to 64")
    r = run(args.model, args.data, args.parallel, args.threads, args.flash_attn)
    print(f"{r['questions']} questions, {args.threads} thread(s), flash attention {'on' if r['flash_attn'] else 'off'}")
    print(f"{'':<22} {'wall s':>8} {'passes':>8}")
    print(f"{'one at a time':<22} {r['alone_s']:>8} {'':>8}")
    print(f"{f'parallel {args.parallel}':<22} {r['parallel_s']:>8} {r['passes_run']:>8}  (asked {r['passes_asked']}; "
          f"{r['speedup']}x)")
    print(f"answers that differ: {len(r['differ'])}")
    for split, e in r["exact"].items():
        print(f"  {split:<22} exact {e['alone']} / {e['parallel']} of {e['n']} (alone / parallel)")
    atomic_write_text(args.out, json.dumps(r, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
