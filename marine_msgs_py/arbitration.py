"""Command arbitration: which publisher a command input takes its messages from (no rclpy in here).

SROS2 is not part of the ROS wheels this project runs on, so any node of the ROS domain could drive the
vehicle by publishing on a command topic.  A node's *command inputs* (docs/FAULTS.md, "Command
arbitration": the plant's command, and every input a reference, guidance, controller or allocator node
of the run writes) therefore accept the messages of one configured source node only, and of optional
*priority sources* (a teleop) that override it while they publish, as twist_mux does:

* :class:`SourceArbiter` keeps, per input, the publishers the ROS graph matches (endpoint GID -> fully
  qualified node name), decides per message (:meth:`SourceArbiter.admit`) whether its node is the one in
  control, counts the refused messages per intruder and the configured source's messages a priority
  source overrode, and says what diagnostics report (:meth:`SourceArbiter.flags`,
  :meth:`SourceArbiter.level`): ERROR from an intruder's first refused message while it is still
  matched, WARN for a matched publisher of another node that has not sent (yet), nothing at all while
  only the accepted sources are matched (a clean run's diagnostics stay as they were).
* :class:`IdentityQueue` pairs each received message with the GID of its publisher: rclpy 7.1 (Jazzy)
  gives a subscription callback no publisher GID, so the node reads the topic a second time with the
  GIDs (:mod:`marine_msgs_py.publisher_identity`) and matches the two by their bytes.
* :func:`parse_sources` reads the ``command_sources`` / ``priority_sources`` parameters (``topic=node``).
"""

from __future__ import annotations

import enum
from collections import deque
from collections.abc import Iterable, Sequence

from marine_msgs_py.errors import ParameterError

__all__ = [
    "COMMAND_ROLES", "IdentityQueue", "SourceArbiter", "Verdict", "gid_text", "parse_sources", "qualified_node",
]

#: The roles whose outputs are commands or setpoints: an input a node of these roles writes is a command input.
COMMAND_ROLES = ("reference", "guidance", "controller", "allocator")


class Verdict(enum.Enum):
    """What happens to one message of a command input."""

    ACCEPTED = "accepted"
    OVERRIDDEN = "overridden"      # from the configured source while a priority source holds the input
    REFUSED = "refused"            # from a node that is no source of the input


def qualified_node(name: str, namespace: str) -> str:
    """``name`` as a fully qualified node name: absolute (``/auv1/allocator``) as is, relative in ``namespace``."""
    if name.startswith("/"):
        return name
    return f"{namespace.rstrip('/')}/{name}"


def gid_text(gid: bytes) -> str:
    """A GID as ``ros2 topic info -v`` prints it (hex bytes joined by dots)."""
    return ".".join(f"{b:02x}" for b in gid)


def parse_sources(entries: Sequence[str], parameter: str) -> dict[str, tuple[str, ...]]:
    """``{topic: (node, ...)}`` of ``topic=node`` entries (empty strings skipped), nodes in the order given;
    ParameterError for an entry without a topic or a node."""
    out: dict[str, list[str]] = {}
    for entry in entries:
        if not entry:
            continue
        topic, sep, node = (part.strip() for part in entry.partition("="))
        if not sep or not topic or not node:
            msg = f"parameter '{parameter}' entry {entry!r} must be 'topic=node'"
            raise ParameterError(msg)
        out.setdefault(topic, []).append(node)
    return {topic: tuple(nodes) for topic, nodes in out.items()}


