"""The main job, end to end on the embedded default: ``make demo`` runs this.

    ecqa demo --config configs/demo/smollm2-135m-cpu.yaml [--force]

Stages, each a call to the function behind its own ``ecqa`` command, in this order: prepare the
base model, generate the dataset, LoRA-train, merge, export GGUF and quantize, evaluate the
GGUFs as they are served (under the grammar over each question's words, lexicon levels): the
served one on the generated and the human-written questions, each other one on the
human-written ones, serve the ``serve_quant`` file on loopback, plan answers for a few questions of a sample
home through the server,
then print one summary table and stop the server. A stage whose output is already there is
skipped, so a second run takes seconds; ``--force`` redoes every stage. What each stage took
goes to ``OUT/demo.json`` next to its outputs.
"""

from __future__ import annotations

import json
import socket
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ecqa.confidence import CalibrationError, calibration_path
from ecqa.config import ConfigError, load_config
from ecqa.datagen.generate import generate, load_data_config
from ecqa.eval import DEFAULT_DATA
from ecqa.eval.calibrate import FIT_SPLITS, calibrate
from ecqa.eval.data import load_rows
from ecqa.eval.run import run_eval
from ecqa.io import atomic_write_text, read_jsonl
from ecqa.planner.answers import normalise_answer
from ecqa.planner.plan import run_question
from ecqa.planner.scene import load_scene
from ecqa.serving.settings import load_settings
from ecqa.training.config import load_train_config
from ecqa.training.data import load_real_examples
from ecqa.training.merge import merge
from ecqa.training.models import BASE_DIR, REGISTRY, PrepareError, is_prepared, prepare
from ecqa.training.train import train


@dataclass
class DemoConfig:
    out: Path = Path("checkpoints/demo")                       # adapter, merged model, GGUFs, reports
    base_model: str = "smollm2-135m"                           # a name of `ecqa model list`
    data_config: Path = Path("configs/data/ecqa.yaml")
    data_dir: Path = Path("data/ecqa")                         # generated once, shared with `ecqa train`
    data_overrides: list[str] = field(default_factory=list)
    train_config: Path = Path("configs/train/smollm2-135m-lora-cpu.yaml")
    train_overrides: list[str] = field(default_factory=list)  # output_dir and data.dir are set by the demo
    regression: list[Path] = field(default_factory=lambda: [Path(p) for p in DEFAULT_DATA])  # generated + human
    eval_splits: list[str] = field(default_factory=list)     # the served file's splits (empty: all)
    # the other quantizations are scored on the questions people wrote only: what fewer bits cost
    # where it matters, in a minute and a half instead of five (`ecqa eval` scores them on all)
    quant_data: list[Path] = field(default_factory=lambda: [Path(DEFAULT_DATA[1])])
    eval_limit: int | None = None                              # only the first N regression questions (CI)
    outtype: str = "f16"                                       # the converter's type, the quantizer's input
    quants: list[str] = field(default_factory=lambda: ["Q8_0", "Q4_K_M"])
    serve_quant: str = "Q8_0"                                  # the file the server and the planner use
    threads: int = 2                                           # llama.cpp threads (eval, server)
    serve_config: Path = Path("configs/serve/demo.yaml")       # the server's settings; the model is set here
    scene: str = "test-00000"                                  # the sample home, under DATA_DIR/homes
    questions: int = 6                                         # test questions of that home, of different families
    port: int = 0                                              # 0: a free port on 127.0.0.1
    ready_timeout_s: float = 120.0                             # for the server to load the model

    def validate(self) -> None:
        from ecqa.export.quantize import parse_quants

        self.quants = parse_quants(self.quants)
        if self.serve_quant not in self.quants:
            raise ValueError(f"serve_quant {self.serve_quant} is not among quants {self.quants}")
        if self.questions < 1:
            raise ValueError("questions must be at least 1")


