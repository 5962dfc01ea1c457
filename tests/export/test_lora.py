"""PEFT LoRA -> GGUF LoRA: llama.cpp with base + adapter must compute what PeftModel computes."""

from __future__ import annotations

import json
import shutil

import pytest
from conftest import REPO
from export_helpers import (
    chat_ids,
    exported,
    gguf_of,
    hf_last_logits,
    llama,
    llama_last_logits,
    random_adapter,
    regression_rows,
    rel_l2,
    tiny_export,
    tiny_llama_dir,
)

from ecqa.export.architectures import ExportError
from ecqa.export.convert import Reader, field
from ecqa.export.lora import export_lora


def _peft_logits(base_dir, adapter, prompts):
    import torch
    from peft import PeftModel
    from transformers import AutoModelForCausalLM

    model = AutoModelForCausalLM.from_pretrained(base_dir, dtype=torch.float32)
    model = PeftModel.from_pretrained(model, adapter).eval()
    return [hf_last_logits(model, ids) for ids in prompts]


def _llama_logits(base_gguf, lora_gguf, prompts):
    with llama(base_gguf, lora_path=str(lora_gguf), n_ctx=256, logits_all=True) as llm:
        return [llama_last_logits(llm, ids) for ids in prompts]


def _prompts(model_dir, n=4):
    from transformers import AutoTokenizer

    tok = AutoTokenizer.from_pretrained(model_dir)
    return [chat_ids(tok, r["question"]) for r in regression_rows(n)]


@pytest.mark.llama
def test_a_qwen2_adapter_in_llama_cpp_matches_peft(tmp_path_factory, tmp_path, tiny_qwen2_dir):
    adapter = random_adapter(tmp_path_factory, tiny_qwen2_dir, "tiny-qwen2-lora")
    base_out, base_manifest = tiny_export(tmp_path_factory, tiny_qwen2_dir)
    manifest = export_lora(adapter, tmp_path, "f32", progress=False)
    (name,) = manifest["files"]
    assert name == "tiny-qwen2-lora-lora-f32.gguf"
    r = Reader(tmp_path / name)
    assert (field(r, "general.type"), field(r, "adapter.type"), field(r, "adapter.lora.alpha")) == ("adapter", "lora", 16.0)
    assert field(r, "general.architecture") == "qwen2"
    shapes = {t.name: tuple(reversed(t.shape.tolist())) for t in r.tensors}
    assert shapes["blk.0.attn_k.weight.lora_a"] == (8, 64) and shapes["blk.0.attn_k.weight.lora_b"] == (32, 8)
    assert len(shapes) == 2 * 2 * 7  # A and B, 2 blocks, 7 linear layers each
    # the adapter names its base by the same fingerprint the base's own export records
    rec = manifest["files"][name]
    assert rec["base_model"]["sha256"] == base_manifest["files"]["tiny-qwen2-f32.gguf"]["source"]["sha256"]

    prompts = _prompts(tiny_qwen2_dir)
    want = _peft_logits(tiny_qwen2_dir, adapter, prompts)
    got = _llama_logits(gguf_of(base_out, base_manifest, "f32"), tmp_path / name, prompts)
    errors = [rel_l2(g, w) for g, w in zip(got, want)]
    assert max(errors) < 2e-3, errors
    # and the adapter does change the model: the base alone is ten times further from PeftModel
    with llama(gguf_of(base_out, base_manifest, "f32"), n_ctx=256, logits_all=True) as llm:
        assert rel_l2(llama_last_logits(llm, prompts[0]), want[0]) > 10 * max(errors)


