"""The fast arm6 dynamics (zero-copy views, fused Gauss-point wrenches through ``fext``, axial rows
from the world Jacobian) is the same model as the formulations it replaced.

Two slow references live here, not in production code: the previous production path (per-link
LOCAL Jacobian getters, the rigid-part split, link wrenches as J^T f) must agree to 1e-12 relative;
the whole-added-mass path (plain rigid model, every A_i as a Kirchhoff wrench through ``fext``,
M = CRBA + sum J_i^T A_i J_i, a generic solve) to 1e-10.  Both are written from the description
table with their own loops, so a wrong line map, view or sign in the fast path shows.
"""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest

from marine_msgs_py.pinocchio_views import packed_elements
from marine_vehicles.arm6.description import load_arm6_description
from marine_vehicles.arm6.model import Arm6Dynamics, added_mass_inertias, build_model
from marine_vehicles.arm6.plant import Arm6PlantParams, derivative

DESC = load_arm6_description()
LOCAL = pin.ReferenceFrame.LOCAL
RNG = np.random.default_rng(61)
STATES = [(RNG.uniform(-math.pi, math.pi, 6), RNG.uniform(-2.0, 2.0, 6), RNG.uniform(-60.0, 60.0, 6))
          for _ in range(40)]


def _skew(p):
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _crf(twist):
    """Featherstone's x* of a (v, w) twist acting on (f, n) wrenches."""
    v, w = twist[:3], twist[3:]
    out = np.zeros((6, 6))
    out[:3, :3] = _skew(w)
    out[3:, :3] = _skew(v)
    out[3:, 3:] = _skew(w)
    return out


def _jacobians(model, data, q, v):
    pin.computeJointJacobiansTimeVariation(model, data, q, v)
    jac = [pin.getJointJacobian(model, data, i, LOCAL) for i in range(1, 7)]
    rates = [pin.getJointJacobianTimeVariation(model, data, i, LOCAL) @ v for i in range(1, 7)]
    return jac, rates


def _drag_wrench(i, twist):
    """Morison drag on link i at its joint origin: a loop over the Gauss points (README.md eq. (4))."""
    nodes, weights = np.polynomial.legendre.leggauss(DESC.gauss_points)
    a, c = np.asarray(DESC.axis[i]), np.asarray(DESC.centre[i])
    half = 0.5 * DESC.length[i]
    out = np.zeros(6)
    for s, w in zip(nodes, weights):
        p = c + s * half * a
        vp = twist[:3] + np.cross(twist[3:], p)
        vn = vp - (vp @ a) * a
        force = -0.5 * DESC.water_density * DESC.drag_coefficient * 2.0 * DESC.radius[i] * np.linalg.norm(vn) * vn
        force *= w * half
        out += np.concatenate([force, np.cross(p, force)])
    return out


def _axial_line(i):
    """sqrt(m_a) [a, c x a] of link i (its axial velocity row) and K_i with K_i V = V x* that row."""
    root = math.sqrt(DESC.added_mass_coefficient * DESC.water_density * DESC.volumes[i])
    a, c = np.asarray(DESC.axis[i]), np.asarray(DESC.centre[i])
    line = root * np.concatenate([a, np.cross(c, a)])
    return line, lambda twist: _crf(twist) @ line


def previous_acceleration(dyn, q, v, tau):
    """The production path before the fast one: J^T f with per-link Jacobian getters."""
    model, data = dyn.model, dyn.data
    jac, rates = _jacobians(model, data, q, v)
    wrenches = []
    for i in range(6):
        twist = jac[i] @ v
        wrench = _drag_wrench(i, twist) if dyn.drag_on else np.zeros(6)
        if dyn.added_mass == "exact":
            line, cross = _axial_line(i)
            wrench = wrench + line * (line @ rates[i]) + (line @ twist) * cross(twist)
        wrenches.append(wrench)
    generalized = sum(j.T @ f for j, f in zip(jac, wrenches))
    if dyn.added_mass == "augmented":
        return pin.aba(model, data, q, v, tau + generalized)
    rhs = tau - pin.rnea(model, data, q, v, np.zeros(6)) + generalized
    rows = np.array([_axial_line(i)[0] @ jac[i] for i in range(6)])
    mass = np.array(pin.crba(model, data, q)) - rows.T @ rows
    return np.linalg.solve(0.5 * (mass + mass.T), rhs)


def whole_added_mass_acceleration(q, v, tau, *, drag=True):
    """Plain rigid model (reduced gravity), every A_i as Kirchhoff wrench through fext, generic solve."""
    model = build_model(DESC)
    data = model.createData()
    added = added_mass_inertias(DESC)
    jac, rates = _jacobians(model, data, q, v)
    fext = pin.StdVec_Force()
    fext.append(pin.Force.Zero())
    for i in range(6):
        twist = jac[i] @ v
        wrench = (_drag_wrench(i, twist) if drag else np.zeros(6)) - added[i] @ rates[i] \
            - _crf(twist) @ (added[i] @ twist)
        fext.append(pin.Force(wrench))
    bias = pin.rnea(model, data, q, v, np.zeros(6), fext)
    mass = np.array(pin.crba(model, data, q)) + sum(j.T @ a @ j for j, a in zip(jac, added))
    return np.linalg.solve(0.5 * (mass + mass.T), tau - bias)


def _relative(a, b):
    return float(np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(np.asarray(b)).max())


