"""A PEFT LoRA adapter -> a GGUF LoRA adapter (what llama.cpp's ``--lora`` and
``Llama(lora_path=...)`` load), so that one base GGUF serves several adapters.

    export_lora("checkpoints/runs/smollm2-135m-lora-cpu", "exports/smollm2")

llama.cpp adds ``scale * B @ (A @ x)`` to a base weight's output, with ``scale = alpha / rank``
taken from ``adapter.lora.alpha`` and the rank of each B. The tensors keep PEFT's layout, which
is llama.cpp's: ``blk.N.attn_q.weight.lora_a`` is A (rank x in), ``.lora_b`` is B (out x rank).
Two things change on the way: B's rows go through the same per-architecture transform as the
base weight's rows (Llama's q/k rope reordering), and any per-module scale that differs from
``alpha / rank`` (rank_pattern, alpha_pattern, rsLoRA) is folded into B.
"""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import numpy as np
from gguf import GGMLQuantizationType, GGUFWriter, Keys

from ecqa.adapters import adapter_base, adapter_dir_of, read_adapter_config
from ecqa.config import ConfigError
from ecqa.export import tensor_map
from ecqa.export.architectures import ExportError, SafetensorsSource, TensorPlan, converter_for, read_config
from ecqa.export.convert import (
    default_name,
    file_record,
    read_back,
    source_fingerprint,
    staged_outputs,
    write_gguf,
    write_manifest,
)

Q = GGMLQuantizationType
# LoRA tensors stay in float: a rank-16 B has rows of 16, not whole Q8_0 blocks of 32.
LORA_TYPES = {"f32": Q.F32, "f16": Q.F16, "bf16": Q.BF16, "q8_0": Q.F16}
PEFT_PREFIX = "base_model.model."

# adapter_config.json settings llama.cpp's LoRA cannot express; each must be off.
UNSUPPORTED = {
    "use_dora": "DoRA's magnitude vectors",
    "modules_to_save": "fully trained copies of modules (modules_to_save)",
    "trainable_token_indices": "trained embedding rows (trainable_token_indices)",
    "layer_replication": "replicated layers",
    "target_parameters": "LoRA on raw parameters",
    "alora_invocation_tokens": "activated LoRA (aLoRA)",
    "fan_in_fan_out": "fan_in_fan_out (Conv1D) layers",
}


def read_adapter(adapter: Path) -> tuple[dict, dict[str, np.ndarray]]:
    cfg = read_adapter_config(adapter)
    if cfg.get("peft_type") != "LORA":
        raise ExportError(f"{adapter}: peft_type {cfg.get('peft_type')!r}; only LORA adapters can be exported")
    for key, what in UNSUPPORTED.items():
        if cfg.get(key):
            raise ExportError(f"{adapter}: {what} cannot be expressed as a llama.cpp LoRA ({key} is set)")
    if cfg.get("bias", "none") != "none" or cfg.get("lora_bias"):
        raise ExportError(f"{adapter}: trained biases (bias={cfg.get('bias')!r}) cannot be expressed as a llama.cpp LoRA")
    path = adapter / "adapter_model.safetensors"
    if not path.exists():
        raise ExportError(f"{adapter}: no adapter_model.safetensors")
    import torch
    from safetensors import SafetensorError
    from safetensors.torch import load_file

    try:
        tensors = {k: v.to(torch.float32).numpy() for k, v in load_file(str(path)).items()}
    except (SafetensorError, OSError) as e:
        raise ExportError(f"{path}: not a readable safetensors file ({e}); is it truncated?") from None
    return cfg, tensors


def _scale(cfg: dict, module: str, rank: int) -> float:
    """PEFT's scale for ``module``; an alpha_pattern key matches a module as PEFT matches it (the
    key, as a regex, at the end of the dotted module name)."""
    alpha = cfg["lora_alpha"]
    for key, value in (cfg.get("alpha_pattern") or {}).items():
        if re.match(rf"(.*\.)?({key})$", module):
            alpha = value
            break
    return alpha / math.sqrt(rank) if cfg.get("use_rslora") else alpha / rank


