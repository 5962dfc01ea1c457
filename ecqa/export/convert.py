"""HF model directory -> GGUF for llama.cpp, then llama.cpp's own quantizer.

    from ecqa.export.convert import export, dry_run
    export("checkpoints/runs/smollm2-135m-lora-cpu/merged", "exports/smollm2", "f16", ["Q8_0", "Q4_K_M"])
    dry_run("configs/export/shapes/qwen2.5-7b-instruct.json", ["Q8_0", "Q4_K_M"])

One class per HF architecture, looked up by the config's ``architectures`` entry
(:data:`REGISTRY`). A class overrides small hooks (read the hyperparameters, write them, change a
tensor on its way out); :class:`ModelConverter` fixes the order of everything else: check the
source, plan every tensor (name, shape, type), write the file, read it back. The tensor names
are data (:mod:`ecqa.export.tensor_map`).

Every file is written under a temporary name in a staging directory beside the outputs, read
back with GGUFReader (names, shapes, types, a checksum of every tensor's bytes, the metadata)
and only then renamed into place; on any error the staging directory goes and nothing is left.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import os
import shutil
import tempfile
import time
import zlib
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from gguf import GGML_QUANT_SIZES, GGML_QUANT_VERSION, GGMLQuantizationType, GGUFReader, GGUFWriter, LlamaFileType

from ecqa.export import tensor_map
from ecqa.export.tokenizer import TokenizerError, Vocab, build_vocab, load_tokenizer
from ecqa.io import OutputExistsError, atomic_write_text, sha256_file
from ecqa.prompts import parse_messages

CONVERTER_VERSION = "2"  # 2: the metadata llama.cpp's converter writes (general.type, key_length, ...)
Q = GGMLQuantizationType

# --outtype -> (the type of 2-D weight matrices, general.file_type). 1-D tensors (norms,
# biases) stay f32 in every type: they are tiny and llama.cpp computes them in f32 anyway.
OUTTYPES: dict[str, tuple[GGMLQuantizationType, LlamaFileType]] = {
    "f32": (Q.F32, LlamaFileType.ALL_F32),
    "f16": (Q.F16, LlamaFileType.MOSTLY_F16),
    "bf16": (Q.BF16, LlamaFileType.MOSTLY_BF16),
    "q8_0": (Q.Q8_0, LlamaFileType.MOSTLY_Q8_0),
}

# Files that define a model's behaviour; their sha256s make up the source fingerprint.
SOURCE_FILES = ("config.json", "generation_config.json", "tokenizer.json", "tokenizer_config.json",
                "special_tokens_map.json", "vocab.json", "merges.txt", "added_tokens.json", "chat_template.jinja")


class ExportError(ValueError):
    """The input cannot be exported faithfully; the message says why and what to do."""


# ---------------------------------------------------------------------------------------------
# Sources: where tensors come from. Both give HF names and numpy-order shapes; only the real one
# has data.


class SafetensorsSource:
    """The safetensors file(s) of a HF model directory, opened lazily, one tensor at a time."""

    def __init__(self, model_dir: Path):
        from safetensors import SafetensorError, safe_open

        index = model_dir / "model.safetensors.index.json"
        if index.exists():
            weight_map = json.loads(index.read_text())["weight_map"]
            self.files = sorted({model_dir / f for f in weight_map.values()})
        elif (model_dir / "model.safetensors").exists():
            self.files = [model_dir / "model.safetensors"]
        else:
            other = sorted(p.name for p in model_dir.glob("*.bin")) or sorted(p.name for p in model_dir.glob("*.pt"))
            hint = f" (it has {other[0]}: load and save_pretrained it to get safetensors)" if other else ""
            raise ExportError(f"{model_dir}: no model.safetensors or model.safetensors.index.json{hint}")
        self._handles = {}
        self._where: dict[str, Any] = {}
        self.shapes: dict[str, tuple[int, ...]] = {}
        self.dtypes: dict[str, str] = {}
        for path in self.files:
            if not path.exists():
                raise ExportError(f"{path}: listed in the index but missing")
            try:
                # safetensors checks here that the header parses and the data covers every
                # tensor's byte range, so a truncated download fails before we write anything
                handle = safe_open(str(path), framework="pt")
            except (SafetensorError, OSError) as e:
                raise ExportError(f"{path}: not a readable safetensors file ({e}); is it truncated?") from None
            self._handles[path] = handle
            for key in handle.keys():
                sl = handle.get_slice(key)
                self.shapes[key] = tuple(sl.get_shape())
                self.dtypes[key] = sl.get_dtype()
                self._where[key] = handle

    def get(self, name: str) -> np.ndarray:
        import torch

        t = self._where[name].get_tensor(name)
        return t.to(torch.float32).numpy()

    @property
    def dtype(self) -> str:
        """The dominant dtype of the weights (F32, BF16, F16)."""
        return Counter(self.dtypes.values()).most_common(1)[0][0]


class MetaSource:
    """Shapes from a config alone: the HF model built on the meta device (no memory, no weights),
    so that the dry run plans exactly the tensors a real export of that config would."""

    def __init__(self, config: dict):
        import torch
        from transformers import AutoConfig, AutoModelForCausalLM

        cfg = AutoConfig.for_model(**config)
        with torch.device("meta"):
            model = AutoModelForCausalLM.from_config(cfg)
        self.shapes = {k: tuple(v.shape) for k, v in model.state_dict().items()}
        self.files: list[Path] = []
        self.dtype = str(config.get("torch_dtype") or config.get("dtype") or "bfloat16")

    def get(self, name: str) -> np.ndarray:
        raise RuntimeError("a meta source has shapes only")


# ---------------------------------------------------------------------------------------------
# The registry: one converter class per HF architecture.


@dataclass(frozen=True)
class HParams:
    n_layer: int
    n_embd: int
    n_ff: int
    n_head: int
    n_head_kv: int
    head_dim: int
    n_vocab: int
    n_ctx: int
    rope_theta: float
    rms_eps: float
    tied: bool
    qkv_bias: bool
    rope_scaling: dict | None = None


@dataclass(frozen=True)
class TensorPlan:
    name: str              # GGUF name
    hf_name: str
    shape: tuple[int, ...]  # numpy order (rows, cols)
    type: GGMLQuantizationType

    @property
    def nbytes(self) -> int:
        return tensor_nbytes(self.shape, self.type)


def tensor_nbytes(shape: tuple[int, ...], qtype: GGMLQuantizationType) -> int:
    block, size = GGML_QUANT_SIZES[qtype]
    rows = int(np.prod(shape[:-1])) if len(shape) > 1 else 1
    return rows * (shape[-1] // block) * size


REGISTRY: dict[str, type[ModelConverter]] = {}


def register(*architectures: str):
    def wrap(cls):
        for name in architectures:
            REGISTRY[name] = cls
        return cls
    return wrap


def read_config(model_dir: Path) -> dict:
    path = model_dir if model_dir.is_file() else model_dir / "config.json"
    if not model_dir.exists():
        raise ExportError(f"{model_dir}: no such file or directory")
    if not path.exists():
        raise ExportError(f"{model_dir}: no config.json; not a HF model directory")
    try:
        return json.loads(path.read_text())
    except ValueError as e:
        raise ExportError(f"{path}: not valid JSON ({e})") from None


def converter_for(config: dict, where: str | Path) -> ModelConverter:
    archs = config.get("architectures") or []
    for arch in archs:
        if arch in REGISTRY:
            return REGISTRY[arch](config, str(where))
    raise ExportError(f"{where}: architecture {archs or config.get('model_type')!r} is not supported; "
                      f"supported: {', '.join(sorted(REGISTRY))}")


class ModelConverter:
    """What every decoder-only architecture shares. Subclasses set ``arch`` and override hooks."""

    arch: ClassVar[str]
    qkv_bias: ClassVar[bool] = False
    block_map: ClassVar[dict[str, str]] = tensor_map.BLOCK  # HF module -> GGUF name within a block

    def __init__(self, config: dict, where: str):
        self.config, self.where = config, where
        self.hp = self.read_hparams(config)

    # -- hooks ---------------------------------------------------------------------------------
    def read_hparams(self, c: dict) -> HParams:
        def need(key: str) -> Any:
            if key not in c:
                raise ExportError(f"{self.where}: config.json lacks {key!r}")
            return c[key]

        if c.get("hidden_act", "silu") != "silu":
            raise ExportError(f"{self.where}: hidden_act {c['hidden_act']!r}; the {self.arch} graph in llama.cpp is SwiGLU (silu)")
        n_head = need("num_attention_heads")
        rope = c.get("rope_parameters") or {}  # transformers 5 keeps rope_theta here
        scaling = c.get("rope_scaling") or (rope if rope.get("rope_type", "default") != "default" else None)
        if scaling and (scaling.get("rope_type") or scaling.get("type")) not in ("linear", "yarn"):
            raise ExportError(f"{self.where}: rope scaling {scaling} is not supported (default, linear, yarn are)")
        return HParams(
            n_layer=need("num_hidden_layers"), n_embd=need("hidden_size"), n_ff=need("intermediate_size"),
            n_head=n_head, n_head_kv=c.get("num_key_value_heads") or n_head,
            head_dim=c.get("head_dim") or need("hidden_size") // n_head, n_vocab=need("vocab_size"),
            n_ctx=need("max_position_embeddings"),
            rope_theta=float(rope.get("rope_theta") or c.get("rope_theta") or 10000.0),
            rms_eps=float(need("rms_norm_eps")), tied=bool(c.get("tie_word_embeddings", False)),
            qkv_bias=self.qkv_bias or bool(c.get("attention_bias", False)), rope_scaling=scaling)

    def write_hparams(self, w: GGUFWriter) -> None:
        hp = self.hp
        w.add_context_length(hp.n_ctx)
        w.add_embedding_length(hp.n_embd)
        w.add_block_count(hp.n_layer)
        w.add_feed_forward_length(hp.n_ff)
        w.add_head_count(hp.n_head)
        w.add_head_count_kv(hp.n_head_kv)
        w.add_rope_freq_base(hp.rope_theta)
        w.add_layer_norm_rms_eps(hp.rms_eps)
        # llama.cpp's converter writes these whenever config.json has head_dim (SmolLM2's and
        # transformers' Llama configs do; Qwen2's do not); they are needed when it is not n_embd/n_head.
        if self.config.get("head_dim") is not None or hp.head_dim != hp.n_embd // hp.n_head:
            w.add_key_length(hp.head_dim)
            w.add_value_length(hp.head_dim)
        if hp.rope_scaling:
            from gguf import RopeScalingType

            kind = hp.rope_scaling.get("rope_type") or hp.rope_scaling.get("type")
            w.add_rope_scaling_type(RopeScalingType.LINEAR if kind == "linear" else RopeScalingType.YARN)
            w.add_rope_scaling_factor(float(hp.rope_scaling["factor"]))
            if "original_max_position_embeddings" in hp.rope_scaling:
                w.add_rope_scaling_orig_ctx_len(int(hp.rope_scaling["original_max_position_embeddings"]))

    def transform(self, name: str, data: np.ndarray) -> np.ndarray:
        """A tensor on its way from HF's layout to llama.cpp's. Identity unless overridden."""
        return data

    # -- fixed ---------------------------------------------------------------------------------
    def expected_shapes(self) -> dict[str, tuple[int, ...]]:
        hp = self.hp
        q, kv = hp.n_head * hp.head_dim, hp.n_head_kv * hp.head_dim
        out = {"token_embd.weight": (hp.n_vocab, hp.n_embd), "output_norm.weight": (hp.n_embd,)}
        if not hp.tied:
            out["output.weight"] = (hp.n_vocab, hp.n_embd)
        block = {"attn_norm.weight": (hp.n_embd,), "attn_q.weight": (q, hp.n_embd), "attn_k.weight": (kv, hp.n_embd),
                 "attn_v.weight": (kv, hp.n_embd), "attn_output.weight": (hp.n_embd, q), "ffn_norm.weight": (hp.n_embd,),
                 "ffn_gate.weight": (hp.n_ff, hp.n_embd), "ffn_up.weight": (hp.n_ff, hp.n_embd),
                 "ffn_down.weight": (hp.n_embd, hp.n_ff)}
        if hp.qkv_bias:
            block.update({"attn_q.bias": (q,), "attn_k.bias": (kv,), "attn_v.bias": (kv,)})
        for i in range(hp.n_layer):
            out.update({f"blk.{i}.{k}": v for k, v in block.items()})
        return out

    def map_tensors(self, shapes: dict[str, tuple[int, ...]]) -> dict[str, tuple[str, tuple[int, ...]]]:
        """GGUF name -> (HF name, shape) for every tensor to write; errors name what does not fit."""
        mapped, unknown = {}, []
        for hf, shape in shapes.items():
            try:
                name = tensor_map.gguf_name(hf, self.block_map)
            except KeyError:
                unknown.append(hf)
                continue
            if name is None or (name == "output.weight" and self.hp.tied):
                continue  # tied: llama.cpp reads the output layer from token_embd
            mapped[name] = (hf, shape)
        if unknown:
            raise ExportError(f"{self.where}: {len(unknown)} tensor(s) the {self.arch} map does not know, "
                              f"e.g. {unknown[:4]}; is this really a plain {self.arch} model?")
        expected = self.expected_shapes()
        missing = [n for n in expected if n not in mapped]
        extra = [n for n in mapped if n not in expected]
        wrong = [f"{mapped[n][0]} {mapped[n][1]} != {expected[n]}" for n in expected
                 if n in mapped and tuple(mapped[n][1]) != expected[n]]
        if "output.weight" in missing:
            raise ExportError(f"{self.where}: config.json says the output layer is untied but there is no lm_head.weight")
        if missing or extra or wrong:
            raise ExportError(f"{self.where}: the weights do not fit config.json: missing {[mapped.get(n, n) for n in missing][:4]}, "
                              f"unexpected {extra[:4]}, wrong shape {wrong[:4]}")
        return mapped

    def plan(self, shapes: dict[str, tuple[int, ...]], outtype: str) -> list[TensorPlan]:
        weight_type = OUTTYPES[outtype][0]
        plans = []
        for name, (hf, shape) in self.map_tensors(shapes).items():
            t = Q.F32
            if len(shape) == 2:
                t = weight_type
                if t == Q.Q8_0 and shape[-1] % GGML_QUANT_SIZES[Q.Q8_0][0]:
                    t = Q.F16  # a row that is not whole blocks of 32 cannot be Q8_0
            plans.append(TensorPlan(name, hf, tuple(shape), t))
        return sorted(plans, key=lambda p: tensor_map.sort_key(p.name, self.block_map))


@register("Qwen2ForCausalLM")
class Qwen2Converter(ModelConverter):
    """Qwen2 / Qwen2.5: q/k/v biases; llama.cpp's qwen2 graph uses NeoX rope, HF's layout."""

    arch = "qwen2"
    qkv_bias = True

    def read_hparams(self, c: dict) -> HParams:
        if c.get("use_sliding_window"):
            raise ExportError(f"{self.where}: use_sliding_window is set; llama.cpp's qwen2 attends over the full context")
        return super().read_hparams(c)


@register("LlamaForCausalLM")
class LlamaConverter(ModelConverter):
    """Llama / SmolLM2. llama.cpp's llama graph rotates adjacent pairs of each head (GPT-J rope),
    HF rotates its two halves (rotate_half); the q and k rows are reordered to match."""

    arch = "llama"

    def read_hparams(self, c: dict) -> HParams:
        if c.get("mlp_bias"):
            raise ExportError(f"{self.where}: mlp_bias is set; llama.cpp's llama has no FFN biases")
        return super().read_hparams(c)

    def write_hparams(self, w: GGUFWriter) -> None:
        super().write_hparams(w)
        w.add_vocab_size(self.hp.n_vocab)  # as llama.cpp's converter: llama only (qwen2 reads the token count)
        w.add_rope_dimension_count(self.hp.head_dim)

    def transform(self, name: str, data: np.ndarray) -> np.ndarray:
        kind = name.split(".")[-2] if name.startswith("blk.") else ""
        if kind == "attn_q":
            return interleave_rope_halves(data, self.hp.n_head)
        if kind == "attn_k":
            return interleave_rope_halves(data, self.hp.n_head_kv)
        return data


@register("Gemma3ForCausalLM")
class Gemma3Converter(ModelConverter):
    """Gemma 3 (text): a GELU-gated FFN, four norms a block and a norm on each q and k head,
    local (sliding-window) layers between global ones. llama.cpp's gemma3 graph fixes what the
    config could vary: the local layers' rope base (10000), one global layer in six, the query
    scale 1/sqrt(head_dim), and the embedding's sqrt(n_embd) scale; a config that says otherwise
    is refused. HF's RMSNorm multiplies by (1 + weight), llama.cpp's by weight: every norm is
    written plus one. Rope is NeoX (rotate_half) in both, so q and k go as they are."""

    arch = "gemma3"
    block_map = tensor_map.GEMMA3_BLOCK
    SWA_PATTERN = 6
    SWA_ROPE_THETA = 10000.0

    def read_hparams(self, c: dict) -> HParams:
        act = c.get("hidden_activation") or c.get("hidden_act")
        refuse = []
        if act != "gelu_pytorch_tanh":
            refuse.append(f"hidden_activation {act!r} (llama.cpp's gemma3 is GELU-tanh)")
        if c.get("attn_logit_softcapping") or c.get("final_logit_softcapping"):
            refuse.append("logit soft-capping (Gemma 3 has none)")
        head_dim = c.get("head_dim") or c.get("hidden_size", 0) // max(c.get("num_attention_heads", 1), 1)
        if c.get("query_pre_attn_scalar", head_dim) != head_dim:
            refuse.append(f"query_pre_attn_scalar {c['query_pre_attn_scalar']} != head_dim {head_dim}")
        layers = c.get("layer_types") or []
        want = ["full_attention" if (i + 1) % self.SWA_PATTERN == 0 else "sliding_attention"
                for i in range(c.get("num_hidden_layers", 0))]
        if layers != want:
            refuse.append(f"layer_types other than one global layer in {self.SWA_PATTERN}")
        rope = c.get("rope_parameters") or {}
        local, full = rope.get("sliding_attention") or {}, rope.get("full_attention") or {}
        if float(local.get("rope_theta", self.SWA_ROPE_THETA)) != self.SWA_ROPE_THETA:
            refuse.append(f"a local rope base of {local['rope_theta']}")
        if any(r.get("rope_type", "default") != "default" for r in (local, full)):
            refuse.append("rope scaling (the 4B and larger models' linear factor is not handled here)")
        if refuse:
            raise ExportError(f"{self.where}: {'; '.join(refuse)}: not what llama.cpp's gemma3 graph computes")
        # the rest as the base reads it: the global layers' rope base, and no SwiGLU check (the
        # base's, for Llama and Qwen2; Gemma's GELU was checked above)
        flat = {k: v for k, v in c.items() if k != "rope_parameters"}
        return super().read_hparams({**flat, "hidden_act": "silu", "rope_theta": full.get("rope_theta", 1e6)})

    def write_hparams(self, w: GGUFWriter) -> None:
        super().write_hparams(w)
        w.add_rope_freq_base_swa(self.SWA_ROPE_THETA)
        w.add_sliding_window(int(self.config["sliding_window"]))

    def expected_shapes(self) -> dict[str, tuple[int, ...]]:
        hp = self.hp
        out = super().expected_shapes()
        for i in range(hp.n_layer):
            out.update({f"blk.{i}.attn_q_norm.weight": (hp.head_dim,), f"blk.{i}.attn_k_norm.weight": (hp.head_dim,),
                        f"blk.{i}.post_attention_norm.weight": (hp.n_embd,),
                        f"blk.{i}.post_ffw_norm.weight": (hp.n_embd,)})
        return out

    def transform(self, name: str, data: np.ndarray) -> np.ndarray:
        return data + 1.0 if name.endswith("norm.weight") else data


def interleave_rope_halves(w: np.ndarray, n_head: int) -> np.ndarray:
    """Rows of each head from [x_0..x_{d/2-1}, y_0..y_{d/2-1}] to [x_0, y_0, x_1, y_1, ...]:
    the pair HF's rotate_half rotates together becomes the adjacent pair llama.cpp rotates.
    Works on weights (rows x cols), biases (rows) and LoRA B matrices (rows x rank)."""
    rows = w.shape[0]
    if rows % n_head or (rows // n_head) % 2:
        raise ExportError(f"cannot split {rows} rows into {n_head} heads of even size")
    half = rows // n_head // 2
    return np.ascontiguousarray(w.reshape(n_head, 2, half, *w.shape[1:]).swapaxes(1, 2).reshape(w.shape))


# ---------------------------------------------------------------------------------------------
# Writing and reading back.


def encode(data: np.ndarray, qtype: GGMLQuantizationType, name: str) -> np.ndarray:
    """float32 data -> the bytes of ``qtype`` (as the numpy array GGUFWriter writes)."""
    from gguf import quants

    if not np.isfinite(data).all():
        raise ExportError(f"{name}: the source has NaN or infinite values")
    if qtype == Q.F32:
        return np.ascontiguousarray(data, dtype=np.float32)
    if qtype == Q.F16:
        out = data.astype(np.float16)
        if not np.isfinite(out).all():
            raise ExportError(f"{name}: values beyond f16's range (65504); export as bf16 or f32")
        return out
    return quants.quantize(np.ascontiguousarray(data, dtype=np.float32), qtype)


def _crc(data: np.ndarray) -> int:
    return zlib.crc32(np.ascontiguousarray(data).view(np.uint8).reshape(-1))


def write_gguf(path: Path, arch: str, plans: list[TensorPlan], metadata, tensor_data, progress: bool = False,
               sparse: bool = False, desc: str = "") -> dict[str, int]:
    """Write ``plans`` to ``path``: ``metadata(writer)`` adds the key/values, ``tensor_data(plan)``
    gives each tensor as float32 (already in llama.cpp's layout). Returns name -> crc32 of the
    bytes written. ``sparse`` writes shapes and no data (a hole of the right size): enough for
    llama.cpp's quantizer to plan a dry run over a 14B model without 28 GB of disk."""
    from tqdm import tqdm

    w = GGUFWriter(str(path), arch)
    metadata(w)
    for p in plans:
        # the dtype argument only matters without raw_dtype; shapes stay in numpy order
        w.add_tensor_info(p.name, p.shape, np.dtype(np.float32), p.nbytes, raw_dtype=p.type)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_ti_data_to_file()
    crcs = {}
    try:
        if sparse:
            fout = w.fout[0]
            w.write_padding(fout, fout.tell())
            fout.truncate(fout.tell() + sum(GGUFWriter.ggml_pad(p.nbytes, w.data_alignment) for p in plans))
            return crcs
        for p in tqdm(plans, desc=desc or path.name, unit="tensor", disable=not progress, leave=False):
            data = encode(tensor_data(p), p.type, p.hf_name)
            if data.nbytes != p.nbytes:
                raise ExportError(f"{p.name}: {data.nbytes} bytes encoded, {p.nbytes} planned")
            crcs[p.name] = _crc(data)
            w.write_tensor_data(data)
    finally:
        w.close()
    return crcs


class Reader(GGUFReader):
    """GGUFReader over a plain ndarray view of its memory map: the same parse, about 3.5x faster
    on a 152k-token vocabulary (numpy's memmap subclass pays for each of a million slices)."""

    @property
    def data(self) -> np.ndarray:
        return self._plain

    @data.setter
    def data(self, value: np.ndarray) -> None:
        self._plain = np.asarray(value).view(np.ndarray)


def field(reader, key: str, default: Any = None) -> Any:
    f = reader.fields.get(key)
    return default if f is None else f.contents()


def read_back(path: Path, arch: str, expect: dict[str, tuple[tuple[int, ...], GGMLQuantizationType | None]],
              crcs: dict[str, int] | None = None, kv: dict[str, Any] | None = None) -> dict:
    """Open ``path`` with GGUFReader and check every tensor (name, shape, type, and the crc32 of
    its bytes where known) and the key/values in ``kv``. Returns what the manifest records."""
    try:
        reader = Reader(path)
    except (ValueError, OSError) as e:
        raise ExportError(f"{path.name}: does not read back as GGUF: {e}") from None
    problems = []
    if field(reader, "general.architecture") != arch:
        problems.append(f"general.architecture {field(reader, 'general.architecture')!r} != {arch!r}")
    for key, want in (kv or {}).items():
        got = field(reader, key)
        if isinstance(want, float) and isinstance(got, float):
            ok = abs(got - want) <= 1e-6 * max(1.0, abs(want))
        else:
            ok = got == want
        if not ok:
            problems.append(f"{key}: {str(got)[:60]!r} != {str(want)[:60]!r}")
    names = [t.name for t in reader.tensors]
    if sorted(names) != sorted(expect):
        problems.append(f"tensors {sorted(set(names) ^ set(expect))[:4]} differ")
    types: Counter[str] = Counter()
    n_elements = n_bytes = 0
    for t in reader.tensors:
        shape = tuple(int(x) for x in reversed(t.shape.tolist()))  # GGUF stores ne order
        want_shape, want_type = expect.get(t.name, (None, None))
        if want_shape is not None and shape != tuple(want_shape):
            problems.append(f"{t.name}: shape {shape} != {tuple(want_shape)}")
        if want_type is not None and t.tensor_type != want_type:
            problems.append(f"{t.name}: type {t.tensor_type.name} != {want_type.name}")
        if crcs and t.name in crcs and _crc(t.data) != crcs[t.name]:
            problems.append(f"{t.name}: bytes differ from what was written")
        types[t.tensor_type.name] += 1
        n_elements += int(t.n_elements)
        n_bytes += int(t.n_bytes)
    if problems:
        raise ExportError(f"{path.name} failed its read-back check: " + "; ".join(problems[:6]))
    return {"tensors": len(names), "parameters": n_elements, "tensor_bytes": n_bytes,
            "bits_per_weight": round(8 * n_bytes / n_elements, 3), "tensor_types": dict(sorted(types.items())),
            "file_type": field(reader, "general.file_type")}


def file_record(path: Path, info: dict, **extra) -> dict:
    return {"sha256": sha256_file(path), "bytes": path.stat().st_size, **info, **extra,
            "converter": converter_info()}


def converter_info() -> dict:
    import gguf

    info = {"name": "ecqa.export", "version": CONVERTER_VERSION, "gguf": getattr(gguf, "__version__", None)}
    with contextlib.suppress(ImportError):
        import llama_cpp

        info["llama_cpp_python"] = llama_cpp.__version__
    if info["gguf"] is None:
        from importlib.metadata import version

        info["gguf"] = version("gguf")
    return info


def source_fingerprint(model_dir: Path, weight_files: list[Path]) -> dict:
    """sha256 of every file that defines the model, and one sha256 over them all."""
    files = {p.name: sha256_file(p) for p in sorted({*weight_files, *(model_dir / f for f in SOURCE_FILES)})
             if p.is_file()}
    combined = "".join(f"{name} {digest}\n" for name, digest in sorted(files.items()))
    import hashlib

    return {"sha256": hashlib.sha256(combined.encode()).hexdigest(), "files": files}


def default_name(model_dir: Path) -> str:
    # RUN/merged and RUN/adapter are named after their run
    path = model_dir.resolve()
    return path.parent.name if path.name in ("merged", "adapter") else path.name


# ---------------------------------------------------------------------------------------------
# Output: a staging directory beside the results, renamed into place at the end.


@contextlib.contextmanager
def staged_outputs(out_dir: Path, names: list[str], force: bool) -> Iterator[Path]:
    """Yield a staging directory inside ``out_dir``; on success move every file in it to
    ``out_dir`` (the manifest last, so a manifest never lists a file that is not there yet).
    ``names`` are the GGUFs to write; an existing manifest.json is not a clash: it is merged."""
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise OutputExistsError(f"{out_dir} exists and is not a directory")
    clash = [n for n in names if (out_dir / n).exists()]
    if clash and not force:
        raise OutputExistsError(f"{out_dir}: {', '.join(clash)} already exist(s); pass --force to replace")
    created = not out_dir.exists()
    out_dir.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=".export-", suffix=".tmp", dir=out_dir))
    try:
        yield stage
        staged = sorted(stage.iterdir(), key=lambda p: p.name == "manifest.json")
        for p in staged:
            os.replace(p, out_dir / p.name)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        if created:
            with contextlib.suppress(OSError):
                out_dir.rmdir()  # only when empty: we made it and nothing else is there
        raise
    shutil.rmtree(stage, ignore_errors=True)


