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


def _chunk_wheels(tmp_path, payloads: list[bytes]) -> list:
    """Wheels shaped like the four Gemma 3 chunk packages, holding ``payloads``."""
    import zipfile

    from ecqa.training.models import GEMMA3_CHUNKS

    wheels = []
    for i, (member, data) in enumerate(zip(GEMMA3_CHUNKS, payloads)):
        wheel = tmp_path / f"part{i + 1}.whl"
        with zipfile.ZipFile(wheel, "w") as z:
            z.writestr(member, data)
        wheels.append(wheel)
    return wheels


def test_gemma3_chunks_that_do_not_join_to_the_pinned_file_are_refused(tmp_path):
    from ecqa.training.models import GEMMA3_SHA256, assemble_gemma3

    wheels = _chunk_wheels(tmp_path, [b"GGUF", b"\x03\x00", b"not", b"gemma"])
    with pytest.raises(PrepareError, match=f"is not the pinned {GEMMA3_SHA256}"):
        assemble_gemma3(wheels, tmp_path)
    with pytest.raises(PrepareError, match="3 chunk wheels given, 4 needed"):
        assemble_gemma3(wheels[:3], tmp_path)
    (tmp_path / "bad.whl").write_bytes(b"not a zip")
    with pytest.raises(PrepareError, match="not the wheel that holds"):
        assemble_gemma3([*wheels[:3], tmp_path / "bad.whl"], tmp_path)
    with pytest.raises(PrepareError, match="is not the pinned"):  # --source: a file, checked the same way
        prepare("gemma3-270m", source=str(wheels[0]), out=tmp_path / "g3")
    assert not (tmp_path / "g3").exists()


@pytest.mark.slow
def test_gemma3_is_the_pretrained_base_in_gemmas_turn_format(gemma3_dir):
    from transformers import AutoTokenizer

    from ecqa.inference.chat import ChatTemplate
    from ecqa.prompts import parse_messages
    from ecqa.training.models import GEMMA3_SHA256

    cfg = json.loads((gemma3_dir / "config.json").read_text())
    assert cfg["architectures"] == ["Gemma3ForCausalLM"] and "quantization_config" not in cfg
    manifest = json.loads((gemma3_dir / "prepare.json").read_text())
    assert manifest["source_sha256"] == GEMMA3_SHA256
    assert 260_000_000 < manifest["checks"]["forward"]["parameters"] < 270_000_000
    tok = AutoTokenizer.from_pretrained(gemma3_dir)
    assert (tok.bos_token, tok.eos_token, tok.pad_token) == ("<bos>", "<end_of_turn>", "<pad>")
    assert cfg["eos_token_id"] == tok.eos_token_id == 106
    messages = parse_messages("What is on the sofa?")
    text = tok.apply_chat_template(messages, add_generation_prompt=True, tokenize=False)
    system, user = messages[0]["content"], messages[1]["content"]
    assert text == f"<bos><start_of_turn>user\n{system}\n\n{user}<end_of_turn>\n<start_of_turn>model\n"
    # what the served engine renders is what transformers renders
    assert ChatTemplate.of(tok.chat_template, tok.bos_token, tok.eos_token, "gemma3").render(messages) == text
    ids = tok.apply_chat_template(messages, add_generation_prompt=True, tokenize=True, return_dict=False)
    assert ids[:2] == [2, 105] and ids.count(2) == 1  # one <bos>, then <start_of_turn> as one token
