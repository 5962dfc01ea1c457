"""A report as JUnit XML (``ecqa eval --junit FILE``): one test case per question, so that a CI
system (GitHub Actions, GitLab, Jenkins) lists each failing question with its gold and answer.

One ``<testsuite>`` per task and split (``parse.human_test``, ``perception.test``); a case's
class name is the suite and family, its name the row's id; a wrong answer is a ``<failure>``
whose message is gold and answer. The counts are the report's: tests = questions scored,
failures = those not exactly right.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path
from typing import Any

from ecqa.io import atomic_write_text

# What XML 1.0 cannot hold in text or attributes (model output may have anything): shown as U+FFFD.
_NOT_XML = re.compile("[^\t\n\r\x20-\ud7ff\ue000-\ufffd\U00010000-\U0010ffff]")


def _x(text) -> str:
    return _NOT_XML.sub("\ufffd", str(text))


def _suites(result: dict[str, Any]) -> dict[str, list[tuple[str, str, str | None, str]]]:
    """suite name -> [(class name, case name, failure message or None, text of the failure)]"""
    suites: dict[str, list] = defaultdict(list)
    for row in (result.get("parse") or {}).get("rows", []):
        suite = f"parse.{row['split']}"
        failure = None
        if not row["exact"]:
            why = "mismatch" if row["valid"] else "invalid pattern"
            failure = f"{why}: gold {row['gold']!r}, answer {row['predicted']!r}"
        suites[suite].append((f"{suite}.{row['family']}", row["id"], failure, row["question"]))
    for row in (result.get("perception") or {}).get("rows", []):
        suite = f"perception.{row['split']}"
        failure = None if row["correct"] else f"gold {row['gold']!r}, answer {row['predicted']!r}"
        suites[suite].append((suite, row["id"], failure, f"{row['attribute']} of {row['object']}"))
    return suites


def junit_xml(result: dict[str, Any]) -> str:
    suites = _suites(result)
    total = sum(len(cases) for cases in suites.values())
    failed = sum(f is not None for cases in suites.values() for _, _, f, _ in cases)
    root = ET.Element("testsuites", name=_x(f"ecqa eval {result.get('model', '')}"), tests=str(total),
                      failures=str(failed), errors="0")
    for name in sorted(suites):
        cases = suites[name]
        suite = ET.SubElement(root, "testsuite", name=_x(name), tests=str(len(cases)),
                              failures=str(sum(f is not None for _, _, f, _ in cases)), errors="0", skipped="0")
        for classname, case_name, failure, text in cases:
            case = ET.SubElement(suite, "testcase", classname=_x(classname), name=_x(case_name))
            if failure is not None:
                ET.SubElement(case, "failure", message=_x(failure), type="wrong answer").text = _x(f"{text}\n{failure}")
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_junit(result: dict[str, Any], path: str | Path) -> Path:
    path = Path(path)
    atomic_write_text(path, junit_xml(result))
    return path
