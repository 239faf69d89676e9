"""In-process closed loop of seed 001: plant + target + guidance + controller, chained without DDS.

The nodes' cores run as stages of the one chain (:mod:`marine_tools.chain`: each stage declares the
topics it reads and writes, the chain orders them).  Per step k, in the order of a lock-step ROS run
(SPEC 4), every hop through the message
conversions the nodes use (``marine_msgs_py.target5_messages``, ``conversions``) as CDR bytes
read back by :func:`marine_msgs_py.cdr.decode` (what a node's decoded subscription hands its
callback), so a multi-process run of the same scenario gives bit-identical numbers (the funnel
bounds are recorded from the core's output; they feed nothing):

1. plant: ``odom`` and ``disturbance/truth`` (eq. (46) at t_k) stamped t_k;
2. target node: ``target/odom`` at t_k (eq. (45));
3. guidance: odom + target -> :class:`~guidance_node.target5_target_monitor.TargetMonitor` ->
   :class:`~guidance_node.target5_guidance.Target5Guidance` -> ``target_tracking/errors``,
   ``target_tracking/funnel``, ``target_tracking/transformed``;
4. controller: odom + errors + transformed -> the law ``method`` names -> ``wrench/command``;
5. plant: applies the command over [t_k, t_k+1) (``wrench/applied`` stamped t_k) and integrates.

``LoopResult.step_ns`` holds the wall time of each core alone (the law's ``step``, the target monitor
+ guidance core, the plant's integration), not of the message conversions around it.

The default control period is 0.01 s; the valid range is up to 0.01 s (SPEC 8.3b: at 0.015-0.02 s
the yaw thrust goes bang-bang and tracking is lost): the plant refuses a longer period unless its
``allow_long_control_period`` is set (``allow_long_period=True`` here; the test that shows the failure).
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from controller_nodes.contracts import Target5ControlOutput
from controller_nodes.target5_laws import controller_step, law_spec
from controller_nodes.target5_pntsmc import Target5Law
from guidance_node.target5_guidance import GuidanceOutput, Target5Guidance, Target5GuidanceConfig
from guidance_node.target5_target_monitor import TargetEstimate, TargetMonitor, TargetMonitorConfig
from marine_msgs_py import topics as T
from marine_msgs_py.cdr import decode
from marine_msgs_py.conversions import odometry_from_state5, state5_from_odometry
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.target5_messages import (
    errors_from_message,
    errors_message,
    target_from_odometry,
    target_odometry_from_ned,
    transformed_from_message,
    transformed_message,
    wrench4_from_message,
    wrench_message_from_4,
)
from marine_msgs_py.target5_topics import TARGET_ERRORS, TARGET_TRANSFORMED
from marine_tools.chain import Bus, Chain, ClockedPlantStage, StageTimes
from marine_tools.scenario import load_scenario as shared_load_scenario
from marine_vehicles.target5.plant import Target5Plant, Target5PlantConfig
from marine_vehicles.target5.target import TargetPath

__all__ = ["LoopResult", "Target5Scenario", "load_scenario", "run_loop"]

ODOMETRY, JOINT_STATE, WRENCH_STAMPED = ("nav_msgs/msg/Odometry", "sensor_msgs/msg/JointState",
                                        "geometry_msgs/msg/WrenchStamped")


class PlantStage(ClockedPlantStage[Target5Plant]):
    """``target5_plant``: ``odom`` (its CDR bytes decoded, as a node receives them) and
    ``disturbance/truth`` (eq. (46) at t_k) at t_k; applies ``wrench/command`` over [t_k, t_k+1) and then
    publishes what it applied (``wrench/applied``, after the +-6000 limit)."""

    outputs = (T.ODOM, T.DISTURBANCE_TRUTH, T.WRENCH_APPLIED)
    inputs = (T.WRENCH_COMMAND,)

    def __init__(self, plant: Target5Plant, times: StageTimes) -> None:
        super().__init__(plant)
        self.times = times

    def publish(self, bus: Bus) -> None:
        plant = self.plant
        bus[T.ODOM] = decode(ODOMETRY, odometry_from_state5(plant.time_ns, plant.state, serialized=True))
        bus[T.DISTURBANCE_TRUTH] = plant.external_disturbance()

    def apply(self, bus: Bus) -> None:
        command = wrench4_from_message(bus[T.WRENCH_COMMAND])
        t0 = time.perf_counter_ns()
        self.plant.step(command)
        self.times.add(self.name, time.perf_counter_ns() - t0)
        bus[T.WRENCH_APPLIED] = self.plant.applied_wrench


class TargetStage:
    """``target5_target``: eq. (45) at the odom stamp t_k as ``target/odom``."""

    name = "target"
    inputs = (T.ODOM,)
    held_inputs = ()
    outputs = (T.TARGET_ODOM,)

    def __init__(self, path: TargetPath) -> None:
        self.path = path

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        sample = self.path.at(stamp_ns * 1e-9)
        bus[T.TARGET_ODOM] = decode(ODOMETRY, target_odometry_from_ned(stamp_ns, sample.position, sample.velocity,
                                                                        serialized=True))


class GuidanceStage:
    """``target5_guidance``: odom + target -> monitor -> LOS errors and transform -> ``target_tracking/errors``
    and ``target_tracking/transformed`` (the funnel bounds are kept for the record: they feed nothing)."""

    name = "guidance"
    inputs = (T.ODOM, T.TARGET_ODOM)
    held_inputs = ()
    outputs = (TARGET_ERRORS, TARGET_TRANSFORMED)

    def __init__(self, guidance: Target5Guidance, monitor: TargetMonitor, times: StageTimes) -> None:
        self.guidance = guidance
        self.monitor = monitor
        self.times = times
        self.rejected_targets = 0       # target samples the monitor refused (jumps, stale stamps)
        self.tracked: TargetEstimate | None = None
        self.output: GuidanceOutput | None = None

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        state = state5_from_odometry(bus[T.ODOM])
        t0 = time.perf_counter_ns()
        try:
            self.monitor.offer(stamp_ns, *target_from_odometry(bus[T.TARGET_ODOM]))
        except MessageRejected:
            self.rejected_targets += 1                                           # the node counts it too
        tracked = self.monitor.target_at(stamp_ns)
        assert tracked is not None
        out = self.guidance.step(stamp_ns, eta=state[0:5], nu=state[5:10], target_position=tracked.position,
                                 target_velocity=tracked.velocity)
        self.times.add(self.name, time.perf_counter_ns() - t0)
        los = out.los
        bus[TARGET_ERRORS] = decode(JOINT_STATE, errors_message(
            stamp_ns, (*los.channels, los.x_e, los.y_e, los.z_e),
            (*los.channel_rates, los.x_e_dot, los.y_e_dot, los.z_e_dot), serialized=True))
        bus[TARGET_TRANSFORMED] = decode(JOINT_STATE, transformed_message(
            stamp_ns, out.eps, out.eps_dot, out.zeta, out.zeta_dot, tracked.status, serialized=True))
        self.tracked, self.output = tracked, out


class ControllerStage:
    """``target5_controller``: odom + errors + transformed -> the law ``method`` names -> ``wrench/command``."""

    name = "controller"
    inputs = (T.ODOM, TARGET_ERRORS, TARGET_TRANSFORMED)
    held_inputs = ()
    outputs = (T.WRENCH_COMMAND,)

    def __init__(self, law: Target5Law, times: StageTimes) -> None:
        self.law = law
        self.times = times
        self.result: Target5ControlOutput | None = None

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        state = state5_from_odometry(bus[T.ODOM])
        values, rates = errors_from_message(bus[TARGET_ERRORS])
        eps, eps_dot, zeta, zeta_dot, code = transformed_from_message(bus[TARGET_TRANSFORMED])
        t0 = time.perf_counter_ns()
        result = controller_step(self.law, stamp_ns, target_status=code, eta=state[0:5], nu=state[5:10], los=values,
                                 los_rate=rates, eps=eps, eps_dot=eps_dot, zeta=zeta, zeta_dot=zeta_dot)
        self.times.add(self.name, time.perf_counter_ns() - t0)
        bus[T.WRENCH_COMMAND] = decode(WRENCH_STAMPED, wrench_message_from_4(stamp_ns, result.wrench,
                                                                            serialized=True))
        self.result = result


@dataclass(frozen=True)
class Target5Scenario:
    """A parsed scenario: name, per-node flat parameters, executables."""

    name: str
    description: str
    executables: tuple[str, ...]
    sections: Mapping[str, Mapping[str, Any]]

    @property
    def method(self) -> str:
        """The controller's law."""
        return str(self.sections.get("controller", {}).get("method", "pntsmc"))


