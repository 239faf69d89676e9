"""UVMS model and plant (seed 003; marine_vehicles/uvms/README.md, "Model"): Pinocchio against an independent
Lagrangian, the open-loop checks of Fig. 2/3, the drag and buoyancy of the physical variant, the plant core,
the model's parameter order (the laws' model interface)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.uvms.description import (
    PAPER_FROM_MODEL,
    load_uvms_description,
    model_from_paper,
    paper_from_model,
    uvms_description_from_mapping,
)
from marine_vehicles.uvms.model import UVMSModel
from marine_vehicles.uvms.plant import UVMSPlant, UVMSPlantConfig, derivative
from plant_sim_node.integration import rk4_integrate

DESCRIPTION = load_uvms_description()
RNG = np.random.default_rng(3)


# --- an independent Lagrangian of the three-body planar chain ----------------------------------


def _bodies(model: UVMSModel) -> list[tuple[float, float, float]]:
    """(mass, Izz about the centre, centre offset along the body x axis) per body."""
    d = model.description
    out = [(model.scale * d.base.mass + model.ballast, model.scale * d.base.izz, 0.0)]
    out += [(model.scale * link.mass, model.scale * link.izz, link.com_x) for link in d.links]
    return out


def _jacobians(model: UVMSModel, q: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """d(centre position)/dq (2x5) and d(angle)/dq (5,) per body, by hand (complex-safe)."""
    d = model.description
    phi = [q[2], q[2] + q[3], q[2] + q[3] + q[4]]
    perp = [np.array([-np.sin(p), np.cos(p)]) for p in phi]
    arms = [d.joint1_offset, d.link_lengths[0]]
    out = []
    for b, (_, _, com) in enumerate(_bodies(model)):
        jp = np.zeros((2, 5), dtype=q.dtype)
        jp[0, 0] = jp[1, 1] = 1.0
        for j in range(3):  # angle j moves every point of bodies >= j
            if j > b:
                continue
            col = com * perp[b]
            for k in range(j, b):  # joint-to-joint segments between joint j and body b's origin
                col = col + arms[k] * perp[k]
            jp[:, 2 + j] = col
        jphi = np.array([0.0, 0.0, 1.0, float(b >= 1), float(b >= 2)])
        out.append((jp, jphi))
    return out


def lagrangian_mass_matrix(model: UVMSModel, q: np.ndarray) -> np.ndarray:
    """M = sum m J^T J + I Jphi^T Jphi."""
    m = np.zeros((5, 5), dtype=q.dtype)
    for (mass, izz, _), (jp, jphi) in zip(_bodies(model), _jacobians(model, q)):
        m = m + mass * jp.T @ jp + izz * np.outer(jphi, jphi)
    return m


def lagrangian_gravity(model: UVMSModel, q: np.ndarray) -> np.ndarray:
    """dV/dq with V = sum m g y_centre."""
    g = model.description.gravity
    return sum(mass * g * jp[1] for (mass, _, _), (jp, _) in zip(_bodies(model), _jacobians(model, q)))


def mass_matrix_derivatives(model: UVMSModel, q: np.ndarray) -> np.ndarray:
    """dM/dq_i (5x5x5) by complex step (exact to rounding)."""
    h = 1e-30
    return np.array([lagrangian_mass_matrix(model, q + 1j * h * np.eye(5)[i]).imag / h for i in range(5)])


def lagrangian_coriolis(model: UVMSModel, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """c_k = sum_ij (dM_kj/dq_i - 1/2 dM_ij/dq_k) v_i v_j (Christoffel symbols)."""
    dm = mass_matrix_derivatives(model, q)
    return np.einsum("ikj,i,j->k", dm, v, v) - 0.5 * np.einsum("kij,i,j->k", dm, v, v)


@pytest.mark.parametrize("variant", ["replica", "physical"])
def test_mass_gravity_coriolis_against_lagrangian(variant: str) -> None:
    model = UVMSModel(DESCRIPTION, variant=variant)
    for _ in range(5):
        q = RNG.uniform(-2.0, 2.0, 5)
        v = RNG.uniform(-2.0, 2.0, 5)
        assert_allclose(model.mass_matrix(q), lagrangian_mass_matrix(model, q), atol=1e-8, rtol=0)
        assert_allclose(model.gravity(q), lagrangian_gravity(model, q), atol=1e-8, rtol=0)
        assert_allclose(model.coriolis_matrix(q, v) @ v, lagrangian_coriolis(model, q, v), atol=1e-8, rtol=0)
        np.linalg.cholesky(model.mass_matrix(q))  # positive definite


def test_mass_dot_minus_two_c_is_skew() -> None:
    model = UVMSModel(DESCRIPTION, variant="physical")
    for _ in range(5):
        q = RNG.uniform(-2.0, 2.0, 5)
        v = RNG.uniform(-2.0, 2.0, 5)
        m_dot = np.einsum("ijk,i->jk", mass_matrix_derivatives(model, q), v)
        n = m_dot - 2.0 * model.coriolis_matrix(q, v)
        assert_allclose(n + n.T, 0.0, atol=1e-8)
        assert np.abs(n).max() > 1e-3  # not trivially zero


def test_nominal_model_is_85_percent() -> None:
    true = UVMSModel(DESCRIPTION, variant="physical")
    nominal = UVMSModel(DESCRIPTION, variant="physical", scale=0.85)
    q = RNG.uniform(-1.0, 1.0, 5)
    v = RNG.uniform(-1.0, 1.0, 5)
    assert_allclose(nominal.mass_matrix(q), 0.85 * true.mass_matrix(q), rtol=1e-12)
    assert_allclose(nominal.hydro_forces(q, v), 0.85 * true.hydro_forces(q, v), rtol=1e-12)


# --- open-loop checks (seed 003 Fig. 2/3) -------------------------------------------------------


def _open_loop(variant: str, seconds: float, state_paper: list[float] | None = None) -> UVMSPlant:
    given = {
        "variant": variant,
        "initial_position": state_paper or [0.0] * 5,
        "disturbance.amplitude": 0.0,
        "control_period": 0.01,
        "integration_step": 0.01,
        "duration": seconds,
    }
    plant = UVMSPlant(UVMSPlantConfig.from_parameters(given))
    while not plant.finished:
        plant.step([0.0] * 5)
    return plant


def test_replica_falls_freely_for_zero_input() -> None:
    plant = _open_loop("replica", 5.0)
    assert plant.time_ns == 5_000_000_000
    assert abs(plant.state[1] - (-122.6)) <= 1.0
    assert plant.state[6] == pytest.approx(-49.05, abs=1e-9)
    assert_allclose(plant.state[[0, 2, 3, 4]], 0.0, atol=1e-12)


def test_physical_plant_is_neutral_and_drag_dissipates() -> None:
    plant = _open_loop("physical", 5.0)
    assert abs(plant.state[1]) < 1.0  # ballasted: no 122 m fall
    model = plant.params.model
    assert model.ballast == pytest.approx(70.44 - 31.52, abs=1e-9)
    for _ in range(10):
        q = RNG.uniform(-2.0, 2.0, 5)
        v = RNG.uniform(-2.0, 2.0, 5)
        drag = model.hydro_forces(q, v) - model.hydro_forces(q, np.zeros(5))
        assert float(v @ drag) < 0.0


def test_replica_energy_is_conserved() -> None:
    given = {
        "variant": "replica",
        "initial_position": [0.5, 0.8, -0.4, 0.0, 0.0],
        "initial_velocity": [1.0, -1.0, 2.0, 0.1, 0.1],
        "disturbance.amplitude": 0.0,
        "control_period": 0.001,
        "integration_step": 0.001,
        "duration": 2.0,
    }
    plant = UVMSPlant(UVMSPlantConfig.from_parameters(given))
    model = plant.params.model

    def energy(x: np.ndarray) -> float:
        q, v = x[:5], x[5:]
        return 0.5 * v @ model.mass_matrix(q) @ v + sum(
            mass * model.description.gravity * y
            for mass, y in zip([b[0] for b in _bodies(model)], _centre_heights(model, q))
        )

    e0 = energy(plant.state)
    while not plant.finished:
        plant.step([0.0] * 5)
    assert abs(energy(plant.state) - e0) < 1e-6 * max(1.0, abs(e0))


def _centre_heights(model: UVMSModel, q: np.ndarray) -> list[float]:
    d = model.description
    phi = np.cumsum(q[2:5])
    y0 = q[1]
    y1 = y0 + d.joint1_offset * math.sin(phi[0])
    y2 = y1 + d.link_lengths[0] * math.sin(phi[1])
    return [y0, y1 + d.links[0].com_x * math.sin(phi[1]), y2 + d.links[1].com_x * math.sin(phi[2])]


# --- hydrodynamics ---------------------------------------------------------------------------


def test_drag_at_one_metre_per_second_surge() -> None:
    model = UVMSModel(DESCRIPTION, variant="physical")
    q = np.zeros(5)
    drag = model.hydro_forces(q, np.array([1.0, 0.0, 0.0, 0.0, 0.0])) - model.hydro_forces(q, np.zeros(5))
    # base face 0.81 x 0.42 m plus the two link end faces 0.04 x 0.12 m: 1/2 rho Cd A = 174.9 N
    assert drag[0] == pytest.approx(-174.9, abs=1e-9)
    assert_allclose(drag[1:], 0.0, atol=1e-9)


def _naive_hydro(model: UVMSModel, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Strip drag + buoyancy, point by point with explicit world positions and a finite-difference Jacobian."""
    d = model.description
    rho, cd, g, n = d.water_density, model.scale * d.drag_coefficient, d.gravity, d.strips_per_face

    def world(qq: np.ndarray, b: int, r: np.ndarray) -> np.ndarray:
        phi = np.cumsum(qq[2:5])
        o = qq[0:2].copy()
        arms = [d.joint1_offset, d.link_lengths[0]]
        for k in range(b):
            o = o + arms[k] * np.array([math.cos(phi[k]), math.sin(phi[k])])
        c, s = math.cos(phi[b]), math.sin(phi[b])
        return o + np.array([[c, -s], [s, c]]) @ r

    def jac(b: int, r: np.ndarray) -> np.ndarray:
        h = 1e-6
        return np.array([(world(q + h * e, b, r) - world(q - h * e, b, r)) / (2 * h) for e in np.eye(5)]).T

    out = np.zeros(5)
    for b, body in enumerate(d.bodies):
        phi_b = float(np.sum(q[2 : 3 + b]))
        rot = np.array([[math.cos(phi_b), -math.sin(phi_b)], [math.sin(phi_b), math.cos(phi_b)]])
        for normal, span, along in (
            (np.array([1.0, 0.0]), body.ly, np.array([0.0, 1.0])),
            (np.array([0.0, 1.0]), body.lx, np.array([1.0, 0.0])),
        ):
            for k in range(n):
                r = np.array([body.com_x, 0.0]) + ((k + 0.5) / n - 0.5) * span * along
                jb = jac(b, r)
                vn = float((rot @ normal) @ (jb @ v))
                force = (-0.5 * rho * cd * body.lz * span / n * abs(vn) * vn) * (rot @ normal)
                out += jb.T @ force
        centre = np.array([body.com_x, 0.0])
        out += jac(b, centre).T @ np.array([0.0, model.scale * rho * body.volume * g])
    return out


