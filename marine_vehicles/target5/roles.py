"""The nodes of the seed 001 vehicle: which core each role runs, on which topics (README.md, "Nodes").

* plant (node ``plant``): :class:`~marine_vehicles.target5.plant.Target5Plant` on ``wrench/command``
  (X, Z, M, N); publishes ``odom``, ``disturbance/truth`` (tau_ex(t_k) of eq. (46), all five DOF) and, per
  integrated step, ``wrench/applied`` (the clipped wrench held over [t_k, t_k+1), stamped t_k); fail-safe:
  zero wrench.  A command with a sway force is refused and counted (``sway_demands``), one with a roll
  moment refused; flags ``applied_wrench``, ``saturated_steps``, ``peak_pitch_deg``.
* reference (node ``target``): the target of eq. (45) at each ``odom`` stamp -> ``target/odom``.
* guidance (node ``guidance``): ``odom`` and the soft input ``target/odom`` (it may be late or absent:
  docs/PIPELINE.md) -> :class:`~guidance_node.target_monitor.TargetMonitor` (jumps and a silent target ->
  hold station, then zero thrust) -> :class:`~guidance_node.target_los.TargetLOSGuidance` ->
  ``target_tracking/errors``, ``target_tracking/funnel``, ``target_tracking/transformed``.  A lock-step
  step waits ``target.lockstep_grace`` wall seconds at most for its target sample.  Diagnostics: flags
  ``target_status``, ``target_jumps``, ``funnel_violation_steps`` and, once a step went on without its
  sample, ``late_target_steps`` and ``target_silent``; once a funnel was widened (README.md, "Off the
  paper's script"), ``funnel_widened_steps``, ``funnel_widening`` and ``funnel_widening_peak`` (the factor
  (eta + w) / eta per channel, now and at most); WARN while the target is late or held or a funnel is
  widened, ERROR in zero thrust, each status change and each channel's first widening logged.
* controller (node ``controller``): the law of ``method`` (:data:`~controller_nodes.pntsmc.PNTSMC_LAWS`)
  on ``odom``, the errors and the transformed errors -> ``wrench/command`` (a zero wrench while the
  guidance reports zero thrust; real-time safe output: zero wrench).  WARN once the peak pitch passes
  ``pitch_warning`` or while the pitch envelope bounds the pitch torque, flags ``method``, ``wrench``,
  ``saturated``, ``peak_pitch_deg`` and, once the envelope acted, ``pitch_envelope_steps``; once a command
  flipped between its limits, ``chatter_events`` and ``sampled_gain_steps`` (each flip logged as a WARN);
  once the RBF's conditional integration held a channel's weights, ``rbf_held_steps``.

The laws get the seed 004 vehicle's nominal model (:class:`~marine_vehicles.rov5.model.ROV5Model` of their
``vehicle_file``): seed 001 does not publish its vehicle's, the plant is the same model with seed 001's
changes (README.md, "Model").  :func:`check_scenario` is the rule across sections the scenario loader
applies.  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from controller_nodes.pntsmc import PNTSMCOutput, controller_step, law_spec
from guidance_node.target_los import (
    CHANNELS,
    GUIDANCE_PARAMETERS,
    GuidanceOutput,
    TargetLOSConfig,
    TargetLOSGuidance,
)
from guidance_node.target_monitor import (
    MONITOR_PARAMETERS,
    STATUS_TEXT,
    TARGET_HOLD,
    TARGET_ZERO_THRUST,
    TargetMonitor,
    TargetMonitorConfig,
)
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Port, SoftSamples, check_finite
from marine_msgs_py.channels import state5_channel, wrench5_channel
from marine_msgs_py.component import Checkpoint, Component, Outputs, PlantComponent, PlantDiverged
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.mathutils import all_finite
from marine_msgs_py.parameters import ParameterSpec, vehicle_file_parameter
from marine_msgs_py.registry import Role
from marine_msgs_py.topics import FrameIds, odometry_topic
from marine_vehicles.rov5.model import ROV5Model, load_rov5_description
from marine_vehicles.target5.plant import PLANT_PARAMETERS, Target5Plant, Target5PlantConfig
from marine_vehicles.target5.target import TARGET_PARAMETERS, TargetPath, TargetSample
from marine_vehicles.target5.topics import (
    SwayDemand,
    errors_channel,
    funnel_channel,
    target_channel,
    transformed_channel,
    wrench4_channel,
    wrench4_from_message,
)

__all__ = ["CONTROLLER", "CONTROLLER_PARAMETERS", "FEED_PARAMETERS", "GUIDANCE", "PLANT", "TARGET",
           "check_scenario"]

_ZERO4 = (0.0, 0.0, 0.0, 0.0)
#: A funnel widened by more than this factor makes the guidance WARN.
_WIDENED = 1.001

#: How the guidance waits for its target in lock-step (the soft input's grace and source).
FEED_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("target.lockstep_grace", 2.0,
                  "lock-step: wall seconds a step waits for its target/odom sample before it goes on with the "
                  "held target (keep it below the plant's lockstep_timeout)", 1e-3, 600.0),
    ParameterSpec("target.source_node", "target",
                  "lock-step: the node that publishes target/odom; when it is one of start_peers (it runs in "
                  "this scenario) readiness waits for its publisher"),
)

#: The controller's own parameters (the law's follow from ``method``).
CONTROLLER_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "pntsmc", "dynamics law, one of ('pntsmc', 'ptsmc', 'tsmc') (its gains follow it)"),
    ParameterSpec("pitch_warning", 60.0, "deg: peak |pitch| above which diagnostics warn (pitch is unregulated)",
                  0.0, 90.0),
    vehicle_file_parameter("rov5.yaml", "the nominal model M0, C0, D0, G of the laws: the seed 004 vehicle"),
)


def _model(p: Mapping[str, Any]) -> ROV5Model:
    return ROV5Model(load_rov5_description(p["vehicle_file"] or None))


class Target5PlantComponent(PlantComponent):
    """The plant (module docstring)."""

    fail_safe_text = "zero wrench"
    command_label = "wrench command"

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.plant = Target5Plant(Target5PlantConfig.from_parameters(p))
        self.command = Port(wrench4_channel(T.WRENCH_COMMAND, frames))
        self.outputs = {"odom": state5_channel(T.ODOM, frames), "truth": wrench5_channel(T.DISTURBANCE_TRUTH, frames)}
        self.applied = {"applied": wrench4_channel(T.WRENCH_APPLIED, frames)}
        self._body = frames.body
        self.held: tuple[float, ...] = _ZERO4
        self.sway_demands = 0
        self.saturated_steps = 0
        self.steps = 0
        self.peak_pitch = abs(self.plant.state[3])

    @property
    def clock(self) -> Target5Plant:
        return self.plant

    @property
    def current(self) -> Any:
        return self.plant.current

    def read_command(self, msg: Any) -> tuple[float, float, float, float]:
        """(X, Z, M, N) FRD of a ``wrench/command``; NaN/Inf, wrong frames, sway or roll demands refused."""
        try:
            return wrench4_from_message(msg, frame_id=self._body)
        except SwayDemand:
            self.sway_demands += 1
            raise

    def publish(self) -> Outputs:
        state = self.plant.state
        if not all_finite(state):
            msg = "plant state became non-finite"
            raise PlantDiverged(msg)
        out: dict[str, Any] = {"odom": state}
        if "truth" not in self.unread_outputs:   # computed only when some component reads it or the run records
            out["truth"] = self.plant.external_disturbance()
        return out

    def hold(self, command: tuple[float, ...]) -> None:
        self.held = command

    def hold_fail_safe(self) -> None:
        self.held = _ZERO4

    def step(self) -> Outputs:
        self.plant.step(self.held)
        applied = self.plant.applied_wrench
        if applied != tuple(self.held):
            self.saturated_steps += 1
        self.steps += 1
        self.peak_pitch = max(self.peak_pitch, abs(self.plant.state[3]))
        return {"applied": applied}

    def flags(self) -> Mapping[str, str]:
        out: dict[str, str] = {}
        if self.steps:
            out["applied_wrench"] = " ".join(f"{x:.6g}" for x in self.plant.applied_wrench)
            out["saturated_steps"] = str(self.saturated_steps)
            out["peak_pitch_deg"] = f"{math.degrees(self.peak_pitch):.2f}"
        if self.sway_demands:
            out["sway_demands"] = str(self.sway_demands)
        return out


class TargetComponent(Component):
    """Eq. (45) sampled at each odometry stamp t_k (the odometry is only validated), stamped t_k, so a
    lock-step run stays deterministic."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.path = TargetPath.from_parameters(p)
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames))}
        self.outputs = {"target": target_channel(frames)}
        self.last_sample: TargetSample | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        sample = self.path.at(stamp_ns * 1e-9)
        check_finite((*sample.position, *sample.velocity), "target")
        self.last_sample = sample
        return {"target": (sample.position, sample.velocity)}


