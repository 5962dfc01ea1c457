"""The HTTP API: an app factory, the routes, and the middleware that counts and limits.

    uvicorn --factory ecqa.serving.app:create_app      # settings from ECQA_* variables
    ecqa serve --config configs/serve/demo.yaml        # the usual way (ecqa.serving.serve_main)

The model is loaded in the lifespan handler and kept on ``app.state`` (with the settings, the
instance pool and the metrics); nothing lives in module globals, so two apps in one process
do not share a model.
"""

from __future__ import annotations

import asyncio
import hmac
import time
from contextlib import asynccontextmanager

from fastapi import APIRouter, Depends, FastAPI, Request
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import HTMLResponse, JSONResponse, PlainTextResponse, Response

from ecqa.serving.engine import (
    DeadlineExceeded,
    ModelOutputError,
    PromptTooLong,
    UpstreamError,
    load_engines,
    parse_question,
    perceive,
)
from ecqa.serving.errors import ApiError, error_response, install_handlers, log
from ecqa.serving.metrics import CONTENT_TYPE, Metrics
from ecqa.serving.pool import InstancePool, Overloaded
from ecqa.serving.schemas import (
    Alternative,
    BatchItem,
    BatchParseRequest,
    BatchParseResponse,
    ErrorResponse,
    ModelInfo,
    ModelList,
    ParseRequest,
    ParseResponse,
    PerceiveRequest,
    PerceiveResponse,
)
from ecqa.serving.settings import ServeSettings, load_settings

ROUTES = ("/v1/parse", "/v1/parse/batch", "/v1/perceive", "/v1/models", "/healthz", "/readyz", "/metrics",
          "/docs", "/openapi.json")
_ERRORS = {s: {"model": ErrorResponse} for s in (401, 422, 503, 504)}


# ---------------------------------------------------------------------------------------------
# Auth and limits
# ---------------------------------------------------------------------------------------------
def require_key(request: Request) -> None:
    key = request.app.state.settings.api_key
    if key is None:
        return
    scheme, _, token = request.headers.get("authorization", "").partition(" ")
    # compare_digest: the time taken says nothing about how much of the key was right.
    if scheme.lower() != "bearer" or not hmac.compare_digest(token.strip().encode(), key.encode()):
        raise ApiError(401, "unauthorized", "missing or wrong API key: send 'Authorization: Bearer KEY'",
                       headers={"WWW-Authenticate": "Bearer"})


def _utf8(text: str, where: str) -> str:
    try:
        text.encode("utf-8")  # JSON may carry lone surrogates ("\\ud800"), which no tokenizer takes
    except UnicodeEncodeError:
        raise ApiError(422, "invalid_request", f"{where}: not valid Unicode text (a lone surrogate)") from None
    return text


def _question(settings: ServeSettings, text: str, where: str) -> str:
    q = _utf8(text, where).strip()
    if not q:
        raise ApiError(422, "invalid_request", f"{where}: empty question")
    if len(q) > settings.max_question_chars:
        raise ApiError(422, "invalid_request", f"{where}: {len(q)} characters; at most {settings.max_question_chars}")
    return q


def _text_field(settings: ServeSettings, text: str | None, where: str, required: bool) -> str | None:
    if text is None or not text.strip():
        if required:
            raise ApiError(422, "invalid_request", f"{where}: empty")
        return None
    _utf8(text, where)
    if len(text.strip()) > settings.max_question_chars:
        raise ApiError(422, "invalid_request", f"{where}: longer than {settings.max_question_chars} characters")
    return text.strip()


class _Observe:
    """Pure ASGI middleware: refuses oversized bodies, and counts every request by route and status."""

    def __init__(self, app, metrics: Metrics, max_body: int):
        self.app, self.metrics, self.max_body = app, metrics, max_body

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        t0 = time.perf_counter()
        route = scope["path"] if scope["path"] in ROUTES else "other"  # random paths must not grow the labels
        status = {"code": 500}

        async def send_and_see(message):
            if message["type"] == "http.response.start":
                status["code"] = message["status"]
            await send(message)

        try:
            length = dict(scope["headers"]).get(b"content-length")
            if length is not None and (not length.isdigit() or int(length) > self.max_body):
                resp = error_response(413, "body_too_large", f"the body is over {self.max_body} bytes")
                return await resp(scope, receive, send_and_see)
            await self.app(scope, _limited(receive, self.max_body), send_and_see)
        finally:
            self.metrics.observe(scope["method"], route, status["code"], time.perf_counter() - t0)


def _limited(receive, limit: int):
    """A chunked body has no content-length: count it as it arrives."""
    seen = 0

    async def wrapped():
        nonlocal seen
        message = await receive()
        if message["type"] == "http.request":
            seen += len(message.get("body", b""))
            if seen > limit:
                raise ApiError(413, "body_too_large", f"the body is over {limit} bytes")
        return message

    return wrapped


