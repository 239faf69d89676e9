"""Is a path-following situation within what the XAUV can do?  (README.md, "Off the paper's script").

A campaign over path shapes, speeds and currents judges each draw twice: did the laws hold the path (the
pass criteria), and could any law have (this module).  The situation is the guidance's reference (its
velocity p_d_dot and path-angle rates, eq. (12) and (14), sampled at the control steps) and the plant's
constant current V_c (``current.velocity``), read from a run's sections or a scenario, so a run that
diverged is judged too.  It is feasible when, at every control step:

* the water speed |p_d_dot - V_c| is at most 90 % of the drag-balance speed of the full thrust,
  sqrt(X_T,max / -X_u|u|) (2.0 m/s: beyond it the propeller cannot hold the path against the water), and
  the path speed |p_d_dot| at most 90 % of the guidance's u_d_max (2.0 m/s, the ground-speed clip);
* the water speed is at least the guidance's fin-authority floor u_d_floor (0.5 m/s; the fins' lift goes
  with u^2);
* the path's yaw and pitch rates |psi_d_dot|, |theta_d_dot| are within the vehicle's steady turning
  rates at the lowest water speed of the run, with the fins at half their angle limit (every fin serves
  both axes): :func:`steady_turn_rates`, the equilibrium of eq. (9)-(10) in sway-yaw (heave-pitch).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from scipy.optimize import fsolve  # type: ignore[import-untyped]

from guidance_node.path_reference import PathReference, PathReferenceConfig
from marine_msgs_py import topics as T
from marine_msgs_py.serret_frenet import path_angles
from marine_tools.record import RunRecord
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel

__all__ = ["SPEED_MARGIN", "U_D_FLOOR", "U_D_MAX", "run_feasible", "situation_feasible", "steady_turn_rates"]

#: Share of the thrust's drag-balance speed and of u_d_max a path may ask for (the rest: disturbance, transients).
SPEED_MARGIN = 0.9
#: The guidance's defaults this check holds the path to (guidance_node/ftlos.py): u_d_max, u_d_floor (m/s).
U_D_MAX, U_D_FLOOR = 2.0, 0.5


def steady_turn_rates(model: XAUVModel, speed: float) -> tuple[float, float]:
    """(q, r) (rad/s): the steady pitch and yaw rates at surge ``speed`` with the fins at half their limit
    in the pattern of each axis (the equilibrium of the sway-yaw and heave-pitch rows of eq. (9)-(10))."""
    half = 0.5 * model.max_fin_angle
    rows = model.fin_effectiveness_per_u2()
    yaw_fins = [half * math.copysign(1.0, b) for b in rows[3]]
    pitch_fins = [half * math.copysign(1.0, b) for b in rows[2]]

    def yaw(x: Sequence[float]) -> list[float]:
        nu = (speed, x[0], 0.0, 0.0, x[1])
        f, (tv, _, _, tr) = model.drift(nu), model.fin_forces(speed, yaw_fins)
        g = model.input_gains
        return [f[1] + g[1] * tv, f[4] + g[4] * tr]

    def pitch(x: Sequence[float]) -> list[float]:
        nu = (speed, 0.0, x[0], x[1], 0.0)
        f, (_, tw, tq, _) = model.drift(nu), model.fin_forces(speed, pitch_fins)
        g = model.input_gains
        return [f[2] + g[2] * tw, f[3] + g[3] * tq]

    r = float(fsolve(yaw, [0.0, 0.1 * speed], xtol=1e-10)[1])
    q = float(fsolve(pitch, [0.0, 0.1 * speed], xtol=1e-10)[1])
    return abs(q), abs(r)


def situation_feasible(plant: Mapping[str, Any], guidance: Mapping[str, Any], times: Sequence[float]) -> bool:
    """True if the reference of the ``guidance`` parameters, sampled at ``times`` (s), and the current of the
    ``plant`` parameters are within the vehicle's speed, authority and turning limits (module docstring)."""
    model = XAUVModel(load_xauv_description(plant.get("vehicle_file") or None))
    current = np.asarray(plant.get("current.velocity", [0.0, 0.0, 0.0]), dtype=float)
    reference = PathReference(PathReferenceConfig.from_parameters(guidance))
    samples = [reference.sample(float(t)) for t in times]
    p_dot = np.array([(r.x_dot, r.y_dot, r.z_dot) for r in samples])
    rates = np.array([path_angles(r)[2:4] for r in samples])
    ground = np.linalg.norm(p_dot, axis=1)
    water = np.linalg.norm(p_dot - current, axis=1)
    d = model.description
    full_thrust_speed = math.sqrt(d.max_thrust / -d.hydro["X_uabsu"])
    if water.max() > SPEED_MARGIN * full_thrust_speed or ground.max() > SPEED_MARGIN * U_D_MAX:
        return False
    if water.min() < U_D_FLOOR:
        return False
    q_turn, r_turn = steady_turn_rates(model, float(water.min()))
    return bool(np.abs(rates[:, 1]).max() <= r_turn and np.abs(rates[:, 0]).max() <= q_turn)


def run_feasible(record: RunRecord) -> bool:
    """:func:`situation_feasible` of a run: its sections, at its odometry stamps."""
    return situation_feasible(record.sections.get("plant", {}), record.sections.get("guidance", {}),
                              [float(t) for t in record.stamps(T.ODOM) * 1e-9])
