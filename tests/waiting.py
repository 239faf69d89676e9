"""Deadline-based waits for tests: wait for an event, never for a fixed time.

``wait_until(predicate, timeout=..., what=...)`` returns the predicate's first truthy value as soon
as it appears and fails the test, naming what it waited for, when the deadline passes.  Between
checks it hands the time to ``spin`` (e.g. ``executor.spin_once``, so ROS callbacks run while
waiting) or, without one, polls every ``poll`` seconds.  Tests import it as
``from waiting import wait_until`` (pytest puts tests/ on ``sys.path``).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TypeVar

__all__ = ["wait_until"]

T = TypeVar("T")


def wait_until(predicate: Callable[[], T], *, timeout: float, what: str, poll: float = 0.02,
               spin: Callable[[float], object] | None = None) -> T:
    """The first truthy value of ``predicate()`` within ``timeout`` seconds; AssertionError naming ``what`` after.

    ``spin(seconds)`` runs between checks when given (it must return within about ``seconds``).
    """
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            msg = f"timed out after {timeout} s waiting for {what}"
            raise AssertionError(msg)
        if spin is not None:
            spin(min(poll, remaining))
        else:
            time.sleep(min(poll, remaining))
