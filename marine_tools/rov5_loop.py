"""In-process closed loop of seed 004: plant + reference + NDO + controller, chained without DDS.

Each core does its whole per-sample computation in one ``step`` call, in the order a lock-step ROS
run has (SPEC 4): the plant's state at t_k goes out as ``odom`` (nav_msgs/Odometry, ENU/FLU) and is
read back by the observer and the controller; the observer's estimate goes out as
``disturbance/estimate`` and the controller's demand as ``wrench/command`` (geometry_msgs/
WrenchStamped, FLU), which the plant clips to its limits and applies over [t_k, t_k+1); what it
applied goes out as ``wrench/applied`` stamped t_k, which the observer uses at t_k+1.
The reference sample goes the same way: ``reference`` (nav_msgs/Odometry, through the quaternion
of the desired attitude) and ``reference/acceleration`` (geometry_msgs/AccelStamped).  The recorded
``eta``/``nu`` (:attr:`LoopResult.states`) are the plant's states at t_k, what its ``odom`` carries.

The bus carries what each reading node gets from those messages, not the messages: the
``*_as_read`` conversions (:func:`~marine_msgs_py.conversions.xauv_state_as_read`,
:func:`~marine_msgs_py.conversions.reference_as_read`,
:func:`~marine_msgs_py.conversions.reference_acceleration_as_read`,
:func:`~marine_msgs_py.rov5_messages.wrench5_as_read`) do the arithmetic of the nodes' builders
and readers (the attitude through the quaternion; every other field is carried exactly) without
building messages, and ``tests/test_conversions_as_read.py`` checks them bit for bit against the
message and CDR round trips, so a multi-process run of the same scenario sees the same numbers.

The nodes' cores run on the one chain of :mod:`marine_tools.chain` (stages below); scenarios are
read by the one loader, :func:`marine_tools.scenario.load_scenario`.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from controller_nodes.ndo import NDO, NDOConfig
from controller_nodes.rov5_laws import controller_config, make_controller
from guidance_node.rov5_reference import ROV5Reference, ROV5ReferenceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.conversions import reference_acceleration_as_read, reference_as_read, xauv_state_as_read
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.rov5_messages import wrench5_as_read
from marine_tools.chain import Bus, Chain, ClockedPlantStage, StageTimes
from marine_tools.scenario import Scenario, load_scenario
from marine_vehicles.rov5.plant import ROV5Plant, ROV5PlantConfig

__all__ = ["LoopResult", "load_result", "load_scenario", "main", "run_loop", "save_result", "uses_observer"]

OBSERVER_EXECUTABLE = "controller_nodes/rov5_ndo"
_ZERO5 = (0.0,) * 5


def uses_observer(scenario: Scenario) -> bool:
    """True if the scenario starts the NDO."""
    return OBSERVER_EXECUTABLE in scenario.executables


class PlantStage(ClockedPlantStage[ROV5Plant]):
    """``rov5_plant``: publishes ``odom`` (the message the nodes read) at t_k, applies ``wrench/command``
    and then publishes what it applied over [t_k, t_k+1), after its limits, as ``wrench/applied`` (t_k)."""

    outputs = (T.ODOM, T.WRENCH_APPLIED)
    inputs = (T.WRENCH_COMMAND,)

    def publish(self, bus: Bus) -> None:
        bus[T.ODOM] = xauv_state_as_read(self.plant.state)

    def apply(self, bus: Bus) -> None:
        self.plant.step(bus[T.WRENCH_COMMAND])
        bus[T.WRENCH_APPLIED] = wrench5_as_read(self.plant.applied_wrench)


class ReferenceStage:
    """``rov5_reference``: the sample of eq. (46) at t_k as ``reference`` and ``reference/acceleration``."""

    name = "reference"
    inputs = ()
    held_inputs = ()
    outputs = (T.REFERENCE, T.REFERENCE_ACCELERATION)

    def __init__(self, reference: ROV5Reference) -> None:
        self.reference = reference

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        ref = self.reference.step(stamp_ns)
        bus[T.REFERENCE] = reference_as_read(ref.eta, ref.eta_dot)
        bus[T.REFERENCE_ACCELERATION] = reference_acceleration_as_read(ref.eta_ddot)


class ObserverStage:
    """``rov5_ndo``: the NDO on ``odom`` of t_k and the ``wrench/applied`` of t_k-1 (held over [t_k-1, t_k))."""

    name = "observer"
    inputs = (T.ODOM,)
    held_inputs = (T.WRENCH_APPLIED,)
    outputs = (T.DISTURBANCE_ESTIMATE,)

    def __init__(self, observer: NDO) -> None:
        self.observer = observer

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        state = bus[T.ODOM]
        wrench = held.get(T.WRENCH_APPLIED, _ZERO5)
        est = self.observer.step(stamp_ns, eta=state[0:5], nu=state[5:10], wrench=wrench).estimate
        bus[T.DISTURBANCE_ESTIMATE] = wrench5_as_read(est)


class ControllerStage:
    """``rov5_controller``: the law of ``method`` on ``odom``, the reference (and the estimate, if any)."""

    name = "controller"
    held_inputs = ()
    outputs = (T.WRENCH_COMMAND,)

    def __init__(self, law: Any, *, with_estimate: bool) -> None:
        self.law = law
        estimate = (T.DISTURBANCE_ESTIMATE,) if with_estimate else ()
        self.inputs = (T.ODOM, T.REFERENCE, T.REFERENCE_ACCELERATION, *estimate)

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        state = bus[T.ODOM]
        eta_r, eta_r_dot = bus[T.REFERENCE]
        tau = self.law.step(stamp_ns, eta=state[0:5], nu=state[5:10], eta_r=eta_r, eta_r_dot=eta_r_dot,
                            eta_r_ddot=bus[T.REFERENCE_ACCELERATION],
                            disturbance_estimate=bus.get(T.DISTURBANCE_ESTIMATE, _ZERO5)).wrench
        bus[T.WRENCH_COMMAND] = wrench5_as_read(tau)


@dataclass
class LoopResult:
    """Recorded samples of one run (one row per control step, at the stamps t_k)."""

    scenario: str
    method: str
    t: np.ndarray              # (n,) s
    eta: np.ndarray            # (n, 5)
    nu: np.ndarray             # (n, 5)
    eta_r: np.ndarray          # (n, 5)
    wrench: np.ndarray         # (n, 5) demanded at t_k, held to t_k+1
    estimate: np.ndarray       # (n, 5) tau_hat_d at t_k (zeros without observer)
    truth: np.ndarray          # (n, 5) lumped tau_d at t_k
    step_ns: dict[str, np.ndarray] = field(default_factory=dict)   # wall time per step of each core

    @property
    def states(self) -> np.ndarray:
        """(n, 10) plant states [x y z theta psi u v w q r] at t_k (NED/FRD), as ``odom`` carries them."""
        return np.hstack([self.eta, self.nu])

    @property
    def error(self) -> np.ndarray:
        """e1 = eta - eta_r, angles wrapped."""
        e = self.eta - self.eta_r
        e[:, 3:] = (e[:, 3:] + math.pi) % (2.0 * math.pi) - math.pi
        return e


def run_loop(scenario: Scenario, *, duration: float | None = None) -> LoopResult:
    """Run the scenario in process on the one chain; ``duration`` (s) overrides the plant's."""
    plant_params = scenario.parameters("plant")
    if duration is not None:
        plant_params["duration"] = duration
    plant = ROV5Plant(ROV5PlantConfig.from_parameters(plant_params))
    reference = ROV5Reference(ROV5ReferenceConfig.from_parameters(scenario.parameters("guidance")))
    controller = make_controller(controller_config(scenario.parameters("controller")))
    with_observer = uses_observer(scenario)
    if controller.uses_estimate and not with_observer:
        msg = f"scenario {scenario.name}: method 'ndob_bftsmc' needs the observer executable"
        raise ParameterError(msg)
    stages: list[Any] = [ReferenceStage(reference)]
    if with_observer:
        stages.append(ObserverStage(NDO(NDOConfig.from_parameters(scenario.parameters("observer")))))
    stages.append(ControllerStage(controller, with_estimate=with_observer))
    times = StageTimes()
    chain = Chain(PlantStage(plant), stages, times=times)

    n = int(math.ceil(plant.config.duration_ns / plant.config.control_period_ns)) + 1
    rec = {k: np.zeros((n, 5)) for k in ("eta", "nu", "eta_r", "wrench", "estimate", "truth")}
    t = np.zeros(n)
    k = 0
    while True:
        truth = plant.lumped_disturbance()
        bus = chain.compute()
        t[k] = plant.time_ns * 1e-9
        rec["eta"][k] = plant.state[0:5]
        rec["nu"][k] = plant.state[5:10]
        rec["eta_r"][k] = bus[T.REFERENCE][0]
        rec["wrench"][k] = bus[T.WRENCH_COMMAND]
        rec["estimate"][k] = bus.get(T.DISTURBANCE_ESTIMATE, _ZERO5)
        rec["truth"][k] = truth
        if plant.finished or k == n - 1:
            break
        chain.apply()
        k += 1
    m = k + 1
    step_ns = {name: np.asarray(v[:m], dtype=np.int64) for name, v in times.per_stage.items()}
    return LoopResult(
        scenario=scenario.name,
        method=controller.config.method,
        t=t[:m],
        step_ns=step_ns,
        **{key: value[:m] for key, value in rec.items()},
    )


