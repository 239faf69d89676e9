"""Registry entry of the seed 004 fully actuated 5-DOF vehicle: nodes, pose errors beside Table 1, golden bags."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from marine_msgs_py.parameters import ParameterSpec
from marine_tools import evaluation as ev
from marine_tools.paper_tables import SEED004_CHANNELS, SEED004_TABLE1
from marine_tools.registry import NodeEntry, VehicleSpec
from marine_tools.vehicles.common import VehicleEvaluation

__all__ = ["CAMPAIGN_METRICS", "VEHICLE", "campaign_run", "evaluate"]


def _plant(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from marine_vehicles.rov5.plant import PLANT_PARAMETERS
    from plant_sim_node.lockstep_plant import LOCKSTEP_PLANT_PARAMETERS
    return (*PLANT_PARAMETERS, *LOCKSTEP_PLANT_PARAMETERS)


def _reference(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.rov5_reference import REFERENCE_PARAMETERS
    from guidance_node.rov5_reference_node import NODE_PARAMETERS
    return (*REFERENCE_PARAMETERS, *NODE_PARAMETERS)


def _observer(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.ndo import NDO_PARAMETERS
    from controller_nodes.rov5_ndo_node import NODE_PARAMETERS
    return (*NDO_PARAMETERS, *NODE_PARAMETERS)


def _controller(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.rov5_controller_node import NODE_PARAMETERS
    from controller_nodes.rov5_laws import CONTROLLER_PARAMETERS
    return (*CONTROLLER_PARAMETERS, *NODE_PARAMETERS)


def evaluate(run: Any, *, window: tuple[float, float] | None, **_: Any) -> VehicleEvaluation:
    """e = eta - eta_r for x, y, z, theta, psi (IAE/ISE/RMSE beside Table 1); wrench peaks, TV and energy."""
    errors = ev.pose_errors(run.state[:, 0:5], run.ref_eta)
    paper = {(metric, ch): SEED004_TABLE1[metric][run.method][i]
             for metric in ("IAE", "ISE", "RMSE") for i, ch in enumerate(SEED004_CHANNELS)}
    act: dict[str, float] = {}
    if run.wrench is not None:
        w = run.wrench
        peaks = np.max(np.abs(w.values), axis=0)
        tv = ev.total_variation_rate(w.t, w.values)
        for i, dof in enumerate(w.names):
            act[f"wrench_peak_{dof}"] = float(peaks[i])
            act[f"wrench_tv_{dof}"] = float(tv[i])
        nu = np.stack([np.interp(w.t, run.t, run.state[:, k]) for k in range(5, 10)], axis=1)
        act["wrench_energy_J"] = ev.wrench_energy(w.t, w.values, nu)
        act["wrench_effort"] = float(np.sum(ev.wrench_effort(w.t, w.values)))
    return VehicleEvaluation(window=window, errors=errors, paper=paper,
                             paper_label=f"seed 004 Table 1, {run.method}", actuators=act)


#: Metrics of one campaign run: RMSE and IAE of e1 = eta - eta_r over the window (m, rad),
#: ``rmse_position`` = |(rmse_x, rmse_y, rmse_z)|, ``rmse_attitude`` = |(rmse_theta, rmse_psi)|, and over
#: the whole run the peaks of the demanded wrench: ``peak_force`` max |X|, |Y|, |Z| (N), ``peak_moment``
#: max |M|, |N| (N m).
CAMPAIGN_METRICS = (*(f"rmse_{c}" for c in SEED004_CHANNELS), *(f"iae_{c}" for c in SEED004_CHANNELS),
                    "rmse_position", "rmse_attitude", "peak_force", "peak_moment")


def campaign_run(scenario: Any, window: tuple[float, float] | None) -> dict[str, float]:
    """One campaign run of ``scenario`` in process (``rov5_loop.run_loop``) -> :data:`CAMPAIGN_METRICS`."""
    from marine_tools.rov5_loop import run_loop
    result = run_loop(scenario)
    t, e = result.t, result.error
    mask = ev.window_mask(t, window)
    rmse = ev.rmse(t[mask], e[mask])
    iae = ev.iae(t[mask], e[mask])
    out = {f"rmse_{c}": float(v) for c, v in zip(SEED004_CHANNELS, rmse)}
    out.update({f"iae_{c}": float(v) for c, v in zip(SEED004_CHANNELS, iae)})
    out["rmse_position"] = float(np.linalg.norm(rmse[:3]))
    out["rmse_attitude"] = float(np.linalg.norm(rmse[3:]))
    out["peak_force"] = float(np.abs(result.wrench[:, :3]).max())
    out["peak_moment"] = float(np.abs(result.wrench[:, 3:]).max())
    return out


VEHICLE = VehicleSpec(
    name="rov5",
    title="seed 004 fully actuated 5-DOF underwater vehicle (m = 390 kg)",
    home="marine_vehicles.rov5",
    description_file="rov5.yaml",
    nodes={
        "plant_sim_node/rov5_plant": NodeEntry("plant", "plant_sim_node.rov5_node:ROV5PlantNode", _plant),
        "guidance_node/rov5_reference": NodeEntry(
            "guidance", "guidance_node.rov5_reference_node:ROV5ReferenceNode", _reference),
        "controller_nodes/rov5_ndo": NodeEntry("observer", "controller_nodes.rov5_ndo_node:ROV5NDONode", _observer),
        "controller_nodes/rov5_controller": NodeEntry(
            "controller", "controller_nodes.rov5_controller_node:ROV5ControllerNode", _controller),
    },
    golden_duration=2.0,       # 201 steps: the initial error is closed within about a second
    method_labels={"smc": "SMC", "bftsmc": "BFTSMC", "afsmc": "AFSMC", "ndob_bftsmc": "NDOB-BFTSMC"},
    default_method="ndob_bftsmc",
    evaluate=evaluate,
    in_process="marine_tools.rov5_loop:run_loop",
    report="marine-rov5-report",
    campaign_run="marine_tools.vehicles.rov5:campaign_run",
    campaign_metrics=CAMPAIGN_METRICS,
)
