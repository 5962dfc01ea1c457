"""``ecqa bench e2e``: both planners over the generated test homes, end to end.

For each parser (the gold patterns, always: the upper bound; the real server through
``ecqa.client`` when a URL is given) and each planner (sequential, one-step), every question of
the chosen splits is answered in a simulated home of its scene. Reported per parser and
planner, overall, per group and per family: answer accuracy (normalised match), LLM-Match
(OpenEQA's 1-5 judge, as a percentage: mean of (score - 1) / 4), moves and looks per question.

LLM-Match needs a judge model: any OpenAI-compatible endpoint (``judge.url``). Without one the
score comes from an offline matcher that gives 5 to a normalised match and 1 otherwise; every
output says which judge scored it.

Writes ``OUT/e2e.json`` and ``OUT/e2e.png`` and prints a table.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ecqa.config import ConfigError, load_config, to_dict
from ecqa.eval import HELD_OUT_SPLITS
from ecqa.eval.data import load_rows
from ecqa.io import atomic_savefig, atomic_write_text, read_jsonl
from ecqa.pattern import PatternError, parse
from ecqa.planner.answers import answers_match
from ecqa.planner.around import gold_answer, home_around
from ecqa.planner.parsers import GoldParser, client_errors
from ecqa.planner.plan import PLANNERS
from ecqa.planner.scene import SceneGraph, load_scene
from ecqa.planner.sim import SimulatedHome

GROUPS = ("eqa", "template", "multi_step", "small_object", "people", "floor")
# Lan et al. (TCSVT 2025), LLM-Match: their planner against one-shot planning.
PAPER = {"template": {"sequential": 66.8, "one-step": 59.1}, "multi_step": {"sequential": 62.0, "one-step": 52.6}}

# OpenEQA's LLM-Match prompt (facebookresearch/open-eqa, prompts/mmbench.txt, after MMBench).
JUDGE_PROMPT = """You are an AI assistant who will help me to evaluate the response given the question and the correct answer.
To mark a response, you should output a single integer between 1 and 5 (including 1, 5).
5 means that the response perfectly matches the answer.
1 means that the response is completely different from the answer.

Example 1:
Question: Is it overcast?
Answer: no
Response: yes
Your mark: 1

Example 2:
Question: Who is standing at the table?
Answer: woman
Response: Jessica
Your mark: 3

Example 3:
Question: Are there drapes to the right of the bed?
Answer: yes
Response: yes
Your mark: 5

