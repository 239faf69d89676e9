"""Registry entry of the seed 004 fully actuated 5-DOF vehicle (README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["VEHICLE"]

VEHICLE = VehicleSpec(
    name="rov5",
    title="seed 004 fully actuated 5-DOF underwater vehicle (m = 390 kg)",
    roles={**{role: f"marine_vehicles.rov5.roles:{role.upper()}" for role in ("plant", "reference", "observer",
                                                                              "controller")},
           "sensors": "marine_vehicles.navigation:SENSORS_5DOF",
           "estimator": "marine_vehicles.navigation:ESTIMATOR_5DOF"},
    methods={"smc": "SMC", "bftsmc": "BFTSMC", "afsmc": "AFSMC", "ndob_bftsmc": "NDOB-BFTSMC"},
    default_method="ndob_bftsmc",
    golden_duration=2.0,       # 201 steps: the initial error is closed within about a second
    evaluate="marine_vehicles.rov5.evaluation:evaluate",
    default_scenario="rov5_ndob",
    aliases={"plant_sim_node/rov5_plant": Alias("plant"), "guidance_node/rov5_reference": Alias("reference"),
             "controller_nodes/rov5_ndo": Alias("observer"), "controller_nodes/rov5_controller": Alias("controller")},
    paper_runs={"SMC": "rov5_smc", "BFTSMC": "rov5_bftsmc", "AFSMC": "rov5_afsmc", "NDOB-BFTSMC": "rov5_ndob"},
    report="marine_vehicles.rov5.report:report",
    campaign_metrics="marine_vehicles.rov5.evaluation:campaign_metrics",
    campaign_metric_names=("rmse_x", "rmse_y", "rmse_z", "rmse_theta", "rmse_psi", "iae_x", "iae_y", "iae_z",
                           "iae_theta", "iae_psi", "rmse_position", "rmse_attitude", "peak_force", "peak_moment",
                           "late_position_error", "late_attitude_error", "late_force_share", "passed", "feasible"),
)
