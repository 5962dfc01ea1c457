"""The architectures ``ecqa export`` converts: one class per HF architecture, looked up by the
config's ``architectures`` entry (:data:`REGISTRY`), over what every decoder-only model shares
(:class:`ModelConverter`: check the source, plan every tensor, write the hyperparameters), and the
sources tensors come from (a model directory's safetensors, or a config's shapes alone for the dry
run). The tensor names are data (:mod:`ecqa.export.tensor_map`); writing and reading the file back
is ``ecqa.export.convert``'s.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from gguf import GGML_QUANT_SIZES, GGMLQuantizationType, GGUFWriter, LlamaFileType

from ecqa.export import tensor_map

Q = GGMLQuantizationType


# --outtype -> (the type of 2-D weight matrices, general.file_type). 1-D tensors (norms,
# biases) stay f32 in every type: they are tiny and llama.cpp computes them in f32 anyway.
OUTTYPES: dict[str, tuple[GGMLQuantizationType, LlamaFileType]] = {
    "f32": (Q.F32, LlamaFileType.ALL_F32),
    "f16": (Q.F16, LlamaFileType.MOSTLY_F16),
    "bf16": (Q.BF16, LlamaFileType.MOSTLY_BF16),
    "q8_0": (Q.Q8_0, LlamaFileType.MOSTLY_Q8_0),
}


class ExportError(ValueError):
    """The input cannot be exported faithfully; the message says why and what to do."""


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
