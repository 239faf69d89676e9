"""Path reference, Serret-Frenet errors and the FTLOS guidance core of seed 002 (pure unit tests)."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from guidance_node.ftlos import FTLOSGuidance, FTLOSGuidanceConfig, sin_difference_quotient
from guidance_node.path_reference import PathReference, PathReferenceConfig
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.serret_frenet import PathSample, tracking_errors
from marine_vehicles.xauv.model import XAUVModel

CASE2 = {
    "reference.origin": [0.0, 0.0, 10.0], "reference.velocity": [1.5, 0.0, 0.075],
    "reference.amplitude": [0.0, 20.0, 0.0], "reference.frequency": [0.0, 0.023562, 0.0],
}


def _sigr(x: float, r: float) -> float:
    return math.copysign(abs(x) ** r, x) if x else 0.0


# --- reference ----------------------------------------------------------------------------------

def test_case2_reference_matches_paper_formula_and_derivatives() -> None:
    ref = PathReference(PathReferenceConfig.from_parameters(CASE2))
    t = 37.3
    s = ref.sample(t)
    assert_allclose((s.x, s.y, s.z), (1.5 * t, 20 * math.sin(0.023562 * t), 10 + 9 * t / 120), rtol=1e-14)
    h = 1e-4
    a, b = ref.sample(t - h), ref.sample(t + h)
    assert_allclose((s.x_dot, s.y_dot, s.z_dot), ((b.x - a.x) / (2 * h), (b.y - a.y) / (2 * h), (b.z - a.z) / (2 * h)),
                    atol=1e-7)
    assert_allclose((s.x_ddot, s.y_ddot, s.z_ddot),
                    ((b.x_dot - a.x_dot) / (2 * h), (b.y_dot - a.y_dot) / (2 * h), (b.z_dot - a.z_dot) / (2 * h)),
                    atol=1e-8)


def test_case1_reference_is_the_line() -> None:
    ref = PathReference(PathReferenceConfig.from_parameters({}))
    s = ref.sample(10.0)
    assert (s.x, s.y, s.z, s.x_dot, s.y_dot, s.z_dot) == (12.0, 10.0, 20.0, 1.2, 0.0, 0.0)


def test_waypoint_path_passes_points_with_continuous_velocity() -> None:
    pts = [0, 0, 5, 20, 0, 5, 20, 20, 8, 40, 20, 8]
    cfg = PathReferenceConfig.from_parameters({"reference.type": "path", "reference.waypoints": pts,
                                               "reference.path_speed": 2.0})
    ref = PathReference(cfg)
    assert_allclose(ref.sample(10.0)[:3], (20.0, 0.0, 5.0), atol=1e-12)   # 20 m at 2 m/s
    knot = 10.0
    before, after = ref.sample(knot - 1e-7), ref.sample(knot + 1e-7)
    assert_allclose(before[3:6], after[3:6], atol=1e-5)
    h = 1e-5
    for t in (3.3, 12.7, 25.0):
        a, s, b = ref.sample(t - h), ref.sample(t), ref.sample(t + h)
        assert_allclose(s[3:6], [(bi - ai) / (2 * h) for ai, bi in zip(a[:3], b[:3])], atol=1e-6)
        assert_allclose(s[6:9], [(bi - ai) / (2 * h) for ai, bi in zip(a[3:6], b[3:6])], atol=1e-5)
    end = ref.sample(1000.0)          # beyond the last waypoint: straight on along the last tangent
    assert end.x > 40.0 and end.x_ddot == 0.0
    with pytest.raises(MessageRejected):
        ref.set_path([(0.0, 0.0, 0.0)])
    with pytest.raises(ParameterError, match="coincide"):
        PathReferenceConfig.from_parameters({"reference.type": "path", "reference.waypoints": [1, 1, 1, 1, 1, 1]})


# --- Serret-Frenet ------------------------------------------------------------------------------

def test_errors_on_a_straight_line_by_hand() -> None:
    ref = PathSample(12.0, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
    state = (13.0, 11.5, 19.0, 0.1, -0.2, 1.1, 0.05, -0.02, 0.01, 0.02)
    e = tracking_errors(state, ref)
    alpha = math.atan(-0.02 / 1.1)
    beta = math.atan(0.05 / math.sqrt(1.1 ** 2 + 0.02 ** 2))
    assert_allclose((e.x_e, e.y_e, e.z_e), (1.0, 1.5, -1.0), atol=1e-15)
    assert_allclose((e.alpha, e.beta), (alpha, beta), rtol=1e-15)
    assert_allclose(e.theta_e, 0.1 - alpha, rtol=1e-15)      # theta_d = 0
    assert_allclose(e.psi_e, -0.2 + beta, rtol=1e-15)        # psi_d = 0
    assert (e.U_p, e.cs1, e.cs2) == (1.2, 0.0, 0.0)


def test_errors_of_a_heading_east_climbing_path_by_hand() -> None:
    # path tangent east and up: psi_d = +90 deg, theta_d = atan(1/1) = 45 deg (NED: z_dot < 0 climbs)
    ref = PathSample(0.0, 0.0, 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0)
    e = tracking_errors((0.0, 2.0, -2.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0), ref)
    assert_allclose((e.psi_d, e.theta_d), (math.pi / 2, math.pi / 4), atol=1e-15)
    assert_allclose((e.x_e, e.y_e, e.z_e), (2 * math.sqrt(2), 0.0, 0.0), atol=1e-14)   # ahead along the path
    e = tracking_errors((1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0), ref)
    assert_allclose((e.x_e, e.y_e, e.z_e), (0.0, -1.0, 0.0), atol=1e-15)             # north = port of east


def test_error_rates_match_finite_differences_on_case2() -> None:
    ref = PathReference(PathReferenceConfig.from_parameters(CASE2))
    state = [30.0, 12.0, 11.0, -0.05, 0.3, 1.4, 0.03, -0.02, 0.01, -0.02]
    eta_dot = XAUVModel.kinematics(state, state[5:])
    t, h = 20.0, 1e-5

    def errs(dt: float) -> tuple[float, float, float]:
        s = [x + dt * xd for x, xd in zip(state[:5], eta_dot)] + state[5:]
        e = tracking_errors(s, ref.sample(t + dt))
        return e.x_e, e.y_e, e.z_e

    e0 = tracking_errors(state, ref.sample(t))
    a, b = errs(-h), errs(h)
    assert_allclose((e0.x_e_dot, e0.y_e_dot, e0.z_e_dot), [(q - p) / (2 * h) for p, q in zip(a, b)], atol=1e-7)


# --- guidance law -------------------------------------------------------------------------------

def test_sin_difference_quotient_limit() -> None:
    assert_allclose(sin_difference_quotient(0.3, 0.3), math.cos(0.3), rtol=1e-15)
    assert_allclose(sin_difference_quotient(0.3, 0.1), (math.sin(0.3) - math.sin(0.1)) / 0.2, rtol=1e-14)


def test_guidance_law_by_hand_case1() -> None:
    cfg = FTLOSGuidanceConfig.from_parameters({"position_weight": 0.5, "u_d_min": 0.1})
    g = FTLOSGuidance(cfg)
    ref = PathSample(12.0, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
    state = (12.5, 10.8, 19.4, 0.05, -0.1, 1.15, 0.02, -0.01, 0.01, 0.02)
    d_a, d_b = 0.003, -0.002
    out = g.step(1_000_000_000, state, ref, d_a, d_b)
    # by hand, from eq. (12), (20), (22) with theta_d = psi_d = 0, U_p = 1.2, cs = 0
    u, v, w, th, ps = 1.15, 0.02, -0.01, 0.05, -0.1
    xe, ye, ze = 0.5, 0.8, -0.6
    al = math.atan(w / u)
    be = math.atan(v / math.sqrt(u * u + w * w))
    the, pse = th - al, ps + be
    vt = math.sqrt(u * u + v * v + w * w)
    thf = math.atan((ze + _sigr(ze, 0.98)) / 5.267)
    psf = -math.atan((ye + _sigr(ye, 0.98)) / 9.702)
    ze_dot = -u * math.sin(th) + w * math.cos(th)                      # theta_d = 0: z_e_dot = z_dot
    ye_dot = u * math.cos(th) * math.sin(ps) + v * math.cos(ps) + w * math.sin(th) * math.sin(ps)
    thf_dot = (1 + 0.98 * abs(ze) ** -0.02) / 5.267 / (1 + ((ze + _sigr(ze, 0.98)) / 5.267) ** 2) * ze_dot
    psf_dot = -(1 + 0.98 * abs(ye) ** -0.02) / 9.702 / (1 + ((ye + _sigr(ye, 0.98)) / 9.702) ** 2) * ye_dot
    eth, eps_ = the - thf, pse - psf
    u_d = (1.2 - 0.05 * xe - 0.105 * _sigr(xe, 0.95)) * math.cos(be) * math.cos(al) / (math.cos(pse) * math.cos(the))
    q_d = (-d_a + thf_dot - 0.1225 * eth - 0.0228 * _sigr(eth, 0.95)
           + 0.5 * ze * vt * (math.sin(the) - math.sin(thf)) / eth)
    r_d = math.cos(th) * (-d_b + psf_dot - 0.0168 * eps_ - 0.031 * _sigr(eps_, 0.95)
                          - 0.5 * ye * vt * math.cos(the) * (math.sin(pse) - math.sin(psf)) / eps_)
    assert_allclose((out.theta_los, out.psi_los), (thf, psf), rtol=1e-14)
    assert_allclose((out.u_d, out.q_d, out.r_d), (u_d, q_d, r_d), rtol=1e-12, atol=1e-15)
    assert (out.u_d_dot, out.q_d_dot, out.r_d_dot) == (0.0, 0.0, 0.0)    # first call: no history


def test_classical_los_option_drops_the_sig_terms() -> None:
    g = FTLOSGuidance(FTLOSGuidanceConfig.from_parameters({"los_law": "los"}))
    ref = PathSample(12.0, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
    out = g.step(0, (12.0, 11.0, 21.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0), ref, 0.0, 0.0)
    assert_allclose((out.theta_los, out.psi_los), (math.atan(1 / 5.267), -math.atan(1 / 9.702)), rtol=1e-15)


def test_command_derivative_filter_tracks_a_ramp() -> None:
    # a command ramp: the reference line moves the x error linearly; u_d is linear in x_e when k2 is tiny
    cfg = FTLOSGuidanceConfig.from_parameters({"k2": 1e-12, "u_d_min": 0.01, "command_filter_time_constant": 0.05})
    g = FTLOSGuidance(cfg)
    dt_ns = 20_000_000
    for k in range(200):
        t = k * 0.02
        ref = PathSample(1.2 * t, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
        state = (1.2 * t + 0.1 * t, 10.0, 20.0, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0)   # x_e = 0.1 t
        out = g.step(k * dt_ns, state, ref, 0.0, 0.0)
    assert_allclose(out.u_d_dot, -0.05 * 0.1, rtol=1e-6)


def test_invalid_gains_are_refused_naming_the_rule() -> None:
    with pytest.raises(ParameterError, match="0 < r1 < 1"):
        FTLOSGuidanceConfig.from_parameters({"r1": 1.0})
    with pytest.raises(ParameterError, match="k4 > 0"):
        FTLOSGuidanceConfig.from_parameters({"k4": 0.0})
    with pytest.raises(ParameterError, match=r"k3 - 1/\(2 xi1\) > 0"):
        FTLOSGuidanceConfig.from_parameters({"xi1": 1.0})
    with pytest.raises(ParameterError, match=r"k5 - 1/\(2 xi2\) > 0"):
        FTLOSGuidanceConfig.from_parameters({"xi2": 10.0})
    with pytest.raises(ParameterError, match="delta_z > 0"):
        FTLOSGuidanceConfig.from_parameters({"delta_z": -1.0})
    with pytest.raises(ParameterError, match="los_law"):
        FTLOSGuidanceConfig.from_parameters({"los_law": "ilos"})


def test_nan_and_out_of_order_stamps_are_rejected_and_leave_the_state() -> None:
    g = FTLOSGuidance(FTLOSGuidanceConfig.from_parameters({}))
    ref = PathSample(0.0, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
    state = (0.5, 10.2, 20.1, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0)
    first = g.step(100, state, ref, 0.0, 0.0)
    with pytest.raises(MessageRejected):
        g.step(100, state, ref, 0.0, 0.0)
    with pytest.raises(MessageRejected):
        g.step(50, state, ref, 0.0, 0.0)
    with pytest.raises(MessageRejected):
        g.step(200, (math.nan, *state[1:]), ref, 0.0, 0.0)
    with pytest.raises(MessageRejected):
        g.step(200, state, ref, math.inf, 0.0)
    again = FTLOSGuidance(g.config)
    again.step(100, state, ref, 0.0, 0.0)
    assert g.step(200, state, ref, 0.0, 0.0) == again.step(200, state, ref, 0.0, 0.0)
    g.reset()
    assert g.step(100, state, ref, 0.0, 0.0) == first


@settings(max_examples=200, deadline=None)
@given(ye=st.floats(-50, 50), ze=st.floats(-50, 50))
def test_ftlos_angles_are_bounded_and_point_back_to_the_path(ye: float, ze: float) -> None:
    g = FTLOSGuidance(FTLOSGuidanceConfig.from_parameters({}))
    ref = PathSample(0.0, 10.0, 20.0, 1.2, 0.0, 0.0, 0.0, 0.0, 0.0)
    out = g.step(0, (0.0, 10.0 + ye, 20.0 + ze, 0.0, 0.0, 1.2, 0.0, 0.0, 0.0, 0.0), ref, 0.0, 0.0)
    assert abs(out.theta_los) < math.pi / 2 and abs(out.psi_los) < math.pi / 2
    assert out.theta_los * ze >= 0.0      # below the path (z_e > 0, NED): climb
    assert out.psi_los * ye <= 0.0        # starboard of the path: turn to port
    assert 1.0 <= out.u_d <= 2.0
