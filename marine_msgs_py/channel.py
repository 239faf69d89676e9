"""The data of the role contract (:mod:`marine_msgs_py.component`): a topic as the cores see it
(:class:`Channel`), one input of a component (:class:`Port`), the samples of a soft input (:class:`SoftSamples`),
the check that no output carries a NaN or an Inf, and the step of a plant (:func:`step_plant`).  Their meaning is
in that module's docstring; they live apart because the in-process runner calls them at every step and they
compile (setup.py).  No rclpy here.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from marine_msgs_py.cdr import decoder_for
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.mathutils import first_non_finite

if TYPE_CHECKING:
    from marine_msgs_py.component import PlantComponent

# mypyc: compile (a hot-path core: setup.py compiles it into the wheel when MARINE_MYPYC=1)

__all__ = ["Channel", "Port", "SoftSamples", "check_finite", "expected_at", "step_plant"]


@dataclass(frozen=True)
class Channel:
    """One topic: name, ROS message type, and the core value <-> message codec (see the module docstring);
    ``stamp_of``: the stamp of the message of a (decoded) value, for a topic whose messages carry their own
    stamp rather than the step's (a position fix released after its latency, stamped when it was measured)."""

    topic: str
    msg_type: Any
    encode: Callable[[int, Any], Any]
    decode: Callable[[Any], Any]
    as_read: Callable[[int, Any], Any] | None = None
    stamp_of: Callable[[Any], int] | None = None

    def read_back(self, stamp_ns: int, value: Any) -> Any:
        """What a reader of this topic decodes from ``encode(stamp_ns, value)``: ``as_read`` if the channel
        has it, else the real round trip (:meth:`message`)."""
        if self.as_read is not None:
            return self.as_read(stamp_ns, value)
        return self.decode(self.message(stamp_ns, value))

    @property
    def reader(self) -> Callable[[int, Any], Any]:
        """:meth:`read_back` as one callable: ``as_read`` itself when the channel has it (what the in-process
        runner calls for every value it writes: one call fewer than through :meth:`read_back`)."""
        return self.as_read if self.as_read is not None else self.read_back

    def message(self, stamp_ns: int, value: Any) -> Any:
        """The message a reader receives for ``encode(stamp_ns, value)`` (CDR bytes through the project's decoder,
        or the message itself), which any reader's channel of the topic decodes."""
        message = self.encode(stamp_ns, value)
        if isinstance(message, bytes):
            decoder = decoder_for(self.msg_type)
            if decoder is None:
                msg = f"channel '{self.topic}': {self.msg_type.__name__} has no CDR decoder for its encoded bytes"
                raise TypeError(msg)
            message = decoder(message)
        return message


@dataclass(frozen=True)
class Port:
    """One input of a component: its channel; ``held``: a lag-one input (the value at step t_k is the
    message stamped t_k-1, ``initial`` at the first step), such as the wrench a plant applied over the
    last period; ``soft``: an input that may be late or absent (module docstring), whose value is a
    :class:`SoftSamples`; a lock-step step waits ``grace_s`` wall seconds at most for it, and the node's
    readiness before step 0 waits for its publisher only when ``source_node`` (the node that publishes
    it) is one of the run's own nodes.  A soft input on a schedule (a sensor slower than the loop):
    ``every_ns`` > 0 says a sample comes for the steps t with (t - ``latency_ns``) a multiple of ``every_ns``,
    stamped up to ``latency_ns`` before its step (a position fix released after its latency); only those
    steps wait for it, and its source publishes at every one of them (a measurement it does not have is a
    sample marked invalid), so a lock-step run stays deterministic."""

    channel: Channel
    held: bool = False
    initial: Any = None
    soft: bool = False
    grace_s: float = 2.0
    source_node: str = ""
    every_ns: int = 0
    latency_ns: int = 0

    def __post_init__(self) -> None:
        if self.soft and self.held:
            msg = f"port on '{self.channel.topic}': an input is soft or held, not both"
            raise ParameterError(msg)
        if self.every_ns < 0 or self.latency_ns < 0 or ((self.every_ns or self.latency_ns) and not self.soft):
            msg = (f"port on '{self.channel.topic}': a schedule (every_ns {self.every_ns}, latency_ns "
                   f"{self.latency_ns}) is for a soft input, with both >= 0")
            raise ParameterError(msg)

    def expects(self, stamp_ns: int) -> bool:
        """Whether a sample comes for the step of ``stamp_ns`` (always, unless the input is on a schedule)."""
        return expected_at(stamp_ns, self.every_ns, self.latency_ns)


@dataclass(frozen=True)
class SoftSamples:
    """What a soft input gives one step (module docstring): ``samples`` (stamp ns, decoded value), oldest
    first; ``late``: none came and the step went on without (lock-step, or no writer in process);
    ``silent``: the source is silent (a grace ran out and no sample arrived since), so steps do not wait."""

    samples: tuple[tuple[int, Any], ...] = ()
    late: bool = False
    silent: bool = False


def expected_at(stamp_ns: int, every_ns: int, latency_ns: int) -> bool:
    """Whether a soft input scheduled every ``every_ns`` (0: every step), ``latency_ns`` late, has a sample for
    the step of ``stamp_ns`` (:class:`Port`)."""
    if every_ns == 0:
        return True
    since = stamp_ns - latency_ns
    return since >= 0 and since % every_ns == 0


def check_finite(values: Collection[float], what: str) -> None:
    """MessageRejected unless every value is finite: no output ever carries a NaN or an Inf."""
    bad = first_non_finite(values)
    if bad is not None:
        msg = f"{what} is not finite ({bad}): not published"
        raise MessageRejected(msg)


def step_plant(core: PlantComponent) -> Mapping[str, Any]:
    """``core.step()``, an integration that broke down on a state gone to infinity (math's domain and overflow
    errors) raised as :class:`~marine_msgs_py.component.PlantDiverged`, so it ends the run as a diverged state
    does; the node and the in-process runner both step a plant through here (re-exported by
    :mod:`marine_msgs_py.component`)."""
    try:
        return core.step()
    except MessageRejected:
        raise
    except (ArithmeticError, ValueError) as exc:
        from marine_msgs_py.component import PlantDiverged  # here: component imports this module

        msg = f"plant integration failed ({type(exc).__name__}: {exc}): the state is no longer finite"
        raise PlantDiverged(msg) from exc
