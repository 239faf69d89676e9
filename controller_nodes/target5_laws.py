"""Registry of the seed 001 dynamics laws, keyed by the controller's ``method`` parameter.

Every entry is a frozen config class (``PARAMETERS``, ``from_parameters`` raising ParameterError
with the broken rule) and the core :class:`~controller_nodes.target5_pntsmc.Target5Law`, whose
``step(stamp_ns, *, eta, nu, los, los_rate, eps, eps_dot, zeta, zeta_dot)`` returns a
:class:`~controller_nodes.contracts.Target5ControlOutput` (Protocol :class:`~controller_nodes.contracts.Target5Law`).
The controller node and the in-process loop pick a law by name only.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from controller_nodes.contracts import LawSpec, Target5ControlOutput
from controller_nodes.target5_pntsmc import PNTSMCConfig, PTSMCConfig, Target5Law, TSMCConfig
from marine_msgs_py.parameters import choose
from marine_msgs_py.target5_topics import TARGET_ZERO_THRUST

__all__ = ["Target5LawSpec", "TARGET5_LAWS", "controller_step", "law_spec", "make_law"]


class Target5LawSpec(LawSpec):
    """A seed 001 law registry entry: whether the law runs on raw errors as well."""

    @property
    def raw_errors(self) -> bool:
        """True if the law runs on raw errors (guidance ``error_transform: none``)."""
        return bool(self.config_class.RAW_ERRORS)


TARGET5_LAWS: dict[str, Target5LawSpec] = {
    "pntsmc": Target5LawSpec(PNTSMCConfig, Target5Law, "prescribed-performance NTSMC + RBF, eq. (29)-(43) (proposed)"),
    "ptsmc": Target5LawSpec(PTSMCConfig, Target5Law, "prescribed-performance NTSMC without RBF (baseline)"),
    "tsmc": Target5LawSpec(TSMCConfig, Target5Law, "NTSMC on raw errors (baseline)"),
}


def law_spec(method: str) -> Target5LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, TARGET5_LAWS)


def make_law(method: str, parameters: Mapping[str, Any]) -> Target5Law:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters))


def controller_step(law: Target5Law, stamp_ns: int, *, target_status: int, **inputs: Any) -> Target5ControlOutput:
    """One controller step as the node and the in-process loop do it: the law's output, or a zero
    wrench (law not stepped) when the guidance reports zero thrust (no valid target for too long)."""
    if target_status == TARGET_ZERO_THRUST:
        zero = (0.0, 0.0, 0.0, 0.0)
        return Target5ControlOutput(stamp_ns=stamp_ns, wrench=zero, demand=zero, surfaces=zero, estimate=zero,
                                    saturated=False)
    return law.step(stamp_ns, **inputs)
