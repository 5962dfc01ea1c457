# Jetson AGX Orin (64 GB; the 32 GB module too): Q4_K_M to serve, Q8_0 to check it against.
#
#   ecqa export --model checkpoints/runs/qwen2.5-7b-lora/merged --out exports/qwen2.5-7b-orin --config configs/export/orin.yaml
#   ecqa export --model configs/export/shapes/qwen2.5-14b-instruct.json --dry-run --config configs/export/orin.yaml \
#       --tokenizer checkpoints/base/qwen2-tokenizer          # sizes and memory, no weights needed
#
# Override on the command line: ecqa export ... --config configs/export/orin.yaml quants=[Q4_K_M]
# docs/export.md has the sizes of Qwen2.5-7B and 14B at every type, from that dry run.

# Kept beside the quants: the base a LoRA adapter applies to, and the source to requantize from.
outtype: f16
# Q4_K_M: 4.9 bits/weight, the 14B model fits the 32 GB module with a 32k context. Q8_0: near
# lossless (the fidelity gate allows it 0.5 points of exact match), the reference on the device.
# Run the gate (python -m ecqa.export.fidelity) on the exported model before trusting Q4_K_M:
# SmolLM2-135M's Q4_K_M fails it (-5.7 points; docs/export.md).
quants: [Q4_K_M, Q8_0]
threads: 0            # the build host's cores; quantizing does not run on the Orin
target:
  name: Jetson AGX Orin 64GB
  memory_gib: 64      # unified: the GPU and the CPU share it
  n_ctx: [4096, 32768]  # the server's default context, and Qwen2.5's full one
