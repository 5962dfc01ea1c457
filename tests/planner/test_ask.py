"""``ecqa ask`` as a function: --gold on a generated home, --json, and the errors."""

from __future__ import annotations

import argparse
import json
import socket

from planner_helpers import two_tables

from ecqa.io import read_jsonl
from ecqa.planner.ask import add_ask_arguments, ask_main


def _ask(argv: list[str]) -> int:
    return ask_main(add_ask_arguments(argparse.ArgumentParser()).parse_args(argv))


def test_ask_with_gold_on_a_generated_home(dataset_dir, capsys):
    rows = [r for r in read_jsonl(dataset_dir / "test.jsonl") if r["family"] == "multi_step"][:5]
    for r in rows:
        scene = str(dataset_dir / "homes" / f"{r['scene_id']}.json")
        assert _ask(["--scene", scene, "--gold", r["pattern"], r["question"]]) == 0
        text = capsys.readouterr().out
        assert text.splitlines()[0] == f"question: {r['question']}"
        assert text.rstrip().endswith(f"answer: {r['answer']}")
        assert _ask(["--scene", scene, "--gold", r["pattern"], "--json", r["question"]]) == 0
        trace = json.loads(capsys.readouterr().out)
        assert trace["answer"] == r["answer"] and trace["pattern"] == r["pattern"] and trace["steps"]


def test_ask_errors_exit_2(tmp_path, capsys):
    scene = tmp_path / "home.json"
    scene.write_text(json.dumps(two_tables()))
    assert _ask(["--scene", str(scene), "What?"]) == 2
    assert "--server URL" in capsys.readouterr().err
    assert _ask(["--scene", str(scene), "--gold", "V3 sofa >", "What?"]) == 2
    assert "error: column" in capsys.readouterr().err
    assert _ask(["--scene", str(tmp_path / "nope.json"), "--gold", "V3 sofa > A color", "What?"]) == 2
    assert "no such home file" in capsys.readouterr().err


def test_ask_with_a_server_that_is_down(tmp_path, capsys):
    scene = tmp_path / "home.json"
    scene.write_text(json.dumps(two_tables()))
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    url = f"http://127.0.0.1:{port}"
    assert _ask(["--scene", str(scene), "--server", url, "What color is the sofa?"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and url in err


def test_ask_takes_its_defaults_from_the_planner_and_checks_the_budget(capsys):
    import pytest

    from ecqa.planner.parsers import client_errors
    from ecqa.planner.plan import DEFAULT_BUDGET, PLANNERS
    from ecqa.planner.sim import DEFAULT_VISIBILITY

    parser = add_ask_arguments(argparse.ArgumentParser())
    args = parser.parse_args(["--scene", "x.json", "--gold", "V3 sofa > A color", "?"])
    assert (args.budget, args.visibility) == (DEFAULT_BUDGET, DEFAULT_VISIBILITY)
    assert set(parser._option_string_actions["--planner"].choices) == set(PLANNERS)
    with pytest.raises(SystemExit):
        parser.parse_args(["--scene", "x.json", "--budget", "0", "?"])
    assert "at least 1" in capsys.readouterr().err
    from ecqa.client import ClientError

    assert ClientError in client_errors() and ConnectionError in client_errors()
