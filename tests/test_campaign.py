"""Campaigns (``marine campaign``, docs/PIPELINE.md): schema, seeded draws, Dask engine, resumable table, error rows.

Runs are short (a few seconds of simulated time) so each Dask round costs mostly its start-up.
Identical rows are compared with every column but ``wall_time`` and ``host``.
"""

from __future__ import annotations

import dataclasses
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from waiting import wait_until

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_tools.campaign import runners
from marine_tools.campaign.cli import run_campaign
from marine_tools.campaign.engine import RunError, evaluate_many
from marine_tools.campaign.results import read_rows
from marine_tools.campaign.spec import load_campaign, parse_campaign, plan_runs
from marine_tools.cli import main as marine_main
from marine_tools.evaluation import EvaluationError

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "campaigns"

#: A small XAUV campaign: 3 draws x 2 methods, 1.5 s runs.
SMALL = {
    "name": "small",
    "vehicle": "xauv",
    "seed": 7,
    "draws": 3,
    "methods": {"fttsmc": "xauv_case2", "ismc": "xauv_case2_ismc"},
    "set": {"plant.duration": 1.5},
    "random": {"amplitude": {"uniform": [0.5, 2.0]}, "phase": {"uniform": [0.0, 6.283185307179586]},
               "dy0": {"normal": [0.0, 1.0]}},
    "apply": {"plant.disturbance.u.coefficient": {"scale": "amplitude"},
              "plant.disturbance.q.coefficient": {"scale": "amplitude"},
              "plant.disturbance.u.sin_phase": "phase",
              "plant.initial_state": {"add": [0, "dy0", 0, 0, 0, 0, 0, 0, 0, 0]}},
    "metrics": ["mae_x", "mae_y", "mae_z", "mae_sum", "max_position_error", "fin_energy"],
    "objective": "mae_sum",
    "success": {"max_position_error": {"below": 20.0}},
}


def _spec(tree: dict | None = None, **changes):
    return parse_campaign({**(tree or SMALL), **changes}, source="test")


def _comparable(rows):
    return sorted(({k: v for k, v in r.items() if k not in ("wall_time", "host")} for r in rows),
                  key=lambda r: r["run"])


#: ``marine`` of this checkout in a subprocess (PYTHONPATH: the checkout), its arguments after ``-c``.
MARINE = "from marine_tools.cli import main; raise SystemExit(main())"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


# --- schema ------------------------------------------------------------------------------------

@pytest.mark.parametrize(("change", "needle"), [
    ({"draw": 5}, "unknown keys ['draw']"),
    ({"methods": {"fttsmc": {"scenario": "xauv_case2", "gains": {}}}}, "takes 'scenario' and optionally 'set'"),
    ({"random": {**SMALL["random"], "amplitude": {"gauss": [0, 1]}}}, "must be one of"),
    ({"apply": {**SMALL["apply"], "plant.disturbance.u.coeficient": {"scale": "amplitude"}}},
     "parameter 'plant.disturbance.u.coeficient' is not declared by the 'plant' node"),
    ({"apply": {**SMALL["apply"], "plant.duration": "speed"}}, "uses 'speed'"),
    ({"random": {**SMALL["random"], "unused": {"uniform": [0, 1]}}}, "variable 'unused' is defined but no"),
    ({"metrics": ["mae_x", "rmse_x"]}, "unknown metrics ['rmse_x']"),
    ({"vehicle": "submarine"}, "vehicle 'submarine' is not one of"),
    ({"methods": {"fttsmc": "xauv_case2", "smc": "rov5_smc"}}, "scenario rov5_smc is for vehicle 'rov5'"),
    ({"success": {"mae_x": {"under": 1}}}, "must be {below: number}"),
])
def test_bad_campaigns_are_rejected_by_name(change, needle):
    with pytest.raises(ParameterError, match="campaign test: ") as info:
        _spec(**change)
    assert needle in str(info.value)


