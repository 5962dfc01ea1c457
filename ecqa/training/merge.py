"""Fold a run's LoRA adapter into its base model: one plain HF model to export and serve.

    ecqa merge checkpoints/runs/smollm2-135m-lora-cpu            # writes RUN/merged
    ecqa merge checkpoints/runs/qwen2.5-14b-qlora --dtype bfloat16

A QLoRA run trained against a 4-bit base, but the merge always loads the base in 16 or 32
bits: folding an adapter into nf4 weights would round it away. An adapter whose base is a hub
id (``Qwen/Qwen2.5-7B-Instruct``) merges onto that model as from_pretrained fetches it.
"""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from ecqa.adapters import adapter_base, adapter_dir_of
from ecqa.config import ConfigError
from ecqa.io import atomic_dir, check_output_dir


def _run_dtype(run: Path) -> str:
    cfg = run / "config.yaml"
    if not cfg.exists():
        return "float32"
    try:
        data = yaml.safe_load(cfg.read_text(encoding="utf-8"))
    except (yaml.YAMLError, UnicodeDecodeError):
        raise ConfigError(f"{cfg}: not valid YAML; pass --dtype, or train the run again") from None
    model = data.get("model") if isinstance(data, dict) else None
    return model.get("dtype", "float32") if isinstance(model, dict) else "float32"


def merge(run: str | Path, out: str | Path | None = None, dtype: str | None = None, force: bool = False) -> Path:
    run = Path(run)
    adapter = adapter_dir_of(run)
    if adapter is None:
        raise FileNotFoundError(f"{run}: no adapter/ (has training finished?)")
    out = Path(out) if out else run / "merged"
    if out.exists() and (out / "config.json").exists() and not force:
        print(f"{out}: already merged; pass --force to merge again")
        return out
    check_output_dir(out, force=True)  # a file in the way is an error now, not after loading the model
    base = adapter_base(adapter, hub=True)  # a hub id: from_pretrained fetches it
    dtype = dtype or _run_dtype(run)
    import torch  # after the checks: a bad path is an error at once
    from peft import PeftModel
    from transformers import AutoModelForCausalLM, AutoTokenizer

    model = AutoModelForCausalLM.from_pretrained(base, dtype=getattr(torch, dtype))
    model = PeftModel.from_pretrained(model, adapter).merge_and_unload()
    tokenizer = AutoTokenizer.from_pretrained(adapter)
    with atomic_dir(out, force=True) as tmp:
        model.save_pretrained(tmp)
        tokenizer.save_pretrained(tmp)
        (tmp / "merge.json").write_text(json.dumps({"base": base, "adapter": str(adapter), "dtype": dtype}, indent=2))
    return out
