"""ECQAClient and AsyncECQAClient: the planner's side of ``ecqa serve``.

Light on purpose: httpx and ``ecqa.pattern`` (torch-free); never torch,
transformers or llama_cpp. Patterns come back as :class:`ecqa.pattern.Pattern` objects with
the perception class attached, rebuilt from the JSON form and checked by ``from_json``.

    client = ECQAClient("http://127.0.0.1:8000", api_key="...")
    p = client.parse("What color is the sofa in the living room?")
    p.to_text(), p.perception        # 'V2 living room > V3 sofa > A color', 'remote'
    client.parse_scored("Is the kettle on?").confidence   # 0.93: how likely the pattern is right

Retries: a 503 (overloaded or not ready) and a failed connection are retried up to ``retries``
times, waiting ``backoff * 2**attempt`` seconds (capped at ``max_backoff``), or the server's
Retry-After when it sends one. Nothing else is retried: a 422 will be a 422 again.
"""

from __future__ import annotations

import asyncio
import time
from dataclasses import dataclass
from typing import Any

import httpx

from ecqa.client.errors import (
    AuthError,
    ClientError,
    InvalidRequest,
    ModelError,
    ServerError,
    ServerUnavailable,
    Timeout,
)
from ecqa.pattern import Pattern, PatternError, from_json


@dataclass(frozen=True)
class Scored:
    """A pattern and the server's confidence that it is the right one (``/v1/parse``'s
    ``confidence``: calibrated where the served model has a calibration; None where the engine
    gives none); with ``n_best`` > 1 the next readings, each a Scored, most probable first."""

    pattern: Pattern
    confidence: float | None
    alternatives: tuple[Scored, ...] = ()


def _body(key: str, value, n_best: int) -> dict:
    # n_best only when asked: a server from before it would refuse the field (extra fields are a 422)
    return {key: value, **({"n_best": n_best} if n_best != 1 else {})}


class _Core:
    def __init__(self, base_url: str, api_key: str | None = None, timeout: float = 30.0, retries: int = 3,
                 backoff: float = 0.25, max_backoff: float = 8.0):
        self.base_url = base_url.rstrip("/")
        self.headers = {"Authorization": f"Bearer {api_key}"} if api_key else {}
        self.timeout, self.retries, self.backoff, self.max_backoff = timeout, retries, backoff, max_backoff

    def _wait(self, attempt: int, response: httpx.Response | None) -> float:
        if response is not None:
            try:
                return min(float(response.headers.get("retry-after", "")), self.max_backoff)
            except ValueError:
                pass
        return min(self.backoff * 2 ** attempt, self.max_backoff)

    @staticmethod
    def _retryable(response: httpx.Response) -> bool:
        return response.status_code == 503

    def _decide(self, attempt: int, response: httpx.Response | None, error: httpx.TransportError | None) -> dict | float:
        """The retry policy, one for both clients: after attempt ``attempt`` (from 0) gave
        ``response`` or ``error``, the call's result (a dict), or the seconds to wait before the
        next attempt; or it raises the call's error."""
        if isinstance(error, httpx.TimeoutException):  # the server may still be working on it
            raise Timeout(f"no answer within {self.timeout} s: {type(error).__name__}") from None
        if error is not None:  # refused, reset: the server may be restarting
            if attempt == self.retries:
                raise ServerUnavailable(f"cannot reach {self.base_url}: {type(error).__name__}: {error}") from None
            return self._wait(attempt, None)
        if not self._retryable(response) or attempt == self.retries:
            return self._result(response)
        return self._wait(attempt, response)

    @staticmethod
    def _result(response: httpx.Response) -> dict:
        try:
            body = response.json()
        except ValueError:
            body = None
        if response.status_code == 200 and isinstance(body, dict):
            return body
        err = body.get("error", {}) if isinstance(body, dict) and isinstance(body.get("error"), dict) else {}
        status, code = response.status_code, err.get("code")
        message = f"{status} {code or response.reason_phrase}: {err.get('message') or response.text[:200]}"
        kind = {401: AuthError, 413: InvalidRequest, 503: ServerUnavailable, 504: Timeout}.get(status)
        if status == 422:
            kind = ModelError if code == "unparseable" else InvalidRequest
        raise (kind or ServerError)(message, status=status, code=code, detail=err.get("detail"))

    @staticmethod
    def _pattern(item: dict) -> Scored:
        try:
            pattern = from_json(item["parsed"])
        except (KeyError, TypeError, PatternError) as e:
            raise ServerError(f"the server sent an invalid pattern: {e}") from None
        if pattern.to_text() != item.get("pattern"):
            raise ServerError(f"the server's text {item.get('pattern')!r} and JSON form disagree")
        conf = item.get("confidence")
        if conf is not None and not (isinstance(conf, (int, float)) and 0 <= conf <= 1):
            raise ServerError(f"the server's confidence {conf!r} is not a number in [0, 1]")
        alternatives = item.get("alternatives") or []
        if not isinstance(alternatives, list):
            raise ServerError(f"the server's alternatives {alternatives!r:.80} are not a list")
        return Scored(pattern, conf, tuple(_Core._pattern(a) for a in alternatives))

    @staticmethod
    def _patterns(body: dict) -> list[Scored | ClientError]:
        out: list[Scored | ClientError] = []
        for item in body["results"]:
            if item.get("error"):
                e = item["error"]
                out.append(ModelError(e.get("message", "unparseable"), status=422, code=e.get("code"),
                                      detail=e.get("detail")))
            else:
                out.append(_Core._pattern(item))
        return out

    @staticmethod
    def _plain(items: list[Scored | ClientError]) -> list[Pattern | ClientError]:
        return [item.pattern if isinstance(item, Scored) else item for item in items]


