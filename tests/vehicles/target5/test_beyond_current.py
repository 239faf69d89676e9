"""Beyond the paper: the seed 001 plant (the seed 004 model driven by (X, Z, M, N), no sway thrust) in an
ocean current, Fossen's relative-velocity model (marine_vehicles/target5/README.md, "The plant in a
current"); the plant node's current topics: tests/test_plant_nodes.py."""

from __future__ import annotations

import pytest

from marine_vehicles.target5.plant import Target5Plant, Target5PlantConfig
from plant_sim_node.ocean_current import body_current, relative_velocity

CURRENT = (0.1, 0.3, 0.02)   # NED, m/s
PLANT, CONFIG = Target5Plant, Target5PlantConfig
COMMAND = (20.0, -3.0, 1.0, 2.0)           # (X, Z, M, N): no sway actuator


def test_motion_relative_to_a_constant_current_is_the_still_water_motion() -> None:
    """Run the plant once in still water and once in CURRENT started with nu + nu_c."""
    state = (0.0, 1.0, 1.5, 0.05, 0.3, 0.5, 0.1, 0.0, 0.01, 0.02)
    still = PLANT(CONFIG.from_parameters({"initial_state": list(state)}))
    uc, vc, wc = body_current(state, CURRENT)
    moving_state = [*state[:5], state[5] + uc, state[6] + vc, state[7] + wc, state[8], state[9]]
    moving = PLANT(CONFIG.from_parameters({"initial_state": moving_state, "current.velocity": list(CURRENT)}))
    for _ in range(400):
        still.step(COMMAND)
        moving.step(COMMAND)
    t = still.time
    for i in range(3):   # position = still-water position + V_c t
        assert moving.state[i] - still.state[i] == pytest.approx(CURRENT[i] * t, abs=1e-7)
    assert moving.state[3:5] == pytest.approx(still.state[3:5], abs=1e-8)
    assert relative_velocity(moving.state, moving.state[5:10], CURRENT) == pytest.approx(still.state[5:10], abs=1e-8)
    assert moving.state[6] != pytest.approx(still.state[6], abs=1e-3)   # the ground velocity does differ
