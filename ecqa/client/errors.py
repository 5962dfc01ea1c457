"""One exception type per way a call can fail; all are ClientError."""

from __future__ import annotations


class ClientError(Exception):
    """Base class. ``status`` is the HTTP status (None when no response came), ``code`` the
    server's error code ("overloaded", "unparseable", ...)."""

    def __init__(self, message: str, status: int | None = None, code: str | None = None, detail=None):
        super().__init__(message)
        self.message, self.status, self.code, self.detail = message, status, code, detail


class ServerUnavailable(ClientError):
    """No connection, or 503 (overloaded, not ready) after every retry."""


class AuthError(ClientError):
    """401: the API key is missing or wrong."""


class InvalidRequest(ClientError):
    """422 for the request itself (too long, empty, wrong type) or 413."""


class ModelError(ClientError):
    """422 "unparseable": the model's answer was not a valid pattern; ``detail["output"]`` has it."""


class Timeout(ClientError):
    """The client's timeout or the server's deadline (504) passed."""


class ServerError(ClientError):
    """Any other status (500, 502, ...), or a response that is not what the API promises."""
