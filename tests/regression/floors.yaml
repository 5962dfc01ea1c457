# Pattern-accuracy floors: tests/regression/test_pattern_accuracy.py trains each entry for real on
# CPU, evaluates it on data/eval/regression.jsonl, and fails when a number falls under its floor.
# Floors are set a little under what was measured (the date and the measurement beside each);
# raise them when a change makes the model better, never lower them to make a test pass.
smollm2-135m-lora-cpu-short:
  config: configs/train/smollm2-135m-lora-cpu.yaml
  # one thread: half the speed of two on an idle 2-core machine, but when anything else competes
  # for the cores two OpenMP threads spin-wait on each other (measured: 25 s a step instead of 2.3)
  overrides: [train.max_steps=106, data.parse_examples=1200, data.perceive_examples=100, data.perceive_from_questions=400,
              train.save_steps=1000,
              train.threads=1]
  # measured 2026-12-17 (AMD EPYC, AVX2, 2 cores, torch 2.13.0 CPU, another 1-thread run beside
  # it), questions spell-corrected (ecqa.words.Speller), seed 0 / seed 1: 106 steps in 554 s, then
  # exact 59.5 / 52.8% (test 62.2 / 56.2, unseen phrasing 59.5 / 51.8, unseen vocab 54.2 / 47.0),
  # valid 94.8 / 93.0%, target 88.1 / 85.6%, step F1 78.6 / 75.1%, perception 98.2 / 98.6%.
  # Floors: about 3 points under the lower of the two seeds, so a change of trajectory alone
  # (a seed, a host that rounds differently) does not fail the gate.
  # Why this mix: with 300 perception pairs in 100 steps (1300 parse, 150 table, 150 question
  # pairs, the config until 2026-12-17) perception had not been learned, only a bias: seed 0 /
  # seed 1 gave 88.3 / 41.9% before the speller and 81.5 / 41.9% after it (the 41.9% runs
  # answered `close` to 463 of 504 pairs; answering `remote` to every pair scores 66.3%), so its
  # floor gated a coin. 400 pairs from the questions' attribute targets (attributes as often as
  # people ask them) and 100 from the table (every attribute) teach it in 106 steps on both seeds;
  # a perception pair is about a quarter of a parse example's work (its 24-token prefix runs once
  # per batch), so the run costs what the old one did. The parse floors are 1-4 points under the
  # old config's: 100 fewer parse examples, and floors under the weaker seed.
  floors:
    exact_match: 0.50
    exact_match.test: 0.53
    exact_match.test_unseen_phrasing: 0.48
    exact_match.test_unseen_vocab: 0.44
    valid: 0.90
    target_accuracy: 0.82
    step_f1: 0.72
    perception: 0.95
