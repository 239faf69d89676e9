"""Seed 001 cores against the paper's equations: plant (eq. (4), (46), (47)), target (45), LOS errors
(10)-(15), prescribed-performance transform (16)-(28), laws (29)-(43), and their input checks; the soft
input's feed; the same bits on every CPU."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controller_nodes.pntsmc import PNTSMC_LAWS, VELOCITY_OF_CHANNEL, channel_gains, law_spec
from controller_nodes.pntsmc import make_law as make_law_for
from guidance_node.target_los import TargetLOSConfig, TargetLOSGuidance, los_errors
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.rov5.model import ROV5Model, load_rov5_description
from marine_vehicles.target5.plant import Target5Plant, Target5PlantConfig, derivative
from marine_vehicles.target5.target import TargetPath

#: The laws' nominal model: the seed 004 vehicle's (README.md, "Model").
MODEL = ROV5Model(load_rov5_description())
CONFIG = TargetLOSConfig.from_parameters({})
PLANT = Target5PlantConfig.from_parameters({})
TARGET = TargetPath.from_parameters({})
# a generic state (pitched, moving, target off to one side) and its time
X0 = (0.2, 4.6, 99.95, 0.12, 0.9, 0.6, -0.15, 0.1, 0.05, -0.12)
T0 = 2.3


def make_law(method: str, parameters: dict):
    return make_law_for(method, parameters, MODEL)


def _state_at(h: float) -> tuple[np.ndarray, float]:
    """X0 moved along the true plant's flow by h seconds (first order is enough for central differences)."""
    xd = np.array(derivative(T0, X0, (100.0, 50.0, 20.0, -30.0), PLANT.params))
    return np.array(X0) + h * xd, T0 + h


def _los_at(h: float):
    x, t = _state_at(h)
    tg = TARGET.at(t)
    return los_errors(x[:5], x[5:], tg.position, tg.velocity)


# --- plant -------------------------------------------------------------------------------------

def test_plant_has_no_sway_actuator_and_applies_eq_46_47():
    a = derivative(T0, X0, (0.0, 0.0, 0.0, 0.0), PLANT.params)
    b = derivative(T0, X0, (500.0, -300.0, 200.0, 100.0), PLANT.params)
    assert a[6] == b[6]                       # v_dot does not depend on any command
    m = PLANT.params.model.inertia
    np.testing.assert_allclose([(b[i] - a[i]) * m[i - 5] for i in (5, 7, 8, 9)], [500.0, -300.0, 200.0, 100.0])
    desc = PLANT.params.description
    u = 0.6
    assert desc.uncertainty(X0[5:])[0] == pytest.approx(5 * u + 2.5 * abs(u) * u + 1.5 * u ** 3)
    assert desc.disturbance(T0, X0[5:])[1] == pytest.approx(-0.25 + 0.5 * math.sin(0.1 * T0))
    assert desc.disturbance(T0, (0.0,) * 5)[0] == pytest.approx(0.5 * math.sin(0.1 * T0))   # sign(0) = 0


def test_plant_clips_command_and_rejects_bad_input():
    plant = Target5Plant(PLANT)
    plant.step((1e5, -1e5, 10.0, -7000.0))
    assert plant.applied_wrench == (6000.0, -6000.0, 10.0, -6000.0)
    assert plant.time_ns == 10_000_000
    with pytest.raises(MessageRejected):
        plant.step((float("nan"), 0.0, 0.0, 0.0))
    with pytest.raises(MessageRejected):
        plant.step((0.0, 0.0, 0.0, 0.0, 0.0))     # a 5-DOF wrench: the sway slot does not exist
    with pytest.raises(ParameterError, match="divide"):
        Target5PlantConfig.from_parameters({"control_period": 0.01, "integration_step": 0.003})


def test_target_eq_45_start_and_velocity():
    s = TARGET.at(0.0)
    assert s.position == pytest.approx((2.0, 2.0, 100.0))
    h = 1e-6
    fd = (np.array(TARGET.at(3.0 + h).position) - np.array(TARGET.at(3.0 - h).position)) / (2 * h)
    np.testing.assert_allclose(TARGET.at(3.0).velocity, fd, rtol=1e-7)


