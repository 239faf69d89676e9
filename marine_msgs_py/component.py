"""The role contract: what one node of any vehicle is, written once for the ROS node and the in-process run.

A node of a run is a **component**: named inputs (:class:`Port` on a :class:`Channel`), named outputs
(:class:`Channel`) and one core step.  The generic ROS nodes (:class:`~marine_msgs_py.component_node.ComponentNode`,
:class:`~plant_sim_node.plant_node.PlantNode`) subscribe the inputs, synchronise them on the exact
stamp, call the step and publish what it returns; the in-process runner (:mod:`marine_tools.runner`)
calls the same step with what the readers of those topics would have decoded, without DDS.  Nothing
of a node is written twice, so the two paths give the same numbers bit for bit.

A **channel** is one topic as the cores see it: its name, ROS type, the encoder of a core value
(``encode(stamp_ns, value)``: a message or its CDR bytes) and the decoder of a received message
(``decode(msg)``: the core value, or :class:`~marine_msgs_py.errors.MessageRejected` for what a core
must never see: NaN/Inf, wrong frames, wrong sizes or names).  :meth:`Channel.read_back` gives what a
reader decodes from what a writer encodes; a channel whose conversions only swap axes, negate and
copy float64 fields may give the shortcut ``as_read`` that skips the message
(``tests`` compare it with the real round trip bit for bit).

A **component** is a :class:`Component` (every role but the plant) or a :class:`PlantComponent` (the
plant: it owns the clock, holds a command and integrates).  A vehicle's :class:`Role` builds one from a
node's resolved parameters.

A **soft input** (``Port(channel, soft=True)``) is one that may be late or absent, such as a target
tracker another stack runs: it never completes a step by itself and its silence never stops the run.
Its value at a step is :class:`SoftSamples`, the samples that arrived for that step (possibly none):

* lock-step: a step whose samples are there (stamped after the previous step and not after its own)
  runs at once; otherwise it waits for one up to the port's ``grace_s`` wall seconds, then goes on
  without (``late``), and later steps do not wait (``silent``) until a sample arrives again; a sample
  its channel rejects (or stamped at or before the last step, or twice) is counted and still releases
  the step;
* real time: the other inputs alone make a step; it gets every sample that arrived since the previous
  one (never ``late``);
* in process: the sample its writer wrote for the step (``late`` and ``silent`` when the scenario runs
  no writer of the topic).

The component decides what a missing sample means (hold the last one, then a safe reaction); a sample it
refuses while the step still runs is reported by :meth:`Component.rejections`.

A refused step leaves the core's state as it was, also when the sample is finite but so far outside any
motion that the state the step computed is not finite (1e308 everywhere), or beyond :data:`MAX_STATE_MAGNITUDE`,
from where the next step would overflow (1e100 everywhere): a core checks its new state with its
outputs before keeping it (:func:`require_finite_state`), or, when it advances its state in place, puts it
back from a :class:`Checkpoint` taken before the step.  So after such a sample the next normal steps give what
a core that never saw it gives.  No rclpy here.
"""

from __future__ import annotations

import abc
import copy
from collections.abc import Iterable, Mapping
from typing import Any, Protocol

from marine_msgs_py.channel import Channel, Port, step_plant  # step_plant compiled: a plant's every step
from marine_msgs_py.errors import MessageRejected
from marine_msgs_py.feasibility import ActuatorLimits
from marine_msgs_py.mathutils import MAX_STATE_MAGNITUDE, finite_state  # compiled: every core checks every step

__all__ = [
    "MAX_STATE_MAGNITUDE", "Checkpoint", "Component", "Outputs", "PlantComponent", "PlantDiverged", "SimClockLike",
    "finite_state", "require_finite_state", "step_plant",
]

#: What a step returns: output name -> core value.
Outputs = Mapping[str, Any]


class SimClockLike(Protocol):
    """The plant's clock as the protocol and the runner read it (:class:`plant_sim_node.sim_clock.SimClock`)."""

    @property
    def time_ns(self) -> int:
        """The stamp t_k of the current step."""

    @property
    def finished(self) -> bool:
        """True once the scenario's duration is reached."""

    @property
    def control_period_ns(self) -> int:
        """The control period (integer ns)."""


class PlantDiverged(MessageRejected):
    """The plant's state became non-finite: the run ends (a node exits with 1, an in-process run raises)."""


