"""The nodes of the seed 003 UVMS: which core each role runs, on which topics (README.md, "Nodes and topics").

* plant (node ``plant``): :class:`~marine_vehicles.uvms.plant.UVMSPlant` on ``actuators/command``; publishes
  ``joint_states`` (q, q_dot of the five coordinates), ``odom`` (the base in map's x-z plane),
  ``disturbance/truth`` (d(t_k) on every coordinate) and, per integrated step, ``actuators/applied`` (the
  limited efforts held over [t_k, t_k+1), stamped t_k); fail-safe: zero thrust, zero joint torque.  Flags:
  ``variant`` from the start, ``saturated_steps`` (steps with a clipped command) once a step is integrated.
* reference (node ``guidance``): :class:`~marine_vehicles.uvms.reference.UVMSReference` at the stamp of
  ``joint_states`` (only validated) -> ``joint_reference``.
* controller (node ``controller``): the multibody law of ``method`` (:mod:`controller_nodes.multibody_laws`:
  ``msismc``, ``smc``) on ``joint_states`` and ``joint_reference`` -> ``generalized_force/command`` and
  ``controller/surface``; no safe output of its own (the allocator's and the plant's act).
* allocator (node ``allocator``): :class:`~allocator_node.thrusters_and_joints.ThrusterJointAllocator` on
  ``joint_states`` (theta0) and ``generalized_force/command`` -> ``actuators/command`` (limited) and
  ``allocator/unallocated``; real-time safe output: zero efforts.

The controller's nominal model is the plant's :class:`~marine_vehicles.uvms.model.UVMSModel` of its
``vehicle_file`` and ``variant`` at ``nominal_scale``, and its laws' saturation safeguards know the actuators
through :class:`~marine_vehicles.uvms.actuation.UVMSActuatorAuthority` of its ``max_thrust`` and ``max_joint_torque``
(the allocator's, checked by :func:`check_scenario`); the allocator's layout is the description of its
``vehicle_file``.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from allocator_node.thrusters_and_joints import (
    ALLOCATOR_PARAMETERS,
    AllocationResult,
    ThrusterJointAllocator,
    ThrusterJointAllocatorConfig,
)
from controller_nodes.multibody_law import MultibodyLawOutput
from controller_nodes.multibody_laws import law_parameters, make_law
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Port, check_finite
from marine_msgs_py.component import Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.mathutils import all_finite
from marine_msgs_py.parameters import ParameterSpec, vehicle_file_parameter
from marine_msgs_py.registry import Role
from marine_msgs_py.topics import FrameIds
from marine_vehicles.uvms.actuation import UVMSActuatorAuthority
from marine_vehicles.uvms.description import load_uvms_description
from marine_vehicles.uvms.model import UVMSModel
from marine_vehicles.uvms.plant import PLANT_PARAMETERS, UVMSPlant, UVMSPlantConfig
from marine_vehicles.uvms.reference import REFERENCE_PARAMETERS, UVMSReference, UVMSReferenceConfig
from marine_vehicles.uvms.topics import (
    GENERALIZED_FORCE,
    UNALLOCATED,
    actuator_efforts_channel,
    coordinate_efforts_channel,
    joint_reference_channel,
    joint_states_channel,
    odometry_channel,
    surface_channel,
)

__all__ = ["ALLOCATOR", "CONTROLLER", "NOMINAL_MODEL_PARAMETERS", "PLANT", "REFERENCE", "check_scenario",
           "nominal_model"]

_ZERO5 = (0.0,) * 5
_VEHICLE_FILE = vehicle_file_parameter("uvms.yaml")

#: What the controller's nominal model is built from (besides ``vehicle_file``).
NOMINAL_MODEL_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("variant", "physical", "plant variant the nominal model mirrors ('physical' or 'replica')"),
    ParameterSpec("nominal_scale", 0.85, "nominal masses, inertias, volumes, Cd / true ones (seed 003: 0.85)",
                  0.01, 10.0),
)


def nominal_model(p: Mapping[str, Any]) -> UVMSModel:
    """The controllers' nominal model from a controller's resolved parameters."""
    return UVMSModel(load_uvms_description(p["vehicle_file"] or None), variant=p["variant"], scale=p["nominal_scale"])


class UVMSPlantComponent(PlantComponent):
    """The plant (module docstring)."""

    fail_safe_text = "zero thrust, zero joint torque"
    command_label = "actuator command"
    primary_output = T.JOINT_STATES

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = UVMSPlantConfig.from_parameters(p)
        self.plant = UVMSPlant(self.config)
        self.command = Port(actuator_efforts_channel(T.ACTUATORS_COMMAND))
        self.outputs = {"joint_states": joint_states_channel(), "odom": odometry_channel(frames),
                        "truth": coordinate_efforts_channel(T.DISTURBANCE_TRUTH)}
        self.applied = {"applied": actuator_efforts_channel(T.ACTUATORS_APPLIED)}
        self.held: Any = _ZERO5
        self._stepped = False

    @property
    def clock(self) -> UVMSPlant:
        return self.plant

    def publish(self) -> Outputs:
        x = self.plant.state
        if not all_finite(x):   # never put NaN on the wire
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        state = (x[0:5], x[5:10])
        out: dict[str, Any] = {"joint_states": state, "odom": state}
        if "truth" not in self.unread_outputs:   # computed only when some component reads it or the run records
            out["truth"] = np.full(5, self.plant.disturbance())
        return out

    def hold(self, command: Any) -> None:
        self.held = command

    def hold_fail_safe(self) -> None:
        self.held = _ZERO5

    def step(self) -> Outputs:
        self.plant.step(self.held)
        self._stepped = True
        return {"applied": self.plant.applied}

    def initial_flags(self) -> Mapping[str, str]:
        return {"variant": self.config.variant}

    def flags(self) -> Mapping[str, str]:
        out = {"variant": self.config.variant}
        if self._stepped:
            out["saturated_steps"] = str(self.plant.saturated_steps)
        return out


class ReferenceComponent(Component):
    """The reference at each ``joint_states`` stamp (the joint states are only validated)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        self.reference = UVMSReference(UVMSReferenceConfig.from_parameters(p))
        self.inputs = {"joint_states": Port(joint_states_channel())}
        self.outputs = {"reference": joint_reference_channel()}

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        sample = self.reference.step(stamp_ns)
        check_finite((*sample.position, *sample.velocity, *sample.acceleration), "joint reference")
        return {"reference": (sample.position, sample.velocity, sample.acceleration)}