# --- guidance ----------------------------------------------------------------------------------

def test_initial_errors_match_section_4():
    tg = TARGET.at(0.0)
    los = los_errors(PLANT.initial_state[:5], PLANT.initial_state[5:], tg.position, tg.velocity)
    # p_d - p = (0.75, 0.75, -0.1), psi = pi/2: x_e = 0.75, y_e = -0.75, z_e = -0.1
    assert (los.x_e, los.y_e, los.z_e) == pytest.approx((0.75, -0.75, -0.1))
    assert los.delta == pytest.approx(0.75 * math.sqrt(2.0))
    assert los.alpha == pytest.approx(-math.pi / 4)                      # atan2: y_e < 0, x_e > 0
    assert los.beta == pytest.approx(-math.atan(-0.1 / los.delta))


def test_los_rates_eq_13_15_match_finite_differences():
    h = 1e-6
    lp, lm, l0 = _los_at(h), _los_at(-h), _los_at(0.0)
    values = ("x_e", "y_e", "z_e", "delta", "beta", "alpha")
    fd = [(getattr(lp, k) - getattr(lm, k)) / (2 * h) for k in values]
    got = [l0.x_e_dot, l0.y_e_dot, l0.z_e_dot, l0.delta_dot, l0.beta_dot, l0.alpha_dot]
    np.testing.assert_allclose(got, fd, rtol=1e-6, atol=1e-8)


@pytest.mark.parametrize("channel", range(4))
def test_transform_inverts_and_is_zero_where_the_paper_says(channel):
    tr = CONFIG.channels[channel].transform
    ys = np.linspace(tr.lower, tr.upper, 203)[1:-1]
    np.testing.assert_allclose([tr.forward(tr.inverse(y)) for y in ys], ys, rtol=1e-9, atol=1e-12)
    expected_zero = 0.51 if channel == 0 else 0.0                     # f_1(0) = L_1 + eps_1, f_j(0) = 0, eq. (24)
    assert tr.forward(0.0) == pytest.approx(expected_zero, abs=1e-15)
    assert tr.forward(-40.0) == pytest.approx(tr.lower) and tr.forward(40.0) == pytest.approx(tr.upper)
    es = np.linspace(-5, 5, 101)
    assert np.all(np.diff([tr.forward(e) for e in es]) > 0)             # strictly increasing


def test_printed_v2_gives_f2_of_zero_minus_3_6_and_ours_zero():
    h2, l2 = 0.4, 4.0
    v_printed = 0.5 * math.log(h2 / l2)
    f_printed = (h2 * math.exp(v_printed) - l2 * math.exp(-v_printed)) / (math.exp(v_printed) + math.exp(-v_printed))
    assert f_printed == pytest.approx(-3.6)
    assert CONFIG.channels[1].transform.offset == pytest.approx(0.5 * math.log(l2 / h2))


@pytest.mark.parametrize("y_frac", [0.1, 0.5, 0.8])
def test_eq_27_as_printed_equals_our_inverse(y_frac):
    h1, l1, e1 = 2.0, 0.01, 0.5
    y = l1 + y_frac * (h1 - l1)
    printed = 0.5 * math.log(y - l1) + 0.5 * math.log(h1 - l1 - e1) - 0.5 * math.log(h1 * e1 - y * e1)
    assert CONFIG.channels[0].transform.inverse(y) == pytest.approx(printed)
    h2, l2 = 0.4, 4.0
    y2 = -l2 + y_frac * (h2 + l2)
    printed2 = 0.5 * math.log(y2 * h2 + l2 * h2) - 0.5 * math.log(l2 * h2 - y2 * l2)
    assert CONFIG.channels[1].transform.inverse(y2) == pytest.approx(printed2)


def test_eps_dot_and_zeta_dot_match_finite_differences():
    guidance = TargetLOSGuidance(CONFIG)

    def out(h):
        x, t = _state_at(h)
        tg = TARGET.at(t)
        return guidance.step(int(round(t * 1e9)), eta=x[:5], nu=x[5:], target_position=tg.position,
                             target_velocity=tg.velocity)

    h = 1e-5
    o0, op, om = out(0.0), out(h), out(-h)
    assert not any(o0.violations)
    np.testing.assert_allclose(o0.eps_dot, (np.array(op.eps) - np.array(om.eps)) / (2 * h), rtol=1e-5, atol=1e-8)
    np.testing.assert_allclose(o0.zeta_dot, (np.array(op.zeta) - np.array(om.zeta)) / (2 * h), rtol=1e-5, atol=1e-8)