Your Turn:
Question: {question}
Answer: {answer}
Response: {prediction}
"""
MAX_CONSECUTIVE_ERRORS = 10  # a server or judge that fails this often in a row is down: stop the run
OFFLINE_JUDGE = "offline matcher (normalised exact match -> 5, else 1; not an LLM judge)"


@dataclass
class JudgeConfig:
    url: str | None = None  # an OpenAI-compatible base URL ("http://host:8000/v1"); None: the offline matcher
    model: str = "gpt-4o-mini"
    api_key_env: str = "OPENAI_API_KEY"  # the environment variable holding the key (none needed locally)
    timeout_s: float = 60.0


@dataclass
class E2EConfig:
    data: Path = Path("data/ecqa")  # a generated dataset: SPLIT.jsonl and homes/
    # question files instead (data/eval/human.jsonl, real.jsonl: no homes of their own): each
    # question asked in a home built around its gold pattern (ecqa.planner.around), its splits
    # named in ``splits``
    questions: list[Path] = field(default_factory=list)
    splits: list[str] = field(default_factory=lambda: ["test"])
    limit: int = 0  # questions per split (the first N); 0: all
    server: str | None = None  # an ECQA server URL: also run the real parser (the gold one always runs)
    planners: list[str] = field(default_factory=lambda: ["sequential", "one-step"])
    seed: int = 0  # occlusion draws of the simulated homes
    visibility: float = 0.7  # chance that a small thing on or under furniture is seen from the room
    budget: int = 40  # looks per question
    # with a server, n_best > 1 also runs "server+map": the planner acts on the most confident of
    # n_best readings that its map can hold, and asks back below ask_below, answered from the gold
    # (ecqa.planner.reading)
    n_best: int = 1
    ask_below: float = 0.0
    judge: JudgeConfig = field(default_factory=JudgeConfig)
    out: Path = Path("benchmarks/results/e2e")

    def validate(self) -> None:
        for p in self.planners:
            if p not in PLANNERS:
                raise ValueError(f"planners: unknown planner {p!r}; known: {sorted(PLANNERS)}")
        if not self.splits:
            raise ValueError("splits: name at least one split")
        if not 0.0 <= self.visibility <= 1.0:
            raise ValueError(f"visibility: {self.visibility} is not a probability")
        if self.limit < 0 or self.budget < 1:
            raise ValueError("limit must be >= 0 and budget >= 1")
        if not 1 <= self.n_best <= 5 or not 0.0 <= self.ask_below <= 1.0:
            raise ValueError(f"n_best {self.n_best} (1 to 5) and ask_below {self.ask_below} (a probability)")


# ---------------------------------------------------------------------------------------------
# Judges
# ---------------------------------------------------------------------------------------------
class OfflineJudge:
    label = OFFLINE_JUDGE

    def score(self, question: str, answer: str, prediction: str) -> int:
        return 5 if answers_match(prediction, answer) else 1


class LLMJudge:
    """OpenEQA's prompt through an OpenAI-compatible chat endpoint (httpx, temperature 0)."""

    def __init__(self, cfg: JudgeConfig):
        import httpx

        key = os.environ.get(cfg.api_key_env, "")
        self.client = httpx.Client(base_url=cfg.url.rstrip("/"), timeout=cfg.timeout_s,
                                   headers={"Authorization": f"Bearer {key}"} if key else {})
        self.model = cfg.model
        self.label = f"LLM judge {cfg.model} at {cfg.url}"

    def score(self, question: str, answer: str, prediction: str) -> int:
        prompt = JUDGE_PROMPT.format(question=question, answer=answer, prediction=prediction)
        r = self.client.post("/chat/completions", json={
            "model": self.model, "temperature": 0, "max_tokens": 8,
            "messages": [{"role": "user", "content": prompt}]})
        r.raise_for_status()
        text = r.json()["choices"][0]["message"]["content"]
        m = re.search(r"[1-5]", text)
        if not m:
            raise ValueError(f"the judge answered {text!r}, not a mark 1-5")
        return int(m.group())


def make_judge(cfg: JudgeConfig):
    return LLMJudge(cfg) if cfg.url else OfflineJudge()


class BenchAborted(RuntimeError):
    """The ECQA server or the judge failed too many times in a row for the run to mean anything."""


class _ErrorStreak:
    """Counts consecutive failures of one remote service and aborts the run at the limit."""

    def __init__(self, what: str, limit: int = MAX_CONSECUTIVE_ERRORS):
        self.what, self.limit, self.run = what, limit, 0

    def ok(self) -> None:
        self.run = 0

    def failed(self, error: str) -> None:
        self.run += 1
        if self.run >= self.limit:
            raise BenchAborted(f"{self.what} failed {self.run} times in a row (last: {error}); "
                               "stopping the benchmark: check that it is up and reachable")


# ---------------------------------------------------------------------------------------------
# The run
# ---------------------------------------------------------------------------------------------
def _rows_around(cfg: E2EConfig) -> tuple[list[dict], dict[str, Any], int]:
    """The questions of ``cfg.questions`` (``cfg.splits`` of them), each with a home built around
    its gold pattern and the answer the planner gives with that pattern there; those it cannot
    answer with the gold are left out, and counted."""

    parse_rows, _, _ = load_rows(cfg.questions, splits=cfg.splits)
    rows, scenes, left_out = [], {}, 0
    for r in parse_rows[:cfg.limit] if cfg.limit else parse_rows:
        pattern = parse(r["pattern"])
        doc = home_around(pattern, r["id"])
        answer, found = gold_answer(doc, r["question"], pattern, seed=cfg.seed, visibility=cfg.visibility)
        if not found:
            left_out += 1
            continue
        scenes[r["id"]] = SceneGraph.from_json(doc)
        rows.append({**r, "answer": answer, "scene_id": r["id"], "group": r["split"]})
    return rows, scenes, left_out


