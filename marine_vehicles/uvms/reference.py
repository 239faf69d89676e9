"""Reference generator of the UVMS cases (seed 003 sections 5.2-5.3; README.md, "Cases").

Per coordinate i, in the paper's order [theta0, theta1, theta2, x, y]:
q_d,i(t) = offset_i + a_i sin(w s t) + b_i cos(w s t), with the analytic first and second
derivatives, ``s`` = ``time_scale``.  The set point is the offset alone ([0, 0, 0, 3, 3]); the
paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t] is offset [0, 0, 1, 0, 0],
a = [0, 1, 0, 1, 0], b = [1, 0, -1, 0, 1], w = pi; ``uvms_track`` runs it at s = 1/4 (40 s, peak base
speed 0.79 m/s), ``uvms_track_paper_speed`` at s = 1.  Samples are returned in the model order (the reference node:
:data:`marine_vehicles.uvms.roles.REFERENCE`).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec, resolve_parameters
from marine_vehicles.uvms.description import model_from_paper

__all__ = ["REFERENCE_PARAMETERS", "UVMSReference", "UVMSReferenceConfig", "UVMSReferenceSample"]

REFERENCE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec(
        "offset", [0.0, 0.0, 0.0, 3.0, 3.0], "constant term, paper order [theta0 theta1 theta2 (rad) x y (m)]"
    ),
    ParameterSpec("sin_amplitude", [0.0] * 5, "a_i of sin(w s t), paper order"),
    ParameterSpec("cos_amplitude", [0.0] * 5, "b_i of cos(w s t), paper order"),
    ParameterSpec("frequency", math.pi, "w (rad/s)", 0.0, 1e4),
    ParameterSpec("time_scale", 1.0, "s: t -> s t (1/4 for uvms_track)", 1e-6, 1e3),
)


@dataclass(frozen=True)
class UVMSReferenceSample:
    """q_d, q_d_dot, q_d_ddot at one stamp, model order."""

    stamp_ns: int
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


@dataclass(frozen=True)
class UVMSReferenceConfig:
    """Validated reference parameters (paper-order vectors as given); checked in ``__post_init__``."""

    offset: tuple[float, ...]
    sin_amplitude: tuple[float, ...]
    cos_amplitude: tuple[float, ...]
    frequency: float
    time_scale: float

    PARAMETERS = REFERENCE_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses a reference that breaks the rules, however the config is built."""
        for name in ("offset", "sin_amplitude", "cos_amplitude"):
            value = getattr(self, name)
            if len(value) != 5 or not all(math.isfinite(x) for x in value):
                msg = (f"parameter '{name}' = {list(value)} must be 5 finite values "
                       "(paper order theta0 theta1 theta2 x y)")
                raise ParameterError(msg)
        if not (math.isfinite(self.frequency) and self.frequency >= 0.0):
            msg = f"parameter 'frequency' = {self.frequency} breaks the rule 0 <= frequency < inf"
            raise ParameterError(msg)
        if not (math.isfinite(self.time_scale) and self.time_scale > 0.0):
            msg = f"parameter 'time_scale' = {self.time_scale} breaks the rule 0 < time_scale < inf"
            raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> UVMSReferenceConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule; checked in ``__post_init__``)."""
        p = resolve_parameters(REFERENCE_PARAMETERS, given)
        return cls(
            tuple(p["offset"]), tuple(p["sin_amplitude"]), tuple(p["cos_amplitude"]), p["frequency"], p["time_scale"]
        )


class UVMSReference:
    """Samples the reference at integer-nanosecond stamps (stateless)."""

    def __init__(self, config: UVMSReferenceConfig) -> None:
        self.config = config
        self._offset = model_from_paper(config.offset)
        self._a = model_from_paper(config.sin_amplitude)
        self._b = model_from_paper(config.cos_amplitude)

    def step(self, stamp_ns: int) -> UVMSReferenceSample:
        """The reference at ``stamp_ns``."""
        if isinstance(stamp_ns, bool) or not isinstance(stamp_ns, int) or stamp_ns < 0:
            msg = f"stamp {stamp_ns!r} must be a non-negative integer of nanoseconds"
            raise MessageRejected(msg)
        w = self.config.frequency * self.config.time_scale
        phase = w * stamp_ns * 1e-9
        sn, cs = math.sin(phase), math.cos(phase)
        position = self._offset + self._a * sn + self._b * cs
        velocity = w * (self._a * cs - self._b * sn)
        acceleration = -w * w * (self._a * sn + self._b * cs)
        return UVMSReferenceSample(stamp_ns, position, velocity, acceleration)
