"""benchmarks/train_throughput.py, run for real on the tiny model for a few steps."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.slow
def test_throughput_benchmark_runs_every_row_each_repeat(tiny_qwen2_dir, dataset_dir, tmp_path):
    out = tmp_path / "throughput.json"
    proc = subprocess.run([sys.executable, "benchmarks/train_throughput.py", "--model", str(tiny_qwen2_dir),
                           "--data", str(dataset_dir), "--examples", "64", "--steps", "2", "--batch-size", "4",
                           "--r", "4", "--threads", "1", "--repeats", "2", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    result = json.loads(out.read_text())
    assert result["repeats"] == 2
    names = [r["name"] for r in result["runs"]]
    assert names[0].startswith("baseline") and len(names) == 3 == len(set(names))
    for row in result["runs"]:
        assert len(row["tokens_per_second_each_repeat"]) == 2 and all(x > 0 for x in row["tokens_per_second_each_repeat"])
        assert row["tokens_per_second"] == pytest.approx(row["tokens_non_padding"] / row["seconds"], rel=0.01)
    # ecqa's rows train on the same batches (the baseline's random ones hold other examples)
    assert len({r["tokens_non_padding"] for r in result["runs"][1:]}) == 1
    assert set(result["gains"]) == {"shared prefix"}
    assert result["speedup"] > 0
    assert "speedup over the baseline" in proc.stdout
