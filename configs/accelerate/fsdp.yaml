# Fully sharded data parallel: parameters, gradients and optimizer state sharded over the GPUs,
# for 14B (and bigger) when one GPU cannot hold a full bf16 copy.
#   accelerate launch --config_file configs/accelerate/fsdp.yaml --num_processes 4 -m ecqa train --config configs/train/qwen2.5-14b-lora.yaml
# use_orig_params lets FSDP hold frozen base weights and trainable LoRA weights in one unit;
# the decoder layer is the wrap unit (Qwen2DecoderLayer, LlamaDecoderLayer).
compute_environment: LOCAL_MACHINE
distributed_type: FSDP
num_machines: 1
num_processes: 4
machine_rank: 0
mixed_precision: bf16
fsdp_config:
  fsdp_version: 2
  fsdp_auto_wrap_policy: TRANSFORMER_BASED_WRAP
  fsdp_transformer_layer_cls_to_wrap: Qwen2DecoderLayer,LlamaDecoderLayer
  fsdp_reshard_after_forward: true
  fsdp_state_dict_type: SHARDED_STATE_DICT
  fsdp_cpu_ram_efficient_loading: true
  fsdp_offload_params: false
  fsdp_use_orig_params: true
rdzv_backend: static
same_network: true
main_training_function: main
use_cpu: false
