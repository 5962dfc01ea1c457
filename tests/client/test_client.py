"""ECQAClient and AsyncECQAClient against a real server on loopback."""

from __future__ import annotations

import asyncio
import subprocess
import sys
import threading
import time

import pytest
from serve_helpers import Server, free_port  # tests/serving, on the path by conftest

from ecqa.client import (
    AsyncECQAClient,
    AuthError,
    ECQAClient,
    InvalidRequest,
    ModelError,
    ServerUnavailable,
    Timeout,
)
from ecqa.pattern import Pattern, parse

pytestmark = pytest.mark.llama


def test_the_client_is_light():
    """The planner installs ecqa[client]: importing the client must not pull in the engines."""
    code = ("import sys, ecqa.client; bad = {'torch', 'transformers', 'llama_cpp', 'fastapi', 'numpy'} & "
            "set(sys.modules); assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True)


@pytest.mark.slow
def test_sync_client(server):
    with ECQAClient(server.url) as c:
        p = c.parse("What color is the sofa in the living room?")
        assert isinstance(p, Pattern) and parse(p.to_text()) == parse(p.to_text())
        if p.target.__class__.__name__ == "Attribute":
            assert p.perception in ("remote", "close")
        many = c.parse_many(["Where are my keys?", "Is the door open?"])
        assert len(many) == 2 and all(isinstance(x, Pattern) for x in many)
        # the same patterns with how sure the server is of each
        scored = c.parse_many_scored(["Where are my keys?", "Is the door open?"])
        assert [s.pattern for s in scored] == many and all(0 < s.confidence <= 1 for s in scored)
        assert c.parse_scored("Where are my keys?") == scored[0]
        assert c.perceive("material", "table") in ("remote", "close")
        assert c.models()[0]["id"] == "tiny-chat" and c.ready()
        with pytest.raises(InvalidRequest, match="at most 512") as e:
            c.parse("x" * 513)
        assert e.value.status == 422 and e.value.code == "invalid_request"
        with pytest.raises(InvalidRequest):
            c.parse_many([])


def test_async_client(server):
    async def main():
        async with AsyncECQAClient(server.url) as c:
            ps = await asyncio.gather(*(c.parse(f"Where is the cup number {i}?") for i in range(8)))
            assert all(isinstance(p, Pattern) for p in ps)
            assert await c.perceive("color") in ("remote", "close")
            assert len(await c.parse_many(["Where?"] * 3)) == 3
            scored = await c.parse_scored("Where is the cup number 0?")
            assert scored.pattern == ps[0] and 0 < scored.confidence <= 1
            assert [s.pattern for s in await c.parse_many_scored(["Where?"] * 2)] == await c.parse_many(["Where?"] * 2)
            with pytest.raises(InvalidRequest):
                await c.parse("")
            return await c.ready()

    assert asyncio.run(main())


@pytest.mark.slow
def test_auth_and_model_errors(tiny_chat_gguf):
    with Server(tiny_chat_gguf, "max_tokens=3", env={"ECQA_API_KEY": "k"}) as s:
        with pytest.raises(AuthError):
            ECQAClient(s.url).parse("Where is it?")
        with pytest.raises(AuthError):
            ECQAClient(s.url, api_key="wrong").parse("Where is it?")
        c = ECQAClient(s.url, api_key="k")
        with pytest.raises(ModelError) as e:  # 3 tokens cannot hold a pattern
            c.parse("Where is it?")
        assert e.value.detail["incomplete"] and e.value.detail["finish_reason"] == "length"
        assert all(isinstance(x, ModelError) for x in c.parse_many(["Where is it?", "Is it red?"]))


def test_connection_errors_are_retried_then_reported():
    port = free_port()  # nothing listens
    c = ECQAClient(f"http://127.0.0.1:{port}", retries=2, backoff=0.05)
    t0 = time.monotonic()
    with pytest.raises(ServerUnavailable, match="cannot reach"):
        c.parse("Where is it?")
    assert time.monotonic() - t0 >= 0.05 + 0.1  # two backoffs: 0.05, 0.1


@pytest.mark.slow
def test_a_server_that_comes_up_late_is_waited_for(tiny_chat_gguf):
    """Connection refused, retried with backoff, until the server is up: then the answer."""
    port = free_port()
    box = {}

    def start():
        time.sleep(1.0)
        box["server"] = Server(tiny_chat_gguf, "--port", str(port))

    threading.Thread(target=start).start()
    try:
        p = ECQAClient(f"http://127.0.0.1:{port}", retries=12, backoff=0.25, max_backoff=1.0).parse("Where is it?")
        assert isinstance(p, Pattern)
    finally:
        while "server" not in box:
            time.sleep(0.1)
        box["server"].terminate()


@pytest.mark.slow
def test_503_is_retried_honouring_retry_after(tiny_chat_gguf):
    with Server(tiny_chat_gguf, "queue_size=1", "retry_after_s=1", "deadline_s=60") as s:
        busy = ECQAClient(s.url, retries=0)
        body = [f"Where is the cup number {i}?" for i in range(64)]
        threads = [threading.Thread(target=busy.parse_many, args=(body,)) for _ in range(2)]  # running + queued
        for t in threads:
            t.start()
        time.sleep(0.3)
        with pytest.raises(ServerUnavailable) as e:
            ECQAClient(s.url, retries=0).parse("Where is it?")
        assert e.value.status == 503 and e.value.code == "overloaded"
        t0 = time.monotonic()
        p = ECQAClient(s.url, retries=20).parse("Where is it?")  # waits out both batches
        assert isinstance(p, Pattern) and time.monotonic() - t0 >= 1.0
        for t in threads:
            t.join()


@pytest.mark.slow
def test_timeouts(tiny_chat_gguf):
    with Server(tiny_chat_gguf, "deadline_s=0.005") as s:  # 5 ms a question: the tiny model takes 12-20
        with pytest.raises(Timeout) as e:
            ECQAClient(s.url).parse_many([f"Where is the cup number {i}?" for i in range(64)])
        assert e.value.status == 504
        with pytest.raises(Timeout, match="no answer within"):
            ECQAClient(s.url, timeout=0.05).parse_many([f"Where is the cup number {i}?" for i in range(64)])
