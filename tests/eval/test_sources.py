"""`ecqa eval --server` and `--openai`: real servers on loopback, the exit codes of a CI job."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pytest
import yaml
from reports import REGRESSION
from serve_helpers import LlamaServer, Server

from ecqa.cli import main
from ecqa.io import dumps_jsonl, read_jsonl

pytestmark = [pytest.mark.llama, pytest.mark.slow]


@pytest.fixture
def questions(tmp_path):
    """A user's file in the minimal form: a few questions of every kind, no ids."""
    rows = read_jsonl(REGRESSION)[::56]
    path = tmp_path / "mine.jsonl"
    path.write_text(dumps_jsonl([{k: r[k] for k in ("question", "pattern", "perception", "family")} for r in rows]))
    return path


def _report(out) -> dict:
    return json.loads((out / "eval.json").read_text())


def _floors(tmp_path, name, floors) -> str:
    (tmp_path / name).write_text(yaml.safe_dump(floors))
    return str(tmp_path / name)


def test_a_running_server_is_judged_as_served(tiny_chat_gguf, questions, tmp_path, monkeypatch):
    with Server(tiny_chat_gguf, env={"ECQA_API_KEY": "s3cret"}) as server:
        args = ["eval", "--server", server.url, "--data", str(questions), "--quiet"]
        monkeypatch.delenv("ECQA_API_KEY", raising=False)
        assert main([*args, "--out", str(tmp_path / "nokey")]) == 2
        monkeypatch.setenv("ECQA_API_KEY", "wrong")
        assert main([*args, "--out", str(tmp_path / "wrong")]) == 2
        assert not (tmp_path / "nokey").exists() and not (tmp_path / "wrong").exists()  # nothing scored
        monkeypatch.setenv("ECQA_API_KEY", "s3cret")
        assert main([*args, "--out", str(tmp_path / "served"), "--junit", str(tmp_path / "served.xml")]) == 0
    served = _report(tmp_path / "served")
    assert served["model"] == tiny_chat_gguf.stem and served["meta"]["engine"].startswith("ecqa serve at")
    # the served answer and the evaluated answer are one function: the GGUF here, decoded as the server does
    assert main(["eval", "--model", str(tiny_chat_gguf), "--data", str(questions), "--grammar", "question",
                 "--readings", "all", "--threads", "1", "--quiet", "--out", str(tmp_path / "here")]) == 0
    here = _report(tmp_path / "here")
    assert served["predictions"] == here["predictions"]
    assert served["parse"]["n"] == len(read_jsonl(questions)) and served["parse"]["overall"]["valid"] == 1.0
    junit = ET.parse(tmp_path / "served.xml").getroot()
    n = served["parse"]["n"] + served["perception"]["n"]
    wrong = sum(not r["exact"] for r in served["parse"]["rows"]) + sum(not r["correct"] for r in served["perception"]["rows"])
    assert (int(junit.get("tests")), int(junit.get("failures"))) == (n, wrong)
    # the gate: floors at what was measured hold, one a point above does not, a bad key fails first
    exact = served["parse"]["overall"]["exact_match"]
    assert exact < 1  # random weights
    gguf_args = ["eval", "--model", str(tiny_chat_gguf), "--data", str(questions), "--grammar", "question",
                 "--threads", "1", "--quiet", "--out", str(tmp_path / "gated")]
    assert main([*gguf_args, "--floors", _floors(tmp_path, "ok.yaml", {"valid": 1.0, "exact_match": exact})]) == 0
    assert main([*gguf_args, "--floors", _floors(tmp_path, "high.yaml", {"exact_match": exact + 0.01})]) == 1
    assert main([*gguf_args, "--floors", _floors(tmp_path, "bad.yaml", {"exact_match.nosuch": 0.5})]) == 2
    # the server is gone: unreachable is a clear error
    assert main([*args, "--out", str(tmp_path / "gone")]) == 2


def test_an_openai_compatible_server_is_asked_as_the_openai_engine_asks(tiny_chat_gguf, questions, tmp_path):
    common = ["--data", str(questions), "--quiet"]
    with LlamaServer(tiny_chat_gguf, tmp_path / "llama-server.log") as upstream:
        assert main(["eval", "--openai", upstream.url, "--model", "tiny", "--chat-template", str(tiny_chat_gguf),
                     *common, "--out", str(tmp_path / "remote"),
                     "--floors", _floors(tmp_path, "f.yaml", {"valid": 1.0})]) == 0
        # the chat route: the server renders our messages with its own template
        assert main(["eval", "--openai", upstream.url, "--model", "tiny", *common, "--out", str(tmp_path / "chat"),
                     "--junit", str(tmp_path / "chat.xml")]) == 0
    remote = _report(tmp_path / "remote")
    assert remote["model"].startswith("tiny@127.0.0.1:") and remote["gate"]["passed"]
    assert main(["eval", "--model", str(tiny_chat_gguf), *common, "--grammar", "question", "--threads", "1",
                 "--out", str(tmp_path / "here")]) == 0
    assert remote["predictions"] == _report(tmp_path / "here")["predictions"]  # the same greedy answers
    chat = _report(tmp_path / "chat")
    assert chat["parse"]["n"] == remote["parse"]["n"] and (tmp_path / "chat.xml").exists()
    assert main(["eval", "--openai", upstream.url, "--model", "tiny", *common, "--out", str(tmp_path / "x")]) == 2
    assert main(["eval", "--openai", upstream.url, *common]) == 2  # no --model NAME
