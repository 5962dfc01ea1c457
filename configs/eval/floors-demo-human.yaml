# The human-written questions' floors of configs/eval/floors-demo.yaml, for a run on
# data/eval/human.jsonl alone (a floors file names only metrics its data has):
#   ecqa eval --server URL --data data/eval/human.jsonl --floors configs/eval/floors-demo-human.yaml
exact_match.human_dev: 0.87
exact_match.human_test: 0.84
valid: 1.0
perception: 0.97
