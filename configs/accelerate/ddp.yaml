# Data parallel: one full copy of the model per GPU (7B LoRA fits one 80 GB GPU with room to spare).
#   accelerate launch --config_file configs/accelerate/ddp.yaml --num_processes 8 -m ecqa train --config configs/train/qwen2.5-7b-lora.yaml
# CPU check (what the tests run): add --cpu --num_processes 2 --mixed_precision no (gloo backend).
compute_environment: LOCAL_MACHINE
distributed_type: MULTI_GPU
num_machines: 1
num_processes: 2
machine_rank: 0
gpu_ids: all
mixed_precision: bf16
downcast_bf16: "no"
rdzv_backend: static
same_network: true
main_training_function: main
use_cpu: false
