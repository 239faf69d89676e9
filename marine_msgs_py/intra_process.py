"""In-process delivery between the nodes of one composed process (imports rclpy: nodes only).

rclpy has no intra-process communication: two nodes of one process exchange every message through
DDS, one executor wake-up per delivery.  In a composed run (:mod:`marine_tools.composed`) the one
DDS participant of the process is told to ignore its own endpoints (Fast DDS property
``fastdds.ignore_local_endpoints``, :func:`ignore_local_endpoints`, before ``rclpy.init``), so DDS
carries a message only to and from other processes, and an :class:`IntraProcessBus` hands each
message a node of the process publishes to every subscription of the process on that topic:

* a publish still goes out on DDS (every outside subscriber, transient-local history for late
  joiners); a message object is serialized once, the same CDR bytes go to DDS and to the bus;
* the bus queues ``(publisher, bytes)`` and delivers in publish order (first in, first out: every
  subscription of a message before the next message) once the callback that published returns
  (:meth:`MarineNode.guard <marine_msgs_py.node_base.MarineNode.guard>` calls :meth:`IntraProcessBus.drain`
  after every callback of a node), never inside it (no recursion), so the order is the one the
  lock-step protocol implies (a step's outputs before the answers to them);
* a raw subscription gets the bytes (a decoded one decodes them as it does DDS's), any other a
  message deserialized from them (its own object); only subscriptions whose QoS DDS would match
  with the publisher's get it; the publishing node's own subscriptions get it too (as from DDS);
* one drain delivers for at most :data:`DRAIN_BUDGET_S` wall seconds, then re-arms a one-shot
  wall timer that resumes it, so the executor serves timers, services and signals between (the
  EventsExecutor of Jazzy has no guard conditions).

The routing is resolved when a message is delivered, so a message published before a later node
of the process subscribed (while the nodes are created) still reaches it, as transient-local
history would.  Readiness counts (:meth:`IntraProcessBus.matched_publishers`,
:meth:`IntraProcessBus.matched_subscriptions`) add the in-process endpoints that DDS no longer
matches.  Only with a Fast DDS RMW and no user profile file (:func:`ignore_local_endpoints` says
whether); otherwise the nodes talk through DDS as in separate processes.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import time
from collections import deque
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from rclpy.clock import Clock, ClockType
from rclpy.qos import QoSCompatibility, qos_check_compatible
from rclpy.serialization import deserialize_message, serialize_message

from marine_msgs_py.qos import FASTDDS_PROFILES_FILE

__all__ = ["DRAIN_BUDGET_S", "IntraProcessBus", "active_bus", "ignore_local_endpoints", "using_bus"]

#: Wall seconds one drain of the queue may take before the executor serves other events.
DRAIN_BUDGET_S = 0.02
#: Period of the one-shot wake timer (it fires as soon as the executor gets to it).
WAKE_PERIOD_S = 1e-6
#: The environment variable Fast DDS 2.x reads its default XML profiles from.
PROFILES_ENV = "FASTRTPS_DEFAULT_PROFILES_FILE"
FAST_DDS_RMWS = ("rmw_fastrtps_cpp", "rmw_fastrtps_dynamic_cpp")
PROFILE_NAME = "marine_composed_profile.xml"

#: What the participant profile adds to the project's Fast DDS defaults (qos.FASTDDS_PROFILES_FILE).
_PARTICIPANT_PROFILE = """  <participant profile_name="marine_composed" is_default_profile="true">
    <rtps>
      <propertiesPolicy>
        <properties>
          <property><name>fastdds.ignore_local_endpoints</name><value>true</value></property>
        </properties>
      </propertiesPolicy>
    </rtps>
  </participant>
