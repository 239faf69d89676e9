"""Ocean-current I/O of a plant node, the same for every 5-DOF plant.

* ``current`` (TwistStamped, ``map`` ENU) is subscribed when the plant section sets
  ``current.from_topic``: each valid message is held by the core's
  :class:`~plant_sim_node.ocean_current.OceanCurrent` from the next integration on (a real-time
  input: in lock-step its effect depends on when it arrives, so scenarios give the current as
  parameters instead);
* ``current/truth`` (same type) carries the current the plant applies at every published step, when
  a current is configured (non-zero ``current.*`` or ``current.from_topic``).  Without one nothing is
  published, so the paper scenarios' topics and bags are unchanged.
"""

from __future__ import annotations

from typing import Any

from geometry_msgs.msg import TwistStamped

from marine_msgs_py.current_messages import current_message_from_ned, ned_current_from_message
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.topics import CURRENT, CURRENT_TRUTH
from plant_sim_node.ocean_current import OceanCurrent

__all__ = ["CurrentTopics"]


class CurrentTopics:
    """Subscribes ``current`` / publishes ``current/truth`` for ``node`` (a LockstepPlantNode)."""

    def __init__(self, node: Any, current: OceanCurrent) -> None:
        self._node = node
        self._current = current
        from_topic = current.config.from_topic
        configured = from_topic or current.active
        self._pub = node.create_output_publisher(TwistStamped, CURRENT_TRUTH) if configured else None
        if from_topic:
            node.create_decoded_subscription(TwistStamped, CURRENT, self.on_current, node.qos)

    def on_current(self, msg: TwistStamped) -> None:
        """Hold a received current; rejected messages are counted and leave the current unchanged."""
        try:
            self._current.set_velocity(ned_current_from_message(msg))
        except MessageRejected as exc:
            self._node.reject(CURRENT, str(exc))
            return
        self._node.health.flags["current"] = "topic"

    def publish(self, stamp_ns: int, current_ned: tuple[float, float, float]) -> None:
        """``current/truth`` stamped ``stamp_ns`` (only when a current is configured)."""
        if self._pub is not None:
            self._pub.publish(current_message_from_ned(stamp_ns, current_ned, serialized=True))
