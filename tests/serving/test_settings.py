"""Settings: defaults < YAML < environment < flags; every shipped config loads."""

from __future__ import annotations

import subprocess
import sys

import pytest
from conftest import REPO

from ecqa.config import ConfigError
from ecqa.serving.settings import load_settings


def test_precedence(tmp_path):
    cfg = tmp_path / "s.yaml"
    cfg.write_text("model: a.gguf\nport: 9000\nqueue_size: 3\n")
    s = load_settings(cfg, ["queue_size=5"], environ={"ECQA_PORT": "9100", "ECQA_API_KEY": "0123"}, port=9200)
    assert (s.model, s.port, s.queue_size, s.api_key) == ("a.gguf", 9200, 5, "0123")  # the key stays a string
    assert load_settings(cfg, environ={"ECQA_PORT": "9100"}).port == 9100
    assert s.host == "127.0.0.1" and s.threads >= 1 and s.threads_batch == s.threads
    assert s.name == "a" and load_settings(cfg, ["lora=x/steer.gguf"], environ={}).name == "a+steer"


@pytest.mark.parametrize("environ, overrides, message", [
    ({"ECQA_N_THREAD": "2"}, [], "ECQA_N_THREAD"),
    ({}, ["queue_sise=2"], "queue_sise"),
    ({"ECQA_PORT": "eighty"}, [], "port"),
    ({}, ["instances=0"], "instances"),
    ({}, ["engine=openai"], "base_url"),
    ({}, ["engine=transformers", "lora=a.gguf"], "lora"),
    ({}, ["parallel=0"], "parallel"),
    ({}, ["parallel=65"], "parallel"),
    ({}, ["engine=transformers", "parallel=4"], "parallel"),
    ({}, ["readings=plce"], "readings: unknown 'plce'"),
    ({"ECQA_LEVELS": "lexicon"}, [], r"ECQA_LEVELS: renamed; write readings: all \(was lexicon\)"),
    ({}, ["levels=model"], r"levels: renamed; write readings: .* none \(was model\)"),
    ({}, ["engine=transformers", "readings=place"], "readings"),
])
def test_errors_name_the_key(tmp_path, environ, overrides, message):
    with pytest.raises(ConfigError, match=message):
        load_settings(None, overrides, environ=environ, model="a.gguf")


def test_shipped_configs_load():
    paths = sorted((REPO / "configs/serve").glob("*.yaml"))
    assert {p.name for p in paths} >= {"demo.yaml", "tiny.yaml"}
    for p in paths:
        assert p.read_text().startswith("#") and "ecqa serve --config configs/serve/" in p.read_text().splitlines()[1]
        s = load_settings(p, environ={})
        assert s.model.endswith(".gguf") and s.host == "127.0.0.1"


SERVING = ("ecqa.serving, ecqa.serving.app, ecqa.serving.bench, ecqa.serving.engine, ecqa.serving.pool, "
           "ecqa.serving.metrics, ecqa.inference.hf, ecqa.inference.llama")
DATAGEN = ("ecqa.datagen.coverage, ecqa.datagen.generate, ecqa.datagen.homes, ecqa.datagen.families, "
           "ecqa.datagen.noise, ecqa.datagen.phrases")


def _loaded(modules: str, prefix: str) -> list[str]:
    """The modules under ``prefix`` that importing ``modules`` loads, in a fresh interpreter."""
    code = f"import sys, {modules}\nprint(*sorted(m for m in sys.modules if m.startswith({prefix!r})))\n"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, check=True)
    return out.stdout.split()


def test_serving_does_not_import_eval():
    """Serving and eval share ecqa.inference; the server never reaches into the evaluator, nor
    datagen (which writes what eval reads)."""
    assert _loaded(SERVING, "ecqa.eval") == []
    assert _loaded(DATAGEN, "ecqa.eval") == []


def test_the_settings_and_metrics_load_no_engine():
    """The server's settings and metrics need names (a default, the readings'), not the engine."""
    assert _loaded("ecqa.serving.settings, ecqa.serving.metrics", "ecqa.decoding") == ["ecqa.decoding",
                                                                                      "ecqa.decoding.drafting"]
    assert _loaded("ecqa.serving.settings, ecqa.serving.metrics", "numpy") == []


def test_serving_does_not_import_training():
    """Serving reads adapters through ecqa.adapters, not through the training package."""
    assert _loaded(SERVING, "ecqa.training") == []
