"""The core contract (controller_nodes.contracts): every law and observer takes the stamp positionally and
every other input by keyword, with the names of its Protocol, and returns the Protocol's named result."""

from __future__ import annotations

import inspect
import math

import pytest

from controller_nodes import contracts
from controller_nodes.arm6_laws import ARM6_LAWS
from controller_nodes.ftedo import XAUVObserver, XAUVObserverConfig
from controller_nodes.ndo import NDO, NDOConfig
from controller_nodes.tracking_laws import TRACKING_LAWS, controller_config, make_controller
from controller_nodes.xauv_laws import XAUV_LAWS, make_law

STATE10 = (0.0, 0.0, 10.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0)
ZERO3 = (0.0, 0.0, 0.0)
ZERO5 = (0.0,) * 5


def _keyword_inputs(step) -> list[str]:
    """Names after ``stamp_ns``; fails unless stamp_ns is the one positional input and the rest keyword-only."""
    params = list(inspect.signature(step).parameters.values())
    if params[0].name == "self":
        params = params[1:]
    assert params[0].name == "stamp_ns" and params[0].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD
    assert all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in params[1:]), params
    return [p.name for p in params[1:]]


@pytest.mark.parametrize(("protocol", "cores"), [
    (contracts.XAUVLaw, [entry.core_class for entry in XAUV_LAWS.values()]),
    (contracts.XAUVDisturbanceObserver, [XAUVObserver]),
    (contracts.ROV5Law, sorted({entry.core_class for entry in TRACKING_LAWS.values()}, key=lambda c: c.__name__)),
    (contracts.ROV5DisturbanceObserver, [NDO]),
    (contracts.Arm6Law, [entry.core_class for entry in ARM6_LAWS.values()]),
])
def test_every_core_has_its_protocols_keyword_only_step(protocol, cores) -> None:
    expected = _keyword_inputs(protocol.step)
    for core in cores:
        assert _keyword_inputs(core.step) == expected, core


@pytest.mark.parametrize("method", list(XAUV_LAWS))
def test_xauv_laws_return_control_output(method: str) -> None:
    out = make_law(method, {}).step(5, state=STATE10, command=(1.2, 0.0, 0.0), command_rates=ZERO3,
                                    estimate_forces=ZERO3)
    assert isinstance(out, contracts.ControlOutput) and out.stamp_ns == 5


@pytest.mark.parametrize("method", list(TRACKING_LAWS))
def test_rov5_laws_return_rov5_control_output(method: str) -> None:
    law = make_controller(controller_config({"method": method}))
    behind = {"eta": ZERO5, "nu": ZERO5, "eta_r": (1.0, 0.0, 0.0, 0.0, 0.0), "eta_r_dot": ZERO5, "eta_r_ddot": ZERO5}
    law.step(5, **behind)
    out = law.step(10_000_005, **behind)
    assert isinstance(out, contracts.TrackingOutput) and out.stamp_ns == 10_000_005
    # 1 m behind the reference in x: every law pushes forward (X > 0; the BFTSMC's tau_s from its second sample)
    assert out.wrench[0] > 0.0 and out.surface[0] < 0.0


@pytest.mark.parametrize("method", list(ARM6_LAWS))
def test_arm6_laws_return_arm6_control_output(method: str) -> None:
    from controller_nodes.arm6_laws import make_law as make_arm6_law
    zero6 = (0.0,) * 6
    out = make_arm6_law(method, {}).step(5, position=zero6, velocity=zero6, reference_position=(0.1,) * 6,
                                         reference_velocity=zero6, reference_acceleration=zero6)
    assert isinstance(out, contracts.Arm6ControlOutput) and out.stamp_ns == 5
    assert all(s < 0.0 for s in out.surface)     # 0.1 rad short of the reference: e < 0 on every joint


def test_observers_return_named_results() -> None:
    obs = XAUVObserver(XAUVObserverConfig.from_parameters({})).step(5, state=STATE10, fins=(0.0,) * 4, thrust=3.0)
    assert isinstance(obs, contracts.ObserverOutput) and obs.stamp_ns == 5
    ndo = NDO(NDOConfig.from_parameters({})).step(5, eta=ZERO5, nu=ZERO5, wrench=ZERO5)
    assert isinstance(ndo, contracts.NDOOutput) and ndo.stamp_ns == 5 and ndo.estimate == ZERO5


# --- configs validate themselves: building one directly cannot skip the rules --------------------

