"""Registry of the XAUV dynamics laws (seed 002), keyed by the controller's ``method`` parameter.

Every law is a pure core with the same interface, so the controller node and the in-process loop
pick one by name and never know which:

* a frozen config class with ``PARAMETERS`` (a :class:`~marine_msgs_py.parameters.ParameterSpec`
  tuple) and ``from_parameters(mapping)`` raising ParameterError that names the rule broken;
* a core class built from that config, following :class:`controller_nodes.contracts.XAUVLaw`:
  ``step(stamp_ns, *, state, command, command_rates, estimate_forces)`` returning a
  :class:`~controller_nodes.contracts.ControlOutput` (``thrust`` X_T in N, ``tau_q`` and ``tau_r``
  in N m FRD, the surfaces), raising MessageRejected (state unchanged) on NaN/Inf inputs or a
  stamp not later than the previous one.

``state`` = [x, y, z, theta, psi, u, v, w, q, r] (NED/FRD), ``command`` = (u_d, q_d, r_d),
``command_rates`` = their time derivatives, ``estimate_forces`` = (F_u, M_q, M_r) of
``disturbance/estimate``.  To add a baseline (ISMC, fuzzy PID, backstepping), put its core in its
own module and add one entry to :data:`XAUV_LAWS`.  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from controller_nodes.contracts import LawSpec, XAUVLaw
from controller_nodes.xauv_backstepping import XAUVBackstepping, XAUVBacksteppingConfig
from controller_nodes.xauv_fttsmc import XAUVFTTSMC, XAUVFTTSMCConfig
from controller_nodes.xauv_fuzzy_pid import XAUVFuzzyPID, XAUVFuzzyPIDConfig
from controller_nodes.xauv_ismc import XAUVISMC, XAUVISMCConfig
from marine_msgs_py.parameters import choose

__all__ = ["LawSpec", "XAUV_LAWS", "law_spec", "law_uses_estimate", "make_law"]




#: method name -> law.  Baselines of seed 002 are added here by their own modules' authors.
XAUV_LAWS: dict[str, LawSpec] = {
    "fttsmc": LawSpec(XAUVFTTSMCConfig, XAUVFTTSMC, "FTTSMC + RBFNN, eq. (29)-(49) (proposed method)"),
    "ismc": LawSpec(XAUVISMCConfig, XAUVISMC, "adaptive integral SMC, Method 1 of Table 7 (ref. [39])"),
    "fuzzy_pid": LawSpec(XAUVFuzzyPIDConfig, XAUVFuzzyPID, "fuzzy PID, Method 2 of Table 7 (ref. [40])"),
    "backstepping": LawSpec(XAUVBacksteppingConfig, XAUVBackstepping, "backstepping, Method 3 of Table 7 (ref. [41])"),
}


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, XAUV_LAWS)


def make_law(method: str, parameters: Mapping[str, Any]) -> XAUVLaw:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters))


def law_uses_estimate(law: XAUVLaw) -> bool:
    """True unless the law's config switches the disturbance feed-forward off (``use_disturbance_estimate``
    false): then neither its node nor the in-process chain waits for ``disturbance/estimate``.  A law
    without the switch (fuzzy PID, model-free) keeps reading the topic, as before."""
    return bool(getattr(getattr(law, "config", None), "use_disturbance_estimate", True))
