"""``ecqa bench serve``: latency and throughput of the server, against its floor.

    ecqa bench serve                                          # the demo GGUF (configs/serve/demo.yaml)
    ecqa bench serve --model checkpoints/demo/export/ecqa-Q8_0.gguf --hf-model checkpoints/demo/merged --requests 48

What it measures, each through the real HTTP server on loopback (a subprocess):
- p50/p95 latency and requests/s at concurrency 1 and 8 (llama.cpp, the default settings,
  with the draft length ``prompt_lookup: auto`` chose at load), and the same with ``parallel``
  (``--parallel``, 8): the requests in flight decoded together, one pass over all of them;
- the peer, ``python -m llama_cpp.server``: what a user would run instead of ``ecqa serve``. The
  same GGUF, threads and context, the same chat prompts through ``/v1/chat/completions``,
  PATTERNS.md's GBNF grammar (``ecqa pattern grammar``) and greedy sampling, and for an
  attribute target the perception question under its grammar, so it does the same work; at the
  same concurrency levels;
- prompt lookup (speculative decoding) on with 3 drafts and off, fast forward off (the tokens the
  grammar forces chosen one per pass), the grammar's names free (not the question's words), the
  grammar off, the perception question off, llama.cpp's flash-attention kernel off, at concurrency 1;
- the transformers engine on the same model (``--hf-model``, its HF directory) and the same
  questions, at concurrency 1;
- the floor: one forward pass (``KVSlot.eval``) over the prompt and the pattern tokens together, on a
  fresh KV cache: what the answer costs if generating it were free. The server has to run the
  prompt plus one forward pass per choice (plus the perception question's prompt for an
  attribute target), so it cannot reach the floor;
- in this process, fast forward's share of the tokens and passes per answer with and without it
  (:func:`fast_forward_stats`: the pass-cost model for a GPU or the Orin).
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
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from functools import partial
from pathlib import Path

from ecqa.config import ConfigError
from ecqa.decoding.drafting import pass_costs
from ecqa.inference import PERCEIVE_MAX_TOKENS
from ecqa.inference.hf import check_hf_model
from ecqa.io import DataError, atomic_write_text, read_jsonl
from ecqa.pattern import Attribute, PatternError, gbnf, parse
from ecqa.prompts import PERCEPTION_CLASSES, parse_messages, perceive_messages
from ecqa.serving.settings import load_settings

DEFAULT_OUT = Path("benchmarks/results/serve.json")
PEER = "llama_cpp.server"  # the peer row: what a user would run instead of ecqa serve
DEFAULT_CONFIG = Path("configs/serve/demo.yaml")


def add_bench_serve_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--model", help="a GGUF (default: the model of --config)")
    parser.add_argument("--config", default=str(DEFAULT_CONFIG), help="the serve config whose settings are used")
    parser.add_argument("--lora", help="a GGUF LoRA adapter on top of --model (the llama.cpp runs and the floor)")
    parser.add_argument("--hf-model", help="the same model as a HF directory, for the transformers engine")
    parser.add_argument("--data", default="data/eval/regression.jsonl", help="questions JSONL")
    parser.add_argument("--requests", type=int, default=32, help="requests per measurement")
    parser.add_argument("--concurrency", default="1,8", help="levels for ecqa and its peer (the others run at 1)")
    parser.add_argument("--no-peer", dest="peer", action="store_false",
                        help="leave out the peer row (python -m llama_cpp.server on the same GGUF)")
    parser.add_argument("--threads", type=int, default=1, help="n_threads and n_threads_batch of every engine")
    parser.add_argument("--parallel", type=int, default=8,
                        help="the batched row: requests one model decodes at once (parallel=N), at each level; 1: no such row")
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


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _started(argv: list[str], ready: str, what: str):
    """A server subprocess, once ``GET ready`` answers 200: (the process, its URL)."""

    import httpx

    port = _free_port()
    env = {k: v for k, v in os.environ.items() if not k.startswith("ECQA_")}
    log = tempfile.TemporaryFile()  # noqa: SIM115 - read on failure; a pipe nobody reads can fill and block the child
    proc = subprocess.Popen([*argv, "--port", str(port)], env=env, stdout=log, stderr=subprocess.STDOUT)
    proc.log = log  # closed by _stop
    url = f"http://127.0.0.1:{port}"
    t_end = time.monotonic() + 600
    while time.monotonic() < t_end:
        if proc.poll() is not None:
            log.seek(0)
            message = log.read().decode(errors="replace")[-2000:]
            log.close()
            raise RuntimeError(f"{what} failed: {message}")
        try:
            if httpx.get(url + ready, timeout=1).status_code == 200:
                return proc, url
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    proc.kill()
    _stop(proc)
    raise RuntimeError(f"{what} did not start")


def _stop(proc) -> None:
    proc.terminate()
    proc.wait(60)
    proc.log.close()


def _server(model: str, config: str, overrides: list[str]):
    return _started([sys.executable, "-m", "ecqa.serving", "--config", config, "--model", model, "--log-level",
                     "warning", "queue_size=64", "deadline_s=600", *overrides], "/readyz", "ecqa serve")


def _peer_server(model: str, threads: int, n_ctx: int, lora: str | None):
    """``python -m llama_cpp.server`` on the same file, threads and context, its other settings its own."""
    return _started([sys.executable, "-m", "llama_cpp.server", "--model", model, "--host", "127.0.0.1",
                     "--n_threads", str(threads), "--n_threads_batch", str(threads), "--n_ctx", str(n_ctx),
                     "--n_batch", str(n_ctx), "--verbose", "false", *(["--lora_path", lora] if lora else [])],
                    "/v1/models", "llama_cpp.server")


def _ask_ecqa(client, url: str, question: str) -> bool:
    return client.post(url + "/v1/parse", json={"question": question}).status_code == 200


def _ask_peer(client, url: str, question: str, max_tokens: int = 64) -> bool:
    """What ``/v1/parse`` does, asked of llama.cpp's own server: the chat prompt under PATTERNS.md's
    grammar (``ecqa pattern grammar``), then for an attribute target the perception question
    under its grammar. True when both answers are valid."""
    from ecqa.inference.llama import PERCEIVE_GBNF

    def chat(messages, grammar, max_tokens):
        r = client.post(url + "/v1/chat/completions", json={
            "messages": messages, "grammar": grammar, "max_tokens": max_tokens, "temperature": 0.0, "top_k": 1,
            "top_p": 1.0, "min_p": 0.0, "repeat_penalty": 1.0})
        return (r.json()["choices"][0]["message"]["content"] or "").strip() if r.status_code == 200 else None

    text = chat(parse_messages(question), gbnf(), max_tokens)
    try:
        pattern = parse(text or "")
    except PatternError:
        return False
    if isinstance(pattern.target, Attribute) and pattern.perception is None:
        return chat(perceive_messages(pattern.target.name, pattern.last_node.name), PERCEIVE_GBNF,
                    PERCEIVE_MAX_TOKENS) in PERCEPTION_CLASSES
    return True


def _load(url: str, questions: list[str], concurrency: int, ask=_ask_ecqa) -> dict:
    import httpx

    def one(q: str) -> float:
        with httpx.Client(timeout=600) as c:
            t = time.perf_counter()
            ok = ask(c, url, q)
            dt = time.perf_counter() - t
        return dt if ok else -dt

    with httpx.Client(timeout=600) as c:  # warm: the first request pays for the prefix
        ask(c, url, questions[0])
    t0 = time.perf_counter()
    with ThreadPoolExecutor(concurrency) as pool:
        times = list(pool.map(one, questions))
    wall = time.perf_counter() - t0
    # latency of the answers only (a 422, or a peer's invalid pattern, is not an answer)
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
        _stop(proc)


def _measure_peer(model: str, settings, questions: list[str], levels: list[int], lora: str | None) -> list[dict]:
    proc, url = _peer_server(model, settings.threads, settings.n_ctx, lora)
    try:
        return [_load(url, questions, c, partial(_ask_peer, max_tokens=settings.max_tokens)) for c in levels]
    finally:
        _stop(proc)


def engine_here(model: str, config: str | None, threads: int, lora: str | None, *overrides: str):
    """The served engine in this process, with the benchmark's settings file and threads (what
    the server rows run, without HTTP)."""
    from ecqa.serving.engine import LlamaCppEngine

    extra = [f"n_threads={threads}", f"n_threads_batch={threads}", *([f"lora={lora}"] if lora else []), *overrides]
    return LlamaCppEngine(load_settings(config, [*extra, "engine=llama-cpp"], environ={}, model=model))


def floor_pass(engine, question: str, pattern: str) -> tuple[float, int]:
    """The floor of one answer: seconds of one pass over the parse prompt + ``pattern``'s tokens
    in the engine's parse slot, its KV cache emptied first; and how many tokens that was."""
    slot = engine.slots["parse"]
    tokens = engine.prompt_tokens(parse_messages(question)) + engine.llm.tokenize(
        pattern.encode(), add_bos=False, special=False)
    slot.keep(0)
    t = time.perf_counter()
    slot.eval(tokens)
    return time.perf_counter() - t, len(tokens)


