"""The nodes of the seed 000 arm: which core each role runs, on which topics (README.md, "Nodes and topics").

* plant (node ``plant``): :class:`~marine_vehicles.arm6.plant.Arm6Plant` on ``joint_commands``; publishes
  ``joint_states`` (q, qdot and the torque applied over the last step), ``disturbance/truth`` (d(t_k)) and
  ``ee_pose`` (the tool pose in ``base_frame``).  Torques beyond the limits are clipped (flag
  ``saturated_steps``, the last applied torque in ``applied_torque``).  Real-time fail-safe: zero torque
  would drop the arm, so the plant holds the position it had when the commands stopped
  (:class:`~marine_vehicles.arm6.plant.HoldPositionPD`; flag ``fail_safe_hold_position``).
* reference (node ``guidance``): :class:`~marine_vehicles.arm6.reference.Arm6Reference` at each
  ``joint_states`` stamp -> ``joint_reference`` and ``ee_pose/desired``; an end-effector target the IK does
  not reach is counted (flag ``unreachable_targets``, a WARN line) and the last reached reference held.
* controller (node ``controller``): the joint-space law of ``method`` (:data:`LAWS`: ``ftppsmc_is``,
  ``nftsmc``, ``aftsmc``) on ``joint_states`` and ``joint_reference`` -> ``joint_commands`` (already
  clipped to the limits; flags ``torque``, ``clipped_commands``), and for FT-PP-SMC-IS ``controller/funnel``
  and ``controller/auxiliary``.  No real-time safe output: zero torque would drop the arm, so it stays
  silent and the plant's fail-safe holds the position.

The laws get the nominal model (:class:`~marine_vehicles.arm6.nominal.NominalArm6` of their
``vehicle_file``) injected.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from controller_nodes.aftsmc import AFTSMC, AFTSMCConfig
from controller_nodes.ftppsmc_is import FTPPSMCIS, FTPPSMCConfig
from controller_nodes.joint_space_law import JointControlOutput, JointLaw
from controller_nodes.law_table import LawSpec
from controller_nodes.nftsmc import NFTSMC, NFTSMCConfig
from marine_msgs_py.channel import Port, check_finite
from marine_msgs_py.component import Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.parameters import ParameterSpec, choose, vehicle_file_parameter
from marine_msgs_py.registry import Role
from marine_vehicles.arm6 import topics as T
from marine_vehicles.arm6.description import ARM6_JOINTS, load_arm6_description
from marine_vehicles.arm6.nominal import NominalArm6
from marine_vehicles.arm6.plant import (
    ARM6_FAIL_SAFE_PARAMETERS,
    ARM6_PLANT_PARAMETERS,
    Arm6Plant,
    Arm6PlantConfig,
    HoldPositionConfig,
    HoldPositionPD,
)
from marine_vehicles.arm6.reference import (
    ARM6_REFERENCE_PARAMETERS,
    Arm6Reference,
    Arm6ReferenceConfig,
    Arm6ReferenceSample,
)

__all__ = ["CONTROLLER", "CONTROLLER_PARAMETERS", "LAWS", "PLANT", "REFERENCE", "law_spec", "make_law",
           "nominal_model"]

#: method name -> law.
LAWS: dict[str, LawSpec] = {
    "ftppsmc_is": LawSpec(FTPPSMCConfig, FTPPSMCIS, "FT-PP-SMC-IS, the reconstruction of README.md (proposed method)"),
    "nftsmc": LawSpec(NFTSMCConfig, NFTSMC, "non-singular fast terminal SMC, ref. [27] family"),
    "aftsmc": LawSpec(AFTSMCConfig, AFTSMC, "adaptive fast terminal SMC, ref. [28] family"),
}

_VEHICLE_FILE = vehicle_file_parameter("arm6.yaml", "for the nominal model and the torque limits")
_METHOD = ParameterSpec("method", "ftppsmc_is", f"arm law, one of {tuple(LAWS)} (its gains are declared after it)",
                        read_only=True)
#: What the controller declares before its law's gains.
CONTROLLER_PARAMETERS: tuple[ParameterSpec, ...] = (_METHOD, _VEHICLE_FILE)


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, LAWS)


def nominal_model(vehicle_file: str = "") -> NominalArm6:
    """The nominal model the laws know, of ``vehicle_file`` (empty: the shipped arm6.yaml)."""
    return NominalArm6(load_arm6_description(vehicle_file or None))


def make_law(method: str, parameters: Mapping[str, Any], model: NominalArm6 | None = None) -> JointLaw:
    """A fresh law of ``method`` configured from the flat ``parameters``, on ``model`` (default: the nominal
    model of ``parameters``' ``vehicle_file``)."""
    spec = law_spec(method)
    law: JointLaw = spec.core_class(spec.config_class.from_parameters(parameters),
                                    model if model is not None else nominal_model(
                                        str(parameters.get("vehicle_file", ""))))
    return law


class Arm6PlantComponent(PlantComponent):
    """The plant (module docstring)."""

    fail_safe_text = "hold the last position (joint-space PD at limited torque)"
    command_label = "joint command"
    primary_output = T.JOINT_STATES

    def __init__(self, p: Mapping[str, Any]) -> None:
        self.plant = Arm6Plant(Arm6PlantConfig.from_parameters(p))
        self.pd = HoldPositionPD(HoldPositionConfig.from_parameters(p), self.plant.torque_limit)
        self.command = Port(T.joint_commands_channel())
        self.outputs = {"joint_states": T.joint_states_channel(), "truth": T.disturbance_channel(),
                        "ee_pose": T.pose_channel(T.EE_POSE, T.base_frame_of(p))}
        self.applied = {}
        self.held: Any = np.zeros(6)
        self.hold_position: np.ndarray | None = None
        self._flags: dict[str, str] = {}

    @property
    def clock(self) -> Arm6Plant:
        return self.plant

    def publish(self) -> Outputs:
        plant = self.plant
        if not all(math.isfinite(x) for x in plant.state):
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        out: dict[str, Any] = {
            "joint_states": (plant.position.tolist(), plant.velocity.tolist(), plant.applied_torque.tolist())}
        unread = self.unread_outputs   # each computed only when some component reads it or the run records
        if "truth" not in unread:
            out["truth"] = plant.disturbance().tolist()
        if "ee_pose" not in unread:
            out["ee_pose"] = plant.tool_pose()
        return out

    def hold(self, command: Any) -> None:
        self.held = command
        self.hold_position = None

    def hold_fail_safe(self) -> None:
        """Hold the position of the moment the commands stopped (the PD's torque is computed per step)."""
        if self.hold_position is None:
            self.hold_position = self.plant.position.copy()
            self._flags["fail_safe_hold_position"] = " ".join(f"{x:.6g}" for x in self.hold_position)

    def step(self) -> Outputs:
        plant = self.plant
        if self.hold_position is not None:
            self.held = self.pd.torque(self.hold_position, plant.position, plant.velocity)
        plant.step(self.held)
        self._flags["applied_torque"] = " ".join(f"{x:.6g}" for x in plant.applied_torque)
        self._flags["saturated_steps"] = str(plant.saturated_steps)
        return {}

    def flags(self) -> Mapping[str, str]:
        return self._flags


class ReferenceComponent(Component):
    """The reference at each ``joint_states`` stamp (the joint states are only validated)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        self.reference = Arm6Reference(Arm6ReferenceConfig.from_parameters(p))
        self.inputs = {"joint_states": Port(T.joint_states_channel())}
        self.outputs = {"reference": T.joint_reference_channel(),
                        "desired": T.pose_channel(T.EE_POSE_DESIRED, T.base_frame_of(p))}
        self.last: Arm6ReferenceSample | None = None
        self._events: list[tuple[str, str]] = []
        self._warned_ns: int | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        sample = self.reference.step(stamp_ns)
        check_finite((*sample.position, *sample.velocity, *sample.acceleration), "joint reference")
        if not sample.reachable and (self._warned_ns is None or stamp_ns - self._warned_ns >= 1_000_000_000):
            self._warned_ns = stamp_ns
            self._events.append(("warn", f"end-effector target at {stamp_ns} ns not reached by the IK (residual "
                                         f"{sample.ik_residual:.3g}): holding the last joint reference"))
        self.last = sample
        return {"reference": (sample.position, sample.velocity, sample.acceleration),
                "desired": (sample.ee_position, sample.ee_orientation)}

    def flags(self) -> Mapping[str, str]:
        return {"unreachable_targets": str(self.reference.unreachable_count)}

    def events(self) -> list[tuple[str, str]]:
        out, self._events = self._events, []
        return out


def _the_torques(torque: Any) -> Any:
    """The six joint torques of a controller output: the output itself."""
    return torque


class ControllerComponent(Component):
    """The joint-space law of ``method`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        self.method = str(p["method"])
        self.law = make_law(self.method, p, nominal_model(str(p["vehicle_file"])))
        self.inputs = {"joint_states": Port(T.joint_states_channel()), "reference": Port(T.joint_reference_channel())}
        outputs = {"torque": T.joint_commands_channel()}
        if self.law.has_funnel:
            outputs.update(funnel=T.funnel_channel(), auxiliary=T.auxiliary_channel())
        self.outputs = outputs
        limits = load_arm6_description(str(p["vehicle_file"]) or None).torque_limit
        self.actuators = ActuatorLimits.symmetric("torque", ARM6_JOINTS, limits, _the_torques)
        self.last: JointControlOutput | None = None
        self.clipped_commands = 0

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        q, qdot = inputs["joint_states"]
        q_d, qdot_d, qddot_d = inputs["reference"]
        out = self.law.step(stamp_ns, position=q, velocity=qdot, reference_position=q_d, reference_velocity=qdot_d,
                            reference_acceleration=qddot_d)
        check_finite(out.torque, f"joint torque at {stamp_ns} ns")
        values: dict[str, Any] = {"torque": out.torque}
        if out.lower is not None and out.upper is not None:
            values["funnel"] = (out.lower, out.upper)
        if out.auxiliary is not None:
            values["auxiliary"] = (out.surface, out.auxiliary)
        if out.torque != out.demanded:
            self.clipped_commands += 1
        self.last = out
        return values

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.method}
        if self.last is not None:
            out["torque"] = " ".join(f"{x:.6g}" for x in self.last.torque)
            out["clipped_commands"] = str(self.clipped_commands)
        return out


def _fixed(*specs: ParameterSpec) -> Callable[[Mapping[str, Any]], tuple[ParameterSpec, ...]]:
    return lambda values: specs


def _controller_parameters(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    return (*CONTROLLER_PARAMETERS, *law_spec(str(values.get("method", _METHOD.default))).parameters)


PLANT = Role("plant", "plant", _fixed(*ARM6_PLANT_PARAMETERS, *ARM6_FAIL_SAFE_PARAMETERS, T.BASE_FRAME_PARAMETER),
             Arm6PlantComponent)
REFERENCE = Role("reference", "guidance", _fixed(*ARM6_REFERENCE_PARAMETERS, T.BASE_FRAME_PARAMETER),
                 ReferenceComponent)
CONTROLLER = Role("controller", "controller", _controller_parameters, ControllerComponent)
