"""The observer and controller components of the fully actuated vehicles (seed 004's vehicle and any described
vehicle): the NDO of :mod:`controller_nodes.ndo` and the tracking law of ``method``
(:mod:`controller_nodes.tracking_laws`) on a vehicle's channels, written once.

A vehicle gives its :class:`TrackingTopics`: the channel factories of its state, wrench and reference topics,
how its state splits into (eta, nu) and the zero wrench; and its nominal model (the same one to both).

* observer: the NDO on ``odom`` (t_k) and the wrench the plant applied over [t_k-1, t_k) (``wrench/applied``,
  lag-one) -> ``disturbance/estimate``;
* controller: the law on ``odom``, ``reference``, ``reference/acceleration`` and, for a law that uses it,
  ``disturbance/estimate`` -> ``wrench/command``; real-time safe output: zero wrench.  With a limit on every
  DOF (``max_wrench``), the wrench is the command a driver receives: its DOFs are the actuators the
  feasibility monitor watches (:mod:`marine_msgs_py.feasibility`).

No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from controller_nodes.models import FullyActuatedModel, wrench_names
from controller_nodes.ndo import NDO, NDOConfig
from controller_nodes.tracking_laws import controller_config, make_controller
from marine_msgs_py import topics as T
from marine_msgs_py.channel import Channel, Port, check_finite
from marine_msgs_py.component import Component, Outputs
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.topics import FrameIds, odometry_topic

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)
__all__ = ["ControllerComponent", "ObserverComponent", "TrackingTopics"]

ChannelFactory = Callable[[str, FrameIds], Channel]


def _the_wrench(wrench: Sequence[float]) -> Sequence[float]:
    """The per-DOF commands of a controller output: the wrench itself."""
    return wrench


@dataclass(frozen=True)
class TrackingTopics:
    """A vehicle's channels of the tracking topics and the reading of its state."""

    state: ChannelFactory          # odom
    wrench: ChannelFactory         # wrench/command, wrench/applied, disturbance/estimate
    reference: ChannelFactory      # reference: (eta_r, eta_r_dot)
    acceleration: ChannelFactory   # reference/acceleration: eta_r_ddot
    split: Callable[[Any], tuple[Any, Any]]   # state -> (eta, nu)
    zero: tuple[float, ...]        # the zero wrench


class ObserverComponent(Component):
    """The NDO on ``odom`` and the lag-one ``wrench/applied`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any], model: FullyActuatedModel, topics: TrackingTopics) -> None:
        frames = FrameIds.from_parameters(p)
        self.observer = NDO(NDOConfig.from_parameters(p, model))
        self.split = topics.split
        self.inputs = {"odom": Port(topics.state(odometry_topic(p), frames)),
                       "wrench": Port(topics.wrench(T.WRENCH_APPLIED, frames), held=True, initial=topics.zero)}
        self.outputs = {"estimate": topics.wrench(T.DISTURBANCE_ESTIMATE, frames)}
        self.last: tuple[float, ...] | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        eta, nu = self.split(inputs["odom"])
        estimate = self.observer.step(stamp_ns, eta=eta, nu=nu, wrench=inputs["wrench"]).estimate
        check_finite(estimate, f"estimate at {stamp_ns} ns")
        self.last = estimate
        return {"estimate": estimate}

    def flags(self) -> Mapping[str, str]:
        return {} if self.last is None else {"estimate": " ".join(f"{x:.6g}" for x in self.last)}


class ControllerComponent(Component):
    """The tracking law of ``method`` (module docstring)."""

    def __init__(self, p: Mapping[str, Any], model: FullyActuatedModel, topics: TrackingTopics) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = controller_config(p, model)
        self.law = make_controller(self.config)
        self.split = topics.split
        self.zero = topics.zero
        inputs = {"odom": Port(topics.state(odometry_topic(p), frames)),
                  "reference": Port(topics.reference(T.REFERENCE, frames)),
                  "acceleration": Port(topics.acceleration(T.REFERENCE_ACCELERATION, frames))}
        if self.law.uses_estimate:
            inputs["estimate"] = Port(topics.wrench(T.DISTURBANCE_ESTIMATE, frames))
        self.inputs = inputs
        self.outputs = {"wrench": topics.wrench(T.WRENCH_COMMAND, frames)}
        limits = self.config.max_wrench
        if all(math.isfinite(x) for x in limits):
            self.actuators = ActuatorLimits.symmetric("wrench", wrench_names(model.dofs), limits, _the_wrench)
        self.last: tuple[float, ...] | None = None

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        eta, nu = self.split(inputs["odom"])
        eta_r, eta_r_dot = inputs["reference"]
        tau = self.law.step(stamp_ns, eta=eta, nu=nu, eta_r=eta_r, eta_r_dot=eta_r_dot,
                            eta_r_ddot=inputs["acceleration"],
                            disturbance_estimate=inputs.get("estimate", self.zero)).wrench
        check_finite(tau, f"wrench at {stamp_ns} ns")
        self.last = tau
        return {"wrench": tau}

    def safe_outputs(self, stamp_ns: int) -> Outputs:
        return {"wrench": self.zero}

    def flags(self) -> Mapping[str, str]:
        out = {"method": self.config.method}
        if self.last is not None:
            out["wrench"] = " ".join(f"{x:.6g}" for x in self.last)
        return out
