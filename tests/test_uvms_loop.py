"""UVMS in-process loop, GA cost and driver, evaluation (seed 003, SPEC 8.5 / 8.6).  Short horizons."""

from __future__ import annotations

import functools
import math
import pickle

import numpy as np
import pytest
from numpy.testing import assert_allclose

from marine_msgs_py.errors import ParameterError
from marine_tools.registry import get_vehicle
from marine_tools.uvms_evaluation import evaluate
from marine_tools.uvms_loop import UVMSResult, load_scenario, run_loop, scenario_from_mapping
from marine_tools.uvms_tuning import DIVERGED_COST, decode_genes, run_ga, serial_map, steady_error_cost, uvms_cost
from marine_vehicles.uvms.plant import UVMSDisturbance

EXECUTABLES = list(get_vehicle("uvms").nodes)


def _tree(**controller: object) -> dict:
    return {
        "scenario": {"ros__parameters": {"name": "t", "vehicle": "uvms", "executables": EXECUTABLES}},
        "plant": {"ros__parameters": {"duration": 0.1, "control_period": 0.002, "integration_step": 0.002}},
        "controller": {"ros__parameters": {"method": "smc", "control_period": 0.002, **controller}},
    }


def test_scenario_checks() -> None:
    scenario_from_mapping(_tree())
    with pytest.raises(ParameterError, match="unknown parameters"):
        scenario_from_mapping(_tree(**{"smc.gain": [1.0]}))
    with pytest.raises(ParameterError, match="method"):
        scenario_from_mapping(_tree(method="pid"))
    with pytest.raises(ParameterError, match="control_period"):
        run_loop(scenario_from_mapping(_tree(control_period=0.001)))
    with pytest.raises(ParameterError, match="variant"):
        run_loop(scenario_from_mapping(_tree(variant="replica")))


def test_cost_is_the_integral_of_the_spec_weights() -> None:
    s = load_scenario("uvms_setpoint_smc")
    r = run_loop(s, duration=0.2)
    dt = 0.002
    e = r.error[:-1]
    u = r.efforts[:-1]  # allocated within the plant's own limits: applied as recorded
    expected = dt * (1e3 * np.sum(e * e) + 1e-6 * np.sum(u * u))
    assert r.cost == pytest.approx(expected, rel=1e-12)
    assert run_loop(s, duration=0.2, record=False).cost == r.cost


def test_uvms_cost_is_picklable_deterministic_and_bounded() -> None:
    fn = functools.partial(uvms_cost, method="smc", scenario="uvms_setpoint_smc", horizon=0.1)
    fn = pickle.loads(pickle.dumps(fn))
    genes = [0.3, 0.6, 0.9, 0.2, 0.5, 0.7, 0.1, 0.4, 0.8, 0.5, 0.5, 0.5]
    assert fn(genes) == fn(genes)
    # every corner of the gene box is a valid law (the dt rho / phi <= 0.5 rule holds by construction)
    for method, n in (("msismc", 16), ("smc", 12)):
        for g in (0.0, 1.0):
            gains = decode_genes([g] * n, method=method, control_period=0.002)
            k = gains[f"{method}.rho" if method == "msismc" else "smc.k"]
            assert max(0.002 * a / b for a, b in zip(k, gains[f"{method}.phi"])) <= 0.5 + 1e-12
    with pytest.raises(ParameterError, match="genes"):
        decode_genes([0.5] * 3, method="smc", control_period=0.002)


def test_msismc_genes_give_the_designed_surface() -> None:
    gains = decode_genes([0.5, 0.5, 0.5, 0.5] * 3 + [0.0, 1.0, 0.0, 1.0], method="msismc", control_period=0.002)
    omega = math.sqrt(0.5 * 100.0)
    zeta = math.sqrt(0.4 * 2.0)
    assert_allclose(gains["msismc.ki"][:3], omega**2)
    assert_allclose(gains["msismc.kp"][:3], 2 * zeta * omega)
    assert_allclose(gains["msismc.kd"], 1.0)
    assert_allclose(gains["msismc.ki"][3:], 0.25)  # omega at its low bound 0.5 for x, y


def test_diverging_run_is_penalised() -> None:
    s = load_scenario("uvms_setpoint_smc")
    tree = {k: {"ros__parameters": v} for k, v in s.sections.items()}
    tree["scenario"]["ros__parameters"] = {"name": "x", "vehicle": "uvms", "executables": EXECUTABLES,
                                           "cost.divergence_error": 0.5}  # e(0) is 2.95 m
    r = run_loop(scenario_from_mapping(tree), duration=0.1)
    assert r.diverged and len(r.t) == 1


