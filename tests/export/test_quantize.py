"""llama.cpp's quantizer, and the dry run that predicts its output from shapes alone."""

from __future__ import annotations

import pytest
from conftest import REPO
from export_helpers import (
    ALL_QUANTS,
    chat_ids,
    gguf_of,
    hf_last_logits_batch,
    llama,
    llama_last_logits,
    regression_rows,
    rel_l2,
    smollm2_export,
    tiny_export,
)

from ecqa.export.convert import Reader, dry_run, format_dry_run
from ecqa.export.quantize import QUANTS, parse_quants

ALL = tuple(QUANTS)
assert ALL == ALL_QUANTS
SHAPES = REPO / "configs/export/shapes"


@pytest.fixture(scope="module")
def tiny_all(tmp_path_factory, tiny_qwen2_dir):
    return tiny_export(tmp_path_factory, tiny_qwen2_dir)


def _types(path):
    return {t.name: t.tensor_type for t in Reader(path).tensors}


def test_quant_names_are_checked():
    assert parse_quants("q4_k_m, Q8_0,Q4_K_M") == ["Q4_K_M", "Q8_0"]
    assert parse_quants(None) == []
    with pytest.raises(ValueError, match="unknown quantization 'Q3_K_XL'; known: Q8_0, Q6_K, Q5_K_M, Q4_K_M, Q4_0"):
        parse_quants(["Q3_K_XL"])


@pytest.mark.slow
@pytest.mark.llama
def test_the_dry_run_predicts_each_tensors_type_and_the_file_size(tiny_all, tiny_qwen2_dir):
    """No weights read: the converter's plan from meta tensors, a sparse file, and llama.cpp's
    quantizer in dry-run mode choose exactly what the real quantizer wrote."""
    out, manifest = tiny_all
    result = dry_run(tiny_qwen2_dir, ALL, "f32", (512,), tokenizer_dir=tiny_qwen2_dir)
    rows = {r["type"]: r for r in result["rows"]}
    assert list(rows) == ["f32", *ALL]
    for q in ("f32", *ALL):
        path = gguf_of(out, manifest, q)
        assert rows[q]["tensors"] == {n: t.name for n, t in _types(path).items()}, q
        assert rows[q]["tensor_types"] == manifest["files"][path.name]["tensor_types"], q
        # the same metadata (the quantizer rewrites general.file_type in place): 0 bytes apart today
        assert 0 <= path.stat().st_size - rows[q]["file_bytes"] <= 64, q
        assert rows[q]["bits_per_weight"] == pytest.approx(manifest["files"][path.name]["bits_per_weight"], abs=0.01)
    # the tiny shape (what `ecqa bench train --shape tiny` builds) is this model: the same plan
    shape = {r["type"]: r for r in dry_run(SHAPES / "tiny.json", ALL, "f32", (512,),
                                           tokenizer_dir=tiny_qwen2_dir)["rows"]}
    for q in ("f32", *ALL):
        assert shape[q]["tensors"] == rows[q]["tensors"], q
        assert abs(shape[q]["file_bytes"] - rows[q]["file_bytes"]) < 256, q  # only the name differs


@pytest.mark.llama
@pytest.mark.slow
def test_the_dry_run_follows_llama_cpps_mixes_on_a_30_layer_model(tmp_path_factory, smollm2_dir):
    """SmolLM2: 30 layers (the Q4_K_M mix gives some attn_v / ffn_down Q6_K), rows of 576 (not
    whole 256-blocks: Q5_0 fallbacks), a tied output (Q8_0 for the shared embedding)."""
    out, manifest = smollm2_export(tmp_path_factory, smollm2_dir)
    predicted = dry_run(smollm2_dir, ("Q4_K_M",), "f16", (4096,), tokenizer_dir=smollm2_dir)["rows"][1]
    real = manifest["files"]["smollm2-135m-Q4_K_M.gguf"]
    assert predicted["tensors"] == {n: t.name for n, t in _types(out / "smollm2-135m-Q4_K_M.gguf").items()}
    assert predicted["tensor_types"] == real["tensor_types"]
    assert set(real["tensor_types"]) == {"F32", "Q4_K", "Q5_0", "Q6_K", "Q8_0"}
    assert 0 <= real["bytes"] - predicted["file_bytes"] <= 64


def test_qwen2_5_sizes_come_from_the_real_shapes():
    """The docs' table, recomputed. The files published for these models have these sizes
    (Qwen2.5-7B-Instruct Q4_K_M 4.68 GB, Q8_0 8.10 GB), which checks shapes and mixes at once."""
    result = dry_run(SHAPES / "qwen2.5-7b-instruct.json", ("Q8_0", "Q4_K_M"), "f16", (4096, 32768))
    assert result["parameters"] == 7_615_616_512
    assert result["kv_cache_bytes_per_token"] == 2 * 28 * 4 * 128 * 2
    rows = {r["type"]: r for r in result["rows"]}
    assert rows["Q4_K_M"]["file_bytes"] / 1e9 == pytest.approx(4.68, abs=0.01)
    assert rows["Q8_0"]["file_bytes"] / 1e9 == pytest.approx(8.10, abs=0.01)
    assert rows["f16"]["file_bytes"] / 1e9 == pytest.approx(15.23, abs=0.01)
    # weights 4.36 GiB, plus a 32k-token f16 KV cache of 32768 * 56 KiB = 1.75 GiB
    assert rows["Q4_K_M"]["memory_gib"]["32768"] == pytest.approx(4.36 + 1.75, abs=0.01)


@pytest.mark.slow
def test_the_docs_tables_are_the_dry_runs_output(qwen2_tokenizer_dir):
    docs = (REPO / "docs/export.md").read_text()
    for name in ("qwen2.5-7b-instruct", "qwen2.5-14b-instruct"):
        # the command docs/export.md shows, as a function call (relative path: the docs' header line)
        table = format_dry_run(dry_run(f"configs/export/shapes/{name}.json", ALL, "f16", (4096, 32768), qwen2_tokenizer_dir))
        assert table in docs, f"docs/export.md is out of date; the dry run now gives:\n{table}"


@pytest.mark.llama
@pytest.mark.slow
def test_quantized_logits_stay_close(tmp_path_factory, smollm2_dir):
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    out, manifest = smollm2_export(tmp_path_factory, smollm2_dir)
    tok = AutoTokenizer.from_pretrained(smollm2_dir)
    hf = AutoModelForCausalLM.from_pretrained(smollm2_dir, dtype=torch.float32).eval()
    prompts = [chat_ids(tok, r["question"]) for r in regression_rows(10)]
    want = hf_last_logits_batch(hf, prompts, tok.pad_token_id)
    errors = {}
    for q in ("Q8_0", "Q4_K_M"):
        with llama(gguf_of(out, manifest, q), n_ctx=256, logits_all=True) as llm:
            got = [llama_last_logits(llm, ids) for ids in prompts]
        errors[q] = max(rel_l2(g, w) for g, w in zip(got, want))
        assert sum(g.argmax() == w.argmax() for g, w in zip(got, want)) >= 9, q
    assert errors["Q8_0"] < 0.03 and errors["Q8_0"] < errors["Q4_K_M"] < 0.2, errors
