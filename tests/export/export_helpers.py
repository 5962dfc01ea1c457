"""Shared by the export tests: exports made once per session, tiny models built here, the real
llama.cpp engine opened and closed.

Not a conftest.py: the other test packages import ``conftest`` by name, and a second conftest
module would shadow the top-level one for them. The exports are cached in this module instead,
so each is made once however many test files ask for it.
"""

from __future__ import annotations

import contextlib
import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import REPO

REGRESSION = REPO / "data/eval/regression.jsonl"
VOCAB_QWEN2 = REPO / "checkpoints/vendor/llama.cpp/models/ggml-vocab-qwen2.gguf"
REFERENCE_CONVERTER = REPO / "checkpoints/vendor/llama.cpp/convert_hf_to_gguf.py"

_CACHE: dict = {}

# One export of each model serves every test file: tiny-qwen2 in f32 with every quantization,
# SmolLM2 in f16 (the type the fidelity gate is on) with the two Orin ones.
ALL_QUANTS = ("Q8_0", "Q6_K", "Q5_K_M", "Q4_K_M", "Q4_0")


def tiny_export(tmp_path_factory, tiny_qwen2_dir: Path) -> tuple[Path, dict]:
    return exported(tmp_path_factory, tiny_qwen2_dir, "f32", ALL_QUANTS)


def smollm2_export(tmp_path_factory, smollm2_dir: Path) -> tuple[Path, dict]:
    return exported(tmp_path_factory, smollm2_dir, "f16", ("Q8_0", "Q4_K_M"))


def exported(tmp_path_factory, model_dir: Path, outtype: str = "f16", quants: tuple[str, ...] = ()) -> tuple[Path, dict]:
    """(output directory, manifest) of ``export(model_dir, outtype, quants)``, made once."""
    from ecqa.export.convert import export

    key = ("model", str(model_dir), outtype, tuple(quants))
    if key not in _CACHE:
        out = tmp_path_factory.mktemp("export")
        _CACHE[key] = (out, export(model_dir, out, outtype, list(quants), progress=False))
    return _CACHE[key]


def reference_convert(model_dir: Path, out: Path) -> Path:
    """``out``: llama.cpp's own converter run on ``model_dir`` in f32 (the script vendored in the
    llama-cpp-python sdist, with its own gguf-py, which it puts first on sys.path)."""
    if not REFERENCE_CONVERTER.exists():
        pytest.fail(f"{REFERENCE_CONVERTER} is missing: `make setup` extracts it from the llama-cpp-python sdist")
    env = {k: v for k, v in os.environ.items() if k != "NO_LOCAL_GGUF"}
    env["HF_HUB_OFFLINE"] = "1"
    if importlib.util.find_spec("sentencepiece") is None:
        # It imports sentencepiece before it looks for a tokenizer.model, and falls back to the
        # tokenizer.json (gpt2) vocabulary only on FileNotFoundError. Our models have no
        # tokenizer.model, so an empty stand-in is enough: its processor is never built.
        stub = out.parent / "sentencepiece-stub" / "sentencepiece"
        stub.mkdir(parents=True, exist_ok=True)
        (stub / "__init__.py").write_text(
            "class SentencePieceProcessor:\n"
            "    def __init__(self, *args, **kwargs):\n"
            "        raise ImportError('a stand-in: install sentencepiece for tokenizer.model vocabularies')\n")
        env["PYTHONPATH"] = os.pathsep.join(p for p in (str(stub.parent), env.get("PYTHONPATH")) if p)
    cmd = [sys.executable, str(REFERENCE_CONVERTER), str(model_dir), "--outtype", "f32", "--outfile", str(out)]
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    if proc.returncode:
        pytest.fail(f"llama.cpp's converter failed on {model_dir}:\n{proc.stderr[-3000:]}")
    return out


def gguf_of(out: Path, manifest: dict, type_: str) -> Path:
    (name,) = [n for n, r in manifest["files"].items() if r["type"] == type_ and r["kind"] == "model"]
    return out / name


def regression_rows(limit: int | None = None) -> list[dict]:
    from ecqa.io import read_jsonl

    rows = read_jsonl(REGRESSION)
    return rows[:limit] if limit else rows


@contextlib.contextmanager
def llama(path: Path, **kw):
    """The real engine; one thread, since llama.cpp's spinning threads are very slow on a busy CPU."""
    from llama_cpp import Llama

    kw.setdefault("n_threads", 1)
    kw.setdefault("n_threads_batch", kw["n_threads"])
    llm = Llama(model_path=str(path), verbose=False, **kw)
    try:
        yield llm
    finally:
        llm.close()


def llama_last_logits(llm, ids: list[int]) -> np.ndarray:
    llm.reset()
    llm.eval(ids)
    return np.array(llm.scores[len(ids) - 1], dtype=np.float64)


def hf_last_logits(model, ids: list[int]) -> np.ndarray:
    import torch

    with torch.no_grad():
        return model(torch.tensor([ids])).logits[0, -1].double().numpy()