@dataclass
class Paths:
    out: Path

    @property
    def run(self) -> Path:
        return self.out / "run"

    @property
    def merged(self) -> Path:
        return self.out / "merged"

    @property
    def export(self) -> Path:
        return self.out / "export"

    def eval(self, name: str) -> Path:
        return self.out / "eval" / name

    def gguf(self, type_: str) -> Path:
        return self.export / f"ecqa-{type_}.gguf"


# ------------------------------------------------------------------------------------------
# The stages: each returns what the summary shows; `done` says whether its outputs are there.


def _prepare(cfg: DemoConfig, p: Paths) -> dict:
    return {"path": str(prepare(cfg.base_model, out=BASE_DIR / cfg.base_model))}


def _prepared(cfg: DemoConfig, p: Paths) -> bool:
    return is_prepared(BASE_DIR / cfg.base_model)


def _data(cfg: DemoConfig, p: Paths, force: bool) -> dict:
    manifest = generate(load_data_config(cfg.data_config, cfg.data_overrides), cfg.data_dir, force=force)
    return {"counts": manifest["counts"]}


def _train_config(cfg: DemoConfig, p: Paths):
    return load_train_config(cfg.train_config, [*cfg.train_overrides, f"train.output_dir={p.run}",
                                                f"data.dir={cfg.data_dir}"])


def _train(cfg: DemoConfig, p: Paths, force: bool) -> dict:
    run = train(_train_config(cfg, p), force=force)
    summary = json.loads((run / "train.json").read_text())
    return {k: summary.get(k) for k in ("steps", "examples", "tokens_non_padding", "tokens_per_second")}


def _merge(cfg: DemoConfig, p: Paths, force: bool) -> dict:
    return {"path": str(merge(p.run, out=p.merged, force=force))}


def _eval(model: Path, out: Path, cfg: DemoConfig, data: list[Path], splits: list[str] | None) -> dict:
    result = run_eval(model, data, out=out, limit=cfg.eval_limit, threads=cfg.threads, grammar="question",
                      readings="all", splits=splits or None)
    return _scores(result)


def _eval_file(cfg: DemoConfig, p: Paths, quant: str) -> dict:
    if quant == cfg.serve_quant:
        return _eval(p.gguf(quant), p.eval(quant), cfg, cfg.regression, cfg.eval_splits)
    return _eval(p.gguf(quant), p.eval(quant), cfg, cfg.quant_data, None)


def _scores(result: dict) -> dict:
    if not result.get("parse"):
        raise ValueError("the evaluation has no parse results (an empty regression set?)")
    o = result["parse"]["overall"]
    return {"exact_match": o["exact_match"], "valid": o["valid"], "target_accuracy": o["target_accuracy"],
            "by_split": {k: m["exact_match"] for k, m in result["parse"]["by_split"].items()},
            "perception": result["perception"]["accuracy"] if result.get("perception") else None,
            "questions": result["meta"]["questions"], "seconds": result["meta"]["seconds"]}


def _calibrate(cfg: DemoConfig, p: Paths) -> dict:
    splits = tuple(s for s in FIT_SPLITS if s in cfg.eval_splits)
    try:
        out = calibrate(p.gguf(cfg.serve_quant), report=p.eval(cfg.serve_quant) / "eval.json", splits=splits)
    except CalibrationError as e:  # a model right (or wrong) on every dev question: its raw confidence is served
        return {"not_fitted": str(e)}
    return {"temperature": out["temperature"], "path": out["path"],
            **{k: out[k]["calibrated"] for k in ("fit", "held_out") if k in out}}


def _evaluated(out: Path, splits: list[str] | None) -> bool:
    """Scored before, on the same splits (a changed ``eval_splits`` scores again)."""
    path = out / "eval.json"
    return path.exists() and json.loads(path.read_text())["meta"].get("splits") == (list(splits) if splits else None)


