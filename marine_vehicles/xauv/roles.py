"""The nodes of the seed 002 XAUV: which core each role runs, on which topics (README.md, "Nodes and topics").

* plant (node ``plant``): :class:`~marine_vehicles.xauv.plant.XAUVPlant` on ``actuators/command``
  (partial commands allowed: what a command leaves out stays held); publishes ``odom``,
  ``actuators/applied`` (fins at t_k, their rates over the last period, the thrust held over it) and
  ``disturbance/truth`` (the disturbance forces of seed 002 Table 5 / Case 2) and, with ``water_track``,
  ``dvl/water_track`` (the body velocity through the water); fail-safe: zero thrust, fins commanded neutral.
* guidance (node ``guidance``): the reference of :mod:`guidance_node.path_reference` sampled at the
  odometry stamp and the FTLOS / LOS guidance of :mod:`guidance_node.ftlos` on ``odom`` and
  ``disturbance/kinematic_estimate`` (not read with ``use_kinematic_estimate`` false) ->
  ``guidance/command``, ``guidance/command_rate``, ``reference``.  A ``guidance/path`` (side input)
  replaces the waypoints of a ``path`` reference.
* observer (node ``observer``): the FTEDOs of :mod:`controller_nodes.ftedo` on ``odom`` and
  ``actuators/applied`` (and ``dvl/water_track`` with ``water_velocity_input``: the current measured, not
  estimated) -> ``disturbance/kinematic_estimate`` (D_alpha, D_beta) and
  ``disturbance/estimate`` (F_u, 0, 0, M_q, M_r: inertia times D); the estimates of t_k+1 depend on
  nothing measured then, so a lock-step node publishes them ahead (:meth:`ObserverComponent.ahead`).
* controller (node ``controller``): the law of ``method`` (:data:`LAWS`: fttsmc, ismc, fuzzy_pid,
  backstepping) on ``odom``, ``guidance/command``, ``guidance/command_rate`` and ``disturbance/estimate``
  (not read when the law's ``use_disturbance_estimate`` is false) -> ``wrench/command`` (X_T, 0, 0,
  tau_q, tau_r); real-time safe output: zero wrench.  ``method`` ``standin`` (the alias
  ``controller_nodes/standin_controller``) answers every ``odom`` with the constant command of
  :mod:`controller_nodes.standin` on ``actuators/command`` instead.
* allocator (node ``allocator``): :mod:`allocator_node.x_rudder` on ``wrench/command``, ``odom`` and, for
  the weight of eq. (51), ``reference`` (and ``dvl/water_track`` with ``water_velocity_input``: B(u) on the
  surge through the water) -> ``actuators/command``; real-time safe output: fins neutral, zero thrust.

Every core that needs the vehicle gets the one :class:`~marine_vehicles.xauv.model.XAUVModel` of its
node's ``vehicle_file`` (the laws, the FTEDOs and the allocation read the same model; the allocator and
the plant the same fin geometry).  :func:`check_scenario` holds the rules across sections.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from allocator_node.x_rudder import ALLOCATION_PARAMETERS, AllocationResult, XRudderAllocator, XRudderAllocatorConfig
from controller_nodes.auv_models import ControlOutput, FinnedAUVLaw
from controller_nodes.backstepping import BacksteppingConfig, BacksteppingLaw
from controller_nodes.ftedo import FTEDO, FTEDO_PARAMETERS, FTEDOConfig, FTEDOOutput
from controller_nodes.fttsmc import FTTSMCConfig, FTTSMCLaw
from controller_nodes.fuzzy_pid import FuzzyPIDConfig, FuzzyPIDLaw
from controller_nodes.ismc import ISMCConfig, ISMCLaw
from controller_nodes.law_table import LawSpec
from controller_nodes.standin import STANDIN_PARAMETERS, StandinConfig, StandinController
from guidance_node.ftlos import GUIDANCE_PARAMETERS, FTLOSGuidance, FTLOSGuidanceConfig, GuidanceOutput
from guidance_node.path_reference import REFERENCE_PARAMETERS, PathReference, PathReferenceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Port, check_finite
from marine_msgs_py.channels import command_channel, reference5_channel, state5_channel, wrench5_channel
from marine_msgs_py.component import Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.mathutils import all_finite
from marine_msgs_py.parameters import ParameterSpec, choose, resolve_parameters, vehicle_file_parameter
from marine_msgs_py.registry import Role
from marine_msgs_py.sensor_channels import DVL_WATER_TRACK, dvl_channel, water_velocity_of
from marine_msgs_py.timeutil import ns_from_seconds, seconds_from_ns
from marine_msgs_py.topics import FrameIds, odometry_topic
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.plant import PLANT_PARAMETERS, XAUVPlant, XAUVPlantConfig
from marine_vehicles.xauv.topics import (
    actuators_applied_channel,
    actuators_command_channel,
    kinematic_estimate_channel,
    path_channel,
)

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = [
    "ALLOCATOR", "CONTROLLER", "CONTROLLER_METHODS", "GUIDANCE", "LAWS", "OBSERVER", "PLANT", "AllocatorComponent",
    "GuidanceComponent", "LawComponent", "ObserverComponent", "StandinComponent", "XAUVPlantComponent",
    "check_scenario", "controller_parameters", "law_spec", "law_uses_estimate", "make_law", "model_of",
]

ZERO5 = (0.0, 0.0, 0.0, 0.0, 0.0)
_VEHICLE_FILE = vehicle_file_parameter("xauv.yaml")


#: The observer's and the allocator's switch for the plant's ``water_track`` (README.md, "Off the paper's script").
WATER_VELOCITY_INPUT = ParameterSpec(
    "water_velocity_input", False,
    "read dvl/water_track (the body velocity through the water): the observer takes the current from it, the "
    "observer and the allocator put the fins on the measured u_r (ours; needs a DVL with water track)")


def _reads_water_track(p: Mapping[str, Any]) -> bool:
    """The node's :data:`WATER_VELOCITY_INPUT` (its default where ``p`` does not give it)."""
    return bool(resolve_parameters((WATER_VELOCITY_INPUT,), p)["water_velocity_input"])


