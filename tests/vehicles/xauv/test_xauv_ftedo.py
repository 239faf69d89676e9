"""FTEDOs of seed 002 eq. (17) / Table A1: gains, convergence on known signals, rejection."""

from __future__ import annotations

import math

import pytest
from numpy.testing import assert_allclose

from controller_nodes.ftedo import FTEDO, FTEDOChannel, FTEDOConfig, levant_gains
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig

DT_NS = 20_000_000
MODEL = XAUVModel(load_xauv_description())


def test_levant_gains_by_hand() -> None:
    assert_allclose(levant_gains(0.008), (3.0 * 0.2, 1.5 * math.sqrt(0.008), 1.1 * 0.008), rtol=1e-15)
    cfg = FTEDOConfig.from_parameters({"lipschitz.q": 0.125, "lambda_factors": [2.0, 1.5, 1.1]}, MODEL)
    assert_allclose(cfg.gains[1], (2.0 * 0.5, 1.5 * math.sqrt(0.125), 1.1 * 0.125), rtol=1e-15)


def test_channel_estimates_a_sinusoidal_disturbance_and_its_rate() -> None:
    # x_dot = known(t) + D(t), known = cos(t), D = 0.1 sin(0.3 t) + 0.01; |D_ddot| = 0.009 <= L = 0.05
    lam = levant_gains(0.05)
    ch = FTEDOChannel(*lam)
    dt = 0.02
    errs, rate_errs = [], []
    for k in range(int(60 / dt) + 1):
        t = k * dt
        x = math.sin(t) + 0.01 * t + 0.1 / 0.3 * (1.0 - math.cos(0.3 * t))   # exact integral
        known_mean = (math.sin(t) - math.sin(t - dt)) / dt if k else 0.0     # mean of cos over the step
        d_hat, d_dot_hat = ch.update(dt, known_mean, x)
        if t >= 20.0:
            errs.append(abs(d_hat - (0.1 * math.sin(0.3 * t) + 0.01)))
            rate_errs.append(abs(d_dot_hat - 0.03 * math.cos(0.3 * t)))
    assert max(errs) < 0.05 * 0.1          # the 5 % acceptance target of the amplitude
    assert max(rate_errs) < 0.3 * 0.03


def test_wrapped_channel_handles_the_heading_jump() -> None:
    ch = FTEDOChannel(*levant_gains(0.01), wrap=True)
    dt, rate = 0.02, 0.1
    for k in range(3000):
        psi = math.remainder(3.0 + rate * k * dt, 2 * math.pi)    # crosses +-pi
        d_hat, _ = ch.update(dt, 0.0, psi)
    assert abs(d_hat - rate) < 1e-3


def _plant(disturbance: dict[str, object]) -> XAUVPlant:
    params = {"initial_state": [0.0, 0.0, 10.0, 0.0, 0.0, 1.3, 0.0, 0.0, 0.0, 0.0], **disturbance}
    return XAUVPlant(XAUVPlantConfig.from_parameters(params))


def test_observer_converges_on_the_open_loop_plant_case1_disturbance() -> None:
    dist = {
        "disturbance.u.coefficient": [31.41], "disturbance.u.constant": 0.01,
        "disturbance.u.sin_amplitude": 0.1, "disturbance.u.sin_frequency": 0.3,
        "disturbance.q.coefficient": [8.33], "disturbance.q.constant": 0.01,
        "disturbance.q.cos_amplitude": 0.1, "disturbance.q.cos_frequency": 0.3,
        "disturbance.r.coefficient": [8.33], "disturbance.r.constant": 0.01,
        "disturbance.r.cos_amplitude": 0.1, "disturbance.r.cos_frequency": 0.3,
    }
    plant = _plant(dist)
    obs = FTEDO(FTEDOConfig.from_parameters({}, MODEL))
    worst = [0.0, 0.0, 0.0]
    for k in range(int(40 / 0.02)):
        t = k * 0.02
        out = obs.step(plant.time_ns, state=plant.state, fins=plant.fins, thrust=plant.thrust)
        truth = plant.config.disturbance.accelerations(plant.time, plant.state[5:10])
        if t >= 20.0:
            for i, j in enumerate((0, 3, 4)):
                worst[i] = max(worst[i], abs((out.d_u, out.d_q, out.d_r)[i] - truth[j]))
        # slowly moving fins (within the rate limit) and a varying thrust exercise the known part
        fins = (0.1 * math.sin(0.5 * t), -0.05, 0.1 * math.sin(0.5 * t), 0.05)
        plant.step(fins, 3.0 + math.sin(0.2 * t))
    assert max(worst) < 0.05 * 0.1, worst
    # forces are inertia * D (the disturbance/estimate wrench, README.md "Nodes and topics")
    d = plant.config.description
    assert_allclose((out.force_u, out.moment_q, out.moment_r),
                    (d.inertia_u * out.d_u, d.inertia_q * out.d_q, d.inertia_r * out.d_r), rtol=1e-15)


