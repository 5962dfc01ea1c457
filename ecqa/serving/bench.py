"""``ecqa bench serve``: latency and throughput of the server, against its floor.

    ecqa bench serve                                          # the demo GGUF (configs/serve/demo.yaml)
    python benchmarks/serve.py --model /tmp/smol-export/smollm2-135m-lora-cpu-Q8_0.gguf \\
        --hf-model checkpoints/runs/smollm2-135m-lora-cpu/merged

What it measures, each through the real HTTP server on loopback (a subprocess):
- p50/p95 latency and requests/s at concurrency 1, 4 and 16 (llama.cpp, the default settings,
  with the draft length ``prompt_lookup: auto`` chose at load);
- prompt lookup (speculative decoding) on with 3 drafts and off, the grammar's names free (not the
  question's words), the grammar off, the perception question off, at concurrency 1;
- the transformers engine on the same model (``--hf-model``, its HF directory) and the same
  questions, at concurrency 1 (until 2026-12-17 it ran only the first quarter of them, so its
  ratio compared two sets of questions);
- the floor: one forward pass (``KVSlot.eval``) over the prompt and the pattern tokens together, on a
  fresh KV cache: what the answer costs if generating it were free. The server has to run the
  prompt plus one forward pass per generated token (plus the perception question's prompt for
  an attribute target), so it cannot reach the floor; the target is within 2x of it.
The runs go one after another, and a shared cloud host's speed drifts (a one-token pass of the
same model took 13 ms and 21 ms an hour apart here; a run whose floor came last measured it at
340 ms against 203 ms the hour before), which would tilt every ratio. With ``--repeats 2`` (the
default) the runs go in order and then in reverse order, each run's latencies are pooled over
its repeats, and a drift that is linear in time falls equally on every run. Each repeat's p50
is kept too, and the ratios of each repeat, to show the noise.
Writes benchmarks/results/serve.json and prints a table.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ecqa.config import ConfigError
from ecqa.io import DataError, atomic_write_text, read_jsonl
from ecqa.prompts import parse_messages

DEFAULT_OUT = Path("benchmarks/results/serve.json")
DEFAULT_CONFIG = Path("configs/serve/demo.yaml")


def add_bench_serve_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--model", help="a GGUF (default: the model of --config)")
    parser.add_argument("--config", default=str(DEFAULT_CONFIG), help="the serve config whose settings are used")
    parser.add_argument("--lora", help="a GGUF LoRA adapter on top of --model (the llama.cpp runs and the floor)")
    parser.add_argument("--hf-model", help="the same model as a HF directory, for the transformers engine")
    parser.add_argument("--data", default="data/eval/regression.jsonl", help="questions JSONL")
    parser.add_argument("--requests", type=int, default=32, help="requests per measurement")
    parser.add_argument("--concurrency", default="1,4,16")
    parser.add_argument("--threads", type=int, default=1, help="n_threads and n_threads_batch of every engine")
    parser.add_argument("--repeats", type=int, default=2,
                        help="run everything this many times, every other time in reverse order (see above)")
    parser.add_argument("--out", default=str(DEFAULT_OUT))
    return parser


def _questions(path: str, n: int) -> list[str]:
    if not Path(path).is_file():
        raise FileNotFoundError(f"{path}: no such questions file (--data takes a JSONL file of questions)")
    rows = [r["question"] for r in read_jsonl(path) if isinstance(r, dict) and "question" in r]
    if not rows:
        raise DataError(f"{path}: no line has a 'question' field (--data takes a JSONL file of questions)")
    return (rows * (n // max(len(rows), 1) + 1))[:n]


def _server(model: str, config: str, overrides: list[str]):
    import subprocess

    import httpx

    from ecqa.serving.settings import load_settings  # noqa: F401 - fail here on a bad config, not in the child

    with __import__("socket").socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {k: v for k, v in os.environ.items() if not k.startswith("ECQA_")}
    proc = subprocess.Popen([sys.executable, "-m", "ecqa.serving", "--config", config, "--model", model, "--port",
                             str(port), "--log-level", "warning", "queue_size=64", "deadline_s=600", *overrides],
                            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    url = f"http://127.0.0.1:{port}"
    t_end = time.monotonic() + 600
    while time.monotonic() < t_end:
        if proc.poll() is not None:
            raise RuntimeError(f"server failed: {proc.stderr.read().decode()[-2000:]}")
        try:
            if httpx.get(url + "/readyz", timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    proc.kill()
    raise RuntimeError("server did not start")


def _load(url: str, questions: list[str], concurrency: int) -> dict:
    import httpx

    def one(q: str) -> float:
        with httpx.Client(timeout=600) as c:
            t = time.perf_counter()
            r = c.post(url + "/v1/parse", json={"question": q})
            dt = time.perf_counter() - t
        return dt if r.status_code == 200 else -dt

    with httpx.Client(timeout=600) as c:  # warm: the first request pays for the prefix
        c.post(url + "/v1/parse", json={"question": questions[0]})
    t0 = time.perf_counter()
    with ThreadPoolExecutor(concurrency) as pool:
        times = list(pool.map(one, questions))
    wall = time.perf_counter() - t0
    # latency of the answers only (a 422 is not an answer)
    return {"concurrency": concurrency, "requests": len(times), "latencies": [t for t in times if t > 0], "wall_s": wall}


def _ms(seconds: float | None) -> float | None:
    return None if seconds is None else round(seconds * 1000, 1)


def _median(xs: list[float]) -> float | None:
    return statistics.median(xs) if xs else None


def _summary(repeats: list[dict]) -> dict:
    """One row from its repeats (the same requests each time): their answers' latencies pooled,
    all the requests over all the wall time, and each repeat's p50."""
    ok = sorted(t for r in repeats for t in r["latencies"])
    requests = sum(r["requests"] for r in repeats)
    row = {"concurrency": repeats[0]["concurrency"], "requests": requests, "ok": len(ok), "p50_ms": None,
           "p95_ms": None, "rps": round(requests / sum(r["wall_s"] for r in repeats), 2),
           "p50_ms_each_repeat": [_ms(_median(r["latencies"])) for r in repeats]}
    if ok:
        q = statistics.quantiles(ok, n=20) if len(ok) >= 2 else [ok[0]] * 19
        row.update(p50_ms=_ms(statistics.median(ok)), p95_ms=_ms(q[18]))
    if "draft_tokens" in repeats[0]:  # prompt_lookup: auto times each server's passes at load: it may differ
        row["draft_tokens"] = repeats[0]["draft_tokens"]
        row["draft_tokens_each_repeat"] = [r["draft_tokens"] for r in repeats]
    return row


