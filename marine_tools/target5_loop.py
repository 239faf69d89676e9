"""In-process closed loop of seed 001: plant + target + guidance + controller, chained without DDS.

Per step k, in the order of a lock-step ROS run (SPEC 4), every hop through the message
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

from controller_nodes.target5_laws import controller_step, law_spec
from guidance_node.target5_guidance import Target5Guidance, Target5GuidanceConfig
from guidance_node.target5_target_monitor import TargetMonitor, TargetMonitorConfig
from marine_msgs_py.cdr import decode
from marine_msgs_py.conversions import odometry_from_xauv_state, xauv_state_from_odometry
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
from marine_tools.scenario import load_scenario as shared_load_scenario
from marine_vehicles.target5.plant import Target5Plant, Target5PlantConfig
from marine_vehicles.target5.target import TargetPath

__all__ = ["LoopResult", "Target5Scenario", "load_scenario", "run_loop"]

ODOMETRY, JOINT_STATE, WRENCH_STAMPED = ("nav_msgs/msg/Odometry", "sensor_msgs/msg/JointState",
                                        "geometry_msgs/msg/WrenchStamped")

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
    guidance = Target5Guidance(Target5GuidanceConfig.from_parameters(guidance_params))
    monitor = TargetMonitor(TargetMonitorConfig.from_parameters(guidance_params))
    controller_params = sections.get("controller", {})
    method = str(controller_params.get("method", "pntsmc"))
    spec = law_spec(method)
    law = spec.core_class(spec.config_class.from_parameters(controller_params))

    n = int(math.ceil(plant.config.duration_ns / plant.config.control_period_ns)) + 1
    cols = {"state": 10, "target": 6, "errors": 7, "error_rates": 7, "lower": 4, "upper": 4, "eps": 4,
            "command": 4, "applied": 4, "estimate": 4, "disturbance": 5}
    rec = {k: np.zeros((n, w)) for k, w in cols.items()}
    t = np.zeros(n)
    status = np.zeros(n, dtype=np.int64)
    clocks = {k: np.zeros(n, dtype=np.int64) for k in ("plant", "guidance", "controller")}
    perf = time.perf_counter_ns
    rejected_targets = 0
    k = 0
    while True:
        stamp = plant.time_ns
        odom = decode(ODOMETRY, odometry_from_xauv_state(stamp, plant.state, serialized=True))   # plant node
        truth = plant.external_disturbance()
        sample = path.at(stamp * 1e-9)                                           # target node
        target_msg = decode(ODOMETRY,
                            target_odometry_from_ned(stamp, sample.position, sample.velocity, serialized=True))
        state = xauv_state_from_odometry(odom)                                   # guidance node
        c0 = perf()
        try:
            monitor.offer(stamp, *target_from_odometry(target_msg))
        except MessageRejected:
            rejected_targets += 1                                                # the node counts it too
        tracked = monitor.target_at(stamp)
        assert tracked is not None
        out = guidance.step(stamp, eta=state[0:5], nu=state[5:10], target_position=tracked.position,
                            target_velocity=tracked.velocity)
        c1 = perf()
        los = out.los
        errors_msg = decode(JOINT_STATE, errors_message(stamp, (*los.channels, los.x_e, los.y_e, los.z_e),
                                                       (*los.channel_rates, los.x_e_dot, los.y_e_dot, los.z_e_dot),
                                                       serialized=True))
        transformed_msg = decode(JOINT_STATE, transformed_message(stamp, out.eps, out.eps_dot, out.zeta, out.zeta_dot,
                                                                  tracked.status, serialized=True))
        state = xauv_state_from_odometry(odom)                                   # controller node
        values, rates = errors_from_message(errors_msg)
        eps, eps_dot, zeta, zeta_dot, code = transformed_from_message(transformed_msg)
        c2 = perf()
        result = controller_step(law, stamp, target_status=code, eta=state[0:5], nu=state[5:10], los=values,
                                 los_rate=rates, eps=eps, eps_dot=eps_dot, zeta=zeta, zeta_dot=zeta_dot)
        c3 = perf()
        command_msg = decode(WRENCH_STAMPED, wrench_message_from_4(stamp, result.wrench, serialized=True))
        t[k] = stamp * 1e-9
        row = {"state": plant.state, "target": (*tracked.position, *tracked.velocity), "errors": values,
               "error_rates": rates, "lower": out.lower, "upper": out.upper, "eps": eps, "command": result.wrench,
               "estimate": result.estimate, "disturbance": truth}
        for key, value in row.items():
            rec[key][k] = value
        status[k] = code
        clocks["guidance"][k] = c1 - c0
        clocks["controller"][k] = c3 - c2
        applied_command = wrench4_from_message(command_msg)                      # plant node
        if plant.finished or k == n - 1:
            rec["applied"][k] = plant.saturate(applied_command)
            break
        c4 = perf()
        plant.step(applied_command)
        clocks["plant"][k] = perf() - c4
        rec["applied"][k] = plant.applied_wrench
        k += 1
    m = k + 1
    step_ns = {name: v[:m] for name, v in clocks.items()}
    step_ns["plant"] = clocks["plant"][: max(m - 1, 1)]
    return LoopResult(scenario=scenario.name, method=method, safe_distance=guidance.config.safe_distance,
                      t=t[:m], status=status[:m], step_ns=step_ns, rejected_targets=rejected_targets,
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
