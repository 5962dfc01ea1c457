"""The converter: metadata, tensors, output types, the manifest, and bad input."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest
from export_helpers import (
    ALL_QUANTS,
    exported,
    gguf_of,
    hf_last_logits,
    llama,
    llama_last_logits,
    reference_convert,
    rel_l2,
    tiny_export,
    tiny_llama_dir,
)

from ecqa.export import add_export_arguments, export_main
from ecqa.export.architectures import REGISTRY, ExportError, LlamaConverter, interleave_rope_halves
from ecqa.export.convert import Reader, export, field
from ecqa.export.quantize import quantize
from ecqa.io import OutputExistsError, sha256_file


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, tiny_qwen2_dir):
    return tiny_export(tmp_path_factory, tiny_qwen2_dir)


@pytest.fixture(scope="module")
def untied_llama(tmp_path_factory, smollm2_dir):
    return tiny_llama_dir(tmp_path_factory, smollm2_dir)


@pytest.mark.slow
def test_qwen2_metadata_is_what_llama_cpp_and_users_read(tiny, tiny_qwen2_dir):
    from transformers import AutoTokenizer

    out, manifest = tiny
    r = Reader(gguf_of(out, manifest, "f32"))
    cfg = json.loads((tiny_qwen2_dir / "config.json").read_text())
    want = {"general.architecture": "qwen2", "general.name": "tiny-qwen2", "general.file_type": 0,
            "qwen2.block_count": 2, "qwen2.embedding_length": 64, "qwen2.feed_forward_length": 128,
            "qwen2.attention.head_count": 4, "qwen2.attention.head_count_kv": 2, "qwen2.context_length": 4096,
            "general.type": "model", "tokenizer.ggml.model": "gpt2", "tokenizer.ggml.pre": "qwen2"}
    assert {k: field(r, k) for k in want} == want
    assert len(field(r, "tokenizer.ggml.tokens")) == 151936  # qwen2 has no vocab_size key (llama.cpp's converter writes none)
    assert field(r, "qwen2.rope.freq_base") == pytest.approx(cfg["rope_parameters"]["rope_theta"])
    assert field(r, "qwen2.attention.layer_norm_rms_epsilon") == pytest.approx(1e-6)
    assert field(r, "tokenizer.chat_template") == AutoTokenizer.from_pretrained(tiny_qwen2_dir).chat_template
    tokens = field(r, "tokenizer.ggml.tokens")
    assert tokens[field(r, "tokenizer.ggml.eot_token_id")] == "<|im_end|>"
    assert tokens[field(r, "tokenizer.ggml.eos_token_id")] == "<|im_end|>"
    names = {t.name for t in r.tensors}
    assert "output.weight" not in names  # tied: llama.cpp reuses token_embd
    assert {"blk.1.attn_q.bias", "blk.1.attn_k.bias", "blk.1.attn_v.bias"} <= names
    assert len(names) == 2 + 2 * 12


# Where our metadata differs from llama.cpp's converter (convert_hf_to_gguf.py) on purpose; every
# other key must be there in both files, with the same type and value.
PROVENANCE = {"general.name", "general.basename"}  # it derives "Tiny Qwen2" from the directory; ours is the run's name
# Ours writes HF's behaviour always; it writes these only where tokenizer_config.json has them (or
# for a 49152-token vocabulary, Granite's add_bos False). Absent, llama.cpp reads False for the
# qwen2, gpt-2 and smollm pre-tokenizers: the same value.
ADD_SPECIAL = {"tokenizer.ggml.add_bos_token", "tokenizer.ggml.add_eos_token"}
# It writes no eot; llama.cpp then takes the first of its end-like token texts it meets: on
# SmolLM2's vocabulary <|endoftext|> (0), not the turn end <|im_end|> (2) that ours pins and
# ecqa.inference.chat stops at. Both files give llama.cpp the same end-of-generation set.
EOT = "tokenizer.ggml.eot_token_id"
# The prepared SmolLM2 tokenizer.json has no digit splitter (see ecqa.export.tokenizer), and HF's
# ids are what the model is tuned and scored on. llama.cpp's converter names it "smollm" (its check
# text has only ASCII digits, which split the same either way: the vocabulary has no multi-digit
# tokens). Where a space precedes another numeric character the two differ: llama.cpp with "smollm"
# disagrees with HF on 465 of the 1791 " " + Unicode-number strings (" ½", " ²", " ①"), with
# "gpt-2" on none. The test checks a few of each kind.
PRE_SMOLLM2 = ("gpt-2", "smollm")
SAME_EITHER_WAY = ["12345 apples", "room 101", "3.14", "x² + y²"]
ONLY_GPT2_IS_HFS = ["add ½ cup", "10 m ²", "step ①"]


def _metadata(r: Reader) -> dict:
    return {k: (tuple(t.name for t in f.types), f.contents()) for k, f in r.fields.items() if not k.startswith("GGUF.")}


def _agrees_with_hf(path, tokenizer, texts: list[str]) -> list[bool]:
    with llama(path, vocab_only=True) as llm:
        return [llm.tokenize(t.encode(), add_bos=False, special=False) == tokenizer.encode(t, add_special_tokens=False)
                for t in texts]


@pytest.mark.slow
@pytest.mark.llama
@pytest.mark.parametrize("model", ["tiny-qwen2", "tiny-llama"])
def test_the_metadata_and_tensors_are_what_llama_cpps_converter_writes(request, tmp_path_factory, tmp_path, model):
    """Key by key against llama.cpp's own converter: the key set, each value's type and value
    (arrays by content), and every tensor's name, shape, type and bytes."""
    if model == "tiny-qwen2":
        model_dir = request.getfixturevalue("tiny_qwen2_dir")
        ours = gguf_of(*request.getfixturevalue("tiny"), "f32")
    else:
        model_dir = request.getfixturevalue("untied_llama")
        ours = gguf_of(*exported(tmp_path_factory, model_dir, "f32"), "f32")
    theirs = reference_convert(model_dir, tmp_path / "reference-f32.gguf")
    if model == "tiny-llama":
        from transformers import AutoTokenizer

        tok = AutoTokenizer.from_pretrained(model_dir)
        texts = SAME_EITHER_WAY + ONLY_GPT2_IS_HFS
        assert _agrees_with_hf(ours, tok, texts) == [True] * len(texts)
        assert _agrees_with_hf(theirs, tok, texts) == [True] * len(SAME_EITHER_WAY) + [False] * len(ONLY_GPT2_IS_HFS)
    ours, theirs = Reader(ours), Reader(theirs)
    a, b = _metadata(ours), _metadata(theirs)
    assert a["general.name"][1] == model_dir.name and "general.name" in b
    tokens = a["tokenizer.ggml.tokens"][1]
    assert EOT not in b and tokens[a[EOT][1]] == "<|im_end|>"
    for key in ADD_SPECIAL:
        assert a[key] == b.get(key, (("BOOL",), False)), key
    pre = (a["tokenizer.ggml.pre"][1], b["tokenizer.ggml.pre"][1])
    if model == "tiny-llama":
        assert pre == PRE_SMOLLM2
    else:
        assert pre == ("qwen2", "qwen2")
    skip = PROVENANCE | ADD_SPECIAL | {EOT, "tokenizer.ggml.pre"}
    assert sorted(set(a) - skip) == sorted(set(b) - skip)
    assert {k: v for k, v in a.items() if k not in skip} == {k: v for k, v in b.items() if k not in skip}
    ta, tb = ({t.name: t for t in r.tensors} for r in (ours, theirs))
    assert sorted(ta) == sorted(tb)
    for name, t in ta.items():
        assert (t.tensor_type, t.shape.tolist()) == (tb[name].tensor_type, tb[name].shape.tolist()), name
        np.testing.assert_array_equal(np.asarray(t.data), np.asarray(tb[name].data), err_msg=name)


