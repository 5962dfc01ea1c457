"""Fidelity: the exported GGUF computes what the HF model computes, in both engines that read it."""

from __future__ import annotations

import pytest
from export_helpers import (
    chat_ids,
    exported,
    gguf_of,
    hf_last_logits,
    hf_last_logits_batch,
    llama,
    llama_last_logits,
    regression_rows,
    rel_l2,
    smollm2_export,
    tiny_export,
)

from ecqa.inference.llama import LlamaModel


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, tiny_qwen2_dir):
    return tiny_export(tmp_path_factory, tiny_qwen2_dir)


@pytest.fixture(scope="module")
def smollm2(tmp_path_factory, smollm2_dir):
    return smollm2_export(tmp_path_factory, smollm2_dir)


@pytest.mark.llama
@pytest.mark.slow
@pytest.mark.parametrize("model, outtype", [("smollm2", "f16"), ("tiny", "f16"), ("tiny", "f32")])
def test_next_token_logits_match_hf_on_regression_prompts(model, outtype, request, tmp_path_factory, smollm2_dir, tiny_qwen2_dir):
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    out, manifest = request.getfixturevalue(model)
    if model == "tiny" and outtype == "f16":
        out, manifest = exported(tmp_path_factory, tiny_qwen2_dir, "f16")
    model_dir = smollm2_dir if model == "smollm2" else tiny_qwen2_dir
    tok = AutoTokenizer.from_pretrained(model_dir)
    hf = AutoModelForCausalLM.from_pretrained(model_dir, dtype=torch.float32).eval()
    prompts = [chat_ids(tok, r["question"]) for r in regression_rows(24)]
    want = hf_last_logits_batch(hf, prompts, tok.pad_token_id)
    with llama(gguf_of(out, manifest, outtype), n_ctx=256, logits_all=True) as llm:
        pairs = [(llama_last_logits(llm, ids), w) for ids, w in zip(prompts, want)]
    errors = [rel_l2(got, want) for got, want in pairs]
    assert len(errors) == 24
    assert max(errors) <= 1e-2, f"max relative L2 {max(errors):.2e}"
    assert [int(g.argmax()) for g, _ in pairs] == [int(w.argmax()) for _, w in pairs]


@pytest.mark.slow
@pytest.mark.parametrize("model, outtype, tolerance", [("tiny", "f32", 1e-5), ("smollm2", "f16", 1e-2)])
def test_the_gguf_loads_in_transformers(model, outtype, tolerance, request, smollm2_dir, tiny_qwen2_dir):
    """transformers reads the file on its own (dequantizing, undoing Llama's q/k reordering) and
    gets the original model back, tokenizer included."""
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    out, manifest = request.getfixturevalue(model)
    path = gguf_of(out, manifest, outtype)
    model_dir = smollm2_dir if model == "smollm2" else tiny_qwen2_dir
    back = AutoModelForCausalLM.from_pretrained(str(out), gguf_file=path.name, dtype=torch.float32).eval()
    tok = AutoTokenizer.from_pretrained(model_dir)
    hf = AutoModelForCausalLM.from_pretrained(model_dir, dtype=torch.float32).eval()
    for r in regression_rows(3):
        ids = chat_ids(tok, r["question"])
        assert rel_l2(hf_last_logits(back, ids), hf_last_logits(hf, ids)) < tolerance
    if model == "smollm2":  # transformers rebuilds 152k-token tokenizers slowly; the 49k one shows the same
        back_tok = AutoTokenizer.from_pretrained(str(out), gguf_file=path.name)
        questions = [r["question"] for r in regression_rows(200)]
        assert [back_tok.encode(q, add_special_tokens=False) for q in questions] == \
            [tok.encode(q, add_special_tokens=False) for q in questions]


@pytest.mark.slow
@pytest.mark.llama
def test_prompts_render_and_tokenize_exactly_as_hf(tiny, smollm2, tiny_qwen2_dir, smollm2_dir):
    from transformers import AutoTokenizer

    from ecqa.prompts import parse_messages, perceive_messages

    rows = regression_rows()
    for (out, manifest), outtype, model_dir in ((tiny, "f32", tiny_qwen2_dir), (smollm2, "f16", smollm2_dir)):
        tok = AutoTokenizer.from_pretrained(model_dir)
        gen = LlamaModel(gguf_of(out, manifest, outtype), n_threads=1, grammar="none", readings="none")
        try:
            convs = [parse_messages(r["question"]) for r in rows] + [perceive_messages("color", "mug"),
                                                                     [{"role": "user", "content": "no system turn"}]]
            text = [c for c in convs if gen.render(c) != tok.apply_chat_template(c, add_generation_prompt=True, tokenize=False)]
            ids = [c for c in convs[:50] if gen.prompt_tokens(c) != tok.apply_chat_template(
                c, add_generation_prompt=True, tokenize=True, return_dict=False)]
        finally:
            gen.close()
        assert not text and not ids, (model_dir.name, text[:1], ids[:1])