def load_scenario(path: str | Path) -> Target5Scenario:
    """Load a scenario by name (``target_tracking``) or file: the shared loader (vehicle, executables, every
    section against what its node declares), then the seed 001 rule that the controller's method and the
    guidance's error transform match."""
    scenario = shared_load_scenario(path)
    if scenario.vehicle != "target5":
        msg = f"scenario {scenario.path}: vehicle {scenario.vehicle!r} is not 'target5'"
        raise ParameterError(msg)
    sections = {k: scenario.parameters(k) for k in scenario.sections if k not in ("scenario", "/**")}
    method = str(sections.get("controller", {}).get("method", "pntsmc"))
    transform = str(sections.get("guidance", {}).get("error_transform", "prescribed"))
    if law_spec(method).raw_errors != (transform == "none"):
        msg = (f"scenario {scenario.path}: controller method '{method}' and guidance error_transform '{transform}' "
               "do not match (tsmc runs on raw errors: 'none'; pntsmc and ptsmc on 'prescribed')")
        raise ParameterError(msg)
    meta = scenario.sections.get("scenario", {})
    return Target5Scenario(scenario.name, str(meta.get("description", "")), scenario.executables, sections)


@dataclass
class LoopResult:
    """Recorded samples of one run (one row per control step t_k), what the bag of a ROS run holds."""

    scenario: str
    method: str
    safe_distance: float
    t: np.ndarray               # (n,) s
    state: np.ndarray           # (n, 10) plant state at t_k (what odom carries)
    target: np.ndarray          # (n, 6) target position and velocity (NED) the guidance tracked
    errors: np.ndarray          # (n, 7) delta beta alpha Z_e x_e y_e z_e
    error_rates: np.ndarray     # (n, 7)
    lower: np.ndarray           # (n, 4) funnel bounds
    upper: np.ndarray           # (n, 4)
    eps: np.ndarray             # (n, 4) transformed errors
    status: np.ndarray          # (n,) target status code
    command: np.ndarray         # (n, 4) wrench/command (X Z M N) at t_k
    applied: np.ndarray         # (n, 4) wrench/applied over [t_k, t_k+1) (last row: the command, never applied)
    estimate: np.ndarray        # (n, 4) RBF Delta_hat (u q r w)
    disturbance: np.ndarray     # (n, 5) tau_ex(t_k) of eq. (46)
    rejected_targets: int = 0   # target samples the monitor refused (jumps, stale stamps)
    step_ns: dict[str, np.ndarray] = field(default_factory=dict)


