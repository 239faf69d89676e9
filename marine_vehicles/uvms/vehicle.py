"""Registry entry of the seed 003 planar floating-base vehicle-manipulator (UVMS; README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["CAMPAIGN_METRICS", "VEHICLE"]

#: Metrics of one campaign run (:func:`marine_vehicles.uvms.evaluation.campaign_metrics`; README.md, "Pass
#: criteria").
CAMPAIGN_METRICS = ("passed", "feasible", "settled", "within_limits", "diverged", "worst_settling", "worst_final_error",
                    "peak_joint_excursion", "saturated_share", "reference_excursion")

VEHICLE = VehicleSpec(
    name="uvms",
    title="seed 003 planar floating-base vehicle-manipulator (base x, y, pitch; two links)",
    roles={role: f"marine_vehicles.uvms.roles:{role.upper()}" for role in ("plant", "reference", "controller",
                                                                           "allocator")},
    methods={"msismc": "MS-ISMC", "smc": "SMC"},
    default_method="msismc",
    golden_duration=0.2,       # 100 steps at 500 Hz: the saturated start of the set point and of the track
    evaluate="marine_vehicles.uvms.evaluation:evaluate",
    default_scenario="uvms_setpoint",
    aliases={"plant_sim_node/uvms_plant": Alias("plant"), "guidance_node/uvms_reference": Alias("reference"),
             "controller_nodes/uvms_controller": Alias("controller"),
             "allocator_node/uvms_allocator": Alias("allocator")},
    paper_runs={"MS-ISMC, set point": "uvms_setpoint", "SMC, set point": "uvms_setpoint_smc",
                "MS-ISMC, track (1/4 speed)": "uvms_track", "SMC, track (1/4 speed)": "uvms_track_smc",
                "MS-ISMC, Table 2 gains": "uvms_setpoint_paper_gains",
                "MS-ISMC, paper speed (replica)": "uvms_track_paper_speed"},
    report="marine_vehicles.uvms.report:report",
    tuning="marine_vehicles.uvms.tuning:TUNING",
    check_scenario="marine_vehicles.uvms.roles:check_scenario",
    campaign_metrics="marine_vehicles.uvms.evaluation:campaign_metrics",
    campaign_metric_names=CAMPAIGN_METRICS,
)
