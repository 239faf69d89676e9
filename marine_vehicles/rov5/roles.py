"""The nodes of the seed 004 vehicle: which core each role runs, on which topics (README.md, "Nodes").

* plant (node ``plant``): :class:`~marine_vehicles.rov5.plant.ROV5Plant` on ``wrench/command``; publishes
  ``odom``, ``disturbance/truth`` (tau_ex of eq. (45)) and, per integrated step, ``wrench/applied`` (the
  wrench after the plant's limits, stamped t_k); fail-safe: zero wrench.  The roll moment K of a
  command is ignored (counted: ``ignored_roll_moment``), clipped steps are counted (``saturated_steps``).
* reference (node ``guidance``): eq. (46) at the odometry stamp -> ``reference``, ``reference/acceleration``.
* observer (node ``observer``): the NDO of eq. (12)-(17) on ``odom`` and the lag-one ``wrench/applied``
  -> ``disturbance/estimate``;
* controller (node ``controller``): the tracking law of ``method`` (:mod:`controller_nodes.tracking_laws`)
  on ``odom``, the reference and, for ``ndob_bftsmc``, the estimate -> ``wrench/command``; real-time
  safe output: zero wrench: both the components of :mod:`controller_nodes.tracking_components` on the
  shared 5-DOF channels.

The controller and the observer get the same nominal model (:class:`~marine_vehicles.rov5.model.ROV5Model`
of their ``vehicle_file``).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from controller_nodes.ndo import NDO_PARAMETERS
from controller_nodes.tracking_components import ControllerComponent, ObserverComponent, TrackingTopics
from controller_nodes.tracking_laws import CONTROLLER_PARAMETERS
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Port, check_finite
from marine_msgs_py.channels import (
    reference5_acceleration_channel,
    reference5_channel,
    state5_channel,
    wrench5_channel,
    wrench5_from_message,
)
from marine_msgs_py.component import Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.mathutils import all_finite
from marine_msgs_py.parameters import ParameterSpec, vehicle_file_parameter
from marine_msgs_py.registry import Role
from marine_msgs_py.state5 import Vector5
from marine_msgs_py.topics import FrameIds, odometry_topic
from marine_vehicles.rov5.model import ROV5Model, load_rov5_description
from marine_vehicles.rov5.plant import PLANT_PARAMETERS, ROV5Plant, ROV5PlantConfig
from marine_vehicles.rov5.reference import REFERENCE_PARAMETERS, ROV5Reference, ROV5ReferenceConfig

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["CONTROLLER", "OBSERVER", "PLANT", "REFERENCE"]

ZERO5: Vector5 = (0.0, 0.0, 0.0, 0.0, 0.0)
_VEHICLE_FILE = vehicle_file_parameter("rov5.yaml")


def _model(p: Mapping[str, Any]) -> ROV5Model:
    return ROV5Model(load_rov5_description(p["vehicle_file"] or None))


class ROV5PlantComponent(PlantComponent):
    """The plant (module docstring)."""

    fail_safe_text = "zero wrench"
    command_label = "wrench command"

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.plant = ROV5Plant(ROV5PlantConfig.from_parameters(p))
        self.command = Port(wrench5_channel(T.WRENCH_COMMAND, frames))
        self.outputs = {"odom": state5_channel(T.ODOM, frames), "truth": wrench5_channel(T.DISTURBANCE_TRUTH, frames)}
        self.applied = {"applied": wrench5_channel(T.WRENCH_APPLIED, frames)}
        self._body = frames.body
        self.held: Vector5 = ZERO5
        self.ignored_roll_moments = 0
        self.saturated_steps = 0

    @property
    def clock(self) -> ROV5Plant:
        return self.plant

    @property
    def current(self) -> Any:
        return self.plant.current

    def read_command(self, msg: Any) -> Vector5:
        """(X, Y, Z, M, N) FRD of a ``wrench/command``; a non-zero roll moment K is counted and ignored."""
        tau = wrench5_from_message(msg, frame_id=self._body)
        if msg.wrench.torque.x != 0.0:
            self.ignored_roll_moments += 1
        return tau

    def publish(self) -> Outputs:
        state = self.plant.state
        if not all_finite(state):
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        out: dict[str, Any] = {"odom": state}
        if "truth" not in self.unread_outputs:   # computed only when some component reads it or the run records
            out["truth"] = self.plant.external_disturbance()
        return out

    def hold(self, command: Vector5) -> None:
        self.held = command

    def hold_fail_safe(self) -> None:
        self.held = ZERO5

    def step(self) -> Outputs:
        self.plant.step(self.held)
        applied = self.plant.applied_wrench
        if applied != tuple(self.held):
            self.saturated_steps += 1
        return {"applied": applied}

    def flags(self) -> Mapping[str, str]:
        out = {"saturated_steps": str(self.saturated_steps)}
        if self.ignored_roll_moments:
            out["ignored_roll_moment"] = str(self.ignored_roll_moments)
        return out


class ReferenceComponent(Component):
    """eq. (46) at each odometry stamp (the odometry is only validated)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.reference = ROV5Reference(ROV5ReferenceConfig.from_parameters(p))
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames))}
        self.outputs = {"reference": reference5_channel(T.REFERENCE, frames),
                        "acceleration": reference5_acceleration_channel(T.REFERENCE_ACCELERATION, frames)}

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        sample = self.reference.step(stamp_ns)
        check_finite((*sample.eta, *sample.eta_dot, *sample.eta_ddot), "reference")
        return {"reference": (sample.eta, sample.eta_dot), "acceleration": sample.eta_ddot}


def _split(state: Any) -> tuple[Any, Any]:
    return state[0:5], state[5:10]


#: The tracking topics of the 5-DOF vehicle (the shared 5-DOF channels).
TOPICS = TrackingTopics(state5_channel, wrench5_channel, reference5_channel, reference5_acceleration_channel,
                        _split, ZERO5)


def _observer(p: Mapping[str, Any]) -> ObserverComponent:
    return ObserverComponent(p, _model(p), TOPICS)


def _controller(p: Mapping[str, Any]) -> ControllerComponent:
    return ControllerComponent(p, _model(p), TOPICS)


def _fixed(*specs: ParameterSpec) -> Any:
    return lambda values: specs


PLANT = Role("plant", "plant", _fixed(*PLANT_PARAMETERS), ROV5PlantComponent)
REFERENCE = Role("reference", "guidance", _fixed(*REFERENCE_PARAMETERS), ReferenceComponent)
OBSERVER = Role("observer", "observer", _fixed(_VEHICLE_FILE, *NDO_PARAMETERS), _observer)
CONTROLLER = Role("controller", "controller", _fixed(_VEHICLE_FILE, *CONTROLLER_PARAMETERS), _controller)