def _export(cfg: DemoConfig, p: Paths, force: bool) -> dict:
    from ecqa.export.convert import export

    manifest = export(p.merged, p.export, cfg.outtype, cfg.quants, force=force, name="ecqa", threads=cfg.threads)
    return {"files": {name: {"type": r["type"], "mib": round(r["bytes"] / 2**20, 1),
                             "bits_per_weight": round(r["bits_per_weight"], 2)} for name, r in manifest["files"].items()}}


def _exported(cfg: DemoConfig, p: Paths) -> bool:
    return (p.export / "manifest.json").exists() and all(p.gguf(q).exists() for q in cfg.quants)


class _TimedParser:
    """The client, with the wall time of each parse request kept (the latency the robot sees)."""

    def __init__(self, client):
        self.client, self.parse_ms = client, []

    def parse(self, question: str):
        t0 = time.perf_counter()
        try:
            return self.client.parse(question)
        finally:
            self.parse_ms.append((time.perf_counter() - t0) * 1000)

    def perceive(self, attribute: str, obj: str | None = None) -> str:
        return self.client.perceive(attribute, obj)


def sample_questions(data_dir: Path, scene: str, n: int) -> list[dict]:
    """Up to ``n`` test questions about ``scene``, one per family first, in file order."""
    rows = [r for r in read_jsonl(data_dir / "test.jsonl") if r["scene_id"] == scene]
    if not rows:
        raise ValueError(f"{data_dir / 'test.jsonl'}: no question about {scene}")
    picked, families = [], set()
    for r in rows:
        if r["family"] not in families:
            picked.append(r)
            families.add(r["family"])
    picked += [r for r in rows if r not in picked]
    return picked[:n]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _serve_and_plan(cfg: DemoConfig, p: Paths, log: Callable[[str], None]) -> dict:
    """Start `ecqa serve` on loopback with the quantized file, answer the sample questions through
    it with the sequential planner in the simulated home, print each trace, stop the server."""

    from ecqa.client import ClientError, ECQAClient

    scene = load_scene(cfg.data_dir / "homes" / f"{cfg.scene}.json")
    rows = sample_questions(cfg.data_dir, cfg.scene, cfg.questions)
    port = cfg.port or _free_port()
    server_log = cfg.out / "server.log"
    cmd = [sys.executable, "-m", "ecqa", "serve", "--config", str(cfg.serve_config),
           "--model", str(p.gguf(cfg.serve_quant)), "--host", "127.0.0.1", "--port", str(port),
           f"n_threads={cfg.threads}"]
    with open(server_log, "w") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    client = ECQAClient(url, timeout=60.0)
    try:
        deadline = time.monotonic() + cfg.ready_timeout_s
        while not _ready(client):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"the server did not become ready at {url}; see {server_log}")
            time.sleep(0.25)
        log(f"[serve] {p.gguf(cfg.serve_quant).name} at {url}")
        timed, answers = _TimedParser(client), []
        for row in rows:
            try:
                trace = run_question(scene, row["question"], timed)
                answer = trace.answer
                log(trace.format())
            except ClientError as e:  # e.g. ModelError: the pattern was cut off at max_tokens
                answer = f"({type(e).__name__}: {e})"
                log(f"question: {row['question']}\n{answer}")
            ok = normalise_answer(answer) == normalise_answer(row["answer"])
            log(f"gold: {row['answer']} -> {'correct' if ok else 'wrong'}\n")
            answers.append({"question": row["question"], "family": row["family"], "answer": answer,
                            "gold": row["answer"], "correct": ok})
    finally:
        client.close()
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
    ms = sorted(timed.parse_ms)
    return {"url": url, "model": str(p.gguf(cfg.serve_quant)), "answers": answers,
            "answer_accuracy": sum(a["correct"] for a in answers) / len(answers),
            "parse_ms_p50": round(statistics.median(ms), 1) if ms else None,
            "parse_ms_max": round(ms[-1], 1) if ms else None}


def _ready(client) -> bool:
    try:
        return client.ready()
    except Exception:  # noqa: BLE001 - not up yet: connection refused, reset, ...
        return False


