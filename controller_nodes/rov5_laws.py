"""Registry of the seed 004 tracking laws, keyed by the controller's ``method`` parameter.

Every law is a :class:`~controller_nodes.rov5_tracking.ROV5TrackingLaw` in its own module, built
from a :class:`~controller_nodes.rov5_tracking.ROV5ControllerConfig` whose ``gains`` is the law's
gains class (with ``PARAMETERS`` and ``from_resolved``), so the controller node and the in-process
loop pick one by name and never know which:

* ``ndob_bftsmc``, ``bftsmc``: :mod:`controller_nodes.rov5_ndob_bftsmc` (eq. (25)-(31));
* ``smc``: :mod:`controller_nodes.rov5_smc`;
* ``afsmc``: :mod:`controller_nodes.rov5_afsmc`.

To add a law, put its gains and core in their own module and add one entry to :data:`ROV5_LAWS`.
No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, NamedTuple

from controller_nodes.rov5_afsmc import AFSMCGains, AFSMCLaw
from controller_nodes.rov5_ndob_bftsmc import BFTSMCGains, BFTSMCLaw
from controller_nodes.rov5_smc import SMCGains, SMCLaw
from controller_nodes.rov5_tracking import ROV5ControllerConfig, ROV5TrackingLaw
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.parameters import (
    ParameterSpec,
    choose,
    resolve_parameters,
    vector_parameter,
    vehicle_file_parameter,
)
from marine_vehicles.rov5.model import load_rov5_description

__all__ = ["CONTROLLER_PARAMETERS", "LawSpec", "ROV5_LAWS", "controller_config", "law_spec", "make_controller"]


class LawSpec(NamedTuple):
    """One registry entry: the gains class (with ``PARAMETERS`` and ``from_resolved``) and the core class."""

    gains_class: Any
    core_class: type[ROV5TrackingLaw]
    description: str


#: method name -> law.
ROV5_LAWS: dict[str, LawSpec] = {
    "ndob_bftsmc": LawSpec(BFTSMCGains, BFTSMCLaw, "NDO-based backstepping finite-time SMC, eq. (25)-(31) (proposed)"),
    "bftsmc": LawSpec(BFTSMCGains, BFTSMCLaw, "the same law without the NDO estimate"),
    "smc": LawSpec(SMCGains, SMCLaw, "conventional first-order SMC on e2"),
    "afsmc": LawSpec(AFSMCGains, AFSMCLaw, "adaptive fuzzy SMC on e2"),
}

#: Every parameter of the controller: the common ones, then each law's (once per gains class).
CONTROLLER_PARAMETERS: tuple[ParameterSpec, ...] = (
    vehicle_file_parameter("rov5.yaml"),
    ParameterSpec("method", "ndob_bftsmc", f"tracking law, one of {', '.join(ROV5_LAWS)}", read_only=True),
    ParameterSpec("max_wrench", [0.0] * 5, "|X| |Y| |Z| |M| |N| limits of the demanded wrench (N, N m); 0 = none"),
    *(spec for gains in dict.fromkeys(entry.gains_class for entry in ROV5_LAWS.values()) for spec in gains.PARAMETERS),
)


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, ROV5_LAWS)


def controller_config(given: Mapping[str, Any]) -> ROV5ControllerConfig:
    """The validated config of a flat parameter mapping; only the selected method's gains are validated."""
    p = resolve_parameters(CONTROLLER_PARAMETERS, given)
    spec = law_spec(p["method"])
    limits = vector_parameter(p, "max_wrench", 5)
    if any(x < 0.0 for x in limits):
        msg = f"parameter 'max_wrench' = {limits} breaks the rule max_wrench >= 0 (0 = no limit)"
        raise ParameterError(msg)
    return ROV5ControllerConfig(
        description=load_rov5_description(p["vehicle_file"] or None),
        method=p["method"],
        max_wrench=tuple(math.inf if x == 0.0 else x for x in limits),  # type: ignore[arg-type]
        gains=spec.gains_class.from_resolved(p),
    )


def make_controller(config: ROV5ControllerConfig) -> ROV5TrackingLaw:
    """A fresh core of ``config.method``."""
    return law_spec(config.method).core_class(config)