def write_manifest(stage: Path, out_dir: Path, files: dict[str, dict]) -> dict:
    """manifest.json describes every GGUF in ``out_dir``: this export's files, plus the entries
    of an earlier manifest for files that are still there (a base model and its adapters)."""
    old = {}
    with contextlib.suppress(FileNotFoundError, ValueError, KeyError):
        old = json.loads((out_dir / "manifest.json").read_text())["files"]
    merged = {n: r for n, r in old.items() if n not in files and (out_dir / n).exists()}
    merged.update(files)
    manifest = {"format": "ecqa-gguf-export/1", "updated": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                "files": dict(sorted(merged.items()))}
    atomic_write_text(stage / "manifest.json", json.dumps(manifest, indent=2) + "\n")
    return manifest


def check_tokenizer_in_llama(path: Path, tokenizer, texts: list[str]) -> None:
    """Load the written vocabulary in llama.cpp and compare its ids with HF's: a wrong merge
    list, token type or pre-tokenizer shows here, before the file is trusted."""
    try:
        from llama_cpp import Llama
    except ImportError:
        return
    from ecqa.export.quantize import llama_log

    log: list[str] = []
    with llama_log(log.append):  # a vocab-only load warns about its context; nothing to show a user
        llm = Llama(model_path=str(path), vocab_only=True, verbose=False)
    try:
        for text in texts:
            want = tokenizer.encode(text, add_special_tokens=False)
            got = llm.tokenize(text.encode("utf-8"), add_bos=False, special=True)
            if got != want:
                raise ExportError(f"{path.name}: llama.cpp tokenizes {text[:40]!r} as {got[:10]}, HF as {want[:10]}")
    finally:
        llm.close()


