"""FTTSMC laws of seed 002 eq. (29)-(49): values by hand, rule checks, rejection, anti-windup."""

from __future__ import annotations

import math

import pytest
from numpy.testing import assert_allclose

from controller_nodes.fttsmc import FTTSMCConfig, FTTSMCLaw
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel

DT_NS = 20_000_000
AT_REST = {"command_rates": (0.0, 0.0, 0.0), "estimate_forces": (0.0, 0.0, 0.0)}   # constant command, no estimate
DESC = load_xauv_description()
MODEL = XAUVModel(DESC)
H = DESC.hydro
M = DESC.mass


def _sigr(x: float, r: float) -> float:
    return math.copysign(abs(x) ** r, x) if x else 0.0


def _drift(u: float, v: float, w: float, q: float, r: float) -> tuple[float, float, float]:
    """f_u, f_q, f_r of eq. (8)/(9), written out from the coefficient table (README.md, "Model")."""
    iu = M - H["X_udot"]
    iq = DESC.inertia_yy - H["M_qdot"]
    ir = DESC.inertia_zz - H["N_rdot"]
    fu = (H["X_uabsu"] * u * abs(u) + (H["X_wq"] - M) * w * q + H["X_qq"] * q * q + H["X_rr"] * r * r
          + (H["X_vr"] + M) * v * r) / iu
    fq = (H["M_wabsw"] * w * abs(w) + H["M_qabsq"] * q * abs(q) + H["M_uq"] * u * q + H["M_uw"] * u * w) / iq
    fr = (H["N_vabsv"] * v * abs(v) + H["N_rabsr"] * r * abs(r) + H["N_ur"] * u * r + H["N_uv"] * u * v) / ir
    return fu, fq, fr


STATE = (10.0, 5.0, 20.0, 0.02, 0.1, 1.3, 0.02, -0.01, 0.015, -0.03)
CMD = (1.25, 0.01, -0.02)
RATES = (0.002, -0.001, 0.0015)
FORCES = (0.4, 0.05, -0.07)     # F_u (N), M_q, M_r (N m)


def test_first_and_second_step_by_hand() -> None:
    cfg = FTTSMCConfig.from_parameters({"use_rbf": False, "integration_band": [10.0, 10.0, 10.0]}, MODEL)
    ctrl = FTTSMCLaw(cfg)
    iu, iq, ir = M - H["X_udot"], DESC.inertia_yy - H["M_qdot"], DESC.inertia_zz - H["N_rdot"]
    u, v, w, q, r = STATE[5:]
    fu, fq, fr = _drift(u, v, w, q, r)
    out = ctrl.step(0, state=STATE, command=CMD, command_rates=RATES, estimate_forces=FORCES)
    # first call: integrals 0, s = z
    zr, zq, zu = r - CMD[2], q - CMD[1], u - CMD[0]
    tau_r = ir * (-fr - FORCES[2] / ir + RATES[2] - 0.01 * zr - 0.008 * _sigr(zr, 0.95)
                  - 0.01 * zr - 2.0 * _sigr(zr, 0.95))
    tau_q = iq * (-fq - FORCES[1] / iq + RATES[1] - 0.01 * zq - 0.008 * _sigr(zq, 0.98)
                  - 0.01 * zq - 2.0 * _sigr(zq, 0.98))
    x_t = iu * (-fu - FORCES[0] / iu + RATES[0] - 0.01 * zu - 0.5 * _sigr(zu, 0.98) - 0.01 * zu - 4.5 * _sigr(zu, 0.98))
    assert_allclose((out.s_u, out.s_q, out.s_r), (zu, zq, zr), rtol=1e-15)
    assert_allclose((out.thrust, out.tau_q, out.tau_r), (x_t, tau_q, tau_r), rtol=1e-12)
    # second call 0.02 s later, same inputs: s = z + c dt z + c' dt sig(z)
    out2 = ctrl.step(DT_NS, state=STATE, command=CMD, command_rates=RATES, estimate_forces=FORCES)
    s_r = zr + 0.01 * 0.02 * zr + 0.008 * 0.02 * _sigr(zr, 0.95)
    s_u = zu + 0.01 * 0.02 * zu + 0.5 * 0.02 * _sigr(zu, 0.98)
    assert_allclose((out2.s_r, out2.s_u), (s_r, s_u), rtol=1e-14)
    tau_r2 = ir * (-fr - FORCES[2] / ir + RATES[2] - 0.01 * zr - 0.008 * _sigr(zr, 0.95)
                   - 0.01 * s_r - 2.0 * _sigr(s_r, 0.95))
    assert_allclose(out2.tau_r, tau_r2, rtol=1e-12)