@pytest.mark.slow
@pytest.mark.llama
def test_ecqa_eval_applies_an_adapter_to_a_gguf(tmp_path_factory, tmp_path, tiny_qwen2_dir):
    from ecqa.eval.run import run_eval

    adapter = random_adapter(tmp_path_factory, tiny_qwen2_dir, "tiny-qwen2-lora")
    base_out, base_manifest = tiny_export(tmp_path_factory, tiny_qwen2_dir)
    base = gguf_of(base_out, base_manifest, "f32")
    (name,) = export_lora(adapter, tmp_path / "lora", "f32", progress=False)["files"]
    data = REPO / "data/eval/regression.jsonl"
    plain = run_eval(base, data, out=tmp_path / "plain", limit=3, progress=False, threads=1)
    both = run_eval(base, data, out=tmp_path / "both", limit=3, progress=False, threads=1, lora=tmp_path / "lora" / name)
    assert both["model"] == f"{base}+{tmp_path / 'lora' / name}" and plain["model"] == str(base)
    assert json.loads((tmp_path / "both" / "eval.json").read_text())["model"] == both["model"]
    # and the generator it names computes with the adapter (the random model answers "" either way)
    from ecqa.inference.llama import LlamaModel
    from ecqa.prompts import parse_messages

    logits = []
    for lora in (None, tmp_path / "lora" / name):
        gen = LlamaModel(base, n_threads=1, lora=lora, grammar="none", readings="none")
        try:
            logits.append(gen.slots["parse"].eval(gen.prompt_tokens(parse_messages("What color is the cup?")))[0])
        finally:
            gen.close()
    assert rel_l2(logits[1], logits[0]) > 1e-2
    with pytest.raises(ValueError, match="GGUF adapter to a GGUF model"):
        run_eval(tiny_qwen2_dir, data, limit=1, progress=False, lora=tmp_path / "lora" / name)


@pytest.mark.slow
@pytest.mark.llama
def test_llama_adapters_reorder_b_and_fold_per_module_scales(tmp_path_factory, tmp_path, smollm2_dir):
    """On Llama, B's q/k rows take the rope reordering; rank_pattern, alpha_pattern and rsLoRA
    give scales llama.cpp cannot read, folded into B."""
    base_dir = tiny_llama_dir(tmp_path_factory, smollm2_dir)
    adapter = random_adapter(tmp_path_factory, base_dir, "tiny-llama-lora", use_rslora=True,
                             rank_pattern={"q_proj": 4}, alpha_pattern={"v_proj": 4})
    base_out, base_manifest = exported(tmp_path_factory, base_dir, "f32")
    manifest = export_lora(adapter, tmp_path, "f16", progress=False)
    (name,) = manifest["files"]
    assert manifest["files"][name]["ranks"] == [4, 8]
    prompts = _prompts(base_dir)
    want = _peft_logits(base_dir, adapter, prompts)
    got = _llama_logits(gguf_of(base_out, base_manifest, "f32"), tmp_path / name, prompts)
    errors = [rel_l2(g, w) for g, w in zip(got, want)]
    assert max(errors) < 3e-3, errors
    # exported beside its base, the adapter joins the base's manifest; the base entry stays
    both = tmp_path / "both"
    shutil.copytree(base_out, both)
    merged = export_lora(adapter, both, "f16", progress=False)["files"]
    assert set(merged) == {*base_manifest["files"], name} and merged[name]["kind"] == "lora"
    assert {n: merged[n] for n in base_manifest["files"]} == base_manifest["files"]


def test_adapters_llama_cpp_cannot_express_are_refused(tmp_path_factory, tmp_path, tiny_qwen2_dir):
    adapter = random_adapter(tmp_path_factory, tiny_qwen2_dir, "tiny-qwen2-lora")
    cfg = json.loads((adapter / "adapter_config.json").read_text())
    for key, value, message in [("use_dora", True, "DoRA"), ("modules_to_save", ["lm_head"], "modules_to_save"),
                                ("bias", "all", "trained biases"), ("peft_type", "IA3", "only LORA")]:
        (adapter / "adapter_config.json").write_text(json.dumps({**cfg, key: value}))
        try:
            with pytest.raises(ExportError, match=message):
                export_lora(adapter, tmp_path / "never", progress=False)
        finally:
            (adapter / "adapter_config.json").write_text(json.dumps(cfg))
    assert not (tmp_path / "never").exists()


def test_an_adapter_on_the_wrong_base_is_refused(tmp_path_factory, tmp_path, tiny_qwen2_dir, smollm2_dir):
    adapter = random_adapter(tmp_path_factory, tiny_qwen2_dir, "tiny-qwen2-lora")
    with pytest.raises(ExportError, match="do not fit the base weight"):
        export_lora(adapter, tmp_path / "never", base=smollm2_dir, progress=False)
    with pytest.raises(ExportError, match="no such file or directory"):
        export_lora(adapter, tmp_path / "never", base=tmp_path / "gone", progress=False)
    assert not (tmp_path / "never").exists()
