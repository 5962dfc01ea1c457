"""benchmarks/readings_ablation.py on the tiny GGUF: decoding again only the questions fixed with
all the readings gives what decoding every question under each choice of readings gives."""

import importlib.util
import json
import subprocess
import sys

import pytest
from conftest import REPO


def _module():
    spec = importlib.util.spec_from_file_location("readings_ablation", REPO / "benchmarks/readings_ablation.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.llama
def test_the_shortcut_gives_every_choice_of_readings_exactly(tiny_chat_gguf):
    from ecqa.inference.llama import LlamaModel
    from ecqa.prompts import parse_messages

    rows = [json.loads(line) for line in (REPO / "data/eval/regression.jsonl").read_text().splitlines()[:16]]
    gen = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, grammar="question", readings="all")
    try:
        made, variants = _module().answers(gen, rows, progress=False)
        assert sum(bool(m) for m in made) >= 2, "the random model changed: the readings fix none of these"
        for spec in ("none", "-level", "-place"):
            full = LlamaModel(tiny_chat_gguf, n_threads=1, max_tokens=24, grammar="question", readings=spec)
            try:
                assert variants[spec] == [full.complete("parse", parse_messages(r["question"])).text for r in rows], spec
            finally:
                full.close()
    finally:
        gen.close()


@pytest.mark.llama
def test_the_benchmark_prints_counts_and_writes_json(tiny_chat_gguf, tmp_path):
    data, out = tmp_path / "questions.jsonl", tmp_path / "ablation.json"
    rows = [json.loads(line) for line in (REPO / "data/eval/regression.jsonl").read_text().splitlines()[:8]]
    data.write_text("".join(json.dumps(r) + "\n" for r in rows))
    splits = sorted({r["split"] for r in rows})
    proc = subprocess.run([sys.executable, "benchmarks/readings_ablation.py", "--model", str(tiny_chat_gguf),
                           "--data", str(data), "--splits", *splits, "--threads", "1", "--quiet", "--out", str(out)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    result = json.loads(out.read_text())
    assert set(result["right"]) == {"all", "none", *(f"-{n}" for n in result["fixes_made"])}
    assert result["questions"]["held-out"] == 0 and sum(result["questions"][s] for s in splits) == 8
    assert "| all |" in proc.stdout and "| -query level |" in proc.stdout
    assert not any(r["question"] in proc.stdout for r in rows)  # counts only, never a question
