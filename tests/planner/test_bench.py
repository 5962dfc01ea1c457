"""The e2e benchmark: a small real run, its outputs, its config, and the LLM judge over HTTP."""

from __future__ import annotations

import argparse
import json
import threading
from http.server import BaseHTTPRequestHandler, HTTPServer

import pytest
from conftest import REPO

from ecqa.config import ConfigError, load_config
from ecqa.planner.bench import (
    OFFLINE_JUDGE,
    E2EConfig,
    JudgeConfig,
    LLMJudge,
    add_bench_e2e_arguments,
    bench_e2e_main,
    run_e2e,
)


def test_shipped_config_loads_and_opens_with_its_command():
    path = REPO / "configs" / "bench" / "e2e.yaml"
    assert path.read_text().splitlines()[1].strip() == "#   ecqa bench e2e --config configs/bench/e2e.yaml"
    cfg = load_config(E2EConfig, path)
    assert cfg.planners == ["sequential", "one-step"] and cfg.judge.url is None


def test_unknown_keys_and_bad_values_are_errors(tmp_path):
    bad = tmp_path / "e2e.yaml"
    bad.write_text("planers: [sequential]\n")
    with pytest.raises(ConfigError, match="unknown key"):
        load_config(E2EConfig, bad)
    with pytest.raises(ConfigError, match="unknown planner"):
        load_config(E2EConfig, None, ["planners=[greedy]"])