def model_of(p: Mapping[str, Any]) -> XAUVModel:
    """The model of a node's ``vehicle_file`` (empty: the shipped ``xauv.yaml``)."""
    return XAUVModel(load_xauv_description(p.get("vehicle_file") or None))


# --- the dynamics laws, keyed by the controller's ``method`` -------------------------------------

#: method -> law (seed 002: the proposed method and the three baselines of Table 7).
LAWS: dict[str, LawSpec] = {
    "fttsmc": LawSpec(FTTSMCConfig, FTTSMCLaw, "FTTSMC + RBFNN, eq. (29)-(49) (proposed method)"),
    "ismc": LawSpec(ISMCConfig, ISMCLaw, "adaptive integral SMC, Method 1 of Table 7 (ref. [39])"),
    "fuzzy_pid": LawSpec(FuzzyPIDConfig, FuzzyPIDLaw, "fuzzy PID, Method 2 of Table 7 (ref. [40])"),
    "backstepping": LawSpec(BacksteppingConfig, BacksteppingLaw, "backstepping, Method 3 of Table 7 (ref. [41])"),
}

#: Every ``method`` of the controller node: the laws, and the open-loop stand-in.
CONTROLLER_METHODS: tuple[str, ...] = (*LAWS, "standin")

METHOD_PARAMETER = ParameterSpec(
    "method", "fttsmc", f"dynamics law, one of {CONTROLLER_METHODS} ('standin': a constant open-loop command); "
    "its gains are declared after it", read_only=True)


def law_spec(method: str) -> LawSpec:
    """The law of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, LAWS)


def make_law(method: str, parameters: Mapping[str, Any], model: XAUVModel | None = None) -> FinnedAUVLaw:
    """A fresh core of ``method`` from the flat ``parameters`` (the model of their ``vehicle_file`` unless given)."""
    spec = law_spec(method)
    law: FinnedAUVLaw = spec.core_class(spec.config_class.from_parameters(parameters, model or model_of(parameters)))
    return law


def law_uses_estimate(method: str, parameters: Mapping[str, Any]) -> bool:
    """True unless the law has the switch ``use_disturbance_estimate`` and it is false (then the
    controller reads no ``disturbance/estimate``); a law without it (the fuzzy PID) keeps reading it."""
    if method == "standin":
        return False
    if "use_disturbance_estimate" not in {s.name for s in law_spec(method).parameters}:
        return True
    return bool(parameters.get("use_disturbance_estimate", True))


def controller_parameters(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    """The controller's parameters: ``method``, ``vehicle_file`` and those of the method ``values`` names."""
    method = str(values.get("method", METHOD_PARAMETER.default))
    choose("method", method, dict.fromkeys(CONTROLLER_METHODS))
    own = STANDIN_PARAMETERS if method == "standin" else law_spec(method).parameters
    return (METHOD_PARAMETER, _VEHICLE_FILE, *own)


