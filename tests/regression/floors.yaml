# Pattern-accuracy floors: tests/regression/test_pattern_accuracy.py trains each entry for real on
# CPU, evaluates it on data/eval/regression.jsonl, and fails when a number falls under its floor.
# Floors are set a little under what was measured (the date and the measurement beside each);
# raise them when a change makes the model better, never lower them to make a test pass.
smollm2-135m-lora-cpu-short:
  config: configs/train/smollm2-135m-lora-cpu.yaml
  # one thread: half the speed of two on an idle 2-core machine, but when anything else competes
  # for the cores two OpenMP threads spin-wait on each other (measured: 25 s a step instead of 2.3)
  overrides: [train.max_steps=100, data.parse_examples=1400, data.perceive_examples=200, data.perceive_from_questions=0,
              train.save_steps=1000,
              train.threads=1]
  # measured 2026-12-14 on this machine (2 cores, torch 2.13.0 CPU): 100 steps in 460 s, then
  # exact 58.5% (test 61.3, unseen phrasing 54.8, unseen vocab 56.5), valid 97.2%, target 89.0%,
  # step F1 77.8%, perception 71.4%. Floors: about 4 points under each.
  floors:
    exact_match: 0.54
    exact_match.test: 0.56
    exact_match.test_unseen_phrasing: 0.50
    exact_match.test_unseen_vocab: 0.51
    valid: 0.93
    target_accuracy: 0.85
    step_f1: 0.73
    perception: 0.66
