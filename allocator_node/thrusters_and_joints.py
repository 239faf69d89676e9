"""Allocation of a generalized force over the thrusters of a planar floating base and the joint motors of
its arm: three thrusters (an invertible B) and two joints, each effort within its limit.

thrusts = B^-1 R(theta0)^T [F_x, F_y, M0]: the base part of the generalized force (world-frame F_x,
F_y and the moment M0) turned into the base frame and split over the three thrusters (seed 003's layout:
T1, T2 along x_b at y_b = +-R, T3 along y_b; marine_vehicles/uvms/README.md, "Inputs and limits");
tau1, tau2 pass through.  Each effort is clipped to its limit on the command itself; what could not be
delivered is reported as the unallocated generalized force (PX4's "unallocated torque").  The layout
(B, the actuator names, the generalized force of a set of efforts) is injected
(:class:`ThrusterJointLayout`).  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple, Protocol

import numpy as np

from marine_msgs_py.arrays import finite_array
from marine_msgs_py.component import require_finite_state
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_scalar
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters

__all__ = [
    "ALLOCATOR_PARAMETERS", "AllocationResult", "ThrusterJointAllocator", "ThrusterJointAllocatorConfig",
    "ThrusterJointLayout",
]

ALLOCATOR_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("max_thrust", 500.0, "|T_i| limit per thruster (N); 0 = no limit", 0.0, 1e9),
    ParameterSpec("max_joint_torque", 20.0, "|tau_i| limit per joint (N m); 0 = no limit", 0.0, 1e9),
)


class ThrusterJointLayout(Protocol):
    """Where the actuators of a planar floating base with a two-joint arm act."""

    @property
    def actuator_names(self) -> tuple[str, ...]:
        """The three thrusters, then the two joints."""

    def thruster_matrix(self) -> np.ndarray:
        """B: thrusts -> base-frame (F_xb, F_yb, M0), invertible."""

    def generalized_force(self, theta0: float, efforts: Sequence[float] | np.ndarray) -> np.ndarray:
        """The generalized force (model order) the efforts deliver at base pitch ``theta0``."""


class AllocationResult(NamedTuple):
    """Efforts (three thrusters N, two joints N m), the generalized force they deliver and the remainder."""

    efforts: np.ndarray
    delivered: np.ndarray  # generalized force, model order
    unallocated: np.ndarray  # demanded - delivered
    saturated: tuple[bool, ...]


@dataclass(frozen=True)
class ThrusterJointAllocatorConfig:
    """Layout and limits (inf = none); checked in ``__post_init__``."""

    layout: ThrusterJointLayout
    limits: np.ndarray

    PARAMETERS = ALLOCATOR_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses limits that are not one positive value (inf: none) per actuator, however the config is built."""
        check_entries("limits", tuple(self.limits), self.layout.actuator_names, "> 0")

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], layout: ThrusterJointLayout) -> ThrusterJointAllocatorConfig:
        """From a flat parameter mapping and the layout (ParameterError naming the broken rule; checked in
        ``__post_init__``)."""
        p = resolve_parameters(ALLOCATOR_PARAMETERS, given)
        thrust = p["max_thrust"] or math.inf
        joint = p["max_joint_torque"] or math.inf
        return cls(layout, np.array([thrust] * 3 + [joint] * 2))


class ThrusterJointAllocator:
    """Stateless: the thruster matrix is inverted once."""

    def __init__(self, config: ThrusterJointAllocatorConfig) -> None:
        self.config = config
        self._b_inv = np.linalg.inv(config.layout.thruster_matrix())

    def allocate(self, *, theta0: float, tau: Sequence[float] | np.ndarray) -> AllocationResult:
        """Efforts for the generalized force ``tau`` (model order) at base pitch ``theta0``; MessageRejected when
        the efforts, what they deliver or the remainder would not be finite."""
        th = finite_scalar("theta0", theta0)
        demand = finite_array("generalized force", tau, 5)
        c, s = math.cos(th), math.sin(th)
        base = np.array([c * demand[0] + s * demand[1], -s * demand[0] + c * demand[1], demand[2]])
        raw = np.concatenate((self._b_inv @ base, demand[3:5]))
        efforts = np.clip(raw, -self.config.limits, self.config.limits)
        if not np.all(np.isfinite(efforts)):
            msg = f"allocation of {demand.tolist()} is not finite"
            raise MessageRejected(msg)
        delivered = self.config.layout.generalized_force(th, efforts)
        unallocated = demand - delivered
        require_finite_state(f"allocation of {demand.tolist()}", delivered, unallocated)
        return AllocationResult(efforts, delivered, unallocated, tuple(bool(x) for x in raw != efforts))
