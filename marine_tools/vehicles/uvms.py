"""Registry entry of the seed 003 planar floating-base vehicle-manipulator (UVMS).

Its ROS nodes are not written yet (issue 17 stays open), so its scenarios start no executables
(``executables: []``) and run in process only (``marine-uvms-run``, ``marine_tools.uvms_loop``); the
loader checks their sections against what that run reads.  Runs are evaluated from the in-process
result (:mod:`marine_tools.uvms_evaluation`), not from a bag: :func:`evaluate` says so.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_tools.registry import VehicleSpec

__all__ = ["VEHICLE", "evaluate"]


def _section(name: str) -> Any:
    def parameters(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
        from marine_tools.uvms_loop import section_parameters
        return section_parameters(name, values)
    return parameters


def evaluate(run: Any, **_: Any) -> Any:
    """No bag evaluation yet: the UVMS has no ROS nodes to record (use ``marine_tools.uvms_evaluation``)."""
    msg = "vehicle 'uvms' has no ROS nodes yet: evaluate its in-process runs with marine_tools.uvms_evaluation"
    raise ParameterError(msg)


VEHICLE = VehicleSpec(
    name="uvms",
    title="seed 003 planar floating-base vehicle-manipulator (base x, y, pitch; two links)",
    home="marine_vehicles.uvms",
    description_file="uvms.yaml",
    nodes={},
    golden_duration=0.0,
    method_labels={"msismc": "MS-ISMC", "smc": "SMC"},
    default_method="msismc",
    evaluate=evaluate,
    in_process="marine_tools.uvms_loop:run_loop",
    report="python -m marine_tools.uvms_report",
    in_process_sections={name: _section(name) for name in ("plant", "guidance", "controller", "allocator")},
)
