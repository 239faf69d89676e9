"""In-process closed loop of the seed 000 arm: plant + reference + controller at 1 kHz, no DDS.

The nodes' cores run on the one chain of :mod:`marine_tools.chain` (stages below), in the order a
lock-step ROS run has (SPEC 4): the plant's state at t_k goes out as ``joint_states`` and is read
by the reference generator (which only validates it and samples at its stamp) and by the
controller; the reference goes out as ``joint_reference`` (acceleration in ``effort``) and the
controller's torque as ``joint_commands``, which the plant reads, clips and holds over [t_k, t_k+1).
The bus carries what each reading node gets from those sensor_msgs/JointState messages, through the
``*_as_read`` conversions of :mod:`marine_msgs_py.arm6_messages` (the readers' values and checks
without building messages, bit for bit: tests/test_conversions_as_read.py), so a lock-step multi-process
run gives the same numbers bit for bit (tests/test_arm6_lockstep.py).  The per-step wall times
(:attr:`Arm6Run.step_ns`) are the chain's: each stage with its message conversions.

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
from marine_msgs_py import topics as T
from marine_msgs_py.arm6_messages import joint_command_as_read, joint_reference_as_read, joint_states_as_read
from marine_tools import scenario as scenario_file
from marine_tools.chain import Bus, Chain, ClockedPlantStage, StageTimes
from marine_vehicles.arm6.plant import Arm6Plant, Arm6PlantConfig

__all__ = ["Arm6Run", "load_sections", "main", "run_loop", "run_scenario", "sections_of"]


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


class PlantStage(ClockedPlantStage[Arm6Plant]):
    """``arm6_plant``: ``joint_states`` at t_k (effort: the torque applied over [t_k-1, t_k)) as the
    nodes read it, (q, qdot); applies ``joint_commands`` (clipped to the limits) over [t_k, t_k+1)."""

    outputs = (T.JOINT_STATES,)
    inputs = (T.JOINT_COMMANDS,)

    def publish(self, bus: Bus) -> None:
        plant = self.plant
        bus[T.JOINT_STATES] = joint_states_as_read(plant.position.tolist(), plant.velocity.tolist(),
                                                   plant.applied_torque.tolist())

    def apply(self, bus: Bus) -> None:
        self.plant.step(bus[T.JOINT_COMMANDS])


class ReferenceStage:
    """``arm6_reference``: takes ``joint_states`` (checked as read) and publishes the sample at its stamp."""

    name = "reference"
    inputs = (T.JOINT_STATES,)
    held_inputs = ()
    outputs = (T.JOINT_REFERENCE,)

    def __init__(self, reference: Arm6Reference) -> None:
        self.reference = reference
        self.sample: Any = None

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        sample = self.sample = self.reference.step(stamp_ns)
        bus[T.JOINT_REFERENCE] = joint_reference_as_read(sample.position, sample.velocity, sample.acceleration)


class ControllerStage:
    """``arm6_controller``: the law of ``method`` on ``joint_states`` and ``joint_reference`` of t_k."""

    name = "controller"
    inputs = (T.JOINT_STATES, T.JOINT_REFERENCE)
    held_inputs = ()
    outputs = (T.JOINT_COMMANDS,)

    def __init__(self, law: Any) -> None:
        self.law = law
        self.output: Any = None
        self.seen: tuple[Any, ...] = ()          # (q, qdot, q_d, qdot_d) as the node parsed them

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        q, qdot = bus[T.JOINT_STATES]
        q_d, qdot_d, qddot_d = bus[T.JOINT_REFERENCE]
        self.seen = (q, qdot, q_d, qdot_d)
        out = self.output = self.law.step(stamp_ns, position=q, velocity=qdot, reference_position=q_d,
                                          reference_velocity=qdot_d, reference_acceleration=qddot_d)
        bus[T.JOINT_COMMANDS] = joint_command_as_read(out.torque)


def run_loop(sections: Mapping[str, Mapping[str, Any]], *, duration: float | None = None) -> Arm6Run:
    """Run the scenario sections in process on the one chain; ``duration`` (s) overrides the plant's."""
    plant_params = dict(sections.get("plant", {}))
    if duration is not None:
        plant_params["duration"] = duration
    plant = Arm6Plant(Arm6PlantConfig.from_parameters(plant_params))
    reference = ReferenceStage(Arm6Reference(Arm6ReferenceConfig.from_parameters(sections.get("guidance", {}))))
    control = sections.get("controller", {})
    method = str(control.get("method", "ftppsmc_is"))
    controller = ControllerStage(make_law(method, control))
    times = StageTimes()
    chain = Chain(PlantStage(plant), [reference, controller], times=times)
    rec: dict[str, list[Any]] = {k: [] for k in ("t", "q", "qdot", "q_d", "qdot_d", "torque", "applied", "dist",
                                                  "ee", "ee_d", "lower", "upper", "zeta")}
    while True:
        bus = chain.compute()
        out, sample = controller.output, reference.sample
        q, qdot, q_d, qdot_d = controller.seen
        rec["t"].append(plant.time_ns * 1e-9)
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
        if plant.finished:
            rec["applied"].append(np.clip(bus[T.JOINT_COMMANDS], -plant.torque_limit,
                                          plant.torque_limit))
            break
        chain.apply()
        rec["applied"].append(plant.applied_torque.copy())
    optional = {key: (np.array(rec[key]) if rec[key][0] is not None else None) for key in ("lower", "upper", "zeta")}
    return Arm6Run(
        method=method, t=np.array(rec["t"]), q=np.array(rec["q"]), qdot=np.array(rec["qdot"]),
        q_d=np.array(rec["q_d"]), qdot_d=np.array(rec["qdot_d"]), torque=np.array(rec["torque"]),
        applied=np.array(rec["applied"]), disturbance=np.array(rec["dist"]), ee=np.array(rec["ee"]),
        ee_desired=np.array(rec["ee_d"]), torque_limit=plant.torque_limit.copy(),
        unreachable=reference.reference.unreachable_count,
        step_ns={name: np.asarray(v, dtype=np.int64) for name, v in times.per_stage.items()},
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
