"""Registry entry of the seed 001 underactuated target-tracking vehicle: nodes, LOS errors beside Table 2,
golden bags.  The figures come from :mod:`marine_tools.target5_evaluation` (the one home of the seed 001
metric definitions, SPEC 8.3b), read from the bag's own ``target_tracking/*`` topics."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from marine_msgs_py.parameters import ParameterSpec
from marine_tools.registry import NodeEntry, VehicleSpec
from marine_tools.vehicles.common import VehicleEvaluation

__all__ = ["VEHICLE", "evaluate"]

#: Error channels of the evaluation (delta - delta~ in m, beta and alpha in deg, Z_e in m).
CHANNEL_NAMES = ("delta-delta~", "beta_deg", "alpha_deg", "Z_e")


def _plant(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from marine_msgs_py.parameters import LOCKSTEP_PLANT_PARAMETERS
    from marine_vehicles.target5.plant import PLANT_PARAMETERS
    return (*PLANT_PARAMETERS, *LOCKSTEP_PLANT_PARAMETERS)


def _target(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.target5_target_node import NODE_PARAMETERS
    from marine_vehicles.target5.target import TARGET_PARAMETERS
    return (*TARGET_PARAMETERS, *NODE_PARAMETERS)


def _guidance(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.target5_guidance import GUIDANCE_PARAMETERS
    from guidance_node.target5_guidance_node import NODE_PARAMETERS
    from guidance_node.target5_target_monitor import MONITOR_PARAMETERS
    return (*GUIDANCE_PARAMETERS, *MONITOR_PARAMETERS, *NODE_PARAMETERS)


def _controller(section: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.target5_controller_node import NODE_PARAMETERS
    from controller_nodes.target5_laws import law_spec
    return (*NODE_PARAMETERS, *law_spec(str(section.get("method", "pntsmc"))).parameters)


def evaluate(run: Any, *, window: tuple[float, float] | None, **_: Any) -> VehicleEvaluation:
    """delta - delta~, beta, alpha, Z_e from the bag's ``target_tracking/errors`` beside Table 2's RMSE;
    thrust peaks, total variation, funnel violations and peak pitch as actuator figures."""
    from marine_tools.target5_evaluation import PAPER_TABLE2, record_from_bag
    from marine_tools.target5_evaluation import evaluate as metrics_of

    record = record_from_bag(run.path)
    e = record.channel_errors()
    errors = {name: np.interp(run.t, record.t, e[:, j]) for j, name in enumerate(CHANNEL_NAMES)}
    method = record.method
    paper = {("RMSE", name): PAPER_TABLE2[method]["rmse"][j] for j, name in enumerate(CHANNEL_NAMES)}
    m = metrics_of(record)
    act = {f"thrust_peak_{d}": v for d, v in zip("XZMN", m.peak_thrust)}
    act.update({f"thrust_tv_{d}": v for d, v in zip("XZMN", m.thrust_variation)})
    act.update({"funnel_violation_samples": float(m.violation_steps), "peak_pitch_deg": m.peak_pitch_deg,
                "final_x_e": m.final_x_e})
    return VehicleEvaluation(window=window, errors=errors, paper=paper,
                             paper_label=f"seed 001 Table 2, {method.upper()}", actuators=act)


VEHICLE = VehicleSpec(
    name="target5",
    title="seed 001 underactuated 5-DOF target-tracking vehicle (seed 004 nominal model, T_v = 0)",
    home="marine_vehicles.target5",
    description_file="target5.yaml",
    nodes={
        "plant_sim_node/target5_plant": NodeEntry("plant", "plant_sim_node.target5_node:Target5PlantNode", _plant),
        "guidance_node/target5_target": NodeEntry("target", "guidance_node.target5_target_node:Target5TargetNode",
                                                  _target),
        "guidance_node/target5_guidance": NodeEntry(
            "guidance", "guidance_node.target5_guidance_node:Target5GuidanceNode", _guidance),
        "controller_nodes/target5_controller": NodeEntry(
            "controller", "controller_nodes.target5_controller_node:Target5ControllerNode", _controller),
    },
    golden_duration=2.0,       # 201 steps: start-up saturation, funnels shrinking, the pitch rising toward its peak
    method_labels={"pntsmc": "PNTSMC", "ptsmc": "PTSMC", "tsmc": "TSMC"},
    default_method="pntsmc",
    evaluate=evaluate,
    in_process="marine_tools.target5_loop:run_loop",
    report="marine-target5-report",
)
