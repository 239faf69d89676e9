"""The one node of every role but the plant: a vehicle's component on ROS topics (imports rclpy).

:class:`ComponentNode` reads ``vehicle`` (and, through the vehicle's :class:`~marine_msgs_py.registry.Role`,
every parameter of its role, a law's gains after ``method``), builds the role's
:class:`~marine_msgs_py.component.Component`, subscribes each input port, publishes each output
channel, and per complete input set of a stamp (:class:`~marine_msgs_py.sync_node.SynchronizedNode`:
exact-stamp synchronisation, lag-one inputs, stale and future stamps, real-time watchdog) calls the
component's step and publishes what it returns, stamped with that stamp.  The in-process runner calls
the same step, so the node adds only transport.

* Rejected inputs (the channels' decoders: NaN/Inf, wrong frames, sizes or names) and refused steps are
  counted on ``diagnostics`` and get no answer; the component keeps its state.
* A soft input (``Port(channel, soft=True)``: may be late or absent) is subscribed through
  :meth:`~marine_msgs_py.sync_node.SynchronizedNode.add_soft_input`: a lock-step step waits at most the
  port's ``grace_s`` for it, and readiness before step 0 waits for its publisher only when the port's
  ``source_node`` is one of the run's nodes (``start_peers``).  The samples a step refuses while it still
  runs (:meth:`~marine_msgs_py.component.Component.rejections`) are counted as rejected inputs of their topic.
* Publishing ahead (lock-step): when the component gives :meth:`~marine_msgs_py.component.Component.ahead`
  outputs of the next stamp (t_k+1 = 2 t_k - t_k-1), they go out once step k is done; step k+1 then
  publishes nothing new (the FTEDO: a control step waits for one node less).
* Real time: while an input is silent the component's ``safe_outputs`` go out (or nothing).
* Side outputs (unstamped driver messages, such as one std_msgs/Float64 per thruster) go out after the
  outputs they are made of.
* Diagnostics: the component's ``flags`` at the diagnostics cadence; a change of its ``condition``
  (WARN / ERROR) at once; its ``events`` are logged at their level.
* Feasibility (a component that names its :attr:`~marine_msgs_py.component.Component.actuators`): a
  :class:`~marine_msgs_py.feasibility.SaturationMonitor` follows the published commands; an actuator at its
  limit for ``SUSTAIN_S`` or longer is a WARN naming it, its limit and for how long (its flags appear from the
  first such warning on, so a run that never saturates reports as before).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus

from marine_msgs_py.component import Component, Outputs
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.feasibility import SaturationMonitor
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.registry import Role, get_vehicle, vehicle_parameter, with_defaults
from marine_msgs_py.sync_node import SynchronizedNode

__all__ = ["ComponentNode"]

_LEVELS = {"warn": DiagnosticStatus.WARN, "error": DiagnosticStatus.ERROR}


class ComponentNode(SynchronizedNode):
    """A role of a vehicle as a node; see the module docstring.

    ``role``: plant excepted, one of :data:`~marine_msgs_py.registry.ROLES`; ``vehicle``: the default of the
    ``vehicle`` parameter (an alias sets it); ``defaults``: parameter defaults of an alias (``method``).
    The node is named as the vehicle's role section when the vehicle is known, else after the role.
    """

    def __init__(self, role: str, *, vehicle: str = "", defaults: Mapping[str, Any] | None = None,
                 **kwargs: Any) -> None:
        self._role_name = role
        self._defaults = dict(defaults or {})
        self.role_spec: Role | None = None
        name = get_vehicle(vehicle).role(role).section if vehicle else role
        super().__init__(kwargs.pop("node_name", name), (vehicle_parameter(vehicle),), **kwargs)
        assert self.role_spec is not None        # set while the parameters were declared
        self.component: Component = self.role_spec.build(self.parameters)
        self.health.flags.update(self.component.flags())      # what it knows before its first step
        self.CORE_SOURCE = self.component.core_source
        self._output_publishers: dict[str, Any] = {
            name: self.create_publisher(ch.msg_type, ch.topic, self.qos) for name, ch in self.component.outputs.items()}
        self._side_publishers: dict[str, Any] = {
            name: self.create_publisher(msg_type, topic, self.qos)
            for name, (topic, msg_type) in self.component.side_outputs.items()}
        for name, port in self.component.inputs.items():
            channel = port.channel
            if port.soft:
                subscription = self.add_soft_input(name, channel.msg_type, channel.topic, channel.decode,
                                                   grace_s=port.grace_s, every_ns=port.every_ns,
                                                   latency_ns=port.latency_ns)
                if self.mode == "lockstep" and port.source_node and port.source_node in self.start_peers:
                    self.require_publisher(subscription)      # that node runs: step 0 waits for its publisher
                continue
            self.add_input(name, channel.msg_type, channel.topic, channel.decode, lag_one=port.held,
                           initial=port.initial)
        for name, channel in self.component.side_inputs.items():
            self.create_decoded_subscription(channel.msg_type, channel.topic,
                                             functools.partial(self.on_side_input, name), self.input_qos)
        self.last_outputs: Outputs | None = None
        self._previous_ns: int | None = None
        self._published_ahead_ns: int | None = None
        actuators = self.component.actuators
        self._monitor: SaturationMonitor | None = SaturationMonitor(actuators) if actuators is not None else None
        self._condition: tuple[str, str] | None = self._current_condition()
        self._log_events()

    def more_parameters(self, declared: dict[str, Any]) -> Sequence[ParameterSpec]:
        """The role's parameters for the declared ``vehicle`` (and the values given for them)."""
        self.role_spec = get_vehicle(str(declared["vehicle"])).role(self._role_name)
        given = {name: p.value for name, p in self._parameter_overrides.items()}
        return with_defaults(self.role_spec.parameters({**self._defaults, **given}), self._defaults)

    def on_side_input(self, name: str, msg: Any) -> None:
        """A message of side input ``name``: decoded and handed to the component (refusals counted)."""
        channel = self.component.side_inputs[name]
        try:
            self.component.receive(name, channel.decode(msg))
        except MessageRejected as exc:
            self.reject(channel.topic, str(exc))
            return
        self.health.flags.update(self.component.flags())

    # --- one step ---------------------------------------------------------------------------
    def on_inputs(self, stamp_ns: int, values: Mapping[str, Any]) -> Outputs:
        """The component's step on the complete input set of ``stamp_ns``; publish its outputs."""
        try:
            outputs = self.component.step(stamp_ns, values)
        finally:
            for topic, reason in self.component.rejections():
                self.reject(topic, reason)
        if stamp_ns != self._published_ahead_ns:
            self._publish(stamp_ns, outputs)
        monitor = self._monitor
        if monitor is not None and monitor.limits.output in outputs:
            monitor.update(stamp_ns, outputs[monitor.limits.output])
        self.last_outputs = outputs
        if self.mode == "lockstep" and self._previous_ns is not None:
            next_ns = 2 * stamp_ns - self._previous_ns
            ahead = self.component.ahead(next_ns)
            if ahead is not None:
                self._publish(next_ns, ahead)
                self._published_ahead_ns = next_ns
        self._previous_ns = stamp_ns
        self._note_condition(stamp_ns)
        return outputs

    def _publish(self, stamp_ns: int, outputs: Outputs) -> None:
        channels = self.component.outputs
        for name, value in outputs.items():
            self._output_publishers[name].publish(channels[name].encode(stamp_ns, value))
        if self._side_publishers:
            for name, message in self.component.side_messages(outputs).items():
                self._side_publishers[name].publish(message)

    def publish_safe_output(self, stamp_ns: int) -> bool:
        """The component's safe outputs (real-time watchdog); False when it has none."""
        outputs = self.component.safe_outputs(stamp_ns)
        if outputs is None:
            return False
        self._publish(stamp_ns, outputs)
        return True

    # --- diagnostics ------------------------------------------------------------------------
    def report(self, output: Any) -> None:
        self._update_flags()

    def _update_flags(self) -> None:
        """The component's flags, and the feasibility monitor's once it has warned."""
        self.health.flags.update(self.component.flags())
        if self._monitor is not None and self._monitor.warnings:
            self.health.flags.update(self._monitor.flags())

    def _current_condition(self) -> tuple[str, str] | None:
        """The component's condition and, while an actuator is saturated, the monitor's WARN (texts joined)."""
        condition = self.component.condition()
        saturated = self._monitor.condition() if self._monitor is not None else None
        if condition is None or saturated is None:
            return condition or saturated
        return condition[0], f"{condition[1]}; {saturated[1]}"

    def _log_events(self) -> None:
        logger = self.get_logger()
        events = [*self.component.events(), *(self._monitor.events() if self._monitor is not None else ())]
        for level, text in events:   # one call site per severity (rclpy's logger requires it)
            if level == "error":
                logger.error(text)
            elif level == "warn":
                logger.warning(text)
            else:
                logger.info(text)

    def _note_condition(self, stamp_ns: int) -> None:
        self._log_events()
        condition = self._current_condition()
        if condition != self._condition:
            self._condition = condition
            self._update_flags()
            self.publish_health_if_changed(stamp_ns)

    def health_level(self) -> tuple[bytes, str]:
        """The base's level, raised to the component's condition (WARN or ERROR) while it lasts."""
        level, text = super().health_level()
        condition = self._condition if hasattr(self, "_condition") else None
        if condition is None or level == DiagnosticStatus.ERROR:
            return level, text
        wanted = _LEVELS[condition[0]]
        return (wanted, condition[1]) if wanted > level else (level, text)

    def health_state(self) -> tuple[Any, ...]:
        return (*super().health_state(), getattr(self, "_condition", None))
