"""GGUF export for llama.cpp: ``ecqa export``.

    ecqa export --model checkpoints/runs/smollm2-135m-lora-cpu/merged --out exports/smollm2 --quants Q8_0,Q4_K_M
    ecqa export --model checkpoints/runs/smollm2-135m-lora-cpu --out exports/smollm2     # the LoRA adapter alone
    ecqa export --model configs/export/shapes/qwen2.5-7b-instruct.json --dry-run --config configs/export/orin.yaml

A model directory (a merged run or a base model) becomes NAME-OUTTYPE.gguf plus one file per
quantization; an adapter or run directory becomes NAME-lora-TYPE.gguf for a base GGUF exported
separately; ``--dry-run`` prints sizes and memory for a config.json alone. Precedence: defaults
(:class:`ExportConfig`) < ``--config`` YAML < flags. Heavy imports wait inside the functions, so
``ecqa --help`` stays instant.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from ecqa.adapters import adapter_dir_of
from ecqa.config import ConfigError, load_config
from ecqa.io import OutputExistsError


@dataclass
class TargetConfig:
    """The device a profile is for; only the dry run's memory column reads it."""

    name: str = "any"
    memory_gib: float = 0.0          # unified memory the device has (0: not stated)
    n_ctx: list[int] = field(default_factory=lambda: [4096])  # contexts the server allocates KV cache for


@dataclass
class ExportConfig:
    outtype: Literal["f32", "f16", "bf16", "q8_0"] = "f16"  # f16: the usual base for quantizing and for LoRA
    quants: list[str] = field(default_factory=list)       # llama_model_quantize mixes, e.g. [Q4_K_M, Q8_0]
    name: str | None = None                                # file stem; default the model (or run) directory name
    threads: int = 0                                       # quantizer threads; 0: all cores
    imatrix: str | None = None                             # importance matrix .npz (python -m ecqa.export.imatrix)
    target: TargetConfig = field(default_factory=TargetConfig)

    def validate(self) -> None:
        from ecqa.export.quantize import parse_quants

        self.quants = parse_quants(self.quants)
        if any(c <= 0 for c in self.target.n_ctx):
            raise ValueError("target.n_ctx: contexts must be positive")


def add_export_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--model", required=True, help="a HF model directory (merged run or base), a PEFT "
                        "adapter or run directory (exports the LoRA adapter), or with --dry-run a config.json")
    parser.add_argument("--out", help="output directory (required unless --dry-run)")
    parser.add_argument("--config", help="configs/export/NAME.yaml (defaults < this file < flags)")
    parser.add_argument("--outtype", choices=["f32", "f16", "bf16", "q8_0"], help="the converter's own output type")
    parser.add_argument("--quants", help="comma-separated llama.cpp quantizations: Q8_0,Q6_K,Q5_K_M,Q4_K_M,Q4_0")
    parser.add_argument("--name", help="file stem (default: the model or run directory's name)")
    parser.add_argument("--base", help="for an adapter: its base model directory (default: from adapter_config.json)")
    parser.add_argument("--threads", type=int, help="quantizer threads (0: all cores)")
    parser.add_argument("--imatrix", help="an importance matrix .npz for the quantizer (python -m ecqa.export.imatrix)")
    parser.add_argument("--dry-run", action="store_true", help="print file sizes and memory per type; write nothing")
    parser.add_argument("--tokenizer", help="with --dry-run: a tokenizer directory, so the metadata size is exact")
    parser.add_argument("--force", action="store_true", help="replace output files that exist")
    parser.add_argument("--quiet", action="store_true", help="no progress bars")
    parser.add_argument("--json", action="store_true", help="print the manifest (or the dry-run table) as JSON")
    parser.add_argument("override", nargs="*", help="config overrides, key=value (quants=[Q4_K_M])")
    return parser


def load_export_config(args) -> ExportConfig:
    from ecqa.export.quantize import parse_quants

    cfg = load_config(ExportConfig, args.config, getattr(args, "override", None) or ())
    if args.outtype:
        cfg.outtype = args.outtype
    if args.quants is not None:
        cfg.quants = parse_quants(args.quants)
    if args.name:
        cfg.name = args.name
    if args.threads is not None:
        cfg.threads = args.threads
    if getattr(args, "imatrix", None):
        cfg.imatrix = args.imatrix
    return cfg


def export_main(args) -> int:
    """``ecqa export``: returns the exit status (2 for bad input, with the reason on stderr)."""
    from ecqa.export.convert import ExportError, dry_run, export, format_dry_run
    from ecqa.export.lora import export_lora

    try:
        cfg = load_export_config(args)
        model = Path(args.model)
        if args.dry_run:
            result = dry_run(model, cfg.quants or _all_quants(), cfg.outtype, cfg.target.n_ctx, args.tokenizer)
            print(json.dumps(result, indent=2) if args.json else format_dry_run(result))
            return 0
        if not args.out:
            raise ExportError("--out is required (or pass --dry-run)")
        if adapter_dir_of(model) is not None and not (model / "config.json").exists():
            manifest = export_lora(model, args.out, cfg.outtype, force=args.force, progress=not args.quiet,
                                   name=cfg.name, base=args.base)
        else:
            manifest = export(model, args.out, cfg.outtype, cfg.quants, force=args.force, progress=not args.quiet,
                              name=cfg.name, threads=cfg.threads, imatrix=cfg.imatrix)
    except (ExportError, ConfigError, OutputExistsError, FileNotFoundError, ValueError) as e:
        # ValueError covers the tokenizer's and the quantization names' errors, which say what is wrong
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(manifest, indent=2))
    else:
        for fname, rec in manifest["files"].items():
            print(f"{Path(args.out) / fname}: {rec['type']}, {rec['bytes'] / 2**20:.1f} MiB, "
                  f"{rec['bits_per_weight']:.2f} bits/weight")
    return 0


def _all_quants() -> list[str]:
    from ecqa.export.quantize import QUANTS

    return list(QUANTS)


def main(argv: list[str] | None = None) -> int:
    parser = add_export_arguments(argparse.ArgumentParser(prog="python -m ecqa.export", description=__doc__.split("\n\n")[0]))
    return export_main(parser.parse_args(argv))
