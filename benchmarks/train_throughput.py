"""Training throughput: the shipped CPU config against a plain padded HF Trainer, and without its
shared prompt prefix, side by side (``ecqa bench train``, ecqa.training.bench).

    python benchmarks/train_throughput.py                 # SmolLM2-135M, 40 steps a row, twice
    python benchmarks/train_throughput.py --steps 10      # any option of `ecqa bench train`

Prints a table and writes benchmarks/results/train_throughput.json.
"""

from __future__ import annotations

import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from ecqa.cli import main  # noqa: E402

DEFAULTS = ["--config", "configs/train/smollm2-135m-lora-cpu.yaml", "--steps", "40", "--repeats", "2",
            "--without", "share_prefix", "--out", "benchmarks/results/train_throughput.json"]

if __name__ == "__main__":
    sys.exit(main(["bench", "train", *DEFAULTS, *sys.argv[1:]]))
