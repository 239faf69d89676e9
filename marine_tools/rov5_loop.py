"""In-process closed loop of seed 004: plant + reference + NDO + controller, chained without DDS.

Each core does its whole per-sample computation in one ``step`` call, in the order a lock-step ROS
run has (SPEC 4): the plant's state at t_k goes out as ``odom`` (nav_msgs/Odometry, ENU/FLU) and is
read back by the observer and the controller; the observer's estimate goes out as
``disturbance/estimate`` and the controller's demand as ``wrench/command`` (geometry_msgs/
WrenchStamped, FLU), which the plant applies over [t_k, t_k+1) and the observer uses at t_k+1.
Every hop goes through the ``marine_msgs_py.conversions`` functions a node uses, so a multi-process
run of the same scenario sees bit-identical numbers.

The reference sample goes the same way: ``reference`` (nav_msgs/Odometry, through the quaternion
of the desired attitude) and ``reference/acceleration`` (geometry_msgs/AccelStamped), built by
``reference_messages_from_ned`` and read back by ``ned_from_reference`` /
``ned_from_reference_acceleration``, as the guidance and controller nodes do.  The recorded
``eta``/``nu`` (:attr:`LoopResult.states`) are the plant's states at t_k, what its ``odom`` carries.
"""

from __future__ import annotations

import argparse
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import yaml

from controller_nodes.ndo import NDO, NDOConfig
from controller_nodes.rov5_controller_node import NODE_PARAMETERS as CONTROLLER_NODE_PARAMETERS
from controller_nodes.rov5_ndo_node import NODE_PARAMETERS as OBSERVER_NODE_PARAMETERS
from controller_nodes.rov5_smc import ROV5Controller, ROV5ControllerConfig
from guidance_node.rov5_reference import ROV5Reference, ROV5ReferenceConfig
from guidance_node.rov5_reference_node import NODE_PARAMETERS as GUIDANCE_NODE_PARAMETERS
from marine_msgs_py.conversions import (
    ned_from_reference,
    ned_from_reference_acceleration,
    odometry_from_xauv_state,
    reference_messages_from_ned,
    xauv_state_from_odometry,
)
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import flatten_parameters, unknown_parameters
from marine_msgs_py.rov5_messages import wrench5_from_message, wrench_message_from_5
from marine_tools.scenario import find_scenario
from plant_sim_node.lockstep_plant import LOCKSTEP_PLANT_PARAMETERS
from marine_vehicles.rov5.plant import ROV5Plant, ROV5PlantConfig

__all__ = [
    "EXECUTABLES", "LoopResult", "ROV5Scenario", "load_result", "load_scenario", "main", "run_loop",
    "save_result", "scenario_from_mapping", "wrench5_from_message", "wrench_message_from_5",
]

#: Node section of the scenario file -> ``package/executable`` of that node (``scenario.executables``).
EXECUTABLES = {
    "plant": "plant_sim_node/rov5_plant",
    "guidance": "guidance_node/rov5_reference",
    "observer": "controller_nodes/rov5_ndo",
    "controller": "controller_nodes/rov5_controller",
    "recorder": "marine_bags/recorder",
}


@dataclass(frozen=True)
class ROV5Scenario:
    """A parsed scenario: name, per-node flat parameters and the executables to start."""

    name: str
    description: str
    executables: tuple[str, ...]
    sections: Mapping[str, Mapping[str, Any]]

    @property
    def uses_observer(self) -> bool:
        """True if the scenario starts the NDO."""
        return EXECUTABLES["observer"] in self.executables


def scenario_from_mapping(tree: Mapping[str, Any], *, source: str = "<mapping>") -> ROV5Scenario:
    """Validate a params-file tree ``{node: {ros__parameters: {...}}}`` (unknown names are refused)."""
    sections: dict[str, dict[str, Any]] = {}
    for node, body in tree.items():
        if not isinstance(body, Mapping) or "ros__parameters" not in body:
            msg = f"scenario {source}: section '{node}' has no 'ros__parameters'"
            raise ParameterError(msg)
        sections[node] = flatten_parameters(body["ros__parameters"] or {})
    meta = sections.get("scenario", {})
    for key in ("name", "executables"):
        if key not in meta:
            msg = f"scenario {source}: 'scenario.ros__parameters.{key}' is missing"
            raise ParameterError(msg)
    specs = {   # the core's parameters and the node's own (protocol, QoS, diagnostics)
        "plant": (*ROV5PlantConfig.PARAMETERS, *LOCKSTEP_PLANT_PARAMETERS),
        "guidance": (*ROV5ReferenceConfig.PARAMETERS, *GUIDANCE_NODE_PARAMETERS),
        "observer": (*NDOConfig.PARAMETERS, *OBSERVER_NODE_PARAMETERS),
        "controller": (*ROV5ControllerConfig.PARAMETERS, *CONTROLLER_NODE_PARAMETERS),
    }
    for node, node_specs in specs.items():
        extra = unknown_parameters(sections.get(node, {}), node_specs)
        if extra:
            msg = f"scenario {source}: section '{node}' has unknown parameters {extra}"
            raise ParameterError(msg)
    executables = tuple(str(x) for x in meta["executables"])
    unknown_exe = sorted(set(executables) - set(EXECUTABLES.values()))
    if unknown_exe:
        msg = f"scenario {source}: unknown executables {unknown_exe} (known {sorted(EXECUTABLES.values())})"
        raise ParameterError(msg)
    return ROV5Scenario(str(meta["name"]), str(meta.get("description", "")), executables, sections)


