"""The openai engine through a real `python -m llama_cpp.server` on loopback."""

from __future__ import annotations

import httpx
import pytest
from serve_helpers import LlamaServer, Server

from ecqa.pattern import parse

pytestmark = [pytest.mark.llama, pytest.mark.slow]
QUESTIONS = ["What color is the sofa in the living room?", "Where are my scissors?", "Is the door open?"]


def test_openai_engine_through_llama_cpp_server(tiny_chat_gguf, tmp_path):
    from llama_cpp import LlamaGrammar

    from ecqa.decoding.grammars import parse_grammar
    from ecqa.inference.llama import PERCEIVE_GBNF, LlamaModel
    from ecqa.prompts import parse_messages, perceive_messages

    # the remote model's answer is what llama.cpp's grammar sampler writes: compare with
    # llama-cpp-python's own completion of the same prompt under the same GBNF, in this process
    local = LlamaModel(tiny_chat_gguf, n_threads=1, readings="none")

    def sampled(messages, grammar, max_tokens):
        return local.llm.create_completion(
            local.prompt_tokens(messages), max_tokens=max_tokens, temperature=0.0, top_k=1, top_p=1.0, min_p=0.0,
            repeat_penalty=1.0, grammar=LlamaGrammar.from_string(grammar, verbose=False),
            stop=["<|im_end|>"])["choices"][0]["text"].strip()

    with LlamaServer(tiny_chat_gguf, tmp_path / "llama-server.log") as upstream:
        with Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}",
                    f"chat_template={tiny_chat_gguf}", "model_name=via-llama-server", "max_tokens=24") as proxied, \
                Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}", "max_tokens=24") as chat:
            for q in QUESTIONS:
                b = httpx.post(proxied.url + "/v1/parse", json={"question": q}, timeout=60)
                assert b.status_code == 200, b.text
                b = b.json()
                assert b["model"] == "via-llama-server" and parse(b["pattern"])
                assert b["pattern"] == sampled(parse_messages(q), parse_grammar(q, "question", local.known_words), 24), q
                if b["perception"] is not None:
                    p = parse(b["pattern"])
                    assert b["perception"] == sampled(perceive_messages(p.target.name, p.last_node.name), PERCEIVE_GBNF, 4)
                # no chat_template: the messages through /v1/chat/completions, the server's own template
                c = httpx.post(chat.url + "/v1/parse", json={"question": q}, timeout=60)
                assert c.status_code in (200, 422), c.text  # the answer is the model's; the grammar holds it
                if c.status_code == 200:
                    assert parse(c.json()["pattern"])
            r = httpx.post(proxied.url + "/v1/perceive", json={"attribute": "material", "object": "table"}, timeout=60)
            assert r.status_code == 200 and r.json()["perception"] in ("remote", "close")
    local.close()
    with Server(tiny_chat_gguf, "engine=openai", f"base_url={upstream.url}",
                f"chat_template={tiny_chat_gguf}") as gone:  # the upstream is down: a 502, not a 500
        r = httpx.post(gone.url + "/v1/parse", json={"question": "Where is it?"}, timeout=60)
        assert r.status_code == 502 and r.json()["error"]["code"] == "upstream_error"
