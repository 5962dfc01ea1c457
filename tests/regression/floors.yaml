# Pattern-accuracy floors, as `ecqa eval --floors` reads them (docs/evaluation.md): the gate in
# tests/regression/test_pattern_accuracy.py trains SmolLM2-135M for real on CPU with the recipe
# there (configs/train/smollm2-135m-lora-cpu.yaml, 106 steps on 1,200 examples, one thread), then runs
#   ecqa eval --model RUN/merged --data data/eval/regression.jsonl data/eval/human.jsonl --floors THIS_FILE
# and fails when a number falls under its floor: what users run is what we run.
# Floors are set a little under what was measured (the date and the measurement below); raise
# them when a change makes the model better, never lower them to make a test pass.
#
# measured 2026-12-18 (AMD EPYC, AVX2, 2 cores, torch 2.13.0 CPU, other work beside it), seed 0,
# on the data with the household vocabulary and the constructions people use (docs/dataset.md),
# twice: on the shipped generator and on the one a fix before it (51 of 24,000 questions
# differ, and the random stream after them, so it is like another seed). 106 steps, then
# exact 44.3 / 37.3% over the 672 generated and 374 human-written questions (human_dev
# 32.6 / 29.3, human_test 27.9 / 29.8, test 51.8 / 43.5, unseen phrasing 53.6 / 38.7, unseen
# vocab 48.8 / 41.1), valid 92.2 / 94.4%, target 81.2 / 78.8%, step F1 67.8 / 64.0%,
# perception 99.5 / 97.9%.
# The generated-split floors were re-based that day, on purpose, lower: the data now teaches
# many more constructions and 1,087 more kinds of things, and 1,200 examples reach fewer of
# each (the old data gave test 62.2 / 56.2% for seeds 0 / 1). The shipped config trained on it
# gains 25 points on human_dev as served and loses 3.5 on the generated test (README, Results).
# The data with parts that hold things (2026-12-18 evening, same host), seed 0: exact 43.9%
# (human_dev 35.2, human_test 31.7, test 48.8, unseen phrasing 50.0, unseen vocab 49.4), valid
# 96.1%, target 82.5%, step F1 68.0%, perception 96.5%: every floor held; none raised on one seed.
# The data with storeys, the whole home and what people wear (2026-12-22, same host), seed 0:
# exact 39.0% (human_dev 31.5, human_test 26.0, test 43.5, unseen phrasing 43.5, unseen vocab
# 45.8), valid 94.7%, target 78.0%, step F1 64.5%, perception 99.1%: every floor held, human_test
# the closest (floor 24%). The shipped config's full training on the same data gained 4.8 points
# on human_dev over two seeds (README): the 106-step run reads a data change poorly.
# The data with room modifiers, text targets, sides, British spellings and more words (the same
# day and host), seed 0: exact 41.0% (human_dev 32.6, human_test 32.7, test 44.6, unseen
# phrasing 43.5, unseen vocab 50.0), valid 93.6%, target 80.3%, step F1 66.4%, perception 99.0%:
# every floor held.
# The data with "under" asked of any furniture, "with" at 0.1 and parts named in the plural (the
# same day and host), seed 0: exact 39.4% (human_dev 33.0, human_test 30.8, test 42.3, unseen
# phrasing 41.7, unseen vocab 47.0), valid 92.4%, target 77.1%, step F1 65.3%, perception 98.2%:
# every floor held; test the closest (floor 39%).
# Floors: about 3-4 points under the lower of the two (the run is deterministic on one host;
# the data or the seed alone moves exact match by 7 points: run `train.seed=1` before blaming
# a change that fails by a little).
exact_match: 0.33
exact_match.test: 0.39
exact_match.test_unseen_phrasing: 0.34
exact_match.test_unseen_vocab: 0.36
exact_match.human_dev: 0.25
exact_match.human_test: 0.24
valid: 0.88
target_accuracy: 0.74
step_f1: 0.60
perception: 0.95
