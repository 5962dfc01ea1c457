# Qwen2.5-14B-Instruct + LoRA, bf16, one 80 GB GPU (14B bf16 weights alone are 30 GB).
#   ecqa model prepare qwen2.5-14b-instruct --source Qwen/Qwen2.5-14B-Instruct   # or a local directory
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
#   ecqa train --config configs/train/qwen2.5-14b-lora.yaml
# Many GPUs: accelerate launch --config_file configs/accelerate/fsdp.yaml --num_processes 4 -m ecqa train --config configs/train/qwen2.5-14b-lora.yaml
#   (the effective batch is batch_size x grad_accum x GPUs: halve grad_accum when you double the GPUs)
model:
  base: checkpoints/base/qwen2.5-14b-instruct
  dtype: bfloat16         # the weights' own dtype; fp16 overflows in Qwen2.5's activations
  attn_implementation: sdpa   # PyTorch dispatches to its flash kernel on Ampere/Hopper; "flash_attention_2" if installed

data:
  dir: data/ecqa
  parse_examples: null    # all 24,000 questions
  perceive_examples: null # all 4,000 perception pairs
  val_parse_examples: 500
  val_perceive_examples: 100

lora:
  r: 16                   # anchors use 8-32; the task is narrow, 16 leaves headroom for the 28 families
  alpha: 32               # alpha = 2r: the usual scale, so the learning rate below transfers
  dropout: 0.05           # 28k short examples for a 14B model: a little regularisation
  target_modules: all-linear   # q, k, v, o, gate, up, down: beats attention-only at equal rank (QLoRA paper)

train:
  output_dir: checkpoints/runs/qwen2.5-14b-lora
  epochs: 2               # about 1,750 steps; the validation loss flattens inside the second epoch
  batch_size: 8           # examples are ~60 tokens: 8 x 4 = 32 sequences per update
  grad_accum: 4
  lr: 1.0e-4              # the bottom of the anchors' 1e-4..2e-4: bigger models want smaller steps
  lr_scheduler: cosine
  warmup_ratio: 0.03
  weight_decay: 0.0
  gradient_checkpointing: true   # 14B activations at batch 8 need it on one 80 GB GPU
  logging_steps: 10
  save_steps: 200
  eval_steps: 200
  save_total_limit: 3
