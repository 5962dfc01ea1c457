"""HF tensor names -> GGUF tensor names, as data. One lookup function reads the tables.

A HF name is ``<module path>.<weight|bias>``; the module path maps, the suffix carries over:
``model.layers.3.self_attn.q_proj.bias`` -> ``blk.3.attn_q.bias``. PEFT adapters name the same
modules under ``base_model.model.`` with ``.lora_A``/``.lora_B`` before the suffix, so the
adapter exporter uses the same tables.
"""

from __future__ import annotations

import re

# Modules outside the decoder blocks.
GLOBAL = {
    "model.embed_tokens": "token_embd",
    "model.norm": "output_norm",
    "lm_head": "output",
}

# Modules of decoder block N: "model.layers.N.<key>" -> "blk.N.<value>". The order is the order
# of writing (and llama.cpp's own), which llama_model_quantize's per-layer rules rely on.
BLOCK = {
    "input_layernorm": "attn_norm",
    "self_attn.q_proj": "attn_q",
    "self_attn.k_proj": "attn_k",
    "self_attn.v_proj": "attn_v",
    "self_attn.o_proj": "attn_output",
    "post_attention_layernorm": "ffn_norm",
    "mlp.gate_proj": "ffn_gate",
    "mlp.up_proj": "ffn_up",
    "mlp.down_proj": "ffn_down",
}

# Gemma 3's block: four norms around the attention and the FFN, and a norm on each q and k head.
# Its post_attention_layernorm normalizes the attention's output, where Llama's feeds the FFN.
GEMMA3_BLOCK = {
    "input_layernorm": "attn_norm",
    "self_attn.q_proj": "attn_q",
    "self_attn.q_norm": "attn_q_norm",
    "self_attn.k_proj": "attn_k",
    "self_attn.k_norm": "attn_k_norm",
    "self_attn.v_proj": "attn_v",
    "self_attn.o_proj": "attn_output",
    "post_attention_layernorm": "post_attention_norm",
    "pre_feedforward_layernorm": "ffn_norm",
    "mlp.gate_proj": "ffn_gate",
    "mlp.up_proj": "ffn_up",
    "mlp.down_proj": "ffn_down",
    "post_feedforward_layernorm": "post_ffw_norm",
}

# Saved buffers that hold nothing llama.cpp needs (older checkpoints stored the rope table).
IGNORED = ("rotary_emb.inv_freq",)

# What each GGUF architecture's decoder block holds, beyond the weights every one has. Qwen2
# always has q/k/v biases; Llama has them only when its config says attention_bias.
BLOCK_WEIGHTS = ("attn_norm", "attn_q", "attn_k", "attn_v", "attn_output", "ffn_norm", "ffn_gate", "ffn_up", "ffn_down")
QKV_BIASES = ("attn_q", "attn_k", "attn_v")

_BLOCK_RE = re.compile(r"^model\.layers\.(\d+)\.(.+)$")
_SUFFIXES = ("weight", "bias")


def gguf_name(hf_name: str, block: dict[str, str] = BLOCK) -> str | None:
    """The GGUF name of HF tensor ``hf_name`` (``block``: the architecture's block map); None when
    it is to be skipped; KeyError when unknown."""
    if hf_name.endswith(IGNORED):
        return None
    module, _, suffix = hf_name.rpartition(".")
    if suffix not in _SUFFIXES:
        raise KeyError(hf_name)
    if module in GLOBAL:
        return f"{GLOBAL[module]}.{suffix}"
    m = _BLOCK_RE.match(module)
    if m and m.group(2) in block:
        return f"blk.{m.group(1)}.{block[m.group(2)]}.{suffix}"
    raise KeyError(hf_name)


def block_index(gguf: str) -> int | None:
    return int(gguf.split(".")[1]) if gguf.startswith("blk.") else None


def sort_key(gguf: str, block: dict[str, str] = BLOCK) -> tuple:
    """llama.cpp's order: token_embd, the blocks in order (each in ``block``'s order), then the head."""
    base = gguf.rsplit(".", 1)[0]
    suffix = gguf.rsplit(".", 1)[1]
    if gguf.startswith("blk."):
        name = base.split(".", 2)[2]
        return (1, block_index(gguf), list(block.values()).index(name), suffix)
    head = {"token_embd": 0, "output_norm": 2, "output": 3}[base]
    return (0 if head == 0 else 2, 0, head, suffix)
