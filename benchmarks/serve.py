"""Server latency and throughput: llama.cpp at concurrency 1/4/16, prompt lookup and grammar on
vs off, the transformers engine, and the one-forward-pass floor (ecqa.serving.bench).

    python benchmarks/serve.py                                # the demo GGUF of configs/serve/demo.yaml
    python benchmarks/serve.py --model /tmp/smol-export/smollm2-135m-lora-cpu-Q8_0.gguf \
        --hf-model checkpoints/runs/smollm2-135m-lora-cpu/merged

Prints a table and writes benchmarks/results/serve.json.
"""

from __future__ import annotations

import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from ecqa.serving.bench import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
