# SmolLM2-135M-Instruct + LoRA on 2 CPU cores: the embedded default (about 12 minutes here).
#   ecqa model prepare smollm2-135m
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
#   ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml
# Override any key: ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml train.max_steps=50
model:
  base: checkpoints/base/smollm2-135m
  dtype: float32          # CPU: bf16 matmuls are not faster here, and fp32 keeps the merge exact

data:
  dir: data/ecqa
  # The 15-minute budget is about 280k tokens at 333 tokens/s: a parse example is about 50 tokens,
  # a perception pair about 37.
  parse_examples: 4400    # of 24,000: a 135M model that already reads English learns the patterns from a few thousand
  perceive_examples: 700  # perception table pairs: every attribute (80 of them) about equally often
  perceive_from_questions: 900  # pairs from the questions' attribute targets: as often as people ask
  val_parse_examples: 200
  val_perceive_examples: 50

lora:
  r: 16
  alpha: 32
  target_modules: all-linear

train:
  output_dir: checkpoints/runs/smollm2-135m-lora-cpu
  epochs: 1
  batch_size: 16
  lr: 1.0e-3              # small models with LoRA take a higher rate than the 7B anchors' 1e-4..2e-4
  warmup_ratio: 0.05
  logging_steps: 10
  save_steps: 100
  threads: 2