def test_vectorised_hydro_equals_naive_strips() -> None:
    model = UVMSModel(DESCRIPTION, variant="physical", scale=0.85)
    for _ in range(3):
        q = RNG.uniform(-2.0, 2.0, 5)
        v = RNG.uniform(-2.0, 2.0, 5)
        assert_allclose(model.hydro_forces(q, v), _naive_hydro(model, q, v), atol=1e-6, rtol=1e-8)


def test_replica_has_no_hydro() -> None:
    model = UVMSModel(DESCRIPTION, variant="replica")
    assert_allclose(model.hydro_forces(np.ones(5), np.ones(5)), 0.0)


# --- plant core ------------------------------------------------------------------------------


def test_permutation_round_trip() -> None:
    paper = np.array([0.1, 0.2, 0.3, 4.0, 5.0])  # theta0 theta1 theta2 x y
    model = model_from_paper(paper)
    assert_allclose(model, [4.0, 5.0, 0.1, 0.2, 0.3])
    assert_allclose(paper_from_model(model), paper)
    assert PAPER_FROM_MODEL == (2, 3, 4, 0, 1)
    # the laws' model interface (controller_nodes.multibody_models.MultibodyModel) converts the same way
    uvms = UVMSModel(DESCRIPTION)
    assert uvms.nv == 5
    assert_allclose(uvms.from_parameter_order(paper), model, rtol=0, atol=0)
    assert_allclose(uvms.to_parameter_order(model), paper, rtol=0, atol=0)


