"""benchmarks/confidence_cost.py on the tiny GGUF: both choices run, the same answers, the JSON says what it printed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.llama
def test_the_confidence_cost_benchmark_compares_the_two_choices(tiny_chat_gguf, tmp_path):
    out = tmp_path / "cost.json"
    proc = subprocess.run([sys.executable, "benchmarks/confidence_cost.py", "--model", str(tiny_chat_gguf),
                           "--questions", "6", "--repeats", "1", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["questions"] == 6 and result["answers"] == 6
    assert result["same_answers"] == 6  # noting the choices changes no choice
    assert result["now"]["p50_ms"] > 0 and result["before"]["p50_ms"] > 0
    assert result["n_best_3_same_answer"] == 6 and result["n_best 3"]["p50_ms"] > 0
    assert f"| now | {result['now']['p50_ms']} |" in proc.stdout
