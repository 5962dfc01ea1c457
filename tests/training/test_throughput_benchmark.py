"""benchmarks/train_throughput.py (``ecqa bench train`` with its defaults), run for real on the
tiny model for a few steps: every row, each repeat, in order and reversed."""

import json
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.slow
def test_throughput_benchmark_runs_every_row_each_repeat(tiny_qwen2_dir, dataset_dir, tmp_path):
    out = tmp_path / "throughput.json"
    proc = subprocess.run([sys.executable, "benchmarks/train_throughput.py", "--config",
                           "configs/train/tiny-qwen2-cpu.yaml", "--examples", "64", "--steps", "2", "--out", str(out),
                           f"model.base={tiny_qwen2_dir}", f"data.dir={dataset_dir}", "train.batch_size=4",
                           "lora.r=4", "train.threads=1"],
                          cwd=REPO, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    result = json.loads(out.read_text())
    assert result["repeats"] == 2
    names = [r["name"] for r in result["runs"]]
    assert names == ["ecqa: tiny-qwen2-cpu", "baseline: HF Trainer, padded to the longest example",
                     "ecqa without share_prefix"]
    for row in result["runs"]:
        assert len(row["tokens_per_second_each_repeat"]) == 2 and all(x > 0 for x in row["tokens_per_second_each_repeat"])
    # ecqa's rows train on the same batches (the baseline's random ones hold other examples)
    assert result["runs"][0]["tokens_non_padding"] == result["runs"][2]["tokens_non_padding"]
    ours, base, without = result["runs"]
    assert set(result["gains"]) == {"share_prefix"}
    assert result["speedup_over_baseline"] == pytest.approx(ours["tokens_per_second"] / base["tokens_per_second"],
                                                            abs=0.006)
    assert result["gains"]["share_prefix"] == pytest.approx(ours["tokens_per_second"] / without["tokens_per_second"],
                                                            abs=0.006)
    assert "non-padding tokens/s over the baseline" in proc.stdout and "share_prefix adds" in proc.stdout