# --- plant ---------------------------------------------------------------------------------------

class XAUVPlantComponent(PlantComponent):
    """The plant (module docstring); the disturbance truth is not computed while ``truth`` is unread
    (:attr:`~marine_msgs_py.component.PlantComponent.unread_outputs`: in process without a record)."""

    fail_safe_text = "zero thrust, fins neutral"
    command_label = "actuator command"

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = XAUVPlantConfig.from_parameters(p)
        self.plant = XAUVPlant(self.config)
        names = self.config.description.actuator_names
        self.command = Port(actuators_command_channel(names))
        self.outputs = {"odom": state5_channel(T.ODOM, frames), "applied": actuators_applied_channel(names),
                        "truth": wrench5_channel(T.DISTURBANCE_TRUTH, frames)}
        self.water_track = self.config.water_track
        if self.water_track:
            self.outputs["water_track"] = dvl_channel(frames, DVL_WATER_TRACK)
        self.applied = {}
        self._fin_command = list(self.config.initial_fins)
        self._thrust_command = 0.0
        self._previous_fins = self.plant.fins
        self._period = self.config.control_period_ns * 1e-9

    @property
    def clock(self) -> XAUVPlant:
        return self.plant

    @property
    def current(self) -> Any:
        return self.plant.current

    def publish(self) -> Outputs:
        plant = self.plant
        if not all_finite(plant.state):
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        period = self._period
        rates = [(a - b) / period for a, b in zip(plant.fins, self._previous_fins)]
        out: dict[str, Any] = {"odom": plant.state, "applied": (*plant.fins, *rates, plant.thrust)}
        if "truth" not in self.unread_outputs:   # computed only when some component reads it or the run records
            out["truth"] = plant.disturbance_forces()
        if self.water_track:   # a noise-free water track, always in lock
            out["water_track"] = (plant.time_ns, True, plant.water_velocity(), (0.0, 0.0, 0.0))
        return out

    def hold(self, command: Any) -> None:
        """Hold the parts of a (possibly partial) command: (delta_1 .. delta_4, X_T), None = unchanged."""
        for i in range(4):
            if command[i] is not None:
                self._fin_command[i] = command[i]
        if command[4] is not None:
            self._thrust_command = command[4]

    def hold_fail_safe(self) -> None:
        self._fin_command = [0.0, 0.0, 0.0, 0.0]
        self._thrust_command = 0.0

    def step(self) -> Outputs:
        self._previous_fins = self.plant.fins
        self.plant.step(self._fin_command, self._thrust_command)
        return {}


# --- guidance ------------------------------------------------------------------------------------