class GuidanceComponent(Component):
    """Target monitor, LOS errors and prescribed-performance transform per ``odom`` stamp (module docstring).

    The target samples of a step (:class:`~marine_msgs_py.channel.SoftSamples`) are offered to the monitor,
    oldest first; one it refuses (a jump, a repeated or backward stamp) is reported by :meth:`rejections`.
    With no target sample ever accepted the step publishes
    :meth:`~guidance_node.target_los.TargetLOSGuidance.without_target` with the zero-thrust status.
    """

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = TargetLOSConfig.from_parameters(p)
        self.guidance = TargetLOSGuidance(self.config)
        self.monitor = TargetMonitor(TargetMonitorConfig.from_parameters(p))
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames)),
                       "target": Port(target_channel(frames), soft=True, grace_s=float(p["target.lockstep_grace"]),
                                      source_node=str(p["target.source_node"]))}
        self.outputs = {"errors": errors_channel(), "funnel": funnel_channel(), "transformed": transformed_channel()}
        self.last_output: GuidanceOutput | None = None
        self.last_status = -1
        self.target_late = False          # the last step went on without its target sample (lock-step)
        self.late_steps = 0
        self.target_silent: bool | None = None   # None until a step found the source silent
        self._events: list[tuple[str, str]] = []
        self._rejected: list[tuple[str, str]] = []
        self._widened_channels: set[str] = set()

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        arrived: SoftSamples = inputs["target"]
        late = arrived.late
        if late:
            self.late_steps += 1
        if arrived.silent:
            self.target_silent = True
        elif self.target_silent:
            self.target_silent = False
        checkpoint = Checkpoint(self.monitor, TargetMonitor.STATE)     # a refused step takes no sample
        for sample_ns, (position, velocity) in arrived.samples:
            try:
                self.monitor.offer(sample_ns, position, velocity)
            except MessageRejected as exc:
                self._rejected.append((T.TARGET_ODOM, str(exc)))
        tracked = self.monitor.target_at(stamp_ns)
        state = inputs["odom"]
        if tracked is None:
            out, status = self.guidance.without_target(stamp_ns), TARGET_ZERO_THRUST
        else:
            with checkpoint:
                out = self.guidance.step(stamp_ns, eta=state[0:5], nu=state[5:10], target_position=tracked.position,
                                         target_velocity=tracked.velocity)
            status = tracked.status
        los = out.los
        values7 = (*los.channels, los.x_e, los.y_e, los.z_e)
        rates7 = (*los.channel_rates, los.x_e_dot, los.y_e_dot, los.z_e_dot)
        checkpoint.keep_if_finite(f"guidance output at {stamp_ns} ns", values7, rates7, out.eps, out.eps_dot,
                                  out.zeta, out.zeta_dot)
        if status != self.last_status:
            level = "error" if status == TARGET_ZERO_THRUST else "warn" if status == TARGET_HOLD else "info"
            self._events.append((level, f"target status {status} ({STATUS_TEXT[status]}; 0 tracking, 1 holding "
                                        f"station, 2 zero thrust) at {stamp_ns} ns"))
        self.target_late, self.last_status = late, status
        self.last_output = out
        self._log_widening(stamp_ns, out.widening)
        return {"errors": (values7, rates7), "funnel": (out.lower, out.upper, out.lower_rate, out.upper_rate),
                "transformed": (out.eps, out.eps_dot, out.zeta, out.zeta_dot, status)}

    def _log_widening(self, stamp_ns: int, factors: tuple[float, ...]) -> None:
        for name, factor in zip(CHANNELS, factors):
            if factor > 1.0 and name not in self._widened_channels:
                self._widened_channels.add(name)
                self._events.append(("warn", f"funnel of {name} widened x{factor:.3g} at {stamp_ns} ns: the error "
                                             "reached its bound (infeasible for the actuators)"))

    def _widening(self) -> tuple[float, ...]:
        return self.last_output.widening if self.last_output is not None else (1.0,) * len(CHANNELS)

    def flags(self) -> Mapping[str, str]:
        out = {"target_status": str(self.last_status), "target_jumps": str(self.monitor.jumps),
               "funnel_violation_steps": str(self.guidance.violation_count)}
        if self.late_steps:
            out["late_target_steps"] = str(self.late_steps)
        if self.target_silent is not None:
            out["target_silent"] = "true" if self.target_silent else "false"
        widening = self.guidance.widening
        if widening is not None and any(wd.steps for wd in widening):
            out["funnel_widened_steps"] = str(sum(wd.steps for wd in widening))
            out["funnel_widening"] = " ".join(f"{n}={f:.4g}" for n, f in zip(CHANNELS, self._widening()))
            out["funnel_widening_peak"] = " ".join(f"{n}={wd.peak:.4g}" for n, wd in zip(CHANNELS, widening))
        return out

    def condition(self) -> tuple[str, str] | None:
        """ERROR in zero thrust, WARN while the target is held or late or a funnel is widened (with the factor)."""
        if self.last_status == TARGET_ZERO_THRUST:
            return "error", "no valid target for too long: zero thrust"
        if self.last_status == TARGET_HOLD:
            return "warn", "target lost or jumped: holding station"
        if self.target_late:
            return "warn", "target/odom late: held target"
        widened = [f"{n} x{f:.3g}" for n, f in zip(CHANNELS, self._widening()) if f > _WIDENED]
        if widened:
            return "warn", f"funnel widened (infeasible for the actuators): {', '.join(widened)}"
        return None

    def events(self) -> list[tuple[str, str]]:
        events, self._events = self._events, []
        return events

    def rejections(self) -> list[tuple[str, str]]:
        rejected, self._rejected = self._rejected, []
        return rejected


