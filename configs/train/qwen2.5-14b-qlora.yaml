# Qwen2.5-14B-Instruct + QLoRA (nf4, double quantization) on one 24-48 GB GPU.
#   pip install 'ecqa[gpu]'    # bitsandbytes
#   ecqa model prepare qwen2.5-14b-instruct --source Qwen/Qwen2.5-14B-Instruct
#   ecqa train --config configs/train/qwen2.5-14b-qlora.yaml
#   ecqa merge checkpoints/runs/qwen2.5-14b-qlora --dtype bfloat16
# The merge loads the base in bf16, never the 4-bit copy: folding an adapter into nf4 weights
# would round most of it away.
model:
  base: checkpoints/base/qwen2.5-14b-instruct
  dtype: bfloat16         # compute dtype of the 4-bit layers
  attn_implementation: sdpa
  load_in_4bit: true      # nf4 + double quant: 14B weights in about 9 GB

data:
  dir: data/ecqa
  parse_examples: null
  perceive_examples: null
  val_parse_examples: 500
  val_perceive_examples: 100

lora:
  r: 32                   # QLoRA's own recipe: a wider adapter makes up for the quantized base
  alpha: 64
  dropout: 0.05
  target_modules: all-linear   # QLoRA needs every linear layer adapted to match 16-bit LoRA

train:
  output_dir: checkpoints/runs/qwen2.5-14b-qlora
  epochs: 2
  batch_size: 8
  grad_accum: 4
  lr: 1.0e-4              # anchors: 1e-4..2e-4; QLoRA's paper used 1e-4 for 13B+ models
  lr_scheduler: cosine
  warmup_ratio: 0.03
  gradient_checkpointing: true   # required to fit activations next to the 4-bit weights
  logging_steps: 10
  save_steps: 200
  eval_steps: 200
  save_total_limit: 3
