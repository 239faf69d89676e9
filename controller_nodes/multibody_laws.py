"""Registry of the multibody laws, keyed by the controller's ``method`` parameter.

Every law is a core with a frozen config (``PARAMETERS``, ``from_parameters(p, model)``) and
``step(stamp_ns, *, position, velocity, reference_position, reference_velocity,
reference_acceleration)`` (model order) returning :class:`~controller_nodes.multibody_law.MultibodyLawOutput`
(generalized force and sliding surfaces), raising MessageRejected (state unchanged) on NaN/Inf,
wrong sizes or a stamp not later than the previous one.  The nominal model is injected
(:class:`~controller_nodes.multibody_models.MultibodyModel`), and so are the actuators' limits of the
saturation safeguards (:class:`~controller_nodes.multibody_models.ActuatorAuthority`).

* ``msismc``: :mod:`controller_nodes.msismc` (seed 003 eq. (18)-(32), the proposed law);
* ``smc``: :mod:`controller_nodes.multibody_smc` (seed 003's baseline).

To add a law, put its config and core in their own module and add one entry to :data:`MULTIBODY_LAWS`.
No rclpy here.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from controller_nodes.law_table import LawSpec
from controller_nodes.msismc import MSISMC, MSISMCConfig
from controller_nodes.multibody_law import MultibodyLaw
from controller_nodes.multibody_models import ActuatorAuthority, MultibodyModel
from controller_nodes.multibody_smc import MultibodySMC, MultibodySMCConfig
from marine_msgs_py.parameters import ParameterSpec, choose

__all__ = ["METHOD_PARAMETER", "MULTIBODY_LAWS", "law_parameters", "law_spec", "make_law"]


#: method name -> law.
MULTIBODY_LAWS: dict[str, LawSpec] = {
    "msismc": LawSpec(MSISMCConfig, MSISMC, "multi-surface integral SMC with PID surfaces, eq. (18)-(32) (proposed)"),
    "smc": LawSpec(MultibodySMCConfig, MultibodySMC, "conventional SMC, s = e_dot + lambda e (baseline)"),
}

#: The controller's ``method`` (the law's own parameters are declared after it is read).
METHOD_PARAMETER = ParameterSpec("method", "msismc",
                                 f"multibody law, one of {tuple(MULTIBODY_LAWS)} (its gains are declared after it)")


def law_spec(method: str) -> LawSpec:
    """Registry entry of ``method``; ParameterError naming the known methods otherwise."""
    return choose("method", method, MULTIBODY_LAWS)


def law_parameters(method: str) -> tuple[ParameterSpec, ...]:
    """``method`` and the parameters of the law it names (ParameterError if it names none)."""
    return (METHOD_PARAMETER, *law_spec(method).parameters)


def make_law(method: str, parameters: Mapping[str, Any], model: MultibodyModel,
             limits: ActuatorAuthority | None = None) -> MultibodyLaw:
    """A fresh core of ``method`` configured from the flat ``parameters`` mapping, the nominal ``model`` and the
    actuators' ``limits`` (None: unknown, the saturation safeguards do not act)."""
    spec = law_spec(method)
    return spec.core_class(spec.config_class.from_parameters(parameters, model, limits))
