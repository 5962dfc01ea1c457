"""The inference server: ``ecqa serve`` (or ``python -m ecqa.serving``).

    ecqa serve --config configs/serve/demo.yaml
    ecqa serve --config configs/serve/tiny.yaml --model /tmp/tiny.gguf --port 8001 n_threads=1
    ECQA_API_KEY=secret ecqa serve --config configs/serve/demo.yaml

Modules: ``settings`` (the dataclass and its loading), ``schemas`` (request and response
bodies), ``engine`` (llama.cpp, transformers, an OpenAI-compatible server; the parse and
perceive tasks), ``pool`` (the bounded queue and the worker threads), ``app`` (the app
factory and the routes), ``metrics``, ``errors``, ``bench`` (``ecqa bench serve``).
docs/serving.md describes the API. Heavy imports wait inside the functions.
"""

from __future__ import annotations

import argparse
import logging
import socket
import sys
from pathlib import Path

from ecqa.config import ConfigError
from ecqa.inference.hf import check_hf_model
from ecqa.serving.settings import load_settings


def add_serve_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    parser.add_argument("--config", help="configs/serve/NAME.yaml (defaults < this file < ECQA_* env < flags)")
    parser.add_argument("--model", help="the GGUF file (llama-cpp), model directory (transformers) or remote model name")
    parser.add_argument("--host", help="default 127.0.0.1")
    parser.add_argument("--port", type=int, help="default 8000")
    parser.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    parser.add_argument("override", nargs="*", help="setting overrides, key=value (n_threads=2 queue_size=4)")
    return parser


def serve_main(args: argparse.Namespace) -> int:
    """Load the settings, then run uvicorn until SIGINT/SIGTERM (requests in flight finish)."""

    import uvicorn

    from ecqa.serving.app import create_app

    try:
        settings = load_settings(args.config, getattr(args, "override", None) or (),
                                 model=args.model, host=args.host, port=args.port)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    problem = _startup_problem(settings)
    if problem:  # an expected failure is one line, before anything starts (not a lifespan traceback)
        print(f"error: {problem}", file=sys.stderr)
        return 2
    logging.basicConfig(level=args.log_level.upper(), format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    app = create_app(settings)

    class Server(uvicorn.Server):
        def handle_exit(self, sig, frame):
            app.state.ready = False  # /readyz says 503 at once, while the requests in flight finish
            super().handle_exit(sig, frame)
            # uvicorn raises the signal again after its graceful shutdown, so the process would
            # die of it (-15); a shutdown that finished its requests exits 0 instead.
            getattr(self, "_captured_signals", []).clear()

    config = uvicorn.Config(app, host=settings.host, port=settings.port, log_level=args.log_level,
                            timeout_graceful_shutdown=settings.shutdown_timeout_s, access_log=False)
    server = Server(config)
    try:
        server.run()
    except (FileNotFoundError, ValueError) as e:  # the model failed to load in the lifespan handler
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0 if server.started else 1


def _startup_problem(settings) -> str | None:
    """What would make the server fail to start, found before it starts: a model file that is
    missing or not a GGUF (a model directory that is not one, for engine=transformers), or a
    port another process holds."""

    from ecqa.inference.llama import check_gguf

    files = [("model", settings.model)] if settings.engine == "llama-cpp" else []
    files += [("LoRA adapter", settings.lora)] if settings.lora else []
    for what, name in files:
        try:
            check_gguf(name, what)
        except FileNotFoundError as e:
            return str(e)
    if settings.engine == "transformers":
        try:
            check_hf_model(Path(settings.model))
        except (FileNotFoundError, ConfigError) as e:
            return str(e)
    with socket.socket(socket.AF_INET6 if ":" in settings.host else socket.AF_INET) as s:
        try:
            s.bind((settings.host, settings.port))
        except OSError as e:
            return f"cannot listen on {settings.host}:{settings.port}: {e.strerror} (another server there? --port)"
    return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ecqa.serving", description="the ecqa inference server")
    return serve_main(add_serve_arguments(parser).parse_args(argv))
