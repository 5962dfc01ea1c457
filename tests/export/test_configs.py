"""Every shipped export config and shape file loads, and says what it claims."""

from __future__ import annotations

import argparse
import json

import pytest
from conftest import REPO

from ecqa.config import ConfigError, load_config
from ecqa.export import ExportConfig, add_export_arguments, load_export_config

CONFIGS = sorted((REPO / "configs/export").glob("*.yaml"))


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_every_shipped_config_loads(path):
    cfg = load_config(ExportConfig, path)
    assert cfg.quants and cfg.outtype
    assert path.read_text().startswith("#") and "ecqa export" in path.read_text().split("\n\n")[0]


def test_the_orin_profile():
    cfg = load_config(ExportConfig, REPO / "configs/export/orin.yaml")
    assert cfg.quants == ["Q4_K_M", "Q8_0"] and cfg.outtype == "f16"
    assert cfg.target.memory_gib == 64 and cfg.target.n_ctx == [4096, 32768]


def test_flags_override_the_file_and_bad_keys_are_errors(tmp_path):
    parser = add_export_arguments(argparse.ArgumentParser())
    args = parser.parse_args(["--model", "m", "--config", str(REPO / "configs/export/orin.yaml"), "--quants", "q4_0",
                              "--outtype", "bf16", "threads=3"])
    cfg = load_export_config(args)
    assert (cfg.quants, cfg.outtype, cfg.threads) == (["Q4_0"], "bf16", 3)
    bad = tmp_path / "bad.yaml"
    bad.write_text("quants: [Q4_K_M]\nquant: [Q8_0]\n")
    with pytest.raises(ConfigError, match="unknown key.*quant"):
        load_config(ExportConfig, bad)
    bad.write_text("quants: [Q3_K_XL]\n")
    with pytest.raises(ConfigError, match="unknown quantization"):
        load_config(ExportConfig, bad)


@pytest.mark.parametrize("name, hidden, layers, heads, kv, ff", [
    ("qwen2.5-7b-instruct", 3584, 28, 28, 4, 18944), ("qwen2.5-14b-instruct", 5120, 48, 40, 8, 13824)])
def test_the_shape_files_are_the_published_configs(name, hidden, layers, heads, kv, ff):
    cfg = json.loads((REPO / f"configs/export/shapes/{name}.json").read_text())
    assert (cfg["hidden_size"], cfg["num_hidden_layers"], cfg["num_attention_heads"], cfg["num_key_value_heads"],
            cfg["intermediate_size"]) == (hidden, layers, heads, kv, ff)
    assert (cfg["vocab_size"], cfg["tie_word_embeddings"], cfg["rope_theta"], cfg["rms_norm_eps"],
            cfg["max_position_embeddings"], cfg["architectures"]) == (152064, False, 1e6, 1e-6, 32768, ["Qwen2ForCausalLM"])