def test_kinematic_observers_see_alpha_and_beta_rates() -> None:
    # a turning, pitching manoeuvre with fixed fins: D_alpha = theta_b_dot - q, D_beta = psi_b_dot - r/cos(theta)
    plant = _plant({})
    obs = FTEDO(FTEDOConfig.from_parameters({"lipschitz.alpha": 1.0, "lipschitz.beta": 1.0}, MODEL))
    fins = (0.05, 0.01, -0.05, -0.01)
    samples = []
    for _ in range(int(4 / 0.02)):
        out = obs.step(plant.time_ns, state=plant.state, fins=plant.fins, thrust=plant.thrust)
        u, v, w = plant.state[5:8]
        samples.append((plant.state[3] - math.atan(w / u), plant.state[4] + math.atan(v / math.hypot(u, w)),
                        plant.state[8], plant.state[9] / math.cos(plant.state[3]), out.d_alpha, out.d_beta))
        plant.step(fins, 3.86)
    for i in (50, 100, 150):   # 1, 2, 3 s; central differences of the true flight-path angles
        d_alpha = (samples[i + 1][0] - samples[i - 1][0]) / 0.04 - samples[i][2]
        d_beta = (samples[i + 1][1] - samples[i - 1][1]) / 0.04 - samples[i][3]
        assert abs(d_alpha) > 5e-3 or abs(d_beta) > 5e-3      # the test means something
        assert abs(samples[i][4] - d_alpha) < 1e-3
        assert abs(samples[i][5] - d_beta) < 1e-3


def test_invalid_gains_are_refused() -> None:
    with pytest.raises(ParameterError, match="lipschitz.q > 0"):
        FTEDOConfig.from_parameters({"lipschitz.q": 0.0}, MODEL)
    with pytest.raises(ParameterError, match=r"lambda_factors\[1\] > 0"):
        FTEDOConfig.from_parameters({"lambda_factors": [3.0, -1.5, 1.1]}, MODEL)
    with pytest.raises(ParameterError, match="has 2 values, expected 3"):
        FTEDOConfig.from_parameters({"lambda_factors": [3.0, 1.5]}, MODEL)


def test_nan_and_out_of_order_stamps_are_rejected_and_leave_the_state() -> None:
    obs = FTEDO(FTEDOConfig.from_parameters({}, MODEL))
    state = (0.0, 0.0, 10.0, 0.0, 0.0, 1.3, 0.0, 0.0, 0.0, 0.0)
    fins = (0.0, 0.0, 0.0, 0.0)
    obs.step(DT_NS, state=state, fins=fins, thrust=3.0)
    ref = FTEDO(obs.config)
    ref.step(DT_NS, state=state, fins=fins, thrust=3.0)
    for bad in ((DT_NS, state, fins, 3.0), (0, state, fins, 3.0),
                (2 * DT_NS, (math.nan, *state[1:]), fins, 3.0), (2 * DT_NS, state, (math.inf, 0, 0, 0), 3.0),
                (2 * DT_NS, state, fins, math.nan)):
        with pytest.raises(MessageRejected):
            obs.step(bad[0], state=bad[1], fins=bad[2], thrust=bad[3])
    assert (obs.step(2 * DT_NS, state=state, fins=fins, thrust=3.2)
            == ref.step(2 * DT_NS, state=state, fins=fins, thrust=3.2))
    obs.reset()
    assert obs.step(0, state=state, fins=fins, thrust=3.0).d_u == 0.0


def test_predict_gives_the_next_step_outputs_bit_for_bit_and_changes_nothing() -> None:
    plant = _plant({"disturbance.u.constant": 0.2, "disturbance.q.sin_amplitude": 0.1,
                    "disturbance.q.sin_frequency": 0.3})
    obs = FTEDO(FTEDOConfig.from_parameters({}, MODEL))
    assert obs.predict(0) is None                                      # nothing to propagate yet
    for k in range(300):
        t = k * 0.02
        ahead = obs.predict(plant.time_ns)
        state_before = [(ch.z0, ch.z1, ch.z2, ch.p0, ch.p1) for ch in obs.channels]
        assert obs.predict(plant.time_ns) == ahead                     # no side effect
        assert [(ch.z0, ch.z1, ch.z2, ch.p0, ch.p1) for ch in obs.channels] == state_before
        out = obs.step(plant.time_ns, state=plant.state, fins=plant.fins, thrust=plant.thrust)
        if k > 0:
            assert ahead == out                                        # whatever x_k turned out to be
        assert obs.predict(plant.time_ns) is None                      # not later than the last step
        plant.step((0.1 * math.sin(0.5 * t), -0.05, 0.1 * math.sin(0.7 * t), 0.05), 3.0 + math.sin(0.2 * t))
    assert out.d_u != 0.0 and out.d_q_dot != 0.0
