"""Fold a run's LoRA adapter into its base model: one plain HF model to export and serve.

    ecqa merge checkpoints/runs/smollm2-135m-lora-cpu            # writes RUN/merged
    ecqa merge checkpoints/runs/qwen2.5-14b-qlora --dtype bfloat16

A QLoRA run trained against a 4-bit base, but the merge always loads the base in 16 or 32
bits: folding an adapter into nf4 weights would round it away.
"""

from __future__ import annotations

import json
from pathlib import Path

from ecqa.io import atomic_dir


def adapter_dir_of(path: Path) -> Path | None:
    """The PEFT adapter directory of ``path``: the path itself, or a run's ``adapter/``; else None."""
    if (path / "adapter_config.json").exists():
        return path
    if (path / "adapter" / "adapter_config.json").exists():  # a run directory
        return path / "adapter"
    return None


def _run_dtype(run: Path) -> str:
    import yaml

    cfg = run / "config.yaml"
    if not cfg.exists():
        return "float32"
    return yaml.safe_load(cfg.read_text()).get("model", {}).get("dtype", "float32")


def merge(run: str | Path, out: str | Path | None = None, dtype: str | None = None, force: bool = False) -> Path:
    import torch
    from peft import PeftModel
    from transformers import AutoModelForCausalLM, AutoTokenizer

    run = Path(run)
    adapter = adapter_dir_of(run)
    if adapter is None:
        raise FileNotFoundError(f"{run}: no adapter/ (has training finished?)")
    out = Path(out) if out else run / "merged"
    if out.exists() and (out / "config.json").exists() and not force:
        print(f"{out}: already merged; pass --force to merge again")
        return out
    base = json.loads((adapter / "adapter_config.json").read_text())["base_model_name_or_path"]
    dtype = dtype or _run_dtype(run)
    model = AutoModelForCausalLM.from_pretrained(base, dtype=getattr(torch, dtype))
    model = PeftModel.from_pretrained(model, adapter).merge_and_unload()
    tokenizer = AutoTokenizer.from_pretrained(adapter)
    with atomic_dir(out, force=True) as tmp:
        model.save_pretrained(tmp)
        tokenizer.save_pretrained(tmp)
        (tmp / "merge.json").write_text(json.dumps({"base": base, "adapter": str(adapter), "dtype": dtype}, indent=2))
    return out