def test_raw_errors_mode_is_tsmc_input():
    raw = TargetLOSGuidance(TargetLOSConfig.from_parameters({"error_transform": "none"}))
    tg = TARGET.at(0.0)
    o = raw.step(0, eta=PLANT.initial_state[:5], nu=PLANT.initial_state[5:], target_position=tg.position,
                 target_velocity=tg.velocity)
    assert CONFIG.safe_distance == pytest.approx(0.102)
    assert o.eps[0] == pytest.approx(o.los.delta - 0.102)
    assert o.eps[1:] == o.los.channels[1:] and o.zeta == (1.0,) * 4 and o.zeta_dot == (0.0,) * 4


# --- laws --------------------------------------------------------------------------------------

def _guided(h=0.0):
    guidance = TargetLOSGuidance(CONFIG)
    x, t = _state_at(h)
    tg = TARGET.at(t)
    o = guidance.step(int(round(t * 1e9)), eta=x[:5], nu=x[5:], target_position=tg.position,
                      target_velocity=tg.velocity)
    los = (*o.los.channels, o.los.x_e, o.los.y_e, o.los.z_e)
    rate = (*o.los.channel_rates, o.los.x_e_dot, o.los.y_e_dot, o.los.z_e_dot)
    return x, t, tg, o, los, rate


def test_channel_split_eq_29_and_g_dot_eq_30():
    x, _, tg, o, los, rate = _guided()
    g, g_dot = channel_gains(theta=x[3], q=x[8], los=los, los_rate=rate, zeta=o.zeta, zeta_dot=o.zeta_dot)
    u, v, w, q, r = x[5:]
    th, (x_e, y_e, z_e), (delta, beta, alpha) = (x[3], (o.los.x_e, o.los.y_e, o.los.z_e),
                                                 (o.los.delta, o.los.beta, o.los.alpha))
    ct, st, cp, sp = math.cos(th), math.sin(th), math.cos(x[4]), math.sin(x[4])
    vx, vy, vz = tg.velocity
    chi1, chi2, chi3 = vx * ct * cp + vy * ct * sp - vz * st, -vx * sp + vy * cp, vx * st * cp + vy * st * sp + vz * ct
    z1, z2, z3, z4 = o.zeta
    rho2 = delta ** 2 + z_e ** 2
    perf = [ch.performance for ch in CONFIG.channels]
    t = o.stamp_ns * 1e-9
    rel = [p.derivative(t) / p.value(t) for p in perf]
    ca, sa, tt = math.cos(alpha), math.sin(alpha), math.tan(th)
    y1 = (-z1 * q * z_e * ca + z1 * chi1 * ca - z1 * v * sa - z1 * r * z_e * tt * sa + z1 * chi2 * sa
          - z1 * delta * rel[0])
    y2 = z2 * z_e * o.los.delta_dot / rho2 - z2 * ((-w + r * y_e * tt + chi3) / rho2) * delta - z2 * beta * rel[1]
    y3 = z3 * (-v * ca + u * sa + q * z_e * sa + chi2 * ca - chi1 * sa) / delta - z3 * alpha * rel[2]
    y4 = z4 * (q * x_e + r * y_e * tt + chi3) - z4 * z_e * rel[3]
    nu = x[5:]
    np.testing.assert_allclose([g[j] * nu[VELOCITY_OF_CHANNEL[j]] + y for j, y in enumerate((y1, y2, y3, y4))],
                               o.eps_dot, rtol=1e-9, atol=1e-12)
    h = 1e-5
    gp = channel_gains(theta=_guided(h)[0][3], q=_guided(h)[0][8], los=_guided(h)[4], los_rate=_guided(h)[5],
                       zeta=_guided(h)[3].zeta, zeta_dot=_guided(h)[3].zeta_dot)[0]
    gm = channel_gains(theta=_guided(-h)[0][3], q=_guided(-h)[0][8], los=_guided(-h)[4], los_rate=_guided(-h)[5],
                       zeta=_guided(-h)[3].zeta, zeta_dot=_guided(-h)[3].zeta_dot)[0]
    np.testing.assert_allclose(g_dot, (np.array(gp) - np.array(gm)) / (2 * h), rtol=1e-5, atol=1e-8)