def _parsers(cfg: E2EConfig, rows: list[dict]) -> dict[str, Any]:
    parsers: dict[str, Any] = {"gold": GoldParser.from_rows(rows)}
    if cfg.server:
        # only with a server: the planner stays light without it
        from ecqa.client import AuthError, ClientError, ECQAClient

        api_key = os.environ.get("ECQA_API_KEY") or None
        # one quick call first (retried as every call is: a restarting server gets its seconds): a
        # server that is not there is an error now, not after the gold runs
        probe = ECQAClient(cfg.server, api_key=api_key, timeout=10.0)
        try:
            probe.models()
        except AuthError as e:
            raise BenchAborted(f"the ECQA server at {cfg.server}: {e.message}; set ECQA_API_KEY to its key") from None
        except ClientError as e:
            raise BenchAborted(f"the ECQA server at {cfg.server}: {e.message}; start it (ecqa serve) "
                               "or leave server out") from None
        finally:
            probe.close()
        parsers["server"] = ECQAClient(cfg.server, api_key=api_key)
        if cfg.n_best > 1:
            parsers["server+map"] = parsers["server"]
    return parsers


def _gold_answer(gold: str):
    """The person's answer to a question back, from the gold pattern: the option it is, or none."""

    text = parse(gold).to_text()
    return lambda question, options: next((i for i, p in enumerate(options) if p.to_text() == text), None)


def _summary(records: list[dict]) -> dict[str, Any]:
    n = len(records)
    if not n:
        return {"n": 0}
    return {"n": n,
            "accuracy": round(100 * sum(r["correct"] for r in records) / n, 2),
            # A record the judge failed to score counts as a miss (1), and is counted under judge_errors.
            "llm_match": round(100 * sum((r["score"] - 1) / 4 for r in records) / n, 2),
            "moves": round(sum(r["moves"] for r in records) / n, 3),
            "observations": round(sum(r["observations"] for r in records) / n, 3),
            "found": round(100 * sum(r["found"] for r in records) / n, 2),
            "asked": round(100 * sum(r.get("asked", False) for r in records) / n, 2),
            "errors": sum(r["error"] is not None for r in records),
            "judge_errors": sum(r.get("judge_error") is not None for r in records)}


