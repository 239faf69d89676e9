"""UVMS scenario rules, evaluation from the record, GA cost, genes and tuning spec (seed 003 section 4;
marine_vehicles/uvms/README.md, "GA tuning").  Short horizons.

The expected GA results are the old serial GA's (``marine_tools.uvms_tuning.run_ga`` of commit 7e96ceb,
before the vehicle moved onto the one pipeline) for the same seed and budget: the spec on the one runner
must find the same genes with the same costs, evaluation by evaluation."""

from __future__ import annotations

import functools
import json
import math
import pickle
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle, resolve
from marine_tools.campaign.tuning import engine_evaluator, real_coded_ga, serial_map
from marine_tools.record import record_from_bag
from marine_tools.runner import run_scenario
from marine_tools.scenario import load_scenario, scenario_from_tree
from marine_vehicles.uvms.evaluation import UVMSRun, ga_cost, metrics, run_of
from marine_vehicles.uvms.plant import UVMSDisturbance
from marine_vehicles.uvms.tuning import (
    DIVERGED_COST,
    TUNING,
    UVMSTuning,
    decode_genes,
    diverged_at,
    encode_gains,
    steady_error_cost,
)

EXECUTABLES = list(get_vehicle("uvms").aliases)
BAGS = Path(__file__).resolve().parents[3] / "bags"
GENES12 = [0.3, 0.6, 0.9, 0.2, 0.5, 0.7, 0.1, 0.4, 0.8, 0.5, 0.5, 0.5]

#: The old serial GA (``run_ga``) on ``uvms_setpoint_smc`` with SMC: population 4 x 2 generations, seed 5,
#: horizon 0.05 s, the paper's J alone (steady weight 0).
OLD_GA_4X2_SEED5 = {
    "best_genes": [0.46906904778216374, 0.24657283261983032, 0.5437608592359304, 0.5739411879281008,
                   0.013114189588902203, 0.21672980046384815, 0.2794823660111103, 0.9163453718085519,
                   0.7657254516291417, 0.15960421235803823, 0.7971469914312045, 0.13876741839890316],
    "best_cost": 923.9419208019075,
    "history": [923.9419208019075, 923.9419208019075, 923.9419208019075],
    "evaluations": 10,
}
#: The same, population 6 x 2 generations, seed 12.
OLD_GA_6X2_SEED12 = {
    "best_genes": [0.145302794710103, 0.4400547919247698, 0.16226732238888864, 0.9059729815293226,
                   0.05882432741086607, 0.8188201278420804, 0.08450182359431879, 0.6869455040935417,
                   0.3369995927917676, 0.4046142831286491, 0.8424033678125618, 0.018604300312002775],
    "best_cost": 921.871093144766, "history": [921.8729273415502, 921.871093144766, 921.871093144766],
    "evaluations": 16,
}
#: The old serial GA with the cost the shipped gains were tuned with (J + J_s, w = 100 from half the 10 s
#: horizon): SMC on ``uvms_setpoint_smc``, population 4 x 1 generation, seed 2.
OLD_GA_SHIPPED_COST = {
    "best_genes": [0.8935715365829885, 0.7967599214216395, 0.7344016918939777, 0.8913782851142482,
                   0.762885483833071, 0.7897476374617632, 0.4617101308645162, 0.9888136384375239,
                   0.9304701468459995, 0.16118465330401888, 0.7540040716518721, 0.7151508982374535],
    "best_cost": 29177.312598529978, "history": [47686.86619500248, 29177.312598529978], "evaluations": 7,
}


def _tree(**controller: object) -> dict:
    return {
        "scenario": {"ros__parameters": {"name": "t", "vehicle": "uvms", "executables": EXECUTABLES}},
        "plant": {"ros__parameters": {"duration": 0.1, "control_period": 0.002, "integration_step": 0.002}},
        "controller": {"ros__parameters": {"method": "smc", "control_period": 0.002, **controller}},
    }


def test_scenario_checks() -> None:
    scenario_from_tree(_tree(), path=Path("t.yaml"))
    with pytest.raises(ParameterError, match="unknown parameters"):
        scenario_from_tree(_tree(**{"smc.gain": [1.0]}), path=Path("t.yaml"))
    with pytest.raises(ParameterError, match="method"):
        scenario_from_tree(_tree(method="pid"), path=Path("t.yaml"))
    with pytest.raises(ParameterError, match="control_period"):
        scenario_from_tree(_tree(control_period=0.001), path=Path("t.yaml"))
    with pytest.raises(ParameterError, match="variant"):
        scenario_from_tree(_tree(variant="replica"), path=Path("t.yaml"))


def test_the_registry_names_the_spec() -> None:
    assert resolve(get_vehicle("uvms").tuning) is TUNING
    assert TUNING.methods() == ("msismc", "smc") and TUNING.objectives == 1
    assert (TUNING.horizon, TUNING.steady_weight, TUNING.steady_from) == (10.0, 100.0, 0.5)


