"""Expected failures are one clear line: every command turns a missing or malformed file, a bad
line, a model that will not load or a bad setting into exit 2 and one ``error: ...`` line that
names the file, before any heavy work starts. ``ecqa.cli.main`` in-process, one row a failure.

Covered elsewhere, so not here: ``ecqa serve`` on a non-GGUF and on a port in use
(tests/serving), ``ecqa eval --data`` with a bad line (tests/eval/test_question_files.py), bad
``--floors`` files (tests/eval/test_gate.py). ``ecqa pattern check`` answers an invalid pattern
with exit 1 and a caret under the column, by design (tests/test_cli_pattern.py); ``pattern
grammar`` and ``model list`` read no input.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecqa.cli import main

REPO = Path(__file__).resolve().parents[1]
TRAIN_CONFIG = REPO / "configs/train/tiny-qwen2-cpu.yaml"
SERVE_CONFIG = REPO / "configs/serve/tiny.yaml"
DEMO_CONFIG = REPO / "configs/demo/tiny-qwen2-ci.yaml"
REGRESSION = REPO / "data/eval/regression.jsonl"

QUESTION = {"question": "What colour is the sofa upstairs?", "pattern": "V1 upstairs > V3 sofa > A colour"}
HOME = {"format": "ecqa-home/1", "scene_id": "t-0", "relations": [], "nodes": [
    {"id": "f", "level": 1, "name": "ground floor", "kind": "ground", "parent": None, "relation": None,
     "known": True, "attributes": {}},
    {"id": "k", "level": 2, "name": "kitchen", "kind": "kitchen", "parent": "f", "relation": "in",
     "known": True, "attributes": {}}]}
E2E_ROW = {"id": "test-0", "question": "Which floor is the kitchen on?", "pattern": "V2 kitchen > V1 ?",
           "answer": "ground floor", "scene_id": "t-0", "family": "f", "group": "g", "split": "test"}


def _files(t: Path) -> None:
    """The malformed inputs, under ``t``: every row below names some of them."""
    (t / "bad.yaml").write_text("a: [1\n")
    (t / "adir").mkdir()
    (t / "fake.gguf").write_text("not a model\n")
    (t / "gguf.gguf").write_bytes(b"GGUF" + bytes(60))  # passes the magic check, loads nothing
    (t / "q.jsonl").write_text(json.dumps(QUESTION) + "\n")
    (t / "noq.jsonl").write_text('{"text": "no question field"}\n')
    # a dataset whose train split has a bad line; one whose rows lack their fields
    (t / "ds").mkdir()
    (t / "ds/manifest.json").write_text("{}\n")
    (t / "ds/train.jsonl").write_text(json.dumps({**QUESTION, "family": "f"}) + "\n{bad\n")
    (t / "ds/test.jsonl").write_text(json.dumps({**QUESTION, "family": "f"}) + "\n")
    (t / "good").mkdir()
    (t / "good/manifest.json").write_text("{}\n")
    (t / "good/train.jsonl").write_text(json.dumps({**QUESTION, "family": "f"}) + "\n")
    (t / "rows").mkdir()
    (t / "rows/train.jsonl").write_text('{"a": 1}\n')
    (t / "rows/test.jsonl").write_text('{"a": 1}\n')
    (t / "rows_int").mkdir()
    (t / "rows_int/train.jsonl").write_text(json.dumps({**QUESTION, "question": 3, "template": "f/t1"}) + "\n")
    # a benchmark dataset: one question in one home
    (t / "e2e/homes").mkdir(parents=True)
    (t / "e2e/test.jsonl").write_text(json.dumps(E2E_ROW) + "\n")
    (t / "e2e/homes/t-0.json").write_text(json.dumps(HOME))
    (t / "e2e_bad/homes").mkdir(parents=True)
    (t / "e2e_bad/test.jsonl").write_text(json.dumps({**E2E_ROW, "pattern": "V2 kitchen > V2 ?"}) + "\n")
    (t / "e2e_bad/homes/t-0.json").write_text(json.dumps(HOME))
    # runs: an adapter_config.json that is not JSON; one whose base model is not here
    (t / "run_bad/adapter").mkdir(parents=True)
    (t / "run_bad/adapter/adapter_config.json").write_text("{bad\n")
    (t / "run_nobase/adapter").mkdir(parents=True)
    (t / "run_nobase/adapter/adapter_config.json").write_text(
        json.dumps({"peft_type": "LORA", "base_model_name_or_path": str(t / "nosuch_base")}))
    (t / "base").mkdir()  # passes the model.base check of `ecqa train`
    (t / "base/config.json").write_text("{}\n")
    (t / "report.json").write_text(json.dumps({"parse": {"rows": 3}}))


# (id, argv, the file the error line names, what else it says); {t} is the test's tmp_path
CASES = [
    ("data generate: bad YAML", ["data", "generate", "--config", "{t}/bad.yaml", "--out", "{t}/out"],
     "{t}/bad.yaml", "not valid YAML: line 2, column 1"),
    ("data generate: config is a directory", ["data", "generate", "--config", "{t}/adir", "--out", "{t}/out"],
     "{t}/adir", "a directory, not a YAML config file"),
    ("data generate: override not YAML", ["data", "generate", "--config", str(REPO / "configs/data/ecqa.yaml"),
                                          "--out", "{t}/out", "seed=[1"],
     "seed=[1", "not valid YAML"),
    ("data stats: bad line", ["data", "stats", "{t}/ds"], "{t}/ds/train.jsonl:2", "not a JSON line"),
    ("data stats: no such tokenizer", ["data", "stats", "{t}/good", "--tokenizer", "{t}/nosuch_tok"],
     "{t}/nosuch_tok", "no such tokenizer directory"),
    ("data stats: not a tokenizer", ["data", "stats", "{t}/good", "--tokenizer", "{t}/adir"],
     "{t}/adir", "not a Hugging Face tokenizer directory (no tokenizer_config.json)"),
    ("data coverage: no such split", ["data", "coverage", "{t}/ds", "--splits", "nosuch"],
     "{t}/ds/nosuch.jsonl", "no such split"),
    ("data coverage: row lacks a field", ["data", "coverage", "{t}/rows"],
     "{t}/rows/train.jsonl:1", "no 'question' field"),
    ("data coverage: question not a string", ["data", "coverage", "{t}/rows_int"],
     "{t}/rows_int/train.jsonl", "its 'question' is not a string"),
    ("data regression: row lacks a field", ["data", "regression", "{t}/rows", "--out", "{t}/r.jsonl"],
     "{t}/rows/test.jsonl:1", "no 'question' field"),
    ("data regression: --out a directory", ["data", "regression", "{t}/ds", "--out", "{t}/adir"],
     "{t}/adir", "is a directory"),
    ("model prepare: source not a GGUF", ["model", "prepare", "smollm2-135m", "--source", "{t}/fake.gguf"],
     "{t}/fake.gguf", "not a GGUF file"),
    ("model prepare: vocab not a GGUF", ["model", "prepare", "qwen2-tokenizer", "--source", "{t}/fake.gguf"],
     "{t}/fake.gguf", "not a GGUF file"),
    ("model prepare: no such source dir", ["model", "prepare", "qwen2.5-7b-instruct", "--source", "{t}/nosuch"],
     "{t}/nosuch", "no such directory"),
    ("train: bad YAML", ["train", "--config", "{t}/bad.yaml"], "{t}/bad.yaml", "not valid YAML"),
    ("train: no base model", ["train", "--config", str(TRAIN_CONFIG), "train.output_dir={t}/run",
                              "model.base={t}/nosuch_base"],
     "{t}/nosuch_base", "ecqa model prepare"),
    ("train: no data", ["train", "--config", str(TRAIN_CONFIG), "train.output_dir={t}/run", "model.base={t}/base",
                        "data.dir={t}/nosuch_data"],
     "{t}/nosuch_data/train.jsonl", "ecqa data generate"),
    ("train: output_dir a file", ["train", "--config", str(TRAIN_CONFIG), "train.output_dir={t}/fake.gguf",
                                  "model.base={t}/base", "data.dir={t}/ds"],
     "{t}/fake.gguf", "train.output_dir"),
    ("merge: adapter config not JSON", ["merge", "{t}/run_bad"],
     "{t}/run_bad/adapter/adapter_config.json", "not valid JSON"),
    ("merge: base model not here", ["merge", "{t}/run_nobase"], "{t}/nosuch_base", "ecqa model prepare"),
    ("eval: adapter config not JSON", ["eval", "--model", "{t}/run_bad", "--data", "{t}/q.jsonl", "--out", "{t}/ev"],
     "{t}/run_bad/adapter/adapter_config.json", "not valid JSON"),
    ("eval: --junit a directory", ["eval", "--model", "{t}/fake.gguf", "--data", "{t}/q.jsonl", "--junit", "{t}/adir"],
     "{t}/adir", "--junit takes a file"),
    ("eval: --out a file", ["eval", "--model", "{t}/fake.gguf", "--data", "{t}/q.jsonl", "--out", "{t}/fake.gguf"],
     "{t}/fake.gguf", "--out takes a directory"),
    ("eval diff: rows not a list", ["eval", "diff", "{t}/report.json", "{t}/report.json"],
     "{t}/report.json", "not an `ecqa eval` report"),
    ("eval diff: no report", ["eval", "diff", "{t}/adir", "{t}/adir"], "{t}/adir", "no eval.json"),
    ("export: config a directory", ["export", "--model", "{t}/base", "--out", "{t}/ex", "--config", "{t}/adir"],
     "{t}/adir", "a directory, not a YAML config file"),
    ("export: bad YAML", ["export", "--model", "{t}/base", "--out", "{t}/ex", "--config", "{t}/bad.yaml"],
     "{t}/bad.yaml", "not valid YAML"),
    ("export: adapter config not JSON", ["export", "--model", "{t}/run_bad", "--out", "{t}/ex"],
     "{t}/run_bad/adapter/adapter_config.json", "not valid JSON"),
    ("serve: bad YAML", ["serve", "--config", "{t}/bad.yaml"], "{t}/bad.yaml", "not valid YAML"),
    ("serve: config a directory", ["serve", "--config", "{t}/adir"], "{t}/adir", "a directory, not a YAML config file"),
    ("serve: transformers model not loadable", ["serve", "--config", str(SERVE_CONFIG), "engine=transformers",
                                                "--model", "{t}/run_bad", "--port", "1"],
     "{t}/run_bad/adapter/adapter_config.json", "not valid JSON"),
    ("ask: scene a directory", ["ask", "--scene", "{t}/adir", "--gold", "V2 kitchen > V2 ?", "Which room?"],
     "{t}/adir", "not a home file"),
    ("ask: --gold not a pattern", ["ask", "--scene", "{t}/e2e/homes/t-0.json", "--gold", "V3 sofa(", "Where?"],
     "--gold 'V3 sofa('", "column 8"),
    ("bench e2e: server not there", ["bench", "e2e", "data={t}/e2e", "--server", "http://127.0.0.1:9",
                                     "--out", "{t}/bench"],
     "http://127.0.0.1:9", "cannot reach"),
    ("bench e2e: gold pattern not valid", ["bench", "e2e", "data={t}/e2e_bad", "--out", "{t}/bench"],
     "{t}/e2e_bad", "'V2 kitchen > V2 ?': column 18 of a question there is not valid"),
    ("bench e2e: row lacks a field", ["bench", "e2e", "data={t}/rows", "splits=[test]", "--out", "{t}/bench"],
     "{t}/rows/test.jsonl:1", "no 'id' field"),
    ("bench e2e: config a directory", ["bench", "e2e", "--config", "{t}/adir"], "{t}/adir", "a directory, not a YAML config file"),
    ("bench serve: model not a GGUF", ["bench", "serve", "--model", "{t}/fake.gguf", "--out", "{t}/s.json"],
     "{t}/fake.gguf", "not a GGUF file"),
    ("bench serve: lora not a GGUF", ["bench", "serve", "--model", "{t}/gguf.gguf", "--lora", "{t}/fake.gguf",
                                      "--out", "{t}/s.json"],
     "{t}/fake.gguf", "not a GGUF file"),
    ("bench serve: hf model not a model", ["bench", "serve", "--model", "{t}/gguf.gguf", "--hf-model", "{t}/adir",
                                           "--out", "{t}/s.json"],
     "{t}/adir", "not a model"),
    ("bench serve: no questions", ["bench", "serve", "--model", "{t}/gguf.gguf", "--data", "{t}/noq.jsonl",
                                   "--out", "{t}/s.json"],
     "{t}/noq.jsonl", "no line has a 'question' field"),
    ("bench serve: bad concurrency", ["bench", "serve", "--model", "{t}/gguf.gguf", "--concurrency", "1,x",
                                      "--out", "{t}/s.json"],
     "--concurrency '1,x'", "comma-separated"),
    ("demo: bad YAML", ["demo", "--config", "{t}/bad.yaml"], "{t}/bad.yaml", "not valid YAML"),
    ("demo: serve config missing", ["demo", "--config", str(DEMO_CONFIG), "out={t}/demo",
                                    f"data_config={REPO / 'configs/data/ecqa.yaml'}", f"train_config={TRAIN_CONFIG}",
                                    f"regression=[{REGRESSION}]", f"quant_data=[{REGRESSION}]",
                                    "serve_config={t}/nosuch.yaml"],
     "{t}/nosuch.yaml", "no such config file"),
    ("demo: regression file missing", ["demo", "--config", str(DEMO_CONFIG), "out={t}/demo",
                                       f"data_config={REPO / 'configs/data/ecqa.yaml'}", f"train_config={TRAIN_CONFIG}",
                                       f"serve_config={SERVE_CONFIG}", "regression=[{t}/nosuch.jsonl]"],
     "{t}/nosuch.jsonl", "no such file or directory"),
    ("demo: a split the regression files lack", ["demo", "--config", str(DEMO_CONFIG), "out={t}/demo",
                                                 f"data_config={REPO / 'configs/data/ecqa.yaml'}",
                                                 f"train_config={TRAIN_CONFIG}", f"serve_config={SERVE_CONFIG}",
                                                 f"regression=[{REGRESSION}]", "eval_splits=[human_tset]"],
     "human_tset", "its splits: test, test_unseen_phrasing"),
    ("eval: a split the files lack", ["eval", "--model", "{t}/gguf.gguf", "--data", str(REGRESSION),
                                      "--splits", "human_dev"],
     "human_dev", "its splits: test"),
    ("demo: regression file has a bad line", ["demo", "--config", str(DEMO_CONFIG), "out={t}/demo",
                                              f"data_config={REPO / 'configs/data/ecqa.yaml'}",
                                              f"train_config={TRAIN_CONFIG}", f"serve_config={SERVE_CONFIG}",
                                              "regression=[{t}/ds/train.jsonl]"],
     "{t}/ds/train.jsonl:2", "not a JSON"),
]


@pytest.mark.parametrize("argv,names,says", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_an_expected_failure_is_one_error_line(argv, names, says, tmp_path, monkeypatch, capsys):
    _files(tmp_path)
    monkeypatch.chdir(tmp_path)  # relative defaults (checkpoints/base, benchmarks/results) land here
    monkeypatch.setattr("ecqa.demo._prepare", _went_past_the_checks)  # a demo row must fail before stage 1

    code = main([a.replace("{t}", str(tmp_path)) for a in argv])

    err = capsys.readouterr().err
    errors = [line for line in err.splitlines() if line.startswith("error:")]
    assert code == 2, err
    assert "Traceback" not in err, err
    assert len(errors) == 1, err
    assert names.replace("{t}", str(tmp_path)) in errors[0], errors[0]
    assert says in errors[0], errors[0]
    if argv[0] == "train":  # checked before the run directory is claimed
        out = next((a.split("=", 1)[1] for a in argv if a.startswith("train.output_dir=")), None)
        if out is not None:
            assert not (Path(out.replace("{t}", str(tmp_path))) / "config.yaml").exists()


def _went_past_the_checks(*args, **kwargs):
    raise AssertionError("ecqa demo started its first stage: its inputs were not checked first")
