# Tiny random Qwen2 (2 layers x 64, real Qwen2 tokenizer): the plumbing test of every stage.
#   ecqa model prepare tiny-qwen2
#   ecqa train --config configs/train/tiny-qwen2-cpu.yaml
# Override any key: ecqa train --config configs/train/tiny-qwen2-cpu.yaml train.max_steps=20
# The model starts from random weights, so it learns the patterns from scratch: a high learning
# rate and a wide adapter (r 32 on 64-wide layers is close to full rank) make a few minutes count.
model:
  base: checkpoints/base/tiny-qwen2
  dtype: float32

data:
  dir: data/ecqa
  parse_examples: 4000
  perceive_examples: 500

lora:
  r: 32
  alpha: 64
  target_modules: all-linear

train:
  output_dir: checkpoints/runs/tiny-qwen2-cpu
  max_steps: 300
  batch_size: 16
  lr: 3.0e-3
  warmup_ratio: 0.05
  logging_steps: 10
  save_steps: 100
  threads: 2
