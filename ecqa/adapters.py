"""PEFT adapters on disk: where a run's adapter is, its adapter_config.json, its base model.
Light (json and pathlib): training, export, eval and serving all read adapters through here."""

from __future__ import annotations

import json
import re
from pathlib import Path

from ecqa.config import ConfigError

_HUB_ID = re.compile(r"[A-Za-z0-9][\w.-]*/[A-Za-z0-9][\w.-]*")


def is_hub_id(name: str) -> bool:
    """``name`` is a Hugging Face hub id (owner/name) and not a local path: from_pretrained
    resolves it on the hub. ``checkpoints/base/x``, ``./x``, ``/x`` and ``~/x`` are paths."""
    return _HUB_ID.fullmatch(name) is not None and not Path(name).exists()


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


def adapter_base(adapter: Path, hub: bool = False) -> str:
    """The base model an adapter was trained on (base_model_name_or_path), which must be a model
    directory here; with ``hub`` a hub id (``is_hub_id``) passes through too, for from_pretrained."""
    path = adapter / "adapter_config.json"
    base = read_adapter_config(adapter).get("base_model_name_or_path")
    if not isinstance(base, str) or not base:
        raise ConfigError(f"{path}: no base_model_name_or_path; not a PEFT adapter config")
    if hub and is_hub_id(base):
        return base
    if not (Path(base) / "config.json").exists():
        raise FileNotFoundError(f"{path}: its base model {base} is not a model directory here; run `ecqa model "
                                "prepare NAME`, or run from the directory the run was trained in")
    return base
