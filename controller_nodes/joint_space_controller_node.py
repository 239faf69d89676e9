"""Base of the joint-space controller nodes (seed 000 arm, seed 003 UVMS; node ``controller``).

Both take ``joint_states`` (q, q_dot) and ``joint_reference`` (q_d, q_d_dot, q_d_ddot) synchronised on
the exact stamp and run one step of the law that parameter ``method`` picks from the vehicle's law
registry; the law's own parameters are declared after ``method`` is read.  A subclass names its
registry lookup and message readers; its ``on_inputs`` calls :meth:`law_step` and publishes the output.
Rejected inputs and rejected law steps are counted on ``diagnostics`` (:class:`SynchronizedNode`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from sensor_msgs.msg import JointState

from controller_nodes.contracts import LawSpec
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.topics import JOINT_REFERENCE, JOINT_STATES

__all__ = ["JointSpaceControllerNode"]


class JointSpaceControllerNode(SynchronizedNode):
    """One law of a registry on synchronised joint states and references; see the module docstring."""

    CORE_SOURCE = JOINT_STATES

    def __init__(self, method: ParameterSpec, law_spec: Callable[[str], LawSpec],
                 read_states: Callable[[JointState], Any], read_reference: Callable[[JointState], Any],
                 **kwargs: Any) -> None:
        self._law_spec = law_spec          # read by more_parameters during the base's declaration
        super().__init__("controller", (method,), **kwargs)
        p = self.parameters
        self.method: str = p["method"]
        spec = law_spec(self.method)
        self.config = spec.config_class.from_parameters(p)
        self.law = spec.core_class(self.config)
        self.add_input("joint_states", JointState, JOINT_STATES, read_states, self.on_joint_states)
        self.add_input("reference", JointState, JOINT_REFERENCE, read_reference, self.on_reference)
        self.health.flags["method"] = self.method

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """The parameters of the law that ``method`` names (ParameterError if it names none)."""
        return self._law_spec(declared["method"]).parameters

    def on_joint_states(self, msg: JointState) -> None:
        """Measured (q, q_dot)."""
        self.receive("joint_states", msg)

    def on_reference(self, msg: JointState) -> None:
        """(q_d, q_d_dot, q_d_ddot)."""
        self.receive("reference", msg)

    def law_step(self, stamp_ns: int, values: Mapping[str, Any]) -> Any:
        """One law step on the complete input set of ``stamp_ns`` (the law's named output)."""
        q, qdot = values["joint_states"]
        q_d, qdot_d, qddot_d = values["reference"]
        return self.law.step(stamp_ns, position=q, velocity=qdot, reference_position=q_d,
                             reference_velocity=qdot_d, reference_acceleration=qddot_d)