# ---------------------------------------------------------------------------------------------
# The two entry points.


@dataclass
class Prepared:
    """A model read and checked, ready to write in any type."""

    model_dir: Path
    conv: ModelConverter
    source: SafetensorsSource | MetaSource
    vocab: Vocab | None
    tokenizer: Any
    name: str

    def metadata(self, outtype_ftype: int):
        def add(w: GGUFWriter) -> None:
            w.add_type("model")
            w.add_name(self.name)
            w.add_basename(self.name)
            n = sum(int(np.prod(s)) for hf, s in self.source.shapes.items()
                    if tensor_map.gguf_name(hf, self.conv.block_map) and not (self.conv.hp.tied and hf == "lm_head.weight"))
            from gguf.utility import size_label

            w.add_size_label(size_label(n, n, 0, 0))
            w.add_file_type(outtype_ftype)
            w.add_quantization_version(GGML_QUANT_VERSION)  # in every file, as llama.cpp's converter writes it
            self.conv.write_hparams(w)
            if self.vocab is not None:
                self.vocab.write(w)
        return add

    def tensor_data(self, p: TensorPlan) -> np.ndarray:
        return self.conv.transform(p.name, self.source.get(p.hf_name))


def prepare(model_dir: str | Path, name: str | None = None) -> Prepared:
    """Read and check everything a real export needs, before any output exists."""
    model_dir = Path(model_dir)
    config = read_config(model_dir)
    if (model_dir / "adapter_config.json").exists():
        raise ExportError(f"{model_dir}: a LoRA adapter; export it with ecqa.export.lora (or `ecqa merge` it first)")
    conv = converter_for(config, model_dir)
    source = SafetensorsSource(model_dir)
    conv.map_tensors(source.shapes)  # shape errors before the tokenizer's cost
    tok = load_tokenizer(model_dir)
    try:
        vocab = build_vocab(tok, conv.hp.n_vocab, str(model_dir))
    except TokenizerError as e:
        raise ExportError(str(e)) from None
    return Prepared(model_dir, conv, source, vocab, tok, name or default_name(model_dir))


