"""In-process closed loop of seed 002: plant + reference + FTEDOs + guidance + FTTSMC + allocator.

The same core objects the nodes wrap, as stages of the one chain (:mod:`marine_tools.chain`: each
stage declares the topics it reads and writes, the chain orders them), without DDS (SPEC 4,
in-process mode), in the order
and with the arithmetic of the lock-step ROS run, so both give the same trajectories
(``tests/test_xauv_lockstep.py`` compares them: bit-exact):

per control step k (stamp t_k, integer ns)

1. plant publishes ``odom`` (t_k) and ``actuators/applied`` (fins at t_k, thrust held over the
   last period).  The state every other core sees is what the nodes read from the plant's
   odometry, :func:`~marine_msgs_py.conversions.state5_as_read`: the arithmetic of
   ``state5_from_odometry(odometry_from_state5(t_k, state))`` (theta and psi through the
   ENU quaternion: not bit-exact, so it is really done) without building and decoding the message
   (``tests/test_conversions_as_read.py`` checks it against the CDR round trip bit for bit);
2. guidance node samples the reference at ``seconds_from_ns(t_k)``;
3. observer: ``XAUVObserver.step(t_k, state, fins, thrust)`` -> ``disturbance/estimate`` (forces
   inertia * D) and ``disturbance/kinematic_estimate`` (D_alpha, D_beta); only when the scenario
   starts ``controller_nodes/xauv_observer`` (without it the guidance and the law must have their
   estimate switches off, and read zeros, as their nodes then do);
4. guidance: ``XAUVGuidance.step(t_k, state, reference, D_alpha, D_beta)`` -> ``guidance/command``
   (u_d, q_d, r_d) and the command derivatives (a second message), and ``reference``;
5. controller: the law of ``controller.method`` (:data:`controller_nodes.xauv_laws.XAUV_LAWS`)
   ``.step(t_k, state, command, rates, forces)`` -> ``wrench/command``;
6. allocator: ``XAUVAllocator.allocate(t_k, tau_q, tau_r, u, |p - p_d|)`` -> ``actuators/command``
   (fins, thrust passed through or clipped to the propeller limit); p_d is the ``reference``
   message's position, which the
   allocator node gets through ``ned_from_reference`` (an ENU/NED swap: exact), so
   ``position_error_norm`` of the guidance errors is the same number;
7. plant steps to t_{k+1}.

Messages other than Odometry are not built here: their conversions (TwistStamped, WrenchStamped,
Vector3Stamped, JointState, and the position of ``reference``) only swap axes or flip signs
between NED/FRD and ENU/FLU and store float64, which is exact (``tests/test_xauv_loop.py`` checks
this on the real conversion functions), while the force <-> acceleration conversion of the
estimate is arithmetic that both runs do in the same cores.

Every core is configured from its own scenario section only, as its node is: the allocator's
``initial_fins`` and ``control_period`` are not copied from the plant section (its node cannot see
that section) but checked against it.

``python -m marine_tools.xauv_loop scenarios/xauv_case2.yaml`` runs a scenario and prints the
steady-state MAE of the tracking errors and the observer errors.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from allocator_node.xauv_allocation import XAUVAllocator, XAUVAllocatorConfig
from controller_nodes.ftedo import XAUVObserver, XAUVObserverConfig
from controller_nodes.xauv_laws import law_uses_estimate, make_law
from guidance_node.xauv_guidance import XAUVGuidance, XAUVGuidanceConfig
from guidance_node.xauv_reference import XAUVReference, XAUVReferenceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.conversions import state5_as_read
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.timeutil import seconds_from_ns
from marine_tools import evaluation
from marine_tools import scenario as scenario_file
from marine_tools.chain import Bus, Chain, ClockedPlantStage, StageTimes
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig

__all__ = ["LoopRecord", "XAUVLoop", "load_scenario", "main", "uses_observer"]

NODE_SECTIONS = ("plant", "guidance", "observer", "controller", "allocator", "recorder")

OBSERVER_EXECUTABLE = "controller_nodes/xauv_observer"


def uses_observer(sections: Mapping[str, Mapping[str, Any]]) -> bool:
    """True if the scenario starts the FTEDO node (a scenario without an executables list does)."""
    executables = sections.get("scenario", {}).get("executables")
    return executables is None or OBSERVER_EXECUTABLE in executables


def load_scenario(path: str | Path) -> dict[str, dict[str, Any]]:
    """Scenario (name or file) -> ``{section: {dotted.name: value}}`` (the ``ros__parameters`` of each)."""
    scenario = scenario_file.load_scenario(path)
    return {section: scenario.parameters(section) for section in scenario.sections if section != "/**"}


@dataclass
class LoopRecord:
    """Per-step samples of a run (lists while running; :meth:`arrays` gives numpy arrays)."""

    t: list[float] = field(default_factory=list)
    errors: list[tuple[float, ...]] = field(default_factory=list)       # x_e y_e z_e theta_e psi_e
    disturbance: list[tuple[float, ...]] = field(default_factory=list)  # true D_u D_q D_r
    estimate: list[tuple[float, ...]] = field(default_factory=list)     # D_u D_q D_r D_alpha D_beta
    command: list[tuple[float, ...]] = field(default_factory=list)      # u_d q_d r_d
    control: list[tuple[float, ...]] = field(default_factory=list)      # X_T tau_q tau_r
    fins: list[tuple[float, ...]] = field(default_factory=list)         # applied fins at t_k
    thrust: list[float] = field(default_factory=list)                   # applied thrust at t_k
    state: list[tuple[float, ...]] = field(default_factory=list)        # true plant state at t_k
    final_t: float | None = None                                        # plant time after the last step
    final_state: tuple[float, ...] | None = None                        # true plant state then

    def arrays(self) -> dict[str, np.ndarray]:
        """The record as numpy arrays keyed by field name."""
        return {name: np.asarray(getattr(self, name)) for name in self.__dataclass_fields__
                if not name.startswith("final_")}

    def plant_states(self) -> tuple[np.ndarray, np.ndarray]:
        """(t, state) of every step the plant published, the final one included: what ``odom``
        of a lock-step run carries (t_0 .. t_N, N + 1 rows; state [x, y, z, theta, psi, u, v, w,
        q, r] NED/FRD)."""
        t, states = list(self.t), list(self.state)
        if self.final_state is not None:
            t.append(self.final_t)  # type: ignore[arg-type]
            states.append(self.final_state)
        return np.asarray(t), np.asarray(states)


class PlantStage(ClockedPlantStage[XAUVPlant]):
    """The XAUV plant: publishes ``odom`` (the nodes' odometry round trip) and ``actuators/applied``
    (fins at t_k, thrust held over the last period); applies ``actuators/command``."""

    outputs = (T.ODOM, T.ACTUATORS_APPLIED)
    inputs = (T.ACTUATORS_COMMAND,)

    def publish(self, bus: Bus) -> None:
        plant = self.plant
        bus[T.ODOM] = state5_as_read(plant.state)
        bus[T.ACTUATORS_APPLIED] = (plant.fins, plant.thrust)

    def apply(self, bus: Bus) -> None:
        fins, thrust = bus[T.ACTUATORS_COMMAND]
        self.plant.step(fins, thrust)


class ObserverStage:
    """``xauv_observer``: FTEDOs on the state and the applied actuators (estimates of t_k)."""

    name = "observer"
    inputs = (T.ODOM, T.ACTUATORS_APPLIED)
    held_inputs = ()
    outputs = (T.DISTURBANCE_ESTIMATE, T.DISTURBANCE_KINEMATIC_ESTIMATE)

    def __init__(self, observer: XAUVObserver) -> None:
        self.observer = observer

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        fins, thrust = bus[T.ACTUATORS_APPLIED]
        out = self.observer.step(stamp_ns, state=bus[T.ODOM], fins=fins, thrust=thrust)
        bus[T.DISTURBANCE_ESTIMATE] = out
        bus[T.DISTURBANCE_KINEMATIC_ESTIMATE] = (out.d_alpha, out.d_beta)


class GuidanceStage:
    """``xauv_guidance``: the reference sample of t_k and the FTLOS kinematic law (D_alpha = D_beta = 0
    without the observer)."""

    name = "guidance"
    held_inputs = ()
    outputs = (T.REFERENCE, T.GUIDANCE_COMMAND)

    def __init__(self, reference: XAUVReference, guidance: XAUVGuidance, *, with_estimate: bool = True) -> None:
        self.reference = reference
        self.guidance = guidance
        self.with_estimate = with_estimate
        self.inputs = (T.ODOM, T.DISTURBANCE_KINEMATIC_ESTIMATE) if with_estimate else (T.ODOM,)

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        ref = self.reference.sample(seconds_from_ns(stamp_ns))
        d_alpha, d_beta = bus[T.DISTURBANCE_KINEMATIC_ESTIMATE] if self.with_estimate else (0.0, 0.0)
        bus[T.REFERENCE] = ref
        bus[T.GUIDANCE_COMMAND] = self.guidance.step(stamp_ns, bus[T.ODOM], ref, d_alpha, d_beta)


class ControllerStage:
    """``xauv_controller``: the law of ``controller.method`` on the guidance commands and the estimates."""

    name = "controller"
    held_inputs = ()
    outputs = (T.WRENCH_COMMAND,)

    def __init__(self, law: Any, *, with_estimate: bool = True) -> None:
        self.law = law
        self.with_estimate = with_estimate
        self.inputs = (T.ODOM, T.GUIDANCE_COMMAND, T.DISTURBANCE_ESTIMATE) if with_estimate else (
            T.ODOM, T.GUIDANCE_COMMAND)

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        gd = bus[T.GUIDANCE_COMMAND]
        if self.with_estimate:
            obs = bus[T.DISTURBANCE_ESTIMATE]
            forces = (obs.force_u, obs.moment_q, obs.moment_r)
        else:
            forces = (0.0, 0.0, 0.0)
        bus[T.WRENCH_COMMAND] = self.law.step(stamp_ns, state=bus[T.ODOM], command=(gd.u_d, gd.q_d, gd.r_d),
                                              command_rates=(gd.u_d_dot, gd.q_d_dot, gd.r_d_dot),
                                              estimate_forces=forces)


class AllocatorStage:
    """``xauv_allocator``: fins from (tau_q, tau_r); the thrust (clipped with ``limit_thrust``) to
    ``actuators/command``."""

    name = "allocator"
    inputs = (T.ODOM, T.WRENCH_COMMAND, T.GUIDANCE_COMMAND)
    held_inputs = ()
    outputs = (T.ACTUATORS_COMMAND,)

    def __init__(self, allocator: XAUVAllocator) -> None:
        self.allocator = allocator

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        ctrl = bus[T.WRENCH_COMMAND]
        distance = bus[T.GUIDANCE_COMMAND].errors.position_error_norm   # |p - p_d| of the reference
        alloc = self.allocator.allocate(stamp_ns, ctrl.tau_q, ctrl.tau_r, bus[T.ODOM][5], distance,
                                        thrust_demand=ctrl.thrust)
        bus[T.ACTUATORS_COMMAND] = (alloc.fins, alloc.thrust)


class XAUVLoop:
    """The cores of one scenario on the one chain (:class:`marine_tools.chain.Chain`); :meth:`step`
    is one control period."""

    def __init__(self, sections: Mapping[str, Mapping[str, Any]], *, times: StageTimes | None = None) -> None:
        self.sections = sections
        self.plant = XAUVPlant(XAUVPlantConfig.from_parameters(sections.get("plant", {})))
        g = sections.get("guidance", {})
        self.reference = XAUVReference(XAUVReferenceConfig.from_parameters(g))
        self.guidance = XAUVGuidance(XAUVGuidanceConfig.from_parameters(g))
        self.with_observer = uses_observer(sections)
        self.observer = XAUVObserver(XAUVObserverConfig.from_parameters(sections.get("observer", {}))) \
            if self.with_observer else None
        ctrl = sections.get("controller", {})
        self._controller_stage = ControllerStage(make_law(ctrl.get("method", "fttsmc"), ctrl),
                                                 with_estimate=self.with_observer)
        if not self.with_observer and (self.guidance.config.use_kinematic_estimate
                                       or law_uses_estimate(self.controller)):
            msg = (f"scenario: without {OBSERVER_EXECUTABLE} the guidance needs use_kinematic_estimate false "
                   f"and the controller use_disturbance_estimate false (nobody publishes the estimates)")
            raise ParameterError(msg)
        alloc = XAUVAllocatorConfig.from_parameters(sections.get("allocator", {}))
        plant_cfg = self.plant.config
        if alloc.initial_fins != tuple(self.plant.fins) or alloc.control_period_ns != plant_cfg.control_period_ns:
            msg = (f"scenario: allocator initial_fins {alloc.initial_fins} / control_period "
                   f"{alloc.control_period_ns} ns break the rule: equal to the plant's {tuple(self.plant.fins)} / "
                   f"{plant_cfg.control_period_ns} ns (the allocator node reads only its own section)")
            raise ParameterError(msg)
        self.allocator = XAUVAllocator(alloc)
        self.record = LoopRecord()
        observer_stages = (ObserverStage(self.observer),) if self.observer is not None else ()
        self.chain = Chain(PlantStage(self.plant), (
            GuidanceStage(self.reference, self.guidance, with_estimate=self.with_observer), *observer_stages,
            self._controller_stage, AllocatorStage(self.allocator)), times=times)

    @property
    def controller(self) -> Any:
        """The law the controller stage steps (replace it, e.g. with a wrapper that records, before running)."""
        return self._controller_stage.law

    @controller.setter
    def controller(self, law: Any) -> None:
        self._controller_stage.law = law

    @classmethod
    def from_file(cls, path: str | Path, *, times: StageTimes | None = None,
                  **overrides: Mapping[str, Any]) -> XAUVLoop:
        """Loop of a scenario file; ``overrides`` = {section: {name: value}} on top of it."""
        sections = load_scenario(path)
        for section, values in overrides.items():
            sections.setdefault(section, {}).update(values)
        return cls(sections, times=times)

    def step(self, *, record: bool = True) -> None:
        """One control step at the plant's current stamp (see the module docstring)."""
        plant = self.plant
        truth, applied_fins, applied_thrust = plant.state, plant.fins, plant.thrust
        bus = self.chain.compute()
        if record:
            rec = self.record
            gd, obs, ctrl = bus[T.GUIDANCE_COMMAND], bus.get(T.DISTURBANCE_ESTIMATE), bus[T.WRENCH_COMMAND]
            e = gd.errors
            d = plant.disturbance_accelerations()
            rec.t.append(seconds_from_ns(plant.time_ns))
            rec.errors.append((e.x_e, e.y_e, e.z_e, e.theta_e, e.psi_e))
            rec.disturbance.append((d[0], d[3], d[4]))
            rec.estimate.append((obs.d_u, obs.d_q, obs.d_r, obs.d_alpha, obs.d_beta) if obs is not None
                                else (0.0, 0.0, 0.0, 0.0, 0.0))
            rec.command.append((gd.u_d, gd.q_d, gd.r_d))
            rec.control.append((ctrl.thrust, ctrl.tau_q, ctrl.tau_r))
            rec.fins.append(applied_fins)
            rec.thrust.append(applied_thrust)
            rec.state.append(truth)
        self.chain.apply()

    def run(self, duration: float | None = None, *, record: bool = True) -> LoopRecord:
        """Step until ``duration`` (s; default: the plant's scenario duration) is reached."""
        end_ns = self.plant.config.duration_ns if duration is None else int(round(duration * 1e9))
        while self.plant.time_ns < end_ns:
            self.step(record=record)
        if record:
            self.record.final_t = self.plant.time
            self.record.final_state = self.plant.state
        return self.record


def steady_state_mae(rec: LoopRecord, start: float, end: float) -> tuple[float, float, float]:
    """MAE of (x_e, y_e, z_e) over start <= t <= end (seed 002's steady-state window)."""
    a = rec.arrays()
    return tuple(float(v) for v in evaluation.mae(a["t"], a["errors"][:, :3], (start, end)))  # type: ignore[return-value]


def observer_errors(rec: LoopRecord, start: float) -> tuple[float, float, float]:
    """Max |D_hat - D| for (D_u, D_q, D_r) after ``start`` seconds."""
    a = rec.arrays()
    mask = a["t"] >= start
    diff = np.abs(a["estimate"][mask, :3] - a["disturbance"][mask])
    return tuple(float(v) for v in diff.max(axis=0))  # type: ignore[return-value]


def main(argv: list[str] | None = None) -> int:
    """Run a scenario in-process and print its steady-state figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--duration", type=float, default=None)
    parser.add_argument("--window", type=float, nargs=2, default=None, help="MAE window (s)")
    args = parser.parse_args(argv)
    loop = XAUVLoop.from_file(args.scenario)
    wall = time.perf_counter()
    rec = loop.run(args.duration)
    wall = time.perf_counter() - wall
    n = len(rec.t)
    window = args.window or ((50.0, 300.0) if "case2" in Path(args.scenario).stem else (40.0, 150.0))
    mae = steady_state_mae(rec, *window)
    obs = observer_errors(rec, 20.0)
    a = rec.arrays()
    print(f"{Path(args.scenario).stem}: {n} steps, {wall / n * 1e6:.1f} us/step, sim/wall {rec.t[-1] / wall:.0f}")
    print(f"MAE x_e y_e z_e over {window}: {mae[0]:.5f} {mae[1]:.5f} {mae[2]:.5f} m")
    print(f"max |D_hat - D| after 20 s (u, q, r): {obs[0]:.2e} {obs[1]:.2e} {obs[2]:.2e}")
    print(f"max |fin| {math.degrees(np.abs(a['fins']).max()):.2f} deg, max |thrust| {np.abs(a['thrust']).max():.3f} N")
    return 0


if __name__ == "__main__":
    sys.exit(main())
