"""Topic names of SPEC 3 (relative, so a namespace per vehicle works) and frame ids."""

from __future__ import annotations

__all__ = [
    "ACTUATORS_APPLIED", "ACTUATORS_COMMAND", "ALL_TOPICS", "BODY_FRAME", "CLOCK", "DIAGNOSTICS",
    "DISTURBANCE_ESTIMATE", "DISTURBANCE_KINEMATIC_ESTIMATE", "DISTURBANCE_TRUTH",
    "GUIDANCE_COMMAND", "JOINT_COMMANDS", "JOINT_REFERENCE", "JOINT_STATES", "ODOM", "REFERENCE",
    "TARGET_ODOM", "TOPIC_TYPES", "WORLD_FRAME", "WRENCH_COMMAND",
]

WORLD_FRAME = "map"        # ENU
BODY_FRAME = "base_link"   # FLU

CLOCK = "/clock"
ODOM = "odom"
REFERENCE = "reference"
TARGET_ODOM = "target/odom"
GUIDANCE_COMMAND = "guidance/command"
DISTURBANCE_ESTIMATE = "disturbance/estimate"
DISTURBANCE_KINEMATIC_ESTIMATE = "disturbance/kinematic_estimate"
DISTURBANCE_TRUTH = "disturbance/truth"
WRENCH_COMMAND = "wrench/command"
ACTUATORS_COMMAND = "actuators/command"
ACTUATORS_APPLIED = "actuators/applied"
JOINT_STATES = "joint_states"
JOINT_REFERENCE = "joint_reference"
JOINT_COMMANDS = "joint_commands"
DIAGNOSTICS = "diagnostics"

#: ROS 2 type name of every SPEC 3 topic.
TOPIC_TYPES: dict[str, str] = {
    CLOCK: "rosgraph_msgs/msg/Clock",
    ODOM: "nav_msgs/msg/Odometry",
    REFERENCE: "nav_msgs/msg/Odometry",
    TARGET_ODOM: "nav_msgs/msg/Odometry",
    GUIDANCE_COMMAND: "geometry_msgs/msg/TwistStamped",
    DISTURBANCE_ESTIMATE: "geometry_msgs/msg/WrenchStamped",
    DISTURBANCE_KINEMATIC_ESTIMATE: "geometry_msgs/msg/Vector3Stamped",
    DISTURBANCE_TRUTH: "geometry_msgs/msg/WrenchStamped",
    WRENCH_COMMAND: "geometry_msgs/msg/WrenchStamped",
    ACTUATORS_COMMAND: "sensor_msgs/msg/JointState",
    ACTUATORS_APPLIED: "sensor_msgs/msg/JointState",
    JOINT_STATES: "sensor_msgs/msg/JointState",
    JOINT_REFERENCE: "sensor_msgs/msg/JointState",
    JOINT_COMMANDS: "sensor_msgs/msg/JointState",
    DIAGNOSTICS: "diagnostic_msgs/msg/DiagnosticArray",
}

ALL_TOPICS: tuple[str, ...] = tuple(TOPIC_TYPES)
