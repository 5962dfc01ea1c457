#!/usr/bin/env bash
# The prepared GPU check (benchmarks/gpu/check.py) on a bare GPU machine: Python 3.12 with torch,
# transformers, peft and accelerate. What it lacks comes as wheels in $WHEELS (default
# shared/wheels: trl, datasets and what they need, gguf, llama-cpp-python built by `make setup`),
# unpacked onto PYTHONPATH, not installed. It also needs the prepared Qwen2 tokenizer
# (checkpoints/base/qwen2-tokenizer, from `make setup`: carry it, the machine has no network).
# Without data/ecqa (and no data.dir= override) a dataset is generated into data/ecqa-gpu-check.
#   benchmarks/gpu/check.sh OUT_DIR                         # Qwen2.5-7B shape, configs/train/qwen2.5-7b-lora.yaml
#   benchmarks/gpu/check.sh OUT_DIR --shape tiny --config configs/train/tiny-qwen2-cpu.yaml --steps 3
set -euo pipefail
cd "$(dirname "$0")/../.."
PY=${PYTHON:-python3}
WHEELS=${WHEELS:-shared/wheels}
if [ -d "$WHEELS" ] && compgen -G "$WHEELS/*.whl" > /dev/null; then
  SITE=$(mktemp -d)
  for w in "$WHEELS"/*.whl; do "$PY" -m zipfile -e "$w" "$SITE"; done
  export PYTHONPATH="$SITE:$PWD${PYTHONPATH:+:$PYTHONPATH}"
else
  export PYTHONPATH="$PWD${PYTHONPATH:+:$PYTHONPATH}"
fi
EXTRA=()
if [[ " $* " != *" data.dir="* ]] && [ ! -f data/ecqa/manifest.json ]; then
  # not data/ecqa: a later `make demo` would take this smaller dataset for its own
  [ -f data/ecqa-gpu-check/manifest.json ] || "$PY" -m ecqa data generate --config configs/data/ecqa.yaml \
    --out data/ecqa-gpu-check questions.train=4000
  EXTRA=(data.dir=data/ecqa-gpu-check)
fi
exec "$PY" benchmarks/gpu/check.py "$@" "${EXTRA[@]}"