@pytest.mark.slow
def test_llama_metadata_and_an_untied_output_layer(tmp_path, untied_llama):
    from safetensors import safe_open

    manifest = export(untied_llama, tmp_path, "f32", progress=False)
    r = Reader(tmp_path / "tiny-llama-untied-f32.gguf")
    assert field(r, "general.architecture") == "llama"
    assert field(r, "llama.rope.dimension_count") == 16
    assert field(r, "tokenizer.ggml.pre") == "gpt-2"
    tensors = {t.name: t for t in r.tensors}
    with safe_open(str(untied_llama / "model.safetensors"), "np") as f:
        np.testing.assert_array_equal(tensors["output.weight"].data, f.get_tensor("lm_head.weight"))
        # q and k rows are reordered for llama.cpp's rope; v is not
        np.testing.assert_array_equal(tensors["blk.0.attn_v.weight"].data, f.get_tensor("model.layers.0.self_attn.v_proj.weight"))
        q = f.get_tensor("model.layers.0.self_attn.q_proj.weight")
        assert not np.array_equal(tensors["blk.0.attn_q.weight"].data, q)
        np.testing.assert_array_equal(tensors["blk.0.attn_q.weight"].data, interleave_rope_halves(q, 4))
    assert manifest["files"]["tiny-llama-untied-f32.gguf"]["tensors"] == 3 + 2 * 9


