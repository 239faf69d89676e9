"""The vehicle registry and the one scenario loader: vehicles are looked up, never guessed; every
section is checked against the parameters its node declares (and the registry says exactly what the
node declares: checked by building each node)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from rclpy.parameter import Parameter

from marine_msgs_py.errors import ParameterError
from marine_tools.registry import get_vehicle, known_vehicles, resolve
from marine_tools.scenario import load_scenario, scenario_dirs, section_parameters

SHIPPED = sorted(p.stem for p in (Path(__file__).resolve().parents[1] / "scenarios").glob("*.yaml"))


def test_unknown_vehicle_is_an_error_listing_the_known_ones() -> None:
    with pytest.raises(ParameterError, match=r"unknown vehicle 'sub'.*\['xauv', 'rov5'"):
        get_vehicle("sub")
    assert set(known_vehicles()) >= {"xauv", "rov5"}
    assert get_vehicle("rov5").method_label("afsmc") == "AFSMC"
    with pytest.raises(ParameterError, match="method 'pid' is not one of"):
        get_vehicle("xauv").method_label("pid")


def _edited(tmp_path: Path, name: str, old: str, new: str) -> Path:
    text = (scenario_dirs()[0] / f"{name}.yaml").read_text()
    assert old in text
    path = tmp_path / f"{name}.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(("name", "old", "new", "match"), [
    ("xauv_case2", "    vehicle: xauv\n", "", "'scenario.vehicle' is missing"),
    ("xauv_case2", "    vehicle: xauv\n", "    vehicle: rov5\n", "are not nodes of vehicle 'rov5'"),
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


@pytest.mark.ros
@pytest.mark.parametrize("name", SHIPPED)
def test_registry_parameters_are_what_each_node_declares(context: Any, name: str) -> None:
    scenario = load_scenario(name)
    vehicle = get_vehicle(scenario.vehicle)
    declared = section_parameters(scenario)
    for exe in scenario.executables:
        if exe not in vehicle.nodes:
            continue
        entry = vehicle.node(exe)
        values = {k: v for k, v in scenario.parameters(entry.section).items() if k != "use_sim_time"}
        node = resolve(entry.node_class)(context=context, parameter_overrides=[
            Parameter(k, value=list(v) if isinstance(v, tuple) else v) for k, v in values.items()])
        try:
            assert sorted(s.name for s in node._specs) == sorted(s.name for s in declared[entry.section]), exe
        finally:
            node.destroy_node()
