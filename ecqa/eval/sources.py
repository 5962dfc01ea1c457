"""Where the answers come from. Every source has a ``name`` and two calls, one per task:

    source.parse(questions, progress) -> list of pattern texts
    source.perceive([(attribute, object), ...], progress) -> list of class texts

and after ``parse``, ``confidences``: each answer's confidence (``ecqa.confidence``), or None
where the model gives none (transformers, an OpenAI-compatible server); a GGUF's also
``logprobs``, the raw scores ``ecqa calibrate`` fits on.

- :class:`ChatSource`: a model asked with our chat prompts (``ecqa.prompts``): anything with a
  ``name`` and ``generate(conversations, progress, task)``, that is ``ecqa.inference``'s
  ``LlamaModel`` (a GGUF) and ``HFGenerator`` (a HF directory), and :class:`OpenAIModel`.
- :class:`ServerSource`: a running ``ecqa serve``, through ``/v1/parse/batch`` and ``/v1/perceive``,
  so the model is judged exactly as served (its grammar, its engine, its quantization).
- :class:`OpenAIModel`: any OpenAI-compatible server (llama.cpp's, vLLM), asked as ``ecqa serve``'s
  ``openai`` engine asks it: our prompts, our grammar.

A source that cannot be reached, or refuses the key, raises :class:`SourceError` before anything
is scored (the CLI exits 2).
"""

from __future__ import annotations

import time
from urllib.parse import urlsplit

from ecqa.confidence import confidence
from ecqa.prompts import parse_messages, perceive_messages
from ecqa.serving.settings import ServeSettings

SERVER_BATCH = 16  # questions per /v1/parse/batch request: under every server's max_batch (default 64)


class SourceError(RuntimeError):
    """The model source failed: unreachable, wrong API key, or an answer the API does not promise."""


class ChatSource:
    """A model asked with our chat prompts: one conversation per question or pair."""

    def __init__(self, model):
        self.model, self.name = model, model.name
        self.confidences: list[float | None] | None = None
        self.logprobs: list[float | None] | None = None

    def parse(self, questions: list[str], progress=None) -> list[str]:
        out = self.model.generate([parse_messages(q) for q in questions], progress, task="parse")
        self.logprobs = getattr(self.model, "logprobs", None)  # llama.cpp's; calibrated as the server calibrates them
        if self.logprobs is not None:
            self.confidences = [confidence(lp, self.model.calibration) for lp in self.logprobs]
        return out

    def perceive(self, pairs: list[tuple[str, str | None]], progress=None) -> list[str]:
        return self.model.generate([perceive_messages(a, o) for a, o in pairs], progress, task="perceive")

    def close(self) -> None:
        close = getattr(self.model, "close", None)
        if close is not None:
            close()


