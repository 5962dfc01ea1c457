# SmolLM2-135M-Instruct + LoRA on 2 CPU cores: the embedded default (about 14 minutes here, idle).
#   ecqa model prepare smollm2-135m
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
#   ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml
# Override any key: ecqa train --config configs/train/smollm2-135m-lora-cpu.yaml train.max_steps=50
model:
  base: checkpoints/base/smollm2-135m
  dtype: float32          # CPU: bf16 matmuls are not faster here, and fp32 keeps the merge exact

data:
  dir: data/ecqa
  # The 15-minute budget: measured 269 non-padding tokens/s on this idle 2-core machine, so about
  # 240k tokens; a parse example is about 50 tokens, a perception pair about 37. These give 220k
  # (294 steps of 16), leaving a margin. 4400 + 700 + 900 (278k tokens) took 17.3 minutes and
  # reached 88.7% exact match on the regression set.
  parse_examples: 3600    # of 24,000: a 135M model that already reads English learns the patterns from a few thousand
  perceive_examples: 500  # perception table pairs: every attribute (80 of them) about equally often
  perceive_from_questions: 600  # pairs from the questions' attribute targets: as often as people ask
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