def _configs():
    from controller_nodes.ftedo import XAUVObserverConfig
    from controller_nodes.xauv_backstepping import XAUVBacksteppingConfig
    from controller_nodes.xauv_fttsmc import XAUVFTTSMCConfig
    from controller_nodes.xauv_fuzzy_pid import XAUVFuzzyPIDConfig
    from controller_nodes.xauv_ismc import XAUVISMCConfig
    bft = controller_config({"method": "bftsmc"})
    smc = controller_config({"method": "smc"})
    afsmc = controller_config({"method": "afsmc"})
    from allocator_node.xauv_allocation import XAUVAllocatorConfig
    from guidance_node.xauv_guidance import XAUVGuidanceConfig
    from guidance_node.xauv_reference import XAUVReferenceConfig
    from marine_vehicles.rov5.reference import ROV5ReferenceConfig
    fpid = XAUVFuzzyPIDConfig.from_parameters({})
    ftt = XAUVFTTSMCConfig.from_parameters({})
    path = XAUVReferenceConfig.from_parameters({"reference.type": "path",
                                                "reference.waypoints": [0.0, 0.0, 0.0, 10.0, 0.0, 0.0]})
    return [
        (XAUVGuidanceConfig.from_parameters({}), {"xi1": 0.001}, r"k3 - 1/\(2 xi1\) > 0"),
        (XAUVGuidanceConfig.from_parameters({}), {"los_law": "nope"}, "los_law in"),
        (XAUVReferenceConfig.from_parameters({}), {"velocity": (0.0, 0.0, 0.0)}, r"\|p_d_dot\| > reference.min_speed"),
        (path, {"waypoints": ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))}, "coincide"),
        (path, {"path_speed": 0.0}, "path_speed > 0"),
        (ROV5ReferenceConfig.from_parameters({}), {"sin_amplitude": (1.0, 1.0, 1.0, 1.6, 1.0)}, r"\|theta_r\| < pi/2"),
        (ROV5ReferenceConfig.from_parameters({}), {"offset": (0.0, math.nan, 0.0, 0.0, 0.0)}, r"offset\[1\]"),
        (XAUVAllocatorConfig.from_parameters({}), {"xi_min": 0.9, "xi_max": 0.5}, "xi_min <= xi_max"),
        (XAUVAllocatorConfig.from_parameters({}), {"initial_fins": (0.0, 0.0, 0.0, 2.0)}, "max_angle"),
        (XAUVAllocatorConfig.from_parameters({}), {"control_period_ns": 0}, "control_period > 0"),
        (bft, {"max_wrench": (1.0, 1.0, 0.0, 1.0, 1.0)}, r"max_wrench .* > 0"),
        (bft.gains, {"rho": (5.0, 5.0, -1.0, 5.0, 5.0)}, r"bftsmc.rho\[2\] > 0"),
        (bft.gains, {"mu_eta": 0.0}, "mu_eta > 0"),
        (smc.gains, {"boundary_layer": -0.1}, "boundary_layer >= 0"),
        (afsmc.gains, {"leakage": -1.0}, "leakage >= 0"),
        (afsmc.gains.rules, {"centres": (-1.0, 0.0, -0.5, 0.5, 1.0)}, "strictly increasing"),
        (NDOConfig.from_parameters({}), {"gain": (80.0, 0.0, 80.0, 80.0, 80.0)}, r"gain\[1\] > 0"),
        (ftt, {"gains": {**ftt.gains, "r6": 1.0}}, "0 < r6 < 1"),
        (ftt, {"sigmas": (100.0, 0.001, 100.0)}, r"k9 - 1/\(2 sigma2\) > 0"),
        (ftt, {"integration_band": (0.05, 0.0, 0.02)}, r"integration_band\[1\] > 0"),
        (XAUVObserverConfig.from_parameters({}), {"lipschitz": (1.0, 1.0, -1.0, 1.0, 1.0)}, r"lipschitz\[r\] > 0"),
        (XAUVISMCConfig.from_parameters({}), {"rho0": (1.0, 1.0, 1.0)}, "rho0 <= rho_max"),
        (XAUVBacksteppingConfig.from_parameters({}), {"epsilon": (0.05, 0.0, 0.05)}, r"epsilon\[q\] > 0"),
        (fpid, {"k0": ((0.0, 1.0, 1.0), *fpid.k0[1:])}, r"kp0\[u\] > 0"),
    ]


def test_every_config_refuses_a_broken_rule_when_built_directly() -> None:
    import dataclasses

    from marine_msgs_py.errors import ParameterError
    for config, change, rule in _configs():
        with pytest.raises(ParameterError, match=rule):
            dataclasses.replace(config, **change)
        dataclasses.replace(config)          # the valid config itself rebuilds
