"""The prepared GPU check: training, export and decoding at a real shape, in one command.

    python benchmarks/gpu/check.py OUT_DIR                                   # 7B on one GPU (about 8 min on an H100)
    python benchmarks/gpu/check.py OUT_DIR --shape tiny --config configs/train/tiny-qwen2-cpu.yaml --steps 3  # CPU, CI

benchmarks/gpu/check.sh is the same with the wheels a bare GPU machine lacks put on the path.
Three parts, each writing its JSON under OUT_DIR:

  train.json   `ecqa bench train` on a random model of the shape (the config against a padded
               HF Trainer baseline; flash_attention_2 too where flash-attn is installed);
  export.json  the same random model exported (f16, Q4_K_M) by `ecqa export`, its file sizes
               beside the dry run's (`ecqa export --dry-run` over the shape's config): they must
               agree to the byte, less the metadata's few bytes;
  decode.json  tokens/s of the Q4_K_M file under llama.cpp (this machine's build: the CPU one
               here), and the bytes each token reads (every weight once), from which the Orin
               figure is projected by memory bandwidth (204.8 GB/s on a Jetson AGX Orin 64 GB),
               next to published Orin figures for a 4-bit 7B.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

ORIN_BANDWIDTH = 204.8e9  # bytes/s, Jetson AGX Orin 64 GB (NVIDIA's module data sheet)
# Published decode figures for a 4-bit Llama-2-7B on a Jetson AGX Orin: what the projection is read against.
ORIN_PUBLISHED = {"llama.cpp Llama-2-7B 4-bit": 22.5, "MLC Llama-2-7B 4-bit": 46.9}


def part_train(args, out: Path, base: Path) -> dict:
    from ecqa.training.bench import bench_train, format_table, shape_model

    result = bench_train(args.config, [f"model.base={base}", *args.overrides], steps=args.steps,
                         examples=args.examples)
    result["shape"] = args.shape  # built once, before this part, for every part
    result["parameters"] = sum(p.numel() for p in shape_model(args.shape, "meta").parameters())
    (out / "train.json").write_text(json.dumps(result, indent=2) + "\n")
    print(format_table(result))
    return result


def part_export(args, out: Path, base: Path, tmp: Path) -> dict:
    from ecqa.export.convert import dry_run, export
    from ecqa.training.bench import SHAPES

    quants = ["Q4_K_M"]
    t0 = time.perf_counter()
    manifest = export(base, tmp / "export", "f16", quants, name=args.shape, progress=False)
    seconds = round(time.perf_counter() - t0, 1)
    # the dry run over the shape's config, with the same tokenizer's vocabulary in its metadata
    predicted = {r["type"]: r["file_bytes"]
                 for r in dry_run(SHAPES / f"{args.shape}.json", quants, "f16", tokenizer_dir=base)["rows"]}
    files = {r["type"]: {"file": name, "bytes": r["bytes"], "dry_run_bytes": predicted[r["type"]],
                         "bits_per_weight": round(r["bits_per_weight"], 3)}
             for name, r in manifest["files"].items() if r["kind"] == "model"}
    # the file's metadata names the model, the dry run names the config: a few bytes apart
    agree = all(abs(f["bytes"] - f["dry_run_bytes"]) <= 64 for f in files.values())
    result = {"shape": args.shape, "seconds": seconds, "files": files, "sizes_agree": agree}
    (out / "export.json").write_text(json.dumps(result, indent=2) + "\n")
    for t, f in files.items():
        print(f"export {t}: {f['bytes'] / 2**30:.3f} GiB, dry run {f['dry_run_bytes'] / 2**30:.3f} GiB")
    return result


def part_decode(args, out: Path, tmp: Path, export: dict) -> dict:
    from gguf import GGUFReader
    from llama_cpp import Llama

    path = tmp / "export" / export["files"]["Q4_K_M"]["file"]
    tensors = GGUFReader(path).tensors
    # every weight is read once a token, but of an untied embedding only the token's own row
    untied = any(t.name == "output.weight" for t in tensors)
    weights = sum(int(t.n_bytes) for t in tensors if not (untied and t.name == "token_embd.weight"))
    llm = Llama(model_path=str(path), n_ctx=256, n_gpu_layers=-1, n_threads=os.cpu_count(), verbose=False, seed=0)
    prompt = llm.tokenize(b"Where is the red mug?")
    llm.eval(prompt)
    n, t0 = 0, time.perf_counter()
    for _ in range(args.decode_tokens):  # greedy, one token a pass: what serving a pattern does
        token = llm.sample(temp=0.0)
        llm.eval([token])
        n += 1
    seconds = time.perf_counter() - t0
    tps = n / seconds
    result = {"file": path.name, "tokens": n, "tokens_per_second": round(tps, 2),
              "bytes_per_token": weights, "achieved_bandwidth_gb_s": round(tps * weights / 1e9, 1),
              "orin_projection_tokens_per_second": round(ORIN_BANDWIDTH / weights, 1),
              "orin_published": ORIN_PUBLISHED,
              "note": "the projection is the bandwidth bound (every weight read once a token); "
                      "real decoding reaches 60-80% of it"}
    (out / "decode.json").write_text(json.dumps(result, indent=2) + "\n")
    print(f"decode {path.name}: {tps:.1f} tokens/s here, {weights / 2**30:.2f} GiB a token; "
          f"Orin bound {result['orin_projection_tokens_per_second']} tokens/s")
    return result


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out", type=Path, help="directory for train.json, export.json, decode.json")
    p.add_argument("--shape", default="qwen2.5-7b-instruct", help="configs/export/shapes/NAME.json")
    p.add_argument("--config", default="configs/train/qwen2.5-7b-lora.yaml")
    p.add_argument("--tokenizer", type=Path, default=Path("checkpoints/base/qwen2-tokenizer"))
    p.add_argument("--steps", type=int, default=20)
    p.add_argument("--examples", type=int, default=2000)
    p.add_argument("--decode-tokens", type=int, default=64)
    p.add_argument("--parts", default="train,export,decode")
    p.add_argument("overrides", nargs="*", help="training config overrides, KEY=VALUE")
    args = p.parse_intermixed_args(argv)  # OUT_DIR first, overrides last, options between
    parts = args.parts.split(",")
    args.out.mkdir(parents=True, exist_ok=True)
    from ecqa.training.bench import build_shape

    summary = {}
    with tempfile.TemporaryDirectory(prefix="ecqa-gpu-check-") as tmp:
        tmp = Path(tmp)
        t0 = time.perf_counter()
        base = build_shape(args.shape, tmp / "model", args.tokenizer)  # one random model for every part
        summary["build_seconds"] = round(time.perf_counter() - t0, 1)
        if "train" in parts:
            summary["train"] = part_train(args, args.out, base)
        if "export" in parts or "decode" in parts:
            summary["export"] = part_export(args, args.out, base, tmp)
        if "decode" in parts:
            summary["decode"] = part_decode(args, args.out, tmp, summary["export"])
    ok = summary.get("export", {}).get("sizes_agree", True)
    print(f"wrote {args.out}; sizes agree with the dry run: {ok}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
