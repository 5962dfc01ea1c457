"""ecqa.adapters: an adapter's base model is a model directory here, or (for merge) a hub id."""

from __future__ import annotations

import json

import pytest

from ecqa.adapters import adapter_base, is_hub_id


def _adapter(tmp_path, base: str):
    (tmp_path / "adapter_config.json").write_text(json.dumps({"peft_type": "LORA", "base_model_name_or_path": base}))
    return tmp_path


def test_a_hub_id_passes_through_for_merge_only(tmp_path):
    adapter = _adapter(tmp_path, "Qwen/Qwen2.5-7B-Instruct")
    assert adapter_base(adapter, hub=True) == "Qwen/Qwen2.5-7B-Instruct"  # from_pretrained resolves it
    with pytest.raises(FileNotFoundError, match="not a model directory here"):
        adapter_base(adapter)  # eval, serve, export: a local directory


@pytest.mark.parametrize("base", ["checkpoints/base/nosuch", "./nosuch/x", "/nosuch/x", "~/nosuch", "nosuch"])
def test_a_missing_local_path_is_still_an_error(tmp_path, base):
    with pytest.raises(FileNotFoundError, match="ecqa model prepare"):
        adapter_base(_adapter(tmp_path, base), hub=True)


def test_a_local_base_needs_its_config_json(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "base/model").mkdir(parents=True)  # looks like owner/name, but is a directory here
    assert not is_hub_id("base/model") and is_hub_id("Qwen/Qwen2.5-7B-Instruct")
    adapter = _adapter(tmp_path, "base/model")
    with pytest.raises(FileNotFoundError, match="not a model directory here"):
        adapter_base(adapter, hub=True)
    (tmp_path / "base/model/config.json").write_text("{}\n")
    assert adapter_base(adapter) == adapter_base(adapter, hub=True) == "base/model"