def test_small_run_writes_json_png_and_ranks_the_planners(dataset_dir, tmp_path):
    cfg = E2EConfig(data=dataset_dir, limit=120, out=tmp_path / "out")
    out = run_e2e(cfg)
    seq, one = out["results"]["gold"]["sequential"], out["results"]["gold"]["one-step"]
    assert out["questions"] == 120 and out["judge"] == OFFLINE_JUDGE
    assert seq["overall"]["accuracy"] >= 95 and seq["overall"]["accuracy"] > one["overall"]["accuracy"] + 20
    # The offline judge maps a match to 5 and a miss to 1: LLM-Match equals accuracy.
    assert seq["overall"]["llm_match"] == seq["overall"]["accuracy"]
    assert one["overall"]["observations"] == 1.0 and seq["overall"]["moves"] > one["overall"]["moves"]
    assert sum(g["n"] for g in seq["groups"].values()) == 120
    written = json.loads((tmp_path / "out" / "e2e.json").read_text())
    assert written["results"] == out["results"]
    assert (tmp_path / "out" / "e2e.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_main_prints_the_table_and_fails_cleanly(dataset_dir, tmp_path, capsys):
    parser = add_bench_e2e_arguments(argparse.ArgumentParser())
    args = parser.parse_args(["--limit", "30", "--out", str(tmp_path), "--quiet", f"data={dataset_dir}"])
    assert bench_e2e_main(args) == 0
    text = capsys.readouterr().out
    assert "gold/sequential" in text and "gold/one-step" in text and "offline matcher" in text
    args = parser.parse_args(["--quiet", f"data={tmp_path / 'none'}"])
    assert bench_e2e_main(args) == 2
    assert "no such split" in capsys.readouterr().err


class _JSONHandler(BaseHTTPRequestHandler):
    def reply(self, status: int, obj) -> None:
        data = json.dumps(obj).encode()
        self.send_response(status)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def log_message(self, *args):
        pass


class _Judge(_JSONHandler):
    prompts: list[str] = []

    def do_POST(self):  # noqa: N802 - the http.server hook name
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        prompt = body["messages"][0]["content"]
        _Judge.prompts.append(prompt)
        mark = "5" if "Response: yes\n" in prompt.split("Your Turn:")[1] else "Your mark: 2"
        self.reply(200, {"choices": [{"message": {"content": mark}}]})


def test_llm_judge_over_an_openai_compatible_endpoint():
    server = HTTPServer(("127.0.0.1", 0), _Judge)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        judge = LLMJudge(JudgeConfig(url=f"http://127.0.0.1:{server.server_port}/v1", model="judge"))
        assert judge.score("Is the door open?", "yes", "yes") == 5
        assert judge.score("Is the door open?", "yes", "no") == 2
        assert "Question: Is the door open?\nAnswer: yes\nResponse: no" in _Judge.prompts[-1]
        assert "single integer between 1 and 5" in _Judge.prompts[-1]
    finally:
        server.shutdown()


class _FlakyJudge:
    """Fails on the calls listed in ``fail`` (a network error), gives 5 otherwise."""

    label = "flaky test judge"

    def __init__(self, fail):
        self.fail, self.calls = fail, 0

    def score(self, question, answer, prediction):
        self.calls += 1
        if self.fail(self.calls):
            raise ConnectionError("judge unreachable")
        return 5


def test_a_judge_error_is_counted_not_fatal(dataset_dir, tmp_path, monkeypatch):
    from ecqa.planner import bench

    monkeypatch.setattr(bench, "make_judge", lambda cfg: _FlakyJudge(lambda n: n % 3 == 0))
    out = run_e2e(E2EConfig(data=dataset_dir, limit=30, planners=["sequential"], out=tmp_path), write=False)
    seq = out["results"]["gold"]["sequential"]["overall"]
    assert seq["n"] == 30 and seq["judge_errors"] == 10 and seq["errors"] == 0
    assert seq["llm_match"] == round(100 * 20 / 30, 2)  # an unscored answer counts as a miss
    row = next(line for line in bench.format_table(out).splitlines() if line.startswith("gold/sequential"))
    assert "0+10j" in row and "errors" in bench.format_table(out).splitlines()[1]


def test_a_judge_that_is_down_aborts_the_run(dataset_dir, tmp_path, monkeypatch, capsys):
    from ecqa.planner import bench

    monkeypatch.setattr(bench, "make_judge", lambda cfg: _FlakyJudge(lambda n: n > 2))
    with pytest.raises(bench.BenchAborted, match="failed 10 times in a row"):
        run_e2e(E2EConfig(data=dataset_dir, limit=30, planners=["sequential"], out=tmp_path), write=False)
    args = add_bench_e2e_arguments(argparse.ArgumentParser()).parse_args(
        ["--limit", "30", "--out", str(tmp_path), "--quiet", f"data={dataset_dir}"])
    assert bench_e2e_main(args) == 2
    assert "the judge (flaky test judge) failed 10 times in a row" in capsys.readouterr().err


def test_a_server_that_is_down_aborts_the_run(dataset_dir, tmp_path, monkeypatch):
    from ecqa.client import ServerUnavailable
    from ecqa.planner import bench

    class Down:
        def parse(self, question):
            raise ServerUnavailable("connection refused")

        def perceive(self, attribute, object):
            raise ServerUnavailable("connection refused")

    monkeypatch.setattr(bench, "_parsers", lambda cfg, rows: {"server": Down()})
    cfg = E2EConfig(data=dataset_dir, limit=30, planners=["sequential"], out=tmp_path, server="http://127.0.0.1:9")
    with pytest.raises(bench.BenchAborted, match=r"ECQA server at http://127.0.0.1:9 failed 10 times in a row"):
        run_e2e(cfg, write=False)


class _KeyedModels(_JSONHandler):
    """GET /v1/models: 401 unless the bearer key is "k"."""

    def do_GET(self):  # noqa: N802 - the http.server hook name
        ok = self.headers.get("Authorization") == "Bearer k"
        self.reply(200 if ok else 401, {"data": []} if ok else {"error": {"code": "unauthorized", "message": "bad key"}})


def test_a_server_that_wants_a_key_says_to_set_it(monkeypatch):
    from ecqa.planner import bench

    server = HTTPServer(("127.0.0.1", 0), _KeyedModels)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    cfg = E2EConfig(server=f"http://127.0.0.1:{server.server_port}")
    try:
        monkeypatch.delenv("ECQA_API_KEY", raising=False)
        with pytest.raises(bench.BenchAborted, match="401.*; set ECQA_API_KEY to its key"):
            bench._parsers(cfg, [])
        monkeypatch.setenv("ECQA_API_KEY", "k")  # sent by the probe and by the parser
        parsers = bench._parsers(cfg, [])
        assert parsers["server"].models() == []
        parsers["server"].close()
    finally:
        server.shutdown()


def test_people_s_questions_run_in_homes_built_around_their_gold(tmp_path):
    """configs/bench/e2e-people.yaml on the dev splits: every question a home of its own, the gold
    pattern's answer there the right one, so the gold parser is right on all it keeps."""
    cfg = load_config(E2EConfig, REPO / "configs/bench/e2e-people.yaml",
                      ["splits=[human_dev,real_dev]", "limit=40", f"out={tmp_path}"])
    out = run_e2e(cfg)
    gold = out["results"]["gold"]["sequential"]
    assert out["questions"] + out["left_out"] == 40 and out["homes"] == out["questions"] >= 30
    assert gold["overall"]["accuracy"] == 100.0 and set(gold["groups"]) <= {"human_dev", "real_dev"}
    assert "human_dev" in bench_format(out)
    # a held-out split is scored only to report: none of its wrong answers is written out
    lost = E2EConfig(questions=cfg.questions, splits=["human_test"], limit=5, out=tmp_path / "held",
                     planners=["one-step"])
    held = run_e2e(lost)
    assert held["results"]["gold"]["one-step"]["overall"]["accuracy"] < 100 and held["wrong_examples"] == \
        {"gold/one-step": []}


def bench_format(out) -> str:
    from ecqa.planner.bench import format_table

    return format_table(out)


@pytest.mark.llama
def test_map_aware_choice_runs_beside_the_server_s_own_pattern(server, tmp_path):
    cfg = load_config(E2EConfig, REPO / "configs/bench/e2e-people.yaml",
                      ["splits=[human_dev]", "limit=8", f"out={tmp_path}", f"server={server.url}", "ask_below=1.0"])
    out = run_e2e(cfg)
    assert set(out["results"]) == {"gold", "server", "server+map"}
    plain, chosen = out["results"]["server"]["sequential"], out["results"]["server+map"]["sequential"]
    assert plain["overall"]["asked"] == 0 and plain["overall"]["n"] == chosen["overall"]["n"] == out["questions"]
    # ask_below 1.0: asked wherever two readings fit the map, answered from the gold
    assert 0 <= chosen["overall"]["asked"] <= 100 and chosen["overall"]["errors"] == 0