@pytest.mark.slow
@pytest.mark.llama
def test_the_rope_reordering_is_what_makes_llama_logits_match(tmp_path, untied_llama, monkeypatch):
    """f32 GGUF vs HF on the untied GQA Llama; without the reordering the logits are far off, so
    the match is not an accident of a model too small to notice."""
    import torch
    from transformers import AutoModelForCausalLM

    hf = AutoModelForCausalLM.from_pretrained(untied_llama, dtype=torch.float32).eval()
    ids = [1, 9690, 198, 2683, 314, 253, 1811, 282, 260, 1233, 30, 2, 198, 1, 520, 9531, 198]
    want = hf_last_logits(hf, ids)
    export(untied_llama, tmp_path / "right", "f32", progress=False)
    monkeypatch.setattr(LlamaConverter, "transform", lambda self, name, data: data)
    export(untied_llama, tmp_path / "wrong", "f32", progress=False)
    with llama(tmp_path / "right/tiny-llama-untied-f32.gguf", n_ctx=64, logits_all=True) as llm:
        right = rel_l2(llama_last_logits(llm, ids), want)
    with llama(tmp_path / "wrong/tiny-llama-untied-f32.gguf", n_ctx=64, logits_all=True) as llm:
        wrong = rel_l2(llama_last_logits(llm, ids), want)
    # the KV cache is f16 in llama.cpp: about 5e-4 of error even for an f32 model
    assert right < 2e-3 and wrong > 0.05, (right, wrong)


@pytest.mark.slow
@pytest.mark.llama
def test_the_converters_q8_0_is_byte_identical_to_llama_cpps(tmp_path, tiny, tiny_qwen2_dir):
    out, manifest = tiny
    export_dir = tmp_path / "q8"
    export(tiny_qwen2_dir, export_dir, "q8_0", progress=False)
    quantize(gguf_of(out, manifest, "f32"), tmp_path / "llama-q8_0.gguf", "Q8_0")
    a = {t.name: t for t in Reader(export_dir / "tiny-qwen2-q8_0.gguf").tensors}
    b = {t.name: t for t in Reader(tmp_path / "llama-q8_0.gguf").tensors}
    assert a.keys() == b.keys()
    for name in a:
        assert a[name].tensor_type == b[name].tensor_type, name
        np.testing.assert_array_equal(np.asarray(a[name].data), np.asarray(b[name].data), err_msg=name)


@pytest.mark.slow
@pytest.mark.parametrize("outtype, bpw", [("f32", 32.0), ("f16", 16.0), ("bf16", 16.0), ("q8_0", 8.5)])
def test_every_outtype_writes_its_types(tmp_path, untied_llama, outtype, bpw):
    manifest = export(untied_llama, tmp_path, outtype, progress=False)
    rec = manifest["files"][f"tiny-llama-untied-{outtype}.gguf"]
    weights = {"f32": "F32", "f16": "F16", "bf16": "BF16", "q8_0": "Q8_0"}[outtype]
    n_1d = 1 + 2 * 2  # output_norm, attn_norm and ffn_norm of each block
    assert rec["tensor_types"] == ({"F32": n_1d + 2 + 2 * 7} if outtype == "f32" else {"F32": n_1d, weights: 2 + 2 * 7})
    assert rec["bits_per_weight"] == pytest.approx(bpw, abs=0.01)
    assert rec["file_type"] == {"f32": 0, "f16": 1, "bf16": 32, "q8_0": 7}[outtype]


