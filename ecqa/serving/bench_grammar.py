"""``ecqa bench grammar``: what the pattern grammar costs per token, ours against llama.cpp's.

    ecqa bench grammar                     # the Qwen2 vocabulary (151,936 tokens) and the demo GGUF's (49,152)
    ecqa bench grammar --vocab checkpoints/vendor/llama.cpp/models/ggml-vocab-qwen2.gguf --patterns 32

Decoding under a grammar asks one thing per token: the best token the grammar allows. Three
ways to answer it, timed on the same logits over the gold patterns of the regression set:
- ``llama.cpp sampler``: llama.cpp's grammar sampler over the whole vocabulary, then the best
  (what ``llama_cpp.server`` does for every token);
- ``llama.cpp best first``: the 16 best tokens through that sampler one at a time, the whole
  vocabulary only when none is legal (what ecqa did until 2026-12-18, as llama.cpp's own
  ``common_sampler`` does);
- ``llguidance``: ``ecqa.decoding.grammars.GreedyGrammar``, the mask of the whole vocabulary from
  llguidance, then the best legal token (what ecqa does now).
Each in two cases: the best token legal (a tuned model, nearly always), and the 32 best
illegal (an untuned model, or a question the model reads another way). The logits are random,
with the gold token raised above them (and in the second case 32 illegal tokens above it), so
every way should choose the gold token: the run counts the choices that are not. The grammar's set-up per
request (compiling the question's grammar) is timed too.
Writes benchmarks/results/grammar.json and prints a table. Only the vocabulary is read (a
vocab-only GGUF is enough); no model runs.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import math
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

from ecqa.io import DataError, atomic_write_text, read_jsonl

QWEN2_VOCAB = Path("checkpoints/vendor/llama.cpp/models/ggml-vocab-qwen2.gguf")
DEMO_GGUF = Path("checkpoints/demo/export/ecqa-Q8_0.gguf")
DEFAULT_OUT = Path("benchmarks/results/grammar.json")
TOP = 16  # the old best-first check's candidates
ILLEGAL = 32  # tokens raised above the gold one in the "best illegal" case


def add_bench_grammar_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--vocab", action="append",
                        help=f"a GGUF whose vocabulary to use; again for more (default: {QWEN2_VOCAB} and {DEMO_GGUF} "
                             "where they exist)")
    parser.add_argument("--data", default="data/eval/regression.jsonl", help="questions JSONL with gold patterns")
    parser.add_argument("--patterns", type=int, default=16, help="gold patterns to decode along")
    parser.add_argument("--out", default=str(DEFAULT_OUT))
    return parser


class LlamaCppGrammar:
    """llama.cpp's grammar sampler on a GBNF grammar: the whole vocabulary, or the best first."""

    def __init__(self, vocab, grammar: str, n_vocab: int):
        import llama_cpp as lc

        self.lc = lc
        self.smpl = lc.llama_sampler_init_grammar(vocab, grammar.encode(), b"root")
        if not self.smpl:
            raise ValueError("llama.cpp rejected the grammar")
        self.one = (lc.llama_token_data * 1)()
        self.buf = (lc.llama_token_data * n_vocab)()
        self.view = np.frombuffer(self.buf, dtype=np.dtype([("id", np.intc), ("logit", np.single), ("p", np.single)],
                                                           align=True))
        self.view["id"] = np.arange(n_vocab)

    def _apply(self, data, size: int) -> None:
        arr = self.lc.llama_token_data_array(data=data, size=size, selected=-1, sorted=False)
        self.lc.llama_sampler_apply(self.smpl, ctypes.byref(arr))

    def full(self, logits: np.ndarray) -> int:
        self.view["logit"], self.view["p"] = logits, 0.0
        self._apply(self.buf, len(logits))
        return int(np.argmax(self.view["logit"]))

    def allowed(self) -> np.ndarray:
        """Which tokens the grammar allows next."""
        self.view["logit"], self.view["p"] = 0.0, 0.0
        self._apply(self.buf, len(self.view))
        return self.view["logit"] != -math.inf

    def best_first(self, logits: np.ndarray) -> int:
        best = np.argpartition(-logits, TOP)[:TOP]
        for t in best[np.argsort(-logits[best], kind="stable")]:
            self.one[0].id, self.one[0].logit, self.one[0].p = int(t), float(logits[t]), 0.0
            self._apply(self.one, 1)
            if self.one[0].logit != -math.inf:
                return int(t)
        return self.full(logits)

    def accept(self, token: int) -> None:
        self.lc.llama_sampler_accept(self.smpl, token)

    def close(self) -> None:
        self.lc.llama_sampler_free(self.smpl)


def _gold(path: str, n: int) -> list[tuple[str, str]]:
    if not Path(path).is_file():
        raise FileNotFoundError(f"{path}: no such questions file (--data takes a JSONL file with gold patterns)")
    rows = [(r["question"], r["pattern"]) for r in read_jsonl(path)
            if isinstance(r, dict) and "question" in r and "pattern" in r]
    if not rows:
        raise DataError(f"{path}: no line has 'question' and 'pattern' fields")
    return rows[:n]


def bench_vocab(path: Path, gold: list[tuple[str, str]]) -> dict:
    """Per-token seconds of each way and case, along the gold patterns, under the question's grammar."""
    from llama_cpp import Llama

    llm = Llama(model_path=str(path), vocab_only=True, verbose=False)
    try:
        return _bench_vocab(llm, path, gold)
    finally:
        llm.close()


