# DeepSpeed ZeRO stage 3: weights sharded too, for models that no GPU holds alone
#   pip install deepspeed   (not in ecqa's extras: it builds CUDA ops)
#   accelerate launch --config_file configs/accelerate/deepspeed-zero3.yaml --num_processes 8 -m ecqa train --config configs/train/qwen2.5-14b-lora.yaml
compute_environment: LOCAL_MACHINE
distributed_type: DEEPSPEED
deepspeed_config:
  zero_stage: 3
  gradient_accumulation_steps: auto
  gradient_clipping: auto
  offload_optimizer_device: none
  offload_param_device: none
  zero3_init_flag: true
  zero3_save_16bit_model: true   # the saved adapter is whole, not shards
num_machines: 1
num_processes: 8
machine_rank: 0
mixed_precision: bf16
rdzv_backend: static
same_network: true
main_training_function: main
use_cpu: false
