"""The vocabulary in GGUF: llama.cpp must produce HF's ids for every text we will ever send it."""

from __future__ import annotations

import json

import pytest
from export_helpers import (
    VOCAB_QWEN2,
    chat_ids,
    gguf_of,
    llama,
    regression_rows,
    smollm2_export,
    tiny_export,
    vocab_test_vectors,
    write_vocab_gguf,
)

from ecqa.export.convert import Reader, field
from ecqa.export.tokenizer import PRE_TOKENIZERS, TokenizerError, build_vocab, load_tokenizer, pre_tokenizer_name
from ecqa.prompts import parse_messages


@pytest.fixture(scope="module")
def tiny_gguf(tmp_path_factory, tiny_qwen2_dir):
    out, manifest = tiny_export(tmp_path_factory, tiny_qwen2_dir)
    return gguf_of(out, manifest, "f32")


@pytest.fixture(scope="module")
def smollm2_gguf(tmp_path_factory, smollm2_dir):
    out, manifest = smollm2_export(tmp_path_factory, smollm2_dir)
    return gguf_of(out, manifest, "f16")


def test_the_reference_hash_names_each_known_tokenizer(qwen2_tokenizer_dir, tiny_qwen2_dir, smollm2_dir):
    assert pre_tokenizer_name(load_tokenizer(qwen2_tokenizer_dir))[0] == "qwen2"
    assert pre_tokenizer_name(load_tokenizer(tiny_qwen2_dir))[0] == "qwen2"
    # ecqa's SmolLM2 lost its digit splitter on the way from GGUF: GPT-2's split, not "smollm"
    assert pre_tokenizer_name(load_tokenizer(smollm2_dir))[0] == "gpt-2"
    assert len({p.name for p in PRE_TOKENIZERS.values()}) == len(PRE_TOKENIZERS)


def _with_pre_tokenizer(model_dir, pre_tokenizer):
    """The tokenizer of ``model_dir`` with another pre-tokenizer (set on the backend: some HF
    tokenizer classes rebuild theirs in code and ignore tokenizer.json's)."""
    from tokenizers import Tokenizer

    tok = load_tokenizer(model_dir)
    spec = json.loads(tok.backend_tokenizer.to_str())
    spec["pre_tokenizer"] = pre_tokenizer
    tok.backend_tokenizer.pre_tokenizer = Tokenizer.from_str(json.dumps(spec)).pre_tokenizer
    return tok


@pytest.mark.llama
def test_published_smollm2_splitting_is_smollm_in_llama_cpp(smollm2_dir, tmp_path):
    """The table's "smollm" row: SmolLM2's published pre-tokenizer (single digits, then byte-level
    GPT-2), rebuilt on our vocabulary, hashes to smollm, and llama.cpp with that name agrees with HF."""
    tok = _with_pre_tokenizer(smollm2_dir, {
        "type": "Sequence", "pretokenizers": [
            {"type": "Digits", "individual_digits": True},
            {"type": "ByteLevel", "add_prefix_space": False, "trim_offsets": True, "use_regex": True}]})
    assert pre_tokenizer_name(tok)[0] == "smollm"
    texts = [t for t, _ in vocab_test_vectors()] + [r["question"] for r in regression_rows()]
    with llama(write_vocab_gguf(tmp_path / "smollm.gguf", tok), vocab_only=True) as llm:
        bad = [t for t in texts if llm.tokenize(t.encode(), add_bos=False, special=False) != tok.encode(t, add_special_tokens=False)]
    assert not bad, bad[:3]


@pytest.mark.slow
def test_an_unknown_pre_tokenizer_is_refused_not_guessed(qwen2_tokenizer_dir, tmp_path):
    # Qwen2's regex with words that never take the space before them: same vocabulary, other splits
    spec = json.loads(load_tokenizer(qwen2_tokenizer_dir).backend_tokenizer.to_str())["pre_tokenizer"]
    regex = spec["pretokenizers"][0]["pattern"]["Regex"]
    spec["pretokenizers"][0]["pattern"]["Regex"] = regex.replace("[^\\r\\n\\p{L}\\p{N}]?\\p{L}+", "\\p{L}+")
    tok = _with_pre_tokenizer(qwen2_tokenizer_dir, spec)
    assert tok.encode("the red mug", add_special_tokens=False) != load_tokenizer(qwen2_tokenizer_dir).encode("the red mug", add_special_tokens=False)
    with pytest.raises(TokenizerError, match="unknown pre-tokenizer .* known: gpt-2, qwen2, smollm"):
        build_vocab(tok, 151936)


@pytest.mark.slow
def test_the_vocabulary_equals_llama_cpps_own_conversion_of_qwen2(tiny_gguf):
    """ggml-vocab-qwen2.gguf is llama.cpp's converter run on the real Qwen2 tokenizer: tokens
    (with its [PADn] rows), token types and merges must come out the same from ours."""
    ours, theirs = Reader(tiny_gguf), Reader(VOCAB_QWEN2)
    for key in ("tokenizer.ggml.model", "tokenizer.ggml.pre", "tokenizer.ggml.tokens", "tokenizer.ggml.token_type",
                "tokenizer.ggml.merges", "tokenizer.ggml.eos_token_id", "tokenizer.ggml.padding_token_id"):
        a, b = field(ours, key), field(theirs, key)
        # llama.cpp's file took Qwen1.5's eos (<|endoftext|>); ours is the instruct model's <|im_end|>
        if key == "tokenizer.ggml.eos_token_id":
            assert (a, b) == (151645, 151643)
            continue
        assert a == b, key
    types = field(ours, "tokenizer.ggml.token_type")
    assert types[151643:151646] == [3, 3, 3] and set(types[151646:]) == {4}  # control, then [PAD] user-defined
    assert field(ours, "tokenizer.ggml.eot_token_id") == 151645
    assert field(ours, "tokenizer.ggml.add_bos_token") is False


@pytest.mark.llama
def test_llama_cpp_reproduces_the_test_vectors_of_the_sdist(tiny_gguf):
    vectors = vocab_test_vectors()
    assert len(vectors) > 30
    with llama(tiny_gguf, vocab_only=True) as llm:
        bad = [t for t, ids in vectors if llm.tokenize(t.encode(), add_bos=False, special=False) != ids]
    assert not bad, bad[:3]


@pytest.mark.llama
@pytest.mark.parametrize("which", ["tiny_gguf", "smollm2_gguf"])
def test_llama_cpp_and_hf_agree_on_every_regression_prompt(which, request, tiny_qwen2_dir, smollm2_dir):
    gguf = request.getfixturevalue(which)
    tok = load_tokenizer(tiny_qwen2_dir if which == "tiny_gguf" else smollm2_dir)
    rows = regression_rows()
    texts = [t for t, _ in vocab_test_vectors()] + [r["question"] for r in rows]
    with llama(gguf, vocab_only=True) as llm:
        plain = [t for t in texts if llm.tokenize(t.encode(), add_bos=False, special=False) != tok.encode(t, add_special_tokens=False)]
        # the full prompt as the model sees it: chat template, special tokens parsed
        chat = [r["id"] for r in rows if llm.tokenize(
            tok.apply_chat_template(parse_messages(r["question"]), add_generation_prompt=True, tokenize=False).encode(),
            add_bos=False, special=True) != chat_ids(tok, r["question"])]
    assert len(texts) == len(rows) + len(vocab_test_vectors()) and len(rows) == 672
    assert not plain, plain[:3]
    assert not chat, chat[:3]