def export_lora(adapter_path: str | Path, out_dir: str | Path, outtype: str = "f16", force: bool = False,
                progress: bool = True, name: str | None = None, base: str | Path | None = None) -> dict:
    """Write ``out_dir/NAME-lora-TYPE.gguf`` for the PEFT adapter at ``adapter_path`` (an adapter
    or a run directory). ``base`` overrides the adapter's base_model_name_or_path. Returns the
    manifest; its entry records the base model's fingerprint, which equals the ``source.sha256``
    of the base model's own export, so the two can be matched."""
    adapter_path = Path(adapter_path)
    adapter = adapter_dir_of(adapter_path)
    if adapter is None:
        raise ExportError(f"{adapter_path}: no adapter_config.json (not a PEFT adapter or run directory)")
    if outtype not in LORA_TYPES:
        raise ExportError(f"unknown outtype {outtype!r}; known: {', '.join(LORA_TYPES)}")
    t0 = time.perf_counter()
    cfg, tensors = read_adapter(adapter)
    if base is None:
        try:
            base = adapter_base(adapter)
        except (ConfigError, FileNotFoundError) as e:
            raise ExportError(f"{e}; or pass base=/--base the base model directory") from None
    base_dir = Path(base)
    conv = converter_for(read_config(base_dir), base_dir)  # read_config: a base that is not a model directory
    expected = conv.expected_shapes()

    pairs: dict[str, dict[str, tuple[str, np.ndarray]]] = {}
    for key, value in tensors.items():
        if not key.startswith(PEFT_PREFIX) or not (".lora_A." in key or ".lora_B." in key):
            raise ExportError(f"{adapter}: unexpected tensor {key!r} (only lora_A / lora_B are supported)")
        hf = key[len(PEFT_PREFIX):]
        ab = "a" if ".lora_A." in hf else "b"
        module = hf.replace(".lora_A", "").replace(".lora_B", "")
        try:
            target = tensor_map.gguf_name(module, conv.block_map)
        except KeyError:
            raise ExportError(f"{adapter}: LoRA on {module!r}, which the {conv.arch} map does not know") from None
        if target is None or target not in expected or not target.endswith(".weight") or len(expected[target]) != 2:
            raise ExportError(f"{adapter}: LoRA on {module!r} ({target}); only the block's linear layers can take one")
        pairs.setdefault(target, {})[ab] = (module, value)

    plans, data = [], {}
    wtype = LORA_TYPES[outtype]
    ranks = set()
    for target in sorted(pairs, key=lambda t: tensor_map.sort_key(t, conv.block_map)):
        pair = pairs[target]
        if set(pair) != {"a", "b"}:
            raise ExportError(f"{adapter}: {target} has lora_{'a' if 'a' in pair else 'b'} without its partner")
        (module, a), (_, b) = pair["a"], pair["b"]
        rows, cols = expected[target]
        rank = a.shape[0]
        if a.shape != (rank, cols) or b.shape != (rows, rank):
            raise ExportError(f"{adapter}: {module} A {a.shape} / B {b.shape} do not fit the base weight "
                              f"{(rows, cols)}; is {base_dir} the adapter's base model?")
        ranks.add(rank)
        # llama.cpp applies alpha / rank with the file's single alpha; fold what differs into B.
        factor = _scale(cfg, module.rsplit(".weight", 1)[0], rank) / (cfg["lora_alpha"] / rank)
        b = conv.transform(target, b) * np.float32(factor)
        for suffix, value in (("lora_a", a), ("lora_b", b)):
            name_ab = f"{target}.{suffix}"
            plans.append(TensorPlan(name_ab, f"{module}.{suffix}", tuple(value.shape), wtype))
            data[name_ab] = np.ascontiguousarray(value, dtype=np.float32)
    if not plans:
        raise ExportError(f"{adapter}: no LoRA tensors")

    name = name or default_name(adapter)
    label = LORA_TYPES[outtype].name.lower()
    fname = f"{name}-lora-{label}.gguf"

    def metadata(w: GGUFWriter) -> None:
        w.add_type("adapter")
        w.add_name(f"{name} (LoRA)")
        w.add_string(Keys.Adapter.TYPE, "lora")
        w.add_float32(Keys.Adapter.LORA_ALPHA, float(cfg["lora_alpha"]))
        w.add_base_model_count(1)
        w.add_base_model_name(0, default_name(base_dir))

    out_dir = Path(out_dir)
    with staged_outputs(out_dir, [fname], force) as stage:
        crcs = write_gguf(stage / fname, conv.arch, plans, metadata, lambda p: data[p.name], progress, desc=fname)
        info = read_back(stage / fname, conv.arch, {p.name: (p.shape, p.type) for p in plans}, crcs,
                         {"general.type": "adapter", "adapter.type": "lora",
                          "adapter.lora.alpha": float(cfg["lora_alpha"])})
        record = file_record(stage / fname, info, kind="lora", type=label, alpha=cfg["lora_alpha"],
                             ranks=sorted(ranks), modules=len(pairs),
                             adapter={"path": str(adapter), **source_fingerprint(adapter, [adapter / "adapter_model.safetensors", adapter / "adapter_config.json"])},
                             base_model={"path": str(base_dir), "architecture": conv.config["architectures"][0],
                                         "sha256": source_fingerprint(base_dir, SafetensorsSource(base_dir).files)["sha256"]},
                             seconds=round(time.perf_counter() - t0, 1))
        manifest = write_manifest(stage, out_dir, {fname: record})
    return manifest