def test_shipped_campaigns_parse_and_plan():
    for name, methods, runs in (("xauv_case2_disturbance", ["fttsmc", "ismc", "fuzzy_pid", "backstepping"], 800),
                                ("rov5_model_error", ["ndob_bftsmc", "smc", "bftsmc", "afsmc"], 800)):
        spec = load_campaign(SHIPPED / f"{name}.yaml")
        assert list(spec.methods) == methods and spec.total_runs == runs
        plan = plan_runs(spec, 8)
        assert [r.method for r in plan] == methods * 2 and [r.draw for r in plan] == [0] * 4 + [1] * 4


def test_draws_depend_only_on_seed_and_index():
    spec = _spec()
    full = plan_runs(spec)
    assert [r.index for r in full] == list(range(6))
    assert plan_runs(spec, 3) == full[:3]                                   # --runs N: the first N
    assert full[0].variables == full[1].variables                           # methods share a draw
    assert full[0].variables != full[2].variables
    # a variable's draw does not move when another variable is added
    more = _spec(random={**SMALL["random"], "extra": {"uniform": [0, 1]}},
                 apply={**SMALL["apply"], "plant.disturbance.v.sin_phase": "extra"})
    assert all(plan_runs(more)[i].variables["amplitude"] == full[i].variables["amplitude"] for i in range(6))
    # the overrides are the drawn values applied to the base scenario
    base = runners.base_sections(full[2].scenario)["plant"]
    v = full[2].variables
    assert 0.5 <= v["amplitude"] <= 2.0
    assert full[2].overrides["plant"]["disturbance.u.coefficient"] == [base["disturbance.u.coefficient"][0]
                                                                      * v["amplitude"]]
    assert full[2].overrides["plant"]["initial_state"][1] == base["initial_state"][1] + v["dy0"]
    assert full[2].overrides["plant"]["disturbance.u.sin_phase"] == v["phase"]
    # a different seed draws differently
    assert plan_runs(_spec(seed=8))[0].variables != full[0].variables


def test_plant_phase_knob_shifts_the_disturbance_and_defaults_to_seed_002():
    from marine_vehicles.xauv.plant import XAUVPlantConfig
    sections = runners.base_sections(plan_runs(_spec())[0].scenario)["plant"]
    nominal = XAUVPlantConfig.from_parameters(sections).disturbance
    shifted = XAUVPlantConfig.from_parameters({**sections, "disturbance.u.sin_phase": 0.5}).disturbance
    t, nu = 3.0, (1.2, 0.1, 0.0, 0.0, 0.0)
    ch = nominal.channels[0]
    expected = 31.41 / nominal.inertias[0] * (ch.constant + ch.sin_amplitude * math.sin(0.3 * t + 0.5)
                                              + ch.cos_amplitude * math.cos(0.2 * t) + ch.square_amplitude * 1.44)
    assert shifted.accelerations(t, nu)[0] == pytest.approx(expected, rel=1e-12)
    assert shifted.accelerations(t, nu)[0] != nominal.accelerations(t, nu)[0]
    assert shifted.accelerations(t, nu)[1:] == nominal.accelerations(t, nu)[1:]


# --- engine and identical rows ------------------------------------------------------------------

@pytest.fixture(scope="module")
def campaign_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("campaign") / "small.yaml"
    path.write_text(yaml.safe_dump(SMALL))
    return path


