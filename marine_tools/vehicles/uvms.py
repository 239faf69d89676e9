"""Registry entry of the seed 003 planar floating-base vehicle-manipulator (UVMS).

Its scenarios start four nodes (``uvms_plant``, ``uvms_reference``, ``uvms_controller``,
``uvms_allocator``) and run lock-step with the launcher; the same cores run in process on the one
chain (:mod:`marine_tools.uvms_loop`, ``marine-uvms-run``), bit for bit the same.  The UVMS bags hold
``joint_states`` of the five generalized coordinates, not a 5-DOF ``odom``: ``marine-eval``'s
odometry reader does not apply, so :func:`evaluate` says where to go
(``python -m marine_tools.uvms_evaluation BAG``: :func:`marine_tools.uvms_evaluation.result_from_bag`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.uvms_topics import UVMS_ACTUATORS
from marine_tools.registry import NodeEntry, VehicleSpec

__all__ = ["VEHICLE", "evaluate"]


def _plant(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from marine_msgs_py.parameters import LOCKSTEP_PLANT_PARAMETERS
    from plant_sim_node.uvms_node import NODE_PARAMETERS
    return (*NODE_PARAMETERS, *LOCKSTEP_PLANT_PARAMETERS)


def _reference(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.uvms_reference import REFERENCE_PARAMETERS
    from guidance_node.uvms_reference_node import NODE_PARAMETERS
    return (*REFERENCE_PARAMETERS, *NODE_PARAMETERS)


def _controller(section: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.uvms_controller_node import NODE_PARAMETERS
    from controller_nodes.uvms_laws import law_spec
    return (*NODE_PARAMETERS, *law_spec(str(section.get("method", "msismc"))).parameters)


def _allocator(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from allocator_node.uvms_allocation import ALLOCATOR_PARAMETERS
    from allocator_node.uvms_allocator_node import NODE_PARAMETERS
    return (*ALLOCATOR_PARAMETERS, *NODE_PARAMETERS)


def evaluate(run: Any, **_: Any) -> Any:
    """Not reachable through ``marine-eval`` (see the module docstring): ParameterError saying where to go."""
    msg = ("uvms bags hold joint states of the five coordinates, not odom: evaluate UVMS runs with "
           "'python -m marine_tools.uvms_evaluation BAG' (marine_tools.uvms_evaluation.result_from_bag)")
    raise ParameterError(msg)


VEHICLE = VehicleSpec(
    name="uvms",
    title="seed 003 planar floating-base vehicle-manipulator (base x, y, pitch; two links)",
    home="marine_vehicles.uvms",
    description_file="uvms.yaml",
    nodes={
        "plant_sim_node/uvms_plant": NodeEntry("plant", "plant_sim_node.uvms_node:UVMSPlantNode", _plant),
        "guidance_node/uvms_reference": NodeEntry(
            "guidance", "guidance_node.uvms_reference_node:UVMSReferenceNode", _reference),
        "controller_nodes/uvms_controller": NodeEntry(
            "controller", "controller_nodes.uvms_controller_node:UVMSControllerNode", _controller),
        "allocator_node/uvms_allocator": NodeEntry(
            "allocator", "allocator_node.uvms_allocator_node:UVMSAllocatorNode", _allocator),
    },
    golden_duration=0.2,      # 100 steps at 500 Hz: the saturated start of the set point and of the track
    method_labels={"msismc": "MS-ISMC", "smc": "SMC"},
    default_method="msismc",
    evaluate=evaluate,
    in_process="marine_tools.uvms_loop:run_scenario",
    actuator_names=UVMS_ACTUATORS,
    report="python -m marine_tools.uvms_report",
)