def _measure(model: str, config: str, overrides: list[str], questions: list[str], levels: list[int]) -> list[dict]:
    """One server's loads, one per concurrency level (unsummarized: latencies and wall time)."""
    import httpx

    proc, url = _server(model, config, overrides)
    try:
        draft = httpx.get(url + "/v1/models", timeout=10).json()["data"][0].get("draft_tokens")
        return [{**_load(url, questions, c), "draft_tokens": draft} for c in levels]
    finally:
        proc.terminate()
        proc.wait(60)


def floor_ms(model: str, questions: list[str], threads: int, lora: str | None = None) -> dict:
    """Median time of one pass over prompt + pattern tokens, on an emptied KV cache (and the
    times of every pass, to pool over repeats)."""
    from ecqa.serving.engine import LlamaCppEngine
    from ecqa.serving.settings import load_settings

    overrides = [f"n_threads={threads}", *([f"lora={lora}"] if lora else [])]
    engine = LlamaCppEngine(load_settings(None, overrides, environ={}, model=model))
    slot = engine.slots["parse"]
    times, n_tokens = [], []
    for q in questions:
        pattern = engine.complete("parse", parse_messages(q), time.monotonic() + 600).text
        tokens = engine.prompt_tokens(parse_messages(q)) + engine.llm.tokenize(pattern.encode(), add_bos=False,
                                                                               special=False)
        slot.keep(0)
        t = time.perf_counter()
        slot.eval(tokens)
        times.append(time.perf_counter() - t)
        n_tokens.append(len(tokens))
    engine.close()
    return {"p50_ms": _ms(statistics.median(times)), "tokens_median": statistics.median(n_tokens), "times": times}


