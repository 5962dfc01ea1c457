# The demo's stages on the tiny random Qwen2, so that CI runs the same code path in minutes
# (tests/test_demo.py). Its accuracy means nothing: the model is random and trained briefly.
#   ecqa demo --config configs/demo/tiny-qwen2-ci.yaml
out: checkpoints/demo-tiny
base_model: tiny-qwen2
data_config: configs/data/ecqa.yaml
data_dir: data/ecqa-small
data_overrides: [questions.train=1200, questions.val=100, questions.test=100, questions.test_unseen_phrasing=100,
                 questions.test_unseen_vocab=100, homes.train=30, homes.val=5, homes.test=5]
train_config: configs/train/tiny-qwen2-cpu.yaml
train_overrides: [train.max_steps=20, train.save_steps=1000, data.parse_examples=300, data.perceive_examples=20,
                  train.threads=1]
regression: [data/eval/regression.jsonl]
quant_data: [data/eval/regression.jsonl]
eval_limit: 24
outtype: f32
quants: [Q8_0, Q4_K_M]
serve_quant: Q4_K_M
serve_config: configs/serve/tiny.yaml
threads: 1
scene: test-00000
questions: 3
