"""Reports: eval.json round-trips, eval.md says what it must, the charts are real PNGs, writes are atomic."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from ecqa.eval.report import format_markdown, plot_family_accuracy, write_report
from ecqa.eval.score import score_parse, score_perception
from ecqa.io import read_jsonl

REGRESSION = Path(__file__).resolve().parents[2] / "data" / "eval" / "regression.jsonl"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def result() -> dict:
    rows = read_jsonl(REGRESSION)
    # Every fifth prediction broken, a few with a pipe and a line break that must not break the tables.
    preds = [r["pattern"] if i % 5 else "V3 sofa | oops\n> A color" for i, r in enumerate(rows)]
    prows = [{"id": f"p{i}", "attribute": a, "object": "mug", "perception": c, "split": s}
             for i, (a, c, s) in enumerate([("color", "remote", "test"), ("material", "close", "test"),
                                            ("brand", "close", "test_unseen"), ("size", "remote", "test_unseen")])]
    return {"model": "tiny-test-model", "meta": {"checkpoint": "ckpt/7", "n_shots": 0},
            "parse": score_parse(rows, preds),
            "perception": score_perception(prows, ["remote", "remote", "no idea", "remote"])}


def test_write_report_writes_everything(result, tmp_path):
    paths = write_report(result, tmp_path / "out")
    assert set(paths) == {"json", "markdown", "family_accuracy", "perception_confusion"}
    assert json.loads(paths["json"].read_text()) == result
    md = paths["markdown"].read_text()
    for fam in result["parse"]["by_family"]:
        assert fam in md
    for key in ("family_accuracy", "perception_confusion"):
        data = paths[key].read_bytes()
        assert data.startswith(PNG_MAGIC) and len(data) > 1000
    # Nothing but the outputs: no temporary file left behind.
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == sorted(p.name for p in paths.values())


def test_sections_that_are_none_are_skipped(result, tmp_path):
    paths = write_report({**result, "perception": None}, tmp_path)
    assert set(paths) == {"json", "markdown", "family_accuracy"}
    assert "Perception" not in paths["markdown"].read_text()
    paths = write_report({"model": "m", "parse": None, "perception": result["perception"], "meta": {}}, tmp_path / "p")
    assert set(paths) == {"json", "markdown", "perception_confusion"}


def test_markdown_tables_and_order(result):
    md = format_markdown(result)
    assert md.startswith("# Evaluation of tiny-test-model")
    assert "- checkpoint: ckpt/7" in md
    lines = md.splitlines()
    # Every table row has as many cells as its header: escaped pipes and line breaks kept rows whole.
    for i, line in enumerate(lines):
        if line.startswith("|---"):
            width = lines[i - 1].count(" | ")
            for row in lines[i + 1:]:
                if not row.startswith("|"):
                    break
                assert row.replace("\\|", "").count(" | ") == width, row
    # Family table: worst exact match first.
    start = lines.index("### By family (worst exact match first)") + 4
    fams = []
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        fams.append(line.split(" | ")[0].lstrip("| "))
    exact = [result["parse"]["by_family"][f]["exact_match"] for f in fams]
    assert sorted(fams) == sorted(result["parse"]["by_family"]) and exact == sorted(exact)
    # Perception confusion row for close: 1 remote, 0 close, 1 other.
    assert "| close | 1 | 0 | 1 |" in md


def test_plot_without_its_section_raises(tmp_path):
    with pytest.raises(ValueError, match="no 'parse' section"):
        plot_family_accuracy({"model": "m", "parse": None}, tmp_path / "x.png")
    assert not (tmp_path / "x.png").exists()
