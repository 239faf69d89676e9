"""Model tests of the seed 000 arm (marine_vehicles/arm6/README.md "Model").

Energy drift without dissipation, energy loss with drag, M symmetric positive definite, ABA
against the CRBA solve, buoyancy as reduced gravity to 1e-12, the 4-point drag quadrature
against 64 points, and the plant's acceleration against an independent spatial Newton-Euler of
the same table written here in plain numpy (no Pinocchio).  The fast path against the formulations
it replaced: tests/vehicles/arm6/test_fast_path.py.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.arm6.description import load_arm6_description
from marine_vehicles.arm6.model import Arm6Dynamics, MorisonDrag, build_model
from marine_vehicles.arm6.plant import (
    Arm6Plant,
    Arm6PlantConfig,
    Arm6PlantParams,
    derivative,
    disturbance_torque,
    friction_torque,
)

DESC = load_arm6_description()
RNG = np.random.default_rng(20250)
STATES = [(RNG.uniform(-math.pi, math.pi, 6), RNG.uniform(-1.5, 1.5, 6)) for _ in range(8)]


def _plant(**overrides):
    given = {"initial_position": [0.3, 0.8, -0.5, 0.4, 0.9, 0.2], "duration": 3.0}
    given.update(overrides)
    return Arm6Plant(Arm6PlantConfig.from_parameters(given))


# --- the table ----------------------------------------------------------------------------------

def test_table_masses_and_reach_match_the_readme():
    np.testing.assert_allclose(DESC.masses, [12.06, 14.60, 3.39, 9.50, 1.88, 1.91], atol=0.01)
    assert sum(DESC.masses) == pytest.approx(43.35, abs=0.01)
    model = build_model(DESC)
    data = model.createData()
    shoulder = np.array([0.0, 0.0, 0.30])
    reach = []
    for q3 in np.linspace(-math.pi, math.pi, 721):       # elbow sweep; the arm is straight at one q3
        pin.framesForwardKinematics(model, data, np.array([0.3, 0.5, q3, 0.0, 0.0, 0.0]))
        reach.append(np.linalg.norm(data.oMf[model.getFrameId("tool")].translation - shoulder))
    assert max(reach) == pytest.approx(1.20, abs=1e-12)


# --- energy ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("added_mass", ["exact", "augmented"])
def test_energy_drift_without_drag_and_friction(added_mass):
    plant = _plant(added_mass=added_mass, drag=False, friction=False, disturbance=False,
                   initial_velocity=[0.5, -0.3, 0.4, 1.0, -0.8, 1.2])
    dyn = plant.params.dynamics
    e0 = dyn.energy(plant.position, plant.velocity)
    worst = 0.0
    while not plant.finished:
        plant.step(np.zeros(6))
        worst = max(worst, abs(dyn.energy(plant.position, plant.velocity) - e0))
    assert np.max(np.abs(plant.velocity)) > 0.5      # it did move
    assert worst < 1e-6, worst


def test_energy_decreases_with_drag():
    plant = _plant(duration=1.5, drag=True, friction=False, disturbance=False,
                   initial_velocity=[1.0, -1.0, 1.5, 2.0, -2.0, 2.0])
    dyn = plant.params.dynamics
    energies = [dyn.energy(plant.position, plant.velocity)]
    while not plant.finished:
        plant.step(np.zeros(6))
        energies.append(dyn.energy(plant.position, plant.velocity))
    steps = np.diff(energies)
    assert np.all(steps < 1e-9), steps.max()
    assert energies[-1] < energies[0] - 1.0


# --- mass matrix and solvers -----------------------------------------------------------------------

@pytest.mark.parametrize("added_mass", ["exact", "augmented"])
def test_mass_matrix_symmetric_positive_definite(added_mass):
    dyn = Arm6Dynamics(DESC, added_mass=added_mass)
    for q, _ in STATES:
        m = dyn.mass_matrix(q)
        np.testing.assert_allclose(m, m.T, atol=1e-14)
        assert np.linalg.eigvalsh(m).min() > 1e-3


def test_exact_added_mass_raises_the_rigid_mass_matrix():
    dyn = Arm6Dynamics(DESC)
    rigid = build_model(DESC)
    for q, _ in STATES:
        extra = dyn.mass_matrix(q) - pin.crba(rigid, rigid.createData(), q)
        assert np.linalg.eigvalsh(0.5 * (extra + extra.T)).min() > -1e-12   # added mass is PSD


def test_aba_agrees_with_crba_solve():
    model = build_model(DESC)
    data = model.createData()
    for q, v in STATES:
        tau = RNG.uniform(-50.0, 50.0, 6)
        m = pin.crba(model, data, q).copy()
        m = 0.5 * (m + m.T)
        nle = pin.nonLinearEffects(model, data, q, v)
        expected = np.linalg.solve(m, tau - nle)
        np.testing.assert_allclose(pin.aba(model, data, q, v, tau), expected, rtol=1e-10, atol=1e-10)


def test_buoyancy_equals_reduced_gravity():
    full = build_model(DESC, gravity=DESC.gravity)
    reduced = build_model(DESC)
    df, dr = full.createData(), reduced.createData()
    for q, v in STATES:
        a = RNG.uniform(-2.0, 2.0, 6)
        pin.forwardKinematics(full, df, q)
        fext = pin.StdVec_Force()
        fext.append(pin.Force.Zero())
        for i in range(6):
            up = DESC.water_density * DESC.volumes[i] * DESC.gravity
            force = df.oMi[i + 1].rotation.T @ np.array([0.0, 0.0, up])
            centre = np.asarray(DESC.centre[i])
            fext.append(pin.Force(force, np.cross(centre, force)))
        with_buoyancy = pin.rnea(full, df, q, v, a, fext)
        np.testing.assert_allclose(with_buoyancy, pin.rnea(reduced, dr, q, v, a), rtol=0.0, atol=1e-12)


# --- drag quadrature -------------------------------------------------------------------------------

def test_drag_four_points_against_sixty_four():
    """Joint-space drag torque, relative to its largest entry, over 200 random states.

    The integrand |v_n| v_n has a kink where v_n passes near zero along a link; there 4 Gauss
    points are 1e-3 off (marine_vehicles/arm6/README.md, "Deviations from the paper", Model), elsewhere far below 1e-4.
    """
    dyn = Arm6Dynamics(DESC)
    rng = np.random.default_rng(7)
    quadratures = {n: MorisonDrag(DESC, points=n) for n in (1, 4, 64)}
    errors = {1: [], 4: []}
    for _ in range(200):
        q, v = rng.uniform(-math.pi, math.pi, 6), rng.uniform(-1.5, 1.5, 6)
        jac = dyn.jacobians(q)
        twists = jac @ v
        reference = jac.T @ quadratures[64].wrenches(twists)
        for n in errors:
            errors[n].append(np.abs(jac.T @ quadratures[n].wrenches(twists) - reference).max()
                             / np.abs(reference).max())
    four, one = np.array(errors[4]), np.array(errors[1])
    assert np.median(four) < 1e-5, np.median(four)
    assert np.mean(four < 1e-4) > 0.75, np.mean(four < 1e-4)   # 80 % measured
    assert four.max() < 1e-2
    assert np.median(one) > 0.05        # one point per link is 10-20 % off: the quadrature matters


def test_drag_opposes_motion():
    dyn = Arm6Dynamics(DESC)
    for q, v in STATES:
        jac = dyn.jacobians(q)
        power = float(v @ (jac.T @ dyn.drag.wrenches(jac @ v)))
        assert power < 0.0


# --- friction, disturbance, plant input -------------------------------------------------------------

def test_friction_and_disturbance_formulas():
    params = Arm6PlantParams.build(DESC)
    qdot = np.array([0.0, 0.01, -0.05, 0.2, -1.0, 3.0])
    fc, fv = np.array(DESC.coulomb), np.array(DESC.viscous)
    expected = (fc + 0.3 * fc * np.exp(-(qdot / 0.05) ** 2)) * np.tanh(qdot / 0.02) + fv * qdot
    np.testing.assert_allclose(friction_torque(qdot, params), expected, rtol=1e-15)
    assert friction_torque(np.zeros(6), params).tolist() == [0.0] * 6
    t = 1.7
    a = np.array(DESC.disturbance_amplitude)
    expected_d = a * (np.sin(t + 0.5 * np.arange(6)) + 0.3 * math.sin(5 * t))
    np.testing.assert_allclose(disturbance_torque(t, params), expected_d, rtol=1e-15)


def test_plant_clips_and_counts_saturated_commands_and_rejects_nan():
    plant = _plant(duration=0.01)
    plant.step([500.0, -500.0, 0.0, 0.0, 0.0, 0.0])
    assert plant.applied_torque.tolist() == [150.0, -200.0, 0.0, 0.0, 0.0, 0.0]
    assert plant.saturated_steps == 1
    state = plant.state
    with pytest.raises(MessageRejected):
        plant.step([math.nan, 0.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(MessageRejected):
        plant.step([0.0] * 5)
    np.testing.assert_array_equal(plant.state, state)


def test_plant_parameters_are_validated():
    with pytest.raises(ParameterError, match="integration_step"):
        Arm6PlantConfig.from_parameters({"control_period": 0.001, "integration_step": 0.0003})
    with pytest.raises(ParameterError, match="added_mass"):
        Arm6PlantConfig.from_parameters({"added_mass": "lagged"})
    with pytest.raises(ParameterError, match="initial_position"):
        Arm6PlantConfig.from_parameters({"initial_position": [0.0] * 5})


# --- independent Newton-Euler (plain numpy spatial algebra from the DH table) ----------------------

def _skew(p):
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _crm(v):
    out = np.zeros((6, 6))
    out[:3, :3] = _skew(v[3:])
    out[:3, 3:] = _skew(v[:3])
    out[3:, 3:] = _skew(v[3:])
    return out


def _crf(v):
    return -_crm(v).T


def _newton_euler(q, v, qdd, t):
    """Joint torques that give q_ddot = qdd: rigid body + armature + buoyancy (explicit upward force)
    + Morison drag (per-point loop) + anisotropic added mass (Kirchhoff), body frames from DH."""
    rho_w, g = DESC.water_density, DESC.gravity
    nodes, weights = np.polynomial.legendre.leggauss(4)
    s_axis = np.array([0, 0, 0, 0, 0, 1.0])
    rot = np.eye(3)
    vel, acc = np.zeros(6), np.zeros(6)
    forces, transforms = [], []
    for i in range(6):
        if i == 0:
            e_par, r_par = np.eye(3), np.zeros(3)
        else:
            e_par = _rot_x(DESC.dh_alpha[i - 1])
            r_par = np.array([DESC.dh_a[i - 1], 0.0, DESC.dh_d[i - 1]])
        e = e_par @ _rot_z(q[i])            # child axes in parent coordinates
        x = np.zeros((6, 6))
        x[:3, :3] = e.T
        x[:3, 3:] = -e.T @ _skew(r_par)
        x[3:, 3:] = e.T
        rot = rot @ e
        vel = x @ vel + s_axis * v[i]
        acc = x @ acc + s_axis * qdd[i] + _crm(vel) @ s_axis * v[i]
        # rigid inertia of the cylinder at the joint origin
        m, r, length = DESC.masses[i], DESC.radius[i], DESC.length[i]
        a = np.array(DESC.axis[i])
        c = np.array(DESC.centre[i])
        ic = m * (3 * r * r + length * length) / 12 * (np.eye(3) - np.outer(a, a)) + 0.5 * m * r * r * np.outer(a, a)
        inertia = np.block([[m * np.eye(3), -m * _skew(c)], [m * _skew(c), ic - m * _skew(c) @ _skew(c)]])
        # added mass at the centre, moved to the origin
        ma = DESC.added_mass_coefficient * rho_w * DESC.volumes[i]
        normal = np.eye(3) - np.outer(a, a)
        a_c = np.block([[ma * normal, np.zeros((3, 3))], [np.zeros((3, 3)), ma * length ** 2 / 12 * normal]])
        shift = np.block([[np.eye(3), -_skew(c)], [np.zeros((3, 3)), np.eye(3)]])
        added = shift.T @ a_c @ shift
        f = inertia @ acc + _crf(vel) @ inertia @ vel + added @ acc + _crf(vel) @ added @ vel
        # weight and buoyancy, both explicit, at the centre
        up = rot.T @ np.array([0.0, 0.0, 1.0])
        lift = (rho_w * DESC.volumes[i] - m) * g * up
        f -= np.concatenate([lift, np.cross(c, lift)])
        # Morison drag, point by point
        for s, w in zip(nodes, weights):
            p = c + s * 0.5 * length * a
            vp = vel[:3] + np.cross(vel[3:], p)
            vn = vp - (vp @ a) * a
            force = -0.5 * rho_w * DESC.drag_coefficient * 2 * r * np.linalg.norm(vn) * vn * w * 0.5 * length
            f -= np.concatenate([force, np.cross(p, force)])
        forces.append(f)
        transforms.append(x)
    tau = np.zeros(6)
    for i in reversed(range(6)):
        tau[i] = forces[i][5] + DESC.armature[i] * qdd[i]
        if i > 0:
            forces[i - 1] = forces[i - 1] + transforms[i].T @ forces[i]
    return tau


def test_plant_against_independent_newton_euler():
    params = Arm6PlantParams.build(DESC)
    for k, (q, v) in enumerate(STATES):
        u = RNG.uniform(-20.0, 20.0, 6)
        t = 0.37 * k
        xdot = np.array(derivative(t, tuple(np.concatenate([q, v]).tolist()), u.tolist(), params))
        np.testing.assert_array_equal(xdot[:6], v)
        applied = u - friction_torque(v, params) + disturbance_torque(t, params)
        tau_ne = _newton_euler(q, v, xdot[6:], t)
        np.testing.assert_allclose(tau_ne, applied, rtol=1e-9, atol=1e-9)


def test_fast_variant_differs_from_exact_by_a_bounded_amount():
    exact, fast = Arm6Dynamics(DESC), Arm6Dynamics(DESC, added_mass="augmented")
    for q, v in STATES:
        tau = RNG.uniform(-20.0, 20.0, 6)
        a_exact, a_fast = np.array(exact.acceleration(q, v, tau)), np.array(fast.acceleration(q, v, tau))
        assert not np.allclose(a_exact, a_fast)
        ratio = np.diag(fast.mass_matrix(q)) / np.diag(exact.mass_matrix(q))
        assert np.all(ratio > 1.0) and np.all(ratio < 1.2)


def test_urdf_export_gives_the_same_kinematics_and_inertia(tmp_path):
    from marine_vehicles.arm6.urdf import urdf_text

    path = tmp_path / "arm6.urdf"
    path.write_text(urdf_text(DESC))
    exported = pin.buildModelFromUrdf(str(path))
    ours = build_model(DESC)
    assert exported.nq == 6
    de, do = exported.createData(), ours.createData()
    for q, _ in STATES:
        pin.framesForwardKinematics(exported, de, q)
        pin.framesForwardKinematics(ours, do, q)
        tool_e, tool_o = de.oMf[exported.getFrameId("tool")], do.oMf[ours.getFrameId("tool")]
        np.testing.assert_allclose(tool_e.translation, tool_o.translation, atol=1e-12)
        np.testing.assert_allclose(tool_e.rotation, tool_o.rotation, atol=1e-12)
        m_e = pin.crba(exported, de, q) + np.diag(DESC.armature)     # URDF has no armature
        np.testing.assert_allclose(m_e, pin.crba(ours, do, q), atol=1e-10)


def test_directly_built_plant_config_is_validated():
    from dataclasses import replace

    config = Arm6PlantConfig.from_parameters({})
    with pytest.raises(ParameterError, match="added_mass"):
        replace(config, added_mass="lagged")
    with pytest.raises(ParameterError, match="initial_position"):
        replace(config, initial_state=(4.0, *config.initial_state[1:]))
    with pytest.raises(ParameterError, match="finite"):
        replace(config, initial_state=(math.nan, *config.initial_state[1:]))
    with pytest.raises(ParameterError, match="1 ms"):
        replace(config, control_period_ns=4_000_000, substeps=2)