# ---------------------------------------------------------------------------------------------
# Running a job on the model
# ---------------------------------------------------------------------------------------------
async def _run(request: Request, fn, deadline: float):
    """``fn(engine)`` on a model instance; the engine's failures become API errors."""
    state = request.app.state
    if not state.ready:
        raise ApiError(503, "not_ready", "the model is not loaded, or the server is shutting down",
                       headers={"Retry-After": str(state.settings.retry_after_s)})
    t_queued = time.perf_counter()
    started = {}

    def job(engine):
        started["t"] = time.perf_counter()
        return fn(engine)

    try:
        result = await state.pool.run(job, deadline)
    except Overloaded as e:
        raise ApiError(503, "overloaded", f"server busy: {e}; retry later",
                       headers={"Retry-After": str(state.settings.retry_after_s)}) from None
    except DeadlineExceeded as e:
        state.metrics.model_error("deadline_exceeded")
        raise ApiError(504, "deadline_exceeded", f"{e} (deadline {state.settings.deadline_s} s)") from None
    except PromptTooLong as e:
        raise ApiError(422, "invalid_request", str(e)) from None
    except ModelOutputError as e:
        state.metrics.model_error("unparseable")
        raise ApiError(422, "unparseable", str(e), {"output": e.output[:500], **e.detail}) from None
    except UpstreamError as e:
        state.metrics.model_error("upstream_error")
        raise ApiError(502, "upstream_error", str(e)) from None
    return result, (started.get("t", t_queued) - t_queued) * 1000


def _check_n_best(settings: ServeSettings, n_best: int) -> None:
    if n_best > 1 and settings.engine != "llama-cpp":
        raise ApiError(422, "invalid_request", f"n_best: {n_best}; alternatives come from the llama-cpp engine's "
                       f"decoding, and this server runs {settings.engine}")


def _alternatives(result) -> list[Alternative]:
    return [Alternative(pattern=p.to_text(), parsed=p.to_json(), perception=p.perception, confidence=c)
            for p, c in result.alternatives]


router = APIRouter(dependencies=[Depends(require_key)], responses=_ERRORS)


@router.post("/v1/parse", response_model=ParseResponse, summary="A question's standard pattern")
async def parse_route(body: ParseRequest, request: Request) -> ParseResponse:
    s: ServeSettings = request.app.state.settings
    t0 = time.perf_counter()
    question = _question(s, body.question, "question")
    _check_n_best(s, body.n_best)
    deadline = time.monotonic() + s.deadline_s
    result, queued = await _run(request, lambda e: parse_question(e, question, deadline, s.perception, body.n_best),
                                deadline)
    request.app.state.metrics.add_tokens(result.tokens.get("prompt", 0), result.tokens.get("generated", 0))
    request.app.state.metrics.observe_confidence(result.confidence)
    timing = {"queue": queued, **result.timing_ms, "total": (time.perf_counter() - t0) * 1000}
    return ParseResponse(pattern=result.pattern.to_text(), parsed=result.pattern.to_json(),
                         perception=result.pattern.perception, confidence=result.confidence,
                         alternatives=_alternatives(result), model=s.name,
                         timing_ms={k: round(v, 2) for k, v in timing.items()}, tokens=result.tokens)


@router.post("/v1/parse/batch", response_model=BatchParseResponse, summary="Patterns for up to max_batch questions")
async def parse_batch_route(body: BatchParseRequest, request: Request) -> BatchParseResponse:
    s: ServeSettings = request.app.state.settings
    t0 = time.perf_counter()
    if not body.questions:
        raise ApiError(422, "invalid_request", "questions: empty list")
    if len(body.questions) > s.max_batch:
        raise ApiError(422, "invalid_request", f"questions: {len(body.questions)} questions; at most {s.max_batch}")
    questions = [_question(s, q, f"questions[{i}]") for i, q in enumerate(body.questions)]
    _check_n_best(s, body.n_best)
    deadline = time.monotonic() + s.deadline_s * len(questions)  # the deadline is per question
    metrics = request.app.state.metrics

    def job(engine):
        items = []
        for q in questions:
            try:
                r = parse_question(engine, q, deadline, s.perception, body.n_best)
            except PromptTooLong as e:
                items.append(BatchItem(error={"code": "invalid_request", "message": str(e), "detail": None}))
                continue
            except ModelOutputError as e:
                metrics.model_error("unparseable")
                items.append(BatchItem(error={"code": "unparseable", "message": str(e),
                                              "detail": {"output": e.output[:500], **e.detail}}))
                continue
            metrics.add_tokens(r.tokens.get("prompt", 0), r.tokens.get("generated", 0))
            metrics.observe_confidence(r.confidence)
            items.append(BatchItem(pattern=r.pattern.to_text(), parsed=r.pattern.to_json(),
                                   perception=r.pattern.perception, confidence=r.confidence,
                                   alternatives=_alternatives(r)))
        return items

    items, queued = await _run(request, job, deadline)
    return BatchParseResponse(results=items, model=s.name, timing_ms={
        "queue": round(queued, 2), "total": round((time.perf_counter() - t0) * 1000, 2)})


