"""QoS profiles of SPEC 3 (imports rclpy: for nodes only, never for cores)."""

from __future__ import annotations

from pathlib import Path

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

__all__ = ["FASTDDS_PROFILES_FILE", "diagnostics_qos", "lockstep_qos"]

#: Fast DDS XML defaults the launcher gives every node (writer heartbeat period 0.1 s; see the file).
FASTDDS_PROFILES_FILE = Path(__file__).with_name("fastdds_profiles.xml")


def lockstep_qos(depth: int = 1000) -> QoSProfile:
    """Reliable, keep-last ``depth``, transient-local: nothing is dropped in lock-step, and a
    subscriber that matches late (start-up race) still receives the first samples.  Volatile
    subscribers of other stacks (RViz, ``ros2 bag``) are compatible with it."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.TRANSIENT_LOCAL,
    )


def diagnostics_qos() -> QoSProfile:
    """Reliable, volatile, keep-last 10 for ``diagnostics``."""
    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST,
        depth=10,
        reliability=ReliabilityPolicy.RELIABLE,
        durability=DurabilityPolicy.VOLATILE,
    )