def test_rbfnn_compensator_by_hand_and_bounded_under_saturation() -> None:
    cfg = FTTSMCConfig.from_parameters({"rbf.centres": [0.0, 1.0], "rbf.width": 0.5, "rbf.weight_limit": 2.0}, MODEL)
    ctrl = FTTSMCLaw(cfg)
    slow = (0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0)   # far below u_d: thrust saturates
    first = ctrl.step(0, state=slow, command=(1.5, 0.0, 0.0), **AT_REST)
    assert first.delta_thrust_hat == 0.0                        # dt = 0, weights still 0
    second = ctrl.step(DT_NS, state=slow, command=(1.5, 0.0, 0.0), **AT_REST)
    # W_dot = k13 g_u s_u phi - k14 (DeltaX_hat - DeltaX_T) phi_prev, phi of X_nom / X_max
    g_u = 1.0 / (M - H["X_udot"])
    x_nom1 = first.thrust
    phi1 = [math.exp(-((x_nom1 / 6.48) - c) ** 2 / (2 * 0.25)) for c in (0.0, 1.0)]
    err1 = 0.0 - (6.48 - x_nom1)
    x_nom2 = second.thrust + second.delta_thrust_hat
    phi2 = [math.exp(-((x_nom2 / 6.48) - c) ** 2 / (2 * 0.25)) for c in (0.0, 1.0)]
    w = [min(max(0.02 * (0.5 * g_u * second.s_u * p2 - 1.2 * err1 * p1), -2.0), 2.0) for p1, p2 in zip(phi1, phi2)]
    assert_allclose(second.delta_thrust_hat, w[0] * phi2[0] + w[1] * phi2[1], rtol=1e-12)
    for k in range(2, 3000):
        out = ctrl.step(k * DT_NS, state=slow, command=(1.5, 0.0, 0.0), **AT_REST)
    assert all(abs(x) <= 2.0 for x in ctrl.weights)
    assert abs(out.delta_thrust_hat) <= 2.0 * 2


def test_conditional_integration_holds_the_integrals_outside_the_band() -> None:
    ctrl = FTTSMCLaw(FTTSMCConfig.from_parameters({"use_rbf": False}, MODEL))
    far = (0.0, 0.0, 0.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.5, 0.0)     # q - q_d = 0.5 rad/s >> band 0.02
    for k in range(100):
        out = ctrl.step(k * DT_NS, state=far, command=(1.2, 0.0, 0.0), **AT_REST)
    assert out.s_q == 0.5                                          # integrals never moved
    near = (0.0, 0.0, 0.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.01, 0.0)
    ctrl.reset()
    for k in range(100):
        out = ctrl.step(k * DT_NS, state=near, command=(1.2, 0.0, 0.0), **AT_REST)
    assert out.s_q > 0.01                                          # inside the band they integrate


def test_invalid_gains_are_refused_naming_the_rule() -> None:
    with pytest.raises(ParameterError, match=r"k7 - 1/\(2 sigma1\) > 0"):
        FTTSMCConfig.from_parameters({"sigma1": 10.0}, MODEL)
    with pytest.raises(ParameterError, match=r"k11 - 1/\(2 sigma3\) > 0"):
        FTTSMCConfig.from_parameters({"k11": 0.001}, MODEL)
    with pytest.raises(ParameterError, match="0 < r6 < 1"):
        FTTSMCConfig.from_parameters({"r6": 1.2}, MODEL)
    with pytest.raises(ParameterError, match="c3 > 0"):
        FTTSMCConfig.from_parameters({"c3": -0.01}, MODEL)
    with pytest.raises(ParameterError, match="rbf.width > 0"):
        FTTSMCConfig.from_parameters({"rbf.width": 0.0}, MODEL)


def test_nan_and_out_of_order_stamps_are_rejected_and_leave_the_state() -> None:
    cfg = FTTSMCConfig.from_parameters({}, MODEL)
    ctrl, twin = FTTSMCLaw(cfg), FTTSMCLaw(cfg)
    ctrl.step(DT_NS, state=STATE, command=CMD, command_rates=RATES, estimate_forces=FORCES)
    twin.step(DT_NS, state=STATE, command=CMD, command_rates=RATES, estimate_forces=FORCES)
    for bad in ((DT_NS, STATE, CMD, RATES, FORCES), (0, STATE, CMD, RATES, FORCES),
                (2 * DT_NS, STATE, (math.nan, 0.0, 0.0), RATES, FORCES),
                (2 * DT_NS, STATE, CMD, RATES, (0.0, math.inf, 0.0)),
                (2 * DT_NS, (*STATE[:9], math.nan), CMD, RATES, FORCES)):
        with pytest.raises(MessageRejected):
            ctrl.step(bad[0], state=bad[1], command=bad[2], command_rates=bad[3], estimate_forces=bad[4])
    inputs = {"state": STATE, "command": CMD, "command_rates": RATES, "estimate_forces": FORCES}
    assert ctrl.step(2 * DT_NS, **inputs) == twin.step(2 * DT_NS, **inputs)
