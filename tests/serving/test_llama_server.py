"""The openai engine through a real `python -m llama_cpp.server` on loopback."""

from __future__ import annotations

import subprocess
import sys
import time

import httpx
import pytest
from serve_helpers import Server, free_port

from ecqa.pattern import parse

pytestmark = [pytest.mark.llama, pytest.mark.slow]
QUESTIONS = ["What color is the sofa in the living room?", "Where are my scissors?", "Is the door open?"]


def test_openai_engine_through_llama_cpp_server(tiny_chat_gguf, tmp_path):
    port = free_port()
    log = open(tmp_path / "llama-server.log", "w+")  # noqa: SIM115
    upstream = subprocess.Popen([sys.executable, "-m", "llama_cpp.server", "--model", str(tiny_chat_gguf),
                                 "--host", "127.0.0.1", "--port", str(port), "--n_threads", "1",
                                 "--n_threads_batch", "1", "--n_ctx", "512"], stdout=log, stderr=subprocess.STDOUT)
    try:
        t_end = time.monotonic() + 60
        while True:
            assert upstream.poll() is None and time.monotonic() < t_end, log.seek(0) or log.read()
            try:
                if httpx.get(f"http://127.0.0.1:{port}/v1/models", timeout=1).status_code == 200:
                    break
            except httpx.HTTPError:
                time.sleep(0.2)
        # the remote model's answer is the model's own: compare with the engine's levels=model
        with Server(tiny_chat_gguf, "max_tokens=24", "levels=model") as direct, \
                Server(tiny_chat_gguf, "engine=openai", f"base_url=http://127.0.0.1:{port}",
                       f"chat_template={tiny_chat_gguf}", "model_name=via-llama-server", "max_tokens=24") as proxied:
            for q in QUESTIONS:
                a = httpx.post(direct.url + "/v1/parse", json={"question": q}, timeout=60).json()
                b = httpx.post(proxied.url + "/v1/parse", json={"question": q}, timeout=60)
                assert b.status_code == 200, b.text
                b = b.json()
                assert b["model"] == "via-llama-server" and parse(b["pattern"])
                assert (b["pattern"], b["perception"]) == (a["pattern"], a["perception"]), q  # same greedy answer
            r = httpx.post(proxied.url + "/v1/perceive", json={"attribute": "material", "object": "table"}, timeout=60)
            assert r.status_code == 200 and r.json()["perception"] in ("remote", "close")
    finally:
        upstream.terminate()
        upstream.wait(30)
        log.close()
    with Server(tiny_chat_gguf, "engine=openai", f"base_url=http://127.0.0.1:{port}",
                f"chat_template={tiny_chat_gguf}") as gone:  # the upstream is down: a 502, not a 500
        r = httpx.post(gone.url + "/v1/parse", json={"question": "Where is it?"}, timeout=60)
        assert r.status_code == 502 and r.json()["error"]["code"] == "upstream_error"
