"""What every vehicle's evaluation returns (the shared half of ``marine-eval``'s per-vehicle step)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from marine_tools import evaluation as ev

__all__ = ["VehicleEvaluation"]


@dataclass
class VehicleEvaluation:
    """Error channels, paper figures and actuator figures of one run, as a vehicle entry computes them."""

    window: tuple[float, float] | None
    errors: dict[str, np.ndarray]
    paper: dict[tuple[str, str], float]          # (metric, channel) -> the paper's figure
    paper_label: str
    actuators: dict[str, float] = field(default_factory=dict)
    limits: ev.ActuatorLimitsCheck | None = None
