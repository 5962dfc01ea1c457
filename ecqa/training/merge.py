"""Fold a run's LoRA adapter into its base model: one plain HF model to export and serve.

    ecqa merge checkpoints/runs/smollm2-135m-lora-cpu            # writes RUN/merged
    ecqa merge checkpoints/runs/qwen2.5-14b-qlora --dtype bfloat16

A QLoRA run trained against a 4-bit base, but the merge always loads the base in 16 or 32
bits: folding an adapter into nf4 weights would round it away.
"""

from __future__ import annotations

import json
from pathlib import Path

from ecqa.config import ConfigError
from ecqa.io import atomic_dir, check_output_dir


def adapter_dir_of(path: Path) -> Path | None:
    """The PEFT adapter directory of ``path``: the path itself, or a run's ``adapter/``; else None."""
    if (path / "adapter_config.json").exists():
        return path
    if (path / "adapter" / "adapter_config.json").exists():  # a run directory
        return path / "adapter"
    return None


def read_adapter_config(adapter: Path) -> dict:
    """An adapter's adapter_config.json; one that is not a JSON object is a ConfigError naming it."""
    path = adapter / "adapter_config.json"
    try:
        cfg = json.loads(path.read_text(encoding="utf-8"))
    except ValueError as e:  # not JSON, or not UTF-8
        raise ConfigError(f"{path}: not valid JSON ({e}); a truncated adapter? train the run again") from None
    if not isinstance(cfg, dict):
        raise ConfigError(f"{path}: not a PEFT adapter config (a JSON object)")
    return cfg


def adapter_base(adapter: Path) -> str:
    """The base model an adapter was trained on (base_model_name_or_path), which must be here."""
    path = adapter / "adapter_config.json"
    base = read_adapter_config(adapter).get("base_model_name_or_path")
    if not isinstance(base, str) or not base:
        raise ConfigError(f"{path}: no base_model_name_or_path; not a PEFT adapter config")
    if not (Path(base) / "config.json").exists():
        raise FileNotFoundError(f"{path}: its base model {base} is not a model directory here; run `ecqa model "
                                "prepare NAME`, or run from the directory the run was trained in")
    return base


def _run_dtype(run: Path) -> str:
    import yaml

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
    base = adapter_base(adapter)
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
