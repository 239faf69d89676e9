"""Registry of the UVMS laws (seed 003), keyed by the controller's ``method`` parameter.

Every law is a core with a frozen config (``PARAMETERS``, ``from_parameters``) and
``step(stamp_ns, *, position, velocity, reference_position, reference_velocity,
reference_acceleration)`` (model order) returning :class:`~controller_nodes.uvms_common.UVMSLawOutput`
(generalized force and sliding surfaces), raising MessageRejected (state unchanged) on NaN/Inf,
wrong sizes or a stamp not later than the previous one.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from controller_nodes.contracts import LawSpec
from controller_nodes.uvms_common import UVMSLawCore
from controller_nodes.uvms_msismc import MSISMC, MSISMCConfig
from controller_nodes.uvms_smc import SMC, SMCConfig
from marine_msgs_py.parameters import choose

__all__ = ["UVMSLaw", "UVMS_LAWS", "law_spec", "make_law"]


#: The common type of the UVMS laws (their shared step lives in the base class).
UVMSLaw = UVMSLawCore


UVMS_LAWS: dict[str, LawSpec] = {
    "msismc": LawSpec(
        MSISMCConfig, MSISMC, "multi-surface integral SMC with PID surfaces, eq. (18)-(32) (proposed)"
    ),
    "smc": LawSpec(SMCConfig, SMC, "conventional SMC, s = e_dot + lambda e (baseline)"),
}


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, UVMS_LAWS)


def make_law(method: str, parameters: Mapping[str, Any]) -> UVMSLaw:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters))
