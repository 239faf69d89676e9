"""Is a tracking situation within what the seed 004 vehicle can do?  (README.md, "Off the paper's script").

A campaign over reference shapes, speeds, currents and starts judges each draw twice: did the law hold the
reference (the pass criteria, :func:`marine_vehicles.rov5.evaluation.campaign_metrics`), and could any law
have (this module).  The situation is read from the parameters only (a run's sections or a scenario), never
from the outcome, so a run that diverged is judged too: the reference of the ``guidance`` section (eta_r and
its exact derivatives, sampled at the control steps) and the plant of the ``plant`` section (the true model
with its uncertainty, the disturbance tau_ex of eq. (45), the ocean current, the start).

The paper gives the vehicle no actuator limit.  To judge a situation by force we take the limits of the
README's saturated run, :data:`RATED_WRENCH` (2000 N on X, Y, Z, 2000 N m on M, N: the clipping under which
the paper's case stays stable).  A situation is feasible when

* the wrench the true plant needs to move exactly along the reference in the water,
  tau_ff = M nu_r_dot - f_true(t, eta_r, nu_r, 0) M (the inverse dynamics of the plant, current, model error
  and tau_ex included; nu_r = J^-1(eta_r) eta_r_dot), stays within :data:`FEED_FORWARD_SHARE` (half) of the
  rated wrench on every axis at every control step, the other half for the feedback and the transient;
* the reference's pitch stays within :data:`THETA_MAX` (0.5 rad: the yaw kinematics' 1/cos theta at most
  1.14);
* every frequency of the reference is at most :data:`FREQUENCY_MAX` (1 rad/s: at least 628 control steps
  a period);
* the start offset |eta(0) - eta_r(0)| (position) can be closed by a bang-bang move at half the rated force
  on the heaviest translational axis, drag ignored, within a quarter of the window start,
  2 sqrt(d m / F) <= t0 / 4 (:data:`WINDOW_START`), and the attitude offset is at most 0.5 rad per angle.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from marine_msgs_py import topics as T
from marine_tools.record import RunRecord
from marine_vehicles.rov5.model import ROV5Model
from marine_vehicles.rov5.plant import ROV5Plant, ROV5PlantConfig, derivative
from marine_vehicles.rov5.reference import ReferenceSample, ROV5Reference, ROV5ReferenceConfig

__all__ = ["FEED_FORWARD_SHARE", "FREQUENCY_MAX", "RATED_WRENCH", "THETA_MAX", "WINDOW_START",
           "feed_forward_wrench", "run_feasible", "situation_feasible"]

#: The wrench limits a situation is judged against (X, Y, Z in N; M, N in N m): the README's saturated run.
RATED_WRENCH: tuple[float, ...] = (2000.0, 2000.0, 2000.0, 2000.0, 2000.0)
#: Share of the rated wrench the reference's feed-forward may take.
FEED_FORWARD_SHARE = 0.5
#: Largest |theta_r| (rad) and reference frequency (rad/s) of a feasible situation.
THETA_MAX, FREQUENCY_MAX = 0.5, 1.0
#: Start of the late window of the pass criteria (s; the campaign's `window`), and the largest start
#: attitude offset (rad).
WINDOW_START, ATTITUDE_OFFSET_MAX = 10.0, 0.5


def feed_forward_wrench(plant: Mapping[str, Any], guidance: Mapping[str, Any],
                        times: Sequence[float]) -> np.ndarray:
    """(n, 5) the wrench (X, Y, Z, M, N) the true plant of ``plant`` needs to move exactly along the
    reference of ``guidance`` at ``times`` (s) (module docstring)."""
    return _feed_forward(ROV5Plant(ROV5PlantConfig.from_parameters(plant)),
                         _samples(ROV5ReferenceConfig.from_parameters(guidance), times))


def _samples(config: ROV5ReferenceConfig, times: Sequence[float]) -> list[ReferenceSample]:
    """The reference of ``config`` at ``times`` (s)."""
    reference = ROV5Reference(config)
    return [reference.step(int(round(t * 1e9))) for t in times]


def _feed_forward(true: ROV5Plant, samples: Sequence[ReferenceSample]) -> np.ndarray:
    """:func:`feed_forward_wrench` of the plant ``true`` along the reference ``samples``."""
    model: ROV5Model = true.model
    m = model.inertia
    zero = (0.0,) * 5
    out = np.empty((len(samples), 5))
    for k, s in enumerate(samples):
        nu = model.body_from_world(s.eta, s.eta_dot)
        nu_dot = np.add(model.body_from_world_rate(s.eta, s.eta_dot, s.eta_dot),
                        model.body_from_world(s.eta, s.eta_ddot))
        free = derivative(s.stamp_ns * 1e-9, (*s.eta, *nu), zero, true.params)[5:10]
        out[k] = [m[i] * (nu_dot[i] - free[i]) for i in range(5)]
    return out


def situation_feasible(plant: Mapping[str, Any], guidance: Mapping[str, Any], times: Sequence[float]) -> bool:
    """True if the situation of the ``plant`` and ``guidance`` parameters, sampled at ``times`` (s), is within
    the rules of the module docstring."""
    ref = ROV5ReferenceConfig.from_parameters(guidance)
    frequencies = [w for name in ("sin", "cos") for w, a in zip(getattr(ref, f"{name}_frequency"),
                                                                getattr(ref, f"{name}_amplitude")) if a != 0.0]
    if any(abs(w) > FREQUENCY_MAX for w in frequencies):
        return False
    samples = _samples(ref, times)
    if max(abs(s.eta[3]) for s in samples) > THETA_MAX:
        return False
    true = ROV5Plant(ROV5PlantConfig.from_parameters(plant))
    need = np.abs(_feed_forward(true, samples)).max(axis=0)
    if any(need[i] > FEED_FORWARD_SHARE * RATED_WRENCH[i] for i in range(5)):
        return False
    start, first = true.config.initial_state, samples[0].eta
    offset = math.dist(start[0:3], first[0:3])
    heaviest = max(true.model.inertia[0:3])
    force = FEED_FORWARD_SHARE * min(RATED_WRENCH[0:3])
    if 2.0 * math.sqrt(offset * heaviest / force) > 0.25 * WINDOW_START:
        return False
    return all(abs(math.remainder(start[i] - first[i], 2.0 * math.pi)) <= ATTITUDE_OFFSET_MAX for i in (3, 4))


def run_feasible(record: RunRecord) -> bool:
    """:func:`situation_feasible` of a run: its sections, at its odometry stamps."""
    return situation_feasible(record.sections.get("plant", {}), record.sections.get("guidance", {}),
                              [float(t) for t in record.t(T.ODOM)])