class ControllerComponent(Component):
    """The multibody law of ``method`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        self.method: str = p["method"]
        limits = UVMSActuatorAuthority(load_uvms_description(p["vehicle_file"] or None), p["max_thrust"],
                                    p["max_joint_torque"])
        self.law = make_law(self.method, p, nominal_model(p), limits)
        self.inputs = {"joint_states": Port(joint_states_channel()), "reference": Port(joint_reference_channel())}
        self.outputs = {"force": coordinate_efforts_channel(GENERALIZED_FORCE), "surface": surface_channel()}
        self.last: MultibodyLawOutput | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        q, qdot = inputs["joint_states"]
        q_d, qdot_d, qddot_d = inputs["reference"]
        out = self.law.step(stamp_ns, position=q, velocity=qdot, reference_position=q_d, reference_velocity=qdot_d,
                            reference_acceleration=qddot_d)
        check_finite(out.tau, f"generalized force at {stamp_ns} ns")
        self.last = out
        return {"force": out.tau, "surface": out.surface}

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.method}
        if self.last is not None:
            out["generalized_force"] = " ".join(f"{x:.6g}" for x in self.last.tau)
        return out


def _the_efforts(efforts: Any) -> Any:
    """The thrusts and joint torques of an allocator command: the command itself."""
    return efforts


class AllocatorComponent(Component):
    """Thrusters and joints within their limits, the refused force on ``allocator/unallocated``."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        layout = load_uvms_description(p["vehicle_file"] or None)
        self.allocator = ThrusterJointAllocator(ThrusterJointAllocatorConfig.from_parameters(p, layout))
        self.inputs = {"joint_states": Port(joint_states_channel()),
                       "force": Port(coordinate_efforts_channel(GENERALIZED_FORCE))}
        self.outputs = {"command": actuator_efforts_channel(T.ACTUATORS_COMMAND),
                        "unallocated": coordinate_efforts_channel(UNALLOCATED)}
        self.actuators = ActuatorLimits.symmetric("command", layout.actuator_names,
                                                  tuple(float(u) for u in self.allocator.config.limits), _the_efforts)
        self.saturated_commands = 0
        self.last: AllocationResult | None = None

    @property
    def core_source(self) -> str:
        """A refused allocation is counted on the generalized force it could not allocate."""
        return GENERALIZED_FORCE

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        q, _ = inputs["joint_states"]
        result = self.allocator.allocate(theta0=q[2], tau=inputs["force"])
        if any(result.saturated):
            self.saturated_commands += 1
        self.last = result
        return {"command": result.efforts, "unallocated": result.unallocated}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        return {"command": _ZERO5}

    def flags(self) -> Mapping[str, str]:
        if self.last is None:
            return {}
        return {"saturated_commands": str(self.saturated_commands),
                "unallocated": " ".join(f"{x:.6g}" for x in self.last.unallocated)}


def _fixed(*specs: ParameterSpec) -> Any:
    return lambda values: specs


def _controller_parameters(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    method, *law = law_parameters(str(values.get("method", "msismc")))
    return (method, _VEHICLE_FILE, *NOMINAL_MODEL_PARAMETERS, *ALLOCATOR_PARAMETERS, *law)


def check_scenario(scenario: Any) -> None:
    """The controller mirrors the plant: the same ``variant``, the plant's control period where it sets
    one (its dt rule is checked at that period), and the allocator's limits (its safeguards' actuators);
    ParameterError naming the section otherwise."""
    plant = scenario.parameters("plant")
    controller = scenario.parameters("controller")
    period = float(plant.get("control_period", 0.001))
    if "control_period" in controller and abs(float(controller["control_period"]) - period) > 1e-15:
        msg = f"controller.control_period = {controller['control_period']} differs from the plant's {period}"
        raise ParameterError(msg)
    if controller.get("variant", "physical") != plant.get("variant", "physical"):
        msg = (f"controller.variant = {controller.get('variant', 'physical')!r} differs from "
               f"plant.variant = {plant.get('variant', 'physical')!r}")
        raise ParameterError(msg)
    allocator = scenario.parameters("allocator")
    for spec in ALLOCATOR_PARAMETERS:
        ours, theirs = controller.get(spec.name, spec.default), allocator.get(spec.name, spec.default)
        if float(ours) != float(theirs):
            msg = f"controller.{spec.name} = {ours} differs from the allocator's {theirs}"
            raise ParameterError(msg)


PLANT = Role("plant", "plant", _fixed(*PLANT_PARAMETERS), UVMSPlantComponent)
REFERENCE = Role("reference", "guidance", _fixed(*REFERENCE_PARAMETERS), ReferenceComponent)
CONTROLLER = Role("controller", "controller", _controller_parameters, ControllerComponent)
ALLOCATOR = Role("allocator", "allocator", _fixed(_VEHICLE_FILE, *ALLOCATOR_PARAMETERS), AllocatorComponent)
