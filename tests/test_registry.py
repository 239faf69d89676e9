"""The vehicle registry and the one scenario loader (docs/PIPELINE.md, "Scenarios"): vehicles are looked up,
never guessed; every section is checked against the parameters its node declares (and the registry says
exactly what the node declares: checked by building each node).  That every vehicle's entry, roles and
scenarios are well formed is the conformance suite's (``tests/conformance``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from rclpy.parameter import Parameter

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.registry import get_vehicle, known_vehicles
from marine_tools.scenario import RECORDER_EXECUTABLE, find_scenario, known_scenarios, load_scenario, section_parameters

SHIPPED = sorted(known_scenarios())


def test_unknown_vehicle_is_an_error_listing_the_known_ones() -> None:
    with pytest.raises(ParameterError, match=r"unknown vehicle 'sub': known vehicles are \[.*'rov5'.*'xauv'"):
        get_vehicle("sub")
    assert set(known_vehicles()) >= {"xauv", "rov5"}
    assert get_vehicle("rov5").method_label("afsmc") == "AFSMC"
    with pytest.raises(ParameterError, match="method 'pid' is not one of"):
        get_vehicle("xauv").method_label("pid")


def _edited(tmp_path: Path, name: str, old: str, new: str) -> Path:
    text = find_scenario(name).read_text()
    assert old in text
    path = tmp_path / f"{name}.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(("name", "old", "new", "match"), [
    ("xauv_case2", "    vehicle: xauv\n", "", "'scenario.vehicle' is missing"),
    ("xauv_case2", "    vehicle: xauv\n", "    vehicle: rov5\n",
     "vehicle 'rov5' has no node 'plant_sim_node/xauv_plant'"),
    ("rov5_smc", "    vehicle: rov5\n", "    vehicle: glider\n", "unknown vehicle 'glider'"),
    ("xauv_case2", "    c1: 0.01\n", "    c1: 0.01\n    gain_typo: 1.0\n",
     r"section 'controller' has unknown parameters \['gain_typo'\]"),
    ("rov5_ndob", "    control_period: 0.01\n", "    control_period: 0.01\n    control_periode: 0.01\n",
     r"section 'plant' has unknown parameters \['control_periode'\]"),
    ("rov5_smc", "plant:\n", "observer:\n  ros__parameters: {}\nplant:\n", "section 'observer' configures no node"),
])
def test_loader_refuses_what_no_node_declares(tmp_path: Path, name: str, old: str, new: str, match: str) -> None:
    with pytest.raises(ParameterError, match=match):
        load_scenario(_edited(tmp_path, name, old, new))


def _node(vehicle: str, exe: str, context: Any, values: dict[str, Any]) -> Any:
    """The generic node ``exe`` (a role executable or an alias) of ``vehicle`` starts as, with ``values`` given."""
    from marine_msgs_py.component_node import ComponentNode
    from plant_sim_node.plant_node import PlantNode

    role, defaults = get_vehicle(vehicle).executable(exe)
    overrides = [Parameter(k, value=list(v) if isinstance(v, tuple) else v) for k, v in values.items()]
    if role.role == "plant":
        return PlantNode("plant", vehicle=vehicle, defaults=defaults, context=context, parameter_overrides=overrides)
    return ComponentNode(role.role, vehicle=vehicle, defaults=defaults, context=context, parameter_overrides=overrides)


@pytest.mark.ros
@pytest.mark.parametrize("name", SHIPPED)
def test_registry_parameters_are_what_each_node_declares(context: Any, name: str) -> None:
    scenario = load_scenario(name)
    declared = section_parameters(scenario)
    started = [exe for exe in scenario.executables if exe != RECORDER_EXECUTABLE]
    assert started and set(scenario.nodes) <= set(declared)
    for section, (exe, _, _) in scenario.nodes.items():
        values = {k: v for k, v in scenario.parameters(section).items() if k != "use_sim_time"}
        node = _node(scenario.vehicle, exe, context, values)
        try:
            assert node.get_name() == section, exe
            assert sorted(s.name for s in node._specs) == sorted(s.name for s in declared[section]), exe
            assert node.health.flags["unknown_parameters"] == "", exe
        finally:
            node.destroy_node()