def test_ga_goes_through_the_evaluate_parameter_and_is_repeatable() -> None:
    calls: list[int] = []

    def counting(fn, items):  # the campaign engine's evaluate_many(fn, items) shape
        calls.append(len(items))
        return serial_map(fn, items)

    kwargs = dict(method="smc", scenario="uvms_setpoint_smc", population=4, generations=2, seed=5, horizon=0.05)
    a = run_ga(**kwargs, evaluate=counting)
    b = run_ga(**kwargs)
    assert calls[0] == 4 and sum(calls) == a.evaluations and len(calls) == 3
    assert a.best_genes == b.best_genes and a.best_cost == b.best_cost
    assert all(x >= y for x, y in zip(a.history, a.history[1:]))  # elitism: never worse
    assert a.best_cost == pytest.approx(
        uvms_cost(a.best_genes, method="smc", scenario="uvms_setpoint_smc", horizon=0.05)
    )
    assert a.best_cost < DIVERGED_COST


def test_ga_through_the_campaign_engine_tunes_the_serial_gains() -> None:
    from marine_tools.campaign.tuning import engine_evaluator

    kwargs = dict(method="smc", scenario="uvms_setpoint_smc", population=6, generations=2, seed=12, horizon=0.05)
    serial = run_ga(**kwargs)
    with engine_evaluator(None, 2) as evaluate:          # an embedded LocalCluster of two worker processes
        engine = run_ga(**kwargs, evaluate=evaluate)
    assert engine.best_genes == serial.best_genes and engine.history == serial.history
    assert engine.gains == serial.gains and engine.evaluations == serial.evaluations
    assert len(set(engine.history)) > 1                  # the GA improved on its first generation


def test_evaluation_on_a_known_signal() -> None:
    t = np.arange(0.0, 5.0 + 1e-9, 0.01)
    e = np.exp(-t)  # settles in the 2 % band at t = ln 50
    position = np.zeros((len(t), 5))
    reference = np.outer(e, np.ones(5))
    efforts = np.zeros((len(t), 5))
    efforts[t < 1.0, 2] = 500.0  # thruster3 at its limit for 1 s
    r = UVMSResult(
        "synthetic",
        "smc",
        t,
        position,
        position.copy(),
        reference,
        efforts.copy(),
        efforts,
        efforts * 0,
        position.copy(),
        np.array([500.0] * 3 + [20.0] * 2),
        0.0,
        False,
    )
    m = evaluate(r, tail=1.0)
    assert_allclose(m.settling_time, math.log(50.0), atol=0.011)
    assert_allclose(m.steady_error, np.mean(e[t >= 4.0]), rtol=1e-12)
    assert m.peak_effort[2] == 500.0
    assert m.saturated_time == pytest.approx(1.0, abs=0.011)
    assert m.total_variation[2] == pytest.approx(1.0 / 5.0, rel=1e-9)  # one 500 N drop over 5 s, per limit


def _synthetic(t: np.ndarray, error: np.ndarray) -> UVMSResult:
    z = np.zeros((len(t), 5))
    return UVMSResult("synthetic", "smc", t, z, z.copy(), error, z.copy(), z.copy(), z.copy(), z.copy(),
                      np.array([500.0] * 3 + [20.0] * 2), 0.0, False)


def test_steady_error_cost_weighs_each_coordinate_by_its_settling_band() -> None:
    t = np.arange(0.0, 10.0 + 1e-9, 0.002)
    e0 = np.array([3.0, 3.0, -0.5, -0.8, -0.5])  # model order x y theta0 theta1 theta2
    error = np.outer(np.ones(len(t)), e0)
    error[t >= 5.0] = 0.02 * e0  # every coordinate at its 2 % band edge from 5 s
    r = _synthetic(t, error)
    # 5 coordinates x (e / b)^2 = 1 x 5 s (samples 5.000 .. 9.998) x weight
    assert steady_error_cost(r, weight=100.0, start=5.0) == pytest.approx(100.0 * 5 * 5.0, rel=1e-9)
    assert steady_error_cost(r, weight=0.0, start=5.0) == 0.0
    error[t >= 5.0, 4] *= 3.0  # theta2 at three bands: 9 times its share
    assert steady_error_cost(_synthetic(t, error), weight=100.0, start=5.0) == pytest.approx(100.0 * 13 * 5.0, rel=1e-9)
    assert steady_error_cost(_synthetic(t, error), weight=100.0, start=9.0) == pytest.approx(100.0 * 13 * 1.0, rel=1e-9)


def test_uvms_cost_adds_the_steady_term_only_when_weighted() -> None:
    cost = functools.partial(uvms_cost, method="smc", scenario="uvms_setpoint_smc", horizon=0.1)
    genes = [0.5] * 12
    plain = cost(genes)
    assert cost(genes, steady_weight=0.0) == plain
    r = run_loop(load_scenario("uvms_setpoint_smc").with_overrides(
        "controller", decode_genes(genes, method="smc", control_period=0.002)), duration=0.1)
    assert r.cost == plain
    expected = plain + steady_error_cost(r, weight=10.0, start=0.05)
    assert cost(genes, steady_weight=10.0, steady_from=0.5) == pytest.approx(expected, rel=1e-12)
    assert expected > plain


def test_disturbance_reading() -> None:
    d = UVMSDisturbance(0.5, math.pi / 20.0, 20.0)
    assert d.at(20.0) == 0.0
    assert d.at(30.0) == pytest.approx(0.5)
    assert d.at(0.0) == pytest.approx(0.0, abs=1e-15)
