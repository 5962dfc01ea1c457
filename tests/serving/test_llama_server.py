"""The openai engine through a real `python -m llama_cpp.server` on loopback."""

from __future__ import annotations

import httpx
import pytest
from serve_helpers import LlamaServer, Server

from ecqa.pattern import parse

pytestmark = [pytest.mark.llama, pytest.mark.slow]
QUESTIONS = ["What color is the sofa in the living room?", "Where are my scissors?", "Is the door open?"]


def test_openai_engine_through_llama_cpp_server(tiny_chat_gguf, tmp_path):
    with LlamaServer(tiny_chat_gguf, tmp_path / "llama-server.log") as upstream:
        # the remote model's answer is the model's own: compare with the engine's levels=model
        with Server(tiny_chat_gguf, "max_tokens=24", "levels=model") as direct, \
                Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}",
                       f"chat_template={tiny_chat_gguf}", "model_name=via-llama-server", "max_tokens=24") as proxied, \
                Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}", "max_tokens=24") as chat:
            for q in QUESTIONS:
                a = httpx.post(direct.url + "/v1/parse", json={"question": q}, timeout=60).json()
                b = httpx.post(proxied.url + "/v1/parse", json={"question": q}, timeout=60)
                assert b.status_code == 200, b.text
                b = b.json()
                assert b["model"] == "via-llama-server" and parse(b["pattern"])
                assert (b["pattern"], b["perception"]) == (a["pattern"], a["perception"]), q  # same greedy answer
                # no chat_template: the messages through /v1/chat/completions, the server's own template
                c = httpx.post(chat.url + "/v1/parse", json={"question": q}, timeout=60)
                assert c.status_code in (200, 422), c.text  # the answer is the model's; the grammar holds it
                if c.status_code == 200:
                    assert parse(c.json()["pattern"])
            r = httpx.post(proxied.url + "/v1/perceive", json={"attribute": "material", "object": "table"}, timeout=60)
            assert r.status_code == 200 and r.json()["perception"] in ("remote", "close")
    with Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}",
                f"chat_template={tiny_chat_gguf}") as gone:  # the upstream is down: a 502, not a 500
        r = httpx.post(gone.url + "/v1/parse", json={"question": "Where is it?"}, timeout=60)
        assert r.status_code == 502 and r.json()["error"]["code"] == "upstream_error"