def _the_wrench(wrench: Any) -> Any:
    """The (T_u, T_w, T_q, T_r) of a controller output: the output itself."""
    return wrench


class ControllerComponent(Component):
    """The law of ``method`` (module docstring); the peak |pitch| seen on ``odom`` is watched."""

    def __init__(self, p: Mapping[str, Any]) -> None:
        frames = FrameIds.from_parameters(p)
        self.method = str(p["method"])
        spec = law_spec(self.method)
        self.law = spec.core_class(spec.config_class.from_parameters(p, _model(p)))
        self.pitch_warning = math.radians(p["pitch_warning"])
        self.peak_pitch = 0.0
        self.inputs = {"odom": Port(state5_channel(odometry_topic(p), frames)), "errors": Port(errors_channel()),
                       "transformed": Port(transformed_channel())}
        self.outputs = {"wrench": wrench4_channel(T.WRENCH_COMMAND, frames)}
        self.actuators = ActuatorLimits.symmetric("wrench", ("T_u", "T_w", "T_q", "T_r"), (p["max_wrench"],) * 4,
                                                  _the_wrench)
        self._chatter_events = 0
        self.last_output: PNTSMCOutput | None = None
        self._warned = False
        self._events: list[tuple[str, str]] = []

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        state = inputs["odom"]
        los, los_rate = inputs["errors"]
        eps, eps_dot, zeta, zeta_dot, status = inputs["transformed"]
        out = controller_step(self.law, stamp_ns, zero_thrust=status == TARGET_ZERO_THRUST, eta=state[0:5],
                              nu=state[5:10], los=los, los_rate=los_rate, eps=eps, eps_dot=eps_dot, zeta=zeta,
                              zeta_dot=zeta_dot)
        check_finite(out.wrench, "wrench")
        self.peak_pitch = max(self.peak_pitch, abs(state[3]))
        if self.peak_pitch > self.pitch_warning and not self._warned:
            self._events.append(("warn", f"pitch reached {math.degrees(self.peak_pitch):.1f} deg "
                                         f"(> {math.degrees(self.pitch_warning):g} deg): pitch is unregulated in "
                                         "seed 001 and the kinematics are singular at 90 deg"))
            self._warned = True
        if self.law.envelope_active and self.law.envelope_steps == 1:
            self._events.append(("warn", f"pitch envelope bounds the pitch torque at {stamp_ns} ns "
                                         f"(pitch {math.degrees(state[3]):.1f} deg)"))
        if self.law.chatter_events != self._chatter_events:
            self._chatter_events = self.law.chatter_events
            self._events.append(("warn", f"command chattering between its limits at {stamp_ns} ns: the sampled loop "
                                         f"gain of {self._limited_channels()} is limited"))
        self.last_output = out
        return {"wrench": out.wrench}

    def _limited_channels(self) -> str:
        return " ".join(name for name, on in zip(CHANNELS, self.law.limited) if on) or "none"

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        return {"wrench": _ZERO4}

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.method}
        if self.last_output is not None:
            out["wrench"] = " ".join(f"{v:.6g}" for v in self.last_output.wrench)
            out["saturated"] = str(self.last_output.saturated).lower()
            out["peak_pitch_deg"] = f"{math.degrees(self.peak_pitch):.2f}"
        if self.law.envelope_steps:
            out["pitch_envelope_steps"] = str(self.law.envelope_steps)
        if self.law.chatter_events:
            out["chatter_events"] = str(self.law.chatter_events)
            out["sampled_gain_steps"] = str(self.law.limited_steps)
        if self.law.held_steps:
            out["rbf_held_steps"] = str(self.law.held_steps)
        return out

    def condition(self) -> tuple[str, str] | None:
        """WARN while the pitch envelope bounds the pitch torque, or once the peak |pitch| is above
        ``pitch_warning`` (the peak itself is the flag ``peak_pitch_deg``)."""
        envelope = self.law.config.envelope
        if envelope is not None and self.law.envelope_active:
            return "warn", (f"pitch at its envelope ({math.degrees(envelope.limit):g} deg): pitch torque bounded, "
                            f"peak pitch {math.degrees(self.peak_pitch):.1f} deg")
        if self.peak_pitch > self.pitch_warning:
            return "warn", f"peak pitch above {math.degrees(self.pitch_warning):g} deg (pitch is unregulated)"
        return None

    def events(self) -> list[tuple[str, str]]:
        events, self._events = self._events, []
        return events