@router.post("/v1/perceive", response_model=PerceiveResponse, summary="remote or close, for an attribute of an object")
async def perceive_route(body: PerceiveRequest, request: Request) -> PerceiveResponse:
    s: ServeSettings = request.app.state.settings
    t0 = time.perf_counter()
    attribute = _text_field(s, body.attribute, "attribute", required=True)
    obj = _text_field(s, body.object, "object", required=False)
    deadline = time.monotonic() + s.deadline_s
    (cls, gen), queued = await _run(request, lambda e: perceive(e, attribute, obj, deadline), deadline)
    request.app.state.metrics.add_tokens(gen.prompt_tokens, gen.completion_tokens)
    return PerceiveResponse(perception=cls, model=s.name, timing_ms={
        "queue": round(queued, 2), "perceive": round(gen.seconds * 1000, 2),
        "total": round((time.perf_counter() - t0) * 1000, 2)})


@router.get("/v1/models", response_model=ModelList)
async def models_route(request: Request) -> ModelList:
    s: ServeSettings = request.app.state.settings
    pool = request.app.state.pool
    engine = pool.engines[0] if pool is not None else None
    calibrated = getattr(engine, "calibration", None) is not None if s.engine == "llama-cpp" else None
    return ModelList(data=[ModelInfo(id=s.name, engine=s.engine, draft_tokens=getattr(engine, "draft_tokens", None),
                                     calibrated=calibrated, fast_forward=getattr(engine, "fast_forward", None))])


@router.get("/readyz", summary="200 when the model is loaded and the server is not shutting down")
async def readyz(request: Request):
    if not request.app.state.ready:
        return error_response(503, "not_ready", "the model is not loaded, or the server is shutting down")
    return {"status": "ready", "model": request.app.state.settings.name}


@router.get("/metrics", response_class=PlainTextResponse, summary="Prometheus text format")
async def metrics_route(request: Request):
    st = request.app.state
    return Response(st.metrics.render(st.pool, st.ready), media_type=CONTENT_TYPE)


@router.get("/openapi.json", include_in_schema=False)
async def openapi_route(request: Request):
    return JSONResponse(request.app.openapi())


@router.get("/docs", include_in_schema=False)
async def docs_route(request: Request) -> HTMLResponse:
    return get_swagger_ui_html(openapi_url="/openapi.json", title="ecqa API")


# ---------------------------------------------------------------------------------------------
# The factory
# ---------------------------------------------------------------------------------------------
@asynccontextmanager
async def lifespan(app: FastAPI):
    s: ServeSettings = app.state.settings
    engines = []
    try:
        for _ in range(s.instances):  # in a thread: loading a GGUF blocks for seconds
            engines.extend(await asyncio.to_thread(load_engines, s))
    except BaseException:
        for e in engines:
            e.close()
        raise
    app.state.pool = InstancePool(engines, s.queue_size)
    app.state.ready = True
    log.info("ecqa: %s loaded (%s, %d instance(s) x %d parallel, %d thread(s))", s.name, s.engine, s.instances,
             s.parallel, s.threads)
    if getattr(engines[0], "pass_ms", None) or getattr(engines[0], "fast_forward_ms", None):
        log.info("ecqa: %d draft token(s) per pass (ms per pass over n tokens here: %s), fast forward %s (%s)",
                 engines[0].draft_tokens, engines[0].pass_ms or "not timed", "on" if engines[0].fast_forward else "off",
                 engines[0].fast_forward_ms or "not timed")
    try:
        yield
    finally:
        app.state.ready = False
        await asyncio.to_thread(app.state.pool.close)  # waits for the work in flight


def create_app(settings: ServeSettings | None = None) -> FastAPI:
    settings = settings or load_settings()
    app = FastAPI(title="ecqa", version="1", lifespan=lifespan, docs_url=None, redoc_url=None, openapi_url=None,
                  description="Questions to standard patterns (PATTERNS.md) and attribute perception classes.")
    app.state.settings = settings
    app.state.metrics = Metrics()
    app.state.pool = None
    app.state.ready = False
    install_handlers(app)

    @app.get("/healthz", summary="200 while the process is up (no auth)")
    async def healthz():
        return {"status": "ok"}

    app.include_router(router)
    app.add_middleware(_Observe, metrics=app.state.metrics, max_body=settings.max_body_bytes)
    return app