@pytest.mark.parametrize("method", ["ptsmc", "pntsmc"])
def test_law_eq_33_gives_the_reaching_law(method):
    """With the law's torque in the nominal channel dynamics (eq. (31) without Delta, tau_ex, Y_dot),
    S_dot = -(p/(k q)) |eps_dot|^(p/q - 1) (C S + kappa sgn S) (the derivation of eq. (35))."""
    x, _, _, o, los, rate = _guided()
    law = make_law(method, {"max_wrench": 1e9})
    out = law.step(o.stamp_ns, eta=x[:5], nu=x[5:], los=los, los_rate=rate, eps=o.eps, eps_dot=o.eps_dot,
                   zeta=o.zeta, zeta_dot=o.zeta_dot)
    g, g_dot = channel_gains(theta=x[3], q=x[8], los=los, los_rate=rate, zeta=o.zeta, zeta_dot=o.zeta_dot)
    model = law.model
    f = model.drift(x[:5], x[5:])
    T = dict(zip((0, 2, 3, 4), out.wrench))              # X -> u, Z -> w, M -> q, N -> r
    cfg = law.config
    for j in range(4):
        kk = VELOCITY_OF_CHANNEL[j]
        nu_dot = f[kk] + model.inverse_inertia[kk] * (T[kk] - out.estimate[j])   # the RBF term cancels Delta_hat
        eps_ddot = g[j] * nu_dot + g_dot[j] * x[5 + kk]
        r, ed = cfg.p[j] / cfg.q[j], o.eps_dot[j]
        s_dot = ed + r / cfg.k[j] * abs(ed) ** (r - 1) * eps_ddot
        s = out.surfaces[j]
        assert s == pytest.approx(o.eps[j] + math.copysign(abs(ed) ** r, ed) / cfg.k[j])
        want = -r / cfg.k[j] * abs(ed) ** (r - 1) * (cfg.c[j] * s + cfg.kappa[j] * math.copysign(1.0, s))
        assert s_dot == pytest.approx(want, rel=1e-7, abs=1e-9)


def test_rbf_activation_and_update_eq_37_43():
    x, _, _, o, los, rate = _guided()
    law = make_law("pntsmc", {})
    rbf = law.config.rbf
    nu = x[5:]
    c = rbf.levels[2, 17]
    direct = math.exp(-np.sum((np.array(nu) - c) ** 2) / (2 * rbf.width[2] ** 2))
    assert rbf.activations(nu)[2, 17] == pytest.approx(direct)
    kw = dict(eta=x[:5], nu=nu, los=los, los_rate=rate, eps=o.eps, eps_dot=o.eps_dot, zeta=o.zeta, zeta_dot=o.zeta_dot)
    first = law.step(1_000_000_000, **kw)
    assert first.estimate == (0.0, 0.0, 0.0, 0.0)
    law.step(1_010_000_000, **kw)
    g, _ = channel_gains(theta=x[3], q=x[8], los=los, los_rate=rate, zeta=o.zeta, zeta_dot=o.zeta_dot)
    cfg = law.config
    j = 2
    gg = g[j] * law.model.inverse_inertia[VELOCITY_OF_CHANNEL[j]]
    r = cfg.p[j] / cfg.q[j]
    w_dot = (-(1 / rbf.gamma[j]) * r / cfg.k[j] * abs(o.eps_dot[j]) ** (r - 1) * gg * first.surfaces[j]
             * rbf.activations(nu)[j])
    np.testing.assert_allclose(law.weights[j], 0.01 * w_dot, rtol=1e-12)


