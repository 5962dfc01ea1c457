"""End-to-end planning: sequential and one-step planners over the generated test homes.

    python benchmarks/e2e.py --config configs/bench/e2e.yaml [--server URL]

The same as ``ecqa bench e2e``; the work is in ``ecqa.planner.bench`` (so that tests import it).
Writes benchmarks/results/e2e/e2e.json and e2e.png.
"""

import argparse
import sys

from ecqa.planner.bench import add_bench_e2e_arguments, bench_e2e_main

if __name__ == "__main__":
    parser = add_bench_e2e_arguments(argparse.ArgumentParser(description=__doc__.splitlines()[0]))
    sys.exit(bench_e2e_main(parser.parse_args()))