class ServerSource:
    """A running ``ecqa serve`` at ``url``. ``api_key``: sent as the bearer key (``ECQA_API_KEY``)."""

    def __init__(self, url: str, api_key: str | None = None, timeout: float = 600.0):
        from ecqa.client import ClientError, ECQAClient

        self.url = url
        # retries=0 for the first call: an unreachable URL is an error now, not after backing off
        probe = ECQAClient(url, api_key=api_key, timeout=10.0, retries=0)
        try:
            models = probe.models()
        except ClientError as e:
            raise SourceError(f"--server {url}: {e.message}") from None
        finally:
            probe.close()
        if not isinstance(models, list) or not models or not isinstance(models[0], dict) or \
                not isinstance(models[0].get("id"), str):
            raise SourceError(f"--server {url}: /v1/models does not list a model as ecqa serve does: {models!r:.200}")
        self.name = models[0]["id"]
        self.engine = models[0].get("engine", "ecqa serve")
        self.client = ECQAClient(url, api_key=api_key, timeout=timeout)
        self.batch = SERVER_BATCH
        self.confidences: list[float | None] | None = None

    def parse(self, questions: list[str], progress=None) -> list[str]:
        from ecqa.client import ClientError, InvalidRequest

        out: list[str] = []
        confidences: list[float | None] = []
        while len(out) < len(questions):
            chunk = questions[len(out):len(out) + self.batch]
            try:
                items = self.client.parse_many_scored(chunk)
            except InvalidRequest as e:
                if "at most" in e.message and self.batch > 1:  # this server's max_batch is smaller
                    self.batch = max(1, self.batch // 2)
                    continue
                raise SourceError(f"--server {self.url}: /v1/parse/batch: {e.message}") from None
            except (ClientError, KeyError, TypeError) as e:
                raise SourceError(f"--server {self.url}: /v1/parse/batch: {getattr(e, 'message', repr(e))}") from None
            if len(items) != len(chunk):
                raise SourceError(f"--server {self.url}: /v1/parse/batch answered {len(items)} results "
                                  f"for {len(chunk)} questions")
            for question, item in zip(chunk, items):
                if not isinstance(item, ClientError):
                    out.append(item.pattern.to_text())
                    confidences.append(item.confidence)
                elif item.code == "unparseable":  # scored as what the model wrote (the server sends it back)
                    out.append(str((item.detail or {}).get("output", "")))
                    confidences.append(None)
                else:  # the question's fault, not the model's (too long for the context)
                    raise SourceError(f"--server {self.url}: the server refused {question[:60]!r}: {item.message}")
            if progress is not None:
                progress.update(len(chunk))
        self.confidences = confidences if any(c is not None for c in confidences) else None
        return out

    def perceive(self, pairs: list[tuple[str, str | None]], progress=None) -> list[str]:
        from ecqa.client import ClientError, ModelError

        out = []
        for attribute, obj in pairs:
            try:
                out.append(self.client.perceive(attribute, obj))
            except ModelError as e:  # not a class: scored as "other"
                out.append(str((e.detail or {}).get("output", "")))
            except ClientError as e:
                raise SourceError(f"--server {self.url}: /v1/perceive: {e.message}") from None
            if progress is not None:
                progress.update(1)
        return out

    def close(self) -> None:
        self.client.close()


class OpenAIModel:
    """An OpenAI-compatible server at ``url`` serving ``model``, asked by ``ecqa serve``'s openai
    engine (``ecqa.serving.engine.OpenAIEngine``): with ``chat_template`` (a GGUF) the prompt is
    rendered here and sent to /v1/completions, without it the messages go to /v1/chat/completions
    and the server applies its own template. ``api_key``: the upstream's (``OPENAI_API_KEY``)."""

    def __init__(self, url: str, model: str, chat_template: str | None = None, names: str = "question",
                 constraint: str = "grammar", api_key: str | None = None, timeout: float = 120.0):
        import httpx

        from ecqa.serving.engine import OpenAIEngine

        settings = ServeSettings(engine="openai", model=model, base_url=url, chat_template=chat_template,
                                 names=names, constraint=constraint, upstream_api_key=api_key,
                                 deadline_s=timeout, perception_cache=0)
        try:
            settings.validate()
        except ValueError as e:
            raise SourceError(f"--openai {url}: {e}") from None
        headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        try:
            r = httpx.get(url.rstrip("/") + "/v1/models", headers=headers, timeout=10.0)
        except (httpx.HTTPError, httpx.InvalidURL) as e:
            raise SourceError(f"--openai {url}: cannot reach it: {type(e).__name__}: {e}") from None
        if r.status_code != 200:
            raise SourceError(f"--openai {url}: /v1/models answered {r.status_code}: {r.text[:200]}")
        self.url, self.timeout = url, timeout
        self.engine = OpenAIEngine(settings)
        host = urlsplit(url).netloc or url
        self.name = f"{model}@{host}"

    def generate(self, conversations: list[list[dict]], progress=None, task: str = "parse") -> list[str]:
        from ecqa.serving.engine import DeadlineExceeded, UpstreamError

        out = []
        for messages in conversations:
            try:
                out.append(self.engine.complete(task, messages, time.monotonic() + self.timeout).text)
            except (UpstreamError, DeadlineExceeded) as e:
                raise SourceError(f"--openai {self.url}: {e}") from None
            if progress is not None:
                progress.update(1)
        return out

    def close(self) -> None:
        self.engine.close()
