"""Does a GGUF answer as its HF model does? Pattern exact match on the regression set, HF
(transformers, fp32) against llama.cpp at each exported type, with the same prompts, greedy.

    python -m ecqa.export.fidelity --model checkpoints/runs/smollm2-135m-lora-cpu/merged

exports the model (f16, Q8_0, Q4_K_M) into a temporary directory (or ``--gguf-dir``, reused when it
already holds an export), runs both engines over every question, prints a table and writes
``benchmarks/results/export_fidelity.json``. The gates: Q8_0 within 0.5 points of HF's exact
match, Q4_K_M within 2; the exit status is 1 when one fails.

``--run RUN_DIR`` (the run the merged model came from) adds the other way to ship it: the run's
base model quantized (``--adapter-types``, default Q4_K_M) with the run's LoRA adapter as an f16
GGUF on top, which llama.cpp applies at run time. The adapter's weights then keep 16 bits; only
the base is rounded. Those rows take the gate of their base's type.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

from tqdm import tqdm

from ecqa.adapters import adapter_base, adapter_dir_of
from ecqa.eval.data import load_rows
from ecqa.eval.score import score_parse
from ecqa.inference.hf import HFGenerator
from ecqa.io import atomic_write_text
from ecqa.prompts import parse_messages

# The largest drop in exact match (points) each type may show against HF fp32.
GATES = {"Q8_0": 0.5, "Q4_K_M": 2.0}
DEFAULT_OUT = Path("benchmarks/results/export_fidelity.json")


def compare(model_dir: str | Path, ggufs: dict[str, Path | tuple[Path, Path]], rows: list[dict], batch_size: int = 32,
            n_threads: int | None = None, progress: bool = False) -> dict:
    """Generate for every row with HF and with each GGUF (a file, or a (base, LoRA adapter) pair);
    score each; count agreement with HF."""

    from ecqa.inference.llama import LlamaModel
    convs = [parse_messages(r["question"]) for r in rows]
    t0 = time.perf_counter()
    with tqdm(total=len(rows), desc="hf", unit="q", disable=not progress) as bar:
        hf_pred = HFGenerator(model_dir, batch_size=batch_size).generate(convs, bar)
    hf_score = score_parse(rows, hf_pred)["overall"]
    result = {"questions": len(rows), "hf": {"exact_match": hf_score["exact_match"], "valid": hf_score["valid"],
                                             "seconds": round(time.perf_counter() - t0, 1)}, "gguf": {}}
    for label, path in ggufs.items():
        path, lora = path if isinstance(path, tuple) else (path, None)
        t0 = time.perf_counter()
        gen = LlamaModel(path, n_threads=n_threads, lora=lora, grammar="none", readings="none")
        try:
            with tqdm(total=len(rows), desc=label, unit="q", disable=not progress) as bar:
                pred = gen.generate(convs, bar)
            stopped = sum(r == "stop" for r in gen.finish_reasons)
        finally:
            gen.close()
        score = score_parse(rows, pred)["overall"]
        agree = sum(a == b for a, b in zip(pred, hf_pred))
        result["gguf"][label] = {
            "file": Path(path).name, "bytes": Path(path).stat().st_size + (Path(lora).stat().st_size if lora else 0),
            "lora": Path(lora).name if lora else None,
            "exact_match": score["exact_match"], "valid": score["valid"],
            "delta_points": round(100 * (score["exact_match"] - hf_score["exact_match"]), 2),
            "same_text_as_hf": agree / len(rows), "stopped": stopped / len(rows),
            "disagreements": [{"id": r["id"], "hf": b, "gguf": a} for r, a, b in zip(rows, pred, hf_pred) if a != b][:10],
            "seconds": round(time.perf_counter() - t0, 1)}
    return result


def _gate_of(label: str) -> float | None:
    return GATES.get(label.split(" + ")[0])  # "Q4_K_M + f16 adapter": its base's gate


def gates(result: dict) -> dict[str, bool]:
    return {label: g["delta_points"] >= -_gate_of(label) for label, g in result["gguf"].items()
            if _gate_of(label) is not None}


def format_table(result: dict) -> str:
    lines = [f"pattern exact match on {result['questions']} questions, HF fp32 vs llama.cpp (greedy)", "",
             "| engine | size (MiB) | exact match | vs HF (points) | same text as HF | stopped | gate |",
             "|---|---|---|---|---|---|---|",
             f"| HF fp32 | | {100 * result['hf']['exact_match']:.2f}% | | | | |"]
    ok = gates(result)
    for label, g in result["gguf"].items():
        limit = _gate_of(label)
        gate = "" if label not in ok else (f"pass (>= -{limit})" if ok[label] else f"FAIL (< -{limit})")
        lines.append(f"| {label} | {g['bytes'] / 2**20:.1f} | {100 * g['exact_match']:.2f}% | {g['delta_points']:+.2f} | "
                     f"{100 * g['same_text_as_hf']:.1f}% | {100 * g['stopped']:.1f}% | {gate} |")
    return "\n".join(lines)


def _types(text: str) -> list[str]:
    return [t.strip() for t in text.split(",") if t.strip()]


def _exported(model: str | Path, out: Path, types: list[str], progress: bool) -> dict[str, Path]:
    """The model GGUFs in ``out`` by type, exporting ``model`` there first (the first float type
    in ``types``, default f16, then the quantized ones) when ``out`` holds no export yet."""
    from ecqa.export.convert import export

    if not (out / "manifest.json").exists():
        floats = [t for t in types if t in ("f32", "f16", "bf16")]
        export(model, out, floats[0] if floats else "f16", [t for t in types if t not in floats], progress=progress)
    manifest = json.loads((out / "manifest.json").read_text())
    return {rec["type"]: out / name for name, rec in manifest["files"].items() if rec["kind"] == "model"}


def _base_and_adapter(run: Path, out: Path, types: list[str], progress: bool) -> dict[str, tuple[Path, Path]]:
    """Export the run's base model at ``types`` and its adapter (f16 GGUF LoRA) into ``out``."""
    from ecqa.export.lora import export_lora

    adapter = adapter_dir_of(run)
    if adapter is None:
        raise FileNotFoundError(f"{run}: not a run or adapter directory (no adapter_config.json)")
    base = adapter_base(adapter)
    lora = export_lora(adapter, out / "lora", "f16", progress=progress)
    (lora_file,) = [out / "lora" / n for n, rec in lora["files"].items() if rec["kind"] == "lora"]
    by_type = _exported(base, out / "base", types, progress)
    return {f"{t} + f16 adapter": (by_type[t], lora_file) for t in types}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", default="checkpoints/runs/smollm2-135m-lora-cpu/merged", help="the HF model (merged)")
    p.add_argument("--gguf-dir", help="an export of --model to use, made there first when it has no manifest.json "
                   "(default: a temporary directory)")
    p.add_argument("--types", default="f16,Q8_0,Q4_K_M", help="the GGUF types to compare")
    p.add_argument("--run", help="the run --model was merged from: also its base at --adapter-types with its "
                   "adapter as an f16 GGUF LoRA on top")
    p.add_argument("--adapter-types", default="Q4_K_M", help="the base GGUF types under the adapter")
    p.add_argument("--data", default="data/eval/regression.jsonl")
    p.add_argument("--limit", type=int, help="only the first N questions")
    p.add_argument("--threads", type=int, help="llama.cpp threads (default: half the cores)")
    p.add_argument("--out", default=str(DEFAULT_OUT))
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args(argv)

    rows, _, _ = load_rows(args.data, args.limit)
    types = _types(args.types)
    with tempfile.TemporaryDirectory(prefix="ecqa-fidelity-") as tmp:
        gguf_dir = Path(args.gguf_dir or tmp)
        t0 = time.perf_counter()
        by_type = _exported(args.model, gguf_dir, types, not args.quiet)
        missing = [t for t in types if t not in by_type]
        if missing:
            print(f"error: {gguf_dir} has no {', '.join(missing)} GGUF", file=sys.stderr)
            return 2
        ggufs: dict[str, Path | tuple[Path, Path]] = {t: by_type[t] for t in types}
        if args.run:
            ggufs.update(_base_and_adapter(Path(args.run), Path(tmp) / "adapter", _types(args.adapter_types),
                                           progress=not args.quiet))
        export_seconds = round(time.perf_counter() - t0, 1)
        result = compare(args.model, ggufs, rows, n_threads=args.threads, progress=not args.quiet)
    result.update({"model": args.model, "run": args.run, "data": args.data, "export_seconds": export_seconds, "gates": gates(result),
                   "machine": {"platform": platform.platform(), "python": platform.python_version()}})
    print(format_table(result))
    atomic_write_text(args.out, json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0 if all(result["gates"].values()) else 1


if __name__ == "__main__":
    sys.exit(main())
