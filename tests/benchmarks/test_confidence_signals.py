"""benchmarks/confidence_signals.py on the tiny GGUF: dev splits only, every signal in the table, the JSON says what it printed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


def test_the_roc_area_needs_both_right_and_wrong_answers():
    sys.path.insert(0, str(REPO / "benchmarks"))
    from confidence_signals import roc_auc

    assert roc_auc([0.9, 0.1], [True, False]) == 1.0
    assert roc_auc([0.1, 0.9], [True, False]) == 0.0
    assert roc_auc([0.5, 0.5], [True, False]) == 0.5  # a tie counts half
    assert roc_auc([0.9, 0.1], [False, False]) is None


@pytest.mark.llama
def test_the_signals_benchmark_scores_each_dev_source_apart(tiny_chat_gguf, dataset_dir, tmp_path):
    out = tmp_path / "signals.json"
    proc = subprocess.run([sys.executable, "benchmarks/confidence_signals.py", "--model", str(tiny_chat_gguf),
                           "--questions", "4", "--train", str(dataset_dir / "train.jsonl"), "data/train/real.jsonl",
                           "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["answers"] == {"human_dev": 4, "real_dev": 4}  # the dev splits, and nothing else
    assert len(result["roc_auc"]) == 8 and "margin to the runner-up answer" in result["roc_auc"]
    assert set(result["with_the_log_probability_fitted_on_the_other_source"]) == set(result["roc_auc"]) - {
        "log-probability (the sum)"}
    assert "| log-probability (the sum) |" in proc.stdout


def test_a_missing_training_file_is_named_before_the_model_loads(tmp_path):
    proc = subprocess.run([sys.executable, "benchmarks/confidence_signals.py", "--model", str(tmp_path / "none.gguf"),
                           "--train", str(tmp_path / "train.jsonl")], cwd=REPO, capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 2 and "train.jsonl" in proc.stderr and "make demo" in proc.stderr
