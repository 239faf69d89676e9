"""Registry of the seed 001 dynamics laws, keyed by the controller's ``method`` parameter.

Every entry is a frozen config class (``PARAMETERS``, ``from_parameters`` raising ParameterError
with the broken rule) and the core :class:`~controller_nodes.target5_pntsmc.Target5Law`, whose
``step(stamp_ns, *, eta, nu, los, los_rate, eps, eps_dot, zeta, zeta_dot)`` returns a
:class:`~controller_nodes.contracts.Target5ControlOutput` (Protocol :class:`~controller_nodes.contracts.Target5Law`).
The controller node and the in-process loop pick a law by name only.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

from controller_nodes.contracts import Target5ControlOutput
from controller_nodes.target5_pntsmc import PNTSMCConfig, PTSMCConfig, Target5Law, TSMCConfig
from marine_msgs_py.parameters import ParameterSpec, choose
from marine_msgs_py.target5_topics import TARGET_ZERO_THRUST

__all__ = ["LawSpec", "TARGET5_LAWS", "controller_step", "law_spec", "make_law"]


class LawSpec(NamedTuple):
    """One registry entry: config class, core class, what it is."""

    config_class: Any
    core_class: Any
    description: str

    @property
    def parameters(self) -> tuple[ParameterSpec, ...]:
        """The law's parameter schema."""
        return tuple(self.config_class.PARAMETERS)

    @property
    def raw_errors(self) -> bool:
        """True if the law runs on raw errors (guidance ``error_transform: none``)."""
        return bool(self.config_class.RAW_ERRORS)


TARGET5_LAWS: dict[str, LawSpec] = {
    "pntsmc": LawSpec(PNTSMCConfig, Target5Law, "prescribed-performance NTSMC + RBF, eq. (29)-(43) (proposed)"),
    "ptsmc": LawSpec(PTSMCConfig, Target5Law, "prescribed-performance NTSMC without RBF (baseline)"),
    "tsmc": LawSpec(TSMCConfig, Target5Law, "NTSMC on raw errors (baseline)"),
}


def law_spec(method: str) -> LawSpec:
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
