"""NED/FRD <-> ENU/FLU conversions and message round trips (docs/CONVENTIONS.md, "Frames and units")."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marine_msgs_py.conversions import (
    frd_from_twist_stamped,
    frd_from_wrench_stamped,
    joint_state_from_values,
    joint_values_from_message,
    ned_from_odometry,
    ns_from_time,
    odometry_from_ned,
    odometry_from_state5,
    state5_from_odometry,
    time_from_ns,
    twist_stamped_from_frd,
    values_from_vector3_stamped,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.frames import (
    euler_from_quaternion,
    quaternion_enu_flu_to_ned_frd,
    quaternion_from_euler,
    quaternion_ned_frd_to_enu_flu,
)

angles = st.floats(-3.1, 3.1)
pitch = st.floats(-1.5, 1.5)
finite = st.floats(-1e3, 1e3)


def rotation(q):
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def test_heading_north_in_ned_is_yaw_plus_90_deg_in_enu():
    q_enu = quaternion_ned_frd_to_enu_flu(quaternion_from_euler(0.0, 0.0, 0.0))
    roll, pitch_enu, yaw = euler_from_quaternion(q_enu)
    assert yaw == pytest.approx(math.pi / 2)
    assert roll == pytest.approx(0.0, abs=1e-12) and pitch_enu == pytest.approx(0.0, abs=1e-12)


def test_heading_east_in_ned_is_yaw_zero_in_enu_and_nose_up_pitch_is_kept():
    q_enu = quaternion_ned_frd_to_enu_flu(quaternion_from_euler(0.0, 0.2, math.pi / 2))
    roll, pitch_enu, yaw = euler_from_quaternion(q_enu)
    assert yaw == pytest.approx(0.0, abs=1e-12)
    # nose up is positive pitch in NED/FRD and negative pitch about the FLU y (left) axis in ENU
    assert pitch_enu == pytest.approx(-0.2)


def test_positive_depth_is_negative_z_up():
    msg = odometry_from_state5(0, (1.0, 2.0, 20.0, 0.0, 0.0, 1.5, 0.1, 0.2, 0.01, 0.02))
    p = msg.pose.pose.position
    assert (p.x, p.y, p.z) == (2.0, 1.0, -20.0)
    t = msg.twist.twist
    assert (t.linear.x, t.linear.y, t.linear.z) == (1.5, -0.1, -0.2)
    assert (t.angular.y, t.angular.z) == (-0.01, -0.02)
    assert msg.header.frame_id == "map" and msg.child_frame_id == "base_link"


@settings(max_examples=200, deadline=None, derandomize=True)
@given(angles, pitch, angles)
def test_attitude_conversion_rotates_body_vectors_consistently(roll, pitch_, yaw):
    """R_enu_flu v_flu must equal the ENU image of R_ned_frd v_frd for any body vector."""
    q_ned = quaternion_from_euler(roll, pitch_, yaw)
    q_enu = quaternion_ned_frd_to_enu_flu(q_ned)
    v_frd = np.array([0.3, -1.2, 0.7])
    world_ned = rotation(q_ned) @ v_frd
    world_enu = rotation(q_enu) @ (v_frd * np.array([1, -1, -1]))
    np.testing.assert_allclose(world_enu, [world_ned[1], world_ned[0], -world_ned[2]], atol=1e-12)
    back = quaternion_enu_flu_to_ned_frd(q_enu)
    np.testing.assert_allclose(euler_from_quaternion(back), (roll, pitch_, yaw), atol=1e-9)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(st.lists(finite, min_size=3, max_size=3), pitch, angles, st.lists(finite, min_size=5, max_size=5))
def test_xauv_state_round_trip(position, theta, psi, velocities):
    state = (*position, theta, psi, *velocities)
    back = state5_from_odometry(odometry_from_state5(123, state))
    np.testing.assert_allclose(back, state, atol=1e-9)


def test_time_round_trip_and_negative_stamp_rejected():
    assert ns_from_time(time_from_ns(12_345_678_901)) == 12_345_678_901
    with pytest.raises(MessageRejected):
        time_from_ns(-1)


def test_wrench_twist_vector_round_trips_are_exact():
    w = wrench_stamped_from_frd(5, (1.0, 2.0, 3.0), (4.0, 5.0, 6.0))
    assert (w.wrench.force.y, w.wrench.torque.z) == (-2.0, -6.0)
    assert frd_from_wrench_stamped(w) == ((1.0, 2.0, 3.0), (4.0, 5.0, 6.0))
    t = twist_stamped_from_frd(5, (1.5, 0.0, 0.0), (0.0, 0.01, -0.02))
    assert frd_from_twist_stamped(t) == ((1.5, 0.0, 0.0), (0.0, 0.01, -0.02))
    v = vector3_stamped_from_values(5, (0.1, 0.2, 0.0))
    assert values_from_vector3_stamped(v) == (0.1, 0.2, 0.0)


@pytest.mark.parametrize("field,value", [("x", math.nan), ("z", math.inf)])
def test_non_finite_odometry_rejected(field, value):
    msg = odometry_from_state5(0, (0.0,) * 10)
    setattr(msg.pose.pose.position, field, value)
    with pytest.raises(MessageRejected, match="non-finite"):
        ned_from_odometry(msg)


def test_default_constructed_odometry_rejected_for_zero_quaternion():
    from nav_msgs.msg import Odometry
    msg = Odometry()
    msg.header.frame_id, msg.child_frame_id = "map", "base_link"
    msg.pose.pose.orientation.w = 0.0
    with pytest.raises(MessageRejected, match="norm"):
        ned_from_odometry(msg)


def test_wrong_frame_rejected():
    msg = odometry_from_ned(0, (0, 0, 0), (0, 0, 0), (0, 0, 0), (0, 0, 0), frame_id="odom")
    with pytest.raises(MessageRejected, match="frame_id 'odom'"):
        ned_from_odometry(msg)
    w = wrench_stamped_from_frd(0, (0, 0, 0), (0, 0, 0), frame_id="")
    with pytest.raises(MessageRejected, match="frame_id ''"):
        frd_from_wrench_stamped(w)


def test_joint_state_names_sizes_and_partial_commands():
    names = ("fin1", "fin2", "fin3", "fin4", "propeller")
    msg = joint_state_from_values(0, ["fin2", "propeller"], positions=[0.1, 0.0], efforts=[0.0, 3.0])
    assert joint_values_from_message(msg, "position", names) == {"fin2": 0.1, "propeller": 0.0}
    bad = joint_state_from_values(0, ["fin9"], positions=[0.1])
    with pytest.raises(MessageRejected, match="unknown joint 'fin9'"):
        joint_values_from_message(bad, "position", names)
    short = joint_state_from_values(0, ["fin1", "fin2"], positions=[0.1])
    with pytest.raises(MessageRejected, match="1 values for 2 names"):
        joint_values_from_message(short, "position", names)
    twice = joint_state_from_values(0, ["fin1", "fin1"], positions=[0.1, 0.2])
    with pytest.raises(MessageRejected, match="twice"):
        joint_values_from_message(twice, "position", names)
