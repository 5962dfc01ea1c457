"""benchmarks/latency_breakdown.py on the tiny GGUF: every part timed, the JSON says what it printed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.llama
def test_latency_breakdown_times_the_passes_of_each_answer(tiny_chat_gguf, tmp_path):
    out = tmp_path / "breakdown.json"
    proc = subprocess.run([sys.executable, "benchmarks/latency_breakdown.py", "--model", str(tiny_chat_gguf),
                           "--config", "configs/serve/tiny.yaml", "--questions", "8", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["questions"] == 8 and 0 < result["answered"] <= 8
    for row in result["rows"]:
        # every pass the slots counted was timed
        assert row["passes"] == row["passes_counted"] >= 1 and 0 < row["passes_ms"] < row["total_ms"]
    assert sorted(map(int, result["pass_ms"])) == [1, 2, 3, 4, 8, 16, 32]
    assert all(v > 0 for v in result["pass_ms"].values())
    assert f"{result['median']['total_over_floor']}x" in proc.stdout and "a pass over n tokens" in proc.stdout
