"""`ecqa eval diff`: regressed and fixed questions between two reports, with exit codes."""

from __future__ import annotations

import json

import pytest
from reports import report

from ecqa.cli import main
from ecqa.eval.data import DataError
from ecqa.eval.diff import diff, load_report
from ecqa.eval.report import write_report


def _write(tmp_path, name, result):
    write_report(result, tmp_path / name)
    return tmp_path / name


def test_regressed_fixed_and_rows_in_one_report_only(tmp_path):
    old = report(wrong={0, 1, 2}, perc_wrong={3}, model="old")
    new = report(wrong={2, 4, 5, 6}, perc_wrong=set(), model="new")
    new["parse"]["rows"] = new["parse"]["rows"][:-1]  # the last question is not in the new report
    extra = {**new["parse"]["rows"][0], "id": "new-only"}
    new["parse"]["rows"].append(extra)
    new["parse"]["rows"][7] = {**new["parse"]["rows"][7], "gold": "V3 relabelled > A color"}
    d = diff(load_report(_write(tmp_path, "old", old)), load_report(_write(tmp_path, "new", new) / "eval.json"))
    ids = [r["id"] for r in old["parse"]["rows"]]
    assert {e["id"] for e in d["regressed"]} == {ids[i] for i in (4, 5, 6)}
    assert {e["id"] for e in d["fixed"]} == {ids[0], ids[1], old["perception"]["rows"][3]["id"]}
    assert [e["id"] for e in d["only_old"]] == [ids[-1]] and [e["id"] for e in d["only_new"]] == ["new-only"]
    assert [(e["id"], e["old_gold"]) for e in d["gold_changed"]] == [(ids[7], old["parse"]["rows"][7]["gold"])]
    assert d["still_wrong"] == 1 and d["compared"] == 39 + 20
    entry = next(e for e in d["regressed"] if e["id"] == ids[5])
    assert (entry["gold"], entry["old"], entry["new"]) == (old["parse"]["rows"][5]["gold"],) * 2 + ("no pattern",)
    assert d["counts"]["regressed"]["total"] == 3 and sum(d["counts"]["regressed"]["by_split"].values()) == 3


def test_the_cli_prints_json_and_exits_1_over_the_limit(tmp_path, capsys):
    old = _write(tmp_path, "old", report(wrong=set()))
    new = _write(tmp_path, "new", report(wrong={3, 8}))
    assert main(["eval", "diff", str(old), str(new), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["regressed"]) == 2 and out["fixed"] == [] and out["only_old"] == out["only_new"] == []
    assert main(["eval", "diff", str(old), str(new), "--max-regressed", "2"]) == 0
    assert "Regressed (right -> wrong): 2" in capsys.readouterr().out
    assert main(["eval", "diff", str(old), str(new), "--max-regressed", "1"]) == 1
    assert main(["eval", "diff", str(new), str(old), "--max-regressed", "0"]) == 0  # only fixes
    assert main(["eval", "diff", str(old), str(tmp_path / "missing")]) == 2
    half = _write(tmp_path, "half", report(wrong=set(), n=20))  # a candidate scored on half the questions
    assert main(["eval", "diff", str(old), str(half), "--max-regressed", "0"]) == 1
    assert main(["eval", "diff", str(old), str(half), "--max-regressed", "0", "--allow-missing"]) == 0


def test_a_report_that_cannot_be_compared_is_an_error(tmp_path):
    (tmp_path / "not.json").write_text("{")
    with pytest.raises(DataError, match="not JSON"):
        load_report(tmp_path / "not.json")
    (tmp_path / "other.json").write_text('{"a": 1}')
    with pytest.raises(DataError, match="not an `ecqa eval` report"):
        load_report(tmp_path / "other.json")
    old = report(wrong=set())
    del old["parse"]["rows"]
    (tmp_path / "old.json").write_text(json.dumps(old))
    with pytest.raises(DataError, match="no per-question rows"):
        load_report(tmp_path / "old.json")