def load_scenario(path: str | Path) -> ROV5Scenario:
    """Load a scenario by name (``rov5_ndob``) or file (found by ``marine_tools.scenario``) and validate it."""
    p = find_scenario(path)
    tree = yaml.safe_load(p.read_text())
    if not isinstance(tree, Mapping):
        msg = f"scenario '{p}' is not a mapping"
        raise ParameterError(msg)
    return scenario_from_mapping(tree, source=str(p))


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


def run_loop(scenario: ROV5Scenario, *, duration: float | None = None) -> LoopResult:
    """Run the scenario in process; ``duration`` (s) overrides the plant's."""
    plant_params = dict(scenario.sections.get("plant", {}))
    if duration is not None:
        plant_params["duration"] = duration
    plant = ROV5Plant(ROV5PlantConfig.from_parameters(plant_params))
    reference = ROV5Reference(ROV5ReferenceConfig.from_parameters(scenario.sections.get("guidance", {})))
    controller = ROV5Controller(ROV5ControllerConfig.from_parameters(scenario.sections.get("controller", {})))
    observer = NDO(NDOConfig.from_parameters(scenario.sections.get("observer", {}))) if scenario.uses_observer else None
    if controller.uses_estimate and observer is None:
        msg = f"scenario {scenario.name}: method 'ndob_bftsmc' needs the observer executable"
        raise ParameterError(msg)

    n = int(math.ceil(plant.config.duration_ns / plant.config.control_period_ns)) + 1
    rec = {k: np.zeros((n, 5)) for k in ("eta", "nu", "eta_r", "wrench", "estimate", "truth")}
    t = np.zeros(n)
    clocks = {k: np.zeros(n, dtype=np.int64) for k in ("plant", "reference", "observer", "controller")}
    zero_estimate = (0.0,) * 5
    command_msg = None
    perf = time.perf_counter_ns
    k = 0
    while True:
        stamp = plant.time_ns
        # plant node: publish odom (and disturbance/truth) for step k
        odom = odometry_from_xauv_state(stamp, plant.state)
        truth = plant.lumped_disturbance()
        # reference node
        c0 = perf()
        ref = reference.step(stamp)
        c1 = perf()
        ref_msg, ref_accel_msg = reference_messages_from_ned(stamp, ref.eta, ref.eta_dot, ref.eta_ddot)
        # observer node: odom at t_k and the wrench held over [t_k-1, t_k)
        if observer is not None:
            state = xauv_state_from_odometry(odom)
            held = wrench5_from_message(command_msg) if command_msg is not None else (0.0,) * 5
            c2 = perf()
            est = observer.step(stamp, state[0:5], state[5:10], held)
            c3 = perf()
            estimate_msg = wrench_message_from_5(stamp, est)
        else:
            c2 = c3 = 0
            estimate_msg = None
        # controller node: odom, reference, reference/acceleration (+ disturbance/estimate) of t_k
        state = xauv_state_from_odometry(odom)
        eta_r, eta_r_dot = ned_from_reference(ref_msg)
        eta_r_ddot = ned_from_reference_acceleration(ref_accel_msg)
        est_in = wrench5_from_message(estimate_msg) if estimate_msg is not None else zero_estimate
        c4 = perf()
        tau = controller.step(stamp, state[0:5], state[5:10], eta_r=eta_r, eta_r_dot=eta_r_dot,
                              eta_r_ddot=eta_r_ddot, disturbance_estimate=est_in)
        c5 = perf()
        command_msg = wrench_message_from_5(stamp, tau)
        t[k] = stamp * 1e-9
        rec["eta"][k] = plant.state[0:5]
        rec["nu"][k] = plant.state[5:10]
        rec["eta_r"][k] = eta_r
        rec["wrench"][k] = tau
        rec["estimate"][k] = est_in
        rec["truth"][k] = truth
        clocks["reference"][k] = c1 - c0
        clocks["observer"][k] = c3 - c2
        clocks["controller"][k] = c5 - c4
        if plant.finished or k == n - 1:
            break
        # plant node: apply wrench/command stamped t_k and integrate to t_k+1
        applied = wrench5_from_message(command_msg)
        c6 = perf()
        plant.step(applied)
        clocks["plant"][k] = perf() - c6
        k += 1
    m = k + 1
    step_ns = {name: v[:m] for name, v in clocks.items() if name != "observer" or observer is not None}
    step_ns["plant"] = clocks["plant"][: max(m - 1, 1)]
    return LoopResult(
        scenario=scenario.name,
        method=controller.config.method,
        t=t[:m],
        step_ns=step_ns,
        **{key: value[:m] for key, value in rec.items()},
    )


def save_result(result: LoopResult, path: str | Path) -> None:
    """Write a run to an ``.npz`` file (what ``marine-rov5-report --from-dir`` reads)."""
    np.savez_compressed(
        path, scenario=result.scenario, method=result.method, t=result.t, eta=result.eta, nu=result.nu,
        eta_r=result.eta_r, wrench=result.wrench, estimate=result.estimate, truth=result.truth,
        **{f"step_ns_{k}": v for k, v in result.step_ns.items()},
    )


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