class ECQAClient(_Core):
    """Blocking client. Use as a context manager, or call close()."""

    def __init__(self, base_url: str, api_key: str | None = None, timeout: float = 30.0, retries: int = 3,
                 backoff: float = 0.25, max_backoff: float = 8.0, transport: httpx.BaseTransport | None = None):
        super().__init__(base_url, api_key, timeout, retries, backoff, max_backoff)
        self._http = httpx.Client(base_url=self.base_url, headers=self.headers, timeout=timeout, transport=transport)

    def _request(self, method: str, path: str, json: Any = None) -> dict:
        for attempt in range(self.retries + 1):
            try:
                response, error = self._http.request(method, path, json=json), None
            except httpx.TransportError as e:
                response, error = None, e
            step = self._decide(attempt, response, error)
            if isinstance(step, dict):
                return step
            time.sleep(step)
        raise AssertionError("not reached: the last attempt returns or raises")

    def parse(self, question: str) -> Pattern:
        return self.parse_scored(question).pattern

    def parse_scored(self, question: str, n_best: int = 1) -> Scored:
        """The pattern and the server's confidence in it; with ``n_best`` (up to 5) the next readings."""
        return self._pattern(self._request("POST", "/v1/parse", _body("question", question, n_best)))

    def parse_many(self, questions: list[str]) -> list[Pattern | ClientError]:
        """One batch request; an unparseable question gives a ModelError in its place, not an exception."""
        return self._plain(self.parse_many_scored(questions))

    def parse_many_scored(self, questions: list[str], n_best: int = 1) -> list[Scored | ClientError]:
        """:meth:`parse_many` with each pattern's confidence (and ``n_best``)."""
        return self._patterns(self._request("POST", "/v1/parse/batch", _body("questions", list(questions), n_best)))

    def perceive(self, attribute: str, object: str | None = None) -> str:  # noqa: A002 - the API's name
        return self._request("POST", "/v1/perceive", {"attribute": attribute, "object": object})["perception"]

    def models(self) -> list[dict]:
        return self._request("GET", "/v1/models")["data"]

    def ready(self) -> bool:
        try:
            return self._http.get("/readyz").status_code == 200
        except httpx.HTTPError:
            return False

    def close(self) -> None:
        self._http.close()

    def __enter__(self) -> ECQAClient:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class AsyncECQAClient(_Core):
    """The same methods, awaitable. Use as an async context manager, or await aclose()."""

    def __init__(self, base_url: str, api_key: str | None = None, timeout: float = 30.0, retries: int = 3,
                 backoff: float = 0.25, max_backoff: float = 8.0, transport: httpx.AsyncBaseTransport | None = None):
        super().__init__(base_url, api_key, timeout, retries, backoff, max_backoff)
        self._http = httpx.AsyncClient(base_url=self.base_url, headers=self.headers, timeout=timeout,
                                       transport=transport)

    async def _request(self, method: str, path: str, json: Any = None) -> dict:
        for attempt in range(self.retries + 1):
            try:
                response, error = await self._http.request(method, path, json=json), None
            except httpx.TransportError as e:
                response, error = None, e
            step = self._decide(attempt, response, error)
            if isinstance(step, dict):
                return step
            await asyncio.sleep(step)
        raise AssertionError("not reached: the last attempt returns or raises")

    async def parse(self, question: str) -> Pattern:
        return (await self.parse_scored(question)).pattern

    async def parse_scored(self, question: str, n_best: int = 1) -> Scored:
        return self._pattern(await self._request("POST", "/v1/parse", _body("question", question, n_best)))

    async def parse_many(self, questions: list[str]) -> list[Pattern | ClientError]:
        return self._plain(await self.parse_many_scored(questions))

    async def parse_many_scored(self, questions: list[str], n_best: int = 1) -> list[Scored | ClientError]:
        return self._patterns(await self._request("POST", "/v1/parse/batch",
                                                  _body("questions", list(questions), n_best)))

    async def perceive(self, attribute: str, object: str | None = None) -> str:  # noqa: A002
        return (await self._request("POST", "/v1/perceive", {"attribute": attribute, "object": object}))["perception"]

    async def models(self) -> list[dict]:
        return (await self._request("GET", "/v1/models"))["data"]

    async def ready(self) -> bool:
        try:
            return (await self._http.get("/readyz")).status_code == 200
        except httpx.HTTPError:
            return False

    async def aclose(self) -> None:
        await self._http.aclose()

    async def __aenter__(self) -> AsyncECQAClient:
        return self

    async def __aexit__(self, *exc) -> None:
        await self.aclose()
