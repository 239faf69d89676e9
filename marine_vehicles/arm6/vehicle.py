"""Registry entry of the seed 000 6-DOF underwater arm (README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["CAMPAIGN_METRICS", "VEHICLE", "case_of"]

#: The campaign metrics of evaluation.campaign_metrics (README.md, "Off the paper's script").
CAMPAIGN_METRICS = ("max_torque_tv", "funnel_violations", "final_error", "peak_torque_ratio", "saturated_share",
                    "ee_error_rms", "demand_ratio", "ik_residual", "reference_jump", "feasible", "passed")


def case_of(scenario: str) -> str | None:
    """The seed 000 case a scenario runs: the joint step or the end-effector tracking (section 4)."""
    if scenario.startswith("arm6_step"):
        return "joint step"
    if scenario.startswith("arm6_ee_track"):
        return "end-effector tracking"
    return None


VEHICLE = VehicleSpec(
    name="arm6",
    title="seed 000 6-DOF underwater manipulator (Pinocchio, Morison hydrodynamics)",
    roles={role: f"marine_vehicles.arm6.roles:{role.upper()}" for role in ("plant", "reference", "controller")},
    methods={"ftppsmc_is": "FT-PP-SMC-IS", "nftsmc": "NFTSMC", "aftsmc": "AFTSMC"},
    default_method="ftppsmc_is",
    golden_duration=0.3,      # 300 steps at 1 kHz: the saturated start of the step and the funnel's first 15 %
    evaluate="marine_vehicles.arm6.evaluation:evaluate",
    default_scenario="arm6_step",
    aliases={"plant_sim_node/arm6_plant": Alias("plant"), "guidance_node/arm6_reference": Alias("reference"),
             "controller_nodes/arm6_controller": Alias("controller")},
    paper_runs={"FT-PP-SMC-IS": "arm6_step", "NFTSMC": "arm6_step_nftsmc", "AFTSMC": "arm6_step_aftsmc",
                "FT-PP-SMC-IS tracking": "arm6_ee_track", "NFTSMC tracking": "arm6_ee_track_nftsmc",
                "AFTSMC tracking": "arm6_ee_track_aftsmc"},
    report="marine_vehicles.arm6.report:report",
    campaign_metrics="marine_vehicles.arm6.evaluation:campaign_metrics",
    campaign_metric_names=CAMPAIGN_METRICS,
    cases=case_of,
)