# ------------------------------------------------------------------------------------------
# The driver


def _check_inputs(cfg: DemoConfig, p: Paths) -> None:
    """The configs and files the later stages read, read now: a typo in the serve config is an
    error before the hour of training, not after it."""

    if cfg.base_model not in REGISTRY:
        raise PrepareError(f"base_model {cfg.base_model!r}: not a base model; known: {', '.join(REGISTRY)}")
    load_data_config(cfg.data_config, cfg.data_overrides)
    data = _train_config(cfg, p).data
    if data.real:  # the real questions it trains on, before the data stage's minute
        load_real_examples(data.real, data.real_examples, data.real_repeat, 0)
    load_settings(cfg.serve_config, [f"n_threads={cfg.threads}"], model=str(p.gguf(cfg.serve_quant)))
    load_rows(cfg.regression, splits=cfg.eval_splits or None)  # every line, as the eval stages read them
    load_rows(cfg.quant_data)
    if cfg.out.exists() and not cfg.out.is_dir():
        raise ConfigError(f"out: {cfg.out} is a file, not a directory")


def run_demo(cfg: DemoConfig, force: bool = False, log: Callable[[str], None] = print) -> dict:
    """Run every stage (skipping those already done unless ``force``); return the summary."""
    cfg.validate()
    p = Paths(cfg.out)
    _check_inputs(cfg, p)
    cfg.out.mkdir(parents=True, exist_ok=True)
    stages: list[tuple[str, Callable[[], bool], Callable[[bool], dict]]] = [
        ("prepare", lambda: _prepared(cfg, p), lambda f: _prepare(cfg, p)),
        ("data", lambda: (cfg.data_dir / "manifest.json").exists(), lambda f: _data(cfg, p, f)),
        ("train", lambda: (p.run / "adapter" / "adapter_config.json").exists(), lambda f: _train(cfg, p, f)),
        ("merge", lambda: (p.merged / "merge.json").exists(), lambda f: _merge(cfg, p, f)),
        ("export", lambda: _exported(cfg, p), lambda f: _export(cfg, p, f)),
        # every file as it would be served (under the grammar over each question's own words,
        # known names at the lexicon's level): what a robot gets from it. The served one on the
        # human-written and generated test questions; each other one (what its quantization
        # costs) on the human-written ones. The merged HF model is not scored here: `python -m
        # ecqa.export.fidelity` compares it with its GGUFs, the model alone.
        *[(f"eval {q}", (lambda q=q: _evaluated(p.eval(q), cfg.eval_splits if q == cfg.serve_quant else None)),
           (lambda f, q=q: _eval_file(cfg, p, q)))
          for q in cfg.quants],
        # the served file's confidence, fitted on its answers to the dev splits just scored (where
        # eval_splits names one: people's dev questions, human_dev or real_dev)
        *([("calibrate", lambda: calibration_path(p.gguf(cfg.serve_quant)).exists(), lambda f: _calibrate(cfg, p))]
          if set(cfg.eval_splits or ()) & set(FIT_SPLITS) else []),
    ]
    record_path = cfg.out / "demo.json"
    record = json.loads(record_path.read_text()) if record_path.exists() and not force else {"stages": {}}
    names = [name for name, _, _ in stages]  # a stage an older ecqa ran under another name is dropped
    record["stages"] = {k: record["stages"][k] for k in names if k in record["stages"]}
    redo = force
    for name, done, run in stages:
        # Once a stage has run, its outputs are new, so every stage after it runs again too:
        # a regenerated dataset is trained on, a new adapter merged, exported and evaluated.
        if done() and not redo:
            log(f"[{name}] done before, skipped")
            record["stages"].setdefault(name, {})["skipped"] = True
            continue
        log(f"[{name}] ...")
        t0 = time.perf_counter()
        result = run(redo)
        redo = True
        seconds = round(time.perf_counter() - t0, 1)
        record["stages"][name] = {"seconds": seconds, "skipped": False, **result}
        log(f"[{name}] {seconds} s")
        _save(record_path, record)
    # Serving and planning always run: they are the check that the files work, and take seconds.
    log("[serve + plan] ...")
    t0 = time.perf_counter()
    record["stages"]["serve + plan"] = {**_serve_and_plan(cfg, p, log), "skipped": False}
    record["stages"]["serve + plan"]["seconds"] = round(time.perf_counter() - t0, 1)
    record["summary"] = summary(cfg, p, record)
    _save(record_path, record)
    log(format_summary(record))
    return record


