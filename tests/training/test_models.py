"""Base model registry: prepared from the offline sources, checked, idempotent."""

from __future__ import annotations

import json
import shutil

import pytest
from conftest import QWEN2_VOCAB

from ecqa.training.models import (
    REGISTRY,
    PrepareError,
    check_tokenizer_vectors,
    is_prepared,
    prepare,
)


def test_registry_names_the_issue_models():
    assert {"qwen2-tokenizer", "tiny-qwen2", "smollm2-135m", "qwen2.5-7b-instruct", "qwen2.5-14b-instruct"} <= set(REGISTRY)


def test_unknown_model_is_a_clear_error():
    with pytest.raises(PrepareError, match="unknown base model 'qwen9'.*smollm2-135m"):
        prepare("qwen9")


def test_qwen2_tokenizer_matches_llama_cpp_vectors(qwen2_tokenizer_dir):
    from transformers import AutoTokenizer

    tok = AutoTokenizer.from_pretrained(qwen2_tokenizer_dir)
    assert check_tokenizer_vectors(tok, QWEN2_VOCAB) >= 40
    manifest = json.loads((qwen2_tokenizer_dir / "prepare.json").read_text())
    assert manifest["checks"]["tokenizer_test_vectors"] >= 40
    assert tok.eos_token == "<|im_end|>" and tok.pad_token == "<|endoftext|>"
    text = tok.apply_chat_template([{"role": "system", "content": "s"}, {"role": "user", "content": "q"}],
                                   add_generation_prompt=True, tokenize=False)
    assert text == "<|im_start|>system\ns<|im_end|>\n<|im_start|>user\nq<|im_end|>\n<|im_start|>assistant\n"


def test_tokenizer_check_catches_a_wrong_vector(qwen2_tokenizer_dir, tmp_path):
    from transformers import AutoTokenizer

    tok = AutoTokenizer.from_pretrained(qwen2_tokenizer_dir)
    bad = tmp_path / QWEN2_VOCAB.name
    shutil.copy(f"{QWEN2_VOCAB}.inp", f"{bad}.inp")
    lines = open(f"{QWEN2_VOCAB}.out").read().split("\n")
    lines[10] = lines[10] + " 42"
    open(f"{bad}.out", "w").write("\n".join(lines))
    with pytest.raises(PrepareError, match="disagrees with llama.cpp"):
        check_tokenizer_vectors(tok, bad)


def test_missing_source_is_a_clear_error(tmp_path):
    with pytest.raises(PrepareError, match="make setup"):
        prepare("qwen2-tokenizer", source=str(tmp_path / "nope.gguf"), out=tmp_path / "tok")
    assert not (tmp_path / "tok").exists()  # nothing half-written
    with pytest.raises(PrepareError, match="needs --source"):
        prepare("qwen2.5-7b-instruct", out=tmp_path / "q")


def test_tiny_qwen2_is_qwen2_shaped_and_idempotent(tiny_qwen2_dir):
    cfg = json.loads((tiny_qwen2_dir / "config.json").read_text())
    assert cfg["architectures"] == ["Qwen2ForCausalLM"] and cfg["vocab_size"] == 151936
    manifest = json.loads((tiny_qwen2_dir / "prepare.json").read_text())
    assert manifest["checks"]["forward"]["parameters"] < 12_000_000
    assert is_prepared(tiny_qwen2_dir)
    before = (tiny_qwen2_dir / "model.safetensors").stat().st_mtime_ns
    prepare("tiny-qwen2")  # a no-op: nothing is rewritten
    assert (tiny_qwen2_dir / "model.safetensors").stat().st_mtime_ns == before


@pytest.mark.slow
def test_a_damaged_prepared_model_is_prepared_again(tiny_qwen2_dir, tmp_path):
    out = tmp_path / "tiny"
    shutil.copytree(tiny_qwen2_dir, out)
    assert is_prepared(out)
    with open(out / "model.safetensors", "r+b") as f:
        f.truncate(1000)
    assert not is_prepared(out)
    prepare("tiny-qwen2", out=out)
    assert is_prepared(out)
    assert (out / "model.safetensors").stat().st_size == (tiny_qwen2_dir / "model.safetensors").stat().st_size


def test_a_user_model_is_linked_not_copied(tiny_qwen2_dir, tmp_path):
    # a local directory stands in for Qwen2.5-7B-Instruct: same architecture, same tokenizer
    source_manifest = (tiny_qwen2_dir / "prepare.json").read_text()
    out = prepare("qwen2.5-7b-instruct", source=str(tiny_qwen2_dir), out=tmp_path / "q7")
    assert (tiny_qwen2_dir / "prepare.json").read_text() == source_manifest  # the source is untouched
    assert (out / "model.safetensors").is_symlink() and not (out / "prepare.json").is_symlink()
    assert json.loads((out / "prepare.json").read_text())["files"] is None
    assert is_prepared(out)
    with pytest.raises(PrepareError, match="no config.json"):
        prepare("qwen2.5-7b-instruct", source=str(tmp_path), out=tmp_path / "q7b")


@pytest.mark.slow
def test_smollm2_is_the_real_pretrained_model(smollm2_dir):
    from transformers import AutoTokenizer

    cfg = json.loads((smollm2_dir / "config.json").read_text())
    assert cfg["architectures"] == ["LlamaForCausalLM"] and "quantization_config" not in cfg
    manifest = json.loads((smollm2_dir / "prepare.json").read_text())
    assert 134_000_000 < manifest["checks"]["forward"]["parameters"] < 136_000_000
    assert manifest["source_sha256"]
    tok = AutoTokenizer.from_pretrained(smollm2_dir)
    assert tok.eos_token == "<|im_end|>" and tok.pad_token != tok.eos_token
    assert cfg["eos_token_id"] == tok.eos_token_id


@pytest.mark.slow
def test_smollm2_answers_like_a_pretrained_model(smollm2_dir):
    """Real weights, not random ones: greedy decoding of a simple question gives English."""
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    tok = AutoTokenizer.from_pretrained(smollm2_dir)
    model = AutoModelForCausalLM.from_pretrained(smollm2_dir).eval()
    ids = tok.apply_chat_template([{"role": "user", "content": "What is the capital of France?"}],
                                  add_generation_prompt=True, return_tensors="pt", return_dict=True)
    with torch.no_grad():
        out = model.generate(**ids, max_new_tokens=12, do_sample=False)
    assert "Paris" in tok.decode(out[0, ids["input_ids"].shape[1]:])
