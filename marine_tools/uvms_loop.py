"""In-process closed loop of seed 003: reference + law + allocator + plant, on the one chain.

The nodes' cores run on :mod:`marine_tools.chain` (stages below), in the order of a lock-step ROS run
(SPEC 4); every hop carries what the nodes' readers return for the message
(:func:`marine_msgs_py.uvms_messages.values_as_read`: a JointState field is float64, so the values
exactly, with the readers' NaN/Inf rejection), so the lock-step run of a scenario equals this loop bit for
bit (``tests/test_uvms_lockstep.py``): per control step k the plant's state at t_k goes out as
``joint_states``, the reference sample at t_k as ``joint_reference``, the law's generalized force as
``generalized_force/command`` (and its surfaces as ``controller/surface``), the allocator's efforts
(limited; the remainder on ``allocator/unallocated``) as ``actuators/command``, which the plant
limits again on the command and holds over [t_k, t_k+1).  The run also accumulates the SPEC 8.5 GA
cost J = int (e^T eta e + u^T gamma u) dt (rectangle rule at the control period, e = q_d - q, u = the
applied efforts) and stops early, flagged ``diverged``, when the state leaves the sane region
(non-finite, |e| > ``divergence_error``).

Scenario sections: ``scenario`` (name, description, executables, ``cost.*``), ``plant``, ``guidance``,
``controller`` (``method`` + the law's parameters), ``allocator`` (and ``recorder``, which this run
ignores).  The scenario's control_period / variant must agree between sections (checked).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from allocator_node.uvms_allocation import UVMSAllocator, UVMSAllocatorConfig
from controller_nodes.uvms_laws import UVMSLaw, make_law
from guidance_node.uvms_reference import UVMSReference, UVMSReferenceConfig
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters, unknown_parameters
from marine_msgs_py.topics import ACTUATORS_COMMAND, JOINT_REFERENCE, JOINT_STATES
from marine_msgs_py.uvms_messages import values_as_read
from marine_msgs_py.uvms_topics import GENERALIZED_FORCE, SURFACE, UNALLOCATED
from marine_tools import scenario as scenario_file
from marine_tools.chain import Bus, Chain, ClockedPlantStage
from marine_tools.scenario import find_scenario, scenario_from_tree
from marine_vehicles.uvms.plant import UVMSPlant, UVMSPlantConfig

__all__ = [
    "COST_PARAMETERS",
    "UVMSResult",
    "UVMSScenario",
    "load_scenario",
    "main",
    "run_loop",
    "run_scenario",
    "scenario_from_mapping",
]

#: The cost weights of SPEC 8.5 (the exponents are lost in the OCR) and the divergence guard.
COST_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("cost.error_weight", 1e3, "eta of J (eta I on e^T e)", 0.0, 1e12),
    ParameterSpec("cost.effort_weight", 1e-6, "gamma of J (gamma I on u^T u)", 0.0, 1e12),
    ParameterSpec("cost.divergence_error", 50.0, "|e_i| (m, rad) beyond which the run counts as diverged", 1e-3, 1e9),
)

_SECTIONS = ("plant", "guidance", "controller", "allocator")


@dataclass(frozen=True)
class UVMSScenario:
    """A parsed scenario: name, description and per-node flat parameters."""

    name: str
    description: str
    sections: Mapping[str, Mapping[str, Any]]

    @property
    def method(self) -> str:
        """The controller's ``method``."""
        return str(self.sections["controller"].get("method", "msismc"))

    def with_overrides(self, node: str, values: Mapping[str, Any]) -> UVMSScenario:
        """A copy with ``values`` merged into section ``node`` (GA candidates, shorter horizons)."""
        sections = {k: dict(v) for k, v in self.sections.items()}
        sections.setdefault(node, {}).update(values)
        return UVMSScenario(self.name, self.description, sections)


def scenario_from_mapping(tree: Mapping[str, Any], *, source: str = "<mapping>") -> UVMSScenario:
    """Validate a params-file tree with the one scenario loader and flatten its sections."""
    scenario = scenario_from_tree(dict(tree), path=Path(source))
    if scenario.vehicle != "uvms":
        msg = f"scenario {source}: vehicle {scenario.vehicle!r} is not 'uvms'"
        raise ParameterError(msg)
    sections = {node: scenario.parameters(node) for node in (*_SECTIONS, "scenario")}
    extra = unknown_parameters(sections["scenario"], COST_PARAMETERS,
                               ignored=("name", "description", "executables", "vehicle"))
    if extra:
        msg = f"scenario {source}: section 'scenario' has unknown parameters {extra}"
        raise ParameterError(msg)
    return UVMSScenario(scenario.name, str(sections["scenario"].get("description", "")), sections)


