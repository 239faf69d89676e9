"""Registry entry of the seed 000 6-DOF underwater arm (README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["VEHICLE", "case_of"]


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
    cases=case_of,
)