def check_scenario(scenario: Any) -> None:
    """The rule across sections: the controller's method and the guidance's error transform match (TSMC
    runs on raw errors, ``error_transform: none``; PNTSMC and PTSMC on ``prescribed``)."""
    method = str(scenario.parameters("controller").get("method", "pntsmc"))
    transform = str(scenario.parameters("guidance").get("error_transform", "prescribed"))
    if bool(law_spec(method).config_class.RAW_ERRORS) != (transform == "none"):
        msg = (f"controller method '{method}' and guidance error_transform '{transform}' do not match "
               "(tsmc runs on raw errors: 'none'; pntsmc and ptsmc on 'prescribed')")
        raise ParameterError(msg)


def _fixed(*specs: ParameterSpec) -> Any:
    return lambda values: specs


def _controller_parameters(values: Mapping[str, Any]) -> tuple[ParameterSpec, ...]:
    return (*CONTROLLER_PARAMETERS, *law_spec(str(values.get("method", "pntsmc"))).parameters)


PLANT = Role("plant", "plant", _fixed(*PLANT_PARAMETERS), Target5PlantComponent)
TARGET = Role("reference", "target", _fixed(*TARGET_PARAMETERS), TargetComponent)
GUIDANCE = Role("guidance", "guidance", _fixed(*GUIDANCE_PARAMETERS, *MONITOR_PARAMETERS, *FEED_PARAMETERS),
                GuidanceComponent)
CONTROLLER = Role("controller", "controller", _controller_parameters, ControllerComponent)
