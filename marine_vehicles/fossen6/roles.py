"""The nodes of a vehicle from a description file: which core each role runs, on which topics (README.md,
"Nodes and topics").

* plant (node ``plant``): :class:`~marine_vehicles.fossen6.plant.Fossen6Plant` on ``actuators/command`` (one
  effort per thruster, partial commands allowed: a thruster left out keeps its command); publishes ``odom``
  (6-DOF, the attitude as a quaternion), ``disturbance/truth`` (tau_d, README.md "Disturbance truth") and, per
  integrated step, ``wrench/applied`` (T f, the mean over the period) and ``actuators/applied`` (the mean
  thrusts), stamped t_k; with ``water_track``, also ``dvl/water_track`` (the body velocity through the water,
  README.md "Currents"); fail-safe: zero thrust.  Steps whose command the thrust limits clipped are counted
  (``saturated_steps``).
* reference (node ``reference``): :class:`~guidance_node.trajectory6.Trajectory6` at the odometry stamp (the
  odometry's pose anchors ``start_from_vehicle``) -> ``reference``, ``reference/acceleration``.
* guidance (node ``guidance``), for a vehicle that follows a path on some velocities only: the path of
  :mod:`guidance_node.path_reference` and the LOS / FTLOS guidance of :mod:`guidance_node.ftlos` on ``odom``
  (roll left out: the guidance's 5-DOF view) -> ``guidance/command``, ``guidance/command_rate`` (u_d, q_d, r_d)
  and ``reference`` (the path point with the LOS pitch and heading).
* observer (node ``observer``): the NDO of :mod:`controller_nodes.ndo` on ``odom`` and the lag-one
  ``wrench/applied`` -> ``disturbance/estimate`` (:mod:`controller_nodes.tracking_components`, as seed 004's
  vehicle).
* controller (node ``controller``): the tracking law of ``method`` (:mod:`controller_nodes.tracking_laws`) on
  ``odom``, the reference and, for ``ndob_bftsmc``, the estimate -> ``wrench/command`` (6-DOF); ``method``
  ``los_velocity`` instead tracks the guidance's commands (:mod:`controller_nodes.velocity_tracking`) on
  ``odom``, ``guidance/command``, ``guidance/command_rate`` and, with ``water_velocity_input``,
  ``dvl/water_track`` (its model on the velocity through the water); real-time safe output: zero wrench.  A stack
  with its own thrust allocation reads this topic and runs no allocator.
* allocator (node ``allocator``): :class:`~allocator_node.thruster_allocation.ThrusterAllocator` with the
  description's thrust configuration matrix and limits on ``wrench/command`` -> ``actuators/command`` (one
  effort per thruster, ``thruster_output``: N or the normalised command through each thrust curve) and,
  unstamped beside it, ``thrusters/id_<i>/input`` (std_msgs/Float64 each); real-time safe output: zero thrust.
  An infeasible demand is reported (WARN, ``unallocated_norm``).

The controller, the observer and the allocator read the same description as the plant (``vehicle_file``;
:func:`check_scenario` holds them equal) and the laws get its nominal model
(:class:`~marine_vehicles.fossen6.model.Fossen6Model`: no payload, no current).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from allocator_node.thruster_allocation import (
    THRUSTER_ALLOCATION_PARAMETERS,
    ThrustAllocation,
    ThrusterAllocationConfig,
    ThrusterAllocator,
)
from controller_nodes.ndo import ndo_parameters
from controller_nodes.tracking_components import ControllerComponent, ObserverComponent, TrackingTopics
from controller_nodes.tracking_laws import controller_parameters
from controller_nodes.velocity_tracking import VELOCITY_TRACKING_PARAMETERS, VelocityTracking, VelocityTrackingConfig
from guidance_node.ftlos import GUIDANCE_PARAMETERS, FTLOSGuidance, FTLOSGuidanceConfig, GuidanceOutput
from guidance_node.path_reference import REFERENCE_PARAMETERS, PathReference, PathReferenceConfig
from guidance_node.trajectory6 import TRAJECTORY6_PARAMETERS, Trajectory6, Trajectory6Config
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Port, check_finite
from marine_msgs_py.channels import (
    command_channel,
    reference6_acceleration_channel,
    reference6_channel,
    state6_channel,
    wrench6_channel,
)
from marine_msgs_py.component import Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.frames import euler_from_quaternion
from marine_msgs_py.mathutils import all_finite
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.registry import Role
from marine_msgs_py.sensor_channels import DVL_WATER_TRACK, dvl_channel, water_velocity_of
from marine_msgs_py.timeutil import seconds_from_ns
from marine_msgs_py.topics import FrameIds, odometry_topic
from marine_vehicles.fossen6.description import FossenDescription, load_description
from marine_vehicles.fossen6.model import DOF_NAMES, Fossen6Model
from marine_vehicles.fossen6.plant import DEFAULT_VEHICLE, PLANT_PARAMETERS, Fossen6Plant, Fossen6PlantConfig
from marine_vehicles.fossen6.thrusters import command_from_thrust, configuration_matrix
from marine_vehicles.fossen6.topics import (
    thruster_input_message,
    thruster_input_topic,
    thrusters_applied_channel,
    thrusters_command_channel,
)

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = [
    "ALLOCATOR", "CONTROLLER", "GUIDANCE", "OBSERVER", "PLANT", "REFERENCE", "TOPICS", "AllocatorComponent",
    "Fossen6PlantComponent", "GuidanceComponent", "ReferenceComponent", "VelocityComponent", "check_scenario",
    "pose_of", "state5_of",
]

ZERO6 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
THRUSTER_OUTPUTS = ("thrust", "command")

_VEHICLE_FILE = ParameterSpec("vehicle_file", DEFAULT_VEHICLE,
                              "vehicle description: a name of marine_vehicles/fossen6/vehicles/ or a path to a YAML "
                              "file (empty: the default); the plant's", read_only=True)
#: The ``los_velocity`` law's switch for the plant's ``water_track`` (README.md, "Currents").
WATER_VELOCITY_INPUT = ParameterSpec(
    "water_velocity_input", False,
    "los_velocity: read dvl/water_track (the body velocity through the water) and take the model on it; needs a "
    "DVL with water track (the plant's water_track in simulation)", read_only=True)


def _description(p: Mapping[str, Any]) -> FossenDescription:
    return load_description(p["vehicle_file"] or DEFAULT_VEHICLE)


def pose_of(state: tuple[float, ...]) -> tuple[float, ...]:
    """eta = (x, y, z, phi, theta, psi) (Euler zyx) of a 6-DOF state (x y z, qw qx qy qz, nu)."""
    return (state[0], state[1], state[2], *euler_from_quaternion((state[3], state[4], state[5], state[6])))


def state5_of(state: tuple[float, ...]) -> tuple[float, ...]:
    """The 5-DOF view (x, y, z, theta, psi, u, v, w, q, r) of a 6-DOF state: roll and roll rate left out."""
    phi, theta, psi = euler_from_quaternion((state[3], state[4], state[5], state[6]))
    return (state[0], state[1], state[2], theta, psi, state[7], state[8], state[9], state[11], state[12])


class Fossen6PlantComponent(PlantComponent):
    """The plant (module docstring)."""

    fail_safe_text = "zero thrust"
    command_label = "thruster command"

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = Fossen6PlantConfig.from_parameters(p)
        self.plant = Fossen6Plant(self.config)
        names = tuple(t.name for t in self.config.description.thrusters)
        self.command = Port(thrusters_command_channel(names))
        self.outputs = {"odom": state6_channel(T.ODOM, frames), "truth": wrench6_channel(T.DISTURBANCE_TRUTH, frames)}
        self.applied = {"applied": wrench6_channel(T.WRENCH_APPLIED, frames),
                        "thrust": thrusters_applied_channel(names)}
        if self.config.water_track:
            self.outputs["water_track"] = dvl_channel(frames, DVL_WATER_TRACK)
        self.held = [0.0] * len(names)
        self.saturated_steps = 0

    @property
    def clock(self) -> Fossen6Plant:
        return self.plant

    @property
    def current(self) -> Any:
        return self.plant.current

    def publish(self) -> Outputs:
        state = self.plant.state
        if not all_finite(state):
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        out: dict[str, Any] = {"odom": state}
        if "truth" not in self.unread_outputs:   # computed only when some component reads it or the run records
            out["truth"] = self.plant.external_disturbance()
        if self.config.water_track:   # a noise-free water track, always in lock
            out["water_track"] = (self.plant.time_ns, True, self.plant.water_velocity(), (0.0, 0.0, 0.0))
        return out

    def hold(self, command: Any) -> None:
        """Hold the thrusters a (possibly partial) command sets; None = unchanged."""
        for i, value in enumerate(command):
            if value is not None:
                self.held[i] = value

    def hold_fail_safe(self) -> None:
        self.held = [0.0] * len(self.held)

    def step(self) -> Outputs:
        plant = self.plant
        if plant.thrust_demand(self.held) != tuple(self.held):
            self.saturated_steps += 1
        plant.step(self.held)
        return {"applied": plant.applied_wrench, "thrust": plant.applied_thrust}

    def flags(self) -> Mapping[str, str]:
        return {"saturated_steps": str(self.saturated_steps)}


class ReferenceComponent(Component):
    """The 6-DOF reference at each odometry stamp (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.trajectory = Trajectory6(Trajectory6Config.from_parameters(p))
        self.inputs = {"odom": Port(state6_channel(odometry_topic(p), frames))}
        self.outputs = {"reference": reference6_channel(T.REFERENCE, frames),
                        "acceleration": reference6_acceleration_channel(T.REFERENCE_ACCELERATION, frames)}

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        sample = self.trajectory.step(stamp_ns, pose_of(inputs["odom"]))
        check_finite((*sample.eta, *sample.eta_dot, *sample.eta_ddot), "reference")
        return {"reference": (sample.eta, sample.eta_dot), "acceleration": sample.eta_ddot}


class GuidanceComponent(Component):
    """The path sample and the LOS guidance of each odometry stamp (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.reference = PathReference(PathReferenceConfig.from_parameters(p))
        self.config = FTLOSGuidanceConfig.from_parameters({**p, "use_kinematic_estimate": False})
        self.guidance = FTLOSGuidance(self.config)
        self.inputs = {"odom": Port(state6_channel(odometry_topic(p), frames))}
        self.outputs = {"command": command_channel(T.GUIDANCE_COMMAND, frames),
                        "rate": command_channel(T.GUIDANCE_COMMAND_RATE, frames),
                        "reference": reference6_channel(T.REFERENCE, frames)}
        self.last: GuidanceOutput | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        ref = self.reference.sample(seconds_from_ns(stamp_ns))
        out = self.guidance.step(stamp_ns, state5_of(inputs["odom"]), ref, 0.0, 0.0)
        e = out.errors
        check_finite((out.u_d, out.q_d, out.r_d, out.u_d_dot, out.q_d_dot, out.r_d_dot, e.theta_d, e.psi_d,
                      e.theta_d_dot, e.psi_d_dot, ref.x, ref.y, ref.z, ref.x_dot, ref.y_dot, ref.z_dot),
                     "guidance output")
        self.last = out
        return {"command": (out.u_d, out.q_d, out.r_d), "rate": (out.u_d_dot, out.q_d_dot, out.r_d_dot),
                "reference": ((ref.x, ref.y, ref.z, 0.0, e.theta_d, e.psi_d),
                              (ref.x_dot, ref.y_dot, ref.z_dot, 0.0, e.theta_d_dot, e.psi_d_dot))}

    def flags(self) -> Mapping[str, str]:
        out = {"los_law": self.config.los_law}
        if self.last is not None:
            e = self.last.errors
            out["x_e"], out["y_e"], out["z_e"] = (f"{v:.6g}" for v in (e.x_e, e.y_e, e.z_e))
            out["u_d"] = f"{self.last.u_d:.6g}"
        return out


class VelocityComponent(Component):
    """Method ``los_velocity``: the guidance's (u_d, q_d, r_d) tracked on the controlled body velocities."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.method = "los_velocity"
        model = Fossen6Model(_description(p))
        limits = p["max_wrench"]
        limits = list(limits) * 6 if len(limits) == 1 else list(limits)
        if len(limits) != 6 or any(not (x >= 0.0) for x in limits):
            msg = f"parameter 'max_wrench' = {list(p['max_wrench'])} must be 1 or 6 values >= 0 (0 = no limit)"
            raise ParameterError(msg)
        self.law = VelocityTracking(VelocityTrackingConfig.from_parameters(p, model, limits))
        self.inputs = {"odom": Port(state6_channel(odometry_topic(p), frames)),
                       "command": Port(command_channel(T.GUIDANCE_COMMAND, frames)),
                       "rate": Port(command_channel(T.GUIDANCE_COMMAND_RATE, frames))}
        if p["water_velocity_input"]:
            self.inputs["water_track"] = Port(dvl_channel(frames, DVL_WATER_TRACK))
        self.outputs = {"wrench": wrench6_channel(T.WRENCH_COMMAND, frames)}
        self.last: tuple[float, ...] | None = None
        #: A water-track reading without lock: the law's model falls back to the ground velocity (a WARN).
        self.water_track_lost = False

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        state = inputs["odom"]
        reading = inputs.get("water_track")
        water = None if reading is None else water_velocity_of(reading)
        tau = self.law.step(stamp_ns, eta=pose_of(state), nu=state[7:13], command=inputs["command"],
                            command_rate=inputs["rate"], water_velocity=water).wrench
        self.last = tau
        self.water_track_lost = reading is not None and water is None
        return {"wrench": tau}

    def condition(self) -> tuple[str, str] | None:
        if self.water_track_lost:
            return ("warn", "dvl/water_track has no lock: the law's model is on the ground velocity")
        return None

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        return {"wrench": ZERO6}

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.method}
        if self.last is not None:
            out["wrench"] = " ".join(f"{x:.6g}" for x in self.last)
        return out