def test_gains_refused_with_the_papers_rules():
    with pytest.raises(ParameterError, match="1 < p/q < 2"):
        make_law("pntsmc", {"smc.p": [7.0, 5.0, 5.0, 5.0]})
    with pytest.raises(ParameterError, match="odd"):
        make_law("ptsmc", {"smc.q": [3.0, 4.0, 3.0, 3.0]})
    with pytest.raises(ParameterError, match="k"):
        make_law("tsmc", {"smc.k": [0.0, 0.1, 0.01, 0.1]})
    with pytest.raises(ParameterError, match="gamma"):
        make_law("pntsmc", {"rbf.gamma": [0.7, -0.01, 0.8, 0.08]})
    with pytest.raises(ParameterError, match="known|method in"):
        law_spec("fttsmc")
    with pytest.raises(ParameterError, match="H_1 > L_1 \\+ eps_1"):
        TargetLOSConfig.from_parameters({"transform.upper": [0.5, 0.4, 1.2, 0.2]})
    with pytest.raises(ParameterError, match="eta_0 > eta_inf"):
        TargetLOSConfig.from_parameters({"funnel.eta_0": [0.1, 1.0, 1.0, 1.0]})
    assert set(PNTSMC_LAWS) == {"pntsmc", "ptsmc", "tsmc"}


def test_law_rejects_bad_input_and_keeps_its_state():
    x, _, _, o, los, rate = _guided()
    kw = dict(eta=x[:5], nu=x[5:], los=los, los_rate=rate, eps=o.eps, eps_dot=o.eps_dot, zeta=o.zeta,
              zeta_dot=o.zeta_dot)
    law = make_law("pntsmc", {})
    good = law.step(10, **kw)
    with pytest.raises(MessageRejected):
        law.step(20, **{**kw, "nu": (0.0, float("nan"), 0.0, 0.0, 0.0)})
    with pytest.raises(MessageRejected):
        law.step(20, **{**kw, "eps": (0.0, 0.0, 0.0)})
    with pytest.raises(MessageRejected, match="not later"):
        law.step(10, **kw)
    with pytest.raises(MessageRejected, match="raw errors"):
        make_law("tsmc", {}).step(10, **kw)
    again = make_law("pntsmc", {})
    assert again.step(10, **kw) == good                  # a fresh law gives the same output: no hidden drift
    with pytest.raises(MessageRejected):
        TargetLOSGuidance(CONFIG).step(0, eta=(0.0,) * 5, nu=(0.0,) * 5, target_position=(math.inf, 0, 0),
                                     target_velocity=(0, 0, 0))


def test_every_law_has_a_keyword_only_step_on_the_guidance_outputs():
    import inspect

    from controller_nodes.pntsmc import PNTSMCOutput

    def inputs(step):
        params = [p for p in inspect.signature(step).parameters.values() if p.name != "self"]
        assert params[0].name == "stamp_ns" and all(p.kind is inspect.Parameter.KEYWORD_ONLY for p in params[1:])
        return [p.name for p in params[1:]]

    for entry in PNTSMC_LAWS.values():
        assert inputs(entry.core_class.step) == ["eta", "nu", "los", "los_rate", "eps", "eps_dot", "zeta", "zeta_dot"]
    x, _, _, o, los, rate = _guided()
    out = make_law("tsmc", {}).step(7, eta=x[:5], nu=x[5:], los=los, los_rate=rate, eps=(0.1,) * 4, eps_dot=(0.0,) * 4,
                                    zeta=(1.0,) * 4, zeta_dot=(0.0,) * 4)
    assert isinstance(out, PNTSMCOutput) and out.stamp_ns == 7


def test_soft_input_feed_takes_the_samples_of_each_step_and_goes_silent_on_expiry():
    """The guidance's target input is a soft input (docs/PIPELINE.md): the generic feed of the nodes."""
    from marine_msgs_py.sync_node import SoftFeed

    feed = SoftFeed(grace_s=0.5)
    assert not feed.ready(0)
    feed.add(0, "a")
    assert feed.ready(0) and feed.take(0) == [(0, "a")]
    feed.add(15, "b")                                    # an outside tracker: stamps between the odom steps
    feed.add(30, "c")                                    # ahead of the next step: kept for its own step
    assert feed.ready(20) and feed.take(20) == [(15, "b")] and feed.take(30) == [(30, "c")]
    with pytest.raises(MessageRejected, match="after its step"):
        feed.add(30, "late")
    assert not feed.ready(40) and feed.take(40) == [] and feed.late_steps == 1
    feed.expire()
    assert feed.silent and feed.ready(50)                # silent: steps no longer wait
    with pytest.raises(MessageRejected, match="after its step"):
        feed.add(40, "stale")                            # rejected, but the source is alive again
    assert not feed.silent and not feed.ready(50)
    live = SoftFeed(grace_s=0.5, lockstep=False)        # real time: every sample since the last step, as it came
    live.add(30, "x")
    live.add(30, "y")
    assert live.ready(0) and live.take(10) == [(30, "x"), (30, "y")] and live.take(20) == []
    assert live.late_steps == 0


