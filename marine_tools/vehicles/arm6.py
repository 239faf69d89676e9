"""Registry entry of the seed 000 6-DOF underwater arm: nodes, methods, golden bags, in-process runner.

The arm's bags hold ``joint_states`` / ``joint_reference`` / ``joint_commands`` (and the funnel and
auxiliary state), not ``odom``: ``marine-eval``'s reader (:func:`marine_tools.run_data.load_run`) is
odometry-based, so the entry names its ``bag_report``
(:func:`marine_tools.arm6_evaluation.bag_report`: :func:`~marine_tools.arm6_evaluation.run_from_bag`
and :func:`~marine_tools.arm6_evaluation.evaluate_run`), which ``marine-eval BAG`` prints, as does
``python -m marine_tools.arm6_evaluation BAG``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_tools.registry import NodeEntry, VehicleSpec

__all__ = ["VEHICLE", "evaluate"]


def _plant(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from marine_msgs_py.parameters import LOCKSTEP_PLANT_PARAMETERS
    from plant_sim_node.arm6_node import NODE_PARAMETERS
    return (*NODE_PARAMETERS, *LOCKSTEP_PLANT_PARAMETERS)


def _reference(_: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from guidance_node.arm6_reference import ARM6_REFERENCE_PARAMETERS
    from guidance_node.arm6_reference_node import NODE_PARAMETERS
    return (*ARM6_REFERENCE_PARAMETERS, *NODE_PARAMETERS)


def _controller(section: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    from controller_nodes.arm6_controller_node import NODE_PARAMETERS
    from controller_nodes.arm6_laws import law_spec
    return (*NODE_PARAMETERS, *law_spec(str(section.get("method", "ftppsmc_is"))).parameters)


def evaluate(run: Any, **_: Any) -> Any:
    """No odometry-based evaluation (see the module docstring): ParameterError saying where to go."""
    msg = ("arm6 bags hold joint states, not odom: marine-eval evaluates them with the entry's bag_report "
           "(marine_tools.arm6_evaluation.bag_report)")
    raise ParameterError(msg)


VEHICLE = VehicleSpec(
    name="arm6",
    title="seed 000 6-DOF underwater manipulator (SPEC 8.4 arm, Pinocchio, Morison hydrodynamics)",
    home="marine_vehicles.arm6",
    description_file="arm6.yaml",
    nodes={
        "plant_sim_node/arm6_plant": NodeEntry("plant", "plant_sim_node.arm6_node:Arm6PlantNode", _plant),
        "guidance_node/arm6_reference": NodeEntry(
            "guidance", "guidance_node.arm6_reference_node:Arm6ReferenceNode", _reference),
        "controller_nodes/arm6_controller": NodeEntry(
            "controller", "controller_nodes.arm6_controller_node:Arm6ControllerNode", _controller),
    },
    golden_duration=0.3,      # 300 steps at 1 kHz: the saturated start of the step and the funnel's first 15 %
    method_labels={"ftppsmc_is": "FT-PP-SMC-IS", "nftsmc": "NFTSMC", "aftsmc": "AFTSMC"},
    default_method="ftppsmc_is",
    evaluate=evaluate,
    in_process="marine_tools.arm6_loop:run_scenario",
    bag_report="marine_tools.arm6_evaluation:bag_report",
)
