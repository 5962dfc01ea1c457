# Gemma 3 270M (the pretrained base) + LoRA on 2 CPU cores: the SmolLM2 recipe and data, for the bake-off.
#   ecqa model prepare gemma3-270m
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
#   ecqa train --config configs/train/gemma3-270m-lora-cpu.yaml
# Override any key: ecqa train --config configs/train/gemma3-270m-lora-cpu.yaml train.max_steps=50
model:
  base: checkpoints/base/gemma3-270m
  dtype: float32          # CPU: bf16 matmuls are not faster here, and fp32 keeps the merge exact

data:
  dir: data/ecqa
  # 5,400 questions, 2026-12-22 on the AMD host, served Q8_0 (grammar and lexicon levels), seeds
  # 0 / 1: human_dev 88.9 / 88.1%, human_test 87.5 / 84.6%, generated test 96.4 / 96.4%. On an
  # older generator 8,000 gave +1.5 on human_dev for +54% training time (docs/dataset.md).
  # A parse example is about 50 tokens, a perception pair about 37.
  parse_examples: 4200    # of 24,000
  # Questions people asked in public datasets (real_train of docs/dataset.md), each seen twice:
  # 2,446 of the 7,746 examples (real_examples: 0 or N trains on none or the first N of them).
  # All 1,223 twice against the first 608 twice, two seeds: real_dev + human_dev +1.2 points
  # (real_dev +3.4) for 19% more steps; once each, at the old cost, -0.3 (docs/training.md).
  real: data/train/real.jsonl
  real_examples: null
  real_repeat: 2
  perceive_examples: 500  # perception table pairs: every attribute (80 of them) about equally often
  perceive_from_questions: 600  # pairs from the questions' attribute targets: as often as people ask
  val_parse_examples: 200
  val_perceive_examples: 50

lora:
  r: 16
  alpha: 32
  target_modules: all-linear

train:
  output_dir: checkpoints/runs/gemma3-270m-lora-cpu
  epochs: 1
  batch_size: 16
  lr: 1.0e-3              # small models with LoRA take a higher rate than the 7B anchors' 1e-4..2e-4
  warmup_ratio: 0.05
  logging_steps: 10
  save_steps: 100
  threads: 2