def test_configs_built_directly_are_checked_too():
    """The rules live where each config is built (``__post_init__``): no way around them."""
    import dataclasses

    from controller_nodes.pntsmc import PNTSMCConfig
    from guidance_node.target_monitor import TargetMonitorConfig

    plant = Target5PlantConfig.from_parameters({})
    with pytest.raises(ParameterError, match="control_period <= 0.01"):
        dataclasses.replace(plant, control_period_ns=20_000_000, substeps=4)
    assert dataclasses.replace(plant, control_period_ns=20_000_000, substeps=4, allow_long_control_period=True)
    with pytest.raises(ParameterError, match="whole RK4 substeps"):
        dataclasses.replace(plant, substeps=3)
    with pytest.raises(ParameterError, match="pi/2"):
        dataclasses.replace(plant, initial_state=(0.0, 0.0, 0.0, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    path = TargetPath.from_parameters({})
    with pytest.raises(ParameterError, match="target.radius"):
        dataclasses.replace(path, radius=-1.0)
    with pytest.raises(ParameterError, match="target.centre"):
        dataclasses.replace(path, centre=(0.0, 0.0))
    guidance = TargetLOSConfig.from_parameters({})
    beta = guidance.channels[1]
    narrow = dataclasses.replace(beta, performance=dataclasses.replace(beta.performance, eta_0=0.05))
    with pytest.raises(ParameterError, match="eta_0\\[beta\\].*eta_0 > eta_inf"):
        dataclasses.replace(guidance, channels=(guidance.channels[0], narrow, *guidance.channels[2:]))
    with pytest.raises(ParameterError, match="error_transform"):
        dataclasses.replace(guidance, error_transform="raw")
    monitor = TargetMonitorConfig.from_parameters({})
    with pytest.raises(ParameterError, match="fail_safe_after >= stale_after"):
        dataclasses.replace(monitor, fail_safe_after_ns=1)
    law = PNTSMCConfig.from_parameters({}, MODEL)
    assert law.p == (5, 5, 5, 5) and all(type(v) is int for v in law.q)
    with pytest.raises(ParameterError, match="1 < p/q < 2"):
        dataclasses.replace(law, p=(7, 5, 5, 5))
    with pytest.raises(ParameterError, match="smc.kappa\\[beta\\]"):
        dataclasses.replace(law, kappa=(0.5, 0.0, 0.005, 0.001))
    with pytest.raises(ParameterError, match="RBF"):
        dataclasses.replace(law, rbf=None)
    assert law.rbf is not None
    with pytest.raises(ParameterError, match="rbf.width\\[beta\\]"):
        dataclasses.replace(law.rbf, width=(0.5, 0.0, 0.4, 1.0))


_RUN_HASH = """
import hashlib
from marine_tools.runner import run_scenario
record = run_scenario("target_tracking", duration=0.5)
print(hashlib.sha256(record.array("wrench/command").tobytes()).hexdigest())
"""


def test_the_rbf_law_gives_the_same_bits_with_numpys_avx512_kernels_off() -> None:
    """numpy chooses its float64 exp kernel by CPU (AVX-512 or AVX2, one ULP apart for some arguments);
    the PNTSMC's RBF activations must not depend on it (on a machine without AVX-512 both runs are the same
    kernel and the test cannot tell)."""
    import os
    import subprocess
    import sys

    runs = []
    for disabled in ("", "X86_V4 AVX512_ICL AVX512_SPR"):
        env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": disabled}
        done = subprocess.run([sys.executable, "-c", _RUN_HASH], env=env, capture_output=True, text=True, check=True)
        runs.append(done.stdout.strip())
    assert runs[0] == runs[1]
