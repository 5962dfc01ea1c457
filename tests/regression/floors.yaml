# Pattern-accuracy floors: tests/regression/test_pattern_accuracy.py trains each entry for real on
# CPU, evaluates it on data/eval/regression.jsonl, and fails when a number falls under its floor.
# Floors are set a little under what was measured (the date and the measurement beside each);
# raise them when a change makes the model better, never lower them to make a test pass.
smollm2-135m-lora-cpu-short:
  config: configs/train/smollm2-135m-lora-cpu.yaml
  # one thread: half the speed of two on an idle 2-core machine, but when anything else competes
  # for the cores two OpenMP threads spin-wait on each other (measured: 25 s a step instead of 2.3)
  overrides: [train.max_steps=100, data.parse_examples=1400, data.perceive_examples=200, train.save_steps=1000,
              train.threads=1]
  floors:
    exact_match: 0.0        # set from the first measured run
