"""QoS profiles of docs/CONVENTIONS.md (imports rclpy: for nodes only, never for cores).

Publishers offer reliable, transient-local, keep-last ``qos_depth`` (:func:`output_qos`): every
subscription can match them (volatile or transient-local, reliable or best-effort), and a late
transient-local joiner still gets the history.  Subscriptions request reliable, *volatile*,
keep-last ``qos_depth`` by default (:func:`input_qos`): a volatile subscription matches volatile
publishers (rclpy's default profile, what ``ros2 topic pub`` and most stacks use) as well as
transient-local ones (Jazzy's request/offer rules, STYLE.md).  ``qos_durability`` and
``qos_reliability`` change what the subscriptions request; a best-effort publisher does not match
the default reliable request, and the node reports it on ``diagnostics``
(``incompatible_qos/<topic>``; :class:`~marine_msgs_py.node_base.MarineNode`).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from marine_msgs_py.errors import ParameterError

__all__ = ["DURABILITIES", "FASTDDS_PROFILES_FILE", "RELIABILITIES", "diagnostics_qos", "input_qos",
           "input_qos_from_parameters", "lockstep_qos", "output_qos"]

#: Fast DDS XML defaults the launcher gives every node (writer heartbeat period 0.1 s; see the file).
FASTDDS_PROFILES_FILE = Path(__file__).with_name("fastdds_profiles.xml")

#: Parameter value -> policy, for ``qos_durability`` and ``qos_reliability``.
DURABILITIES: dict[str, DurabilityPolicy] = {
    "volatile": DurabilityPolicy.VOLATILE, "transient_local": DurabilityPolicy.TRANSIENT_LOCAL}
RELIABILITIES: dict[str, ReliabilityPolicy] = {
    "reliable": ReliabilityPolicy.RELIABLE, "best_effort": ReliabilityPolicy.BEST_EFFORT}


def output_qos(depth: int = 1000) -> QoSProfile:
    """What every publisher offers: reliable, keep-last ``depth``, transient-local.  Nothing is
    dropped in lock-step, and it is compatible with every subscription request."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL,
    )


#: The publishers' profile under its former name (plants, bag tools).
lockstep_qos = output_qos


def input_qos(depth: int = 1000, *, durability: str = "volatile", reliability: str = "reliable") -> QoSProfile:
    """What every subscription requests: keep-last ``depth`` with the named durability and
    reliability (ParameterError for a name not in :data:`DURABILITIES` / :data:`RELIABILITIES`)."""
    if durability not in DURABILITIES:
        msg = f"parameter 'qos_durability' = {durability!r} must be one of {list(DURABILITIES)}"
        raise ParameterError(msg)
    if reliability not in RELIABILITIES:
        msg = f"parameter 'qos_reliability' = {reliability!r} must be one of {list(RELIABILITIES)}"
        raise ParameterError(msg)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=RELIABILITIES[reliability], durability=DURABILITIES[durability])


def input_qos_from_parameters(p: Mapping[str, Any]) -> QoSProfile:
    """:func:`input_qos` of a node's ``qos_depth``, ``qos_durability``, ``qos_reliability``."""
    return input_qos(int(p["qos_depth"]), durability=str(p["qos_durability"]), reliability=str(p["qos_reliability"]))


def diagnostics_qos() -> QoSProfile:
    """Reliable, volatile, keep-last 10 for ``diagnostics``."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=10,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )
