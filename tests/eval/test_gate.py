"""The accuracy gate: floors files checked before anything runs, and the verdict."""

from __future__ import annotations

import pytest
from reports import report, rows

from ecqa.eval.data import DataError
from ecqa.eval.gate import check_floors, format_gate, gate, load_floors, measured


@pytest.mark.parametrize(("text", "message"), [
    ("exact_match: 90\n", r"the floor 90 is not a number in \[0, 1\]"),
    ("exact_match: -0.1\n", r"not a number in \[0, 1\]"),
    ("exact_match: yes\n", r"not a number in \[0, 1\]"),
    ("- exact_match\n", "a mapping of metric to floor"),
    ("", "a mapping of metric to floor"),
    ("exact_match: [\n", "not a floors file"),
    ("exact_match: 0.1\nexact_match: 0.9\n", "not a floors file: .*duplicate key 'exact_match'"),
])
def test_a_bad_floors_file_is_an_error(tmp_path, text, message):
    f = tmp_path / "floors.yaml"
    f.write_text(text)
    with pytest.raises(DataError, match=message):
        load_floors(f)


def test_a_floors_file_gates_the_whole_question_set(tmp_path):
    from ecqa.cli import main

    (tmp_path / "f.yaml").write_text("exact_match: 0.5\n")
    assert main(["eval", "--model", "unused", "--limit", "5", "--floors", str(tmp_path / "f.yaml"), "--quiet"]) == 2


def test_floor_keys_are_checked_against_the_data():
    parse_rows, perc_rows = rows()
    split, family = parse_rows[0]["split"], parse_rows[0]["family"]
    check_floors({"exact_match": 0.5, f"exact_match.{split}": 0.5, f"step_f1.family.{family}": 0.5,
                  "valid": 1.0, "perception": 0.9, f"perception.{split}": 0.9}, parse_rows, perc_rows, "f")
    with pytest.raises(DataError, match=r"unknown metric 'exact_match.human_tset'.*did you mean"):
        check_floors({"exact_match.human_tset": 0.5}, parse_rows, perc_rows, "f")
    with pytest.raises(DataError, match="unknown metric 'accuracy'"):
        check_floors({"accuracy": 0.5}, parse_rows, perc_rows, "f")
    with pytest.raises(DataError, match="unknown metric 'perception'"):  # no perception rows, no perception floor
        check_floors({"perception": 0.5}, parse_rows, [], "f")


def test_the_verdict_names_every_floor_not_held():
    result = report(wrong={0, 1, 2, 3}, perc_wrong={0})  # 36 / 40 exact, 38 / 40 valid
    got = measured(result)
    assert got["exact_match"] == pytest.approx(0.9) and got["valid"] == pytest.approx(0.95)
    split = result["parse"]["rows"][0]["split"]
    assert got[f"exact_match.{split}"] == result["parse"]["by_split"][split]["exact_match"]
    held = gate(result, {"exact_match": 0.9, "valid": 0.95})  # a floor equal to the measure holds
    assert held["passed"] and format_gate(held) == "gate: all 2 floors hold"
    failed = gate(result, {"exact_match": 0.95, "valid": 0.9, "perception": 1.0})
    assert not failed["passed"]
    assert [r["metric"] for r in failed["floors"] if not r["passed"]] == ["exact_match", "perception"]
    table = format_gate(failed)
    assert "2 of 3 floors not held" in table and "exact_match" in table and " 90.0%" in table and "95.0%" in table
