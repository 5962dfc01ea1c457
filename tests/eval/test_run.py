"""`ecqa eval` over a GGUF under llama.cpp (what it reads: test_question_files.py; generation at scale runs in tests/regression)."""

from __future__ import annotations

import json

import pytest
from conftest import REPO

REGRESSION = REPO / "data/eval/regression.jsonl"


@pytest.mark.slow
@pytest.mark.llama
def test_a_gguf_file_is_evaluated_with_llama_cpp(tiny_qwen2_dir, tmp_path):
    from ecqa.cli import main
    from ecqa.export.convert import export
    from ecqa.io import read_jsonl
    from ecqa.pattern import PatternError, parse
    from ecqa.words import question_words, unsaid

    export(tiny_qwen2_dir, tmp_path / "export", "f32", ["Q8_0"], progress=False)
    gguf = next((tmp_path / "export").glob("*-Q8_0.gguf"))
    assert main(["eval", "--model", str(gguf), "--limit", "6", "--threads", "1", "--quiet"]) == 0
    from ecqa.eval import DEFAULT_DATA
    from ecqa.eval.data import data_name

    name = data_name(DEFAULT_DATA)  # the default data: every file, one report
    assert name == "regression+human+real"
    report = gguf.with_suffix(".eval") / name / "eval.json"
    result = json.loads(report.read_text())
    assert result["meta"]["engine"] == "llama.cpp" and result["meta"]["questions"] == 6
    assert len(result["predictions"]["parse"]) == 6
    # under the served grammar: every answer valid, names from the question, a report beside the plain one
    assert main(["eval", "--model", str(gguf), "--limit", "6", "--threads", "1", "--quiet", "--grammar", "question"]) == 0
    constrained = json.loads((gguf.with_suffix(".eval") / f"{name}.question" / "eval.json").read_text())
    assert constrained["meta"]["engine"] == "llama.cpp, grammar question"
    rows = {r["id"]: r for r in read_jsonl(REGRESSION)}
    for qid, text in constrained["predictions"]["parse"].items():
        try:  # a random model rambles: a pattern the token limit cut off is a valid beginning
            p = parse(text)
        except PatternError as e:
            assert e.incomplete, (text, e.message)
            continue
        assert not unsaid(p, question_words(rows[qid]["question"], is_known=lambda w: True)), (qid, text)
    assert set(constrained["predictions"]["perception"].values()) <= {"remote", "close"}
    assert main(["eval", "--model", str(tmp_path / "missing.gguf"), "--limit", "1"]) == 2
    assert main(["eval", "--model", str(tiny_qwen2_dir), "--limit", "1", "--grammar", "question"]) == 2


@pytest.mark.slow
@pytest.mark.llama
def test_the_grammar_benchmark_compares_four_decodings(tiny_chat_gguf, tmp_path):
    from ecqa.eval.grammars import format_table, main

    out = tmp_path / "grammar.json"
    assert main(["--model", str(tiny_chat_gguf), "--limit", "4", "--threads", "1", "--out", str(out)]) == 0
    result = json.loads(out.read_text())
    assert list(result["rows"]) == ["none", "free", "question", "question+readings"] and result["questions"] == 4
    none = result["rows"]["none"]
    assert none["fixed"] == none["broken"] == 0  # the baseline against itself
    assert all(set(r["by_split"]) == {"test"} for r in result["rows"].values())
    assert "| question |" in format_table(result)


def test_a_file_that_is_not_a_gguf_is_one_error_line(tmp_path, capsys):
    from ecqa.cli import main

    (tmp_path / "notes.gguf").write_text("not a model")
    assert main(["eval", "--model", str(tmp_path / "notes.gguf"), "--data", str(REGRESSION), "--quiet"]) == 2
    assert capsys.readouterr().err.strip() == f"error: {tmp_path / 'notes.gguf'}: not a GGUF file (it does not " \
        "start with 'GGUF'); `ecqa export` writes one"


@pytest.mark.slow
@pytest.mark.llama
def test_a_repeated_perception_pair_is_asked_once_and_scored_each_time(tiny_chat_gguf):
    from ecqa.eval.data import load_rows
    from ecqa.eval.run import evaluate
    from ecqa.eval.sources import ChatSource
    from ecqa.inference.llama import LlamaModel

    parse_rows, perc_rows, _ = load_rows([REGRESSION, REPO / "data/eval/human.jsonl"])
    perc_rows = perc_rows[:120]
    asked: list = []

    class Counting(ChatSource):
        def perceive(self, pairs, progress=None):
            asked.extend(pairs)
            return super().perceive(pairs, progress)

    model = LlamaModel(tiny_chat_gguf, n_threads=1, grammar="free", readings="none")
    try:
        result = evaluate(Counting(model), [], perc_rows, progress=False)
        pairs = [(r["attribute"], r.get("object")) for r in perc_rows]
        each = ChatSource(model).perceive(pairs)  # every row asked: what the answers must be
    finally:
        model.close()
    assert len(asked) == len(set(asked)) == len(set(pairs)) < len(pairs)  # the files repeat some
    assert result["perception"]["n"] == len(perc_rows)
    assert [result["predictions"]["perception"][r["id"]] for r in perc_rows] == each
