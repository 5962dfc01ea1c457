"""Every error leaves as ``{"error": {"code", "message", "detail"}}``; no stack trace ever does.

| status | code | when |
|---|---|---|
| 401 | unauthorized | an API key is set and the request lacks it |
| 413 | body_too_large | the body is over max_body_bytes |
| 422 | invalid_request | the body does not fit the schema or the limits |
| 422 | unparseable | the model's output is not a valid pattern (the text is in detail.output) |
| 502 | upstream_error | the openai engine's server failed |
| 503 | overloaded | the queue is full (Retry-After says when to try again) |
| 503 | not_ready | the model is not loaded yet, or the server is shutting down |
| 504 | deadline_exceeded | the request's deadline passed |
| 500 | internal | a bug; logged with its trace on the server, never sent |
"""

from __future__ import annotations

import logging

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

log = logging.getLogger("ecqa.serving")


class ApiError(Exception):
    def __init__(self, status: int, code: str, message: str, detail=None, headers: dict | None = None):
        super().__init__(message)
        self.status, self.code, self.message, self.detail, self.headers = status, code, message, detail, headers


def error_response(status: int, code: str, message: str, detail=None, headers=None) -> JSONResponse:
    return JSONResponse({"error": {"code": code, "message": message, "detail": detail}}, status_code=status,
                        headers=headers)


def _validation_detail(exc: RequestValidationError) -> list[dict]:
    # pydantic's errors echo the input; a 10 kB question should not come back 10 kB larger.
    return [{"loc": [str(x) for x in e.get("loc", ())], "msg": str(e.get("msg", ""))[:200], "type": e.get("type")}
            for e in exc.errors()[:10]]


def install_handlers(app: FastAPI) -> None:
    @app.exception_handler(ApiError)
    async def _api(request: Request, exc: ApiError):
        return error_response(exc.status, exc.code, exc.message, exc.detail, exc.headers)

    @app.exception_handler(RequestValidationError)
    async def _invalid(request: Request, exc: RequestValidationError):
        detail = _validation_detail(exc)
        first = detail[0] if detail else {"loc": [], "msg": "invalid request"}
        where = ".".join(x for x in first["loc"] if x != "body") or "body"
        return error_response(422, "invalid_request", f"{where}: {first['msg']}", detail)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException):
        code = {400: "bad_request", 404: "not_found", 405: "method_not_allowed"}.get(exc.status_code, "http_error")
        return error_response(exc.status_code, code, str(exc.detail), None, getattr(exc, "headers", None))

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception):
        log.exception("unhandled error on %s %s", request.method, request.url.path)
        return error_response(500, "internal", "internal server error (logged on the server)")
