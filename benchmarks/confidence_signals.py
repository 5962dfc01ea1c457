"""Which signal tells the parser's right answers from its wrong ones, each source of questions
apart: the answer's log-probability (what ``confidence`` is a map of) against other summaries of
its choices under the grammar (the least sure, the mean, how many under 0.9), the margin to the
runner-up answer (``n_best`` 2), and what the question shows (words no training question holds,
its length, the pattern's steps). For each, the ROC area on ``human_dev`` and on ``real_dev``;
for the log-probability with each other signal, a logistic regression fitted on one source and
scored on the other, so that a signal must carry across sources to count.

    python benchmarks/confidence_signals.py --model checkpoints/demo/export/ecqa-Q8_0.gguf

Dev splits only, by construction: a signal chosen here is then measured once on the held-out
splits by ``ecqa eval``. Prints a table; writes benchmarks/results/confidence_signals.json.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import time
from pathlib import Path

import numpy as np

from ecqa.eval.data import load_rows
from ecqa.inference.llama import LlamaModel
from ecqa.io import atomic_write_text, read_jsonl
from ecqa.pattern import PatternError, parse
from ecqa.prompts import parse_messages

DEFAULT_OUT = Path("benchmarks/results/confidence_signals.json")
SOURCES = ("human_dev", "real_dev")
_WORD = re.compile(r"[a-z0-9']+")


def _words(text: str) -> list[str]:
    return _WORD.findall(text.lower())


SIGNALS = {  # higher: surer; each of one answer's record
    "log-probability (the sum)": lambda a: a["logprob"],
    "the least sure choice": lambda a: min(a["choices"], default=0.0),
    "the mean choice": lambda a: sum(a["choices"]) / max(1, len(a["choices"])),
    "choices under 0.9 (fewer)": lambda a: -sum(c < math.log(0.9) for c in a["choices"]),
    "margin to the runner-up answer": lambda a: math.exp(a["logprob"]) - a["runner_up"],
    "unseen words (fewer)": lambda a: -a["unseen"],
    "question words (fewer)": lambda a: -a["words"],
    "pattern steps (fewer)": lambda a: -a["steps"],
}
BASE = "log-probability (the sum)"


def roc_auc(scores: list[float], right: list[bool]) -> float | None:
    """How often a right answer scores above a wrong one (ties half); None without both."""
    pos = [s for s, r in zip(scores, right) if r]
    neg = [s for s, r in zip(scores, right) if not r]
    if not pos or not neg:
        return None
    return round(sum((p > n) + 0.5 * (p == n) for p in pos for n in neg) / (len(pos) * len(neg)), 4)


def _logistic(x: np.ndarray, y: np.ndarray, l2: float = 1e-2, steps: int = 3000, lr: float = 0.1) -> np.ndarray:
    x = np.c_[x, np.ones(len(x))]
    w = np.zeros(x.shape[1])
    for _ in range(steps):
        p = 1 / (1 + np.exp(-x @ w))
        w -= lr * (x.T @ (p - y) / len(y) + l2 * np.r_[w[:-1], 0])
    return w


def cross_source(answers: list[dict], names: list[str]) -> dict[str, float | None]:
    """The ROC area on each source of ``names``' logistic regression fitted on the other source."""
    out = {}
    for fit_on, score_on in ((SOURCES[0], SOURCES[1]), (SOURCES[1], SOURCES[0])):
        a = [x for x in answers if x["split"] == fit_on]
        b = [x for x in answers if x["split"] == score_on]
        ya = np.array([x["exact"] for x in a], float)
        if not a or not b or ya.min() == ya.max():
            out[score_on] = None
            continue
        xa = np.array([[SIGNALS[n](x) for n in names] for x in a])
        xb = np.array([[SIGNALS[n](x) for n in names] for x in b])
        mu, sd = xa.mean(0), xa.std(0) + 1e-9
        w = _logistic((xa - mu) / sd, ya)
        out[score_on] = roc_auc(list(np.c_[(xb - mu) / sd, np.ones(len(xb))] @ w), [x["exact"] for x in b])
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--data", nargs="+", default=["data/eval/human.jsonl", "data/eval/real.jsonl"])
    ap.add_argument("--train", nargs="+", default=["data/ecqa/train.jsonl", "data/train/real.jsonl"],
                    help="the training questions, for the words a question holds that none of them does")
    ap.add_argument("--questions", type=int, default=None, help="at most this many of each source")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    missing = [p for p in args.train if not Path(p).is_file()]
    if missing:  # the generated training data is built by `make demo` (or `ecqa data generate`)
        ap.error(f"--train: no such file: {', '.join(missing)} (the generated data: run `make demo` first, "
                 "or name its train.jsonl)")

    rows, _, _ = load_rows(args.data, splits=list(SOURCES))
    if args.questions:
        rows = [r for s in SOURCES for r in [r for r in rows if r["split"] == s][:args.questions]]
    seen = {w for path in args.train for r in read_jsonl(path) for w in _words(r["question"])}
    model = LlamaModel(args.model, n_threads=args.threads)  # the served defaults
    answers, t0 = [], time.time()
    try:
        for r in rows:
            gen = model.complete("parse", parse_messages(r["question"]), n_best=2)
            try:
                exact = parse(gen.text).to_text() == parse(r["pattern"]).to_text()
            except PatternError:
                exact = False
            words = _words(r["question"].split("?", 1)[0] or r["question"])
            answers.append({"split": r["split"], "exact": exact, "logprob": gen.logprob or 0.0,
                            "choices": list(gen.choices),
                            "runner_up": math.exp(gen.alternatives[0][1]) if gen.alternatives else 0.0,
                            "unseen": sum(w not in seen for w in words), "words": len(words),
                            "steps": gen.text.count(" > ") + 1})
    finally:
        model.close()
    table = {name: {s: roc_auc([f(a) for a in answers if a["split"] == s], [a["exact"] for a in answers
                                                                              if a["split"] == s]) for s in SOURCES}
             for name, f in SIGNALS.items()}
    combined = {name: cross_source(answers, [BASE, name]) for name in SIGNALS if name != BASE}
    result = {"date": time.strftime("%Y-%m-%d"), "model": str(args.model), "seconds": round(time.time() - t0, 1),
              "answers": {s: sum(a["split"] == s for a in answers) for s in SOURCES},
              "accuracy": {s: round(sum(a["exact"] for a in answers if a["split"] == s)
                                    / max(1, sum(a["split"] == s for a in answers)), 4) for s in SOURCES},
              "roc_auc": table, "with_the_log_probability_fitted_on_the_other_source": combined}
    print(f"| signal | {SOURCES[0]} | {SOURCES[1]} | with the log-probability, fitted on the other source |")
    print("|---|---|---|---|")
    for name, cells in table.items():
        both = combined.get(name)
        print(f"| {name} | {cells[SOURCES[0]]} | {cells[SOURCES[1]]} | "
              + (f"{both[SOURCES[0]]} / {both[SOURCES[1]]}" if both else "") + " |")
    print(f"accuracy {result['accuracy']}; {result['answers']} answers")
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