@pytest.fixture(scope="module")
def one_worker_rows(campaign_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("w1")
    outcome = run_campaign(load_campaign(campaign_file), out=out, workers=1, plots=False)
    assert sorted(outcome.executed) == list(range(6))
    return read_rows(out / "results.csv")


def test_one_worker_rows_are_the_in_process_runs(one_worker_rows, campaign_file):
    assert [r["run"] for r in one_worker_rows] == list(range(6))            # file sorted by run index
    spec = load_campaign(campaign_file)
    for row, run in zip(one_worker_rows, plan_runs(spec)):
        direct = runners.run_one(run)["metrics"]
        assert {m: row[m] for m in spec.metrics} == direct                     # bit-identical floats
        assert row["success"] is True and row["error"] is None and row["wall_time"] > 0
        assert row["amplitude"] == run.variables["amplitude"]


def test_two_local_workers_give_identical_rows(one_worker_rows, campaign_file, tmp_path):
    run_campaign(load_campaign(campaign_file), out=tmp_path, workers=2)
    assert _comparable(read_rows(tmp_path / "results.csv")) == _comparable(one_worker_rows)
    summary = (tmp_path / "summary.txt").read_text()
    assert "fttsmc" in summary and "ranking by mae_sum" in summary
    assert (tmp_path / "distributions.png").stat().st_size > 0 and (tmp_path / "worst_cases.png").exists()


@pytest.fixture(scope="module")
def external_cluster():
    """``dask scheduler`` + two ``dask worker`` processes on 127.0.0.1 (free ports), stopped afterwards."""
    dask = shutil.which("dask", path=str(Path(sys.executable).parent)) or shutil.which("dask")
    assert dask, "the 'dask' command comes with distributed"
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    for _ in range(2):
        procs.append(subprocess.Popen(
            [dask, "worker", address, "--nthreads", "1", "--host", "127.0.0.1", "--no-dashboard",
             "--worker-port", str(_free_port()), "--nanny-port", str(_free_port())],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
    try:
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_separate_scheduler_and_two_workers_give_identical_rows(one_worker_rows, campaign_file, tmp_path,
                                                                external_cluster):
    code = marine_main(["campaign", str(campaign_file), "--out", str(tmp_path), "--scheduler", external_cluster,
                          "--workers", "2", "--no-plots"])
    assert code == 0
    assert _comparable(read_rows(tmp_path / "results.csv")) == _comparable(one_worker_rows)


def test_engine_keeps_submission_order_and_turns_raises_into_error_records(external_cluster):
    seen = []
    results = evaluate_many(math.sqrt, [4.0, -1.0, 9.0, 16.0], scheduler=external_cluster,
                            on_result=lambda i, r: seen.append(i))
    assert results[0] == 2.0 and results[2] == 3.0 and results[3] == 4.0
    assert isinstance(results[1], RunError) and results[1].error == "ValueError: math domain error"
    assert sorted(seen) == [0, 1, 2, 3]


# --- resume after a kill ---------------------------------------------------------------------------

def test_killed_campaign_resumes_with_only_the_missing_runs(tmp_path, external_cluster):
    tree = {**SMALL, "draws": 6, "set": {"plant.duration": 12.0}}        # 12 runs of about 0.3 s each
    campaign = tmp_path / "resume.yaml"
    campaign.write_text(yaml.safe_dump(tree))
    out = tmp_path / "out"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-c", MARINE, "campaign", str(campaign), "--out", str(out),
                             "--scheduler", external_cluster, "--no-plots"], env=env, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    table = out / "results.csv"

    def two_rows() -> bool:
        if table.exists() and len(table.read_text().splitlines()) >= 3:   # header + 2 rows
            return True
        assert proc.poll() is None, "the campaign ended before it could be killed"
        return False

    try:
        wait_until(two_rows, timeout=120, what="the campaign's first 2 rows")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)                                # the campaign's client process
        proc.wait()
    done = {r["run"] for r in read_rows(table)}
    assert 2 <= len(done) < 12
    with open(table, "a") as f:                                            # a row torn by the kill
        f.write("11,5,ismc,1.2")
    outcome = run_campaign(load_campaign(campaign), out=out, scheduler=external_cluster, plots=False)
    assert sorted(outcome.executed) == sorted(set(range(12)) - done)
    rows = read_rows(table)
    assert [r["run"] for r in rows] == list(range(12))
    again = run_campaign(load_campaign(campaign), out=out, scheduler=external_cluster, plots=False)
    assert again.executed == []
    with pytest.raises(ParameterError, match="different campaign"):
        run_campaign(load_campaign(campaign, extra_set={"plant.duration": 2.0}), out=out, plots=False)


# --- failing runs ------------------------------------------------------------------------------------

def test_raising_and_diverging_runs_become_error_rows_with_rerunnable_scenarios(tmp_path, external_cluster):
    tree = {**SMALL, "draws": 1, "methods": {"fttsmc": "xauv_case2"},
            "random": {}, "grid": {"step": [0.02, 0.03], "gain": [1.0, 1.0e3]},
            "apply": {"plant.integration_step": "step",
                      "plant.disturbance.u.coefficient": {"scale": "gain"},
                      "plant.disturbance.q.coefficient": {"scale": "gain"}}}
    spec = _spec(tree)
    outcome = run_campaign(spec, out=tmp_path, scheduler=external_cluster, plots=True)
    rows = {(r["step"], r["gain"]): r for r in outcome.rows}
    assert len(rows) == 4
    good = rows[(0.02, 1.0)]
    assert good["success"] is True and good["error"] is None
    raised = rows[(0.03, 1.0)]                       # 0.03 s does not divide the 0.02 s control period
    assert raised["success"] is False and raised["error"].startswith("ParameterError")
    assert raised["mae_x"] is None and raised["wall_time"] is None
    diverged = rows[(0.02, 1.0e3)]                   # the state goes NaN: a stage refuses its non-finite output
    assert diverged["success"] is False and diverged["error"].startswith("MessageRejected")
    assert "is not finite" in diverged["error"] or "overflows" in diverged["error"]
    summary = (tmp_path / "summary.txt").read_text()
    assert "failing runs: 3" in summary and f"run {diverged['run']} fttsmc" in summary
    # each failing run is a scenario file that reproduces it
    plan = {r.index: r for r in plan_runs(spec)}
    path = tmp_path / "failing" / f"run_{diverged['run']:05d}_fttsmc.yaml"
    rerun = dataclasses.replace(plan[diverged["run"]], scenario=str(path), overrides={})
    with pytest.raises(MessageRejected) as info:
        runners.run_one(rerun)
    assert f"{type(info.value).__name__}: {info.value}" == diverged["error"]
    assert not (tmp_path / "failing" / f"run_{good['run']:05d}_fttsmc.yaml").exists()
    # --retry-errors runs the error rows again (and only those); their rows are replaced, not added
    retried = run_campaign(spec, out=tmp_path, scheduler=external_cluster, plots=False, retry_errors=True)
    assert sorted(retried.executed) == sorted(r["run"] for r in outcome.rows if r["error"])
    assert _comparable(retried.rows) == _comparable(outcome.rows)


def test_non_finite_metric_is_an_error(monkeypatch):
    run = plan_runs(_spec())[0]
    real = runners.simulator("xauv")

    def simulate(scenario, window):
        return {**real(scenario, window), "mae_y": float("nan")}

    monkeypatch.setattr(runners, "simulator", lambda vehicle: simulate)
    with pytest.raises(EvaluationError, match="non-finite metrics {'mae_y': nan}"):
        runners.run_one(run)


def test_campaign_vehicles_come_from_the_registry():
    from marine_msgs_py.registry import get_vehicle, known_vehicles
    with_metrics = {v for v in known_vehicles() if get_vehicle(v).campaign_metrics}
    assert set(runners.campaign_vehicles()) == with_metrics >= {"xauv", "rov5", "fossen6", "target5", "arm6"}
    assert runners.campaign_metrics("rov5") == get_vehicle("rov5").campaign_metric_names
    with pytest.raises(ParameterError, match="vehicle 'no_such_vehicle' is not one of \\['arm6', "):
        _spec(vehicle="no_such_vehicle")
    with pytest.raises(ParameterError, match="unknown metrics \\['rmse_x'\\] for vehicle 'xauv'"):
        _spec(metrics=["mae_x", "rmse_x"])


def test_rov5_runs_and_scales_the_model_error():
    spec = load_campaign(SHIPPED / "rov5_model_error.yaml", extra_set={"plant.duration": 0.5})
    run = plan_runs(spec, 1)[0]
    v = run.variables
    assert run.overrides["plant"]["uncertainty.coriolis"] == pytest.approx(-0.2 * v["c_scale"])
    assert run.overrides["plant"]["uncertainty.damping"] == pytest.approx(0.2 * v["d_scale"])
    assert run.overrides["plant"]["disturbance.constant"] == pytest.approx(
        list(np.array([3.0, 2.0, 4.0, 5.0, 2.0]) * v["tau_scale"]))
    metrics = runners.run_one(run)["metrics"]
    assert set(metrics) == set(spec.metrics) and all(math.isfinite(x) for x in metrics.values())
    assert metrics["rmse_position"] > 0


def test_window_option_replaces_the_files_window_and_changes_the_metrics(capsys):
    shipped = load_campaign(SHIPPED / "rov5_model_error.yaml", extra_set={"plant.duration": 1.0})
    windowed = load_campaign(SHIPPED / "rov5_model_error.yaml", extra_set={"plant.duration": 1.0},
                             window=[0.5, None])
    assert shipped.window is None and windowed.window == (0.5, None)
    assert windowed.fingerprint() != shipped.fingerprint()       # a resumed table cannot mix the two
    run_all, run_late = plan_runs(shipped, 1)[0], plan_runs(windowed, 1)[0]
    assert run_late.window == (0.5, None)
    whole, late = runners.run_one(run_all)["metrics"], runners.run_one(run_late)["metrics"]
    assert late["rmse_z"] < whole["rmse_z"]                       # the start-up heave error is left out
    assert marine_main(["campaign", str(SHIPPED / "rov5_model_error.yaml"), "--window", "a", "end"]) == 2
    assert "--window a end must read T0 T1" in capsys.readouterr().err


def _constrained(genes):
    """(violation, cost): feasible where x0 >= 0.6; the cost prefers x0 near 0 (the infeasible side)."""
    return (max(0.0, 0.6 - genes[0]), genes[0] + sum((g - 0.3) ** 2 for g in genes[1:]))


def test_ga_ranks_feasible_first_and_keeps_its_start():
    from marine_tools.campaign.tuning import real_coded_ga, serial_map
    seen = []

    def recording(fn, items):
        seen.extend(items)
        return serial_map(fn, items)

    start = [0.9, 0.5, 0.5]
    out = real_coded_ga(_constrained, n_genes=3, population=12, generations=15, seed=1, objectives=2,
                        evaluate=recording, initial=[start])
    assert seen[0] == start and out.evaluations == len(seen)
    assert out.best_fitness[0] == 0.0 and out.best_genes[0] >= 0.6          # feasible, on the boundary side
    assert out.best_fitness[1] < _constrained(start)[1]                      # better than the start
    assert all(a >= b for a, b in zip(out.history, out.history[1:]))        # elitism, lexicographic
    again = real_coded_ga(_constrained, n_genes=3, population=12, generations=15, seed=1, objectives=2,
                          initial=[start])
    assert again.best_genes == out.best_genes
    with pytest.raises(ValueError, match="has 1 values, not 2"):
        real_coded_ga(lambda g: 1.0, n_genes=2, population=4, generations=0, seed=0, objectives=2)


def test_engine_evaluator_turns_a_raising_call_into_the_failed_fitness():
    from marine_tools.campaign.tuning import engine_evaluator
    lines = []
    with engine_evaluator(None, 1, failed=(math.inf,), log=lines.append) as evaluate:
        assert evaluate(math.sqrt, [4.0, -1.0, 9.0]) == [2.0, (math.inf,), 3.0]
    assert len(lines) == 1 and "-1.0 raised ValueError: math domain error" in lines[0]