def bench_serve(args: argparse.Namespace) -> dict:
    from ecqa.inference.llama import check_gguf
    from ecqa.serving.settings import load_settings

    model = args.model or load_settings(args.config, environ={}).model
    check_gguf(model, "--model")  # before any server starts: the child's error would come back as a traceback
    if args.lora:
        check_gguf(args.lora, "--lora")
    if args.hf_model:
        from ecqa.inference.hf import check_hf_model

        check_hf_model(Path(args.hf_model))
    if args.repeats < 1:
        raise ConfigError("--repeats must be at least 1")
    try:
        levels = [int(c) for c in args.concurrency.split(",")]
    except ValueError:
        raise ConfigError(f"--concurrency {args.concurrency!r}: comma-separated numbers (1,4,16)") from None
    if not levels or min(levels) < 1:
        raise ConfigError(f"--concurrency {args.concurrency!r}: each level at least 1")
    questions = _questions(args.data, args.requests)
    t = [f"n_threads={args.threads}", f"n_threads_batch={args.threads}"]
    lc = [*t, *([f"lora={args.lora}"] if args.lora else [])]  # the llama.cpp runs
    result = {"model": model, "lora": args.lora, "hf_model": args.hf_model, "requests": args.requests,
              "repeats": args.repeats, "threads": args.threads,
              "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load": os.getloadavg()},
              "runs": {}}
    jobs = {"llama-cpp": (model, lc, questions, levels)}
    for name, override in (("prompt lookup on", "prompt_lookup=true"), ("no prompt lookup", "prompt_lookup=false"),
                           ("free names", "names=free"), ("no grammar", "grammar=false"),
                           ("no perception", "perception=false")):
        jobs[f"llama-cpp {name}"] = (model, [*lc, override], questions, [1])
    if args.hf_model:
        jobs["transformers"] = (args.hf_model, [*t, "engine=transformers"], questions, [1])
    names = [*jobs, "floor"]
    done: dict[str, list] = {name: [] for name in names}
    for repeat in range(args.repeats):
        for name in names if repeat % 2 == 0 else reversed(names):
            if name == "floor":
                done[name].append(floor_ms(model, questions[:16], args.threads, args.lora))
            else:
                m, overrides, qs, lv = jobs[name]
                done[name].append(_measure(m, args.config, overrides, qs, lv))
    runs = result["runs"]
    for name in jobs:  # done[name][repeat][level] -> runs[name][level]
        runs[name] = [_summary([rep[i] for rep in done[name]]) for i in range(len(jobs[name][3]))]
    floors = done["floor"]
    result["floor"] = {"p50_ms": _ms(statistics.median(x for f in floors for x in f["times"])),
                       "tokens_median": floors[0]["tokens_median"],
                       "p50_ms_each_repeat": [f["p50_ms"] for f in floors]}

    def ratios(c1, floor, hf):
        out = {"p50_c1_over_floor": round(c1 / floor, 2) if c1 and floor else None}
        if args.hf_model:
            out["transformers_p50_over_llama_cpp"] = round(hf / c1, 2) if c1 and hf else None
        return out

    hf_row = runs.get("transformers", [{}])[0]
    result["ratios"] = ratios(runs["llama-cpp"][0]["p50_ms"], result["floor"]["p50_ms"], hf_row.get("p50_ms"))
    result["ratios_each_repeat"] = [
        ratios(runs["llama-cpp"][0]["p50_ms_each_repeat"][k], result["floor"]["p50_ms_each_repeat"][k],
               (hf_row.get("p50_ms_each_repeat") or [None] * args.repeats)[k]) for k in range(args.repeats)]
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(format_table(result))
    print(f"wrote {args.out}")
    return result


def format_table(result: dict) -> str:
    lora = f" + {result['lora']}" if result.get("lora") else ""
    lines = [f"model {result['model']}{lora} ({result['threads']} thread(s), load {result['machine']['load'][0]:.1f})",
             f"{'run':<28} {'conc':>4} {'drafts':>6} {'p50 ms':>8} {'p95 ms':>8} {'req/s':>7} {'ok':>5}"]
    for name, rows in result["runs"].items():
        for r in rows:
            draft, p50, p95 = ("-" if r.get(k) is None else r[k] for k in ("draft_tokens", "p50_ms", "p95_ms"))
            lines.append(f"{name:<28} {r['concurrency']:>4} {draft:>6} {p50:>8} {p95:>8} {r['rps']:>7} "
                         f"{r['ok']:>2}/{r['requests']}")
    lines.append(f"floor: one forward pass over prompt+pattern ({result['floor']['tokens_median']} tokens): "
                 f"{result['floor']['p50_ms']} ms; ratios {result['ratios']}")
    if result.get("repeats", 1) > 1:
        lines.append(f"each repeat (in order, then reversed): c1 p50 {result['runs']['llama-cpp'][0]['p50_ms_each_repeat']}"
                     f" ms, floor {result['floor']['p50_ms_each_repeat']} ms, ratios {result['ratios_each_repeat']}")
    return "\n".join(lines)


def bench_serve_main(args: argparse.Namespace) -> int:
    bench_serve(args)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ecqa bench serve", description=__doc__.split("\n")[0])
    return bench_serve_main(add_bench_serve_arguments(parser).parse_args(argv))
