"""Registry entry of the seed 002 X-rudder AUV (README.md)."""

from __future__ import annotations

from marine_msgs_py.registry import Alias, VehicleSpec

__all__ = ["CAMPAIGN_METRICS", "VEHICLE", "case_of"]

#: Metrics of one campaign run (:func:`marine_vehicles.xauv.evaluation.campaign_metrics`).
CAMPAIGN_METRICS = ("mae_x", "mae_y", "mae_z", "mae_sum", "max_position_error", "final_position_error",
                    "fin_energy", "peak_thrust", "max_fin", "feasible")


def case_of(scenario: str) -> str | None:
    """Seed 002 case ("1.1" .. "1.4", "2") of a scenario name (``xauv_case1_2`` -> "1.2"), None otherwise."""
    n = scenario.lower()
    for case in ("1_1", "1_2", "1_3", "1_4"):
        if f"case{case}" in n:
            return case.replace("_", ".")
    return "2" if "case2" in n else None


VEHICLE = VehicleSpec(
    name="xauv",
    title="seed 002 X-rudder AUV (REMUS 100 of Prestero, four X fins and a propeller)",
    roles={**{role: f"marine_vehicles.xauv.roles:{role.upper()}"
              for role in ("plant", "guidance", "observer", "controller", "allocator")},
           "sensors": "marine_vehicles.navigation:SENSORS_5DOF",
           "estimator": "marine_vehicles.navigation:ESTIMATOR_5DOF"},
    methods={"fttsmc": "proposed", "ismc": "LOS+ISMC", "fuzzy_pid": "LOS+FPID", "backstepping": "LOS+backstepping",
             "standin": "open loop"},
    default_method="fttsmc",
    golden_duration=6.0,       # 301 steps: past the start-up transient, replayed in seconds
    evaluate="marine_vehicles.xauv.evaluation:evaluate",
    default_scenario="xauv_case2",
    aliases={
        "plant_sim_node/xauv_plant": Alias("plant"),
        "guidance_node/xauv_guidance": Alias("guidance"),
        "controller_nodes/xauv_observer": Alias("observer"),
        "controller_nodes/xauv_controller": Alias("controller"),
        "controller_nodes/standin_controller": Alias("controller", {"method": "standin"}),
        "allocator_node/xauv_allocator": Alias("allocator"),
    },
    paper_runs={"proposed": "xauv_case2", "LOS+ISMC": "xauv_case2_ismc", "LOS+FPID": "xauv_case2_fpid",
                "LOS+backstepping": "xauv_case2_backstepping", "Case 1.1": "xauv_case1_1",
                "Case 1.2": "xauv_case1_2", "Case 1.3": "xauv_case1_3", "Case 1.4": "xauv_case1_4"},
    report="marine_vehicles.xauv.report:report",
    campaign_metrics="marine_vehicles.xauv.evaluation:campaign_metrics",
    campaign_metric_names=CAMPAIGN_METRICS,
    tuning="marine_vehicles.xauv.tuning:TUNING",
    cases=case_of,
    check_scenario="marine_vehicles.xauv.roles:check_scenario",
)