def test_the_manifest_describes_each_file(tiny, tiny_qwen2_dir):
    out, manifest = tiny
    assert json.loads((out / "manifest.json").read_text()) == manifest
    assert set(manifest["files"]) == {f"tiny-qwen2-{t}.gguf" for t in ("f32", *ALL_QUANTS)}
    assert sorted(p.name for p in out.iterdir()) == sorted([*manifest["files"], "manifest.json"])  # nothing staged left
    for name, rec in manifest["files"].items():
        assert rec["sha256"] == sha256_file(out / name) and rec["bytes"] == (out / name).stat().st_size
        assert rec["source"]["files"]["model.safetensors"] == sha256_file(tiny_qwen2_dir / "model.safetensors")
        assert rec["tokenizer"]["pre"] == "qwen2" and len(rec["tokenizer"]["reference_hash"]) == 64
        assert rec["converter"]["name"] == "ecqa.export" and rec["converter"]["version"]
    q8, q4 = manifest["files"]["tiny-qwen2-Q8_0.gguf"], manifest["files"]["tiny-qwen2-Q4_K_M.gguf"]
    assert q8["quantized_from"] == "tiny-qwen2-f32.gguf" and q8["tensor_types"] == {"F32": 11, "Q8_0": 15}
    # 64-wide rows are not whole 256-blocks: llama.cpp falls back to Q5_0 / Q8_0 (its rule, its choice)
    assert q4["file_type"] == 15 and set(q4["tensor_types"]) <= {"F32", "Q5_0", "Q8_0"}
    assert 8.4 < q8["bits_per_weight"] < 8.6


@pytest.mark.slow
def test_existing_outputs_are_kept_without_force_and_replaced_with_it(tmp_path, untied_llama):
    export(untied_llama, tmp_path, "f16", progress=False)
    target = tmp_path / "tiny-llama-untied-f16.gguf"
    before = target.read_bytes()
    target.write_bytes(b"mine")
    with pytest.raises(OutputExistsError, match="already exist.*--force"):
        export(untied_llama, tmp_path, "f16", progress=False)
    assert target.read_bytes() == b"mine"
    export(untied_llama, tmp_path, "f16", force=True, progress=False)
    assert target.read_bytes() == before


def _assert_nothing_written(out):
    assert not out.exists() or sorted(p.name for p in out.iterdir()) == ["keep.txt"]


@pytest.fixture
def out_dir(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("a file that was there before")
    return out


def test_a_directory_that_is_not_a_model_is_a_clear_error(tmp_path, out_dir):
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "README.md").write_text("hello")
    with pytest.raises(ExportError, match="no config.json; not a HF model directory"):
        export(tmp_path / "notes", out_dir, progress=False)
    with pytest.raises(ExportError, match="no such file or directory"):
        export(tmp_path / "missing", out_dir, progress=False)
    _assert_nothing_written(out_dir)


def test_an_unsupported_architecture_lists_the_supported(tmp_path, out_dir, tiny_qwen2_dir):
    model = tmp_path / "gpt2"
    shutil.copytree(tiny_qwen2_dir, model)
    cfg = json.loads((model / "config.json").read_text())
    (model / "config.json").write_text(json.dumps({**cfg, "architectures": ["GPT2LMHeadModel"]}))
    with pytest.raises(ExportError, match=r"'GPT2LMHeadModel'\] is not supported; supported: Gemma3ForCausalLM, LlamaForCausalLM, Qwen2ForCausalLM"):
        export(model, out_dir, progress=False)
    assert sorted(REGISTRY) == ["Gemma3ForCausalLM", "LlamaForCausalLM", "Qwen2ForCausalLM"]
    _assert_nothing_written(out_dir)


