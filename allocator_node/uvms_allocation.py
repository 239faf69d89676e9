"""Thruster allocation of the UVMS (SPEC 8.5): generalized force -> three thrusters + two joint torques.

thrusts = B^-1 R(theta0)^T [F_x, F_y, M0]: the base part of the generalized force (world-frame F_x,
F_y and the moment M0) turned into the base frame and split over T1, T2 (along x_b at y_b = +-R)
and T3 (along y_b); tau1, tau2 pass through.  Each effort is clipped to its limit on the command
itself; what could not be delivered is reported as the unallocated generalized force (PX4's
"unallocated torque").  No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from marine_msgs_py.arrays import finite_array
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.mathutils import finite_scalar
from marine_msgs_py.parameters import ParameterSpec, check_entries, resolve_parameters, vehicle_file_parameter
from marine_vehicles.uvms.description import UVMSDescription, load_uvms_description

__all__ = ["ALLOCATOR_PARAMETERS", "AllocationResult", "UVMSAllocator", "UVMSAllocatorConfig"]

ALLOCATOR_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("uvms.yaml"),
    ParameterSpec("max_thrust", 500.0, "|T_i| limit per thruster (N); 0 = no limit", 0.0, 1e9),
    ParameterSpec("max_joint_torque", 20.0, "|tau_i| limit per joint (N m); 0 = no limit", 0.0, 1e9),
)


class AllocationResult(NamedTuple):
    """Efforts (thruster1..3 N, joint1..2 N m), the generalized force they deliver and the remainder."""

    efforts: np.ndarray
    delivered: np.ndarray  # generalized force, model order
    unallocated: np.ndarray  # demanded - delivered
    saturated: tuple[bool, ...]


@dataclass(frozen=True)
class UVMSAllocatorConfig:
    """Geometry (from the description) and limits (inf = none); checked in ``__post_init__``."""

    description: UVMSDescription
    limits: np.ndarray

    PARAMETERS = ALLOCATOR_PARAMETERS

    def __post_init__(self) -> None:
        """Refuses limits that are not one positive value (inf: none) per actuator, however the config is built."""
        check_entries("limits", tuple(self.limits), self.description.actuator_names, "> 0")

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any]) -> UVMSAllocatorConfig:
        """From a flat parameter mapping (ParameterError naming the broken rule; checked in ``__post_init__``)."""
        p = resolve_parameters(ALLOCATOR_PARAMETERS, given)
        thrust = p["max_thrust"] or math.inf
        joint = p["max_joint_torque"] or math.inf
        return cls(load_uvms_description(p["vehicle_file"] or None), np.array([thrust] * 3 + [joint] * 2))


class UVMSAllocator:
    """Stateless: the thruster matrix is inverted once."""

    def __init__(self, config: UVMSAllocatorConfig) -> None:
        self.config = config
        self._b_inv = np.linalg.inv(config.description.thruster_matrix())

    def allocate(self, *, theta0: float, tau: Sequence[float] | np.ndarray) -> AllocationResult:
        """Efforts for the generalized force ``tau`` (model order) at base pitch ``theta0``."""
        th = finite_scalar("theta0", theta0)
        demand = finite_array("generalized force", tau, 5)
        c, s = math.cos(th), math.sin(th)
        base = np.array([c * demand[0] + s * demand[1], -s * demand[0] + c * demand[1], demand[2]])
        raw = np.concatenate((self._b_inv @ base, demand[3:5]))
        efforts = np.clip(raw, -self.config.limits, self.config.limits)
        if not np.all(np.isfinite(efforts)):
            msg = f"allocation of {demand.tolist()} is not finite"
            raise MessageRejected(msg)
        delivered = self.config.description.generalized_force(th, efforts)
        return AllocationResult(efforts, delivered, demand - delivered, tuple(bool(x) for x in raw != efforts))