def load_scenario(name_or_path: str | Path) -> UVMSScenario:
    """Load a scenario by name (``uvms_setpoint``) or file and validate it."""
    p = find_scenario(name_or_path)
    tree = yaml.safe_load(p.read_text())
    if not isinstance(tree, Mapping):
        msg = f"scenario '{p}' is not a mapping"
        raise ParameterError(msg)
    return scenario_from_mapping(tree, source=str(p))


@dataclass
class UVMSResult:
    """Recorded samples of one run (rows at the stamps t_k, model order) and the GA cost."""

    scenario: str
    method: str
    t: np.ndarray  # (n,) s
    position: np.ndarray  # (n, 5) q
    velocity: np.ndarray  # (n, 5)
    reference: np.ndarray  # (n, 5) q_d
    demand: np.ndarray  # (n, 5) generalized force of the law
    efforts: np.ndarray  # (n, 5) allocated (and applied) efforts, actuator order
    unallocated: np.ndarray  # (n, 5) generalized force the limits refused
    surface: np.ndarray  # (n, 5) sliding surfaces
    limits: np.ndarray  # (5,) actuator limits (inf = none)
    cost: float
    diverged: bool

    @property
    def error(self) -> np.ndarray:
        """e = q_d - q (model order)."""
        return self.reference - self.position


class PlantStage(ClockedPlantStage[UVMSPlant]):
    """``uvms_plant``: ``joint_states`` at t_k; applies ``actuators/command`` (limited) over [t_k, t_k+1)."""

    outputs = (JOINT_STATES,)
    inputs = (ACTUATORS_COMMAND,)

    def publish(self, bus: Bus) -> None:
        x = self.plant.state
        bus[JOINT_STATES] = (values_as_read(x[0:5], "joint state position"),
                             values_as_read(x[5:10], "joint state velocity"))

    def apply(self, bus: Bus) -> None:
        self.plant.step(bus[ACTUATORS_COMMAND])


class ReferenceStage:
    """``uvms_reference``: validates ``joint_states`` of t_k, publishes the sample at t_k as ``joint_reference``."""

    name = "guidance"
    inputs = (JOINT_STATES,)
    held_inputs = ()
    outputs = (JOINT_REFERENCE,)

    def __init__(self, reference: UVMSReference) -> None:
        self.reference = reference

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        ref = self.reference.step(stamp_ns)
        bus[JOINT_REFERENCE] = (values_as_read(ref.position, "joint reference position"),
                                values_as_read(ref.velocity, "joint reference velocity"),
                                values_as_read(ref.acceleration, "joint reference acceleration"))


class ControllerStage:
    """``uvms_controller``: the law of ``method`` on ``joint_states`` and ``joint_reference`` of t_k."""

    name = "controller"
    inputs = (JOINT_STATES, JOINT_REFERENCE)
    held_inputs = ()
    outputs = (GENERALIZED_FORCE, SURFACE)

    def __init__(self, law: UVMSLaw) -> None:
        self.law = law

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        q, qdot = bus[JOINT_STATES]
        q_d, qdot_d, qddot_d = bus[JOINT_REFERENCE]
        out = self.law.step(stamp_ns, position=q, velocity=qdot, reference_position=q_d, reference_velocity=qdot_d,
                            reference_acceleration=qddot_d)
        bus[GENERALIZED_FORCE] = values_as_read(out.tau, "generalized force")
        bus[SURFACE] = values_as_read(out.surface, "sliding surface")


class AllocatorStage:
    """``uvms_allocator``: ``generalized_force/command`` at the pitch of ``joint_states`` -> limited efforts."""

    name = "allocator"
    inputs = (JOINT_STATES, GENERALIZED_FORCE)
    held_inputs = ()
    outputs = (ACTUATORS_COMMAND, UNALLOCATED)

    def __init__(self, allocator: UVMSAllocator) -> None:
        self.allocator = allocator

    def step(self, stamp_ns: int, bus: Bus, held: Mapping[str, Any]) -> None:
        q, _ = bus[JOINT_STATES]
        result = self.allocator.allocate(theta0=q[2], tau=bus[GENERALIZED_FORCE])
        bus[ACTUATORS_COMMAND] = values_as_read(result.efforts, "actuator command")
        bus[UNALLOCATED] = values_as_read(result.unallocated, "generalized force")


