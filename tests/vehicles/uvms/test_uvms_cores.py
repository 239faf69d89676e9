"""UVMS cores (seed 003): the thruster-and-joint allocation, the reference, the MS-ISMC and SMC multibody laws
and their registry, each built with the UVMS's description or nominal model injected, and the channels."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from allocator_node.thrusters_and_joints import ThrusterJointAllocator, ThrusterJointAllocatorConfig
from controller_nodes.multibody_laws import MULTIBODY_LAWS, law_parameters, make_law
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.topics import FrameIds
from marine_vehicles.uvms.description import load_uvms_description, model_from_paper, paper_from_model
from marine_vehicles.uvms.model import UVMSModel
from marine_vehicles.uvms.reference import UVMSReference, UVMSReferenceConfig
from marine_vehicles.uvms.roles import nominal_model
from marine_vehicles.uvms.topics import (
    actuator_efforts_channel,
    coordinate_efforts_channel,
    joint_reference_channel,
    joint_states_channel,
    odometry_channel,
    surface_channel,
)

RNG = np.random.default_rng(17)
DESCRIPTION = load_uvms_description()
#: The controllers' nominal model of the shipped scenarios: the physical variant at 85 %.
NOMINAL = nominal_model({"vehicle_file": "", "variant": "physical", "nominal_scale": 0.85})


def _allocator(**given: float) -> ThrusterJointAllocator:
    return ThrusterJointAllocator(ThrusterJointAllocatorConfig.from_parameters(given, DESCRIPTION))


# --- allocation ------------------------------------------------------------------------------


def test_allocation_inverts_the_actuation_within_limits() -> None:
    alloc = _allocator()
    for _ in range(10):
        theta0 = RNG.uniform(-math.pi, math.pi)
        efforts = RNG.uniform(-400, 400, 5)
        efforts[3:] = RNG.uniform(-15, 15, 2)
        tau = DESCRIPTION.actuation_matrix(theta0) @ efforts
        out = alloc.allocate(theta0=theta0, tau=tau)
        assert_allclose(out.efforts, efforts, atol=1e-9)
        assert_allclose(out.unallocated, 0.0, atol=1e-9)
        assert not any(out.saturated)


def test_allocation_reports_what_it_cannot_deliver() -> None:
    alloc = _allocator(max_thrust=100.0, max_joint_torque=5.0)
    tau = np.array([0.0, 300.0, 0.0, 8.0, -1.0])  # 300 N up at theta0 = 0: T3 alone, over its limit
    out = alloc.allocate(theta0=0.0, tau=tau)
    assert_allclose(out.efforts, [0, 0, 100, 5, -1], atol=1e-12)
    assert_allclose(out.delivered + out.unallocated, tau, atol=1e-12)
    assert_allclose(out.unallocated, [0, 200, 0, 3, 0], atol=1e-9)
    assert out.saturated == (False, False, True, True, False)
    # the weight of the replica at rest, base pitched by 30 deg: thrusters share it through R(theta0)^T
    weight = DESCRIPTION.total_mass * DESCRIPTION.gravity
    out = _allocator().allocate(theta0=math.pi / 6, tau=[0, weight, 0, 0, 0])
    assert out.efforts[2] == pytest.approx(weight * math.cos(math.pi / 6))
    assert out.efforts[0] + out.efforts[1] == pytest.approx(weight * math.sin(math.pi / 6))


def test_allocation_rejects_bad_input() -> None:
    alloc = _allocator()
    with pytest.raises(MessageRejected):
        alloc.allocate(theta0=math.nan, tau=[0.0] * 5)
    with pytest.raises(MessageRejected):
        alloc.allocate(theta0=0.0, tau=[0.0, math.inf, 0.0, 0.0, 0.0])
    with pytest.raises(MessageRejected):
        alloc.allocate(theta0=0.0, tau=np.zeros(4))
    with pytest.raises(ParameterError, match="max_thrust"):
        ThrusterJointAllocatorConfig.from_parameters({"max_thrust": -1.0}, DESCRIPTION)


# --- reference -------------------------------------------------------------------------------

TRACK = {"offset": [0, 0, 1, 0, 0], "sin_amplitude": [0, 1, 0, 1, 0], "cos_amplitude": [1, 0, -1, 0, 1]}


@pytest.mark.parametrize("scale", [1.0, 0.25])
def test_trajectory_is_the_paper_curve_with_exact_derivatives(scale: float) -> None:
    ref = UVMSReference(UVMSReferenceConfig.from_parameters({**TRACK, "time_scale": scale}))
    for t in (0.3, 1.7, 7.9):
        st = scale * t
        paper = [
            math.cos(math.pi * st),
            math.sin(math.pi * st),
            1 - math.cos(math.pi * st),
            math.sin(math.pi * st),
            math.cos(math.pi * st),
        ]
        ns = int(round(t * 1e9))
        sample = ref.step(ns)
        assert_allclose(paper_from_model(sample.position), paper, atol=1e-12)
        h = 1e-5
        ahead, back = ref.step(ns + int(h * 1e9)), ref.step(ns - int(h * 1e9))
        span = 2 * h
        assert_allclose(sample.velocity, (ahead.position - back.position) / span, atol=1e-6)
        assert_allclose(sample.acceleration, (ahead.velocity - back.velocity) / span, atol=1e-4)
    # peak base speed: pi s m/s along the circle
    speed = max(np.hypot(*ref.step(int(k * 1e7)).velocity[0:2]) for k in range(400))
    assert speed == pytest.approx(math.pi * scale, rel=1e-3)


def test_setpoint_is_constant() -> None:
    ref = UVMSReference(UVMSReferenceConfig.from_parameters({}))
    sample = ref.step(3_000_000_000)
    assert_allclose(paper_from_model(sample.position), [0, 0, 0, 3, 3])
    assert_allclose(sample.velocity, 0.0)
    with pytest.raises(MessageRejected):
        ref.step(-1)
    with pytest.raises(ParameterError, match="offset"):
        UVMSReferenceConfig.from_parameters({"offset": [0.0, 1.0]})


# --- laws --------------------------------------------------------------------------------------

LAW_PARAMS = {
    "msismc": {"msismc.kp": [8.0], "msismc.ki": [16.0], "msismc.kd": [1.0], "msismc.rho": [4.0], "msismc.phi": [0.1]},
    "smc": {"smc.lambda": [4.0], "smc.k": [3.0], "smc.phi": [0.1]},
}


def _inputs() -> dict[str, np.ndarray]:
    return {
        "position": RNG.uniform(-1, 1, 5),
        "velocity": RNG.uniform(-1, 1, 5),
        "reference_position": RNG.uniform(-1, 1, 5),
        "reference_velocity": RNG.uniform(-1, 1, 5),
        "reference_acceleration": RNG.uniform(-1, 1, 5),
    }


@pytest.mark.parametrize("variant", ["physical", "replica"])
@pytest.mark.parametrize("method", sorted(MULTIBODY_LAWS))
def test_law_imposes_its_reaching_law_on_an_exact_model(method: str, variant: str) -> None:
    """With the nominal model equal to the plant (scale 1), the realised s_dot is the designed one."""
    plant = UVMSModel(DESCRIPTION, variant=variant)
    law = make_law(method, LAW_PARAMS[method], UVMSModel(DESCRIPTION, variant=variant, scale=1.0))
    x = _inputs()
    out = law.step(0, **x)
    q_ddot = plant.forward_dynamics(x["position"], x["velocity"], out.tau)
    e = x["reference_position"] - x["position"]
    e_dot = x["reference_velocity"] - x["velocity"]
    e_ddot = x["reference_acceleration"] - q_ddot
    if method == "msismc":
        kp, ki, kd, rho, phi = 8.0, 16.0, 1.0, 4.0, 0.1
        s = kp * e + kd * e_dot  # int e = 0 on the first sample
        s_dot = kp * e_dot + ki * e + kd * e_ddot
        assert_allclose(s_dot, -rho * np.tanh(s / phi), atol=1e-9)
    else:
        lam, k, phi = 4.0, 3.0, 0.1
        s = e_dot + lam * e
        assert_allclose(e_ddot + lam * e_dot, -k * np.tanh(s / phi), atol=1e-9)
    assert_allclose(out.surface, s, atol=1e-12)


def test_msismc_integrates_the_error_between_stamps() -> None:
    law = make_law("msismc", LAW_PARAMS["msismc"], NOMINAL)
    x = _inputs()
    law.step(1_000_000, **x)
    out = law.step(3_000_000, **x)  # 2 ms later, same error
    e = x["reference_position"] - x["position"]
    assert_allclose(law.integral, 0.002 * e, atol=1e-15)
    assert_allclose(out.surface, 8.0 * e + 16.0 * 0.002 * e + (x["reference_velocity"] - x["velocity"]), atol=1e-12)


@pytest.mark.parametrize("method", sorted(MULTIBODY_LAWS))
def test_law_rejects_bad_input_and_keeps_its_state(method: str) -> None:
    law = make_law(method, LAW_PARAMS[method], NOMINAL)
    x = _inputs()
    first = law.step(1_000_000, **x)
    bad = dict(x, velocity=np.array([0.0, math.nan, 0.0, 0.0, 0.0]))
    with pytest.raises(MessageRejected):
        law.step(2_000_000, **bad)
    with pytest.raises(MessageRejected):
        law.step(1_000_000, **x)  # stale stamp
    with pytest.raises(MessageRejected):
        law.step(2_000_000, **dict(x, position=[0.0] * 3))
    again = make_law(method, LAW_PARAMS[method], NOMINAL)
    again.step(1_000_000, **x)
    assert_allclose(law.step(2_000_000, **x).tau, again.step(2_000_000, **x).tau, rtol=0, atol=0)
    assert first.tau.shape == (5,)


def test_law_parameter_rules() -> None:
    with pytest.raises(ParameterError, match="method"):
        make_law("pid", {}, NOMINAL)
    with pytest.raises(ParameterError, match="method"):
        law_parameters("pid")
    with pytest.raises(ParameterError, match=r"rho / msismc.phi <= 0.5"):
        make_law("msismc", {**LAW_PARAMS["msismc"], "msismc.rho": [300.0], "msismc.phi": [0.1]}, NOMINAL)
    with pytest.raises(ParameterError, match=r"k / smc.phi <= 0.5"):   # Table 3 at dt = 1 ms
        make_law("smc", {**LAW_PARAMS["smc"], "smc.k": [20.0], "smc.phi": [0.0008]}, NOMINAL)
    with pytest.raises(ParameterError, match=r"smc.lambda\[2\]"):
        make_law("smc", {**LAW_PARAMS["smc"], "smc.lambda": [1.0, 1.0, -1.0, 1.0, 1.0]}, NOMINAL)
    with pytest.raises(ParameterError, match="expected 1 or 5"):
        make_law("smc", {**LAW_PARAMS["smc"], "smc.k": [1.0, 2.0]}, NOMINAL)


def test_gains_are_read_in_the_paper_order() -> None:
    law = make_law("smc", {**LAW_PARAMS["smc"], "smc.lambda": [1.0, 2.0, 3.0, 4.0, 5.0]}, NOMINAL)
    assert_allclose(law.config.lam, model_from_paper([1.0, 2.0, 3.0, 4.0, 5.0]))
    assert_allclose(law.config.lam, [4.0, 5.0, 1.0, 2.0, 3.0])


def test_conditional_integration_freezes_the_integral_outside_the_layer() -> None:
    params = {**LAW_PARAMS["msismc"], "msismc.conditional_integration": True}
    law = make_law("msismc", params, NOMINAL)
    x = _inputs()
    x["reference_velocity"] = x["velocity"].copy()  # e_dot = 0: s = Kp e + Ki int e
    x["reference_position"] = x["position"] + np.array([1.0, 0.001, -1.0, 0.002, 0.0])
    law.step(0, **x)
    law.step(1_000_000, **x)
    e = x["reference_position"] - x["position"]
    inside = np.abs(8.0 * e + 16.0 * 0.001 * e) <= 0.1
    assert_allclose(law.integral, np.where(inside, 0.001 * e, 0.0), atol=1e-15)
    assert inside.tolist() == [False, True, False, True, True]
    literal = make_law("msismc", LAW_PARAMS["msismc"], NOMINAL)
    literal.step(0, **x)
    literal.step(1_000_000, **x)
    assert_allclose(literal.integral, 0.001 * e, atol=1e-15)


# --- channels: what the in-process runner writes is what a reader decodes -----------------------


def test_channels_as_read_equal_the_message_round_trip() -> None:
    """Every UVMS channel's ``as_read`` shortcut gives what its decoder returns for its encoded bytes, bit
    for bit, and refuses a NaN as the decoder does."""
    frames = FrameIds()
    q, v = RNG.uniform(-2, 2, 5), RNG.uniform(-2, 2, 5)
    values = [
        (joint_states_channel(), (q, v)),
        (joint_reference_channel(), (q, v, RNG.uniform(-2, 2, 5))),
        (coordinate_efforts_channel("generalized_force/command"), RNG.uniform(-500, 500, 5)),
        (surface_channel(), RNG.uniform(-5, 5, 5)),
        (actuator_efforts_channel("actuators/command"), RNG.uniform(-500, 500, 5)),
        (odometry_channel(frames), (q, v)),
    ]
    for channel, value in values:
        shortcut = channel.as_read
        assert shortcut is not None
        round_trip = channel.__class__(channel.topic, channel.msg_type, channel.encode, channel.decode)
        assert shortcut(2_000_000, value) == round_trip.read_back(2_000_000, value), channel.topic
    with pytest.raises(MessageRejected):
        joint_states_channel().read_back(0, ([math.nan] * 5, [0.0] * 5))
    with pytest.raises(MessageRejected):
        odometry_channel(frames).read_back(0, ([0.0, 0.0, math.inf, 0.0, 0.0], [0.0] * 5))
