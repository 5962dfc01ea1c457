# The main job on Gemma 3 270M (the pretrained base): LoRA, GGUF Q8_0 (served on loopback) and Q4_K_M.
#   make setup                 (prepares gemma3-270m too)
#   ecqa demo --config configs/demo/gemma3-270m-cpu.yaml [--force]
# Override any key: ecqa demo --config configs/demo/gemma3-270m-cpu.yaml questions=3
out: checkpoints/demo-gemma3
base_model: gemma3-270m
data_config: configs/data/ecqa.yaml
data_dir: data/ecqa
train_config: configs/train/gemma3-270m-lora-cpu.yaml
# the served file: generated, written here, and asked by people in public datasets
regression: [data/eval/regression.jsonl, data/eval/human.jsonl, data/eval/real.jsonl]
# its questions people wrote and the generated test split; the unseen phrasing and vocabulary
# splits (336 more, about 80 s here) are left to `ecqa eval`
eval_splits: [real_dev, real_test, human_dev, human_test, test]
quant_data: [data/eval/human.jsonl]   # the other files: what fewer bits cost on the questions people wrote
outtype: f16              # the quantizer's input; also what the fidelity gate compares against
quants: [Q8_0, Q4_K_M]    # the Jetson Orin profile (configs/export/orin.yaml)
# Q8_0 is served, as for SmolLM2 (whose Q4_K_M lost 5.5 points as served): the bake-off in
# docs/training.md compares the two bases as served.
serve_quant: Q8_0         # configs/serve/demo.yaml serves this file
serve_config: configs/serve/demo.yaml
threads: 2
scene: test-00000
questions: 6