def test_a_truncated_safetensors_file_is_a_clear_error(tmp_path, tiny_qwen2_dir):
    model = tmp_path / "truncated"
    shutil.copytree(tiny_qwen2_dir, model)
    data = (model / "model.safetensors").read_bytes()
    (model / "model.safetensors").write_bytes(data[: len(data) // 2])
    out = tmp_path / "never"
    with pytest.raises(ExportError, match="model.safetensors: not a readable safetensors file .*truncated"):
        export(model, out, progress=False)
    assert not out.exists()


def test_a_tokenizer_bigger_than_the_vocabulary_is_a_clear_error(tmp_path, out_dir, untied_llama):
    import torch
    from transformers import AutoModelForCausalLM

    model = AutoModelForCausalLM.from_pretrained(untied_llama, dtype=torch.float32)
    model.resize_token_embeddings(40000)  # SmolLM2's tokenizer has 49152 tokens
    bad = tmp_path / "small-vocab"
    model.save_pretrained(bad)
    for f in ("tokenizer.json", "tokenizer_config.json", "chat_template.jinja"):
        shutil.copy(untied_llama / f, bad / f)
    with pytest.raises(ExportError, match="49152 tokens but the model's embedding only 40000 rows"):
        export(bad, out_dir, progress=False)
    _assert_nothing_written(out_dir)


def test_weights_that_do_not_fit_the_config_are_a_clear_error(tmp_path, out_dir, untied_llama):
    model = tmp_path / "lying-config"
    shutil.copytree(untied_llama, model)
    cfg = json.loads((model / "config.json").read_text())
    (model / "config.json").write_text(json.dumps({**cfg, "intermediate_size": 96}))
    with pytest.raises(ExportError, match="do not fit config.json.*wrong shape"):
        export(model, out_dir, progress=False)
    (model / "config.json").write_text(json.dumps({**cfg, "tie_word_embeddings": True, "num_hidden_layers": 3}))
    with pytest.raises(ExportError, match="do not fit config.json: missing"):
        export(model, out_dir, progress=False)
    _assert_nothing_written(out_dir)


def test_a_failure_half_way_leaves_nothing_behind(tmp_path, out_dir, untied_llama, monkeypatch):
    import ecqa.export.convert as convert

    real = convert.encode

    def fail_late(data, qtype, name):
        if "layers.1.mlp" in name:
            raise OSError("disk full")
        return real(data, qtype, name)

    monkeypatch.setattr(convert, "encode", fail_late)
    with pytest.raises(OSError, match="disk full"):
        export(untied_llama, out_dir, "f16", ["Q8_0"], progress=False)
    _assert_nothing_written(out_dir)
    with pytest.raises(OSError, match="disk full"):
        export(untied_llama, tmp_path / "fresh", "f16", progress=False)
    assert not (tmp_path / "fresh").exists()


def _cli(*argv):
    import argparse

    return export_main(add_export_arguments(argparse.ArgumentParser()).parse_args(list(argv)))


@pytest.mark.slow
def test_the_command_exports_and_reports_bad_input(tmp_path, untied_llama, capsys):
    assert _cli("--model", str(untied_llama), "--out", str(tmp_path / "o"), "--outtype", "f16", "--quants", "q8_0", "--quiet") == 0
    printed = capsys.readouterr().out
    assert "tiny-llama-untied-f16.gguf: f16" in printed and "tiny-llama-untied-Q8_0.gguf: Q8_0" in printed
    assert _cli("--model", str(untied_llama), "--out", str(tmp_path / "o"), "--quiet") == 2
    assert "already exist" in capsys.readouterr().err
    assert _cli("--model", str(untied_llama), "--out", str(tmp_path / "p"), "--quants", "Q3_XL") == 2
    assert "unknown quantization 'Q3_XL'; known: Q8_0, Q6_K, Q5_K_M, Q4_K_M, Q4_0" in capsys.readouterr().err
    assert _cli("--model", str(tmp_path), "--out", str(tmp_path / "p")) == 2
    assert "not a HF model directory" in capsys.readouterr().err
    assert not (tmp_path / "p").exists()