@pytest.mark.llama
@pytest.mark.slow
def test_greedy_generation_stops_where_hf_stops(smollm2, smollm2_dir):
    """The instruct model's short answers end with <|im_end|>: llama.cpp must stop there too
    (eos/eot in the metadata), with the same text, not run on to max_tokens."""
    from ecqa.inference.hf import HFGenerator

    convs = [[{"role": "user", "content": q}] for q in (
        "Reply with one word: yes or no. Is the sky blue?", "What is 2+2? Answer with the number only.")]
    want = HFGenerator(smollm2_dir, batch_size=1).generate(convs)
    out, manifest = smollm2
    gen = LlamaModel(gguf_of(out, manifest, "f16"), n_threads=1, grammar="none", readings="none")
    try:
        got = gen.generate(convs)
        assert gen.finish_reasons == ["stop"] * 2
    finally:
        gen.close()
    assert got == want == ["No", "2 + 2 = 4"]
    assert all("<|im_end|>" not in g and g for g in got)


@pytest.mark.llama
@pytest.mark.slow
def test_exact_match_hf_vs_gguf_is_computed_and_q8_0_agrees(tiny, tiny_qwen2_dir):
    """The fidelity benchmark's numbers on tiny-qwen2 (random weights: exact match is zero, so
    the check is agreement): Q8_0 must give HF's text on at least 99% of the questions."""
    from ecqa.export.fidelity import compare, format_table, gates

    out, manifest = tiny
    rows = regression_rows(100)
    result = compare(tiny_qwen2_dir, {q: gguf_of(out, manifest, q) for q in ("Q8_0", "Q4_K_M")}, rows, n_threads=1)
    assert result["questions"] == 100
    for q in ("Q8_0", "Q4_K_M"):
        g = result["gguf"][q]
        assert 0.0 <= g["exact_match"] <= 1.0 and g["delta_points"] == pytest.approx(
            100 * (g["exact_match"] - result["hf"]["exact_match"]), abs=0.01)
        assert g["bytes"] == manifest["files"][g["file"]]["bytes"]
    assert result["gguf"]["Q8_0"]["same_text_as_hf"] >= 0.99
    assert set(gates(result)) == {"Q8_0", "Q4_K_M"}
    assert "| Q8_0 |" in format_table(result)


def test_adapter_rows_take_their_base_types_gate():
    from ecqa.export.fidelity import gates

    result = {"gguf": {"Q4_K_M": {"delta_points": -3.0}, "Q4_K_M + f16 adapter": {"delta_points": -1.5},
                       "Q8_0 + f16 adapter": {"delta_points": -0.6}, "f16": {"delta_points": -9.0}}}
    assert gates(result) == {"Q4_K_M": False, "Q4_K_M + f16 adapter": True, "Q8_0 + f16 adapter": False}


@pytest.mark.slow
@pytest.mark.llama
def test_the_benchmark_also_runs_base_plus_adapter(tmp_path_factory, tmp_path, tiny_qwen2_dir):
    import json

    from export_helpers import random_adapter

    from ecqa.export.fidelity import main

    adapter = random_adapter(tmp_path_factory, tiny_qwen2_dir, "tiny-qwen2-lora")
    out = tmp_path / "fidelity.json"
    main(["--model", str(tiny_qwen2_dir), "--run", str(adapter), "--types", "Q8_0", "--limit", "3",
          "--threads", "1", "--out", str(out), "--quiet"])
    result = json.loads(out.read_text())
    row = result["gguf"]["Q4_K_M + f16 adapter"]
    assert row["file"] == "tiny-qwen2-Q4_K_M.gguf" and row["lora"] == "tiny-qwen2-lora-lora-f16.gguf"
    assert set(result["gates"]) == {"Q8_0", "Q4_K_M + f16 adapter"} and result["run"] == str(adapter)
