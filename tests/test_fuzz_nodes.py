"""A small sample of bench/fuzz_nodes.py (the at-scale run prints its counts): generated messages into the input
handlers of every role node of every vehicle, through their rclpy callbacks (no DDS), end in a rejection
counted on diagnostics or a finite output, never in an exception; the node keeps stepping on valid messages."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from marine_msgs_py.registry import get_vehicle, known_vehicles

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from fuzz_nodes import NodeTally, _build, _capture, _handlers, fuzz_vehicle  # a bench script (path above)
from fuzz_roles import coverage_scenarios, record_run

pytestmark = pytest.mark.ros


@pytest.mark.parametrize("vehicle", known_vehicles())
def test_generated_messages_end_in_a_counted_rejection_or_a_finite_output(vehicle: str) -> None:
    results = fuzz_vehicle(vehicle, 12, seed=3, one_per_role=True)
    assert {label.split("[")[0] for label in results} == set(get_vehicle(vehicle).roles)
    failures = {label: t.failures[:2] for label, t in results.items() if t.failures}
    assert not failures
    handlers = [h for t in results.values() for h in t.handlers.values()]
    assert handlers and all(h.sent >= 12 for h in handlers)
    assert all(h.rejected <= h.sent for h in handlers) and sum(h.rejected for h in handlers) > 0
    assert sum(t.published for t in results.values()) > 0


@pytest.mark.parametrize(("vehicle", "section"), [("rov5", "observer"), ("target5", "guidance"), ("uvms", "allocator")])
def test_the_valid_stream_is_valid(context, vehicle: str, section: str) -> None:
    """What the bench sends as valid (a lag-one input stamped a step earlier) is taken: one output set per step,
    no rejection; the counts of the bench mean what they say."""
    scenario, _ = coverage_scenarios(vehicle)[0]
    recorded = record_run(scenario, 26)
    node = _build(scenario, section, context)
    try:
        tally = NodeTally()
        _capture(node, tally)
        handlers = _handlers(node, node.component, recorded.written)
        period = recorded.run.plant_stage.core.clock.control_period_ns
        start = recorded.steps[section][0][0]
        for k in range(1, 11):
            for h in handlers:
                h.send(h.valid(start + (k - h.held) * period))
        assert not node.health.rejected
        assert tally.published == 10 * len(node.component.outputs) and not tally.failures
    finally:
        node.destroy_node()
