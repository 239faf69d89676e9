"""Registry of the UVMS laws (seed 003), keyed by the controller's ``method`` parameter.

Every law is a core with a frozen config (``PARAMETERS``, ``from_parameters``) and
``step(stamp_ns, *, position, velocity, reference_position, reference_velocity,
reference_acceleration)`` (model order) returning :class:`~controller_nodes.uvms_common.UVMSLawOutput`
(generalized force and sliding surfaces), raising MessageRejected (state unchanged) on NaN/Inf,
wrong sizes or a stamp not later than the previous one.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple, Protocol

import numpy as np

from controller_nodes.uvms_common import UVMSLawOutput
from controller_nodes.uvms_msismc import MSISMC, MSISMCConfig
from controller_nodes.uvms_smc import SMC, SMCConfig
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import ParameterSpec

__all__ = ["UVMSLaw", "UVMS_LAWS", "UVMSLawSpec", "law_spec", "make_law"]


class UVMSLaw(Protocol):
    """The common step signature of the UVMS laws."""

    def step(
        self,
        stamp_ns: int,
        *,
        position: Sequence[float] | np.ndarray,
        velocity: Sequence[float] | np.ndarray,
        reference_position: Sequence[float] | np.ndarray,
        reference_velocity: Sequence[float] | np.ndarray,
        reference_acceleration: Sequence[float] | np.ndarray,
    ) -> UVMSLawOutput: ...


class UVMSLawSpec(NamedTuple):
    """One registry entry: the config class (with ``PARAMETERS``) and the core class."""

    config_class: Any
    core_class: Any
    description: str

    @property
    def parameters(self) -> tuple[ParameterSpec, ...]:
        """The law's parameter schema."""
        return tuple(self.config_class.PARAMETERS)


UVMS_LAWS: dict[str, UVMSLawSpec] = {
    "msismc": UVMSLawSpec(
        MSISMCConfig, MSISMC, "multi-surface integral SMC with PID surfaces, eq. (18)-(32) (proposed)"
    ),
    "smc": UVMSLawSpec(SMCConfig, SMC, "conventional SMC, s = e_dot + lambda e (baseline)"),
}


def law_spec(method: str) -> UVMSLawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    try:
        return UVMS_LAWS[method]
    except KeyError:
        msg = f"parameter 'method' = {method!r} breaks the rule method in {tuple(UVMS_LAWS)}"
        raise ParameterError(msg) from None


def make_law(method: str, parameters: Mapping[str, Any]) -> UVMSLaw:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters))
