"""The error the client raises for an error reply of the service."""

from __future__ import annotations


class MtlhrlError(RuntimeError):
    """An error reply of the service: HTTP status, error code and message."""

    def __init__(self, status: int, code: str, message: str):
        super().__init__(f"{code} (HTTP {status}): {message}")
        self.status, self.code, self.message = status, code, message