def run_loop(scenario: Target5Scenario, *, duration: float | None = None,
             overrides: Mapping[str, Mapping[str, Any]] | None = None, allow_long_period: bool = False) -> LoopResult:
    """Run the scenario in process; ``duration`` (s) and per-section ``overrides`` change it."""
    sections = {k: dict(v) for k, v in scenario.sections.items()}
    for node, params in (overrides or {}).items():
        sections.setdefault(node, {}).update(params)
    if duration is not None:
        sections.setdefault("plant", {})["duration"] = duration
    if allow_long_period:
        sections.setdefault("plant", {})["allow_long_control_period"] = True
    plant = Target5Plant(Target5PlantConfig.from_parameters(sections.get("plant", {})))
    path = TargetPath.from_parameters(sections.get("target", {}))
    guidance_params = sections.get("guidance", {})
    controller_params = sections.get("controller", {})
    method = str(controller_params.get("method", "pntsmc"))
    spec = law_spec(method)
    times = StageTimes()
    guidance = GuidanceStage(Target5Guidance(Target5GuidanceConfig.from_parameters(guidance_params)),
                             TargetMonitor(TargetMonitorConfig.from_parameters(guidance_params)), times)
    controller = ControllerStage(spec.core_class(spec.config_class.from_parameters(controller_params)), times)
    chain = Chain(PlantStage(plant, times), [TargetStage(path), guidance, controller])

    n = int(math.ceil(plant.config.duration_ns / plant.config.control_period_ns)) + 1
    cols = {"state": 10, "target": 6, "errors": 7, "error_rates": 7, "lower": 4, "upper": 4, "eps": 4,
            "command": 4, "applied": 4, "estimate": 4, "disturbance": 5}
    rec = {k: np.zeros((n, w)) for k, w in cols.items()}
    t = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    k = 0
    while True:
        state = plant.state
        bus = chain.compute()
        tracked, out, result = guidance.tracked, guidance.output, controller.result
        assert tracked is not None and out is not None and result is not None
        values, rates = errors_from_message(bus[TARGET_ERRORS])
        eps, _, _, _, code = transformed_from_message(bus[TARGET_TRANSFORMED])
        t[k] = plant.time_ns * 1e-9
        row = {"state": state, "target": (*tracked.position, *tracked.velocity), "errors": values,
               "error_rates": rates, "lower": out.lower, "upper": out.upper, "eps": eps, "command": result.wrench,
               "estimate": result.estimate, "disturbance": bus[T.DISTURBANCE_TRUTH]}
        for key, value in row.items():
            rec[key][k] = value
        status[k] = code
        if plant.finished or k == n - 1:
            rec["applied"][k] = plant.saturate(wrench4_from_message(bus[T.WRENCH_COMMAND]))
            break
        chain.apply()
        rec["applied"][k] = bus[T.WRENCH_APPLIED]
        k += 1
    m = k + 1
    step_ns = {name: np.asarray(v[:m], dtype=np.int64) for name, v in times.per_stage.items()}
    step_ns["plant"] = step_ns.get("plant", np.zeros(1, dtype=np.int64))[: max(m - 1, 1)]
    return LoopResult(scenario=scenario.name, method=method, safe_distance=guidance.guidance.config.safe_distance,
                      t=t[:m], status=status[:m], step_ns=step_ns, rejected_targets=guidance.rejected_targets,
                      **{key: v[:m] for key, v in rec.items()})


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: run one seed 001 scenario in process and print its evaluation."""
    from marine_tools.target5_evaluation import evaluate, format_report, record_from_loop

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="target_tracking, target_tracking_ptsmc, target_tracking_tsmc or a file")
    parser.add_argument("--duration", type=float, default=None, help="override the run length (s)")
    args = parser.parse_args(argv)
    result = run_loop(load_scenario(args.scenario), duration=args.duration)
    print(format_report([evaluate(record_from_loop(result))]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
