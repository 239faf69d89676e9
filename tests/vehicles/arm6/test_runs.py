"""Closed-loop tests of the seed 000 arm in process (``marine_tools.runner.run_scenario``: exact plant,
1 kHz), on short horizons, evaluated from the run's record (``marine_vehicles.arm6.evaluation``).

Every method converges in both cases, FT-PP-SMC-IS never leaves its funnel and never commands a
NaN, applied torques stay within the limits; the auxiliary system is switched off to show what it
buys under saturation; the torque of FT-PP-SMC-IS is smoother than both baselines' (the paper's
claim, torque total variation).  Full-length figures are in marine_vehicles/arm6/README.md "Measured".
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.arm6.evaluation import ArmRun, arm_metrics, run_of
from marine_vehicles.arm6.reference import Arm6Reference, Arm6ReferenceConfig

STEP_HORIZON = 1.6     # s; FT-PP-SMC-IS settles in < 1 s, the slowest baseline (NFTSMC) by 1.5 s
TRACK_HORIZON = 3.0    # s; NFTSMC brings joint 3 under 15 mrad only after 2 s
SCENARIOS = ["arm6_step", "arm6_step_nftsmc", "arm6_step_aftsmc",
             "arm6_ee_track", "arm6_ee_track_nftsmc", "arm6_ee_track_aftsmc"]


@functools.cache
def _run(name: str, aux: bool = True) -> ArmRun:
    overrides = None if aux else {"controller": {"ftppsmc.auxiliary.enabled": False}}
    return run_of(run_scenario(name, overrides=overrides, duration=STEP_HORIZON if "step" in name else TRACK_HORIZON))


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_method_converges_within_the_torque_limits(name):
    run = _run(name)
    e = run.error
    final = np.abs(e[run.t >= run.t[-1] - 0.2]).max(axis=0)
    initial = np.abs(e[0]).max()
    bound = 0.02 * initial if "step" in name else 0.3 * initial     # 16 mrad of 0.8 rad; 15 mrad of 0.05 rad
    assert np.all(final < bound), (name, final)
    assert np.all(np.isfinite(run.torque))
    assert np.all(np.abs(run.torque) <= run.torque_limit)
    assert np.all(np.abs(run.applied) <= run.torque_limit)


@pytest.mark.parametrize("name", ["arm6_step", "arm6_ee_track"])
def test_ftppsmc_never_leaves_its_funnel(name):
    run = _run(name)
    metrics = arm_metrics(run)
    assert metrics.funnel_violations is not None and int(metrics.funnel_violations.sum()) == 0
    assert metrics.nan_commands == 0
    assert np.all(run.lower > 0.0) and np.all(run.upper > 0.0)
    # the funnel is not vacuous: it shrinks to rho_inf (+ delta side) and the error uses it
    assert np.all(run.lower[-1] < 0.05) and np.all(run.upper[-1] < 0.05)
    e = run.error
    use = np.where(e < 0.0, -e / run.lower, e / run.upper)
    assert use.max() > 0.3, use.max()


def test_auxiliary_system_under_saturation():
    """The step saturates joints 1-3 at the start.  Measured (1.6 s, exact plant): the auxiliary
    system shortens the saturated time of joint 2 and leaves settling and the funnel unchanged."""
    with_aux, without = arm_metrics(_run("arm6_step")), arm_metrics(_run("arm6_step", aux=False))
    assert with_aux.saturated_time[1] > 0.1 and without.saturated_time[1] > 0.1       # it does saturate
    assert with_aux.saturated_time[1] < 0.95 * without.saturated_time[1], (with_aux.saturated_time,
                                                                          without.saturated_time)
    assert int(with_aux.funnel_violations.sum()) == int(without.funnel_violations.sum()) == 0
    np.testing.assert_allclose(with_aux.settling_time, without.settling_time, rtol=0.05, atol=0.02)
    assert np.any(_run("arm6_step").zeta != 0.0)


@pytest.mark.parametrize("case", ["arm6_step", "arm6_ee_track"])
def test_ftppsmc_torque_smoother_than_both_baselines(case):
    tv = {m: arm_metrics(_run(case + m)).torque_variation for m in ("", "_nftsmc", "_aftsmc")}
    assert tv[""] < 0.1 * tv["_nftsmc"], tv
    assert tv[""] < 0.1 * tv["_aftsmc"], tv


def test_track_scenarios_start_at_the_ik_solution_plus_the_initial_error():
    for name in ("arm6_ee_track", "arm6_ee_track_nftsmc", "arm6_ee_track_aftsmc"):
        scenario = load_scenario(name)
        reference = Arm6Reference(Arm6ReferenceConfig.from_parameters(scenario.parameters("guidance")))
        q_d0 = np.array(reference.step(0).position)
        offset = np.array(scenario.parameters("plant")["initial_position"]) - q_d0
        np.testing.assert_allclose(np.abs(offset), 0.05, atol=1e-9)


def test_reference_rates_match_finite_differences_of_the_ik():
    reference = Arm6Reference(Arm6ReferenceConfig.from_parameters({"trajectory": "ee_helix"}))
    samples = [reference.step(k * 1_000_000) for k in range(1201)]
    q = np.array([s.position for s in samples])
    qdot = np.array([s.velocity for s in samples])
    qddot = np.array([s.acceleration for s in samples])
    h = 1e-3
    np.testing.assert_allclose((q[2:] - q[:-2]) / (2 * h), qdot[1:-1], atol=2e-6)
    np.testing.assert_allclose((qdot[2:] - qdot[:-2]) / (2 * h), qddot[1:-1], atol=2e-5)
    assert all(s.reachable for s in samples)
    assert np.all(np.abs(q) <= np.pi)
    assert 0.09 < np.abs(q[:, 4]).min() and np.abs(q[:, 4]).max() < 0.79     # away from the wrist singularity


def test_unreachable_target_is_reported_and_held():
    reference = Arm6Reference(Arm6ReferenceConfig.from_parameters(
        {"trajectory": "ee_helix", "helix.centre": [0.75, 0.0, -0.20], "helix.radius": 0.15, "helix.omega": 1.0}))
    first = reference.step(0)
    far = Arm6Reference(Arm6ReferenceConfig.from_parameters(
        {"trajectory": "ee_helix", "helix.centre": [2.5, 0.0, 0.0]}))
    held = far.step(0)
    assert first.reachable and not held.reachable
    assert far.unreachable_count == 1
    assert held.position == tuple(far.config.seed.tolist()) and held.velocity == (0.0,) * 6
    # a reachable reference that becomes unreachable holds its last reached joint reference
    limited = Arm6Reference(Arm6ReferenceConfig.from_parameters(
        {"trajectory": "ee_helix", "step.target": [0.0] * 6,
         "joint_upper": [3.14159, 3.14159, 3.14159, 3.14159, 3.14159, 0.1],
         "joint_lower": [-3.14159, -3.14159, -3.14159, -3.14159, -3.14159, -0.1]}))
    outs = [limited.step(k * 10_000_000) for k in range(100)]
    bad = [k for k, s in enumerate(outs) if not s.reachable]
    assert bad, "joint 6 limited to +-0.1 rad cannot follow the helix"
    k = bad[0]
    assert k > 0 and outs[k].position == outs[k - 1].position and outs[k].acceleration == (0.0,) * 6
    assert all(abs(s.position[5]) <= 0.1 for s in outs)


def test_reference_config_validates_however_it_is_built():
    from dataclasses import replace

    from marine_msgs_py.errors import ParameterError

    config = Arm6ReferenceConfig.from_parameters({"trajectory": "ee_helix"})
    with pytest.raises(ParameterError, match="trajectory"):
        replace(config, trajectory="circle")
    with pytest.raises(ParameterError, match="outside the joint limits"):
        replace(config, target=np.full(6, 3.5), upper=np.full(6, 3.0))
    with pytest.raises(ParameterError, match="ik.seed"):
        replace(config, seed=np.zeros(5))
    with pytest.raises(ParameterError, match="helix.radius"):
        replace(config, radius=-0.1)
    with pytest.raises(ParameterError, match="rotation"):
        replace(config, rotation=2.0 * np.eye(3))
    with pytest.raises(ParameterError, match="step.target"):
        Arm6ReferenceConfig.from_parameters({"step.target": [4.0] * 6, "joint_upper": [3.0] * 6})


def test_step_case_figures_of_the_readme():
    """The step-case table of README.md "Measured" (3 s, full length), to the digits it prints."""
    table = {"arm6_step": ([0.82, 0.97, 0.66, 0.59, 0.61, 0.61], 1.96, [0.031, 0.276, 0.021]),
             "arm6_step_nftsmc": ([1.19, 1.28, 1.15, 1.22, 1.31, 1.40], 2027.0, [0.086, 0.232, 0.071]),
             "arm6_step_aftsmc": ([0.72, 0.86, 0.55, 0.64, 0.64, 0.65], 1492.0, [0.049, 0.370, 0.030])}
    for name, (settling, tv, saturated) in table.items():
        metrics = arm_metrics(run_of(run_scenario(name)))
        np.testing.assert_array_equal(np.round(metrics.settling_time, 2), settling)
        assert round(metrics.torque_variation, 2 if tv < 10 else 0) == tv, (name, metrics.torque_variation)
        np.testing.assert_array_equal(np.round(metrics.saturated_time[:3], 3), saturated)
        if name == "arm6_step":
            assert int(np.sum(metrics.funnel_violations)) == 0
            assert round(float(metrics.overshoot.max()), 2) == 0.07
