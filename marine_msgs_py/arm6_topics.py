"""Topics of the seed 000 arm beyond SPEC 3's table, and the types the arm gives SPEC 3 names.

All of standard types, relative names (a namespace per arm works), frame ``arm_base`` (the arm's
base frame: z up along the joint-1 axis, SPEC 8.4; the nodes' parameter ``base_frame``,
:data:`BASE_FRAME_PARAMETER`, renames it as ``world_frame`` / ``body_frame`` do for the vehicles).

* ``ee_pose`` (geometry_msgs/PoseStamped, ``arm_base``): the plant's tool-frame pose.
* ``ee_pose/desired`` (PoseStamped, ``arm_base``): the reference generator's desired tool pose.
* ``controller/funnel`` (sensor_msgs/JointState): the prescribed-performance funnel of
  FT-PP-SMC-IS per joint, ``position`` = lower bound of e = q - q_d (-b_L, rad), ``effort`` =
  upper bound (b_U, rad), ``velocity`` empty.
* ``controller/auxiliary`` (JointState): ``position`` = sliding variable s, ``effort`` = the
  anti-windup state zeta of FT-PP-SMC-IS, ``velocity`` empty.
* ``disturbance/truth`` is a JointState for the arm (``effort`` = d(t) per joint, N m), not the
  WrenchStamped of the vehicles (SPEC 3 / issue 15).

:data:`ARM6_TOPIC_TYPES` is what the recorder's ``topic_types`` parameter takes for an arm run.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec

__all__ = ["ARM6_BASE_FRAME", "ARM6_TOPIC_TYPES", "AUXILIARY", "BASE_FRAME_PARAMETER", "EE_POSE", "EE_POSE_DESIRED",
           "FUNNEL", "base_frame_of"]

ARM6_BASE_FRAME = "arm_base"
BASE_FRAME_PARAMETER = ParameterSpec("base_frame", ARM6_BASE_FRAME,
                                     "frame id of the arm base (z up along joint 1) of the end-effector poses")

EE_POSE = "ee_pose"
EE_POSE_DESIRED = "ee_pose/desired"
FUNNEL = "controller/funnel"
AUXILIARY = "controller/auxiliary"

#: Topic -> ROS 2 type of every arm topic (and the SPEC 3 ones whose type the arm changes).
ARM6_TOPIC_TYPES: dict[str, str] = {
    EE_POSE: "geometry_msgs/msg/PoseStamped",
    EE_POSE_DESIRED: "geometry_msgs/msg/PoseStamped",
    FUNNEL: "sensor_msgs/msg/JointState",
    AUXILIARY: "sensor_msgs/msg/JointState",
    "disturbance/truth": "sensor_msgs/msg/JointState",
}


def base_frame_of(parameters: Mapping[str, Any] | None) -> str:
    """The ``base_frame`` of a node's parameters (default ``arm_base``); ParameterError if empty or padded."""
    value = str((parameters or {}).get("base_frame", ARM6_BASE_FRAME))
    if not value or value != value.strip():
        msg = f"parameter 'base_frame' = {value!r} must be a non-empty frame id without spaces around it"
        raise ParameterError(msg)
    return value
