"""Evaluate a model on its two tasks: greedy, batched generation, then scoring.

    ecqa eval --model checkpoints/runs/smollm2-135m-lora-cpu --data data/eval/regression.jsonl
    ecqa eval --model checkpoints/demo/merged --data data/ecqa --out checkpoints/demo/eval/test

``--model`` is a run directory (base + its adapter), an adapter directory, or a plain HF model
directory (a base or a merged model). ``--data`` is a JSONL file of questions (the regression
set) or a dataset directory (its test splits and perception test splits). A questions file
also gates perception: every attribute target gives an (attribute, object) pair to classify.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from tqdm import tqdm

from ecqa.config import ConfigError
from ecqa.eval.data import data_name, load_rows
from ecqa.eval.gate import check_floors, format_gate, gate
from ecqa.eval.junit import write_junit
from ecqa.eval.report import write_report
from ecqa.eval.score import score_confidence, score_parse, score_perception
from ecqa.eval.sources import ChatSource, OpenAIModel, ServerSource
from ecqa.inference.hf import HFGenerator
from ecqa.readings import label, select


def evaluate(source, parse_rows: list[dict], perc_rows: list[dict], progress: bool = True) -> dict:
    """Ask ``source`` (``ecqa.eval.sources``) every row and score. Returns the result that
    report.write_report writes. The bar shows on a terminal only (tqdm's ``disable=None``)."""

    # Each (attribute, object) pair is asked once: the prompt is the same, so is the greedy
    # answer, and the regression and human sets repeat 238 of their 764 pairs.
    pairs = [(r["attribute"], r.get("object")) for r in perc_rows]
    unique = list(dict.fromkeys(pairs))
    bar = tqdm(total=len(parse_rows) + len(unique), desc="eval", unit="q", disable=None if progress else True)
    t0 = time.perf_counter()
    parse_pred = source.parse([r["question"] for r in parse_rows], bar) if parse_rows else []
    t_parse = time.perf_counter() - t0
    answers = dict(zip(unique, source.perceive(unique, bar))) if unique else {}
    perc_pred = [answers[pair] for pair in pairs]
    bar.close()
    seconds = time.perf_counter() - t0
    parse = score_parse(parse_rows, parse_pred) if parse_rows else None
    # each answer's confidence (ecqa.confidence), where the source gives them: in its row, and measured
    confidences = getattr(source, "confidences", None) if parse_rows else None
    if confidences is not None:
        for row, c in zip(parse["rows"], confidences):
            row["confidence"] = c
        for row, lp in zip(parse["rows"], getattr(source, "logprobs", None) or ()):
            row["logprob"] = None if lp is None else round(lp, 6)  # what ecqa calibrate fits on
    return {
        "model": source.name,
        "parse": parse,
        "perception": score_perception(perc_rows, perc_pred) if perc_rows else None,
        "confidence": score_confidence(parse["rows"], confidences) if confidences is not None else None,
        "predictions": {"parse": dict(zip([r["id"] for r in parse_rows], parse_pred)),
                        "perception": dict(zip([r["id"] for r in perc_rows], perc_pred))},
        "meta": {"seconds": round(seconds, 1), "parse_seconds": round(t_parse, 1),
                 "questions": len(parse_rows), "perception_pairs": len(perc_rows),
                 "calibrated": getattr(getattr(source, "model", None), "calibration", None) is not None},
    }


def _source(model, server, openai, chat_template, lora, grammar, readings, dtype, batch_size, threads, constraint):
    """(source, engine description, report name, default report directory) for the arguments
    of ``run_eval``; a combination that makes no sense is a ConfigError."""

    remote = [flag for flag, value in (("--server", server), ("--openai", openai)) if value]
    if len(remote) > 1:
        raise ConfigError("--server and --openai: one model source at a time")
    gguf = model is not None and not remote and Path(model).suffix == ".gguf"
    readings = select(readings)  # a misspelt name is an error before anything loads
    if server:
        if model is not None or lora or grammar is not None or readings or chat_template:
            raise ConfigError("--server judges the model as that server serves it: --model, --lora, --grammar, "
                              "--readings and --chat-template are the server's settings, not eval's")
        source = ServerSource(server, api_key=os.environ.get("ECQA_API_KEY") or None)
        return source, f"ecqa serve at {server} ({source.engine})", "", Path("eval") / _dir_name(source.name)
    if openai:
        if model is None:
            raise ConfigError("--openai URL needs --model NAME: the model's name on that server")
        if lora or readings:
            raise ConfigError("--openai: --lora and --readings apply to a GGUF evaluated here")
        grammar = grammar or "question"
        source = ChatSource(OpenAIModel(openai, str(model), chat_template=chat_template,
                                        names="free" if grammar == "free" else "question",
                                        constraint="none" if grammar == "none" else constraint,
                                        api_key=os.environ.get("OPENAI_API_KEY") or None))
        suffix = "" if grammar == "none" else f".{grammar}"
        return source, f"openai at {openai}, grammar {grammar} ({constraint})", suffix, Path("eval") / _dir_name(str(model))
    if model is None:
        raise ConfigError("say what to evaluate: --model (a directory or GGUF), --server URL or --openai URL")
    model = Path(model)
    if chat_template:
        raise ConfigError("--chat-template is for --openai (the GGUF whose template renders the prompt)")
    for flag, value, needs in (("--lora", lora, "applies a GGUF adapter to a GGUF model"),
                               ("--readings", bool(readings), "redoes llama.cpp decoding"),
                               ("--grammar", grammar not in (None, "none"), "constrains llama.cpp decoding")):
        if value and not gguf:
            raise ConfigError(f"{flag} {needs}: evaluate a GGUF (ecqa export), not {model}")
    if gguf:  # the edge engine: llama.cpp over the exported file, reports beside it (MODEL.eval/DATA)
        from ecqa.inference.llama import LlamaModel

        grammar = grammar or "none"
        source = ChatSource(LlamaModel(model, n_threads=threads, lora=lora, grammar=grammar, readings=readings))
        engine = "llama.cpp" + ("" if grammar == "none" else f", grammar {grammar}") + \
            ("" if not readings else f", readings {label(readings)}")
        suffix = ("" if grammar == "none" else f".{grammar}") + ("" if not readings else f".readings-{label(readings)}")
        return source, engine, suffix, model.with_name(model.stem + (f"+{Path(lora).stem}" if lora else "") + ".eval")

    return ChatSource(HFGenerator(model, dtype=dtype, batch_size=batch_size)), "transformers", "", model / "eval"


def _dir_name(name: str) -> str:
    """A served model's name as one directory name (llama.cpp's server names a model by its path)."""
    return "".join(c if c.isalnum() or c in "-_.+@" else "_" for c in Path(name).name or name) or "model"


def run_eval(model: str | Path | None, data, out: str | Path | None = None, batch_size: int = 32,
             limit: int | None = None, progress: bool = True, dtype: str = "float32",
             threads: int | None = None, lora: str | Path | None = None, grammar: str | None = None,
             readings: str = "none", server: str | None = None, openai: str | None = None,
             chat_template: str | None = None, constraint: str = "grammar",
             floors: dict[str, float] | None = None, junit: str | Path | None = None,
             splits: list[str] | None = None) -> dict:
    """Evaluate a model on ``data`` (question files or dataset directories, ``ecqa.eval.data``)
    and write the report (eval.json, eval.md, charts) to ``out``. The model is one of:

    - ``model``: a HF directory (run, adapter, merged or base) or a GGUF file. ``threads`` is
      llama.cpp's (default half the cores); ``lora`` a GGUF LoRA adapter on top of a GGUF;
      ``grammar`` (GGUF): "none" (default, the model alone), "free", or "question" (the served
      decoding), its report at ``DATA.GRAMMAR``; ``readings`` "all" as the server's default
      (``ecqa.readings.select``: "none", the default here, names, or all but some).
    - ``server``: a running ``ecqa serve`` (``ECQA_API_KEY`` is sent when set).
    - ``openai`` with ``model`` the remote name: an OpenAI-compatible server asked as ``ecqa
      serve``'s openai engine asks it (``grammar`` default "question"; ``constraint`` grammar
      or guided_regex; ``chat_template`` a GGUF to render the prompt; ``OPENAI_API_KEY``).

    ``floors`` (``ecqa.eval.gate``) are checked against the data before the model answers, and
    the verdict is ``result["gate"]``; ``junit``: also write one JUnit test case per question.
    ``splits``: score only the rows of these splits (``human_dev``, ``test``...).
    """

    if floors is not None and limit:
        raise ConfigError("--floors with --limit: a gate holds on the whole question set, not on its first rows")
    # where the results go, checked before the model answers: a wrong path must not cost the run
    for flag, path, is_dir in (("--out", out, True), ("--junit", junit, False)):
        if path is not None and Path(path).exists() and Path(path).is_dir() != is_dir:
            raise ConfigError(f"{flag} {path}: a {'file' if is_dir else 'directory'}, but {flag} takes a "
                              f"{'directory' if is_dir else 'file path (e.g. eval.xml)'}")
    parse_rows, perc_rows, source_of_perception = load_rows(data, limit, splits)
    if floors is not None:
        check_floors(floors, parse_rows, perc_rows, "--floors")
    source, engine, suffix, default_out = _source(model, server, openai, chat_template, lora, grammar, readings, dtype,
                                                  batch_size, threads, constraint)
    try:
        result = evaluate(source, parse_rows, perc_rows, progress)
    finally:
        source.close()
    result["meta"].update({"data": str(data) if isinstance(data, (str, Path)) else [str(d) for d in data],
                           "perception_source": source_of_perception, "engine": engine,
                           "splits": list(splits) if splits else None})
    if getattr(getattr(source, "model", None), "draft_tokens", None) is not None:  # llama.cpp: lookup drafts per pass (auto: this host's pick)
        result["meta"]["draft_tokens"] = source.model.draft_tokens
    if floors is not None:
        result["gate"] = gate(result, floors)
    out = Path(out) if out is not None else default_out / (data_name(data) + suffix)
    result["paths"] = {k: str(v) for k, v in write_report(result, out).items()}
    if junit is not None:
        result["paths"]["junit"] = str(write_junit(result, junit))
    return result


def headline(result: dict) -> str:
    parts = []
    if result.get("parse"):
        o = result["parse"]["overall"]
        parts.append(f"exact match {o['exact_match']:.1%}, valid {o['valid']:.1%}, target {o['target_accuracy']:.1%}")
        for split, m in result["parse"]["by_split"].items():
            parts.append(f"  {split}: exact {m['exact_match']:.1%} (n={m['n']})")
    if result.get("perception"):
        parts.append(f"perception {result['perception']['accuracy']:.1%} (n={result['perception']['n']})")
    if result.get("gate"):
        parts.append(format_gate(result["gate"]))
    return "\n".join(parts)
