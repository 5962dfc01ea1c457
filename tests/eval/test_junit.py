"""JUnit XML: one case per question, the report's counts."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from reports import report

from ecqa.eval.junit import write_junit


def test_the_junit_file_counts_what_the_report_counts(tmp_path):
    result = report(wrong={0, 1, 5}, perc_wrong={2})
    root = ET.parse(write_junit(result, tmp_path / "out" / "junit.xml")).getroot()
    parse, perc = result["parse"], result["perception"]
    wrong = parse["n"] - round(parse["overall"]["exact_match"] * parse["n"]) + \
        perc["n"] - round(perc["accuracy"] * perc["n"])
    assert int(root.get("tests")) == parse["n"] + perc["n"] == len(root.findall(".//testcase"))
    assert int(root.get("failures")) == wrong == 4 == len(root.findall(".//failure"))
    for suite in root.findall("testsuite"):
        assert int(suite.get("tests")) == len(suite.findall("testcase"))
        task, split = suite.get("name").split(".", 1)
        section = parse if task == "parse" else perc
        assert int(suite.get("tests")) == section["by_split"][split]["n"]
    failure = root.find(f".//testcase[@name='{parse['rows'][1]['id']}']/failure")
    assert failure.get("message") == f"invalid pattern: gold {parse['rows'][1]['gold']!r}, answer 'no pattern'"
    assert parse["rows"][1]["question"] in failure.text


def test_text_xml_cannot_hold_is_replaced_not_written(tmp_path):
    result = report(wrong={0})
    result["parse"]["rows"][0]["predicted"] = "V3 \x01\x1b[31mred\x00 > A color"
    result["parse"]["rows"][0]["question"] = "what's on the \x0ctable? \U0001f600"
    result["parse"]["rows"][0]["id"] = "q\x02"
    root = ET.parse(write_junit(result, tmp_path / "junit.xml")).getroot()  # parses: well-formed
    failure = root.find(".//failure")
    assert failure.text.startswith("what's on the \ufffdtable? \U0001f600")
    assert root.find(".//testcase[@name='q\ufffd']") is not None
