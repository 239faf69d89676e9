"""The project's error classes (one base class, as in ``rosbags.errors``)."""

from __future__ import annotations

__all__ = ["MarineError", "MessageRejected", "ParameterError"]


class MarineError(Exception):
    """Base class of every error raised by the project."""


class ParameterError(MarineError, ValueError):
    """A parameter is missing, of the wrong type or outside its allowed range.

    The message always names the parameter, its value and the rule it broke.
    """


class MessageRejected(MarineError, ValueError):
    """An incoming message is not usable (NaN/Inf, wrong size, wrong frame, stale stamp, ...)."""
