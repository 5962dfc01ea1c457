# Qwen2.5-7B-Instruct + LoRA, bf16, one GPU (an 80 GB H100/A100; 40 GB with batch_size 8, grad_accum 4).
#   ecqa model prepare qwen2.5-7b-instruct --source Qwen/Qwen2.5-7B-Instruct   # or a local directory
#   ecqa data generate --config configs/data/ecqa.yaml --out data/ecqa
#   ecqa train --config configs/train/qwen2.5-7b-lora.yaml
# Many GPUs: accelerate launch --config_file configs/accelerate/ddp.yaml --num_processes 8 -m ecqa train --config configs/train/qwen2.5-7b-lora.yaml
#   (the effective batch is batch_size x grad_accum x GPUs: halve grad_accum when you double the GPUs)
model:
  base: checkpoints/base/qwen2.5-7b-instruct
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
  dropout: 0.05           # 28k short examples for a 7B model: a little regularisation
  target_modules: all-linear   # q, k, v, o, gate, up, down: beats attention-only at equal rank (QLoRA paper)

train:
  output_dir: checkpoints/runs/qwen2.5-7b-lora
  epochs: 2               # about 1,750 steps; the validation loss flattens inside the second epoch
  batch_size: 16          # examples are ~60 tokens: 16 x 2 = 32 sequences per update
  grad_accum: 2
  lr: 2.0e-4              # the anchors' LoRA range is 1e-4 to 2e-4; the top of it for a short run
  lr_scheduler: cosine
  warmup_ratio: 0.03
  weight_decay: 0.0
  gradient_checkpointing: true   # fits 40 GB cards; on 80 GB turn it off for ~30% more tokens/s
  logging_steps: 10
  save_steps: 200
  eval_steps: 200
  save_total_limit: 3
