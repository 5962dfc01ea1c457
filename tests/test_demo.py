"""The main job's stages on the tiny model: the code path `make demo` runs, in CI minutes."""

import json
import time

import pytest
from conftest import REPO

from ecqa.demo import load_demo_config, run_demo


@pytest.mark.slow
def test_demo_runs_every_stage_then_skips_them(tiny_qwen2_dir, tmp_path):
    cfg = load_demo_config(REPO / "configs/demo/tiny-qwen2-ci.yaml",
                           [f"out={tmp_path / 'demo'}", f"data_dir={tmp_path / 'data'}"])
    lines: list[str] = []
    record = run_demo(cfg, log=lines.append)
    stages = record["stages"]
    assert list(stages) == ["prepare", "data", "train", "merge", "export", "eval Q8_0", "eval Q4_K_M",
                            "serve + plan"]
    assert all(not s["skipped"] and s["seconds"] >= 0 for name, s in stages.items() if name != "prepare")
    # the server answered every sample question: a random model's pattern sends the robot astray,
    # or is cut off at max_tokens (ModelError), but the server is up and every question answered
    plan = stages["serve + plan"]
    assert len(plan["answers"]) == 3
    for a in plan["answers"]:
        assert a["answer"] and not a["answer"].startswith(("(ServerUnavailable", "(Timeout", "(AuthError")), a
    assert plan["parse_ms_p50"] > 0 and any(line.startswith("question: ") for line in lines)
    out = tmp_path / "demo"
    for path in ["run/adapter/adapter_config.json", "merged/merge.json", "export/manifest.json",
                 "export/ecqa-Q8_0.gguf", "export/ecqa-Q4_K_M.gguf", "eval/Q8_0/eval.json", "eval/Q8_0/eval.md",
                 "eval/Q4_K_M/family_accuracy.png", "demo.json"]:
        assert (out / path).is_file(), path
    acc = record["summary"]["accuracy"]
    assert set(acc) == {"Q8_0", "Q4_K_M"} and all(r["questions"] == 24 for r in acc.values())
    for q in ("Q8_0", "Q4_K_M"):  # each as served
        assert json.loads((out / f"eval/{q}/eval.json").read_text())["meta"]["engine"] == \
            "llama.cpp, grammar question, readings all"
    served = json.loads((out / "eval/Q4_K_M/eval.json").read_text())
    assert served["meta"]["engine"] == "llama.cpp, grammar question, readings all"
    assert set(served["predictions"]["perception"].values()) <= {"remote", "close"}  # the grammar held
    sizes = record["summary"]["size_mib"]
    # 64-wide rows are too narrow for K-quant blocks, so llama.cpp falls back to 8 bits there
    assert sizes["Q4_K_M"] <= sizes["Q8_0"] < sizes["f32"] / 2
    assert "| Q4_K_M |" in lines[-1]

    t0 = time.perf_counter()
    again = run_demo(cfg, log=lines.append)
    assert time.perf_counter() - t0 < 30
    assert all(s["skipped"] for name, s in again["stages"].items() if name != "serve + plan")
    # what each stage took the first time stays on record
    assert json.loads((out / "demo.json").read_text())["stages"]["train"]["seconds"] == stages["train"]["seconds"]

    # other splits for the served file: only its evaluation runs again
    cfg = load_demo_config(REPO / "configs/demo/tiny-qwen2-ci.yaml",
                           [f"out={tmp_path / 'demo'}", f"data_dir={tmp_path / 'data'}", "eval_splits=[test]"])
    third = run_demo(cfg, log=lines.append)
    redone = [name for name, s in third["stages"].items() if not s["skipped"]]
    assert redone == ["eval Q4_K_M", "serve + plan"]
    served = json.loads((out / "eval/Q4_K_M/eval.json").read_text())
    assert served["meta"]["splits"] == ["test"] and set(served["parse"]["by_split"]) == {"test"}


def test_demo_config_is_validated():
    from ecqa.config import ConfigError

    with pytest.raises((ConfigError, ValueError)):
        load_demo_config(REPO / "configs/demo/smollm2-135m-cpu.yaml", ["serve_quant=Q6_K"])
    with pytest.raises(ConfigError):
        load_demo_config(REPO / "configs/demo/smollm2-135m-cpu.yaml", ["no_such_key=1"])
