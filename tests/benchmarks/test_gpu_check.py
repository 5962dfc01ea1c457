"""benchmarks/gpu/check.sh at the tiny shape on CPU, as CI runs it, so that the GPU check cannot
rot while no GPU is at hand: every part runs for real and writes its JSON."""

import json
import os
import subprocess
import sys

import pytest
from conftest import REPO


@pytest.mark.slow
@pytest.mark.llama
def test_the_gpu_check_runs_end_to_end_at_the_tiny_shape(qwen2_tokenizer_dir, dataset_dir, tmp_path):
    out = tmp_path / "check"
    proc = subprocess.run(["benchmarks/gpu/check.sh", str(out), "--shape", "tiny", "--config",
                           "configs/train/tiny-qwen2-cpu.yaml", "--tokenizer", str(qwen2_tokenizer_dir),
                           "--steps", "2", "--examples", "32", "--decode-tokens", "8",
                           f"data.dir={dataset_dir}", "train.batch_size=4", "train.threads=1"],
                          cwd=REPO, capture_output=True, text=True, timeout=900,
                          env={**os.environ, "PYTHON": sys.executable})
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    train = json.loads((out / "train.json").read_text())
    assert train["shape"] == "tiny" and train["parameters"] == 9_798_208
    assert [r["name"].split(":")[0] for r in train["runs"]] == ["ecqa", "baseline"]
    export = json.loads((out / "export.json").read_text())
    assert export["sizes_agree"] and set(export["files"]) == {"f16", "Q4_K_M"}
    decode = json.loads((out / "decode.json").read_text())
    assert decode["tokens"] == 8 and decode["tokens_per_second"] > 0
    # the tensors only: the file also holds the 151,936-token vocabulary (about 6 MB here)
    assert 0.5 * export["files"]["Q4_K_M"]["bytes"] < decode["bytes_per_token"] < export["files"]["Q4_K_M"]["bytes"]
    # the bandwidth bound: the Orin's 204.8 GB/s over the bytes a token reads
    assert decode["orin_projection_tokens_per_second"] == pytest.approx(204.8e9 / decode["bytes_per_token"], abs=0.06)
