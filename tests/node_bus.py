"""Node-test helpers shared by the per-vehicle node tests: parameter overrides, publish capture and an
in-memory FIFO bus (publish -> the subscribers' callbacks, in the order a lock-step run delivers them),
so nodes built in one rclpy Context can be chained without DDS.  Import: ``from node_bus import ...``."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable
from typing import Any

from rclpy.parameter import Parameter

from marine_msgs_py.node_base import published_message

__all__ = ["Bus", "capture", "overrides"]


def overrides(params: dict[str, Any]) -> list[Parameter]:
    """ROS parameters of a flat mapping (lists for sequences)."""
    return [Parameter(k, value=list(v) if isinstance(v, (list, tuple)) else v) for k, v in params.items()]


def capture(pub: Any) -> list[Any]:
    """Replace ``pub.publish`` by a capture; returns the list the published messages go to."""
    sent: list[Any] = []
    pub.publish = lambda msg: sent.append(published_message(pub, msg))
    return sent


class Bus:
    """In-memory topics: every publish is queued and delivered FIFO to the topic's callbacks."""

    def __init__(self) -> None:
        self.queue: deque[tuple[str, Any]] = deque()
        self.subscribers: dict[str, list[Callable[[Any], None]]] = {}
        self.log: dict[str, list[Any]] = {}

    def attach(self, pub: Any, topic: str) -> None:
        """Route ``pub``'s messages onto ``topic`` (logged per topic)."""
        def publish(msg: Any) -> None:
            msg = published_message(pub, msg)
            self.queue.append((topic, msg))
            self.log.setdefault(topic, []).append(msg)
        pub.publish = publish

    def subscribe(self, topic: str, callback: Callable[[Any], None]) -> None:
        """Deliver ``topic`` to ``callback``."""
        self.subscribers.setdefault(topic, []).append(callback)

    def pump(self, limit: int = 1_000_000) -> None:
        """Deliver until the queue is empty (at most ``limit`` messages: a loop that never settles fails)."""
        n = 0
        while self.queue:
            topic, msg = self.queue.popleft()
            for cb in self.subscribers.get(topic, []):
                cb(msg)
            n += 1
            assert n < limit
