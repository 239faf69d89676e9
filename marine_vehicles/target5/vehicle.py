"""Registry entry of the seed 001 underactuated target-tracking vehicle (README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["CAMPAIGN_METRICS", "VEHICLE"]

#: Campaign metrics of one run (README.md, "Pass criteria"); ``late_*`` over the campaign's window (after the
#: transient), the others over the whole run.
CAMPAIGN_METRICS = (
    "late_rmse_delta", "late_rmse_beta_deg", "late_rmse_alpha_deg", "late_rmse_Z_e", "late_funnel_violations",
    "late_widening", "peak_widening", "late_saturated_share", "peak_pitch_deg", "pitch_limit_deg", "final_range",
    "target_speed", "feasible", "passed",
)

VEHICLE = VehicleSpec(
    name="target5",
    title="seed 001 underactuated 5-DOF target-tracking vehicle (seed 004 nominal model, T_v = 0)",
    roles={"plant": "marine_vehicles.target5.roles:PLANT", "reference": "marine_vehicles.target5.roles:TARGET",
           "guidance": "marine_vehicles.target5.roles:GUIDANCE",
           "controller": "marine_vehicles.target5.roles:CONTROLLER",
           "sensors": "marine_vehicles.navigation:SENSORS_5DOF",
           "estimator": "marine_vehicles.navigation:ESTIMATOR_5DOF"},
    methods={"pntsmc": "PNTSMC", "ptsmc": "PTSMC", "tsmc": "TSMC"},
    default_method="pntsmc",
    golden_duration=2.0,       # 201 steps: start-up saturation, funnels shrinking, the pitch rising toward its peak
    evaluate="marine_vehicles.target5.evaluation:evaluate",
    default_scenario="target_tracking",
    aliases={"plant_sim_node/target5_plant": Alias("plant"), "guidance_node/target5_target": Alias("reference"),
             "guidance_node/target5_guidance": Alias("guidance"),
             "controller_nodes/target5_controller": Alias("controller")},
    paper_runs={"PNTSMC": "target_tracking", "PTSMC": "target_tracking_ptsmc", "TSMC": "target_tracking_tsmc"},
    report="marine_vehicles.target5.report:report",
    check_scenario="marine_vehicles.target5.roles:check_scenario",
    campaign_metrics="marine_vehicles.target5.evaluation:campaign_metrics",
    campaign_metric_names=CAMPAIGN_METRICS,
)