def test_actuation_matrix_and_generalized_force_agree() -> None:
    for _ in range(5):
        theta0 = RNG.uniform(-3, 3)
        u = RNG.uniform(-500, 500, 5)
        assert_allclose(DESCRIPTION.generalized_force(theta0, u), DESCRIPTION.actuation_matrix(theta0) @ u, atol=1e-9)
    # T1 = T2 = 1 at theta0 = 0: pure surge, no moment; T2 - T1 = 2: moment 2 R
    assert_allclose(DESCRIPTION.generalized_force(0.0, [1, 1, 0, 0, 0]), [2, 0, 0, 0, 0], atol=1e-12)
    assert_allclose(DESCRIPTION.generalized_force(0.0, [-1, 1, 0, 0, 0]), [0, 0, 0.6, 0, 0], atol=1e-12)


def test_plant_limits_the_command_and_rejects_bad_input() -> None:
    plant = UVMSPlant(UVMSPlantConfig.from_parameters({}))
    plant.step([1e4, -1e4, 0.0, 100.0, -100.0])
    assert_allclose(plant.applied, [500, -500, 0, 20, -20])
    with pytest.raises(MessageRejected):
        plant.step([math.nan, 0, 0, 0, 0])
    with pytest.raises(MessageRejected):
        plant.step([0.0] * 4)
    with pytest.raises(ParameterError, match="variant"):
        UVMSPlantConfig.from_parameters({"variant": "flat"})
    with pytest.raises(ParameterError, match="integration_step"):
        UVMSPlantConfig.from_parameters({"control_period": 0.001, "integration_step": 0.0003})


def test_description_rejects_bad_tables() -> None:
    with pytest.raises(ParameterError, match="links"):
        uvms_description_from_mapping({"base": {}, "thrusters": {}, "links": []})


def test_rk4_integration_is_fourth_order() -> None:
    model = UVMSModel(DESCRIPTION, variant="physical")
    cfg = UVMSPlantConfig.from_parameters({"disturbance.amplitude": 0.0})
    params = UVMSPlant(cfg).params
    x0 = cfg.initial_state.tolist()
    u = [0.0] * 5

    def run(h: float, t_end: float = 0.2) -> np.ndarray:
        return np.array(rk4_integrate(derivative, 0.0, x0, u, params, step=h, steps=int(round(t_end / h))))

    ref = run(0.0005)
    e1 = np.abs(run(0.02) - ref).max()
    e2 = np.abs(run(0.01) - ref).max()
    assert model.variant == "physical"
    assert 10.0 < e1 / e2 < 24.0  # ~16 for fourth order
