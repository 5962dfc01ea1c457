"""The gate: train a real model for a few minutes, then run the tool users run,
``ecqa eval --model RUN/merged --data REGRESSION HUMAN --floors floors.yaml --junit ...``, and fail
when it exits 1 (a number under its floor in floors.yaml).

Every model change and every data or prompt change has to keep these numbers. The model is
SmolLM2-135M-Instruct (real pretrained weights): a random tiny model cannot learn the patterns
in minutes (measured: tiny-qwen2's answer loss only falls from 11.9 to about 5.5 in 300 steps),
so it would gate nothing.

The merged model is scored on every question (it is what gets exported and served, and a
forward without the LoRA branches is the faster one); the adapter, which must answer exactly
like it, on every eighth question: one more full evaluation would cost about 6 minutes and
catch nothing the sample does not, since a merge that breaks changes most answers.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import REPO

from ecqa.cli import main
from ecqa.eval.data import load_rows
from ecqa.eval.gate import format_gate, load_floors
from ecqa.training.config import load_train_config
from ecqa.training.merge import merge
from ecqa.training.train import train

FLOORS = REPO / "tests/regression/floors.yaml"
REGRESSION = REPO / "data/eval/regression.jsonl"
HUMAN = REPO / "data/eval/human.jsonl"  # human_dev and human_test: how the model parses people's questions
CONFIG = REPO / "configs/train/smollm2-135m-lora-cpu.yaml"
# The shipped config, short: 106 steps on 1,200 examples. One thread: half the speed of two on an
# idle 2-core machine, but when anything else competes for the cores two OpenMP threads spin-wait
# on each other (measured: 25 s a step instead of 2.3).
# Without the real questions: with 170 of them (twice) in its 106 steps, perception fell to 63% and
# the generated test to 35%, under their floors (2026-12-24); the gate keeps the recipe its floors
# were measured on until a longer run is measured for it.
OVERRIDES = ["train.max_steps=106", "data.parse_examples=1200", "data.real=null", "data.perceive_examples=100",
             "data.perceive_from_questions=400", "train.save_steps=1000", "train.threads=1"]


@pytest.fixture(scope="module")
def short_run(smollm2_dir, dataset_dir, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("regression") / "smollm2-135m-lora-cpu-short"
    cfg = load_train_config(CONFIG, [*OVERRIDES, f"data.dir={dataset_dir}", f"train.output_dir={out}"])
    return train(cfg, progress=False)


def _every_eighth(files: list[Path], out: Path) -> Path:
    """A question file of every eighth line of each file (their splits and families kept)."""
    lines = [line for f in files for line in f.read_text(encoding="utf-8").splitlines()[::8]]
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


@pytest.fixture(scope="module")
def results(short_run, tmp_path_factory) -> dict:
    """`ecqa eval` of the merged model (with the floors and a JUnit file), and of the adapter
    on a sample of the same questions."""
    out = tmp_path_factory.mktemp("gate")
    merged = merge(short_run)
    sample = _every_eighth([REGRESSION, HUMAN], out / "sample.jsonl")
    codes, reports = {}, {}
    for name, model, data, gate in (("merged", merged, [REGRESSION, HUMAN], True), ("adapter", short_run, [sample], False)):
        floors = ["--floors", str(FLOORS), "--junit", str(out / f"{name}.xml")] if gate else []
        codes[name] = main(["eval", "--model", str(model), "--data", *map(str, data), *floors,
                            "--out", str(out / name), "--batch-size", "48", "--quiet"])
        reports[name] = json.loads((out / name / "eval.json").read_text())
    return {"codes": codes, "out": out, **reports}


@pytest.mark.slow
def test_accuracy_stays_above_the_recorded_floors(results):
    gate = results["merged"]["gate"]
    print({r["metric"]: round(r["measured"], 4) for r in gate["floors"]})
    assert all(v > 0 for v in load_floors(FLOORS).values()), "a floor of 0 gates nothing"
    assert results["codes"]["merged"] == (0 if gate["passed"] else 1)
    assert gate["passed"], format_gate(gate)


@pytest.mark.slow
def test_merged_model_answers_exactly_like_the_adapter(results):
    a, m = results["adapter"]["predictions"], results["merged"]["predictions"]
    assert len(a["parse"]) >= 120 and len(a["perception"]) >= 80  # the sample covers both tasks
    assert a["parse"] == {k: m["parse"][k] for k in a["parse"]}
    assert a["perception"] == {k: m["perception"][k] for k in a["perception"]}
    out = results["out"]  # and the diff users run agrees: nothing regressed, nothing fixed
    assert main(["eval", "diff", str(out / "adapter"), str(out / "merged"), "--max-regressed", "0"]) == 0


def _gguf_parse(path: Path, rows: list[dict], lora: Path | None = None) -> tuple[list[str], list[str]]:
    from ecqa.inference.llama import LlamaModel
    from ecqa.prompts import parse_messages

    gen = LlamaModel(path, n_threads=1, lora=lora, grammar="none", readings="none")
    try:
        return gen.generate([parse_messages(r["question"]) for r in rows]), gen.finish_reasons
    finally:
        gen.close()


@pytest.fixture(scope="module")
def merged_gguf(short_run, tmp_path_factory) -> Path:
    """The trained model, merged, as an f16 GGUF."""
    from ecqa.export.convert import export

    out = tmp_path_factory.mktemp("merged-gguf")
    return out / next(iter(export(merge(short_run), out, "f16", progress=False)["files"]))


@pytest.mark.slow
@pytest.mark.llama
def test_fast_forward_writes_what_one_choice_per_token_writes(merged_gguf):
    """The tokens the grammar forces, written in one pass without a choice (the served default),
    give the patterns that one choice per pass gives, under the served grammar and levels, on a
    trained model: every third regression question (224). Not always byte for byte: a pass over
    several tokens runs other kernels than a pass over one, its logits differ by up to ~0.2 (of
    ~30), and a near tie falls the other way (the demo model: 10 of 1,046 regression and human
    questions, exact match within one question on every split; docs/serving.md). Identical on
    the tiny model, whose margins are wide (tests/test_decoding.py)."""
    from ecqa.inference.llama import LlamaModel
    from ecqa.prompts import parse_messages

    conversations = [parse_messages(r["question"]) for r in load_rows(REGRESSION)[0][::3]]
    answers, passes = {}, {}
    for fast_forward in (True, False):
        gen = LlamaModel(merged_gguf, n_threads=1, draft=0, fast_forward=fast_forward)
        try:
            answers[fast_forward] = gen.generate(conversations)
            passes[fast_forward] = gen.slots["parse"].passes
        finally:
            gen.close()
    assert len(conversations) == 224
    differ = [(c[-1]["content"], a, b) for c, a, b in zip(conversations, answers[True], answers[False]) if a != b]
    assert len(differ) <= 6, differ  # 3%: three times the rate of near ties measured on the demo model
    assert passes[True] < 0.9 * passes[False], passes  # and it saves passes: the V of each pattern at least


@pytest.mark.slow
@pytest.mark.llama
def test_parallel_decoding_writes_what_one_request_at_a_time_writes(merged_gguf):
    """Eight decoders of one batched context (``parallel: 8``), one per thread, answer every
    third regression question (224) as one decoder alone does, on a trained model. Not always
    byte for byte, for the reason fast forward is not (a pass over several sequences runs other
    kernels): at most 3%, as there."""
    from ecqa.inference.llama import LlamaModel, complete_all
    from ecqa.prompts import parse_messages

    conversations = [parse_messages(r["question"]) for r in load_rows(REGRESSION)[0][::3]]
    alone = LlamaModel(merged_gguf, n_threads=1, draft=0)
    try:
        want = alone.generate(conversations)
    finally:
        alone.close()
    first = LlamaModel(merged_gguf, n_threads=1, draft=0, parallel=8)
    decoders = [first]
    try:
        decoders += [first.fork() for _ in range(7)]
        got = complete_all(decoders, conversations)
        asked = sum(d.slots["parse"].passes for d in decoders)
        ran = first.shared.passes
    finally:
        for d in reversed(decoders):
            d.close()
    differ = [(c[-1]["content"], a, b) for c, a, b in zip(conversations, got, want) if a != b]
    assert len(differ) <= 6, differ
    assert ran < 0.5 * asked, (ran, asked)  # the passes were shared: about eight decoders to a pass


@pytest.mark.slow
@pytest.mark.llama
def test_the_trained_model_as_gguf_writes_the_same_patterns_and_stops(results, short_run, merged_gguf, tmp_path):
    """The trained model exported to GGUF (merged, and as base + LoRA adapter GGUF) answers as the
    HF model does under llama.cpp, and every answer ends at the end-of-turn token."""
    from ecqa.export.convert import export
    from ecqa.export.lora import export_lora

    rows = load_rows(REGRESSION)[0][::42]  # 16 questions across the families
    want = [results["merged"]["predictions"]["parse"][r["id"]] for r in rows]
    base = export(REPO / "checkpoints/base/smollm2-135m", tmp_path / "base", "f16", progress=False)
    lora = export_lora(short_run, tmp_path / "lora", "f16", progress=False)
    for model, adapter in [(merged_gguf, None),
                           (tmp_path / "base" / next(iter(base["files"])), tmp_path / "lora" / next(iter(lora["files"])))]:
        got, finish = _gguf_parse(model, rows, adapter)
        assert finish == ["stop"] * len(rows), (model, adapter)  # no runaway output
        assert sum(g == w for g, w in zip(got, want)) >= len(rows) - 1, list(zip(got, want))
