"""Evaluation of a tuned model: scores (:mod:`ecqa.eval.score`, pure Python) and reports (:mod:`ecqa.eval.report`)."""

# What `ecqa eval` and `make demo` score by default: the generated regression set, the questions
# written here (data/eval/human.jsonl: human_dev, human_test) and the questions people asked in
# public datasets (data/eval/real.jsonl: real_dev, real_test; split by source, docs/dataset.md).
DEFAULT_DATA = ("data/eval/regression.jsonl", "data/eval/human.jsonl", "data/eval/real.jsonl")
# Splits scored only to report: their misses are never among a report's failure examples (eval.md,
# eval.json's "errors"), so that nobody tunes to them by reading them. Each row's verdict is still
# kept (eval.json's "rows"), for `ecqa eval diff` and --junit.
HELD_OUT_SPLITS = ("human_test", "real_test")
