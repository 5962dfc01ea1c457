"""Pattern exact match on the regression set, HF fp32 against each GGUF type, side by side.

    python benchmarks/export_fidelity.py --model checkpoints/runs/smollm2-135m-lora-cpu/merged

The work is in ``ecqa.export.fidelity`` (so that tests import it); this is the benchmark's entry
point next to the others. Writes benchmarks/results/export_fidelity.json.
"""

import sys

from ecqa.export.fidelity import main

if __name__ == "__main__":
    sys.exit(main())
