"""benchmarks/parallel_decoding.py on the tiny GGUF: both ways run, the JSON says what it printed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.llama
def test_parallel_decoding_benchmark_writes_its_table_and_json(tiny_chat_gguf, tmp_path):
    data, out = tmp_path / "questions.jsonl", tmp_path / "parallel.json"
    rows = [json.loads(line) for line in (REPO / "data/eval/regression.jsonl").read_text().splitlines()[:12]]
    data.write_text("".join(json.dumps(r) + "\n" for r in rows))
    proc = subprocess.run([sys.executable, "benchmarks/parallel_decoding.py", "--model", str(tiny_chat_gguf),
                           "--data", str(data), "--parallel", "3", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert result["questions"] == 12 and result["parallel"] == 3 and result["flash_attn"] is True
    assert result["differ"] == []  # the tiny model's margins are wide: the same answers both ways
    assert 0 < result["passes_run"] < result["passes_asked"]
    assert sum(e["n"] for e in result["exact"].values()) == 12
    assert "parallel 3" in proc.stdout and "answers that differ: 0" in proc.stdout