def export(model_dir: str | Path, out_dir: str | Path, outtype: str = "f16", quants: list[str] | tuple = (),
           force: bool = False, progress: bool = True, name: str | None = None, threads: int = 0,
           imatrix: str | Path | None = None) -> dict:
    """Convert HF model ``model_dir`` to ``out_dir/NAME-OUTTYPE.gguf`` and quantize it to
    ``NAME-QUANT.gguf`` for each of ``quants``; write ``manifest.json``. Returns the manifest.
    ``imatrix``: an importance matrix (.npz, ``python -m ecqa.export.imatrix``) for the quantizer."""
    from ecqa.export.imatrix import load_imatrix
    from ecqa.export.quantize import QuantizeError, ftype, parse_quants, quantize

    if outtype not in OUTTYPES:
        raise ExportError(f"unknown outtype {outtype!r}; known: {', '.join(OUTTYPES)}")
    try:
        quants = parse_quants(list(quants))
    except ValueError as e:
        raise ExportError(str(e)) from None
    t0 = time.perf_counter()
    importance, imatrix_rec = None, None
    if imatrix is not None:
        importance = load_imatrix(imatrix)  # fails before any output is staged
        imatrix_rec = {"path": str(imatrix), "sha256": sha256_file(Path(imatrix)), "tensors": len(importance)}
    m = prepare(model_dir, name)
    base_name = f"{m.name}-{outtype}.gguf"
    quant_names = {q: f"{m.name}-{q}.gguf" for q in quants if not (q == "Q8_0" and outtype == "q8_0")}
    out_dir = Path(out_dir)
    source = {"path": str(m.model_dir), "architecture": m.conv.config["architectures"][0],
              **source_fingerprint(m.model_dir, m.source.files)}
    tokenizer = {"pre": m.vocab.pre, "reference_hash": m.vocab.pre_hash, "tokens": m.vocab.n_tokenizer,
                 "vocab_rows": m.conv.hp.n_vocab, "special_ids": m.vocab.special_ids}
    with staged_outputs(out_dir, [base_name, *quant_names.values()], force) as stage:
        plans = m.conv.plan(m.source.shapes, outtype)
        base = stage / base_name
        crcs = write_gguf(base, m.conv.arch, plans, m.metadata(OUTTYPES[outtype][1]),
                          m.tensor_data, progress, desc=base_name)
        expect = {p.name: (p.shape, p.type) for p in plans}
        kv = {"tokenizer.ggml.pre": m.vocab.pre, "general.file_type": int(OUTTYPES[outtype][1]),
              f"{m.conv.arch}.block_count": m.conv.hp.n_layer, "general.name": m.name}
        info = read_back(base, m.conv.arch, expect, crcs, kv)
        check_tokenizer_in_llama(base, m.tokenizer, _tokenizer_probe_texts(m.tokenizer))
        files = {base_name: file_record(base, info, kind="model", type=outtype, source=source, tokenizer=tokenizer)}

        if quant_names:
            # Quantize from a float file, never from an already quantized one: q8_0 output gets a
            # temporary intermediate in the source's own precision (lossless for it).
            qsrc, qsrc_name = base, base_name
            if outtype == "q8_0":
                inter = "f32" if m.source.dtype == "F32" else ("bf16" if m.source.dtype == "BF16" else "f16")
                qsrc = stage / f".{m.name}-{inter}.intermediate"
                qsrc_name = f"{m.name}-{inter} (an intermediate, not kept)"
                iplans = m.conv.plan(m.source.shapes, inter)
                write_gguf(qsrc, m.conv.arch, iplans, m.metadata(OUTTYPES[inter][1]), m.tensor_data, progress,
                           desc=f"{m.name}-{inter} (intermediate)")
            for q, fname in quant_names.items():
                try:
                    types = quantize(qsrc, stage / fname, q, threads=threads, progress=progress, imatrix=importance)
                except QuantizeError as e:
                    raise ExportError(str(e)) from None
                qexpect = {p.name: (p.shape, types.get(p.name)) for p in plans}
                qinfo = read_back(stage / fname, m.conv.arch, qexpect, None,
                                  {"general.file_type": ftype(q), "tokenizer.ggml.pre": m.vocab.pre})
                files[fname] = file_record(stage / fname, qinfo, kind="model", type=q, quantized_from=qsrc_name,
                                           source=source, tokenizer=tokenizer,
                                           **({"imatrix": imatrix_rec} if imatrix_rec else {}))
            if qsrc != base:
                qsrc.unlink()
        for rec in files.values():
            rec["seconds"] = round(time.perf_counter() - t0, 1)
        manifest = write_manifest(stage, out_dir, files)
    return manifest


