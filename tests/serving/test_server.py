"""The real server (python -m ecqa.serving, uvicorn on loopback) on a tiny GGUF: routes, auth,
limits, overload, deadlines and graceful shutdown."""

from __future__ import annotations

import json
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import pytest
from serve_helpers import Server

from ecqa.pattern import from_json, parse

pytestmark = pytest.mark.llama


def _post(url, path, body, **kw):
    return httpx.post(url + path, json=body, timeout=kw.pop("timeout", 30), **kw)


@pytest.mark.slow
def test_parse_returns_a_valid_pattern_with_perception(server):
    r = _post(server.url, "/v1/parse", {"question": "  What color is the sofa in the living room?  "})
    assert r.status_code == 200, r.text
    body = r.json()
    pattern = parse(body["pattern"])
    assert from_json(body["parsed"]).to_text() == body["pattern"]
    assert body["model"] == "tiny-chat"
    assert set(body["timing_ms"]) >= {"queue", "parse", "total"} and body["tokens"]["generated"] > 0
    if pattern.target.__class__.__name__ == "Attribute":
        assert body["perception"] in ("remote", "close") and body["parsed"]["target"]["perception"] == body["perception"]
        assert "perceive" in body["timing_ms"]
    else:
        assert body["perception"] is None


def test_batch_perceive_models_health(server):
    r = _post(server.url, "/v1/parse/batch", {"questions": ["Where are my keys?", "Is the door open?"]})
    assert r.status_code == 200, r.text
    results = r.json()["results"]
    assert len(results) == 2 and all(parse(x["pattern"]) for x in results)
    single = _post(server.url, "/v1/parse", {"question": "Where are my keys?"}).json()
    assert results[0]["pattern"] == single["pattern"]  # a batch answers as single requests do
    # and as sure of it; no calibration beside the file: the raw probability of its choices
    assert results[0]["confidence"] == single["confidence"] and 0 < single["confidence"] <= 1
    assert single["alternatives"] == [] and results[0]["alternatives"] == []
    # the next readings on request, each a valid pattern with its confidence, in a batch as alone
    many = _post(server.url, "/v1/parse", {"question": "Is the laptop on the desk closed?", "n_best": 4}).json()
    assert many["alternatives"] and len(many["alternatives"]) <= 3
    assert all(parse(a["pattern"]).to_text() == a["pattern"] != many["pattern"] and 0 <= a["confidence"] <= 1
               for a in many["alternatives"])
    batch = _post(server.url, "/v1/parse/batch", {"questions": ["Is the laptop on the desk closed?"], "n_best": 4})
    assert batch.json()["results"][0]["alternatives"] == many["alternatives"]

    r = _post(server.url, "/v1/perceive", {"attribute": "material", "object": "table"})
    assert r.status_code == 200 and r.json()["perception"] in ("remote", "close")
    assert _post(server.url, "/v1/perceive", {"attribute": "color"}).status_code == 200

    model = httpx.get(server.url + "/v1/models").json()["data"][0]
    assert model.pop("draft_tokens") in (0, 1, 2, 3)  # prompt_lookup auto: what this host's timing chose
    assert model.pop("fast_forward") in (True, False)  # fast_forward auto: the same
    assert model == {"id": "tiny-chat", "object": "model", "engine": "llama-cpp", "owned_by": "ecqa",
                     "calibrated": False}
    assert httpx.get(server.url + "/healthz").json() == {"status": "ok"}
    assert httpx.get(server.url + "/readyz").json()["status"] == "ready"
    assert "swagger" in httpx.get(server.url + "/docs").text.lower()
    spec = httpx.get(server.url + "/openapi.json").json()
    assert {"/v1/parse", "/v1/parse/batch", "/v1/perceive", "/v1/models"} <= set(spec["paths"])

    from prometheus_client.parser import text_string_to_metric_families

    samples = {(s.name, tuple(sorted(s.labels.items()))): s.value
               for family in text_string_to_metric_families(httpx.get(server.url + "/metrics").text)
               for s in family.samples}
    assert samples[("ecqa_requests_total", (("method", "POST"), ("route", "/v1/parse"), ("status", "200")))] >= 1
    assert samples[("ecqa_request_duration_seconds_bucket", (("le", "+Inf"), ("route", "/v1/parse")))] >= 1
    assert samples[("ecqa_queue_depth", ())] == 0 and samples[("ecqa_ready", ())] == 1
    assert samples[("ecqa_tokens_total", (("kind", "generated"),))] > 0
    # every pattern served has its confidence counted: the three of this test at least
    assert samples[("ecqa_parse_confidence_count", ())] >= 3
    from ecqa.readings import NAMES  # the fixes of the readings, each present from the start

    assert {n: samples[("ecqa_answer_fixes", (("reading", n),))] >= 0 for n in NAMES} == dict.fromkeys(NAMES, True)