def require_finite_state(what: str, *values: Any) -> None:
    """MessageRejected unless every float of ``values`` (a step's new state and outputs, before the core keeps
    them) is finite and within :data:`MAX_STATE_MAGNITUDE` (:func:`finite_state`): a finite sample far outside
    any motion is refused, the state as it was."""
    if not finite_state(*values):
        raise _refusal(what)


def _refusal(what: str) -> MessageRejected:
    return MessageRejected(f"{what} would not be finite (a sample far outside any motion): refused")


def _copied(value: Any) -> Any:
    """A copy of a state value that a step may change in place: lists (nested), arrays, and objects such
    as a :class:`~marine_msgs_py.stamps.StampOrder` (deep), also inside a tuple; numbers, strings and None are
    immutable."""
    if value is None or isinstance(value, (float, int, str)):
        return value
    if isinstance(value, tuple):
        return tuple([_copied(v) for v in value])
    if isinstance(value, list):
        return [_copied(v) for v in value]
    if hasattr(value, "dtype") and hasattr(value, "copy"):
        return value.copy()
    return copy.deepcopy(value)


class Checkpoint:
    """The named state attributes of a core before a step that advances them in place, to keep the step or
    put them back (module docstring); as a context manager, a MessageRejected out of its block puts them back."""

    __slots__ = ("_core", "_saved")

    def __init__(self, core: object, names: Iterable[str]) -> None:
        self._core = core
        self._saved = [(name, _copied(getattr(core, name))) for name in names]

    def __enter__(self) -> Checkpoint:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None, tb: Any) -> None:
        if kind is not None and issubclass(kind, MessageRejected):
            self.restore()

    def restore(self) -> None:
        """The attributes as they were when the checkpoint was taken."""
        for name, value in self._saved:
            setattr(self._core, name, value)

    def keep_if_finite(self, what: str, *values: Any) -> None:
        """Nothing when every float of ``values`` and of the named attributes as they are now is finite; else
        :meth:`restore`, then MessageRejected (:func:`require_finite_state`)."""
        core = self._core
        if finite_state(*values, *(getattr(core, name) for name, _ in self._saved)):
            return
        self.restore()
        raise _refusal(what)


class Component(abc.ABC):
    """A node's core with its inputs and outputs (every role but the plant).

    Subclasses set :attr:`inputs` and :attr:`outputs` (insertion order is publication order) and
    implement :meth:`step`.  ``step`` gets one value per input (``inputs[name]``; a soft input's is a
    :class:`SoftSamples`) for the stamp and returns a value per output it publishes; it raises
    MessageRejected, its state untouched, when it refuses the step (counted on :attr:`core_source`).
    The optional hooks have safe defaults.
    """

    inputs: Mapping[str, Port] = {}
    outputs: Mapping[str, Channel] = {}
    #: Inputs outside the step: each message is handed to :meth:`receive` as it arrives (waypoints from a
    #: stack); they take no part in a step's synchronisation and no in-process writer feeds them.
    side_inputs: Mapping[str, Channel] = {}
    #: Unstamped messages a node publishes beside its outputs, for drivers ({name: (topic, message type)}:
    #: a thruster's std_msgs/Float64); made by :meth:`side_messages`, never part of a run's record.
    side_outputs: Mapping[str, tuple[str, Any]] = {}
    #: The actuator commands among its outputs, with their limits, for the feasibility monitor
    #: (:mod:`marine_msgs_py.feasibility`); None: it commands no actuator.
    actuators: ActuatorLimits | None = None

    @property
    def core_source(self) -> str:
        """The topic a refused step is counted on (default: the first input's)."""
        return next(iter(self.inputs.values())).channel.topic if self.inputs else ""

    @abc.abstractmethod
    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        """One step on the complete input set of ``stamp_ns``; the values to publish, stamped ``stamp_ns``."""

    def ahead(self, stamp_ns: int) -> Outputs | None:
        """Outputs of a later stamp that nothing measured at it changes (a lock-step node publishes them
        before their step; that step then publishes nothing new); None: none."""
        return None

    def safe_outputs(self, stamp_ns: int) -> Outputs | None:
        """What to publish while an input is silent in real time (a zero wrench); None: stay silent."""
        return None

    def flags(self) -> Mapping[str, str]:
        """Diagnostics key-values of the last step (published at the diagnostics cadence)."""
        return {}

    def condition(self) -> tuple[str, str] | None:
        """("warn" or "error", text) while the component is in a degraded state; None when nominal.
        A change is reported on diagnostics at once."""
        return None

    def events(self) -> list[tuple[str, str]]:
        """("info" | "warn" | "error", text) to log since the last call (changes of condition)."""
        return []

    def side_messages(self, outputs: Outputs) -> Mapping[str, Any]:
        """The :attr:`side_outputs` messages of a step's (or a safe) ``outputs``, by name."""
        return {}

    def receive(self, name: str, value: Any) -> None:
        """Take the decoded value of side input ``name``; MessageRejected (counted, nothing changed) to refuse it."""
        msg = f"no side input {name!r}"
        raise MessageRejected(msg)

    def rejections(self) -> list[tuple[str, str]]:
        """(topic, reason) of every input sample the last step refused while it still ran (a soft input's
        sample the core would not use), since the last call; the node counts each as a rejected input."""
        return []


