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
from typing import Any

from controller_nodes.arm6_aftsmc import AFTSMC, AFTSMCConfig
from controller_nodes.arm6_ftppsmc import FTPPSMCIS, FTPPSMCConfig
from controller_nodes.arm6_nftsmc import NFTSMC, NFTSMCConfig
from controller_nodes.contracts import Arm6Law, LawSpec
from marine_msgs_py.parameters import choose

__all__ = ["ARM6_LAWS", "law_spec", "make_law"]




#: method name -> law.
ARM6_LAWS: dict[str, LawSpec] = {
    "ftppsmc_is": LawSpec(FTPPSMCConfig, FTPPSMCIS, "FT-PP-SMC-IS, SPEC 8.4 reconstruction (proposed method)"),
    "nftsmc": LawSpec(NFTSMCConfig, NFTSMC, "non-singular fast terminal SMC, ref. [27] family"),
    "aftsmc": LawSpec(AFTSMCConfig, AFTSMC, "adaptive fast terminal SMC, ref. [28] family"),
}


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, ARM6_LAWS)


def make_law(method: str, parameters: Mapping[str, Any]) -> Arm6Law:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    law: Arm6Law = spec.core_class(spec.config_class.from_parameters(parameters))
    return law