def floor_ms(model: str, questions: list[str], threads: int, lora: str | None = None,
             config: str | None = None) -> dict:
    """Median time of one pass over prompt + pattern tokens, on an emptied KV cache (and the
    times of every pass, to pool over repeats)."""
    engine = engine_here(model, config, threads, lora)
    times, n_tokens = [], []
    for q in questions:
        seconds, n = floor_pass(engine, q, engine.complete("parse", parse_messages(q), time.monotonic() + 600).text)
        times.append(seconds)
        n_tokens.append(n)
    engine.close()
    return {"p50_ms": _ms(statistics.median(times)), "tokens_median": statistics.median(n_tokens), "times": times}


def fast_forward_stats(model: str, questions: list[str], threads: int, lora: str | None = None,
                       config: str | None = None) -> dict:
    """The grammar's forced tokens (``ecqa.decoding.grammars.GreedyGrammar.forced``) in the served answers:
    their share of the tokens written (the end of turn counted), and the passes per answer with
    them written in the next pass and without, on one engine in this process without drafts
    (so that each pass outside a forced run makes one choice). Whether the patterns are the same
    both ways is counted too.

    The pass-cost model: decoding is bound by reading the weights once per pass where the
    cores are many and memory is the limit (a GPU, the Orin: a pass over a few tokens costs what
    a pass over one does), so there the time after the prompt scales with the passes, and
    ``passes_ratio`` (with / without) predicts the time ratio. On a 2-core CPU a pass over k
    tokens costs more than one (``pass_ms``), which the server rows measure."""
    from ecqa.decoding.grammars import GreedyGrammar

    engine = engine_here(model, config, threads, lora, "prompt_lookup=false")
    slot = engine.slots["parse"]
    passes: dict[bool, list[int]] = {True: [], False: []}
    texts: dict[bool, list[str]] = {True: [], False: []}
    n_tokens = n_forced = 0
    try:
        for on in (True, False):
            engine.fast_forward = on
            for q in questions:
                slot.keep(0)  # the prompt's pass from the same point both ways
                before = slot.passes
                texts[on].append(engine.complete("parse", parse_messages(q), time.monotonic() + 600).text)
                passes[on].append(slot.passes - before)
        for q, text in zip(questions, texts[True]):  # which of the answer's tokens the grammar forced
            ids = engine.llm.tokenize(text.encode(), add_bos=False, special=False)
            grammar, i = GreedyGrammar(engine.guidance, engine.parse_grammar(q)), 0
            while i < len(ids):
                run = grammar.forced()
                step = run if run and ids[i:i + len(run)] == run else ids[i:i + 1]
                n_forced += len(run) if step is run else 0
                for t in step:
                    grammar.accept(t)
                i += len(step)
            n_tokens += len(ids) + 1  # the end of turn
        # what a pass over k tokens costs here, against one (the CPU's side of the pass-cost model)
        costs = pass_costs(slot, engine.prompt_tokens(parse_messages(questions[0])), range(1, 5))
    finally:
        engine.close()
    on, off = sum(passes[True]), sum(passes[False])
    return {"questions": len(questions), "forced_share": round(n_forced / max(n_tokens, 1), 3),
            "passes_per_answer": round(on / len(questions), 2),
            "passes_per_answer_without": round(off / len(questions), 2),
            "passes_ratio": round(on / off, 3) if off else None,
            "same_patterns": sum(a == b for a, b in zip(texts[True], texts[False])),
            "pass_ms": {k: _ms(c) for k, c in costs.items()}}


