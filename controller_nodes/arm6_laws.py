"""Registry of the seed 000 arm laws, keyed by the controller's ``method`` parameter.

Every law is a pure core with the same interface, so the controller node and the in-process loop
pick one by name and never know which:

* a frozen config class with ``PARAMETERS`` (a :class:`~marine_msgs_py.parameters.ParameterSpec`
  tuple) and ``from_parameters(mapping)`` raising ParameterError that names the rule broken;
* a core class built from that config, with ``step(stamp_ns, *, position, velocity,
  reference_position, reference_velocity, reference_acceleration)`` returning an
  :class:`~controller_nodes.contracts.Arm6ControlOutput` (torque clipped to the limits), raising
  MessageRejected (state unchanged) on NaN/Inf inputs, wrong sizes or a stamp not later than the
  previous one.

No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

from controller_nodes.arm6_aftsmc import AFTSMC, AFTSMCConfig
from controller_nodes.arm6_ftppsmc import FTPPSMCIS, FTPPSMCConfig
from controller_nodes.arm6_nftsmc import NFTSMC, NFTSMCConfig
from controller_nodes.contracts import Arm6Law
from marine_msgs_py.parameters import ParameterSpec, choose

__all__ = ["ARM6_LAWS", "Arm6LawSpec", "law_spec", "make_law"]


class Arm6LawSpec(NamedTuple):
    """One registry entry: the config class (with ``PARAMETERS``) and the core class."""

    config_class: Any
    core_class: Any
    description: str

    @property
    def parameters(self) -> tuple[ParameterSpec, ...]:
        """The law's parameter schema."""
        return tuple(self.config_class.PARAMETERS)


#: method name -> law.
ARM6_LAWS: dict[str, Arm6LawSpec] = {
    "ftppsmc_is": Arm6LawSpec(FTPPSMCConfig, FTPPSMCIS, "FT-PP-SMC-IS, SPEC 8.4 reconstruction (proposed method)"),
    "nftsmc": Arm6LawSpec(NFTSMCConfig, NFTSMC, "non-singular fast terminal SMC, ref. [27] family"),
    "aftsmc": Arm6LawSpec(AFTSMCConfig, AFTSMC, "adaptive fast terminal SMC, ref. [28] family"),
}


def law_spec(method: str) -> Arm6LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, ARM6_LAWS)


def make_law(method: str, parameters: Mapping[str, Any]) -> Arm6Law:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    law: Arm6Law = spec.core_class(spec.config_class.from_parameters(parameters))
    return law
