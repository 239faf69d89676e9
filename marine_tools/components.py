"""The components of a scenario: every node's core built from its resolved parameters, and their channels.

What the in-process runner steps (:mod:`marine_tools.runner`) and what reads a bag back
(:func:`marine_tools.record.record_from_bag`: the channels of the scenario the bag stores).  No rclpy.
"""

from __future__ import annotations

from marine_msgs_py.channel import Channel
from marine_msgs_py.component import Component, PlantComponent
from marine_msgs_py.errors import ParameterError
from marine_tools.scenario import Scenario

__all__ = ["build_components", "channels_of_scenario"]


#: What :func:`build_components` returns: (plant section, plant component, {section: component}).
BuiltComponents = tuple[str, PlantComponent, dict[str, Component]]


def build_components(scenario: Scenario) -> BuiltComponents:
    """(plant section, plant component, {section: component}) of every node the scenario starts."""
    plant: tuple[str, PlantComponent] | None = None
    others: dict[str, Component] = {}
    for section, (_, role, _) in scenario.nodes.items():
        built = role.build(scenario.resolved(section))
        if role.role == "plant":
            plant = (section, built)
        else:
            others[section] = built
    if plant is None:
        msg = f"scenario {scenario.name}: starts no plant"
        raise ParameterError(msg)
    return plant[0], plant[1], others


def channels_of_scenario(scenario: Scenario) -> dict[str, Channel]:
    """``{topic: channel}`` of every topic the scenario's nodes read or write (side inputs included)."""
    _, plant, others = build_components(scenario)
    channels: dict[str, Channel] = {}
    for ch in (*plant.outputs.values(), *plant.applied.values(), plant.command.channel):
        channels.setdefault(ch.topic, ch)
    for component in others.values():
        for ch in (*component.outputs.values(), *(p.channel for p in component.inputs.values()),
                   *component.side_inputs.values()):
            channels.setdefault(ch.topic, ch)
    return channels