def _split(state: Any) -> tuple[Any, Any]:
    return pose_of(state), state[7:13]


#: The tracking topics of a described vehicle (the shared 6-DOF channels).
TOPICS = TrackingTopics(state6_channel, wrench6_channel, reference6_channel, reference6_acceleration_channel,
                        _split, ZERO6)


def _observer(p: Mapping[str, Any]) -> ObserverComponent:
    return ObserverComponent(p, Fossen6Model(_description(p)), TOPICS)


def _controller(p: Mapping[str, Any]) -> Component:
    if p["method"] == "los_velocity":
        return VelocityComponent(p)
    return ControllerComponent(p, Fossen6Model(_description(p)), TOPICS)


def _thrust_itself(thruster: Any, thrust: float) -> float:
    return thrust


def _the_commands(value: Any) -> Any:
    return value


class AllocatorComponent(Component):
    """The thrusts of ``wrench/command`` over the description's thrusters (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        description = _description(p)
        self.thrusters = description.thrusters
        self.output_kind = str(p["thruster_output"])
        if self.output_kind not in THRUSTER_OUTPUTS:
            msg = (f"parameter 'thruster_output' = {self.output_kind!r} breaks the rule thruster_output in "
                   f"{THRUSTER_OUTPUTS}")
            raise ParameterError(msg)
        if self.output_kind == "command" and not all(t.thrust_curve for t in self.thrusters):
            msg = (f"parameter 'thruster_output' = 'command' needs a thrust_curve for every thruster of "
                   f"'{description.source}'")
            raise ParameterError(msg)
        self.config = ThrusterAllocationConfig.from_parameters(
            p, configuration_matrix(self.thrusters), [t.min_thrust for t in self.thrusters],
            [t.max_thrust for t in self.thrusters])
        self.allocator = ThrusterAllocator(self.config)
        names = tuple(t.name for t in self.thrusters)
        self.inputs = {"wrench": Port(wrench6_channel(T.WRENCH_COMMAND, frames))}
        self.outputs = {"command": thrusters_command_channel(names)}
        self.side_outputs = {f"thruster_{i}": (thruster_input_topic(i), type(thruster_input_message(0.0)))
                             for i in range(len(names))}
        command = command_from_thrust if self.output_kind == "command" else _thrust_itself
        self.actuators = ActuatorLimits("command", names, tuple(command(t, t.min_thrust) for t in self.thrusters),
                                        tuple(command(t, t.max_thrust) for t in self.thrusters), _the_commands)
        self.last: ThrustAllocation | None = None
        self.steps = 0
        self.infeasible_steps = 0

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        result = self.allocator.allocate(inputs["wrench"])
        self.last = result
        self.steps += 1
        if result.infeasible:
            self.infeasible_steps += 1
        if self.output_kind == "command":
            return {"command": tuple(command_from_thrust(t, f) for t, f in zip(self.thrusters, result.thrusts))}
        return {"command": result.thrusts}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        """Zero thrust (a command of 0 gives 0 thrust through any thrust curve through the origin)."""
        return {"command": (0.0,) * len(self.thrusters)}

    def side_messages(self, outputs: Outputs) -> Mapping[str, Any]:
        return {f"thruster_{i}": thruster_input_message(v) for i, v in enumerate(outputs["command"])}

    def condition(self) -> tuple[str, str] | None:
        r = self.last
        if r is not None and r.infeasible:
            return ("warn", f"wrench demand infeasible: unallocated {r.unallocated_norm:.3g} (N, N m)")
        return None

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.config.method}
        r = self.last
        if r is None:
            return out
        out["unallocated_norm"] = f"{r.unallocated_norm:.6g}"
        out["saturated_thrusters"] = ",".join(
            f"{t.name}:{'low' if s < 0 else 'high'}" for t, s in zip(self.thrusters, r.saturated) if s)
        out["infeasible_step_share"] = f"{self.infeasible_steps / self.steps:.4f}"
        return out


def check_scenario(scenario: Any) -> None:
    """ParameterError unless the description file loads (one error naming the key and the rule) and the
    sections agree: every node's ``vehicle_file`` is the plant's, the allocator's ``thruster_output`` is the
    plant's ``thruster_input`` (each node reads only its own section), and the controller's inputs have their
    writer: ``los_velocity`` the guidance node (and the plant's ``water_track`` for ``water_velocity_input``), the
    pose-tracking laws the reference node."""
    sections = {role.role: section for section, (_, role, _) in scenario.nodes.items()}
    resolved = {role: scenario.resolved(section) for role, section in sections.items()}
    files = {role: str(values["vehicle_file"] or DEFAULT_VEHICLE) for role, values in resolved.items()
             if "vehicle_file" in values}
    for path in set(files.values()):
        load_description(path)
    plant_file = files.get("plant")
    if plant_file is not None:
        other = {role: f for role, f in files.items() if f != plant_file}
        if other:
            msg = (f"vehicle_file of {sorted(other)} ({sorted(set(other.values()))}) breaks the rule: equal to the "
                   f"plant's {plant_file!r} (each node reads only its own section)")
            raise ParameterError(msg)
    if "controller" in resolved:
        method = str(resolved["controller"]["method"])
        needed = "guidance" if method == "los_velocity" else "reference"
        if needed not in sections:
            executable = f"guidance_node/{needed}"
            msg = (f"controller method {method!r} needs the {needed} node ({executable}): it writes the commands the "
                   "law tracks")
            raise ParameterError(msg)
        if (method == "los_velocity" and resolved["controller"]["water_velocity_input"] and "plant" in resolved
                and not resolved["plant"]["water_track"]):
            msg = ("the controller reads dvl/water_track (water_velocity_input true) but the plant does not publish "
                   "it: set the plant's water_track true")
            raise ParameterError(msg)
    if "allocator" in sections and "plant" in sections:
        output = scenario.resolved(sections["allocator"])["thruster_output"]
        plant_input = scenario.resolved(sections["plant"])["thruster_input"]
        if output != plant_input:
            msg = (f"allocator thruster_output {output!r} breaks the rule: equal to the plant's thruster_input "
                   f"{plant_input!r}")
            raise ParameterError(msg)


def _fixed(*specs: ParameterSpec) -> Any:
    return lambda values: specs


_THRUSTER_OUTPUT = ParameterSpec("thruster_output", "thrust", "'thrust': one thrust (N) per thruster; 'command': "
                                 "the normalised command in [-1, 1] through each thrust_curve", read_only=True)

PLANT = Role("plant", "plant", _fixed(*PLANT_PARAMETERS), Fossen6PlantComponent)
REFERENCE = Role("reference", "reference", _fixed(*TRAJECTORY6_PARAMETERS), ReferenceComponent)
GUIDANCE = Role("guidance", "guidance",
                _fixed(*REFERENCE_PARAMETERS, *(s for s in GUIDANCE_PARAMETERS if s.name != "use_kinematic_estimate")),
                GuidanceComponent)
OBSERVER = Role("observer", "observer", _fixed(_VEHICLE_FILE, *ndo_parameters(DOF_NAMES)), _observer)
CONTROLLER = Role("controller", "controller",
                  _fixed(_VEHICLE_FILE, *controller_parameters(DOF_NAMES), *VELOCITY_TRACKING_PARAMETERS,
                         WATER_VELOCITY_INPUT), _controller)
ALLOCATOR = Role("allocator", "allocator", _fixed(_VEHICLE_FILE, _THRUSTER_OUTPUT, *THRUSTER_ALLOCATION_PARAMETERS),
                 AllocatorComponent)
