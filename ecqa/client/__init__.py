"""The client of ``ecqa serve``: ``from ecqa.client import ECQAClient``.

Needs httpx and the core ecqa only (``pip install 'ecqa[client]'``); docs/serving.md has the API.
"""

from ecqa.client.client import AsyncECQAClient, ECQAClient, Scored
from ecqa.client.errors import (
    AuthError,
    ClientError,
    InvalidRequest,
    ModelError,
    ServerError,
    ServerUnavailable,
    Timeout,
)

__all__ = ["ECQAClient", "AsyncECQAClient", "Scored", "ClientError", "ServerUnavailable", "AuthError", "InvalidRequest",
           "ModelError", "Timeout", "ServerError"]
