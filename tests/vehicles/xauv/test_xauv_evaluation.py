"""The seed 002 evaluation reads only topics: the errors are the guidance's own, the headline figure and the
shipped campaign row come out unchanged, the paper tables and the actuator limits are reported; the tuning
spec decodes its genes around the scenario's gains; the registry entry names every executable."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from marine_msgs_py import topics as T
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle
from marine_tools.evaluate import evaluate_record, format_result
from marine_tools.record import record_from_bag
from marine_tools.runner import InProcessRun, run_scenario
from marine_tools.scenario import load_scenario
from marine_vehicles.xauv.evaluation import campaign_metrics, evaluate, steady_state_mae, tracking_errors
from marine_vehicles.xauv.tuning import BASELINE_SCENARIOS, SEARCH_SPACES, TUNING, decode_genes, start_parameters

ROOT = Path(__file__).resolve().parents[3]

#: seed 002 Case 2, 300 s: MAE of x_e, y_e, z_e (m) over 50-300 s (README.md, the headline figure)
CASE2_MAE = (3.32049032093958e-05, 0.0005327468045561057, 0.00023757486498069796)


def test_case2_steady_state_mae_is_the_headline_figure() -> None:
    np.testing.assert_allclose(steady_state_mae(run_scenario("xauv_case2"), 50.0, 300.0), CASE2_MAE, rtol=1e-9, atol=0)


def test_errors_from_odom_and_reference_are_the_guidances_own_bit_for_bit() -> None:
    run = InProcessRun(load_scenario("xauv_case1_2").with_overrides({"plant": {"duration": 6.0}}))
    guidance = run.components["guidance"].guidance
    step, seen = guidance.step, []

    def recording(*args, **kwargs):
        out = step(*args, **kwargs)
        seen.append((out.errors.x_e, out.errors.y_e, out.errors.z_e))
        return out

    guidance.step = recording
    t, e = tracking_errors(run.run())
    assert len(t) == 300 and len(seen) == 301                   # the final stamp t_N is left out
    np.testing.assert_array_equal(e, np.asarray(seen[:300]))


def test_a_run_without_reference_is_measured_against_its_path() -> None:
    """Another stack's bag holds its nav_msgs/Path, not our reference: on Case 1.1's straight line the
    cross-track and vertical errors from the path equal the guidance's own (x_e is 0 on a geometric path)."""
    record = run_scenario(load_scenario("xauv_case1_1").with_overrides({"plant": {"duration": 6.0}}))
    _, with_reference = tracking_errors(record)
    record.topics.pop(T.REFERENCE)
    record.add(T.GUIDANCE_PATH, 0, (0, [(-100.0, 10.0, 20.0), (1000.0, 10.0, 20.0)]))
    _, with_path = tracking_errors(record)
    np.testing.assert_allclose(with_path[:, 1:], with_reference[:, 1:], rtol=0, atol=1e-9)
    np.testing.assert_allclose(with_path[:, 0], 0.0, atol=1e-9)
    assert np.abs(with_reference[:, 1]).max() > 1.0                 # the run starts off the line


def test_the_trajectory_figure_draws_the_track_and_the_reference() -> None:
    record = run_scenario(load_scenario("xauv_case1_1").with_overrides({"plant": {"duration": 2.0}}))
    figure = next(f for f in evaluate(record).figures if f.name == "trajectory")
    (_, east, north), (_, ref_east, ref_north) = figure.panels[0].series
    state = record.array(T.ODOM)
    np.testing.assert_array_equal(north, state[:-1, 0])              # the control steps: t_N left out
    np.testing.assert_array_equal(east, state[:-1, 1])
    np.testing.assert_allclose(ref_east, 10.0)                       # Case 1.1: y_d = 10 m


def test_first_shipped_campaign_run_gives_its_row_exactly() -> None:
    from marine_tools.campaign.results import read_rows
    from marine_tools.campaign.runners import merged_scenario
    from marine_tools.campaign.spec import load_campaign, plan_runs

    spec = load_campaign(ROOT / "campaigns" / "xauv_case2_disturbance.yaml")
    run = plan_runs(spec, 1)[0]
    row = next(r for r in read_rows(ROOT / "campaigns" / "results" / "xauv_case2_disturbance_200draws_results.csv")
               if int(r["run"]) == 0)
    metrics = campaign_metrics(run_scenario(merged_scenario(run)), (50.0, float("inf")))
    assert set(metrics) == set(get_vehicle("xauv").campaign_metric_names) == {*spec.metrics, "feasible"}
    assert {k: metrics[k] for k in spec.metrics} == {k: row[k] for k in spec.metrics}
    assert metrics["feasible"] == 1.0        # the Case 2 path in still water is within the vehicle's limits


