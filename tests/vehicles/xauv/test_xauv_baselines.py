"""Seed 002 baselines (Table 7): ISMC, fuzzy PID, backstepping cores; the Case 2 comparison of the report.

Laws are checked against values computed here from their equations (module docstrings), with the
model terms f, g of eq. (9) from the model (tested in its own module) and every law term by hand.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from controller_nodes.backstepping import BacksteppingConfig, BacksteppingLaw
from controller_nodes.fuzzy_pid import (
    FuzzyPIDConfig,
    FuzzyPIDLaw,
    load_rule_base,
    rule_base_from_mapping,
    triangle,
)
from controller_nodes.ismc import ISMCConfig, ISMCLaw
from controller_nodes.los_baseline import RateErrorIntegral, actuator_limits, winding_up
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_tools.runner import InProcessRun, run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.evaluation import actuators, tracking_errors
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.roles import LAWS, make_law

ROOT = Path(__file__).resolve().parents[3]
MODEL = XAUVModel(load_xauv_description())
I_U, _, _, I_Q, I_R = load_xauv_description().inertias

S1 = (1.0, 2.0, 3.0, 0.01, 0.02, 1.45, 0.01, -0.02, 0.03, -0.04)
CMD1 = (1.46, 0.01, 0.02)
RATE1 = (0.05, -0.01, 0.005)
EST1 = (0.3, 0.02, -0.03)
S2 = (1.03, 2.0, 3.0, 0.01, 0.02, 1.46, 0.01, -0.02, 0.028, -0.035)
CMD2 = (1.465, 0.012, 0.018)
RATE2 = (0.04, -0.008, 0.004)
EST2 = (0.31, 0.021, -0.029)
T1, T2 = 1_000_000_000, 1_020_000_000
DT = 0.02


def _terms(state, est):
    f = MODEL.drift(state[5:10])
    return (f[0], f[3], f[4]), (est[0] / I_U, est[1] / I_Q, est[2] / I_R)


def _sat(x):
    return max(-1.0, min(1.0, x))


# --- ISMC ------------------------------------------------------------------------------------

ISMC_GAINS = {"lambda": [0.3, 0.6, 0.7], "k": [1.1, 1.2, 1.3], "rho0": [0.01, 0.02, 0.03],
              "gamma": [0.5, 0.6, 0.7], "rho_max": [0.2, 0.2, 0.2], "phi": [0.005, 0.01, 0.01]}


def test_ismc_two_steps_by_hand():
    law = ISMCLaw(ISMCConfig.from_parameters(ISMC_GAINS, MODEL))
    g = ISMC_GAINS
    nu1 = (S1[5], S1[8], S1[9])
    nu2 = (S2[5], S2[8], S2[9])
    out1 = law.step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
    f1, d1 = _terms(S1, EST1)
    inertia = (I_U, I_Q, I_R)
    taus1 = []
    for i in range(3):
        z = nu1[i] - CMD1[i]
        s = z                                    # dt = 0: no integral yet
        rho = g["rho0"][i]                       # dt = 0: no adaptation yet
        tau = inertia[i] * (-f1[i] - d1[i] + RATE1[i] - g["lambda"][i] * z - g["k"][i] * s
                            - rho * _sat(s / g["phi"][i]))
        taus1.append(tau)
        assert (out1.s_u, out1.s_q, out1.s_r)[i] == pytest.approx(s, rel=1e-12, abs=1e-15)
    np.testing.assert_allclose((out1.thrust, out1.tau_q, out1.tau_r), taus1, rtol=1e-12)
    limits = actuator_limits(MODEL, nu1[0])
    assert all(abs(t) < lim for t, lim in zip(taus1, limits))    # so the integral runs at step 2

    out2 = law.step(T2, state=S2, command=CMD2, command_rates=RATE2, estimate_forces=EST2)
    f2, d2 = _terms(S2, EST2)
    for i, got in enumerate((out2.thrust, out2.tau_q, out2.tau_r)):
        z2 = nu2[i] - CMD2[i]
        integral = 0.0 + DT * z2                 # rectangle with the current error
        s = z2 + g["lambda"][i] * integral
        rho = g["rho0"][i]
        if abs(s) > g["phi"][i]:
            rho = min(rho + DT * g["gamma"][i] * (abs(s) - g["phi"][i]), g["rho_max"][i])
        tau = inertia[i] * (-f2[i] - d2[i] + RATE2[i] - g["lambda"][i] * z2 - g["k"][i] * s
                            - rho * _sat(s / g["phi"][i]))
        assert got == pytest.approx(tau, rel=1e-12)
        assert (out2.s_u, out2.s_q, out2.s_r)[i] == pytest.approx(s, rel=1e-12)
        assert law.rho[i] == pytest.approx(rho, rel=1e-12)


def test_ismc_without_estimate_ignores_it():
    a = ISMCLaw(ISMCConfig.from_parameters({**ISMC_GAINS, "use_disturbance_estimate": False}, MODEL))
    b = ISMCLaw(ISMCConfig.from_parameters({**ISMC_GAINS, "use_disturbance_estimate": False}, MODEL))
    inputs = {"state": S1, "command": CMD1, "command_rates": RATE1}
    assert a.step(T1, **inputs, estimate_forces=EST1) == b.step(T1, **inputs, estimate_forces=(0.0, 0.0, 0.0))


@pytest.mark.parametrize(("change", "words"), [
    ({"lambda": [0.3, -0.1, 0.7]}, "lambda[q]"),
    ({"k": [0.0]}, "k[u]"),
    ({"phi": [0.01, 0.01, 0.0]}, "phi[r]"),
    ({"gamma": [-1.0]}, "gamma[u]"),
    ({"rho0": [0.3, 0.0, 0.0], "rho_max": [0.2, 0.2, 0.2]}, "rho0 <= rho_max"),
    ({"lambda": [1.0, 2.0]}, "expected 1 or 3"),
])
def test_ismc_refuses_invalid_gains(change, words):
    with pytest.raises(ParameterError) as info:
        ISMCConfig.from_parameters({**ISMC_GAINS, **change}, MODEL)
    assert words in str(info.value)
    assert "rule" in str(info.value) or "expected" in str(info.value)


# --- backstepping --------------------------------------------------------------------------

def test_backstepping_by_hand():
    gains = {"k": [0.8, 1.5, 2.5], "eta": [0.01, 0.02, 0.03], "epsilon": [0.05, 0.02, 0.04]}
    law = BacksteppingLaw(BacksteppingConfig.from_parameters(gains, MODEL))
    out = law.step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
    f, d = _terms(S1, EST1)
    nu = (S1[5], S1[8], S1[9])
    inertia = (I_U, I_Q, I_R)
    expected = [inertia[i] * (-f[i] - d[i] + RATE1[i] - gains["k"][i] * (nu[i] - CMD1[i])
                              - gains["eta"][i] * math.tanh((nu[i] - CMD1[i]) / gains["epsilon"][i]))
                for i in range(3)]
    np.testing.assert_allclose((out.thrust, out.tau_q, out.tau_r), expected, rtol=1e-12)
    assert (out.s_u, out.s_q, out.s_r, out.delta_thrust_hat) == (0.0, 0.0, 0.0, 0.0)


@pytest.mark.parametrize(("change", "words"), [
    ({"k": [1.0, 0.0, 1.0]}, "k[q]"), ({"eta": [-0.1]}, "eta[u]"), ({"epsilon": [0.1, 0.1, 0.0]}, "epsilon[r]"),
])
def test_backstepping_refuses_invalid_gains(change, words):
    with pytest.raises(ParameterError) as info:
        BacksteppingConfig.from_parameters(change, MODEL)
    assert words in str(info.value) and "rule" in str(info.value)


# --- fuzzy PID -------------------------------------------------------------------------------

SMALL_RULES = {
    "inference": "sugeno",
    "labels": ["N", "Z", "P"],
    "input_sets": {"N": [-1.0, -1.0, 0.0], "Z": [-1.0, 0.0, 1.0], "P": [0.0, 1.0, 1.0]},
    "output_values": {"N": -1.0, "Z": 0.0, "P": 1.0},
    "rules": {
        "kp": [["P", "P", "Z"], ["Z", "Z", "Z"], ["Z", "P", "P"]],
        "ki": [["N", "N", "N"], ["Z", "P", "Z"], ["N", "N", "N"]],
        "kd": [["Z", "Z", "P"], ["Z", "Z", "Z"], ["P", "Z", "Z"]],
    },
}


def _small_rules_file(tmp_path: Path, tree=None) -> str:
    path = tmp_path / "rules.yaml"
    path.write_text(yaml.safe_dump(tree or SMALL_RULES))
    return str(path)


def _fis_by_hand(x1, x2):
    """The SMALL_RULES system: triangles N, Z, P; product AND; weighted average of singletons."""
    def mu(x):
        return [max(0.0, -x), 1.0 - abs(x), max(0.0, x)]
    v = {"N": -1.0, "Z": 0.0, "P": 1.0}
    m1, m2 = mu(x1), mu(x2)
    out = []
    for name in ("kp", "ki", "kd"):
        table = SMALL_RULES["rules"][name]
        num = sum(m1[i] * m2[j] * v[table[i][j]] for i in range(3) for j in range(3))
        den = sum(m1[i] * m2[j] for i in range(3) for j in range(3))
        out.append(num / den)
    return out


def test_fuzzy_inference_by_hand(tmp_path):
    rb = load_rule_base(_small_rules_file(tmp_path))
    for x1, x2 in ((0.0, 0.0), (0.5, 0.0), (-0.3, 0.7), (1.0, -1.0), (0.25, -0.6)):
        np.testing.assert_allclose(rb.infer(x1, x2), _fis_by_hand(x1, x2), rtol=1e-12, atol=1e-15)
    assert triangle(0.5, (0.0, 1.0, 1.0)) == 0.5 and triangle(1.0, (0.0, 1.0, 1.0)) == 1.0


def test_fuzzy_pid_two_steps_by_hand(tmp_path):
    p = {"rules_file": _small_rules_file(tmp_path), "kp0": [2.0, 3.0, 4.0], "ki0": [0.5, 0.6, 0.7],
         "kd0": [0.1, 0.2, 0.3], "kp_range": [1.0, 1.0, 1.0], "ki_range": [0.2, 0.3, 0.4],
         "kd_range": [0.05, 0.1, 0.1], "e_scale": [0.1, 0.05, 0.05], "ec_scale": [0.5, 0.5, 0.5],
         "integral_limit": [5.0, 1.0, 1.0], "derivative_filter_time_constant": 0.1}
    law = FuzzyPIDLaw(FuzzyPIDConfig.from_parameters(p, MODEL))
    out1 = law.step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
    out2 = law.step(T2, state=S2, command=CMD2, command_rates=RATE2, estimate_forces=EST2)
    inertia = (I_U, I_Q, I_R)
    nu1 = (S1[5], S1[8], S1[9])
    nu2 = (S2[5], S2[8], S2[9])
    gain = 1.0 - math.exp(-DT / 0.1)
    for i in range(3):
        e1 = CMD1[i] - nu1[i]
        dk = _fis_by_hand(max(-1, min(1, e1 / p["e_scale"][i])), 0.0)   # ec = 0 on the first call
        kp = p["kp0"][i] + p["kp_range"][i] * dk[0]
        tau1 = inertia[i] * (kp * e1)                                  # int e = 0, ec = 0
        assert (out1.thrust, out1.tau_q, out1.tau_r)[i] == pytest.approx(tau1, rel=1e-12)
        e2 = CMD2[i] - nu2[i]
        lagged = e1 + gain * (e2 - e1)
        ec = (lagged - e1) / DT
        int_e = DT * e2
        dk = _fis_by_hand(max(-1, min(1, e2 / p["e_scale"][i])), max(-1, min(1, ec / p["ec_scale"][i])))
        kp = p["kp0"][i] + p["kp_range"][i] * dk[0]
        ki = p["ki0"][i] + p["ki_range"][i] * dk[1]
        kd = p["kd0"][i] + p["kd_range"][i] * dk[2]
        tau2 = inertia[i] * (kp * e2 + ki * int_e + kd * ec)
        assert (out2.thrust, out2.tau_q, out2.tau_r)[i] == pytest.approx(tau2, rel=1e-12)
    assert (out2.s_u, out2.s_q, out2.s_r) == (0.0, 0.0, 0.0)


def test_shipped_rule_base_loads_and_is_even_symmetric():
    rb = load_rule_base()
    assert rb.labels == ("NB", "NM", "NS", "ZO", "PS", "PM", "PB")
    for name, table in rb.tables.items():
        assert len(table) == 7 and all(len(r) == 7 for r in table), name
        for i in range(7):
            for j in range(7):
                assert table[i][j] == table[6 - i][6 - j], (name, i, j)
    # the memberships form a partition of unity on [-1, 1]
    for x in np.linspace(-1.0, 1.0, 41):
        assert sum(rb.memberships(float(x))) == pytest.approx(1.0, abs=1e-3)


@pytest.mark.parametrize(("edit", "words"), [
    (lambda t: t.update(inference="mamdani"), "inference = 'sugeno'"),
    (lambda t: t["rules"]["kp"].pop(), "rules.kp is a 3 x 3 table"),
    (lambda t: t["rules"]["ki"][0].__setitem__(0, "XX"), "unknown ['XX']"),
    (lambda t: t["input_sets"].update(Z=[-0.2, 0.0, 0.2], N=[-1.0, -1.0, -0.5], P=[0.5, 1.0, 1.0]), "cover [-1, 1]"),
    (lambda t: t["input_sets"].update(Z=[0.5, 1.0, 1.0], P=[0.0, 0.2, 1.0]), "peaks strictly increase"),
    (lambda t: t["input_sets"].update(Z=[0.5, 0.0, 1.0]), "left <= peak <= right"),
    (lambda t: t["output_values"].update(P=2.0), "in [-1, 1]"),
    (lambda t: t["rules"].pop("kd"), "exactly the tables"),
])
def test_rule_base_validation(tmp_path, edit, words):
    tree = yaml.safe_load(yaml.safe_dump(SMALL_RULES))
    edit(tree)
    with pytest.raises(ParameterError) as info:
        load_rule_base(_small_rules_file(tmp_path, tree))
    assert words in str(info.value) and "rules.yaml" in str(info.value)
    with pytest.raises(ParameterError):
        rule_base_from_mapping(tree)


@pytest.mark.parametrize(("change", "words"), [
    ({"kp0": [1.0, 1.0, 1.0], "kp_range": [1.0, 2.0, 0.5]}, "kp0 + kp_range * min(dkp) > 0"),
    ({"ki0": [0.1, 0.1, 0.1], "ki_range": [0.2, 0.0, 0.0]}, "'ki0[u]'"),
    ({"e_scale": [0.1, 0.0, 0.1]}, "e_scale[q]"),
    ({"kd0": [-0.1]}, "kd0[u]"),
])
def test_fuzzy_pid_refuses_invalid_gains(change, words):
    with pytest.raises(ParameterError) as info:
        FuzzyPIDConfig.from_parameters(change, MODEL)
    assert words in str(info.value) and "rule" in str(info.value)


# --- shared: rejection, anti-windup, registry ----------------------------------------------

@pytest.mark.parametrize("method", ["ismc", "fuzzy_pid", "backstepping"])
def test_rejects_nan_and_stale_stamps_without_changing_state(method):
    law = make_law(method, {})
    ref = make_law(method, {})
    law.step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
    ref.step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
    bad_state = list(S2)
    bad_state[8] = math.nan
    with pytest.raises(MessageRejected):
        law.step(T2, state=bad_state, command=CMD2, command_rates=RATE2, estimate_forces=EST2)
    with pytest.raises(MessageRejected):
        law.step(T2, state=S2, command=CMD2, command_rates=RATE2, estimate_forces=(0.0, math.inf, 0.0))
    with pytest.raises(MessageRejected):
        law.step(T1, state=S2, command=CMD2, command_rates=RATE2, estimate_forces=EST2)            # repeated stamp
    with pytest.raises(MessageRejected):
        law.step(T1 - 1, state=S2, command=CMD2, command_rates=RATE2, estimate_forces=EST2)        # out of order
    inputs = {"state": S2, "command": CMD2, "command_rates": RATE2, "estimate_forces": EST2}
    assert law.step(T2, **inputs) == ref.step(T2, **inputs)


def test_conditional_integration_holds_while_winding_up():
    assert winding_up(6.48, 6.48, -0.1) and winding_up(-7.0, 6.48, 0.1)
    assert not winding_up(6.48, 6.48, 0.1) and not winding_up(3.0, 6.48, -0.1)
    integ = RateErrorIntegral((0.05, math.inf, math.inf))
    v = integ.advance(1.0, (0.1, -0.2, 0.3), (0.0, 10.0, -10.0), (6.48, 5.0, 5.0))
    assert v == (0.05, 0.0, 0.0)      # u clamped at its limit, q and r held (saturated, pushing further)
    v = integ.advance(1.0, (0.1, 0.2, -0.3), (0.0, 10.0, -10.0), (6.48, 5.0, 5.0))
    assert v == (0.05, 0.2, -0.3)     # errors now pull back out of saturation: integrate


def test_registry_has_every_baseline_with_the_common_interface():
    for method in ("fttsmc", "ismc", "fuzzy_pid", "backstepping"):
        spec = LAWS[method]
        assert all(hasattr(s, "name") for s in spec.config_class.PARAMETERS)
        out = make_law(method, {}).step(T1, state=S1, command=CMD1, command_rates=RATE1, estimate_forces=EST1)
        assert all(math.isfinite(v) for v in out[1:])
    with pytest.raises(ParameterError, match="method"):
        make_law("pid", {})


# --- closed loop -----------------------------------------------------------------------------

@pytest.mark.parametrize("scenario", ["xauv_case2_ismc", "xauv_case2_fpid", "xauv_case2_backstepping"])
def test_baseline_scenario_tracks_case2_for_30_s(scenario):
    sc = load_scenario(scenario)
    assert sc.resolved("guidance")["los_law"] == "los"
    assert sc.resolved("allocator")["method"] == "pseudo_inverse"
    record = run_scenario(sc, duration=30.0)
    t, err = tracking_errors(record)
    _, fins, _, thrust = actuators(record)
    assert len(t) == 1500                         # the control steps t_0 .. t_N-1
    assert np.all(np.isfinite(err))
    p = np.linalg.norm(err, axis=1)
    assert p.max() <= p[0] + 0.5                  # no growth beyond the initial 10 m offset
    assert p[t >= 25.0].max() < 2.0               # converging towards the path by 25-30 s
    desc = load_xauv_description()
    assert np.abs(fins).max() <= desc.fins.max_angle + 1e-9
    assert (np.abs(np.diff(fins, axis=0)) / 0.02).max() <= desc.fins.max_rate * (1 + 1e-9) + 1e-12
    assert np.abs(thrust).max() <= desc.max_thrust + 1e-12


# --- the Case 2 comparison (report) ------------------------------------------------------------

def test_table8_and_energies_of_run_arrays():
    from marine_vehicles.xauv.report import RunArrays, energy_table, format_table8, table8
    t = np.arange(0.0, 300.02, 0.02)
    rng = np.random.default_rng(1)
    runs = []
    for label, scale in (("proposed", 1.0), ("LOS+ISMC", 2.0)):
        err = scale * 1e-3 * np.column_stack([np.sin(t), np.cos(t), rng.standard_normal(t.size)])
        runs.append(RunArrays(label, t, err, np.full((t.size, 4), 0.01 * scale), np.full(t.size, 3.0),
                              np.full(t.size, 1.5), surfaces=np.zeros((t.size, 3))))
    rows = table8(runs)
    m = (t >= 50.0) & (t <= 300.0)
    np.testing.assert_allclose(rows[1].mae, np.abs(runs[1].errors[m]).mean(axis=0), rtol=1e-12)
    np.testing.assert_allclose(rows[1].var, runs[1].errors[m].var(axis=0), rtol=1e-12)
    assert rows[1].fin_energy == pytest.approx(4 * 0.02 ** 2 * 300.0, rel=1e-9)
    assert rows[1].propulsion_energy == pytest.approx(4.5 * 300.0, rel=1e-9)
    text = format_table8(rows) + energy_table(rows)
    assert "/ 0.0017" in text and "/ 0.0021" in text                 # the paper's MAE(x_e) beside ours
    with pytest.raises(ValueError, match="fins"):
        RunArrays("x", t, runs[0].errors, np.zeros((t.size, 3)), runs[0].thrust, runs[0].u)


def test_report_on_runs_shorter_than_the_windows_is_over_the_whole_runs(tmp_path):
    from marine_tools.record import record_from_bag
    from marine_vehicles.xauv.report import report
    text = report({"proposed": record_from_bag(ROOT / "bags" / "xauv_case2"),
                   "Case 1.1": record_from_bag(ROOT / "bags" / "xauv_case1_1")}, out=tmp_path)
    assert text.count("whole run (before the paper's window), ours / paper") == 2 and "| proposed |" in text


def test_report_orders_table8_writes_the_figures_and_gives_table6(tmp_path):
    from marine_vehicles.xauv.report import report
    records = {"LOS+ISMC": run_scenario("xauv_case2_ismc", duration=60.0),
               "proposed": run_scenario("xauv_case2", duration=60.0),
               "Case 1.3": run_scenario("xauv_case1_3", duration=45.0)}
    text = report(records, out=tmp_path)
    assert text.index("| proposed | LOS+ISMC |") < text.index("## Table 6")     # Table 8 column order
    assert "/ 0.0017" in text and "/ 0.0021" in text and "/ 0.0012" in text   # Table 8, Table 6
    assert (tmp_path / "table8.md").read_text() in text
    for name in ("table8.md", "energy.png", "xauv_sliding_surfaces.png"):
        assert (tmp_path / name).stat().st_size > 0


def test_report_replays_the_sliding_surfaces_of_a_recorded_bag():
    """The surfaces are on no topic: the bag's controller core is stepped again on its recorded inputs."""
    from marine_tools.record import record_from_bag
    from marine_vehicles.xauv.report import run_arrays
    for bag, label in (("xauv_case2", "proposed"), ("xauv_case2_ismc", "LOS+ISMC")):
        record = record_from_bag(ROOT / "bags" / bag)
        assert record.spec.method_label(record.method) == label
        run = run_arrays(label, record)
        assert run.surfaces is not None and run.surfaces.shape == (run.t.size, 3) == (300, 3)
        assert np.all(np.isfinite(run.surfaces))


def test_replayed_sliding_surfaces_are_the_laws_own_bit_for_bit():
    """Stepping the law again on the record's inputs gives what the law computed in the run, and the
    golden bag's record gives the same (the same inputs)."""
    from marine_tools.record import record_from_bag
    from marine_vehicles.xauv.report import sliding_surfaces

    run = InProcessRun(load_scenario("xauv_case2").with_overrides({"plant": {"duration": 2.0}}))
    component = run.components["controller"]
    law, seen = component.law, []

    class Recording:
        def step(self, stamp_ns, **inputs):
            out = law.step(stamp_ns, **inputs)
            seen.append((out.s_u, out.s_q, out.s_r))
            return out

    component.law = Recording()
    record = run.run()
    ours = sliding_surfaces(record)
    assert ours is not None and ours.shape == (100, 3)
    np.testing.assert_array_equal(ours, np.asarray(seen[:100]))          # t_N's step left out
    bag = sliding_surfaces(record_from_bag(ROOT / "bags" / "xauv_case2"))
    assert bag is not None
    np.testing.assert_array_equal(ours, bag[:100])
