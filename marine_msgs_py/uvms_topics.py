"""Topics of the seed 003 UVMS beyond SPEC 3's table, and the types the UVMS gives SPEC 3 names.

All of standard types, relative names (a namespace per vehicle works).  Every UVMS JointState names its
entries: the five generalized coordinates by the model's joint names (:data:`UVMS_COORDINATES`, model
order: ``base_x``, ``base_y``, ``base_pitch`` -- the base's planar joints -- then ``joint1``, ``joint2``),
the actuators by :data:`UVMS_ACTUATORS` (``thruster1`` .. ``thruster3``, ``joint1``, ``joint2``).

* ``joint_states`` (plant -> all): q and q_dot of all five coordinates (the base's planar joints too, so
  the loop reads the exact state, not a quaternion round trip; SPEC 8.5 names only joint1, joint2).
* ``odom`` (plant -> outside tools): the base in ``map``'s x-z plane (SPEC 8.5), not read by the loop.
* ``joint_reference`` (reference -> controller): q_d, q_d_dot, q_d_ddot (acceleration in ``effort``).
* ``generalized_force/command`` (controller -> allocator): tau = [F_x, F_y (world), M0, tau1, tau2] in
  ``effort``, N and N m.
* ``controller/surface`` (controller -> recorder): the sliding surfaces s in ``position``.
* ``actuators/command`` (allocator -> plant): efforts in ``effort`` (N, N m), limited.
* ``allocator/unallocated`` (allocator -> recorder): the generalized force the limits refused, ``effort``.
* ``actuators/applied`` (plant -> recorder): the efforts applied over [t_k, t_k+1), stamped t_k.
* ``disturbance/truth`` (plant -> recorder): d(t_k) on every coordinate in ``effort`` (a JointState, as
  for the arm, not the vehicles' WrenchStamped).

:data:`UVMS_TOPIC_TYPES` is what the recorder's ``topic_types`` parameter takes for a UVMS run.
"""

from __future__ import annotations

__all__ = ["GENERALIZED_FORCE", "SURFACE", "UNALLOCATED", "UVMS_ACTUATORS", "UVMS_COORDINATES", "UVMS_TOPIC_TYPES"]

#: Generalized coordinates on the wire, model order (the Pinocchio joint names).
UVMS_COORDINATES: tuple[str, ...] = ("base_x", "base_y", "base_pitch", "joint1", "joint2")
#: Actuators on ``actuators/command`` / ``actuators/applied`` (SPEC 8.5).
UVMS_ACTUATORS: tuple[str, ...] = ("thruster1", "thruster2", "thruster3", "joint1", "joint2")

GENERALIZED_FORCE = "generalized_force/command"
SURFACE = "controller/surface"
UNALLOCATED = "allocator/unallocated"

_JOINT_STATE = "sensor_msgs/msg/JointState"
#: Topic -> ROS 2 type of every UVMS topic the recorder cannot infer (and the SPEC 3 ones whose type changes).
UVMS_TOPIC_TYPES: dict[str, str] = {
    GENERALIZED_FORCE: _JOINT_STATE,
    SURFACE: _JOINT_STATE,
    UNALLOCATED: _JOINT_STATE,
    "disturbance/truth": _JOINT_STATE,
}