def test_cost_is_the_integral_of_the_paper_weights() -> None:
    record = run_scenario("uvms_setpoint_smc", duration=0.2)
    run = run_of(record)
    dt = 0.002
    e = run.error[:-1]
    u = run.efforts[:-1]  # allocated within the plant's own limits: applied as recorded
    expected = dt * (1e3 * np.sum(e * e) + 1e-6 * np.sum(u * u))
    assert ga_cost(run) == pytest.approx(expected, rel=1e-12)
    assert UVMSTuning(horizon=0.2, steady_weight=0.0).cost(record) == ga_cost(run)
    # the golden bag (a lock-step run of the same 0.2 s) gives the same cost, bit for bit
    assert ga_cost(run_of(record_from_bag(BAGS / "uvms_setpoint_smc"))) == ga_cost(run)


def test_fitness_is_picklable_deterministic_and_bounded() -> None:
    spec = UVMSTuning(horizon=0.1, steady_weight=0.0)
    fn = functools.partial(spec.fitness, load_scenario("uvms_setpoint_smc"), "smc")
    fn = pickle.loads(pickle.dumps(fn))
    assert fn(GENES12) == fn(GENES12) == 1838.625719130194   # the old uvms_cost of these genes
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


@pytest.mark.parametrize("name", ["uvms_setpoint", "uvms_setpoint_smc", "uvms_track", "uvms_track_smc"])
def test_the_shipped_gains_encode_to_their_ga_genes(name: str) -> None:
    """The scenario's gains (written to 6 digits) encode back to the genes its ``# GA genes`` comment
    records, and a spec that starts from the scenario starts the population there."""
    scenario = load_scenario(name)
    line = next(x for x in scenario.path.read_text().splitlines() if x.startswith("# GA genes: "))
    recorded = json.loads(line.removeprefix("# GA genes: "))
    method = scenario.resolved("controller")["method"]
    (genes,) = UVMSTuning(start_from_scenario=True).initial(scenario, method)
    assert_allclose(genes, recorded, atol=2e-6)
    assert TUNING.initial(scenario, method) == []
    assert encode_gains(load_scenario("uvms_setpoint_paper_gains").resolved("controller"), method="msismc",
                        control_period=0.002) is None    # Kd != 1: not of the genes' form
    decoded = decode_genes(genes, method=method, control_period=0.002)
    assert_allclose(encode_gains(decoded, method=method, control_period=0.002), genes, rtol=0, atol=1e-12)


def test_diverging_run_is_penalised() -> None:
    record = run_scenario("uvms_setpoint_smc", duration=0.1)
    run = run_of(record)
    assert diverged_at(run, 0.5) == 0 and diverged_at(run) is None   # e(0) is 2.95 m
    for steady in (0.0, 100.0):
        spec = UVMSTuning(horizon=0.1, steady_weight=steady, divergence_error=0.5)
        assert spec.cost(record) == 2.0 * DIVERGED_COST      # the whole horizon missed
    assert UVMSTuning(horizon=0.1).cost(record) < DIVERGED_COST


def test_ga_goes_through_the_evaluate_parameter_and_is_repeatable() -> None:
    calls: list[int] = []

    def counting(fn, items):  # the campaign engine's evaluate_many(fn, items) shape
        calls.append(len(items))
        return serial_map(fn, items)

    spec = UVMSTuning(horizon=0.05, steady_weight=0.0)
    start = load_scenario("uvms_setpoint_smc")
    fn = functools.partial(spec.fitness, start, "smc")
    kwargs = dict(n_genes=len(spec.genes(start, "smc")), population=4, generations=2, seed=5,
                  initial=spec.initial(start, "smc"))
    a = real_coded_ga(fn, **kwargs, evaluate=counting)
    b = real_coded_ga(fn, **kwargs)
    assert calls[0] == 4 and sum(calls) == a.evaluations and len(calls) == 3
    assert a.best_genes == b.best_genes and a.best_fitness == b.best_fitness
    history = [h[0] for h in a.history]
    assert all(x >= y for x, y in zip(history, history[1:]))  # elitism: never worse
    assert a.best_fitness[0] == fn(a.best_genes) < DIVERGED_COST
    assert (a.best_genes, a.best_fitness[0], history, a.evaluations) == (
        OLD_GA_4X2_SEED5["best_genes"], OLD_GA_4X2_SEED5["best_cost"], OLD_GA_4X2_SEED5["history"],
        OLD_GA_4X2_SEED5["evaluations"])