class SourceArbiter:
    """The accepted publishers of one command input and the count of what it refused (module docstring).

    ``source``: the fully qualified node whose messages the input takes; ``priority``: nodes that take
    the input over while they publish, highest first, each for ``timeout_s`` (wall seconds) after its last
    message.  Times are the caller's monotonic seconds.
    """

    def __init__(self, topic: str, source: str, priority: Sequence[str] = (), timeout_s: float = 0.5) -> None:
        if source in priority:
            msg = f"'{source}' is both the command source and a priority source of '{topic}'"
            raise ParameterError(msg)
        self.topic = topic
        self.source = source
        self.priority = tuple(priority)
        self.timeout_s = timeout_s
        self._nodes: dict[bytes, str] = {}       # matched publisher GID -> node
        self.foreign: tuple[str, ...] = ()      # matched nodes that are no source of this input
        self.refused: dict[str, int] = {}       # refused publisher -> messages
        self._offenders: set[bytes] = set()     # refused GIDs the graph still matches
        self.overridden = 0
        self._heard: dict[str, float] = {}      # priority source -> time of its last accepted message

    # --- the graph ------------------------------------------------------------------------
    def observe(self, publishers: Iterable[tuple[bytes, str]]) -> list[str]:
        """Take the matched publishers (GID, node) of the topic; returns the nodes newly matched that are
        no source of it.  A refused publisher no longer matched stops the ERROR."""
        previous = set(self.foreign)
        self._nodes = dict(publishers)
        accepted = {self.source, *self.priority}
        self.foreign = tuple(sorted({n for n in self._nodes.values() if n not in accepted}))
        self._offenders &= set(self._nodes)
        return [n for n in self.foreign if n not in previous]

    def node_of(self, gid: bytes) -> str | None:
        """The node of a matched publisher, None for a GID the graph does not list."""
        return self._nodes.get(gid)

    def fallback_source(self) -> str | None:
        """The node a message whose publisher is unknown comes from, when that is certain: the configured
        source while the graph matches no other node (also for in-process deliveries); else None."""
        return self.source if set(self._nodes.values()) <= {self.source} else None

    # --- messages -------------------------------------------------------------------------
    def holder(self, now_s: float) -> str | None:
        """The highest priority source heard within its timeout, None while the configured source holds."""
        for node in self.priority:
            heard = self._heard.get(node)
            if heard is not None and now_s - heard <= self.timeout_s:
                return node
        return None

    def active(self, now_s: float) -> str:
        """The node in control of the input now."""
        return self.holder(now_s) or self.source

    def admit(self, node: str, now_s: float, gid: bytes = b"") -> Verdict:
        """Decide on one message of ``node`` (``gid``: its publisher, kept while it stays matched if refused)."""
        holder = self.holder(now_s)
        if node in self.priority:
            if holder is not None and self.priority.index(holder) < self.priority.index(node):
                self.overridden += 1
                return Verdict.OVERRIDDEN
            self._heard[node] = now_s
            return Verdict.ACCEPTED
        if node == self.source:
            if holder is not None:
                self.overridden += 1
                return Verdict.OVERRIDDEN
            return Verdict.ACCEPTED
        self.refused[node] = self.refused.get(node, 0) + 1
        self._offenders.add(gid)
        return Verdict.REFUSED

    # --- diagnostics ----------------------------------------------------------------------
    @property
    def total_refused(self) -> int:
        """Refused messages over all publishers."""
        return sum(self.refused.values())

    def level(self) -> tuple[str, str]:
        """(``"error"`` / ``"warn"`` / ``"ok"``, text): ERROR while a refused publisher is still matched,
        WARN while another node's publisher is matched or after refusals."""
        if self._offenders:
            names = ", ".join(sorted({self._nodes.get(g, "an unidentified publisher") for g in self._offenders}))
            return "error", f"refused {self.topic} from {names} (source {self.source})"
        if self.foreign:
            return "warn", f"{self.topic}: publishers of {', '.join(self.foreign)} (source {self.source})"
        if self.refused:
            return "warn", f"{self.topic}: {self.total_refused} messages refused"
        return "ok", ""

    def flags(self, now_s: float) -> dict[str, str]:
        """Diagnostics key values; none while only the accepted sources are matched and nothing was refused."""
        out: dict[str, str] = {}
        if self.refused:
            out[f"refused/{self.topic}"] = str(self.total_refused)
            out[f"intruders/{self.topic}"] = ", ".join(f"{n} ({c})" for n, c in sorted(self.refused.items()))
        if self.foreign:
            out[f"foreign_publishers/{self.topic}"] = ", ".join(self.foreign)
        if self._heard:
            out[f"active_source/{self.topic}"] = self.active(now_s)
            out[f"overridden/{self.topic}"] = str(self.overridden)
        return out

    def state(self, now_s: float) -> tuple[object, ...]:
        """What a change of makes diagnostics go out at once."""
        return (self.level()[0], self.foreign, tuple(sorted(self.refused)), self.active(now_s))


class IdentityQueue:
    """Messages of a topic with their publisher's GID, from a second reader, until the node's own
    subscription delivers the same bytes (at most ``capacity`` kept: the oldest go first)."""

    def __init__(self, capacity: int = 1000) -> None:
        self._entries: deque[tuple[bytes, bytes]] = deque(maxlen=capacity)

    def extend(self, taken: Iterable[tuple[bytes, bytes]]) -> None:
        """Keep several (data, gid) pairs, oldest first."""
        self._entries.extend(taken)

    def pop(self, data: bytes) -> bytes | None:
        """The GID of the oldest kept message equal to ``data`` (then forgotten), None if none is kept."""
        for i, (kept, gid) in enumerate(self._entries):
            if kept == data:
                del self._entries[i]
                return gid
        return None

    def __len__(self) -> int:
        return len(self._entries)

