"""One entry of a law family's table, keyed by the controller's ``method`` parameter.

Every family (:data:`controller_nodes.tracking_laws.TRACKING_LAWS`,
:data:`controller_nodes.multibody_laws.MULTIBODY_LAWS`, :data:`controller_nodes.pntsmc.PNTSMC_LAWS`,
the ``LAWS`` of a vehicle's ``roles.py``) maps a method name to a :class:`LawSpec`: the law's
config class (with ``PARAMETERS`` and the family's constructor from parameters), its core class
and one line on what it is.  Adding a law is one module and one entry.  No rclpy.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from marine_msgs_py.parameters import ParameterSpec

__all__ = ["LawSpec"]


class LawSpec(NamedTuple):
    """A law: its config class, its core class and what it is."""

    config_class: Any
    core_class: Any
    description: str

    @property
    def parameters(self) -> tuple[ParameterSpec, ...]:
        """The law's parameter schema (its config class's ``PARAMETERS``)."""
        return tuple(self.config_class.PARAMETERS)