def test_ga_through_the_campaign_engine_tunes_the_serial_gains() -> None:
    spec = UVMSTuning(horizon=0.05, steady_weight=0.0)
    start = load_scenario("uvms_setpoint_smc")
    fn = functools.partial(spec.fitness, start, "smc")
    kwargs = dict(n_genes=12, population=6, generations=2, seed=12)
    serial = real_coded_ga(fn, **kwargs)
    with engine_evaluator(None, 2) as evaluate:          # an embedded LocalCluster of two worker processes
        engine = real_coded_ga(fn, **kwargs, evaluate=evaluate)
    assert engine.best_genes == serial.best_genes and engine.history == serial.history
    assert engine.evaluations == serial.evaluations
    assert len(set(engine.history)) > 1                  # the GA improved on its first generation
    assert (serial.best_genes, serial.best_fitness[0], [h[0] for h in serial.history], serial.evaluations) == (
        OLD_GA_6X2_SEED12["best_genes"], OLD_GA_6X2_SEED12["best_cost"], OLD_GA_6X2_SEED12["history"],
        OLD_GA_6X2_SEED12["evaluations"])


def test_marine_tune_finds_the_old_serial_gas_gains(tmp_path: Path) -> None:
    """``marine tune uvms`` (the generic search on this vehicle's spec, 10 s horizon, J + J_s) finds what the
    old serial GA found for the same seed and budget."""
    from marine_tools.campaign.tune import tune

    text = tune("uvms", method="smc", scenario="uvms_setpoint_smc", population=4, generations=1, seed=2,
                workers=None, scheduler=None, out=tmp_path, serial=True)
    found = json.loads((tmp_path / "tuned.json").read_text())
    assert "uvms smc from uvms_setpoint_smc" in text
    assert found["best_genes"] == OLD_GA_SHIPPED_COST["best_genes"]
    assert found["best_fitness"] == [OLD_GA_SHIPPED_COST["best_cost"]]
    assert [h[0] for h in found["history"]] == OLD_GA_SHIPPED_COST["history"]
    assert found["evaluations"] == OLD_GA_SHIPPED_COST["evaluations"]
    tuned = load_scenario(tmp_path / "tuned.yaml")
    assert list(tuned.resolved("controller")["smc.lambda"]) == decode_genes(
        OLD_GA_SHIPPED_COST["best_genes"], method="smc", control_period=0.002)["smc.lambda"]
    assert tuned.duration == 10.0


def _synthetic(t: np.ndarray, error: np.ndarray, efforts: np.ndarray | None = None) -> UVMSRun:
    z = np.zeros((len(t), 5))
    stamps = np.round(t * 1e9).astype(np.int64)
    return UVMSRun("synthetic", "smc", stamps, t, z, z.copy(), error, z.copy(),
                   z.copy() if efforts is None else efforts, z.copy(), z.copy(), {},
                   np.array([500.0] * 3 + [20.0] * 2), float(t[1] - t[0]))


def test_evaluation_on_a_known_signal() -> None:
    t = np.arange(0.0, 5.0 + 1e-9, 0.01)
    e = np.exp(-t)  # settles in the 2 % band at t = ln 50
    efforts = np.zeros((len(t), 5))
    efforts[t < 1.0, 2] = 500.0  # thruster3 at its limit for 1 s
    m = metrics(_synthetic(t, np.outer(e, np.ones(5)), efforts), tail=1.0)
    assert_allclose(m.settling_time, math.log(50.0), atol=0.011)
    assert_allclose(m.steady_error, np.mean(e[t >= 4.0]), rtol=1e-12)
    assert m.peak_effort[2] == 500.0
    assert m.saturated_time == pytest.approx(1.0, abs=0.011)
    assert m.total_variation[2] == pytest.approx(1.0 / 5.0, rel=1e-9)  # one 500 N drop over 5 s, per limit
    assert math.isnan(m.cost)                              # no actuators/applied: no J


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


def test_cost_adds_the_steady_term_only_when_weighted() -> None:
    start = load_scenario("uvms_setpoint_smc")
    genes = [0.5] * 12
    plain = UVMSTuning(horizon=0.1, steady_weight=0.0).fitness(start, "smc", genes)
    weighted = UVMSTuning(horizon=0.1, steady_weight=10.0, steady_from=0.5)
    record = run_scenario(start.with_overrides(weighted.overrides(start, "smc", genes)))
    assert ga_cost(run_of(record)) == plain
    expected = plain + steady_error_cost(run_of(record), weight=10.0, start=0.05)
    assert weighted.fitness(start, "smc", genes) == pytest.approx(expected, rel=1e-12)
    assert weighted.fitness(start, "smc", genes) == 7853.4365932525625   # the old uvms_cost of these genes
    assert expected > plain


def test_old_cost_with_the_shipped_term_on_msismc() -> None:
    spec = UVMSTuning(horizon=0.4)
    assert spec.fitness(load_scenario("uvms_setpoint"), "msismc", [0.4] * 16) == 496400.5341290671   # old uvms_cost


def test_disturbance_reading() -> None:
    d = UVMSDisturbance(0.5, math.pi / 20.0, 20.0)
    assert d.at(20.0) == 0.0
    assert d.at(30.0) == pytest.approx(0.5)
    assert d.at(0.0) == pytest.approx(0.0, abs=1e-15)
