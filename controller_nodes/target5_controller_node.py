"""``target5_controller``: the seed 001 laws (PNTSMC, PTSMC, TSMC) as a ROS 2 node (node ``controller``).

A thin wrapper around the law that parameter ``method`` picks from
:data:`controller_nodes.target5_laws.TARGET5_LAWS`; the law's gains are declared after ``method``
is read.  Per stamp it does what :mod:`marine_tools.target5_loop` does (step 4 there):

* inputs, synchronised on the exact stamp: ``odom``, ``target_tracking/errors`` and
  ``target_tracking/transformed`` (JointState layouts of :mod:`marine_msgs_py.target5_topics`);
* :func:`~controller_nodes.target5_laws.controller_step`: the law's (X, Z, M, N), or zero when the
  guidance reports zero thrust (no valid target for too long);
* ``wrench/command`` stamped t_k (FLU; sway force and roll moment 0).

Rejected inputs (NaN/Inf, wrong frames or names, repeated, backward or future stamps, errors of
the wrong kind for the method) are counted on ``diagnostics`` and get no answer.  In real-time
mode an input silent for ``input_timeout`` makes the node publish a zero wrench.  The peak |pitch|
seen on ``odom`` is the flag ``peak_pitch_deg``; above ``pitch_warning`` degrees (SPEC 8.3b: the
unregulated pitch reached 69 deg) the diagnostics level is WARN and a warning is logged once.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping, Sequence
from functools import partial
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState

from controller_nodes.contracts import Target5ControlOutput
from controller_nodes.target5_laws import TARGET5_LAWS, controller_step, law_spec
from controller_nodes.target5_pntsmc import Target5Law
from marine_msgs_py.conversions import state5_from_odometry
from marine_msgs_py.node_base import run_node
from marine_msgs_py.parameters import SYNC_NODE_PARAMETERS, ParameterSpec
from marine_msgs_py.sync_node import SynchronizedNode
from marine_msgs_py.target5_messages import errors_from_message, transformed_from_message, wrench_message_from_4
from marine_msgs_py.target5_topics import TARGET_ERRORS, TARGET_TRANSFORMED
from marine_msgs_py.topics import ODOM, WRENCH_COMMAND

__all__ = ["NODE_PARAMETERS", "Target5ControllerNode", "main"]

NODE_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("method", "pntsmc", f"dynamics law, one of {tuple(TARGET5_LAWS)} (its gains are declared after it)"),
    ParameterSpec("pitch_warning", 60.0, "deg: peak |pitch| above which diagnostics warn (pitch is unregulated)",
                  0.0, 90.0),
    *SYNC_NODE_PARAMETERS,
)


class Target5ControllerNode(SynchronizedNode):
    """The seed 001 controller node; see the module docstring."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", NODE_PARAMETERS[:2], **kwargs)
        p = self.parameters
        self.method: str = p["method"]
        spec = law_spec(self.method)
        self.law: Target5Law = spec.core_class(spec.config_class.from_parameters(p))
        self.pitch_warning = math.radians(p["pitch_warning"])
        self.peak_pitch = 0.0
        self.last_output: Target5ControlOutput | None = None
        self._warned = False
        self._pub = self.create_publisher(WrenchStamped, WRENCH_COMMAND, self.qos)
        self.add_input("odom", Odometry, ODOM, partial(state5_from_odometry, frame_id=self.frames.world,
                                                       child_frame_id=self.frames.body), self.on_odom)
        self.add_input("errors", JointState, TARGET_ERRORS, errors_from_message, self.on_errors)
        self.add_input("transformed", JointState, TARGET_TRANSFORMED, transformed_from_message, self.on_transformed)
        self.health.flags["method"] = self.method

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """The parameters of the law that ``method`` names (ParameterError if it names none)."""
        return law_spec(declared["method"]).parameters

    def on_odom(self, msg: Odometry) -> None:
        """Vehicle state [x y z theta psi u v w q r] (NED/FRD)."""
        self.receive("odom", msg)

    def on_errors(self, msg: JointState) -> None:
        """LOS errors and rates."""
        self.receive("errors", msg)

    def on_transformed(self, msg: JointState) -> None:
        """Transformed errors, zeta and the target status."""
        self.receive("transformed", msg)

    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Target5ControlOutput:
        """One law step at ``stamp_ns``; publish ``wrench/command``."""
        state = values["odom"]
        los, los_rate = values["errors"]
        eps, eps_dot, zeta, zeta_dot, status = values["transformed"]
        out = controller_step(self.law, stamp_ns, target_status=status, eta=state[0:5], nu=state[5:10], los=los,
                              los_rate=los_rate, eps=eps, eps_dot=eps_dot, zeta=zeta, zeta_dot=zeta_dot)
        self.require_finite(out.wrench, "wrench")
        self._pub.publish(wrench_message_from_4(stamp_ns, out.wrench, frame_id=self.frames.body, serialized=True))
        self.peak_pitch = max(self.peak_pitch, abs(state[3]))
        if self.peak_pitch > self.pitch_warning and not self._warned:
            self.get_logger().warning(f"pitch reached {math.degrees(self.peak_pitch):.1f} deg "
                                      f"(> {math.degrees(self.pitch_warning):g} deg): "
                                      "pitch is unregulated in seed 001 and the kinematics are singular at 90 deg")
            self._warned = True
        self.last_output = out
        return out

    def report(self, output: Target5ControlOutput) -> None:
        flags = self.health.flags
        flags["wrench"] = " ".join(f"{v:.6g}" for v in output.wrench)
        flags["saturated"] = str(output.saturated).lower()
        flags["peak_pitch_deg"] = f"{math.degrees(self.peak_pitch):.2f}"

    def health_level(self) -> tuple[bytes, str]:
        """As the base, but WARN while the peak pitch is above ``pitch_warning`` (inputs not stale)."""
        if not self.stale_inputs and self.peak_pitch > self.pitch_warning:
            return DiagnosticStatus.WARN, (f"peak pitch {math.degrees(self.peak_pitch):.1f} deg above "
                                           f"{math.degrees(self.pitch_warning):g} deg")
        return super().health_level()

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """Zero wrench."""
        self._pub.publish(wrench_message_from_4(stamp_ns, (0.0, 0.0, 0.0, 0.0), frame_id=self.frames.body,
                                                serialized=True))
        return True


def main(args: list[str] | None = None) -> None:
    """Console-script entry point ``target5_controller``."""
    sys.exit(run_node(Target5ControllerNode, args))


if __name__ == "__main__":
    main()
