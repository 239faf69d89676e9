"""Registry entry of the seed 002 XAUV: nodes, Case 1/2 evaluation beside Tables 6 and 8, golden bags."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from marine_msgs_py.parameters import ParameterSpec
from marine_tools import evaluation as ev
from marine_tools.paper_tables import SEED002_CASE_WINDOWS, SEED002_CHANNELS, SEED002_TABLE6, SEED002_TABLE8
from marine_tools.registry import NodeEntry, VehicleSpec
from marine_tools.vehicles.common import VehicleEvaluation
from marine_vehicles.xauv.description import XAUVDescription, load_xauv_description

__all__ = ["CAMPAIGN_METRICS", "VEHICLE", "campaign_run", "case_of", "evaluate"]


def _plant(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from marine_vehicles.xauv.plant import PLANT_PARAMETERS
    from plant_sim_node.xauv_node import NODE_PARAMETERS
    return (*PLANT_PARAMETERS, *NODE_PARAMETERS)


def _guidance(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.xauv_guidance import GUIDANCE_PARAMETERS
    from guidance_node.xauv_guidance_node import NODE_PARAMETERS
    from guidance_node.xauv_reference import REFERENCE_PARAMETERS
    return (*REFERENCE_PARAMETERS, *GUIDANCE_PARAMETERS, *NODE_PARAMETERS)


def _observer(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.ftedo import OBSERVER_PARAMETERS
    from controller_nodes.xauv_observer_node import NODE_PARAMETERS
    return (*OBSERVER_PARAMETERS, *NODE_PARAMETERS)


def _controller(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.xauv_controller_node import NODE_PARAMETERS
    from controller_nodes.xauv_laws import law_spec
    return (*NODE_PARAMETERS, *law_spec(str(values.get("method", NODE_PARAMETERS[0].default))).parameters)


def _standin(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.standin_node import STANDIN_PARAMETERS
    from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS
    return (*STANDIN_PARAMETERS, *SYNC_NODE_PARAMETERS)


def _allocator(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from allocator_node.xauv_allocation import ALLOCATION_PARAMETERS
    from allocator_node.xauv_allocator_node import NODE_PARAMETERS
    return (*ALLOCATION_PARAMETERS, *NODE_PARAMETERS)


def case_of(scenario: str) -> str | None:
    """Seed 002 case ("1.1" .. "1.4", "2") of a scenario name (``xauv_case1_2`` -> "1.2"), None otherwise."""
    n = scenario.lower()
    for case in ("1_1", "1_2", "1_3", "1_4"):
        if f"case{case}" in n:
            return case.replace("_", ".")
    return "2" if "case2" in n else None


def evaluate(run: Any, *, window: tuple[float, float] | None, description: XAUVDescription | None = None,
             **_: Any) -> VehicleEvaluation:
    """Serret-Frenet errors x_e, y_e, z_e against the reference; fin and thrust figures with the limit check."""
    desc = description or load_xauv_description()
    win = window if window is not None else SEED002_CASE_WINDOWS.get(run.case or "")
    full = ev.serret_frenet_errors(run.state, run.ref_eta[:, 0:3], run.ref_vel)
    errors = {ch: full[ch] for ch in SEED002_CHANNELS}
    if run.case == "2":
        paper, label = dict(SEED002_TABLE8[run.method]), f"seed 002 Table 8, {run.method}"
    elif run.case in SEED002_TABLE6:
        paper, label = dict(SEED002_TABLE6[run.case]), f"seed 002 Table 6, Case {run.case}"
    else:
        paper, label = {}, "no paper table for this run"
    act: dict[str, float] = {}
    limits = None
    fins, thrust, rates = run.applied.get("fins"), run.applied.get("thrust"), run.applied.get("fin_rates")
    if fins is not None:
        act["fin_peak_deg"] = math.degrees(float(np.max(np.abs(fins.values))))
        act["fin_tv_deg_s"] = math.degrees(float(np.max(ev.total_variation_rate(fins.t, fins.values))))
        act["fin_energy_rad2s"] = ev.fin_energy(fins.t, fins.values)
    if thrust is not None:
        x = thrust.values[:, 0]
        act["thrust_peak_N"] = float(np.max(np.abs(x)))
        act["thrust_tv_N_s"] = float(ev.total_variation_rate(thrust.t, x))
        u = np.interp(thrust.t, run.t, run.state[:, 5])
        act["propulsion_energy_J"] = ev.propulsion_energy(thrust.t, x, u)
    if fins is not None and thrust is not None and len(fins.t) == len(thrust.t):
        limits = ev.actuator_limits_check(
            fins.t, fins.values, thrust.values[:, 0], fin_angle_limit=desc.fins.max_angle,
            fin_rate_limit=desc.fins.max_rate, thrust_limit=desc.max_thrust,
            fin_rates=None if rates is None else rates.values)
    return VehicleEvaluation(window=win, errors=errors, paper=paper, paper_label=label, actuators=act, limits=limits)


#: Metrics of one campaign run: tracking errors x_e y_e z_e over the window (m; ``mae_sum`` their sum,
#: ``max_position_error`` max |p - p_d|), the last |p - p_d|, and over the whole run fin energy
#: int delta^T delta dt (rad^2 s), peak |X_T| (N) and peak |delta| (deg).
CAMPAIGN_METRICS = ("mae_x", "mae_y", "mae_z", "mae_sum", "max_position_error", "final_position_error",
                    "fin_energy", "peak_thrust", "max_fin")


def campaign_run(scenario: Any, window: tuple[float, float] | None) -> dict[str, float]:
    """One campaign run of ``scenario`` in process (``xauv_loop.XAUVLoop``) -> :data:`CAMPAIGN_METRICS`."""
    from marine_tools.xauv_loop import XAUVLoop
    sections = {section: scenario.parameters(section) for section in scenario.sections if section != "/**"}
    a = XAUVLoop(sections).run().arrays()
    t, e = a["t"], a["errors"][:, :3]
    mask = ev.window_mask(t, window)
    mae = ev.mae(t[mask], e[mask])
    distance = np.linalg.norm(e, axis=1)
    return {
        "mae_x": float(mae[0]), "mae_y": float(mae[1]), "mae_z": float(mae[2]), "mae_sum": float(mae.sum()),
        "max_position_error": float(distance[mask].max()), "final_position_error": float(distance[-1]),
        "fin_energy": ev.fin_energy(t, a["fins"]), "peak_thrust": float(np.abs(a["thrust"]).max()),
        "max_fin": math.degrees(float(np.abs(a["fins"]).max())),
    }


VEHICLE = VehicleSpec(
    name="xauv",
    title="seed 002 X-rudder AUV (REMUS 100 of Prestero, four X fins and a propeller)",
    home="marine_vehicles.xauv",
    description_file="xauv.yaml",
    nodes={
        "plant_sim_node/xauv_plant": NodeEntry("plant", "plant_sim_node.xauv_node:XAUVPlantNode", _plant),
        "guidance_node/xauv_guidance": NodeEntry(
            "guidance", "guidance_node.xauv_guidance_node:XAUVGuidanceNode", _guidance),
        "controller_nodes/xauv_observer": NodeEntry(
            "observer", "controller_nodes.xauv_observer_node:XAUVObserverNode", _observer),
        "controller_nodes/xauv_controller": NodeEntry(
            "controller", "controller_nodes.xauv_controller_node:XAUVControllerNode", _controller),
        "controller_nodes/standin_controller": NodeEntry(
            "controller", "controller_nodes.standin_node:StandinControllerNode", _standin),
        "allocator_node/xauv_allocator": NodeEntry(
            "allocator", "allocator_node.xauv_allocator_node:XAUVAllocatorNode", _allocator),
    },
    golden_duration=6.0,       # 301 steps: past the start-up transient, replayed in seconds
    method_labels={"fttsmc": "proposed", "ismc": "LOS+ISMC", "fuzzy_pid": "LOS+FPID",
                   "backstepping": "LOS+backstepping"},
    default_method="fttsmc",
    evaluate=evaluate,
    in_process="marine_tools.xauv_loop:XAUVLoop",
    actuator_names=("fin1", "fin2", "fin3", "fin4", "propeller"),
    report="marine-compare",
    cases=case_of,
    campaign_run="marine_tools.vehicles.xauv:campaign_run",
    campaign_metrics=CAMPAIGN_METRICS,
)