@pytest.mark.parametrize("path, body, status, message", [
    ("/v1/parse", {"question": "x" * 513}, 422, "at most 512"),
    ("/v1/parse", {"question": ""}, 422, "empty"),
    ("/v1/parse", {"question": " \n\t "}, 422, "empty"),
    ("/v1/parse", {"question": 3}, 422, "question"),
    ("/v1/parse", {"question": None}, 422, "question"),
    ("/v1/parse", {"questions": "x"}, 422, ""),
    ("/v1/parse", ["What?"], 422, ""),
    ("/v1/parse/batch", {"questions": ["Where is it?"] * 65}, 422, "at most 64"),
    ("/v1/parse/batch", {"questions": []}, 422, "empty"),
    ("/v1/parse/batch", {"questions": ["ok?", ""]}, 422, "questions[1]"),
    ("/v1/parse", {"question": "Where?", "n_best": 6}, 422, "n_best"),
    ("/v1/parse", {"question": "Where?", "n_best": 0}, 422, "n_best"),
    ("/v1/parse/batch", {"questions": ["Where?"], "n_best": "3"}, 422, "n_best"),
    ("/v1/perceive", {"attribute": ""}, 422, "attribute"),
    ("/v1/perceive", {"attribute": "color", "object": 7}, 422, "object"),
])
def test_limits(server, path, body, status, message):
    r = _post(server.url, path, body)
    assert r.status_code == status, r.text
    err = r.json()["error"]
    assert err["code"] == "invalid_request" and message in err["message"]
    assert "Traceback" not in r.text and len(r.content) < 3000  # the 10 kB input is not echoed


def test_a_question_whose_prompt_overflows_the_context_is_invalid_not_unparseable(server):
    long = "\U0001f9ea\u0327" * 256  # 512 characters, over 512 tokens (test_engine.py checks the count)
    r = _post(server.url, "/v1/parse", {"question": long})
    assert r.status_code == 422 and r.json()["error"]["code"] == "invalid_request", r.text
    assert "n_ctx" in r.json()["error"]["message"]
    r = _post(server.url, "/v1/parse/batch", {"questions": [long, "Where are my keys?"]})
    assert r.status_code == 200
    first, second = r.json()["results"]
    assert first["error"]["code"] == "invalid_request" and second["pattern"]


