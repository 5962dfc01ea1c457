"""Exact match of one GGUF with no grammar, the pattern grammar, and the question's own words, side by side.

    python benchmarks/grammar_accuracy.py --model checkpoints/demo/export/ecqa-Q8_0.gguf --threads 2

The work is in ``ecqa.eval.grammars`` (so that tests import it). Writes
benchmarks/results/grammar_accuracy.json.
"""

import sys

from ecqa.eval.grammars import main

if __name__ == "__main__":
    sys.exit(main())