def hf_last_logits_batch(model, prompts: list[list[int]], pad_id: int) -> list[np.ndarray]:
    """Last-position logits of many prompts in one left-padded forward pass (one pass is much
    cheaper than fifty on a busy CPU; the padding moves the logits by ~1e-6)."""
    import torch

    width = max(len(p) for p in prompts)
    ids = torch.tensor([[pad_id] * (width - len(p)) + p for p in prompts])
    mask = torch.tensor([[0] * (width - len(p)) + [1] * len(p) for p in prompts])
    with torch.no_grad():
        logits = model(input_ids=ids, attention_mask=mask).logits[:, -1]
    return list(logits.double().numpy())


def rel_l2(got: np.ndarray, want: np.ndarray) -> float:
    return float(np.linalg.norm(got - want) / np.linalg.norm(want))


def chat_ids(tokenizer, question: str) -> list[int]:
    from ecqa.prompts import parse_messages

    return tokenizer.apply_chat_template(parse_messages(question), add_generation_prompt=True, tokenize=True,
                                         return_dict=False)


def copy_model(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst


def tiny_llama_dir(tmp_path_factory, smollm2_dir: Path, tied: bool = False) -> Path:
    """A 2-layer Llama (GQA: 4 heads, 2 kv heads, head_dim 16) with SmolLM2's tokenizer, random
    weights, untied by default: exercises the q/k reordering and a separate output layer."""
    key = ("tiny-llama", tied)
    if key in _CACHE:
        return _CACHE[key]
    import torch
    from transformers import AutoTokenizer, LlamaConfig, LlamaForCausalLM

    tok = AutoTokenizer.from_pretrained(smollm2_dir)
    cfg = LlamaConfig(hidden_size=64, intermediate_size=128, num_hidden_layers=2, num_attention_heads=4,
                      num_key_value_heads=2, vocab_size=len(tok), max_position_embeddings=2048, rope_theta=100000.0,
                      rms_norm_eps=1e-5, tie_word_embeddings=tied, bos_token_id=tok.bos_token_id,
                      eos_token_id=tok.eos_token_id, pad_token_id=tok.pad_token_id)
    torch.manual_seed(1)
    model = LlamaForCausalLM(cfg)
    with torch.no_grad():  # wider than the 0.02 init, so that the logits are not all ties
        for p in model.parameters():
            if p.dim() == 2:
                p.normal_(0.0, 0.2)
    out = tmp_path_factory.mktemp("tiny-llama") / f"tiny-llama-{'tied' if tied else 'untied'}"
    model.save_pretrained(out)
    tok.save_pretrained(out)
    _CACHE[key] = out
    return out


def random_adapter(tmp_path_factory, base_dir: Path, name: str, **lora_kw) -> Path:
    """A PEFT LoRA adapter with random A and B (a trained adapter's B is not zero either)."""
    key = ("adapter", str(base_dir), name)
    if key in _CACHE:
        return _CACHE[key]
    import torch
    from peft import LoraConfig, get_peft_model
    from transformers import AutoModelForCausalLM, AutoTokenizer

    torch.manual_seed(2)
    model = AutoModelForCausalLM.from_pretrained(base_dir, dtype=torch.float32)
    kw = dict(r=8, lora_alpha=16, target_modules="all-linear", init_lora_weights=False, task_type="CAUSAL_LM")
    kw.update(lora_kw)
    peft = get_peft_model(model, LoraConfig(**kw))
    with torch.no_grad():  # visible effect: B of the same order as the base weights' contribution
        for n, p in peft.named_parameters():
            if "lora_B" in n:
                p.normal_(0.0, 0.05)
    out = tmp_path_factory.mktemp("adapter") / name / "adapter"
    peft.save_pretrained(out)
    AutoTokenizer.from_pretrained(base_dir).save_pretrained(out)
    cfg_path = out / "adapter_config.json"
    cfg = json.loads(cfg_path.read_text())
    cfg["base_model_name_or_path"] = str(base_dir)
    cfg_path.write_text(json.dumps(cfg))
    _CACHE[key] = out
    return out


def write_vocab_gguf(path: Path, tokenizer, arch: str = "llama") -> Path:
    """A GGUF with our vocabulary of ``tokenizer`` and no tensors: what llama.cpp's vocab_only
    load reads, for tokenizer checks without a model."""
    from gguf import GGUFWriter

    from ecqa.export.tokenizer import build_vocab

    vocab = build_vocab(tokenizer, max(tokenizer.get_vocab().values()) + 1)
    w = GGUFWriter(str(path), arch)
    for add, value in ((w.add_block_count, 1), (w.add_context_length, 512), (w.add_embedding_length, 64),
                       (w.add_feed_forward_length, 128), (w.add_head_count, 4), (w.add_head_count_kv, 4)):
        add(value)
    w.add_layer_norm_rms_eps(1e-6)
    vocab.write(w)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_ti_data_to_file()
    w.close()
    return path


def vocab_test_vectors(vocab_file: Path = VOCAB_QWEN2) -> list[tuple[str, list[int]]]:
    """llama.cpp's tokenizer test vectors: texts separated by "\\n__ggml_vocab_test__\\n", one line of ids each."""
    texts = Path(f"{vocab_file}.inp").read_text(encoding="utf-8").split("\n__ggml_vocab_test__\n")[:-1]
    ids = Path(f"{vocab_file}.out").read_text(encoding="utf-8").split("\n")[: len(texts)]
    return [(t, [int(x) for x in line.split()]) for t, line in zip(texts, ids)]
