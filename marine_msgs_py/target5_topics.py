"""Topic names and field layouts of the seed 001 target-tracking stack (beyond SPEC 3's table).

All three are sensor_msgs/JointState (a stamped, named list of values of a standard type), stamped
with the ``odom`` stamp they were computed from, so a bag holds what the guidance computed:

* ``target_tracking/errors``: names :data:`ERROR_NAMES` = delta, beta, alpha, Z_e (eq. (11)) and
  x_e, y_e, z_e (eq. (10)); ``position`` = the value (m or rad), ``velocity`` = its time
  derivative (eq. (13), (15)).
* ``target_tracking/funnel``: names :data:`FUNNEL_NAMES` = <channel>_lower, <channel>_upper for the
  four channels; ``position`` = the prescribed-performance bound of eq. (16)-(19) at the stamp
  (-L_j eta_j and H_j eta_j; L_1 eta_1 for delta's lower one), ``velocity`` = its rate.
* ``target_tracking/transformed``: names :data:`TRANSFORMED_NAMES` = eps_<channel> (eq. (27)) and
  zeta_<channel> (eq. (28)); ``position`` = value, ``velocity`` = time derivative.  With raw errors
  (TSMC) eps is the raw error (delta - delta~ for delta), zeta = 1 and its rate 0.  The last name,
  ``target_status``, carries the guidance's target status in ``position``: 0 tracking, 1 holding
  station (target stale or jumped: the target is held still at its last accepted position), 2 zero
  thrust (no valid target for longer than the fail-safe timeout); its ``velocity`` is 0.
"""

from __future__ import annotations

__all__ = [
    "CHANNELS", "ERROR_NAMES", "FUNNEL_NAMES", "TARGET5_TOPIC_TYPES", "TARGET_ERRORS", "TARGET_FUNNEL",
    "TARGET_HOLD", "TARGET_STATUS_CODES", "TARGET_TRACKING", "TARGET_TRANSFORMED", "TARGET_ZERO_THRUST",
    "TRANSFORMED_NAMES",
]

#: The four tracking-error channels, in the paper's order (i = 1..4).
CHANNELS: tuple[str, ...] = ("delta", "beta", "alpha", "Z_e")

TARGET_ERRORS = "target_tracking/errors"
TARGET_FUNNEL = "target_tracking/funnel"
TARGET_TRANSFORMED = "target_tracking/transformed"

ERROR_NAMES: tuple[str, ...] = (*CHANNELS, "x_e", "y_e", "z_e")
FUNNEL_NAMES: tuple[str, ...] = tuple(f"{c}_{side}" for c in CHANNELS for side in ("lower", "upper"))
TRANSFORMED_NAMES: tuple[str, ...] = (*(f"eps_{c}" for c in CHANNELS), *(f"zeta_{c}" for c in CHANNELS),
                                      "target_status")

#: ``target_status`` codes: tracking, holding station, zero thrust.
TARGET_TRACKING, TARGET_HOLD, TARGET_ZERO_THRUST = 0, 1, 2
TARGET_STATUS_CODES: tuple[int, ...] = (TARGET_TRACKING, TARGET_HOLD, TARGET_ZERO_THRUST)

#: ROS 2 type name of each topic above.
TARGET5_TOPIC_TYPES: dict[str, str] = {
    TARGET_ERRORS: "sensor_msgs/msg/JointState",
    TARGET_FUNNEL: "sensor_msgs/msg/JointState",
    TARGET_TRANSFORMED: "sensor_msgs/msg/JointState",
}
