"""``ecqa bench serve`` end to end on the tiny GGUF: real servers, every run, the table and the JSON."""

from __future__ import annotations

import argparse
import json

import pytest

from ecqa.serving.bench import PEER, _summary, add_bench_serve_arguments, bench_serve, format_table


def test_a_runs_repeats_are_pooled():
    """Latencies pooled over the repeats (the p50 of all answers, not a mean of p50s), requests
    over the total wall time, and each repeat's own p50 kept."""
    first = {"concurrency": 1, "requests": 3, "latencies": [0.1, 0.3], "wall_s": 1.0, "draft_tokens": 0}
    second = {"concurrency": 1, "requests": 3, "latencies": [0.4, 0.45, 0.5], "wall_s": 2.0, "draft_tokens": 3}
    row = _summary([first, second])
    assert row["p50_ms"] == 400.0 and row["p50_ms_each_repeat"] == [200.0, 450.0]  # the mean of p50s: 325
    assert row["requests"] == 6 and row["ok"] == 5 and row["rps"] == 2.0
    assert row["draft_tokens_each_repeat"] == [0, 3]
    assert _summary([{**first, "latencies": []}])["p50_ms"] is None  # no answer, no latency


@pytest.mark.llama
@pytest.mark.slow
def test_bench_serve_measures_every_run_and_writes_json(tiny_chat_gguf, tmp_path):
    out, data = tmp_path / "serve.json", tmp_path / "questions.jsonl"
    # questions the random model answers with a valid pattern (test_server.py): latency is of answers only
    data.write_text("".join(json.dumps({"question": q}) + "\n" for q in
                            ["Where are my keys?", "Is the door open?", "Where is the cup?"]))
    args = add_bench_serve_arguments(argparse.ArgumentParser()).parse_args(
        ["--model", str(tiny_chat_gguf), "--config", "configs/serve/tiny.yaml", "--data", str(data),
         "--requests", "4", "--concurrency", "1,2", "--repeats", "2", "--parallel", "2", "--out", str(out)])
    result = bench_serve(args)
    assert json.loads(out.read_text()) == json.loads(json.dumps(result))
    runs = result["runs"]
    assert [r["concurrency"] for r in runs["llama-cpp"]] == [1, 2]
    assert [r["concurrency"] for r in runs["llama-cpp parallel 2"]] == [1, 2]  # the batched row, at each level
    assert {"llama-cpp prompt lookup on", "llama-cpp no prompt lookup", "llama-cpp no grammar",
            "llama-cpp no fast forward"} <= set(runs)
    # the peer: llama.cpp's own server on the same file, at the same levels (its answers are the
    # random model's under the free grammar: valid or not, the row is there)
    assert [r["concurrency"] for r in runs[PEER]] == [1, 2] and runs[PEER][0]["requests"] == 8
    for name, rows in runs.items():
        for r in rows:
            assert len(r["p50_ms_each_repeat"]) == 2, name
            if name in ("llama-cpp no grammar", PEER):  # the random model rambles, or its free-grammar answer stops
                # short of a pattern: not every request is an answer
                assert r["requests"] == 8 and (r["ok"] or r["p50_ms"] is None)
                continue
            assert r["ok"] == r["requests"] == 8 and 0 < r["p50_ms"] <= r["p95_ms"], name  # 4 requests, twice
    assert len(result["floor"]["p50_ms_each_repeat"]) == len(result["ratios_each_repeat"]) == 2
    assert runs["llama-cpp prompt lookup on"][0]["draft_tokens"] == 3  # the setting, not a timing
    assert runs["llama-cpp no prompt lookup"][0]["draft_tokens"] == 0
    assert runs["llama-cpp"][0]["draft_tokens"] in (0, 1, 2, 3)  # auto: what this host's passes chose
    assert result["floor"]["p50_ms"] > 0 and result["ratios"]["p50_c1_over_floor"] > 0
    ff = result["fast_forward"]
    # the tiny model's margins are wide: the same patterns with fast forward and without
    assert ff["questions"] == 4 and 0 < ff["forced_share"] < 1 and ff["same_patterns"] == 4
    assert 0 < ff["passes_per_answer"] <= ff["passes_per_answer_without"]
    assert set(ff["pass_ms"]) == {1, 2, 3, 4}
    assert {"p50_c1_over_peer", "rps_c2_over_peer", "rps_c2_parallel_over_peer",
            "p50_c1_over_no_fast_forward"} <= set(result["ratios"])
    assert "prompt lookup on" in format_table(result)
