"""The sim clock every plant core owns: integer steps of the control period (docs/CONVENTIONS.md)."""

from __future__ import annotations

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.timeutil import ns_from_seconds

__all__ = ["SimClock", "check_step_timing", "substeps_per_period"]


def substeps_per_period(control_period: float, integration_step: float) -> tuple[int, int]:
    """(control period in ns, RK4 substeps per period); ParameterError unless the step divides the period."""
    period_ns = ns_from_seconds(control_period)
    step_ns = ns_from_seconds(integration_step)
    if step_ns <= 0 or period_ns % step_ns != 0:
        msg = (f"parameter 'integration_step' = {integration_step} must divide "
               f"'control_period' = {control_period}")
        raise ParameterError(msg)
    return period_ns, period_ns // step_ns


def check_step_timing(control_period_ns: int, substeps: int, duration_ns: int) -> None:
    """A plant config's clock rules (ParameterError naming the rule): a positive control period divided
    into whole-ns RK4 substeps, and a duration >= 0."""
    if not (control_period_ns > 0 and substeps >= 1 and control_period_ns % substeps == 0):
        msg = (f"plant control period {control_period_ns} ns in {substeps} RK4 substeps breaks the rule: "
               "a positive period of whole RK4 substeps of whole ns (control_period > 0, substeps >= 1)")
        raise ParameterError(msg)
    if not duration_ns >= 0:
        msg = f"parameter 'duration' = {duration_ns * 1e-9:g} s breaks the rule duration >= 0"
        raise ParameterError(msg)


class SimClock:
    """Step counter k with sim time t_k = k * control period (integer ns, never drifts) and the run's end.

    Plant cores inherit it and call :meth:`advance` once per integrated control period.  :attr:`time_ns`,
    :attr:`time` and :attr:`finished` are attributes that :meth:`advance` sets (the runner and the compiled
    plant cores read them several times a step, where a property of this interpreted class costs a Python
    frame each); nothing else assigns them.
    """

    time_ns: int
    """Sim time of the current state, in integer nanoseconds."""
    time: float
    """Sim time of the current state, in seconds (``time_ns * 1e-9``)."""
    finished: bool
    """True once the scenario duration is reached."""

    def __init__(self, control_period_ns: int, duration_ns: int) -> None:
        self._control_period_ns = control_period_ns
        self._duration_ns = duration_ns
        self._step = 0
        self._set_time()

    @property
    def control_period_ns(self) -> int:
        """The control period, in integer nanoseconds."""
        return self._control_period_ns

    def advance(self) -> None:
        """One control period has been integrated."""
        self._step += 1
        self._set_time()

    def _set_time(self) -> None:
        self.time_ns = self._step * self._control_period_ns
        self.time = self.time_ns * 1e-9
        self.finished = self.time_ns >= self._duration_ns