def _check_consistent(s: UVMSScenario, plant: UVMSPlantConfig) -> None:
    ctrl = s.sections["controller"]
    if "control_period" in ctrl and abs(float(ctrl["control_period"]) - plant.control_period_ns * 1e-9) > 1e-15:
        msg = f"scenario {s.name}: controller.control_period = {ctrl['control_period']} differs from the plant's"
        raise ParameterError(msg)
    if ctrl.get("variant", "physical") != plant.variant:
        msg = (f"scenario {s.name}: controller.variant = {ctrl.get('variant')!r} differs from "
               f"plant.variant = {plant.variant!r}")
        raise ParameterError(msg)


def run_loop(scenario: UVMSScenario, *, duration: float | None = None, record: bool = True) -> UVMSResult:
    """Run the scenario in process; ``duration`` (s) overrides the plant's; ``record=False`` keeps only the cost."""
    plant_params = dict(scenario.sections["plant"])
    if duration is not None:
        plant_params["duration"] = duration
    plant_cfg = UVMSPlantConfig.from_parameters(plant_params)
    _check_consistent(scenario, plant_cfg)
    plant = UVMSPlant(plant_cfg)
    reference = UVMSReference(UVMSReferenceConfig.from_parameters(scenario.sections["guidance"]))
    law = make_law(
        scenario.method, {"control_period": plant_cfg.control_period_ns * 1e-9, **scenario.sections["controller"]}
    )
    allocator = UVMSAllocator(UVMSAllocatorConfig.from_parameters(scenario.sections["allocator"]))
    chain = Chain(PlantStage(plant), [ReferenceStage(reference), ControllerStage(law), AllocatorStage(allocator)])
    cost_p = resolve_parameters(COST_PARAMETERS, scenario.sections.get("scenario", {}))
    eta, gamma, bound = cost_p["cost.error_weight"], cost_p["cost.effort_weight"], cost_p["cost.divergence_error"]
    dt = plant_cfg.control_period_ns * 1e-9

    n = int(math.ceil(plant_cfg.duration_ns / plant_cfg.control_period_ns)) + 1
    rows = n if record else 1
    rec = {
        k: np.zeros((rows, 5))
        for k in ("position", "velocity", "reference", "demand", "efforts", "unallocated", "surface")
    }
    t = np.zeros(rows)
    cost = 0.0
    diverged = False
    k = 0
    while True:
        x = plant.state
        if not np.all(np.isfinite(x)):
            diverged = True
            break
        bus = chain.compute()
        q_d = np.array(bus[JOINT_REFERENCE][0])
        e = q_d - x[0:5]
        if not np.max(np.abs(e)) <= bound:
            diverged = True
            break
        if record:
            t[k] = plant.time_ns * 1e-9
            rec["position"][k] = x[0:5]
            rec["velocity"][k] = x[5:10]
            rec["reference"][k] = q_d
            rec["demand"][k] = bus[GENERALIZED_FORCE]
            rec["efforts"][k] = bus[ACTUATORS_COMMAND]
            rec["unallocated"][k] = bus[UNALLOCATED]
            rec["surface"][k] = bus[SURFACE]
        else:
            t[0] = plant.time_ns * 1e-9
        if plant.finished or k == n - 1:
            break
        chain.apply()
        applied = plant.applied
        cost += dt * (eta * float(e @ e) + gamma * float(applied @ applied))
        k += 1
    m = k + 1 if record else 1
    return UVMSResult(
        scenario=scenario.name,
        method=scenario.method,
        t=t[:m],
        limits=plant_cfg.limits.copy(),
        cost=cost,
        diverged=diverged,
        **{key: value[:m] for key, value in rec.items()},
    )


def run_scenario(scenario: scenario_file.Scenario, *, duration: float | None = None) -> UVMSResult:
    """The registry's in-process runner: :func:`run_loop` on a scenario of the one loader."""
    return run_loop(load_scenario(scenario.path), duration=duration)


def main(argv: Sequence[str] | None = None) -> int:
    """Console entry: run one UVMS scenario in process, print its metrics, optionally plot."""
    from marine_tools.uvms_evaluation import evaluate, format_metrics, plot_result

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="scenario file or name (uvms_setpoint, uvms_track, ..._smc, ...)")
    parser.add_argument("--duration", type=float, default=None, help="override the run length (s)")
    parser.add_argument("--plot", type=Path, default=None, help="write PNG plots with this path prefix")
    args = parser.parse_args(argv)
    result = run_loop(load_scenario(args.scenario), duration=args.duration)
    print(format_metrics(result, evaluate(result)))
    if args.plot is not None:
        for path in plot_result(result, args.plot):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
