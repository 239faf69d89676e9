"""In-process closed loop of the seed 000 arm: plant + reference + controller at 1 kHz, no DDS.

Each core does its per-sample computation in one call, in the order a lock-step ROS run has
(SPEC 4): the plant's state at t_k goes out as ``joint_states`` (sensor_msgs/JointState CDR bytes,
:mod:`marine_msgs_py.arm6_messages`) and is read back by the reference generator (which only
validates it and samples at its stamp) and by the controller; the reference goes out as
``joint_reference`` (acceleration in ``effort``) and the controller's torque as ``joint_commands``,
which the plant reads back, clips and holds over [t_k, t_k+1).  Every hop goes through the same
encoders and decoders the nodes use, so a lock-step multi-process run gives the same numbers bit
for bit (tests/test_arm6_lockstep.py).

    python -m marine_tools.arm6_loop arm6_step [--duration 3] [--plots DIR]
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from controller_nodes.arm6_laws import make_law
from guidance_node.arm6_reference import Arm6Reference, Arm6ReferenceConfig
from marine_msgs_py.arm6_messages import (
    joint_command_from_message,
    joint_command_message,
    joint_reference_from_message,
    joint_reference_message,
    joint_states_from_message,
    joint_states_message,
)
from marine_msgs_py.cdr import decode
from marine_tools import scenario as scenario_file
from marine_vehicles.arm6.plant import Arm6Plant, Arm6PlantConfig

__all__ = ["Arm6Run", "load_sections", "main", "run_loop", "run_scenario", "sections_of", "through_cdr"]

_JOINT_STATE = "sensor_msgs/msg/JointState"

def through_cdr(data: bytes) -> Any:
    """What a node reads of JointState CDR bytes a node published (the decoder the nodes use)."""
    return decode(_JOINT_STATE, data)


def load_sections(name: str | Path) -> dict[str, dict[str, Any]]:
    """Scenario (name or file) -> ``{section: {dotted.name: value}}`` (the loader refuses unknown names)."""
    return sections_of(scenario_file.load_scenario(name))


def sections_of(scenario: scenario_file.Scenario) -> dict[str, dict[str, Any]]:
    """The flat parameters of every node section of a loaded scenario."""
    return {s: scenario.parameters(s) for s in scenario.sections if s not in ("/**", "scenario")}


@dataclass
class Arm6Run:
    """Samples of one run, one row per control step t_k (arrays (n,) or (n, 6))."""

    method: str
    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    q_d: np.ndarray
    qdot_d: np.ndarray
    torque: np.ndarray            # published command at t_k (already clipped by the law)
    applied: np.ndarray           # what the plant applied over [t_k, t_k+1)
    disturbance: np.ndarray       # d(t_k)
    ee: np.ndarray                # (n, 3) tool position
    ee_desired: np.ndarray        # (n, 3)
    lower: np.ndarray | None      # funnel b_L (FT-PP-SMC-IS only)
    upper: np.ndarray | None
    zeta: np.ndarray | None
    torque_limit: np.ndarray
    unreachable: int = 0
    step_ns: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def error(self) -> np.ndarray:
        """e = q - q_d, wrapped."""
        return (self.q - self.q_d + np.pi) % (2.0 * np.pi) - np.pi


def run_loop(sections: Mapping[str, Mapping[str, Any]], *, duration: float | None = None) -> Arm6Run:
    """Run the scenario sections in process; ``duration`` (s) overrides the plant's."""
    plant_params = dict(sections.get("plant", {}))
    if duration is not None:
        plant_params["duration"] = duration
    plant = Arm6Plant(Arm6PlantConfig.from_parameters(plant_params))
    reference = Arm6Reference(Arm6ReferenceConfig.from_parameters(sections.get("guidance", {})))
    control = sections.get("controller", {})
    method = str(control.get("method", "ftppsmc_is"))
    law = make_law(method, control)
    n = plant.config.duration_ns // plant.config.control_period_ns + 1
    rec: dict[str, list[Any]] = {k: [] for k in ("t", "q", "qdot", "q_d", "qdot_d", "torque", "applied", "dist",
                                                  "ee", "ee_d", "lower", "upper", "zeta")}
    clocks = {k: np.zeros(n, dtype=np.int64) for k in ("plant", "reference", "controller")}
    perf = time.perf_counter_ns
    applied = np.zeros(6)
    k = 0
    while True:
        stamp = plant.time_ns
        states = joint_states_message(stamp, plant.position.tolist(), plant.velocity.tolist(), applied.tolist(),
                                      serialized=True)
        # reference node: validates joint_states, samples at its stamp
        joint_states_from_message(through_cdr(states))
        c0 = perf()
        sample = reference.step(stamp)
        c1 = perf()
        ref_bytes = joint_reference_message(stamp, sample.position, sample.velocity, sample.acceleration,
                                            serialized=True)
        # controller node: joint_states + joint_reference of t_k
        q, qdot = joint_states_from_message(through_cdr(states))
        q_d, qdot_d, qddot_d = joint_reference_from_message(through_cdr(ref_bytes))
        c2 = perf()
        out = law.step(stamp, position=q, velocity=qdot, reference_position=q_d, reference_velocity=qdot_d,
                       reference_acceleration=qddot_d)
        c3 = perf()
        command = joint_command_message(stamp, out.torque, serialized=True)
        rec["t"].append(stamp * 1e-9)
        rec["q"].append(q)
        rec["qdot"].append(qdot)
        rec["q_d"].append(q_d)
        rec["qdot_d"].append(qdot_d)
        rec["torque"].append(out.torque)
        rec["dist"].append(plant.disturbance())
        rec["ee"].append(plant.tool_pose()[0])
        rec["ee_d"].append(sample.ee_position)
        rec["lower"].append(out.lower)
        rec["upper"].append(out.upper)
        rec["zeta"].append(out.auxiliary)
        clocks["reference"][k] = c1 - c0
        clocks["controller"][k] = c3 - c2
        if plant.finished:
            rec["applied"].append(np.clip(out.torque, -plant.torque_limit, plant.torque_limit))
            break
        # plant node: joint_commands stamped t_k, clipped, held over one period
        c4 = perf()
        plant.step(joint_command_from_message(through_cdr(command)))
        clocks["plant"][k] = perf() - c4
        applied = plant.applied_torque
        rec["applied"].append(applied.copy())
        k += 1
    m = k + 1
    optional = {key: (np.array(rec[key]) if rec[key][0] is not None else None) for key in ("lower", "upper", "zeta")}
    return Arm6Run(
        method=method, t=np.array(rec["t"]), q=np.array(rec["q"]), qdot=np.array(rec["qdot"]),
        q_d=np.array(rec["q_d"]), qdot_d=np.array(rec["qdot_d"]), torque=np.array(rec["torque"]),
        applied=np.array(rec["applied"]), disturbance=np.array(rec["dist"]), ee=np.array(rec["ee"]),
        ee_desired=np.array(rec["ee_d"]), torque_limit=plant.torque_limit.copy(),
        unreachable=reference.unreachable_count,
        step_ns={"plant": clocks["plant"][: max(m - 1, 1)], "reference": clocks["reference"][:m],
                 "controller": clocks["controller"][:m]},
        **optional,
    )


def run_scenario(scenario: scenario_file.Scenario, *, duration: float | None = None) -> Arm6Run:
    """The registry's in-process runner: :func:`run_loop` on a loaded scenario."""
    return run_loop(sections_of(scenario), duration=duration)


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: run one arm scenario in process, print its metrics, optionally plot."""
    from marine_tools.arm6_evaluation import evaluate_run, format_metrics, plot_run  # matplotlib only here

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="scenario file or name (arm6_step, arm6_ee_track, ..._nftsmc, ..._aftsmc)")
    parser.add_argument("--duration", type=float, default=None, help="override the run length (s)")
    parser.add_argument("--plots", type=Path, default=None, help="write PNG plots into this directory")
    args = parser.parse_args(argv)
    sections = load_sections(args.scenario)
    start = time.perf_counter()
    run = run_loop(sections, duration=args.duration)
    wall = time.perf_counter() - start
    name = Path(str(args.scenario)).stem
    print(f"{name} ({run.method}): {len(run.t)} samples to t = {run.t[-1]:.3f} s in {wall:.2f} s wall")
    print(format_metrics(evaluate_run(run)))
    if args.plots is not None:
        for path in plot_run(run, args.plots, name):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
