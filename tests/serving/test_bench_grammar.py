"""``ecqa bench grammar`` on the real Qwen2 vocabulary: every way and case timed, the JSON written."""

from __future__ import annotations

import argparse
import json

import pytest
from conftest import REPO

from ecqa.io import DataError
from ecqa.serving.bench_grammar import QWEN2_VOCAB, add_bench_grammar_arguments, bench_grammar


def _args(*argv: str) -> argparse.Namespace:
    return add_bench_grammar_arguments(argparse.ArgumentParser()).parse_args(list(argv))


@pytest.mark.llama
def test_bench_grammar_times_each_way_on_the_qwen2_vocabulary(tmp_path):
    out = tmp_path / "grammar.json"
    result = bench_grammar(_args("--vocab", str(REPO / QWEN2_VOCAB), "--patterns", "3", "--out", str(out)))
    assert json.loads(out.read_text()) == json.loads(json.dumps(result))
    (v,) = result["vocabularies"]
    assert v["n_vocab"] == 151936 and v["patterns"] == 3 and v["tokens"] > 10
    assert {(r["way"], r["case"]) for r in v["rows"]} == {
        (w, c) for w in ("llama.cpp sampler", "llama.cpp best first", "llguidance") for c in ("best legal", "best illegal")}
    assert all(r["us_per_token"] > 0 for r in v["rows"])
    # the gold token is above every token both grammars allow: llguidance chooses it every time
    assert v["not_gold"]["llguidance"] == 0
    assert set(v["setup_ms_per_request"]) == {"llama.cpp", "llguidance"}


def test_bench_grammar_refuses_bad_arguments(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such GGUF file"):
        bench_grammar(_args("--vocab", str(tmp_path / "gone.gguf")))
    with pytest.raises(DataError, match="--patterns must be at least 1"):
        bench_grammar(_args("--vocab", str(REPO / QWEN2_VOCAB), "--patterns", "0"))
    with pytest.raises(FileNotFoundError, match="no such questions file"):
        bench_grammar(_args("--vocab", str(REPO / QWEN2_VOCAB), "--data", str(tmp_path / "none.jsonl")))