@pytest.mark.parametrize("added_mass", ["exact", "augmented"])
@pytest.mark.parametrize("drag", [True, False])
def test_fast_acceleration_equals_the_previous_formulation(added_mass, drag):
    fast = Arm6Dynamics(DESC, added_mass=added_mass, drag=drag)
    slow = Arm6Dynamics(DESC, added_mass=added_mass, drag=drag)
    worst = max(_relative(fast.acceleration(q, v, tau), previous_acceleration(slow, q, v, tau))
                for q, v, tau in STATES)
    assert worst < 1e-12, worst


@pytest.mark.parametrize("drag", [True, False])
def test_exact_acceleration_equals_the_whole_added_mass_formulation(drag):
    dyn = Arm6Dynamics(DESC, drag=drag)
    worst = max(_relative(dyn.acceleration(q, v, tau), whole_added_mass_acceleration(q, v, tau, drag=drag))
                for q, v, tau in STATES)
    assert worst < 1e-10, worst


def test_mass_matrix_equals_crba_plus_jacobian_added_mass():
    dyn = Arm6Dynamics(DESC)
    rigid = build_model(DESC)
    data = rigid.createData()
    added = added_mass_inertias(DESC)
    for q, v, _ in STATES[:10]:
        jac, _ = _jacobians(rigid, data, q, v)
        expected = np.array(pin.crba(rigid, data, q)) + sum(j.T @ a @ j for j, a in zip(jac, added))
        np.testing.assert_allclose(dyn.mass_matrix(q), 0.5 * (expected + expected.T), rtol=1e-12, atol=1e-12)


def test_evaluations_do_not_leak_state_between_calls():
    """The buffers and views are reused: the same input gives the same bits after other inputs."""
    dyn = Arm6Dynamics(DESC)
    q, v, tau = STATES[0]
    first = np.array(dyn.acceleration(q, v, tau))
    for other_q, other_v, other_tau in STATES[1:6]:
        dyn.acceleration(other_q, other_v, other_tau)
        dyn.mass_matrix(other_q)
    np.testing.assert_array_equal(dyn.acceleration(q, v, tau), first)


def _previous_joint_torque(t, qdot, u):
    """u - tau_f(qdot) + d(t), the two README.md formulas one after the other (the previous code)."""
    out = []
    for i in range(6):
        fc, w = DESC.coulomb[i], qdot[i]
        r = w / DESC.stribeck_velocity
        friction = (fc + (DESC.static_ratio - 1.0) * fc * math.exp(-r * r)) * math.tanh(w / DESC.tanh_velocity) \
            + DESC.viscous[i] * w
        harmonic = DESC.disturbance_harmonic_ratio * math.sin(DESC.disturbance_harmonic_frequency * t)
        disturbance = DESC.disturbance_amplitude[i] * (math.sin(t + DESC.disturbance_phase_step * i) + harmonic)
        out.append(u[i] - friction + disturbance)
    return np.array(out)


def test_plant_derivative_equals_the_previous_formulation():
    params = Arm6PlantParams.build(DESC)
    reference = Arm6Dynamics(DESC)
    for k, (q, v, u) in enumerate(STATES):
        t = 0.123 * k
        x = (*q.tolist(), *v.tolist())
        xdot = derivative(t, x, u.tolist(), params)
        assert xdot[:6] == tuple(v.tolist())
        expected = previous_acceleration(reference, q, v, _previous_joint_torque(t, v, u))
        assert _relative(xdot[6:], expected) < 1e-12


def test_switched_off_terms_leave_the_command_alone():
    params = Arm6PlantParams.build(DESC, friction=False, disturbance=False)
    reference = Arm6Dynamics(DESC)
    for q, v, u in STATES[:10]:
        xdot = derivative(0.7, (*q.tolist(), *v.tolist()), u.tolist(), params)
        assert _relative(xdot[6:], previous_acceleration(reference, q, v, u)) < 1e-12


def test_packed_views_follow_pinocchio_and_write_through():
    model = build_model(DESC)
    data = model.createData()
    twists = packed_elements([[data.v[i].vector] for i in range(1, 7)])
    placements = packed_elements([[data.oMi[i].rotation, data.oMi[i].translation] for i in range(1, 7)])
    for q, v, _ in STATES[:3]:
        pin.forwardKinematics(model, data, q, v)
        np.testing.assert_array_equal(twists, np.concatenate([data.v[i].vector for i in range(1, 7)]))
        expected = np.concatenate([np.concatenate([data.oMi[i].rotation.ravel(order="F"), data.oMi[i].translation])
                                   for i in range(1, 7)])
        np.testing.assert_array_equal(placements, expected)
    forces = pin.StdVec_Force()
    for _ in range(7):
        forces.append(pin.Force.Zero())
    view = packed_elements([[forces[i].vector] for i in range(1, 7)])
    view[:] = np.arange(36.0)
    np.testing.assert_array_equal(forces[3].vector, np.arange(12.0, 18.0))


def test_packed_views_refuse_storage_that_is_not_packed():
    block = np.zeros(13)
    with pytest.raises(RuntimeError, match="not packed"):
        packed_elements([[block[6:12]], [block[:6]]])     # the second element before the first
    with pytest.raises(RuntimeError, match="not packed"):
        packed_elements([[block[:6]], [block[7:]]])       # a gap of one double
    with pytest.raises(RuntimeError, match="at least one"):
        packed_elements([])
