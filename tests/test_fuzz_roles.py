"""A small sample of bench/fuzz_roles.py (the at-scale run prints its counts): generated inputs into every
component (every role of every vehicle, every method its scenarios run) and input channel end in a clean
rejection or a finite output, and one extreme finite sample leaves every core working; the shared refusal
pattern (marine_msgs_py/component.py); and the defects the at-scale run found stay fixed (sig^r overflowing, a
plant integration breaking down on an infinite state)."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

from marine_msgs_py.component import MAX_STATE_MAGNITUDE, Checkpoint, PlantDiverged, finite_state, step_plant
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import sig
from marine_msgs_py.registry import get_vehicle, known_vehicles
from marine_msgs_py.stamps import StampOrder
from marine_tools.components import build_components
from marine_tools.scenario import load_scenario

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from fuzz_roles import ExtremeTally, Tally, fuzz_vehicle  # a bench script, found through the path above


@pytest.mark.parametrize("vehicle", known_vehicles())
def test_generated_inputs_end_in_a_rejection_or_a_finite_output(vehicle: str) -> None:
    """Every role of the vehicle (the registry's) and every method its scenarios run: generated inputs into each
    component and channel end in a clean rejection or a finite output, a refused step leaves the component
    accepting the next valid set, and one extreme finite sample (+-1e308) leaves the next five normal steps
    accepted, with the outputs of a twin that never saw it when it was refused."""
    results = fuzz_vehicle(vehicle, 150, 150, seed=7)
    roles = {target.split(" ")[0].split("[")[0] for target in results if target.endswith("step")}
    assert roles == set(get_vehicle(vehicle).roles)
    tallies = [t for t in results.values() if isinstance(t, Tally)]
    assert tallies and all(t.tried for t in tallies)
    failures = {target: t.failures[:2] for target, t in results.items() if t.failures}
    assert not failures
    assert sum(t.rejected for t in tallies) and sum(t.accepted for t in tallies)
    assert all(t.recovered == t.refusals_probed for t in tallies)
    extreme = [t for t in results.values() if isinstance(t, ExtremeTally)]
    assert all(t.kept_working == t.cases and t.as_twin == t.refused for t in extreme)
    assert sum(t.refused for t in extreme) > 0


def test_a_refused_step_puts_the_state_back() -> None:
    """The shared pattern: a checkpoint of the attributes a step advances in place, restored when the new state
    is not finite or far outside any motion (beyond MAX_STATE_MAGNITUDE), kept otherwise."""
    class Core:
        def __init__(self) -> None:
            self.integral = [1.0, 2.0]
            self.order = StampOrder()

        def step(self, stamp_ns: int, x: float) -> float:
            checkpoint = Checkpoint(self, ("integral", "order"))
            self.order.admit(stamp_ns)
            self.integral[0] += x * x
            checkpoint.keep_if_finite(f"state at {stamp_ns} ns", self.integral[0] * 2.0)
            return self.integral[0]

    core = Core()
    for x in (1e200, 1e76, math.inf):
        with pytest.raises(MessageRejected, match="would not be finite"):
            core.step(1, x)
        assert core.integral == [1.0, 2.0] and core.order.last_ns is None
    assert core.step(1, 1.0) == 2.0 and core.order.last_ns == 1
    assert finite_state(1.0, [2.0, (MAX_STATE_MAGNITUDE,)], {"a": -3.0}, np.zeros(3))
    assert not finite_state(np.array([1.0, math.nan])) and not finite_state([1e151]) and not finite_state(-math.inf)


def test_sig_of_a_huge_value_is_infinite_not_an_exception() -> None:
    assert sig(1e200, 2.0) == math.inf and sig(-1e200, 2.0) == -math.inf
    assert sig(4.0, 0.5) == 2.0 and sig(-4.0, 0.5) == -2.0


def test_a_plant_whose_integration_breaks_down_ends_the_run_as_diverged() -> None:
    """rov5 without wrench limits, held at 1e308 N: the state goes to infinity within the period and math.cos
    raises; step_plant turns that into PlantDiverged (the node exits 1, the runner raises), not a ValueError."""
    _, plant, _ = build_components(load_scenario("rov5_ndob"))
    plant.hold((1e308, 1e308, 1e308, 1e308, 1e308))
    with pytest.raises(PlantDiverged, match="plant integration failed|non-finite"):
        for _ in range(5):
            step_plant(plant)
            plant.publish()