def save_result(result: LoopResult, path: str | Path) -> None:
    """Write a run to an ``.npz`` file (what ``marine-rov5-report --from-dir`` reads)."""
    arrays: dict[str, Any] = {
        "scenario": result.scenario, "method": result.method, "t": result.t, "eta": result.eta, "nu": result.nu,
        "eta_r": result.eta_r, "wrench": result.wrench, "estimate": result.estimate, "truth": result.truth,
        **{f"step_ns_{k}": v for k, v in result.step_ns.items()},
    }
    np.savez_compressed(path, **arrays)


def load_result(path: str | Path) -> LoopResult:
    """Read a run written by :func:`save_result`."""
    with np.load(path) as z:
        step_ns = {k[len("step_ns_"):]: z[k] for k in z.files if k.startswith("step_ns_")}
        return LoopResult(
            scenario=str(z["scenario"]), method=str(z["method"]), t=z["t"], eta=z["eta"], nu=z["nu"],
            eta_r=z["eta_r"], wrench=z["wrench"], estimate=z["estimate"], truth=z["truth"], step_ns=step_ns,
        )


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: run one seed 004 scenario in process and print its error summary."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="scenario file or name (rov5_ndob, rov5_smc, rov5_bftsmc, rov5_afsmc)")
    parser.add_argument("--duration", type=float, default=None, help="override the run length (s)")
    parser.add_argument("--save", type=Path, default=None, help="write the samples to this .npz file")
    args = parser.parse_args(argv)
    result = run_loop(load_scenario(args.scenario), duration=args.duration)
    e = result.error
    rmse = np.sqrt(np.mean(e * e, axis=0))
    print(f"{result.scenario} ({result.method}): {len(result.t)} samples to t = {result.t[-1]:.3f} s")
    print("RMSE e1 (x y z theta psi): " + " ".join(f"{x:.5g}" for x in rmse))
    if args.save is not None:
        save_result(result, args.save)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