def run_e2e(cfg: E2EConfig, progress: bool = False, write: bool = True) -> dict[str, Any]:
    """Run the benchmark; returns (and writes) the results."""

    t0 = time.time()
    if cfg.questions:
        rows, scenes, left_out = _rows_around(cfg)
    else:
        rows, left_out = [], 0
        for split in cfg.splits:
            path = Path(cfg.data) / f"{split}.jsonl"
            if not path.exists():
                raise FileNotFoundError(f"{path}: no such split (generate the dataset: ecqa data generate)")
            part = read_jsonl(path, required=("id", "question", "pattern", "answer", "scene_id", "family",
                                             "group", "split"))
            rows += part[:cfg.limit] if cfg.limit else part
        scenes = {s: load_scene(Path(cfg.data) / "homes" / f"{s}.json") for s in sorted({r["scene_id"] for r in rows})}
    maps = {s: g.known() for s, g in scenes.items()}

    judge = make_judge(cfg.judge)
    remote_errors = client_errors()
    judge_streak = _ErrorStreak(f"the judge ({judge.label})")
    records: dict[str, dict[str, list[dict]]] = defaultdict(lambda: defaultdict(list))
    examples: dict[str, list[dict]] = {}

    try:
        parsers = _parsers(cfg, rows)
    except PatternError as e:  # one line that says where, not the caret drawing
        where = f"{e.text!r}: column {e.position + 1}" if e.text is not None else f"(JSON) {e.where}"
        raise ConfigError(f"{cfg.data}: the gold pattern {where} of a question there is not valid: {e.message}") from None
    for parser_name, parser in parsers.items():
        server_streak = _ErrorStreak(f"the ECQA server at {cfg.server}")
        for planner_name in cfg.planners:
            for i, r in enumerate(rows):
                sim = SimulatedHome(scenes[r["scene_id"]], seed=cfg.seed, visibility=cfg.visibility)
                reading = {"n_best": cfg.n_best, "ask_below": cfg.ask_below, "ask": _gold_answer(r["pattern"])} \
                    if parser_name == "server+map" else {}
                planner = PLANNERS[planner_name](maps[r["scene_id"]], sim, parser, cfg.budget, **reading)
                error, asked = None, False
                try:
                    trace = planner.run(r["question"])
                    answer, moves, looks, found = trace.answer, trace.moves, trace.observations, trace.found
                    asked = trace.asked is not None
                    server_streak.ok()
                except Exception as e:  # noqa: BLE001 - a failed parse is a wrong answer, and counted
                    error = f"{type(e).__name__}: {e}"
                    answer, moves, looks, found = f"error: {error}", sim.moves, sim.observations, False
                    if isinstance(e, remote_errors):
                        server_streak.failed(error)
                judge_error = None
                try:
                    score = judge.score(r["question"], r["answer"], answer)
                    judge_streak.ok()
                except Exception as e:  # noqa: BLE001 - one network error must not end a long run
                    judge_error, score = f"{type(e).__name__}: {e}", 1
                    judge_streak.failed(judge_error)
                rec = {"id": r["id"], "family": r["family"], "group": r["group"], "split": r["split"],
                       "answer": r["answer"], "predicted": answer, "correct": answers_match(answer, r["answer"]),
                       "score": score, "moves": moves, "observations": looks, "found": found, "error": error,
                       "judge_error": judge_error, "asked": asked}
                records[parser_name][planner_name].append(rec)
                if progress and (i + 1) % 500 == 0:
                    print(f"  {parser_name}/{planner_name}: {i + 1}/{len(rows)}", file=sys.stderr)
            # the wrong answers to read, none of a held-out split (scored only to report: ecqa.eval)
            examples[f"{parser_name}/{planner_name}"] = [x for x in records[parser_name][planner_name]
                                                         if not x["correct"] and x["split"] not in HELD_OUT_SPLITS][:20]
    results: dict[str, Any] = {}
    for parser_name, by_planner in records.items():
        results[parser_name] = {}
        for planner_name, recs in by_planner.items():
            by_group, by_family = defaultdict(list), defaultdict(list)
            for x in recs:
                by_group[x["group"]].append(x)
                by_family[x["family"]].append(x)
            results[parser_name][planner_name] = {
                "overall": _summary(recs),
                "groups": {g: _summary(by_group[g]) for g in _groups(by_group)},
                "families": {f: _summary(by_family[f]) for f in sorted(by_family)}}
    out = {"benchmark": "e2e", "judge": judge.label, "config": to_dict(cfg), "questions": len(rows),
           "left_out": left_out,
           "homes": len(scenes), "seconds": round(time.time() - t0, 2), "results": results,
           "paper_llm_match": PAPER, "wrong_examples": examples}
    if write:
        write_outputs(out, Path(cfg.out))
    return out


# ---------------------------------------------------------------------------------------------
# Outputs
# ---------------------------------------------------------------------------------------------
def _groups(present) -> list[str]:
    """The question groups of the table: the generator's, in its order, then any others (the
    splits of question files) in sorted order."""
    return [g for g in GROUPS if g in present] + sorted(set(present) - set(GROUPS))