def _bench_vocab(llm, path: Path, gold: list[tuple[str, str]]) -> dict:
    from ecqa.decoding.grammars import GreedyGrammar, guidance_tokenizer, parse_grammar, parse_regex, tokenizer_words

    n_vocab, vocab = llm.n_vocab(), llm._model.vocab
    t = time.perf_counter()
    tokenizer = guidance_tokenizer(llm)
    guidance_load = time.perf_counter() - t
    known = tokenizer_words(llm)
    rng = np.random.default_rng(0)
    times: dict[str, list[float]] = {}
    setup: dict[str, list[float]] = {"llama.cpp": [], "llguidance": []}
    steps = 0
    wrong: dict[str, int] = {}  # steps where a way chose another token than the gold one

    def timed(key: str, fn, logits, gold_token):
        t = time.perf_counter()
        out = fn(logits)
        times.setdefault(key, []).append(time.perf_counter() - t)
        way = key.split("|")[0]
        wrong[way] = wrong.get(way, 0) + (out != gold_token)

    for question, pattern in gold:
        ids = llm.tokenize(pattern.encode(), add_bos=False, special=False)
        t = time.perf_counter()
        ours = GreedyGrammar(tokenizer, parse_regex(question, "question", known))
        setup["llguidance"].append(time.perf_counter() - t)
        # the masks the cases need come from a copy, so that each timed choice computes its own
        # (llguidance may keep the last mask of a state)
        probe, ours_illegal = ours.copy(), ours.copy()
        t = time.perf_counter()
        theirs = LlamaCppGrammar(vocab, parse_grammar(question, "question", known), n_vocab)
        setup["llama.cpp"].append(time.perf_counter() - t)
        try:
            for gold_token in ids:
                allowed = np.unpackbits(probe._bits().view(np.uint8), bitorder="little")[:n_vocab].astype(bool)
                theirs_allowed = theirs.allowed()
                if not (allowed[gold_token] and theirs_allowed[gold_token]):
                    raise DataError(f"{pattern!r} is not a pattern of its question's grammar ({question!r})")
                for case in ("best legal", "best illegal"):
                    logits = rng.standard_normal(n_vocab, dtype=np.float32)
                    logits[gold_token] = 20.0
                    if case == "best illegal":  # illegal to both: llguidance also refuses a token that is
                        # not the canonical tokenization of bytes the grammar forces (" " "cabinet" after "filing")
                        logits[rng.choice(np.flatnonzero(~allowed & ~theirs_allowed), ILLEGAL, replace=False)] = 30.0
                    timed(f"llama.cpp sampler|{case}", theirs.full, logits, gold_token)
                    timed(f"llama.cpp best first|{case}", theirs.best_first, logits, gold_token)
                    timed(f"llguidance|{case}", (ours if case == "best legal" else ours_illegal).choose, logits, gold_token)
                for g in (ours, ours_illegal, probe):
                    g.accept(gold_token)
                theirs.accept(gold_token)
                steps += 1
        finally:
            ours.close()
            theirs.close()
    rows = []
    for key, ts in times.items():
        way, case = key.split("|")
        rows.append({"way": way, "case": case, "us_per_token": round(statistics.median(ts) * 1e6, 1),
                     "p95_us": round(statistics.quantiles(ts, n=20)[18] * 1e6, 1) if len(ts) > 1 else None})
    return {"vocab": str(path), "n_vocab": n_vocab, "patterns": len(gold), "tokens": steps, "not_gold": wrong,
            "llguidance_tokenizer_s": round(guidance_load, 2),
            "setup_ms_per_request": {k: round(statistics.median(v) * 1e3, 2) for k, v in setup.items()},
            "rows": rows}


def bench_grammar(args: argparse.Namespace) -> dict:
    paths = [Path(p) for p in args.vocab] if args.vocab else [p for p in (QWEN2_VOCAB, DEMO_GGUF) if p.is_file()]
    if not paths:
        raise FileNotFoundError(f"no vocabulary: neither {QWEN2_VOCAB} (make setup) nor {DEMO_GGUF} (make demo); "
                                "name one with --vocab")
    from ecqa.inference.llama import check_gguf

    for p in paths:
        check_gguf(p, "--vocab")
    if args.patterns < 1:
        raise DataError("--patterns must be at least 1")
    gold = _gold(args.data, args.patterns)
    result = {"machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "load": os.getloadavg()},
              "vocabularies": [bench_vocab(p, gold) for p in paths]}
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(format_table(result))
    print(f"wrote {args.out}")
    return result


def format_table(result: dict) -> str:
    lines = []
    for v in result["vocabularies"]:
        lines.append(f"{v['vocab']} ({v['n_vocab']} tokens; {v['tokens']} tokens of {v['patterns']} gold patterns; "
                     f"choices other than the gold token {v['not_gold']}; grammar set-up per request {v['setup_ms_per_request']} ms; "
                     f"llguidance's tokenizer {v['llguidance_tokenizer_s']} s once)")
        lines.append(f"  {'way':<22} {'case':<13} {'us/token':>9} {'p95 us':>9}")
        for r in v["rows"]:
            lines.append(f"  {r['way']:<22} {r['case']:<13} {r['us_per_token']:>9} {r['p95_us'] or '-':>9}")
    return "\n".join(lines)


def bench_grammar_main(args: argparse.Namespace) -> int:
    bench_grammar(args)
    return 0
