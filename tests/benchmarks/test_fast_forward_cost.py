"""benchmarks/fast_forward_cost.py on the tiny GGUF: both ways run on the same questions, and the JSON says what it printed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.llama
def test_the_fast_forward_benchmark_times_both_ways_and_says_what_auto_chose(tiny_chat_gguf, tmp_path):
    out = tmp_path / "ff.json"
    proc = subprocess.run([sys.executable, "benchmarks/fast_forward_cost.py", "--model", str(tiny_chat_gguf),
                           "--questions", "6", "--repeats", "1", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["questions"] == 6 and result["answers"] == 6
    assert result["auto_chose"] in ("on", "off") and result["pass_ms"]["1"] > 0 and result["pass_ms"]["2"] > 0
    assert result["on_p50_ms"] > 0 and result["off_p50_ms"] > 0
    assert result["host"]["simd"] in ("avx512", "avx2", "other", "unknown")
    assert result["default_over_off"] == (1.0 if result["auto_chose"] == "off" else round(
        result["on_p50_ms"] / result["off_p50_ms"], 4))
    assert f"| on | {result['on_p50_ms']} |" in proc.stdout and f"auto chose {result['auto_chose']}" in proc.stdout