def bench_serve(args: argparse.Namespace) -> dict:
    from ecqa.inference.llama import check_gguf

    model = args.model or load_settings(args.config, environ={}).model
    check_gguf(model, "--model")  # before any server starts: the child's error would come back as a traceback
    if args.lora:
        check_gguf(args.lora, "--lora")
    if args.hf_model:
        check_hf_model(Path(args.hf_model))
    if args.repeats < 1:
        raise ConfigError("--repeats must be at least 1")
    if not 1 <= args.parallel <= 64:
        raise ConfigError("--parallel: 1 to 64")
    try:
        levels = [int(c) for c in args.concurrency.split(",")]
    except ValueError:
        raise ConfigError(f"--concurrency {args.concurrency!r}: comma-separated numbers (1,8)") from None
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
    if args.parallel > 1:
        jobs[f"llama-cpp parallel {args.parallel}"] = (model, [*lc, f"parallel={args.parallel}"], questions, levels)
    for name, override in (("prompt lookup on", "prompt_lookup=true"), ("no prompt lookup", "prompt_lookup=false"),
                           ("no fast forward", "fast_forward=false"), ("free names", "names=free"),
                           ("no grammar", "grammar=false"), ("no perception", "perception=false"),
                           ("no flash attention", "flash_attn=false")):
        jobs[f"llama-cpp {name}"] = (model, [*lc, override], questions, [1])
    if args.hf_model:
        jobs["transformers"] = (args.hf_model, [*t, "engine=transformers"], questions, [1])
    if args.peer:
        jobs[PEER] = (model, [], questions, levels)
    peer_settings = load_settings(args.config, t, environ={}) if args.peer else None
    names = [*jobs, "floor"]
    done: dict[str, list] = {name: [] for name in names}
    for repeat in range(args.repeats):
        for name in names if repeat % 2 == 0 else reversed(names):
            if name == "floor":
                done[name].append(floor_ms(model, questions[:16], args.threads, args.lora, args.config))
            elif name == PEER:
                done[name].append(_measure_peer(model, peer_settings, questions, levels, args.lora))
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
    result["fast_forward"] = fast_forward_stats(model, questions, args.threads, args.lora, args.config)

    def ratios(k: int | None) -> dict:
        """The targets' ratios, over the pooled rows (k None) or the k-th repeat's p50s."""
        def p50(name: str, level: int = 0):
            row = runs.get(name, [{}] * (level + 1))[level]
            return row.get("p50_ms") if k is None else (row.get("p50_ms_each_repeat") or [None] * args.repeats)[k]

        def div(a, b):
            return round(a / b, 2) if a and b else None

        floor = result["floor"]["p50_ms"] if k is None else result["floor"]["p50_ms_each_repeat"][k]
        out = {"p50_c1_over_floor": div(p50("llama-cpp"), floor),
               "p50_c1_over_no_fast_forward": div(p50("llama-cpp"), p50("llama-cpp no fast forward"))}
        if args.peer:
            out["p50_c1_over_peer"] = div(p50("llama-cpp"), p50(PEER))
            if k is None:  # throughput is pooled over the repeats only
                out[f"rps_c{levels[-1]}_over_peer"] = div(runs["llama-cpp"][-1]["rps"], runs[PEER][-1]["rps"])
                if args.parallel > 1:
                    out[f"rps_c{levels[-1]}_parallel_over_peer"] = div(
                        runs[f"llama-cpp parallel {args.parallel}"][-1]["rps"], runs[PEER][-1]["rps"])
        if args.hf_model:
            out["transformers_p50_over_llama_cpp"] = div(p50("transformers"), p50("llama-cpp"))
        return out

    result["ratios"] = ratios(None)
    result["ratios_each_repeat"] = [ratios(k) for k in range(args.repeats)]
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
    ff = result.get("fast_forward")
    if ff:
        lines.append(f"fast forward: {ff['forced_share']:.0%} of the tokens written are forced; passes per answer "
                     f"{ff['passes_per_answer']} with, {ff['passes_per_answer_without']} without (ratio "
                     f"{ff['passes_ratio']}: the time ratio where a pass costs what one token's does); same patterns "
                     f"{ff['same_patterns']}/{ff['questions']}; a pass over 1-4 tokens here {ff['pass_ms']} ms")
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