def summary(cfg: DemoConfig, p: Paths, record: dict) -> dict:
    """Accuracy per stage (from the reports on disk, so skipped stages count too) and sizes."""
    rows = {}
    for name in cfg.quants:
        path = p.eval(name) / "eval.json"
        if path.exists():
            rows[name] = _scores(json.loads(path.read_text()))
    sizes = {}
    if (p.export / "manifest.json").exists():
        files = json.loads((p.export / "manifest.json").read_text())["files"]
        sizes = {r["type"]: round(r["bytes"] / 2**20, 1) for r in files.values() if r["kind"] == "model"}
    plan = record["stages"].get("serve + plan", {})
    cal = record["stages"].get("calibrate", {})
    return {"accuracy": rows, "size_mib": sizes, "served": cfg.serve_quant,
            "confidence": {k: cal[k] for k in ("temperature", "fit", "held_out") if k in cal},
            "answer_accuracy": plan.get("answer_accuracy"), "questions_answered": len(plan.get("answers", [])),
            "parse_ms_p50": plan.get("parse_ms_p50"),
            "stage_seconds": {k: v.get("seconds") for k, v in record["stages"].items()}}


def format_summary(record: dict) -> str:
    s = record["summary"]
    # People's questions first: the real ones (public datasets, split by source) and those written
    # here say how the model parses speech; the generated test split how well it learned the generator.
    lines = ["", "| model | real dev | real test | human dev | human test | generated test | all scored | questions "
             "| valid | target | perception | size (MiB) | eval (s) |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

    def pct(x):
        return f"{x:.1%}" if x is not None else "-"

    for name, r in s["accuracy"].items():
        size = s["size_mib"].get(name, "")
        split = r.get("by_split", {})
        lines.append(f"| {name} | {pct(split.get('real_dev'))} | {pct(split.get('real_test'))} | "
                     f"{pct(split.get('human_dev'))} | {pct(split.get('human_test'))} | "
                     f"{pct(split.get('test'))} | {pct(r['exact_match'])} | {r['questions']} | {pct(r['valid'])} | "
                     f"{pct(r['target_accuracy'])} | {pct(r['perception'])} | {size} | {r['seconds']} |")
    held = s.get("confidence", {}).get("held_out")
    if held:
        lines.append(f"\nconfidence of the {s['served']} answers (temperature {s['confidence']['temperature']}), held-out "
                     f"questions: ROC area {held['roc_auc']}, ECE {held['ece']}, the 80% most confident "
                     f"{held['accuracy_at_80']:.1%} right (all: {held['accuracy']:.1%})")
    if s.get("answer_accuracy") is not None:
        lines.append(f"\nplanner through the {s['served']} server: {s['answer_accuracy']:.0%} of "
                     f"{s['questions_answered']} answers right, parse latency p50 {s['parse_ms_p50']} ms")
    lines += ["", "| stage | seconds |", "|---|---|"]
    lines += [f"| {k} | {v if v is not None else '-'} |" for k, v in s["stage_seconds"].items()]
    return "\n".join(lines)


def _save(path: Path, record: dict) -> None:
    atomic_write_text(path, json.dumps(record, indent=2) + "\n")


def load_demo_config(path: str | Path | None, overrides=()) -> DemoConfig:
    return load_config(DemoConfig, path, overrides)