class GuidanceComponent(Component):
    """The reference sample and the guidance law of each odometry stamp (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.reference_config = PathReferenceConfig.from_parameters(p)
        self.config = FTLOSGuidanceConfig.from_parameters(p)
        self.reference = PathReference(self.reference_config)
        self.guidance = FTLOSGuidance(self.config)
        inputs = {"odom": Port(state5_channel(odometry_topic(p), frames))}
        if self.config.use_kinematic_estimate:   # false: runs without the observer (D_alpha = D_beta = 0)
            inputs["kinematic"] = Port(kinematic_estimate_channel(frames))
        self.inputs = inputs
        # the controller's inputs first (it is next in the chain); the allocator needs ``reference`` later
        self.outputs = {"command": command_channel(T.GUIDANCE_COMMAND, frames),
                        "rate": command_channel(T.GUIDANCE_COMMAND_RATE, frames),
                        "reference": reference5_channel(T.REFERENCE, frames)}
        #: inputs outside the step synchronisation: a new waypoint path, taken when it arrives
        self.side_inputs = {"path": path_channel(frames)}
        self.last: GuidanceOutput | None = None
        self.path_waypoints: int | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        d_alpha, d_beta = inputs.get("kinematic", (0.0, 0.0))
        ref = self.reference.sample(seconds_from_ns(stamp_ns))
        out = self.guidance.step(stamp_ns, inputs["odom"], ref, d_alpha, d_beta)
        e = out.errors
        check_finite((out.u_d, out.q_d, out.r_d, out.u_d_dot, out.q_d_dot, out.r_d_dot, e.theta_d, e.psi_d,
                      e.theta_d_dot, e.psi_d_dot, ref.x, ref.y, ref.z, ref.x_dot, ref.y_dot, ref.z_dot,
                      ref.x_ddot, ref.y_ddot, ref.z_ddot), "guidance output")
        self.last = out
        return {"command": (out.u_d, out.q_d, out.r_d), "rate": (out.u_d_dot, out.q_d_dot, out.r_d_dot),
                "reference": ((ref.x, ref.y, ref.z, e.theta_d, e.psi_d),
                              (ref.x_dot, ref.y_dot, ref.z_dot, e.theta_d_dot, e.psi_d_dot))}

    def receive(self, name: str, value: Any) -> None:
        """A side input: ``path`` = (stamp ns, NED waypoints) replaces the waypoints of a ``path`` reference
        (stamp 0: from ``reference.path_start_time``, else from the stamp); MessageRejected leaves the path."""
        if name != "path":
            msg = f"guidance has no side input {name!r}"
            raise MessageRejected(msg)
        kind = self.reference_config.kind
        if kind != "path":
            msg = f"a path needs reference.type 'path', this node runs '{kind}'"
            raise MessageRejected(msg)
        stamp_ns, points = value
        self.reference.set_path(points, start_time=seconds_from_ns(stamp_ns) if stamp_ns else None)
        self.path_waypoints = len(points)

    def flags(self) -> Mapping[str, str]:
        out = {"reference_type": self.reference_config.kind, "los_law": self.config.los_law}
        if self.path_waypoints is not None:
            out["path_waypoints"] = str(self.path_waypoints)
        if self.last is not None:
            e = self.last.errors
            out["x_e"], out["y_e"], out["z_e"] = (f"{v:.6g}" for v in (e.x_e, e.y_e, e.z_e))
            out["u_d"] = f"{self.last.u_d:.6g}"
        return out


# --- observer ------------------------------------------------------------------------------------

def _estimates(out: FTEDOOutput) -> Outputs:
    return {"kinematic": (out.d_alpha, out.d_beta), "estimate": (out.force_u, 0.0, 0.0, out.moment_q, out.moment_r)}


def _published_values(out: FTEDOOutput) -> tuple[float, ...]:
    return (out.force_u, out.moment_q, out.moment_r, out.d_alpha, out.d_beta)


class ObserverComponent(Component):
    """The FTEDOs on ``odom`` and ``actuators/applied`` (fins at t_k, thrust held over the last period)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        model = model_of(p)
        self.observer = FTEDO(FTEDOConfig.from_parameters(p, model))
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames)),
                       "applied": Port(actuators_applied_channel(model.description.actuator_names))}
        if _reads_water_track(p):
            self.inputs["water_track"] = Port(dvl_channel(frames, DVL_WATER_TRACK))
        # the kinematic estimate first: the guidance waits for it, the controller only later for the other
        self.outputs = {"kinematic": kinematic_estimate_channel(frames),
                        "estimate": wrench5_channel(T.DISTURBANCE_ESTIMATE, frames)}
        self.last: FTEDOOutput | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        applied = inputs["applied"]
        water = inputs.get("water_track")
        out = self.observer.step(stamp_ns, state=inputs["odom"], fins=applied[0:4], thrust=applied[8],
                                 water_velocity=None if water is None else water_velocity_of(water))
        check_finite(_published_values(out), "estimate")
        self.last = out
        return _estimates(out)

    def ahead(self, stamp_ns: int) -> Outputs | None:
        """The estimates of ``stamp_ns`` (the next step), which nothing measured then changes
        (:meth:`~controller_nodes.ftedo.FTEDO.predict`); None before two steps or if not finite."""
        out = self.observer.predict(stamp_ns)
        if out is None or not all_finite(_published_values(out)):
            return None
        return _estimates(out)

    def flags(self) -> Mapping[str, str]:
        out = self.last
        if out is None:
            return {}
        return {key: f"{v:.6g}" for key, v in (("d_u", out.d_u), ("d_q", out.d_q), ("d_r", out.d_r),
                                                ("d_alpha", out.d_alpha), ("d_beta", out.d_beta))}