def _tokenizer_probe_texts(tokenizer) -> list[str]:
    from ecqa.export.tokenizer import REFERENCE_TEXT

    # the reference text, and a prompt in the model's own chat template (its special tokens parsed as specials)
    messages = parse_messages("Where is the red mug?")
    if tokenizer.chat_template:
        return [REFERENCE_TEXT, tokenizer.apply_chat_template(messages, add_generation_prompt=True, tokenize=False)]
    return [REFERENCE_TEXT, "<|im_start|>system\n" + messages[0]["content"] + "<|im_end|>\n"]


# ---------------------------------------------------------------------------------------------
# Dry run: sizes for a config alone.

DRY_RUN_QUANTS = ("Q8_0", "Q6_K", "Q5_K_M", "Q4_K_M", "Q4_0")
GIB = 1024 ** 3


def dry_run(config_path: str | Path, quants: list[str] | tuple = DRY_RUN_QUANTS, outtype: str = "f16",
            n_ctx: tuple[int, ...] | list[int] = (4096,), tokenizer_dir: str | Path | None = None) -> dict:
    """File size and memory of each type for the model ``config_path`` (a config.json or a model
    directory), with no weights: the real converter plans the tensors of the HF model built on
    the meta device and writes a sparse GGUF, and llama.cpp's quantizer runs in dry-run mode over
    it, choosing every tensor's type exactly as a real quantization would."""
    from ecqa.export.quantize import parse_quants, quantize

    config_path = Path(config_path)
    config = read_config(config_path)
    conv = converter_for(config, config_path)
    source = MetaSource(config)
    vocab = None
    if tokenizer_dir is not None:
        vocab = build_vocab(load_tokenizer(tokenizer_dir), conv.hp.n_vocab, str(tokenizer_dir))
    m = Prepared(config_path, conv, source, vocab, None, config.get("_name_or_path") or config_path.stem)
    plans = conv.plan(source.shapes, outtype)
    hp = conv.hp
    kv_per_token = 2 * hp.n_layer * hp.n_head_kv * hp.head_dim * 2  # K and V, f16, every layer
    rows = []
    with tempfile.TemporaryDirectory(prefix="ecqa-dry-run-") as tmp:
        base = Path(tmp) / "sparse.gguf"
        write_gguf(base, conv.arch, plans, m.metadata(OUTTYPES[outtype][1]), None, sparse=True)
        header = base.stat().st_size - sum(GGUFWriter.ggml_pad(p.nbytes, 32) for p in plans)
        candidates = [(outtype, {p.name: p.type for p in plans})]
        for q in parse_quants(list(quants)):
            candidates.append((q, quantize(base, Path(tmp) / "never-written.gguf", q, dry_run=True)))
        shapes = {p.name: p.shape for p in plans}
        n_params = sum(int(np.prod(s)) for s in shapes.values())
        for label, types in candidates:
            tensor_bytes = sum(tensor_nbytes(shapes[n], types[n]) for n in shapes)
            file_bytes = header + sum(GGUFWriter.ggml_pad(tensor_nbytes(shapes[n], types[n]), 32) for n in shapes)
            rows.append({"type": label, "bits_per_weight": round(8 * tensor_bytes / n_params, 2),
                         "file_bytes": file_bytes, "file_gib": round(file_bytes / GIB, 2),
                         "tensor_types": dict(sorted(Counter(t.name for t in types.values()).items())),
                         "tensors": {n: types[n].name for n in shapes},
                         "memory_gib": {str(c): round((tensor_bytes + c * kv_per_token) / GIB, 2) for c in n_ctx}})
    return {"model": str(config_path), "architecture": config["architectures"][0], "parameters": n_params,
            "hparams": dataclasses.asdict(hp), "kv_cache_bytes_per_token": kv_per_token, "n_ctx": list(n_ctx),
            "metadata_bytes": header, "rows": rows}


def format_dry_run(result: dict) -> str:
    ctxs = result["n_ctx"]
    head = "| type | bits/weight | file (GiB) | " + " | ".join(f"weights + KV @ {c} (GiB)" for c in ctxs) + " |"
    lines = [f"{result['model']}: {result['architecture']}, {result['parameters'] / 1e9:.2f} B parameters, "
             f"KV cache {result['kv_cache_bytes_per_token'] / 1024:.0f} KiB/token (f16)", "", head,
             "|" + "---|" * (3 + len(ctxs))]
    for r in result["rows"]:
        mem = " | ".join(f"{r['memory_gib'][str(c)]:.2f}" for c in ctxs)
        lines.append(f"| {r['type']} | {r['bits_per_weight']:.2f} | {r['file_gib']:.2f} | {mem} |")
    return "\n".join(lines)