"""


def _is_project_profile(path: Path, defaults: str) -> bool:
    """Whether ``path`` is the project's Fast DDS defaults: this install's file, or another copy of the same text
    (a launcher that imported a source checkout's modules while this process runs the installed ones)."""
    if path.resolve() == FASTDDS_PROFILES_FILE.resolve():
        return True
    try:
        return path.read_text() == defaults
    except OSError:
        return False


def ignore_local_endpoints(environ: Any = os.environ) -> str:
    """Make this process's DDS participant ignore its own endpoints (call before ``rclpy.init``):
    the project's Fast DDS defaults (:data:`~marine_msgs_py.qos.FASTDDS_PROFILES_FILE`, which the
    launcher sets, from this install or another copy of the same file) plus a default participant profile with
    that property, written to ``<tmp>/marine_composed_profile.xml``, become ``FASTRTPS_DEFAULT_PROFILES_FILE``.
    Returns "" when done, else why not (another RMW, or a profile file of the user's)."""
    rmw = environ.get("RMW_IMPLEMENTATION", "") or FAST_DDS_RMWS[0]
    if rmw not in FAST_DDS_RMWS:
        return f"RMW {rmw} is not Fast DDS"
    given = environ.get(PROFILES_ENV, "")
    defaults = FASTDDS_PROFILES_FILE.read_text()
    if given and not _is_project_profile(Path(given), defaults):
        return f"{PROFILES_ENV} is set to {given!r} (the user's profile is kept)"
    closing = defaults.rindex("</profiles>")
    profile = defaults[:closing] + _PARTICIPANT_PROFILE + defaults[closing:]
    path = Path(tempfile.gettempdir()) / PROFILE_NAME
    if not path.exists() or path.read_text() != profile:
        handle, name = tempfile.mkstemp(prefix=PROFILE_NAME, dir=path.parent)
        with os.fdopen(handle, "w") as out:
            out.write(profile)
        os.replace(name, path)          # atomic: a concurrent composed run reads a whole file
    environ[PROFILES_ENV] = str(path)
    return ""


def _compatible(publisher_qos: Any, subscription_qos: Any) -> bool:
    return qos_check_compatible(publisher_qos, subscription_qos)[0] != QoSCompatibility.ERROR


class IntraProcessBus:
    """The in-process publishers and subscriptions of a composed process, and the delivery queue."""

    def __init__(self, *, drain_budget_s: float = DRAIN_BUDGET_S) -> None:
        self._budget_s = drain_budget_s
        self._publishers: dict[str, list[Any]] = {}            # topic -> publishers
        self._subscriptions: dict[str, list[Any]] = {}         # topic -> subscriptions
        self._deliver: dict[Any, Callable[[bytes], None]] = {}  # subscription -> its delivery
        self._routes: dict[Any, list[Callable[[bytes], None]]] = {}   # publisher -> deliveries (cache)
        self._queue: deque[tuple[Any, bytes]] = deque()
        self._wake: Any = None
        self._draining = False
        self.delivered = 0

    # --- endpoints --------------------------------------------------------------------------
    def add_publisher(self, publisher: Any) -> None:
        """Route ``publisher``'s messages through the bus as well as DDS (its ``publish`` is replaced)."""
        dds_publish = publisher.publish

        def publish(msg: Any) -> None:
            if not isinstance(msg, bytes):
                if not isinstance(msg, publisher.msg_type):
                    dds_publish(msg)            # rclpy's TypeError
                    return
                if not self._subscriptions.get(publisher.topic_name):
                    dds_publish(msg)
                    return
                msg = serialize_message(msg)
            dds_publish(msg)
            self.post(publisher, msg)
        publisher.publish = publish
        self._publishers.setdefault(publisher.topic_name, []).append(publisher)

    def add_subscription(self, subscription: Any, callback: Callable[[Any], None], *, raw: bool) -> None:
        """Deliver in-process messages of ``subscription``'s topic to ``callback`` (bytes if ``raw``)."""
        msg_type = subscription.msg_type

        def deliver_message(data: bytes) -> None:
            callback(deserialize_message(data, msg_type))
        self._deliver[subscription] = callback if raw else deliver_message
        self._subscriptions.setdefault(subscription.topic_name, []).append(subscription)
        self._routes.clear()

    def remove(self, endpoint: Any) -> None:
        """Forget a destroyed publisher or subscription."""
        for table in (self._publishers, self._subscriptions):
            found = table.get(endpoint.topic_name, [])
            if endpoint in found:
                table[endpoint.topic_name] = [e for e in found if e is not endpoint]
        self._deliver.pop(endpoint, None)
        self._routes.clear()

    def matched_publishers(self, subscription: Any) -> int:
        """In-process publishers on ``subscription``'s topic whose QoS it matches."""
        return sum(_compatible(p.qos_profile, subscription.qos_profile)
                   for p in self._publishers.get(subscription.topic_name, []))

    def matched_subscriptions(self, publisher: Any) -> int:
        """In-process subscriptions on ``publisher``'s topic that match its QoS."""
        return sum(_compatible(publisher.qos_profile, s.qos_profile)
                   for s in self._subscriptions.get(publisher.topic_name, []))

    # --- delivery ---------------------------------------------------------------------------
    def wake_on(self, node: Any) -> None:
        """Resume draining from a one-shot wall timer of ``node`` (a node the executor spins);
        messages posted before (while the nodes were created) are delivered at its first run."""
        self._wake = node.create_timer(WAKE_PERIOD_S, self._resume, clock=Clock(clock_type=ClockType.STEADY_TIME))
        if not self._queue:
            self._wake.cancel()

    def _resume(self) -> None:
        self._wake.cancel()
        self.drain()

    def post(self, publisher: Any, data: bytes) -> None:
        """Queue ``data`` for the in-process subscriptions of ``publisher``'s topic (delivered by the
        next :meth:`drain`: when the publishing callback returns)."""
        self._queue.append((publisher, data))

    def _routes_of(self, publisher: Any) -> list[Callable[[bytes], None]]:
        routes = self._routes.get(publisher)
        if routes is None:
            routes = [self._deliver[s] for s in self._subscriptions.get(publisher.topic_name, [])
                      if _compatible(publisher.qos_profile, s.qos_profile)]
            self._routes[publisher] = routes
        return routes

    def drain(self) -> None:
        """Deliver queued messages in publish order (those the deliveries publish too) for at most
        the drain budget, then re-arm the wake timer if some are left; nothing while a drain runs."""
        queue = self._queue
        if self._draining or not queue:
            return
        self._draining = True
        deadline = time.monotonic() + self._budget_s
        try:
            while queue:
                publisher, data = queue.popleft()
                for deliver in self._routes_of(publisher):
                    deliver(data)
                    self.delivered += 1
                if time.monotonic() > deadline:
                    break
        finally:
            self._draining = False
            if queue and self._wake is not None:
                self._wake.reset()


_active: IntraProcessBus | None = None


def active_bus() -> IntraProcessBus | None:
    """The bus the nodes created now join (None outside :func:`using_bus`)."""
    return _active


@contextlib.contextmanager
def using_bus(bus: IntraProcessBus) -> Iterator[IntraProcessBus]:
    """Nodes created inside join ``bus`` (:class:`~marine_msgs_py.node_base.MarineNode` asks)."""
    global _active   # one switch for every node created in the block
    previous, _active = _active, bus
    try:
        yield bus
    finally:
        _active = previous

