"""The XAUV and seed 004 plant configs validate themselves: a config built directly, or changed with
``dataclasses.replace``, cannot skip the rules ``from_parameters`` enforces (marine_vehicles/xauv/README.md and
marine_vehicles/rov5/README.md give the parameters and their ranges)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import pytest

from marine_msgs_py.errors import ParameterError
from marine_vehicles.rov5.plant import ROV5PlantConfig
from marine_vehicles.xauv.plant import XAUVPlantConfig

XAUV = XAUVPlantConfig.from_parameters({})
ROV5 = ROV5PlantConfig.from_parameters({})


def test_valid_configs_survive_replace() -> None:
    assert dataclasses.replace(XAUV) == XAUV
    assert dataclasses.replace(ROV5) == ROV5


@pytest.mark.parametrize(("change", "rule"), [
    ({"initial_fins": (0.7, 0.0, 0.0, 0.0)}, "4 angles within"),
    ({"initial_fins": (0.0, 0.0, 0.0)}, "4 angles within"),
    ({"initial_state": (0.0, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0)}, r"\|theta\| < pi/2"),
    ({"initial_state": (0.0,) * 9}, "expected 10"),
    ({"initial_state": (math.nan,) + (0.0,) * 9}, "must be finite"),
    ({"substeps": 0}, "substeps >= 1"),
    ({"control_period_ns": 0}, "control_period > 0"),
    ({"duration_ns": -1}, "duration >= 0"),
])
def test_xauv_config_refuses_broken_rules(change: dict[str, Any], rule: str) -> None:
    with pytest.raises(ParameterError, match=rule):
        dataclasses.replace(XAUV, **change)


def test_xauv_disturbance_refuses_broken_rules() -> None:
    d = XAUV.disturbance
    with pytest.raises(ParameterError, match="non-empty and increasing"):
        dataclasses.replace(d, segment_ends=(2.0, 1.0))
    with pytest.raises(ParameterError, match="5 channels|channels, expected"):
        dataclasses.replace(d, channels=d.channels[:4])
    with pytest.raises(ParameterError, match=r"inertias\[q\] > 0"):
        dataclasses.replace(d, inertias=(1.0, 1.0, 1.0, 0.0, 1.0))
    ch = d.channels[0]
    with pytest.raises(ParameterError, match="at least one value"):
        dataclasses.replace(ch, coefficients=())
    with pytest.raises(ParameterError, match="finite"):
        dataclasses.replace(ch, sin_amplitude=math.inf)
    with pytest.raises(ParameterError, match="square_index"):
        dataclasses.replace(ch, square_index=5)


@pytest.mark.parametrize(("change", "rule"), [
    ({"max_wrench": (0.0, math.inf, math.inf, math.inf, math.inf)}, r"max_wrench\[X\] > 0"),
    ({"max_wrench": (-1.0,) * 5}, r"max_wrench\[X\] > 0"),
    ({"damping_uncertainty": 11.0}, "uncertainty.damping <= 10"),
    ({"coriolis_uncertainty": -1.5}, "-1.0 <= uncertainty.coriolis"),
    ({"initial_state": (0.0, 0.0, 0.0, -1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)}, r"\|theta\| < pi/2"),
    ({"initial_state": (0.0,) * 9 + (math.inf,)}, "must be finite"),
    ({"substeps": 0}, "substeps >= 1"),
    ({"duration_ns": -5}, "duration >= 0"),
])
def test_rov5_config_refuses_broken_rules(change: dict[str, Any], rule: str) -> None:
    with pytest.raises(ParameterError, match=rule):
        dataclasses.replace(ROV5, **change)


def test_rov5_disturbance_refuses_broken_rules() -> None:
    d = ROV5.disturbance
    with pytest.raises(ParameterError, match="disturbance.constant"):
        dataclasses.replace(d, constant=(1.0, math.nan, 0.0, 0.0, 0.0))
    with pytest.raises(ParameterError, match="disturbance.sin_phase"):
        dataclasses.replace(d, sin_phase=(0.0,) * 4)
