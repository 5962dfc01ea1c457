# Pattern-accuracy floors: tests/regression/test_pattern_accuracy.py trains each entry for real on
# CPU, evaluates it on data/eval/regression.jsonl, and fails when a number falls under its floor.
# Floors are set a little under what was measured (the date and the measurement beside each);
# raise them when a change makes the model better, never lower them to make a test pass.
smollm2-135m-lora-cpu-short:
  config: configs/train/smollm2-135m-lora-cpu.yaml
  # one thread: half the speed of two on an idle 2-core machine, but when anything else competes
  # for the cores two OpenMP threads spin-wait on each other (measured: 25 s a step instead of 2.3)
  overrides: [train.max_steps=100, data.parse_examples=1300, data.perceive_examples=150, data.perceive_from_questions=150,
              train.save_steps=1000,
              train.threads=1]
  # measured 2026-12-16 (Xeon @ 2.0 GHz, 2 cores, torch 2.13.0 CPU, another 1-thread run beside
  # it): 100 steps in 721 s, then exact 55.2% (test 57.7, unseen phrasing 53.0, unseen vocab 52.4),
  # valid 94.9%, target 89.1%, step F1 75.5%, perception 88.3%. Floors: about 4 points under each.
  # The run is deterministic (the previous config gave the same numbers to the last digit on two
  # different CPUs), but after 100 steps its numbers hang on the exact trajectory: this config
  # with train.seed=1 gave exact 60.4% and perception 41.9% (463 of 504 answers `close`), and
  # 1200 parse, 200 table and 200 question pairs gave perception 66.5% (seed 0) and 96.0% (seed 1).
  # A change that fails on perception alone: add train.seed=1 to the overrides and run the gate
  # again (the floors are for seed 0) to see whether it is the change or the trajectory.
  # The previous config (1400 parse, 200 table pairs, none from the questions) had perception
  # 71.4% against 66.3% for answering `remote` every time, so its floor of 66% gated little; the
  # pairs from the questions are what the regression set asks, and 100 fewer parse examples is
  # why the parse floors are 1-3 points under that config's.
  floors:
    exact_match: 0.51
    exact_match.test: 0.54
    exact_match.test_unseen_phrasing: 0.49
    exact_match.test_unseen_vocab: 0.48
    valid: 0.91
    target_accuracy: 0.85
    step_f1: 0.71
    perception: 0.84