class PlantComponent(abc.ABC):
    """The plant's core: the clock, the command it holds and what it publishes.

    Per step k the protocol publishes :meth:`publish` (stamped t_k), waits for the command stamped t_k
    (lock-step) and gives it to :meth:`hold`, then :meth:`step` integrates to t_k+1 and returns the
    :attr:`applied` outputs of the step (stamped t_k: what the plant applied over [t_k, t_k+1)).

    **Unread outputs.**  A run may tell the plant which of its :attr:`outputs` nobody reads or records
    (:meth:`skip_outputs`, kept on :attr:`unread_outputs`); :meth:`publish` may then leave them out of its dict
    and not compute them (the XAUV's disturbance truth).  Only the in-process runner without a record does
    (:class:`~marine_tools.runner.InProcessRun`, from the topics its components read, so an output some
    component reads is never skipped); a ROS node and a recorded run never do: every output is published.
    A plant that ignores it stays correct (it computes what nobody reads).
    """

    #: The command input (its channel's ``decode`` reads a command; partial commands are allowed).
    command: Port
    #: Published every step at t_k, before ``/clock``.
    outputs: Mapping[str, Channel] = {}
    #: Published when a step is integrated, stamped with the step's t_k.
    applied: Mapping[str, Channel] = {}
    #: What the real-time fail-safe command does (for the log).
    fail_safe_text: str = "zero command"
    #: How a command is named in rejection reasons.
    command_label: str = "command"
    #: The output every loop node reads (a lock-step start without node names waits for its subscribers).
    primary_output: str = "odom"
    #: The names of the :attr:`outputs` nobody reads or records, which :meth:`publish` may leave out and need
    #: not compute (class docstring); set by :meth:`skip_outputs`.  Empty (the default): publish every output.
    unread_outputs: frozenset[str] = frozenset()

    @property
    @abc.abstractmethod
    def clock(self) -> SimClockLike:
        """The simulation clock (the plant core, a SimClock)."""

    @property
    def current(self) -> Any:
        """The ocean-current model the node serves on ``current`` / ``current/truth`` (None: no current I/O)."""
        return None

    def read_command(self, msg: Any) -> Any:
        """The command of a received message (default: the command channel's decoder)."""
        return self.command.channel.decode(msg)

    def skip_outputs(self, names: Iterable[str]) -> None:
        """Tell the plant that nobody reads or records its outputs ``names`` (keys of :attr:`outputs`): from now
        on :meth:`publish` may leave them out (:attr:`unread_outputs`; empty ``names``: every output again).
        ValueError for a name that is not an output."""
        unread = frozenset(names)
        unknown = sorted(unread.difference(self.outputs))
        if unknown:
            msg = f"skip_outputs: {unknown} are not outputs of the plant ({sorted(self.outputs)})"
            raise ValueError(msg)
        self.unread_outputs = unread

    @abc.abstractmethod
    def publish(self) -> Outputs:
        """The outputs of the current step t_k, one per key of :attr:`outputs` (those of :attr:`unread_outputs`
        may be left out); PlantDiverged when the state is no longer finite."""

    @abc.abstractmethod
    def hold(self, command: Any) -> None:
        """Hold ``command`` (a decoded command value) over the next step(s)."""

    @abc.abstractmethod
    def hold_fail_safe(self) -> None:
        """Hold the fail-safe command (real time, no valid command within the timeout)."""

    @abc.abstractmethod
    def step(self) -> Outputs:
        """Integrate one control period with the held command; the :attr:`applied` outputs of that period."""

    def flags(self) -> Mapping[str, str]:
        """Diagnostics key-values (saturated steps, ignored command parts)."""
        return {}

    def initial_flags(self) -> Mapping[str, str]:
        """Diagnostics key-values known before the first step (the plant variant), reported from the start."""
        return {}
