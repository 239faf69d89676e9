"""Unit tests of the seed 000 arm laws (controller_nodes.ftppsmc_is, .nftsmc, .aftsmc on the injected nominal
model) against the formulas of marine_vehicles/arm6/README.md (no ROS, no plant)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from controller_nodes.aftsmc import AFTSMC, AFTSMCConfig
from controller_nodes.ftppsmc_is import FTPPSMCIS, BHPSurface, FTPPSMCConfig, implicit_robust
from controller_nodes.ftppsmc_is import funnel as funnel_1
from controller_nodes.ftppsmc_is import mapping as mapping_1
from controller_nodes.ftppsmc_is import ppf as ppf_1
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.arm6.description import load_arm6_description
from marine_vehicles.arm6.nominal import NominalArm6
from marine_vehicles.arm6.roles import LAWS, law_spec, make_law

DESC = load_arm6_description()
#: The nominal model the laws of these tests get (the shipped arm6.yaml).
MODEL = NominalArm6(DESC)
LIMIT = np.array(DESC.torque_limit)
ppf = np.vectorize(ppf_1)          # the cores work per joint on floats; the tests check six at once
mapping = np.vectorize(mapping_1)


def funnel(*args):
    out = np.vectorize(funnel_1)(*args)
    return tuple(out[0:3]), tuple(out[3:6])


RHO0 = np.array([1.27, 0.5, 0.3, 0.2, 0.1, 0.08])
RHO_INF = np.full(6, 0.01)


def _inputs(q, qdot=None, q_d=None):
    zero = [0.0] * 6
    return {"position": list(q), "velocity": list(qdot if qdot is not None else zero),
            "reference_position": list(q_d if q_d is not None else zero), "reference_velocity": zero,
            "reference_acceleration": zero}


# --- PPF --------------------------------------------------------------------------------------------

def test_ppf_values_and_zero_slopes_at_both_ends():
    rho, drho, ddrho = ppf(0.0, RHO0, RHO_INF, 2.0, 3.0)
    np.testing.assert_allclose(rho, RHO0, rtol=1e-15)
    np.testing.assert_array_equal(drho, 0.0)
    rho_t, drho_t, _ = ppf(2.0 - 1e-12, RHO0, RHO_INF, 2.0, 3.0)
    np.testing.assert_allclose(rho_t, RHO_INF, atol=1e-12)
    np.testing.assert_allclose(drho_t, 0.0, atol=1e-9)
    after = ppf(2.5, RHO0, RHO_INF, 2.0, 3.0)
    np.testing.assert_array_equal(after[0], RHO_INF)
    np.testing.assert_array_equal(after[1], 0.0)
    # the formula of README.md eq. (10) at an interior point
    t = 0.7
    expected = (RHO0 - RHO_INF) * (1 - t / 2.0) ** 3 * (1 + 3 * t / 2.0) + RHO_INF
    np.testing.assert_allclose(ppf(t, RHO0, RHO_INF, 2.0, 3.0)[0], expected, rtol=1e-14)
    assert ddrho[0] < 0.0


@pytest.mark.parametrize("t", [0.1, 0.6, 1.3, 1.9])
def test_ppf_slope_and_curvature_match_finite_differences(t):
    h = 1e-6
    rho, drho, ddrho = ppf(t, RHO0, RHO_INF, 2.0, 3.0)
    plus, minus = ppf(t + h, RHO0, RHO_INF, 2.0, 3.0), ppf(t - h, RHO0, RHO_INF, 2.0, 3.0)
    np.testing.assert_allclose(drho, (plus[0] - minus[0]) / (2 * h), rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(ddrho, (plus[1] - minus[1]) / (2 * h), rtol=1e-5, atol=1e-7)
    assert np.all(drho < 0.0)      # the funnel only shrinks


def test_funnel_leading_side_follows_the_initial_error():
    rho, drho, ddrho = ppf(0.5, RHO0, RHO_INF, 2.0, 3.0)
    side = np.array([-1.0, 1.0, -1.0, 1.0, -1.0, 1.0])
    (low, dlow, _), (up, dup, _) = funnel(rho, drho, ddrho, RHO_INF, 0.1, side)
    over = RHO_INF + 0.1 * (rho - RHO_INF)
    np.testing.assert_allclose(np.where(side < 0, low, up), rho)
    np.testing.assert_allclose(np.where(side < 0, up, low), over)
    np.testing.assert_allclose(np.where(side < 0, dup, dlow), 0.1 * drho)


# --- mapping ----------------------------------------------------------------------------------------

def test_mapping_zero_monotone_and_inverse():
    beta_l, beta_u = np.full(6, 0.9), np.full(6, 0.2)
    np.testing.assert_array_equal(mapping(np.zeros(6), beta_l, beta_u), 0.0)
    e = np.array([-0.85, -0.4, -0.01, 0.01, 0.1, 0.19])
    z = mapping(e, beta_l, beta_u)
    assert np.all(np.diff(z) > 0.0)
    big = np.exp(2.0 * z)
    back = (big - 1.0) / (1.0 / beta_l + big / beta_u)     # closed-form inverse of the mapping, eq. (12)
    np.testing.assert_allclose(back, e, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(z, 0.5 * (np.log(1 + e / beta_l) - np.log(1 - e / beta_u)), rtol=1e-13)
    assert mapping(np.array([0.2 * (1 - 1e-9)]), beta_l[:1], beta_u[:1])[0] > 9.0   # barrier at the bound


# --- BHP surface and its non-singular patch ---------------------------------------------------------

def test_bhp_patch_matches_value_slope_and_curvature_at_phi():
    scalar = BHPSurface(4.0, 2.0, 0.75, 2.0, 0.8, 0.05)
    surface = SimpleNamespace(value_and_slope=np.vectorize(scalar.value_and_slope), l1=scalar.l1)
    phi, h = 0.05, 1e-7
    inside, outside = np.array([phi - h]), np.array([phi + h])
    (v_in, s_in), (v_out, s_out) = surface.value_and_slope(inside), surface.value_and_slope(outside)
    assert abs(v_in[0] - v_out[0]) < 1e-5
    assert abs(s_in[0] - s_out[0]) < 1e-4
    # curvature from slopes a little further on each side
    d = 1e-6
    def slope(z):
        return surface.value_and_slope(np.array([z]))[1][0]
    curv_in = (slope(phi - d) - slope(phi - 2 * d)) / d
    curv_out = (slope(phi + 2 * d) - slope(phi + d)) / d
    assert curv_in == pytest.approx(curv_out, rel=1e-3)
    # outside: the formula of eq. (13), odd in z
    z = np.array([-1.6, -0.3, 0.3, 1.6])
    value, slope = surface.value_and_slope(z)
    np.testing.assert_allclose(value, np.sign(z) * (4 * np.abs(z) ** 0.75 + 2 * np.abs(z) ** 2) ** 0.8, rtol=1e-14)
    np.testing.assert_allclose(value[:2], -value[:1:-1])
    np.testing.assert_allclose(slope[:2], slope[:1:-1])
    # no singular slope at 0 (the reason for the patch)
    v0, s0 = surface.value_and_slope(np.array([0.0]))
    assert v0[0] == 0.0 and math.isfinite(s0[0]) and s0[0] == pytest.approx(surface.l1)


# --- the laws ---------------------------------------------------------------------------------------

def test_ftppsmc_torque_within_limits_and_funnel_positive_for_large_errors():
    law = make_law("ftppsmc_is", {})
    rng = np.random.default_rng(3)
    q0 = rng.uniform(-1.0, 1.0, 6)
    out = law.step(0, **_inputs(q0))
    for k in range(1, 50):
        q = q0 + rng.uniform(-0.5, 0.5, 6)
        out = law.step(k * 1_000_000, **_inputs(q, rng.uniform(-3.0, 3.0, 6)))
        assert np.all(np.abs(out.torque) <= LIMIT)
        assert np.all(np.isfinite(out.torque))
        assert np.all(np.array(out.lower) > 0.0) and np.all(np.array(out.upper) > 0.0)


def test_ftppsmc_rejects_nan_wrong_sizes_and_backward_stamps_without_changing_state():
    law, fresh = make_law("ftppsmc_is", {}), make_law("ftppsmc_is", {})
    q = [0.1, -0.2, 0.3, 0.0, 0.1, -0.1]
    law.step(0, **_inputs(q))
    fresh.step(0, **_inputs(q))
    bad = _inputs(q)
    bad["velocity"] = [math.nan] + [0.0] * 5
    with pytest.raises(MessageRejected):
        law.step(1_000_000, **bad)
    short = _inputs(q)
    short["reference_position"] = [0.0] * 5
    with pytest.raises(MessageRejected):
        law.step(1_000_000, **short)
    with pytest.raises(MessageRejected):
        law.step(0, **_inputs(q))
    assert law.step(1_000_000, **_inputs(q)) == fresh.step(1_000_000, **_inputs(q))


def test_auxiliary_system_winds_against_saturation_and_switch_removes_it():
    q = [0.0] * 6
    q_d = [2.0] * 6                               # a large step: the torque saturates
    on = make_law("ftppsmc_is", {})
    off = make_law("ftppsmc_is", {"ftppsmc.auxiliary.enabled": False})
    for k in range(20):
        out_on = on.step(k * 1_000_000, **_inputs(q, q_d=q_d))
        out_off = off.step(k * 1_000_000, **_inputs(q, q_d=q_d))
    assert np.any(np.abs(out_on.demanded) > LIMIT)      # saturated
    zeta = np.array(out_on.auxiliary)
    demanded = np.array(out_on.demanded)
    assert np.all(zeta[demanded > LIMIT] > 0.0) or np.all(zeta[demanded < -LIMIT] < 0.0)
    assert np.any(zeta != 0.0)
    assert out_off.auxiliary == (0.0,) * 6
    # on the saturated joints the wound-up zeta lowers the demand towards the limit
    saturated = np.abs(np.array(out_off.demanded)) > LIMIT
    assert np.all(np.abs(np.array(out_on.demanded))[saturated] < np.abs(np.array(out_off.demanded))[saturated])


def test_implicit_robust_term_solves_its_equation_and_is_the_explicit_one_without_sensitivity():
    for s, previous, d_bar, width, b in ((0.3, 0.0, 4.0, 11.1, 0.0), (-7.0, 1.5, 4.0, 11.1, 0.0),
                                         (0.3, 0.0, 4.0, 1.0, 1.25), (-40.0, 3.9, 8.0, 2.0, 80.0),
                                         (1e3, -4.0, 4.0, 0.5, 1e4)):
        tau = implicit_robust(s, previous, d_bar, width, b)
        assert abs(tau) <= d_bar
        if b == 0.0:
            assert tau == d_bar * math.tanh(s / width)
        else:
            assert tau == pytest.approx(d_bar * math.tanh((s - b * (tau - previous)) / width), abs=1e-12 * d_bar)


def test_implicit_robust_term_settles_where_the_explicit_one_chatters():
    """The sampled sliding variable s_k+1 = s_k + b (load - tau_k) with the loop gain b D_bar / width = 5 > 2:
    the explicit D_bar tanh(s / width) limit-cycles, the implicit evaluation settles on the load."""
    d_bar, width, b, load = 4.0, 1.0, 1.25, 2.5
    histories = {}
    for implicit in (False, True):
        s, tau, history = 0.3, 0.0, []
        for _ in range(200):
            tau = implicit_robust(s, tau, d_bar, width, b) if implicit else d_bar * math.tanh(s / width)
            history.append(tau)
            s += b * (load - tau)
        histories[implicit] = np.array(history)
    assert np.sum(np.abs(np.diff(histories[False][150:]))) > 50.0
    assert np.sum(np.abs(np.diff(histories[True][150:]))) < 1e-6
    assert histories[True][-1] == pytest.approx(load, abs=1e-9)


def test_gain_validation_names_the_rule():
    with pytest.raises(ParameterError, match="k p < 1 < k q"):
        FTPPSMCConfig.from_parameters({"ftppsmc.surface.k": 2.0})
    with pytest.raises(ParameterError, match="rho_inf"):
        FTPPSMCConfig.from_parameters({"ftppsmc.ppf.rho_inf": [0.01, 0.01, 0.0, 0.01, 0.01, 0.01]})
    with pytest.raises(ParameterError, match="d_bar"):
        FTPPSMCConfig.from_parameters({"ftppsmc.robust.d_bar": [1.0, 1.0, -1.0, 1.0, 1.0, 1.0]})
    with pytest.raises(ParameterError, match="phi_q"):
        FTPPSMCConfig.from_parameters({"ftppsmc.robust.phi_q": [0.01] * 5})
    with pytest.raises(ParameterError, match="conservatism"):
        FTPPSMCConfig.from_parameters({"ftppsmc.ppf.conservatism": 1.5})
    with pytest.raises(ParameterError, match="g1 > g2"):
        law_spec("nftsmc").config_class.from_parameters({"nftsmc.g1": 1.2})
    with pytest.raises(ParameterError, match="max_gain"):
        AFTSMCConfig.from_parameters({"aftsmc.max_gain": [1.0, -1.0, 1.0, 1.0, 1.0, 1.0]})
    with pytest.raises(ParameterError, match="ftppsmc_is"):
        law_spec("pid")


@pytest.mark.parametrize("method", sorted(LAWS))
def test_every_law_pushes_against_a_position_error(method):
    nominal = NominalArm6(DESC)
    q = np.array([0.2, 0.4, -0.3, 0.1, 0.5, 0.0])
    law = make_law(method, {})
    q_d = q - 0.05                               # e = +0.05 on every joint, at rest
    out = law.step(0, **_inputs(q, q_d=q_d))
    gravity = nominal.mass_and_bias(q, np.zeros(6))[1]
    push = np.linalg.solve(nominal.mass_and_bias(q, np.zeros(6))[0], np.array(out.torque) - gravity)
    assert np.all(push < 0.0), push              # accelerates every joint back towards q_d
    assert np.all(np.abs(out.torque) <= LIMIT)


def test_aftsmc_fast_term_patch_is_c1_and_gain_adapts():
    law = AFTSMC(AFTSMCConfig.from_parameters({}), MODEL)
    eps, h = law.config.eps_f, 1e-9
    f_in, df_in = law.fast_term(eps - h)
    f_out, df_out = law.fast_term(eps + h)
    assert abs(f_in - f_out) < 1e-6 and abs(df_in - df_out) < 1e-4
    assert law.fast_term(-(eps - h))[0] == -f_in                     # odd
    assert law.fast_term(0.0)[1] == pytest.approx((2 - law.config.r) * eps ** (law.config.r - 1))
    g0 = np.array(law.gain)
    q = [0.3] * 6
    law.step(0, **_inputs(q))
    law.step(1_000_000, **_inputs(q))
    assert np.all(np.array(law.gain) > g0)


def test_ftppsmc_funnel_fixed_by_first_step():
    law = FTPPSMCIS(FTPPSMCConfig.from_parameters({}), MODEL)
    e0 = np.array([-0.8, 0.4, -0.2, 0.1, -0.05, 0.0])
    out = law.step(0, **_inputs(e0))
    rho0 = np.maximum(np.abs(e0) / 0.63, 0.01)
    lead = np.where(e0 >= 0.0, np.array(out.upper), np.array(out.lower))
    np.testing.assert_allclose(lead, rho0, rtol=1e-14)
    assert np.all(np.abs(e0) < 0.9 * lead)       # e(0) starts inside c times its funnel


def test_ftppsmc_config_refuses_a_broken_rule_when_built_directly():
    import dataclasses

    config = FTPPSMCConfig.from_parameters({})
    for change, rule in (({"rho_inf": (0.01,) * 5 + (0.0,)}, "rho_inf"), ({"phi_q": (0.01,) * 5}, "phi_q"),
                         ({"surface": (4.0, 2.0, 0.75, 1.2, 0.8, 0.05)}, "k p < 1 < k q"),
                         ({"reaching": (6.0, 1.2, 2.0, 1.4, 2.0)}, "0 < r1 < 1 < r2"),
                         ({"conservatism": 0.0}, "0 < c <= 1"),
                         ({"implicit_above": math.nan}, "implicit_above")):
        with pytest.raises(ParameterError, match=rule):
            dataclasses.replace(config, **change)
    dataclasses.replace(config)      # the valid config itself rebuilds


def test_baseline_configs_refuse_a_broken_rule_when_built_directly():
    import dataclasses

    from controller_nodes.nftsmc import NFTSMCConfig
    nft, aft = NFTSMCConfig.from_parameters({}), AFTSMCConfig.from_parameters({})
    for config, change, rule in ((nft, {"g2": 2.5}, "g1 > g2"), (nft, {"switching": np.array([1.0] * 5 + [-1.0])},
                                  "switching"), (aft, {"r": 1.0}, "0 < r < 1"),
                                 (aft, {"gamma": np.array([1.0] * 5)}, "gamma")):
        with pytest.raises(ParameterError, match=rule):
            dataclasses.replace(config, **change)
        dataclasses.replace(config)


# --- the model is injected ----------------------------------------------------------------------

class _UnitModel:
    """M_0 = I, n_0 = 0 and limits of 1000 N m: the computed torque is the error acceleration itself."""

    torque_limit = (1000.0,) * 6

    def mass_and_bias(self, q, qdot):
        return np.eye(6), np.zeros(6)

    def solve_mass(self, rhs):
        return np.array(rhs)


@pytest.mark.parametrize("method", sorted(LAWS))
def test_every_law_runs_on_the_model_it_is_given(method):
    spec = law_spec(method)
    config = spec.config_class.from_parameters({})
    q, q_d = [0.2, 0.4, -0.3, 0.1, 0.5, 0.0], [0.15, 0.35, -0.35, 0.05, 0.45, -0.05]
    arm = spec.core_class(config, MODEL).step(0, **_inputs(q, q_d=q_d))
    unit = spec.core_class(config, _UnitModel()).step(0, **_inputs(q, q_d=q_d))
    assert unit.torque == unit.demanded                          # far inside the unit model's limits
    mass, bias = MODEL.mass_and_bias(np.array(q), np.zeros(6))
    if method == "ftppsmc_is":                                   # its robust term is outside M0 (qddot_d + e_ddot)
        assert unit.surface == arm.surface and unit.lower == arm.lower
    else:
        np.testing.assert_allclose(mass @ np.array(unit.demanded) + bias, arm.demanded, rtol=1e-12, atol=1e-9)


def test_the_role_packages_never_import_the_vehicle():
    import subprocess
    import sys

    code = ("import sys; import controller_nodes.ftppsmc_is, controller_nodes.nftsmc, controller_nodes.aftsmc, "
            "controller_nodes.joint_space_law, controller_nodes.arm_models; "
            "print(sorted(m for m in sys.modules if m.startswith(('marine_vehicles', 'marine_tools', 'pinocchio'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]", out