# --- controller ----------------------------------------------------------------------------------

class LawComponent(Component):
    """The dynamics law of ``method`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.method = str(p["method"])
        self.law = make_law(self.method, p, model_of(p))
        inputs = {"odom": Port(state5_channel(odometry_topic(p), frames)),
                  "command": Port(command_channel(T.GUIDANCE_COMMAND, frames)),
                  "rate": Port(command_channel(T.GUIDANCE_COMMAND_RATE, frames))}
        if law_uses_estimate(self.method, p):   # false: runs without the observer (D_hat = 0)
            inputs["estimate"] = Port(wrench5_channel(T.DISTURBANCE_ESTIMATE, frames))
        self.inputs = inputs
        self.outputs = {"wrench": wrench5_channel(T.WRENCH_COMMAND, frames)}
        self.last: ControlOutput | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        estimate = inputs.get("estimate")
        forces = (0.0, 0.0, 0.0) if estimate is None else (estimate[0], estimate[3], estimate[4])
        out = self.law.step(stamp_ns, state=inputs["odom"], command=inputs["command"], command_rates=inputs["rate"],
                            estimate_forces=forces)
        check_finite((out.thrust, out.tau_q, out.tau_r), "wrench")
        self.last = out
        return {"wrench": (out.thrust, 0.0, 0.0, out.tau_q, out.tau_r)}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        """Zero thrust and zero moments (the allocator then holds the fins neutral)."""
        return {"wrench": ZERO5}

    def flags(self) -> Mapping[str, str]:
        out: dict[str, str] = {"method": self.method}
        if self.last is not None:
            out["thrust"], out["tau_q"], out["tau_r"] = (f"{v:.6g}" for v in (self.last.thrust, self.last.tau_q,
                                                                                self.last.tau_r))
        return out


class StandinComponent(Component):
    """``method`` standin: the constant command of each odometry stamp (the odometry is only validated)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        model = model_of(p)
        self.controller = StandinController(StandinConfig.from_parameters(p, model.max_fin_angle))
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames))}
        self.outputs = {"command": actuators_command_channel(model.description.actuator_names)}

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        return {"command": self.controller.step(stamp_ns)}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        """Fins neutral, zero thrust."""
        return {"command": self.controller.safe_command()}


def _controller(p: Mapping[str, Any]) -> Component:
    return StandinComponent(p) if p["method"] == "standin" else LawComponent(p)


# --- allocator -----------------------------------------------------------------------------------

def _fins_and_thrust(command: Any) -> Any:
    """The (delta_1 .. delta_4, X_T) of an allocator command: the command itself."""
    return command


