"""``uvms_controller``: the seed 003 laws as a ROS 2 node (node ``controller``).

A thin wrapper around the law that parameter ``method`` picks from
:data:`controller_nodes.uvms_laws.UVMS_LAWS` (``msismc``: MS-ISMC, ``smc``: the SMC baseline); the law's
own parameters are declared after ``method`` is read.  Per stamp t_k, on ``joint_states`` (q, q_dot)
and ``joint_reference`` (q_d, q_d_dot, q_d_ddot in ``effort``) synchronised on the exact stamp, it runs
one law step and publishes ``generalized_force/command`` (JointState of the five coordinates, the
generalized force [F_x, F_y, M0, tau1, tau2] in ``effort``) and ``controller/surface`` (the sliding
surfaces in ``position``), stamped t_k (:mod:`marine_msgs_py.uvms_topics`).  The allocator turns the
force into limited thruster and joint efforts.

Rejected inputs (NaN/Inf, wrong names or counts, repeated, backward or future stamps, a rejected law
step) are counted on ``diagnostics`` and get no answer; the law's state is untouched.  In real time the
node has no safe output of its own: the allocator's watchdog (zero efforts) and the plant's fail-safe
act when it falls silent.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

from sensor_msgs.msg import JointState

from controller_nodes.joint_space_controller_node import JointSpaceControllerNode
from controller_nodes.uvms_common import UVMSLawOutput
from controller_nodes.uvms_laws import UVMS_LAWS, UVMSLaw, law_spec
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.uvms_messages import (
    coordinate_efforts_message,
    coordinate_states_from_message,
    reference_from_message,
    surface_message,
)
from marine_msgs_py.uvms_topics import GENERALIZED_FORCE, SURFACE

__all__ = ["NODE_PARAMETERS", "UVMSControllerNode", "main"]

#: ``method``, then the time mode, watchdog, QoS depth, frames and diagnostics cadence.
NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "msismc", f"UVMS law, one of {tuple(UVMS_LAWS)} (its gains are declared after it)"),
    *SYNC_NODE_PARAMETERS,
)


class UVMSControllerNode(JointSpaceControllerNode):
    """The seed 003 controller node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_PARAMETERS[0], law_spec, coordinate_states_from_message, reference_from_message,
                         **kwargs)
        self.law: UVMSLaw
        self.last_output: UVMSLawOutput | None = None
        self._pub = self.create_publisher(JointState, GENERALIZED_FORCE, self.qos)
        self._surface_pub = self.create_publisher(JointState, SURFACE, self.qos)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> UVMSLawOutput:
        """Law step for ``stamp_ns``; publish the generalized force and the surfaces."""
        out: UVMSLawOutput = self.law_step(stamp_ns, values)
        self.require_finite(out.tau, f"generalized force at {stamp_ns} ns")
        self._pub.publish(coordinate_efforts_message(stamp_ns, out.tau, serialized=True))
        self._surface_pub.publish(surface_message(stamp_ns, out.surface, serialized=True))
        self.last_output = out
        return out

    def report(self, output: UVMSLawOutput) -> None:
        """Diagnostics flags of the last output."""
        self.health.flags["generalized_force"] = " ".join(f"{x:.6g}" for x in output.tau)


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``uvms_controller``."""
    sys.exit(run_node(UVMSControllerNode, args))


if __name__ == "__main__":
    main()