@pytest.mark.slow
def test_limits_at_the_edge_and_odd_bodies(server):
    assert _post(server.url, "/v1/parse", {"question": "x" * 512}).status_code in (200, 422)
    r = _post(server.url, "/v1/parse", {"question": "x" * 512})
    assert r.status_code == 200 or r.json()["error"]["code"] == "unparseable"
    assert len(_post(server.url, "/v1/parse/batch", {"questions": ["Where?"] * 64}).json()["results"]) == 64
    r = httpx.post(server.url + "/v1/parse", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422
    r = httpx.post(server.url + "/v1/parse", content=json.dumps({"question": "x" * 70000}))
    assert r.status_code == 413 and r.json()["error"]["code"] == "body_too_large"
    assert httpx.get(server.url + "/nope").json()["error"]["code"] == "not_found"
    assert httpx.get(server.url + "/v1/parse").status_code == 405


@pytest.mark.slow
def test_api_key(tiny_chat_gguf):
    with Server(tiny_chat_gguf, env={"ECQA_API_KEY": "s3cret"}) as s:
        q = {"question": "Where is the cup?"}
        assert _post(s.url, "/v1/parse", q).status_code == 401
        assert _post(s.url, "/v1/parse", q, headers={"Authorization": "Bearer wrong"}).status_code == 401
        assert _post(s.url, "/v1/parse", q, headers={"Authorization": "Basic s3cret"}).status_code == 401
        assert _post(s.url, "/v1/parse", q, headers={"Authorization": "Bearer s3cret"}).status_code == 200
        r = httpx.get(s.url + "/metrics")
        assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer"
        for path in ("/v1/models", "/readyz", "/docs", "/openapi.json"):
            assert httpx.get(s.url + path).status_code == 401, path
            assert httpx.get(s.url + path, headers={"Authorization": "Bearer s3cret"}).status_code == 200, path
        assert httpx.get(s.url + "/healthz").status_code == 200  # the one open route


@pytest.mark.slow
def test_overload_gives_503_with_retry_after(tiny_chat_gguf):
    """One instance, one waiting slot: of many concurrent slow requests most are refused at once."""
    with Server(tiny_chat_gguf, "queue_size=1", "retry_after_s=2", "deadline_s=30") as s:
        body = {"questions": [f"Where is the cup number {i}?" for i in range(16)]}
        with ThreadPoolExecutor(12) as pool:
            rs = list(pool.map(lambda _: _post(s.url, "/v1/parse/batch", body, timeout=120), range(12)))
        codes = sorted(r.status_code for r in rs)
        assert set(codes) == {200, 503} and codes.count(200) >= 2 and codes.count(503) >= 5, codes
        refused = next(r for r in rs if r.status_code == 503)
        assert refused.headers["retry-after"] == "2" and refused.json()["error"]["code"] == "overloaded"
        assert _post(s.url, "/v1/parse", {"question": "Where is it?"}).status_code == 200  # and it recovers
        assert "ecqa_queue_depth 0" in httpx.get(s.url + "/metrics").text


@pytest.mark.slow
def test_deadline(tiny_chat_gguf):
    """A batch longer than its deadline (5 ms a question: the tiny model takes 12-20 here) is cut
    off with a 504, and so is a request that waits for the busy instance longer than its own 5 ms."""
    with Server(tiny_chat_gguf, "deadline_s=0.005") as s:
        body = {"questions": [f"Where is the cup number {i}?" for i in range(64)]}
        with ThreadPoolExecutor(2) as pool:
            batch = pool.submit(_post, s.url, "/v1/parse/batch", body)
            time.sleep(0.1)  # the batch holds the instance for its 320 ms
            single = _post(s.url, "/v1/parse", {"question": "What color is the vase?"})
            batch = batch.result()
        for r in (batch, single):
            assert r.status_code == 504 and r.json()["error"]["code"] == "deadline_exceeded", r.text
        assert "waited for a model instance" in single.json()["error"]["message"]
        assert 'ecqa_model_errors_total{code="deadline_exceeded"} 2' in httpx.get(s.url + "/metrics").text


@pytest.mark.slow
def test_graceful_shutdown_finishes_the_request_in_flight(tiny_chat_gguf):
    s = Server(tiny_chat_gguf, "deadline_s=30").wait_ready()
    body = {"questions": [f"Where is the cup number {i}?" for i in range(64)]}
    out = {}

    def call():
        out["r"] = _post(s.url, "/v1/parse/batch", body, timeout=120)

    t = threading.Thread(target=call)
    t.start()
    deadline = time.monotonic() + 10
    while "ecqa_in_flight 1" not in httpx.get(s.url + "/metrics").text:  # wait until it is in the model
        assert time.monotonic() < deadline
        time.sleep(0.02)
    t_term = time.monotonic()
    rc = s.terminate()
    t.join()
    assert out["r"].status_code == 200 and len(out["r"].json()["results"]) == 64
    assert rc == 0 and time.monotonic() - t_term > 0.1
    with pytest.raises(httpx.ConnectError):
        httpx.get(s.url + "/healthz")


def test_a_missing_model_fails_fast(tmp_path):
    s = Server(tmp_path / "missing.gguf")
    assert s.proc.wait(30) == 2
    assert "no such GGUF file" in s.output()
    s.terminate()


def test_a_file_that_is_not_a_gguf_and_a_port_in_use_are_one_error_line(tmp_path, server):
    (tmp_path / "notes.gguf").write_text("not a model")
    s = Server(tmp_path / "notes.gguf")
    assert s.proc.wait(30) == 2
    assert s.output().strip().splitlines() == [f"error: {tmp_path / 'notes.gguf'}: not a GGUF file (it does not "
                                               "start with 'GGUF'); `ecqa export` writes one"]
    s.terminate()
    held = Server(Path(server.proc.args[server.proc.args.index("--model") + 1]), "--port", str(server.port))
    assert held.proc.wait(30) == 2
    out = held.output().strip().splitlines()
    assert len(out) == 1 and out[0].startswith(f"error: cannot listen on 127.0.0.1:{server.port}"), out
    held.terminate()


@pytest.mark.slow
def test_parallel_decoding_answers_concurrent_requests_as_one_at_a_time(tiny_chat_gguf):
    """``parallel=4``: the requests in flight are decoded together, one pass over all of them,
    and each gets the answer a one-at-a-time server gives it, up to the rounding of a batched
    pass. Both decode without drafts: with ``prompt_lookup: auto`` the one-at-a-time server
    drafts where that pays (the AVX-512 hosts), and a pass over a draft runs other kernels."""
    questions = [f"Where is the {x}?" for x in ("cup", "red book", "laptop", "remote", "mug", "towel")] + \
        ["What color is the sofa in the living room?", "Is the door open?", "How many chairs are in the kitchen?"]
    with Server(tiny_chat_gguf, "max_tokens=24", "prompt_lookup=false") as alone:
        want = {q: _post(alone.url, "/v1/parse", {"question": q}).json() for q in questions}
    with Server(tiny_chat_gguf, "max_tokens=24", "prompt_lookup=false", "parallel=4") as s:
        with ThreadPoolExecutor(8) as pool:
            got = list(pool.map(lambda q: _post(s.url, "/v1/parse", {"question": q}), questions * 2))
        assert all(r.status_code == 200 for r in got), [r.text for r in got if r.status_code != 200]
        differ = [(q, r.json()["pattern"], want[q]["pattern"]) for q, r in zip(questions * 2, got)
                  if (r.json()["pattern"], r.json()["perception"]) != (want[q]["pattern"], want[q]["perception"])]
        # A pass over several sequences runs other kernels than a pass over one, and their rounding
        # flips the near ties of a random model: "Is the door open?" is V2 alone and V2 or V3
        # batched (2 of 72 answers here). A mix-up of sequences or of replies changes most answers.
        assert len(differ) <= 2, differ
        assert "ecqa_instances 4" in httpx.get(s.url + "/metrics").text  # one model, four decoders