class AllocatorComponent(Component):
    """Fins for (tau_q, tau_r) and the propeller command of ``wrench/command`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        model = model_of(p)
        self.config = XRudderAllocatorConfig.from_parameters(p, model)
        self.allocator = XRudderAllocator(self.config)
        self.needs_reference = self.config.method == "optimal" and self.config.xi_max > self.config.xi_min
        inputs = {"wrench": Port(wrench5_channel(T.WRENCH_COMMAND, frames)),
                  "odom": Port(state5_channel(odometry_topic(p), frames))}
        if self.needs_reference:   # |p - p_d| of eq. (51); otherwise the weight does not depend on it
            inputs["reference"] = Port(reference5_channel(T.REFERENCE, frames))
        if _reads_water_track(p):   # B(u) on the surge through the water
            inputs["water_track"] = Port(dvl_channel(frames, DVL_WATER_TRACK))
        self.inputs = inputs
        self.names = model.description.actuator_names
        self.outputs = {"command": actuators_command_channel(self.names)}
        self.actuators = ActuatorLimits.symmetric("command", self.names,
                                                  (*(model.max_fin_angle,) * 4, model.max_thrust), _fins_and_thrust)
        self.last: AllocationResult | None = None
        self.steps = 0
        self.saturated_steps = 0

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        wrench, state = inputs["wrench"], inputs["odom"]
        reference = inputs.get("reference")
        if reference is not None:
            p_d = reference[0]
            ex, ey, ez = state[0] - p_d[0], state[1] - p_d[1], state[2] - p_d[2]
            error_norm = math.sqrt(ex * ex + ey * ey + ez * ez)
        else:
            error_norm = 0.0
        water = inputs.get("water_track")
        water_velocity = None if water is None else water_velocity_of(water)
        speed = state[5] if water_velocity is None else water_velocity[0]
        result = self.allocator.allocate(stamp_ns, wrench[3], wrench[4], speed, error_norm, thrust_demand=wrench[0])
        check_finite(result.fins, "fin command")
        self.last = result
        self.steps += 1
        if any(result.saturated):
            self.saturated_steps += 1
        return {"command": (*result.fins, result.thrust)}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        """Fins neutral, zero thrust."""
        return {"command": ZERO5}

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.config.method}
        r = self.last
        if r is None:
            return out
        out["xi"] = f"{r.xi:.6g}"
        out["unallocated_tau_q"] = f"{r.unallocated[0]:.6g}"
        out["unallocated_tau_r"] = f"{r.unallocated[1]:.6g}"
        if self.config.limit_thrust:   # without the limit the thrust passes through: nothing is left over
            out["unallocated_thrust"] = f"{r.unallocated_thrust:.6g}"
        out["saturated_fins"] = ",".join(
            f"{n}:{'low' if s < 0 else 'high'}" for n, s in zip(self.names, r.saturated) if s)
        out["saturated_step_share"] = f"{self.saturated_steps / self.steps:.4f}"
        return out


# --- the rules across sections ---------------------------------------------------------------------

def check_scenario(scenario: Any) -> None:
    """ParameterError unless the sections agree: without the observer node the guidance has
    ``use_kinematic_estimate`` false and the controller ``use_disturbance_estimate`` false (nobody
    publishes the estimates); the allocator's ``initial_fins`` and ``control_period`` are the plant's
    (each node reads only its own section)."""
    sections = {role.role: section for section, (_, role, _) in scenario.nodes.items()}
    if "observer" not in sections:
        guidance = scenario.resolved(sections["guidance"]) if "guidance" in sections else None
        controller = scenario.resolved(sections["controller"]) if "controller" in sections else None
        if (guidance is not None and guidance["use_kinematic_estimate"]) or (
                controller is not None and law_uses_estimate(str(controller["method"]), controller)):
            msg = ("without the observer node (controller_nodes/xauv_observer) the guidance needs "
                   "use_kinematic_estimate false and the controller use_disturbance_estimate false "
                   "(nobody publishes the estimates)")
            raise ParameterError(msg)
    readers = [role for role in ("observer", "allocator")
               if role in sections and scenario.resolved(sections[role])["water_velocity_input"]]
    if readers and "plant" in sections and not scenario.resolved(sections["plant"])["water_track"]:
        msg = (f"the {' and the '.join(readers)} read dvl/water_track (water_velocity_input true) but the plant does "
               "not publish it: set the plant's water_track true")
        raise ParameterError(msg)
    if "allocator" in sections:
        plant = scenario.resolved(sections["plant"])
        alloc = scenario.resolved(sections["allocator"])
        fins, plant_fins = tuple(alloc["initial_fins"]), tuple(plant["initial_fins"])
        period_ns, plant_period_ns = ns_from_seconds(alloc["control_period"]), ns_from_seconds(plant["control_period"])
        if fins != plant_fins or period_ns != plant_period_ns:
            msg = (f"allocator initial_fins {fins} / control_period {period_ns} ns break the rule: equal to the "
                   f"plant's {plant_fins} / {plant_period_ns} ns (the allocator node reads only its own section)")
            raise ParameterError(msg)


def _fixed(*specs: ParameterSpec) -> Any:
    return lambda values: specs


PLANT = Role("plant", "plant", _fixed(*PLANT_PARAMETERS), XAUVPlantComponent)
GUIDANCE = Role("guidance", "guidance", _fixed(*REFERENCE_PARAMETERS, *GUIDANCE_PARAMETERS), GuidanceComponent)
OBSERVER = Role("observer", "observer", _fixed(_VEHICLE_FILE, *FTEDO_PARAMETERS, WATER_VELOCITY_INPUT),
                ObserverComponent)
CONTROLLER = Role("controller", "controller", controller_parameters, _controller)
ALLOCATOR = Role("allocator", "allocator",
                 _fixed(vehicle_file_parameter("xauv.yaml", "fin geometry and limits"), *ALLOCATION_PARAMETERS,
                        WATER_VELOCITY_INPUT),
                 AllocatorComponent)
