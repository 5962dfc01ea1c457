"""The training commands' command line: errors are one clear line and exit code 2."""

from __future__ import annotations

import subprocess
import sys

from conftest import REPO


def ecqa(*args):
    return subprocess.run([sys.executable, "-m", "ecqa", *args], cwd=REPO, capture_output=True, text=True)


def test_model_list_names_every_base_model():
    r = ecqa("model", "list")
    assert r.returncode == 0
    for name in ("qwen2-tokenizer", "tiny-qwen2", "smollm2-135m", "qwen2.5-7b-instruct", "qwen2.5-14b-instruct"):
        assert name in r.stdout


def test_train_config_errors_exit_2_with_the_key():
    r = ecqa("train", "--config", "configs/train/tiny-qwen2-cpu.yaml", "train.epochz=3")
    assert r.returncode == 2 and "unknown key(s) ['epochz']" in r.stderr and "Traceback" not in r.stderr
    r = ecqa("train", "--config", "configs/train/nope.yaml")
    assert r.returncode == 2 and "no such config file" in r.stderr


def test_unknown_model_exits_2():
    r = ecqa("model", "prepare", "gpt-5")
    assert r.returncode == 2 and "unknown base model" in r.stderr


def test_eval_of_a_missing_model_exits_2(tmp_path):
    r = ecqa("eval", "--model", str(tmp_path / "nope"), "--data", "data/eval/regression.jsonl")
    assert r.returncode == 2 and "not a model, adapter or run directory" in r.stderr
