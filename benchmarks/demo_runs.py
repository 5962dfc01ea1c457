"""Demo runs side by side: what each measured, one row per run and seed (the base-model
bake-off, the real-question curve: whatever the runs vary).

    ecqa demo --config configs/demo/smollm2-135m-cpu.yaml      # checkpoints/demo
    ecqa demo --config configs/demo/gemma3-270m-cpu.yaml       # checkpoints/demo-gemma3
    # without the answer checks (the model as it wrote, under the served grammar):
    ecqa eval --model checkpoints/demo/export/ecqa-Q8_0.gguf --grammar question --readings none --out checkpoints/demo/eval/Q8_0-no-checks
    python benchmarks/demo_runs.py --run smollm2-135m:0=checkpoints/demo --run gemma3-270m:0=checkpoints/demo-gemma3 \
        --out benchmarks/results/base_bakeoff.json
    # the real-question curve: real_train questions in the mix (data.real_examples), one seed
    ecqa demo --config configs/demo/smollm2-135m-cpu.yaml out=checkpoints/r42/quarter-s0 \
        'train_overrides=[data.real_examples=152]' 'quants=[Q8_0]'
    python benchmarks/demo_runs.py --run real-152:0=checkpoints/r42/quarter-s0 --run real-608:0=checkpoints/demo

Reads each demo directory (demo.json, run/train.json, eval/*/eval.json, export/manifest.json);
nothing is run. The label before the seed names the run (for the bake-off, the base); the means
over seeds of exact match on human_test and real_test together (question-weighted) are what the
bake-off's decision rule of docs/training.md compares.
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from ecqa.io import atomic_write_text

SPLITS = ("real_test", "real_dev", "human_test", "human_dev", "test")
HELD_OUT = ("human_test", "real_test")


def _eval(path: Path) -> dict | None:
    if not (path / "eval.json").exists():
        return None
    r = json.loads((path / "eval.json").read_text())
    by = r["parse"]["by_split"]
    return {"exact_match": {s: round(100 * by[s]["exact_match"], 1) for s in SPLITS if s in by},
            "n": {s: by[s]["n"] for s in SPLITS if s in by},
            "correct": {s: round(by[s]["exact_match"] * by[s]["n"]) for s in SPLITS if s in by},
            "valid": round(100 * r["parse"]["overall"]["valid"], 1),
            "perception": round(100 * r["perception"]["accuracy"], 1) if r.get("perception") else None}


def read_run(label: str, demo_dir: Path) -> dict:
    name, _, seed = label.partition(":")
    missing = [p for p in ("demo.json", "run/train.json", "export/manifest.json", "eval/Q8_0/eval.json")
               if not (demo_dir / p).exists()]
    if missing:
        raise SystemExit(f"{demo_dir}: not a finished demo run (no {', '.join(missing)}); "
                         "run ecqa demo there first")
    demo = json.loads((demo_dir / "demo.json").read_text())
    train = json.loads((demo_dir / "run" / "train.json").read_text())
    manifest = json.loads((demo_dir / "export" / "manifest.json").read_text())
    served = _eval(demo_dir / "eval" / "Q8_0")
    held = served["correct"]
    both = sum(held[s] for s in HELD_OUT) / sum(served["n"][s] for s in HELD_OUT)
    return {
        "label": name, "seed": int(seed or 0), "dir": str(demo_dir),
        "train": {"steps": train["steps"], "seconds": train["seconds_this_session"],
                  "tokens_non_padding": train["tokens_non_padding"], "trainable_parameters": train["trainable_parameters"]},
        "served_q8_0": served, "held_out_exact_match": round(100 * both, 1),
        "no_checks_q8_0": _eval(demo_dir / "eval" / "Q8_0-no-checks"),
        "q4_k_m": _eval(demo_dir / "eval" / "Q4_K_M"),
        "mib": {rec["type"]: round(rec["bytes"] / 2**20, 1) for rec in manifest["files"].values() if rec["kind"] == "model"},
        "serve_parse_ms_p50": demo["stages"].get("serve + plan", {}).get("parse_ms_p50"),
    }


def table(rows: list[dict]) -> str:
    head = ("| run | seed | steps | train (s) | " + " | ".join(SPLITS) + " | held-out together | valid | perception "
            "| no checks: real_test / human_test | Q4_K_M human_dev / test | Q8_0 / Q4_K_M MiB | parse p50 (ms) |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    for r in rows:
        s, nc, q4 = r["served_q8_0"], r["no_checks_q8_0"], r["q4_k_m"]
        cells = [r["label"], str(r["seed"]), str(r["train"]["steps"]), f"{r['train']['seconds']:.0f}",
                 *(f"{s['exact_match'].get(k, float('nan')):.1f}" for k in SPLITS), f"{r['held_out_exact_match']:.1f}",
                 f"{s['valid']:.0f}", f"{s['perception']:.1f}",
                 f"{nc['exact_match']['real_test']:.1f} / {nc['exact_match']['human_test']:.1f}" if nc else "-",
                 f"{q4['exact_match']['human_dev']:.1f} / {q4['exact_match']['human_test']:.1f}" if q4 else "-",
                 f"{r['mib'].get('Q8_0', '-')} / {r['mib'].get('Q4_K_M', '-')}", f"{r['serve_parse_ms_p50']}"]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def decide(rows: list[dict], margin: float = 3.0) -> dict:
    """The rule: the challenger becomes the default if its mean held-out exact match over seeds is
    at least ``margin`` points ahead (the demo's time limit is checked by hand: docs/training.md)."""
    means = {}
    for r in rows:
        means.setdefault(r["label"], []).append(r["held_out_exact_match"])
    return {label: {"seeds": len(v), "mean": round(statistics.mean(v), 1)} for label, v in means.items()}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--run", action="append", required=True, metavar="LABEL:SEED=DEMO_DIR")
    p.add_argument("--note", default="", help="what was run, on which host (goes into the JSON)")
    p.add_argument("--out", help="write the rows, the means and the table as JSON here")
    args = p.parse_args(argv)
    rows = []
    for spec in args.run:
        label, sep, path = spec.partition("=")
        if not sep:
            p.error(f"--run {spec!r}: expected LABEL:SEED=DEMO_DIR")
        rows.append(read_run(label, Path(path)))
    text = table(rows)
    print(text)
    means = decide(rows)
    print("\nheld-out (human_test + real_test) exact match, mean over seeds:", means)
    if args.out:
        atomic_write_text(Path(args.out), json.dumps({"note": args.note, "rows": rows, "held_out_means": means,
                                                      "table": text}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