def format_table(out: dict[str, Any]) -> str:
    groups = _groups({g for r in out["results"].values() for p in r.values() for g in p["groups"]})
    head = f"{'parser/planner':22s} {'acc':>6s} {'LLM-M':>6s} {'moves':>6s} {'looks':>6s} {'asked':>6s} {'errors':>6s}  " + \
        " ".join(f"{g[:10]:>10s}" for g in groups)
    lines = [f"e2e: {out['questions']} questions in {out['homes']} homes; LLM-Match by {out['judge']}", head,
             "-" * len(head)]
    for parser_name, by_planner in out["results"].items():
        for planner_name, res in by_planner.items():
            o = res["overall"]
            cells = " ".join(f"{res['groups'][g]['llm_match']:10.1f}" if g in res["groups"] else f"{'-':>10s}"
                             for g in groups)
            lines.append(f"{parser_name + '/' + planner_name:22s} {o['accuracy']:6.1f} {o['llm_match']:6.1f} "
                         f"{o['moves']:6.2f} {o['observations']:6.2f} {o['asked']:6.1f} {_errors(o):>6s}  {cells}")
    lines.append("paper (LLM-Match, sequential vs one-step): " +
                 "; ".join(f"{g} {v['sequential']} vs {v['one-step']}" for g, v in PAPER.items()))
    return "\n".join(lines)


def _errors(summary: dict[str, Any]) -> str:
    """Planner/parser errors, and "+Nj" for answers the judge failed to score."""
    judge = summary.get("judge_errors", 0)
    return f"{summary.get('errors', 0)}" + (f"+{judge}j" if judge else "")


def plot(out: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    series = [(f"{p}/{q}", res) for p, by in out["results"].items() for q, res in by.items()]
    groups = _groups({g for _, res in series for g in res["groups"]})
    fig, ax = plt.subplots(figsize=(1.6 * len(groups) + 2, 4))
    width = 0.8 / max(1, len(series))
    for k, (name, res) in enumerate(series):
        xs = [i + k * width for i in range(len(groups))]
        ax.bar(xs, [res["groups"].get(g, {}).get("llm_match", 0) for g in groups], width, label=name)
    ax.set_xticks([i + width * (len(series) - 1) / 2 for i in range(len(groups))], groups)
    ax.set_ylabel("LLM-Match")
    ax.set_ylim(0, 100)
    ax.set_title(f"e2e, {out['questions']} questions; LLM-Match by {out['judge'].split(' (')[0]}", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    atomic_savefig(fig, path)
    plt.close(fig)


def write_outputs(out: dict[str, Any], directory: Path) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    atomic_write_text(directory / "e2e.json", json.dumps(out, indent=2) + "\n")
    plot(out, directory / "e2e.png")
    out["paths"] = {"json": str(directory / "e2e.json"), "png": str(directory / "e2e.png")}


# ---------------------------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------------------------
def add_bench_e2e_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--config", help="configs/bench/e2e.yaml (defaults < this file < flags)")
    parser.add_argument("--server", help="an ECQA server URL: also run the real parser through ecqa.client "
                        "(ECQA_API_KEY is sent when set)")
    parser.add_argument("--limit", type=int, help="the first N questions of each split")
    parser.add_argument("--out", help="output directory (default benchmarks/results/e2e)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    parser.add_argument("--json", action="store_true", help="print the results as JSON instead of the table")
    parser.add_argument("override", nargs="*", help="config overrides, key=value (visibility=0.5)")
    return parser


def load_e2e_config(args) -> E2EConfig:
    cfg = load_config(E2EConfig, args.config, getattr(args, "override", None) or ())
    if getattr(args, "server", None):
        cfg.server = args.server
    if getattr(args, "limit", None) is not None:
        cfg.limit = args.limit
    if getattr(args, "out", None):
        cfg.out = Path(args.out)
    cfg.validate()
    return cfg


def bench_e2e_main(args) -> int:
    """``ecqa bench e2e``: 0 when the run finished, 2 for bad input (the reason on stderr)."""
    try:
        cfg = load_e2e_config(args)
        out = run_e2e(cfg, progress=not getattr(args, "quiet", False))
    except (ConfigError, FileNotFoundError, ValueError, ImportError, BenchAborted) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if getattr(args, "json", False):
        print(json.dumps({k: v for k, v in out.items() if k != "wrong_examples"}, indent=2))
    else:
        print(format_table(out))
        print(f"wrote {out['paths']['json']} and {out['paths']['png']}")
    return 0