def test_evaluation_gives_table6_the_actuator_figures_and_the_limits() -> None:
    record = run_scenario("xauv_case1_3", duration=45.0)
    ev = evaluate(record)
    assert ev.case == "1.3" and ev.window == (40.0, 150.0) and ev.paper_label == "seed 002 Table 6, Case 1.3"
    assert ev.paper[("MAE", "x_e")] == 0.0012 and set(ev.errors) == {"x_e", "y_e", "z_e"}
    assert len(ev.t) == 2250 and ev.t[-1] == pytest.approx(44.98)
    assert {"fin_peak_deg", "fin_tv_deg_s", "fin_energy_rad2s", "thrust_peak_N", "thrust_tv_N_s",
            "propulsion_energy_J"} <= set(ev.actuators)
    assert ev.limits is not None and ev.limits.ok
    text = format_result(evaluate_record(record))
    assert "limits: fin angle" in text and "OK; thrust" in text and "/ 0.0012" in text
    assert [f.name for f in ev.figures] == ["trajectory", "actuators", "disturbance"]


def test_a_golden_bag_shorter_than_the_window_is_evaluated_over_the_whole_run() -> None:
    ev = evaluate(record_from_bag(ROOT / "bags" / "xauv_case2"))
    assert ev.window is None and ev.paper == {} and "after this run's end" in ev.paper_label
    assert len(ev.t) == 300                                      # t_0 .. t_N-1
    open_loop = evaluate(record_from_bag(ROOT / "bags" / "xauv_open_loop"))     # no guidance, no path error
    assert set(open_loop.errors) == {"depth_change", "heading_change", "surge_vs_drag_balance"}
    assert not np.any(open_loop.errors["depth_change"]) and not np.any(open_loop.errors["heading_change"])
    assert open_loop.actuators["thrust_peak_N"] == pytest.approx(3.86) and "open loop" in open_loop.paper_label


def test_open_loop_settles_at_the_drag_balance_speed() -> None:
    """3.86 N of thrust holds Prestero's 1.544 m/s (X_u|u| u^2 = X_T); the neutral fins hold depth and heading."""
    from marine_vehicles.xauv.evaluation import open_loop_errors
    t, errors = open_loop_errors(run_scenario("xauv_open_loop"))
    assert t[-1] == pytest.approx(59.98)
    assert abs(errors["surge_vs_drag_balance"][-1]) < 0.02 and abs(errors["surge_vs_drag_balance"][0]) < 1e-12
    assert np.abs(errors["depth_change"]).max() < 1e-9 and np.abs(errors["heading_change"]).max() < 1e-9


def test_baseline_genes_decode_around_the_scenario_gains() -> None:
    for method in SEARCH_SPACES:
        scenario = load_scenario(BASELINE_SCENARIOS[method])
        start = start_parameters(method, scenario.parameters("controller"))
        genes = TUNING.initial(scenario, method)[0]
        assert decode_genes(method, start, genes) == start
        overrides = TUNING.overrides(scenario, method, genes)
        assert set(overrides) == {"controller"} and "method" not in overrides["controller"]
        scenario.with_overrides(overrides)                       # every name is one the controller declares
        assert [g[0] for g in TUNING.genes(scenario, method)] == [c[0] for c in SEARCH_SPACES[method]]
    scenario = load_scenario("xauv_case2_fpid")
    start = start_parameters("fuzzy_pid", scenario.parameters("controller"))
    low = decode_genes("fuzzy_pid", start, [0.0] * 9)
    high = decode_genes("fuzzy_pid", start, [1.0] * 9)
    assert low["kp0"] == pytest.approx([x / 4 for x in start["kp0"]])
    assert high["kp0"] == pytest.approx([x * 4 for x in start["kp0"]])
    assert high["kp_range"] == pytest.approx([0.5 * x for x in high["kp0"]])   # the tie group follows kp0
    assert low["kd0"] == [0.0] * 3 and high["kd0"] == [0.2] * 3      # listed: the bins of (0, 0.02, .., 0.2)
    with pytest.raises(ValueError, match="fuzzy_pid takes 9 genes"):
        decode_genes("fuzzy_pid", start, [0.5])
    with pytest.raises(ParameterError, match="from its scenario xauv_case2_ismc"):
        TUNING.genes(load_scenario("xauv_case2"), "ismc")
    assert TUNING.methods() == ("ismc", "backstepping", "fuzzy_pid") and TUNING.objectives == 2


def test_cost_ranks_a_run_by_violation_then_by_its_error() -> None:
    violation, cost = TUNING.cost(run_scenario("xauv_case2_backstepping", duration=60.0))
    assert violation >= 0.0 and 0.0 < cost < 0.1


def test_the_registry_entry_names_every_executable_and_its_section() -> None:
    spec = get_vehicle("xauv")
    expected = {"plant_sim_node/xauv_plant": "plant", "guidance_node/xauv_guidance": "guidance",
                "controller_nodes/xauv_observer": "observer", "controller_nodes/xauv_controller": "controller",
                "controller_nodes/standin_controller": "controller", "allocator_node/xauv_allocator": "allocator"}
    assert {exe: spec.executable(exe)[0].section for exe in spec.aliases} == expected
    assert spec.executable("controller_nodes/standin_controller")[1] == {"method": "standin"}
    names = {s.name for s in spec.node_parameters("controller_nodes/standin_controller", {})}
    assert {"thrust", "fins", "method"} <= names and "k7" not in names
    assert [spec.method_label(m) for m in ("fttsmc", "ismc", "fuzzy_pid", "backstepping")] == \
        ["proposed", "LOS+ISMC", "LOS+FPID", "LOS+backstepping"]
    assert all(load_scenario(s).vehicle == "xauv" for s in spec.paper_runs.values())
