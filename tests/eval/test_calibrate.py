"""`ecqa calibrate` on a real GGUF's answers: the fit, the file beside the model, what reads it."""

from __future__ import annotations

import json
import math
import shutil

import pytest
from conftest import REPO

from ecqa.cli import main
from ecqa.confidence import Calibration, calibration_path
from ecqa.eval.calibrate import calibrate
from ecqa.eval.run import run_eval

pytestmark = pytest.mark.llama
HUMAN = REPO / "data/eval/human.jsonl"


@pytest.fixture
def model(tiny_chat_gguf, tmp_path):
    """A copy of the tiny GGUF: a calibration is written beside it, not beside the shared one."""
    return shutil.copy(tiny_chat_gguf, tmp_path / "tiny-Q8_0.gguf")


def _served_report(model, tmp_path) -> tuple[dict, object]:
    result = run_eval(model, [HUMAN], out=tmp_path / "report", threads=1, grammar="question", readings="all",
                      progress=False)
    return result, tmp_path / "report" / "eval.json"


def test_a_served_eval_gives_each_answer_its_confidence_and_calibrate_fits_on_the_dev_rows(model, tmp_path):
    result, report = _served_report(model, tmp_path)
    rows = result["parse"]["rows"]
    assert all(r["logprob"] <= 0 and r["confidence"] == pytest.approx(math.exp(r["logprob"]), abs=1e-5) for r in rows)
    assert result["meta"]["calibrated"] is False
    conf = result["confidence"]
    assert conf["n"] == len(rows) and set(conf["by_split"]) == {"human_dev", "human_test"}
    assert set(conf["pooled"]) == {"held_out", "tuned"} and conf["curves"]["held_out"][-1][0] == 1.0
    assert (tmp_path / "report" / "coverage_accuracy.png").is_file()
    assert "## Confidence" in (tmp_path / "report" / "eval.md").read_text()

    data = json.loads(report.read_text())

    def rewrite(right):  # the report of a model right where ``right(row)`` says
        for r in data["parse"]["rows"]:
            r["exact"] = right(r)
        report.write_text(json.dumps(data))

    rewrite(lambda r: False)  # wrong on everything: nothing to fit, and the error says so
    with pytest.raises(ValueError, match="right and wrong ones both"):
        calibrate(model, report=report, splits=("human_dev",))
    with pytest.raises(ValueError, match="no answers of real_dev"):  # the default splits: both dev splits
        calibrate(model, report=report)
    # right where it was sure: the upper half of its log-probabilities
    cut = sorted(r["logprob"] for r in data["parse"]["rows"])[len(data["parse"]["rows"]) // 2]
    rewrite(lambda r: r["logprob"] > cut)
    out = calibrate(model, report=report, splits=("human_dev",))
    cal = Calibration.load(calibration_path(model))
    assert out["path"] == str(calibration_path(model)) and cal.temperature == out["temperature"] > 0
    assert cal.fitted_on["splits"] == ["human_dev"] and \
        cal.fitted_on["n"] == sum(r["split"] == "human_dev" for r in rows)
    assert set(out) >= {"fit", "held_out"}  # the held-out measures, to report

    # what reads it: the eval (and the server, through the same LlamaModel) calibrates each answer
    again = run_eval(model, [HUMAN], out=tmp_path / "again", threads=1, grammar="question", readings="all",
                     progress=False, splits=["human_dev"])
    assert again["meta"]["calibrated"] is True
    for r in again["parse"]["rows"]:
        assert r["confidence"] == pytest.approx(cal(r["logprob"]), abs=1e-5)


def test_calibrate_refuses_held_out_splits_and_a_report_of_another_decoding(model, tmp_path, capsys):
    assert main(["calibrate", "--model", str(model), "--splits", "human_test", "--quiet"]) == 2
    assert "scored only to report" in capsys.readouterr().err
    plain = run_eval(model, [HUMAN], out=tmp_path / "plain", threads=1, grammar="question", progress=False,
                     splits=["human_dev"])
    assert plain["confidence"]["n"] == len(plain["parse"]["rows"])  # the model alone has its confidence too
    assert main(["calibrate", "--model", str(model), "--report", str(tmp_path / "plain/eval.json")]) == 2
    assert "not the served decoding" in capsys.readouterr().err
    other = tmp_path / "other.gguf"
    shutil.copy(model, other)
    assert main(["calibrate", "--model", str(other), "--report", str(tmp_path / "plain/eval.json")]) == 2
    assert "evaluated" in capsys.readouterr().err
    assert main(["calibrate", "--model", str(tmp_path / "none.gguf")]) == 2
    assert not calibration_path(model).exists()


def test_an_export_drops_the_calibration_of_the_file_it_replaces(tiny_qwen2_dir, tmp_path):
    from ecqa.export.convert import export

    export(tiny_qwen2_dir, tmp_path / "export", "f32", [], progress=False)
    gguf = next((tmp_path / "export").glob("*.gguf"))
    Calibration(0.8).save(calibration_path(gguf))
    export(tiny_qwen2_dir, tmp_path / "export", "f32", [], progress=False, force=True)
    assert gguf.is_file() and not calibration_path(gguf).exists()
