"""A tiny GGUF that carries a chat template, and a real server process on loopback."""

from __future__ import annotations

import functools
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from conftest import REPO, write_tiny_qwen2_gguf

# Tokens the steered model prefers, by how much (Qwen2's byte-level BPE: "\u0120" is a space).
# Greedy decoding of random weights repeats one word forever; with these preferences it writes
# a short pattern under the grammar and then stops, and ties among equal preferences are broken
# by the random weights, so that different questions get different patterns.
PREFERENCES = {"<|im_end|>": 3.0, "\u0120>": 2.0, "\u0120A": 1.5, "\u0120V": 1.5, "\u0120?": 1.2,
               "\u0120x": 1.0, "\u0120red": 1.0, "\u0120cup": 1.0, "\u0120table": 1.0, "remote": 1.0,
               "close": 1.0, "V": 0.8, "1": 0.8, "2": 0.8, "3": 0.8, "4": 0.8}


def write_tiny_chat_gguf(path: Path, template_dir: Path, seed: int = 0, steer: bool = True) -> Path:
    """write_tiny_qwen2_gguf plus Qwen2's chat template (the engine needs one, as real exports have).

    ``steer``: every embedding gets a large first component (so that it dominates the final
    hidden state), larger for the PREFERENCES tokens: with tied embeddings their logits lead.
    conftest's writer takes no template, and rewriting its 151k-token file costs 20 s, so its
    GGUFWriter is swapped for one that adds the template and steers as it writes.
    """
    import json

    import gguf

    template = (template_dir / "chat_template.jinja").read_text()
    vocab = json.loads((template_dir / "tokenizer.json").read_text())
    ids = {**vocab["model"]["vocab"], **{t["content"]: t["id"] for t in vocab["added_tokens"]}}
    base = gguf.GGUFWriter

    class ChatWriter(base):
        def add_name(self, name):
            super().add_name(name)
            self.add_chat_template(template)

        def add_tensor(self, name, tensor, *args, **kwargs):
            if steer and name == "token_embd.weight":
                tensor = tensor.copy()
                tensor[:, 0] = 1.0
                for token, bonus in PREFERENCES.items():
                    tensor[ids[token], 0] = 1.0 + bonus
            super().add_tensor(name, tensor, *args, **kwargs)

    gguf.GGUFWriter = ChatWriter
    try:
        return write_tiny_qwen2_gguf(path, seed=seed)
    finally:
        gguf.GGUFWriter = base


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    """``python -m ecqa.serving`` in a subprocess: the real CLI path, the real HTTP stack."""

    def __init__(self, model: Path, *overrides: str, env: dict | None = None, config: Path | None = None):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        cmd = [sys.executable, "-m", "ecqa.serving", "--model", str(model), "--port", str(self.port),
               "--log-level", "warning", "n_threads=1", *overrides]
        if config:
            cmd[3:3] = ["--config", str(config)]
        full_env = {k: v for k, v in os.environ.items() if not k.startswith("ECQA_")}
        full_env.update(env or {})
        self.log = open(model.parent / f"server-{self.port}.log", "w+")  # noqa: SIM115
        self.proc = subprocess.Popen(cmd, cwd=REPO, env=full_env, stdout=self.log, stderr=subprocess.STDOUT)

    def wait_ready(self, timeout: float = 60.0) -> Server:
        t_end = time.monotonic() + timeout
        while time.monotonic() < t_end:
            if self.proc.poll() is not None:
                raise RuntimeError(f"server exited with {self.proc.returncode}:\n{self.output()}")
            try:
                if httpx.get(f"{self.url}/healthz", timeout=1).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.1)
        raise RuntimeError(f"server not up in {timeout} s:\n{self.output()}")

    def output(self) -> str:
        self.log.flush()
        self.log.seek(0)
        return self.log.read()

    def rss_kb(self) -> int:
        for line in Path(f"/proc/{self.proc.pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
        raise RuntimeError("no VmRSS")

    def terminate(self, timeout: float = 30.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        return self.proc.returncode

    def __enter__(self) -> Server:
        return self.wait_ready()

    def __exit__(self, *exc) -> None:
        self.terminate()


class LlamaServer:
    """llama-cpp-python's own OpenAI-compatible server (``python -m llama_cpp.server``) on loopback."""

    def __init__(self, model: Path, log: Path):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log = open(log, "w+")  # noqa: SIM115
        self.proc = subprocess.Popen([sys.executable, "-m", "llama_cpp.server", "--model", str(model),
                                      "--host", "127.0.0.1", "--port", str(self.port), "--n_threads", "1",
                                      "--n_threads_batch", "1", "--n_ctx", "512"],
                                     stdout=self.log, stderr=subprocess.STDOUT)

    def __enter__(self) -> LlamaServer:
        t_end = time.monotonic() + 60
        while True:
            if self.proc.poll() is not None or time.monotonic() > t_end:
                self.log.seek(0)
                raise RuntimeError(f"llama_cpp.server did not come up:\n{self.log.read()}")
            try:
                if httpx.get(f"{self.url}/v1/models", timeout=1).status_code == 200:
                    return self
            except httpx.HTTPError:
                time.sleep(0.2)

    def __exit__(self, *exc) -> None:
        self.proc.terminate()
        self.proc.wait(30)
        self.log.close()


# -- fixtures (imported by the test modules: a conftest.py here would shadow tests/conftest.py) --
@functools.cache
def _tiny_chat_gguf_once(base: Path, template_dir: Path) -> Path:
    # Each test module that imports the fixture gets its own copy of it: the cache makes the
    # file once per session all the same.
    (base / "serve").mkdir(exist_ok=True)
    return write_tiny_chat_gguf(base / "serve" / "tiny-chat.gguf", template_dir)


@pytest.fixture(scope="session")
def tiny_chat_gguf(tmp_path_factory, qwen2_tokenizer_dir) -> Path:
    return _tiny_chat_gguf_once(tmp_path_factory.getbasetemp(), qwen2_tokenizer_dir)


@pytest.fixture(scope="module")
def server(tiny_chat_gguf):
    """One server, auth off, for the route tests of a module."""
    with Server(tiny_chat_gguf, "max_tokens=24") as s:
        yield s
