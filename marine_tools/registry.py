"""The vehicle registry: every tool looks a vehicle up here, never guesses it from a file or bag name.

A vehicle is one entry (:class:`VehicleSpec`) in its own module ``marine_tools.vehicles.<name>``,
which declares where its home is (``marine_vehicles.<name>``: description file, model, plant core),
the nodes of its scenarios (``package/executable`` -> scenario section and node class, for the
launcher and replay), the in-process runner, how its runs are evaluated (channels, metrics, paper
tables), the metrics of one campaign run, the golden-bag duration and the report.  Scenario files
name their vehicle (``scenario.ros__parameters.vehicle``) and the recorder stores it in the bag (``custom_data
['marine.vehicle']``), so eval, compare, replay, golden and reports read it from there.

Adding a vehicle: write its home and its entry module, and add one line to :data:`VEHICLE_MODULES`.
An unknown vehicle is a :class:`~marine_msgs_py.errors.ParameterError` that lists the known ones.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec

__all__ = ["NodeEntry", "VEHICLE_MODULES", "VehicleSpec", "get_vehicle", "known_vehicles", "resolve"]

#: vehicle name -> module holding its ``VEHICLE`` entry (imported on first use).
VEHICLE_MODULES: dict[str, str] = {
    "xauv": "marine_tools.vehicles.xauv",
    "rov5": "marine_tools.vehicles.rov5",
    "uvms": "marine_tools.vehicles.uvms",
    "target5": "marine_tools.vehicles.target5",
    "arm6": "marine_tools.vehicles.arm6",
}


@dataclass(frozen=True)
class NodeEntry:
    """One node a vehicle's scenarios start: its scenario section, its class (``module:Class``) and
    the parameters it declares given its section's values (the scenario loader refuses any other name;
    ``tests/test_registry.py`` checks that the node declares exactly these)."""

    section: str
    node_class: str
    parameters: Callable[[Mapping[str, Any]], tuple[ParameterSpec, ...]]


@dataclass(frozen=True)
class VehicleSpec:
    """What the tools need to know about one vehicle (see the module docstring)."""

    name: str
    title: str
    home: str                                    # package of the vehicle home (marine_vehicles.<name>)
    description_file: str                        # YAML table in the home
    nodes: Mapping[str, NodeEntry]               # "package/executable" -> section, class
    golden_duration: float                       # sim seconds of its golden bags
    method_labels: Mapping[str, str]             # controller ``method`` -> paper table column
    default_method: str                          # the method a scenario without ``controller.method`` runs
    evaluate: Callable[..., Any]                 # (RunData, *, window, band, tail) -> VehicleEvaluation
    in_process: str                              # ``module:function`` running a scenario without DDS
    actuator_names: tuple[str, ...] = ()         # names in actuators/command and actuators/applied
    report: str = ""                             # console script of its paper report, if any
    cases: Callable[[str], str | None] = field(default=lambda name: None)   # scenario name -> paper case
    #: For a vehicle without ROS nodes yet: section -> parameters its in-process run reads (scenarios
    #: with ``executables: []``); empty for the vehicles that run as nodes.
    in_process_sections: Mapping[str, Callable[[Mapping[str, Any]], tuple[ParameterSpec, ...]]] = \
        field(default_factory=dict)
    #: ``module:function`` (bag path, *, plots) -> report text, for a vehicle whose bags hold no
    #: odometry (``marine-eval`` calls it instead of its odometry-based reader); "" for the others.
    bag_report: str = ""
    #: ``module:function`` ``(scenario, window) -> {metric: value}``: one campaign run in process and its
    #: metrics (``marine_tools.campaign``, errors over ``window`` (t0, t1) s or the whole run for None);
    #: "" for a vehicle campaigns cannot run yet.
    campaign_run: str = ""
    campaign_metrics: tuple[str, ...] = ()       # the metric names ``campaign_run`` returns

    def method_label(self, method: str) -> str:
        """The paper's column of ``method`` (the default method's where the scenario names none)."""
        key = method or self.default_method
        try:
            return self.method_labels[key]
        except KeyError:
            msg = f"vehicle {self.name!r}: controller method {key!r} is not one of {sorted(self.method_labels)}"
            raise ParameterError(msg) from None

    def node(self, executable: str) -> NodeEntry:
        """The entry of ``package/executable``; ParameterError listing this vehicle's nodes otherwise."""
        try:
            return self.nodes[executable]
        except KeyError:
            msg = f"vehicle {self.name!r} has no node {executable!r} (known: {sorted(self.nodes)})"
            raise ParameterError(msg) from None


def known_vehicles() -> tuple[str, ...]:
    """Names of every registered vehicle."""
    return tuple(VEHICLE_MODULES)


def get_vehicle(name: str) -> VehicleSpec:
    """The registry entry of vehicle ``name``; ParameterError listing the known vehicles otherwise."""
    module = VEHICLE_MODULES.get(name)
    if module is None:
        msg = f"unknown vehicle {name!r}: known vehicles are {list(VEHICLE_MODULES)}"
        raise ParameterError(msg)
    spec = importlib.import_module(module).VEHICLE
    if not isinstance(spec, VehicleSpec) or spec.name != name:
        msg = f"{module}.VEHICLE is not the VehicleSpec of {name!r}"
        raise ParameterError(msg)
    return spec


def resolve(target: str) -> Any:
    """The object named ``module:attribute`` (node classes and runners are imported only when used)."""
    module, sep, attribute = target.partition(":")
    if not sep:
        msg = f"{target!r} is not written 'module:attribute'"
        raise ParameterError(msg)
    return getattr(importlib.import_module(module), attribute)
