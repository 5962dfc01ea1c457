"""`ecqa pattern check` and `ecqa pattern grammar`."""

import json
import re
import subprocess
import sys

from ecqa.pattern import gbnf, json_schema, regex


def ecqa(*args):
    return subprocess.run([sys.executable, "-m", "ecqa", *args], capture_output=True, text=True)


def test_check_valid_prints_json():
    done = ecqa("pattern", "check", "V2 living room > V3 table > V4 book (open) > A title")
    assert done.returncode == 0
    obj = json.loads(done.stdout)
    assert obj["steps"][2] == {"level": 4, "name": "book", "qualifiers": ["open"]}
    assert obj["target"] == {"kind": "attribute", "name": "title", "perception": None}


def test_check_invalid_says_where():
    done = ecqa("pattern", "check", "V3 table > V2 kitchen > A color")
    assert done.returncode == 1
    assert "column 12" in done.stderr and "rule 2" in done.stderr
    done = ecqa("pattern", "check", "--json", "V3 Table > A color")
    assert done.returncode == 1
    assert json.loads(done.stdout)["error"]["position"] == 3


def test_grammar_formats():
    assert ecqa("pattern", "grammar", "--format", "gbnf").stdout == gbnf()
    assert ecqa("pattern", "grammar", "--format", "regex").stdout.strip() == regex()
    re.compile(regex())
    assert json.loads(ecqa("pattern", "grammar", "--format", "json-schema").stdout) == json_schema()
