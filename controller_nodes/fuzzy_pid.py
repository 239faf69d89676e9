"""Method 2 of seed 002 (Table 7): fuzzy PID on surge, pitch and yaw rate, the family of ref. [40].

Seed 002 gives neither the law nor its rule base.  Per axis a in (u, q, r), with the rate error
e_a = nu_d,a - nu_a (``guidance/command`` minus ``odom``) and its rate ec_a::

    (dKp, dKi, dKd) = FIS(sat(e_a / e_scale_a), sat(ec_a / ec_scale_a))    each in [-1, 1]
    K_a             = K0_a + K_range_a * dK                                 (K = Kp, Ki, Kd)
    tau_a           = inertia_a (Kp_a e_a + Ki_a int e_a dt + Kd_a ec_a)

(X_T for u, tau_q_d, tau_r_d for q, r).  The law is model-free: no f(nu), no disturbance estimate,
no command feed-forward; the inertias (m - X_udot, I_yy - M_qdot, I_zz - N_rdot) only put the gains in
acceleration units so the three axes read alike.  The fuzzy inference system (FIS) is data: the
membership functions and the 7 x 7 rule tables live in ``fuzzy_pid_rules.yaml`` (parameter
``rules_file``; empty: the shipped file), loaded and validated by :func:`load_rule_base`.
Inference: zero-order Takagi-Sugeno, triangular memberships, product AND, weighted average of the
rule singletons (:meth:`FuzzyRuleBase.infer`).

Discretisation: dt from consecutive stamps; ec is the derivative of a first-order lag of e with
time constant ``derivative_filter_time_constant`` (exact discretisation, ec = 0 on the first call);
int e by a rectangle step with the current e, with the shared conditional-integration anti-windup
and clamp |int e| <= ``integral_limit`` (:mod:`controller_nodes.los_baseline`).  A PID has
no sliding surface: the ``s_*`` outputs are 0.  The inertias and the actuator limits come from the
vehicle's model (:class:`~controller_nodes.auv_models.FinnedAUVModel`), injected by its roles.
No rclpy here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from controller_nodes.auv_models import ControlOutput, FinnedAUVModel
from controller_nodes.los_baseline import (
    AXES,
    RateErrorIntegral,
    StepGate,
    Triple,
    actuator_limits,
    axis_inputs,
)
from marine_msgs_py.component import Checkpoint
from marine_msgs_py.errors import ParameterError
from marine_msgs_py.mathutils import sat
from marine_msgs_py.parameters import (
    ParameterSpec,
    check_entries,
    resolve_parameters,
    vector_parameter,
)
from marine_msgs_py.untrusted import load_untrusted_yaml, read_untrusted_text

__all__ = [
    "FUZZY_PID_PARAMETERS", "FuzzyPIDConfig", "FuzzyPIDLaw", "FuzzyRuleBase", "load_rule_base",
    "rule_base_from_mapping", "triangle",
]

GAIN_OUTPUTS = ("kp", "ki", "kd")

FUZZY_PID_PARAMETERS: tuple[ParameterSpec, ...] = (
    ParameterSpec("rules_file", "", "fuzzy rule base YAML; empty: controller_nodes/fuzzy_pid_rules.yaml",
                  read_only=True),
    ParameterSpec("kp0", [1.0, 1.0, 1.0], "nominal proportional gain Kp0 (u, q, r) (1/s)"),
    ParameterSpec("ki0", [0.2, 0.2, 0.2], "nominal integral gain Ki0 (u, q, r) (1/s^2)"),
    ParameterSpec("kd0", [0.0, 0.0, 0.0], "nominal derivative gain Kd0 (u, q, r) (-)"),
    ParameterSpec("kp_range", [0.5, 0.5, 0.5], "fuzzy range of Kp: Kp = Kp0 + kp_range dKp (u, q, r)"),
    ParameterSpec("ki_range", [0.1, 0.1, 0.1], "fuzzy range of Ki: Ki = Ki0 + ki_range dKi (u, q, r)"),
    ParameterSpec("kd_range", [0.0, 0.0, 0.0], "fuzzy range of Kd: Kd = Kd0 + kd_range dKd (u, q, r)"),
    ParameterSpec("e_scale", [0.1, 0.05, 0.05], "rate error mapped to the FIS input 1 (u, q, r) (m/s, rad/s)"),
    ParameterSpec("ec_scale", [0.1, 0.1, 0.1], "error rate mapped to the FIS input 1 (u, q, r) (m/s^2, rad/s^2)"),
    ParameterSpec("integral_limit", [5.0, 1.0, 1.0], "clamp of |int e dt| (u, q, r) (m, rad)"),
    ParameterSpec("derivative_filter_time_constant", 0.1, "T (s) of the lag whose derivative gives ec", 0.0, 100.0),
)


def triangle(x: float, abc: Sequence[float]) -> float:
    """Triangular membership [a, b, c] at x (a = b or b = c: a shoulder, 1 on that side of the peak)."""
    a, b, c = abc
    if x <= b:
        if a == b:
            return 1.0 if x >= a else 0.0
        return max(0.0, (x - a) / (b - a))
    if b == c:
        return 1.0 if x <= c else 0.0
    return max(0.0, (c - x) / (c - b))


@dataclass(frozen=True)
class FuzzyRuleBase:
    """Two-input (e, ec) zero-order Sugeno rule base with three outputs (dKp, dKi, dKd)."""

    labels: tuple[str, ...]
    sets: tuple[tuple[float, float, float], ...]            # one triangle per label
    tables: Mapping[str, tuple[tuple[float, ...], ...]]     # output -> [e][ec] singleton values

    def memberships(self, x: float) -> list[float]:
        """Membership of x in every input set (x is clipped to [-1, 1] by the caller)."""
        return [triangle(x, abc) for abc in self.sets]

    def infer(self, e: float, ec: float) -> tuple[float, float, float]:
        """(dKp, dKi, dKd) = sum_ij w_ij v_ij / sum_ij w_ij with w_ij = mu_i(e) mu_j(ec)."""
        me = self.memberships(e)
        mc = self.memberships(ec)
        num = [0.0, 0.0, 0.0]
        den = 0.0
        tables = [self.tables[name] for name in GAIN_OUTPUTS]
        for i, wi in enumerate(me):
            if wi == 0.0:
                continue
            for j, wj in enumerate(mc):
                if wj == 0.0:
                    continue
                w = wi * wj
                den += w
                for k in range(3):
                    num[k] += w * tables[k][i][j]
        return (num[0] / den, num[1] / den, num[2] / den)


def _rule_error(where: str, rule: str) -> ParameterError:
    return ParameterError(f"fuzzy rule base {where}: breaks the rule {rule}")


def rule_base_from_mapping(tree: Mapping[str, Any], where: str = "") -> FuzzyRuleBase:
    """Validate a parsed rule-base mapping (the YAML layout of ``fuzzy_pid_rules.yaml``)."""
    where = where or "(mapping)"
    if not isinstance(tree, Mapping):
        raise _rule_error(where, "the file is a mapping")
    if tree.get("inference") != "sugeno":
        raise _rule_error(where, f"inference = 'sugeno' (got {tree.get('inference')!r})")
    labels = tree.get("labels")
    if not isinstance(labels, list) or len(labels) < 2 or not all(isinstance(x, str) for x in labels) \
            or len(set(labels)) != len(labels):
        raise _rule_error(where, "labels is a list of at least 2 distinct names")
    sets_in = tree.get("input_sets")
    if not isinstance(sets_in, Mapping) or set(sets_in) != set(labels):
        raise _rule_error(where, f"input_sets has one triangle per label {labels}")
    sets: list[tuple[float, float, float]] = []
    for name in labels:
        abc = sets_in[name]
        if not isinstance(abc, list) or len(abc) != 3 or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in abc):
            raise _rule_error(where, f"input_sets.{name} is [left, peak, right] of finite numbers")
        a, b, c = (float(v) for v in abc)
        if not (a <= b <= c and a < c):
            raise _rule_error(where, f"input_sets.{name} = {abc}: left <= peak <= right, left < right")
        sets.append((a, b, c))
    peaks = [s[1] for s in sets]
    if any(q <= p for p, q in zip(peaks, peaks[1:])):
        raise _rule_error(where, f"input set peaks strictly increase in label order (got {peaks})")
    for n in range(401):   # the sets must cover the whole normalised input range
        x = -1.0 + n * 0.005
        if sum(triangle(x, s) for s in sets) <= 0.0:
            raise _rule_error(where, f"the input sets cover [-1, 1] (nothing fires at {x:.3f})")
    values = tree.get("output_values")
    if not isinstance(values, Mapping) or not values:
        raise _rule_error(where, "output_values maps output labels to numbers")
    for name, v in values.items():
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not -1.0 <= float(v) <= 1.0:
            raise _rule_error(where, f"output_values.{name} = {v!r} is a number in [-1, 1]")
    rules = tree.get("rules")
    if not isinstance(rules, Mapping) or set(rules) != set(GAIN_OUTPUTS):
        raise _rule_error(where, f"rules has exactly the tables {GAIN_OUTPUTS}")
    n = len(labels)
    tables: dict[str, tuple[tuple[float, ...], ...]] = {}
    for out in GAIN_OUTPUTS:
        table = rules[out]
        if (not isinstance(table, list) or len(table) != n
                or not all(isinstance(r, list) and len(r) == n for r in table)):
            raise _rule_error(where, f"rules.{out} is a {n} x {n} table (rows e, columns ec)")
        unknown = sorted({str(x) for row in table for x in row if x not in values})
        if unknown:
            raise _rule_error(where, f"rules.{out} names only output labels {sorted(values)} (unknown {unknown})")
        tables[out] = tuple(tuple(float(values[x]) for x in row) for row in table)
    return FuzzyRuleBase(tuple(labels), tuple(sets), tables)


def load_rule_base(path: str | Path | None = None) -> FuzzyRuleBase:
    """Load and validate a rule-base YAML (None or "": the shipped ``fuzzy_pid_rules.yaml``)."""
    if path:
        text = read_untrusted_text(path, "fuzzy rule base")
        where = str(path)
    else:
        text = resources.files("controller_nodes").joinpath("fuzzy_pid_rules.yaml").read_text()
        where = "fuzzy_pid_rules.yaml"
    return rule_base_from_mapping(load_untrusted_yaml(text, f"fuzzy rule base {where}"), where)


@dataclass(frozen=True)
class FuzzyPIDConfig:
    """Validated fuzzy PID gains and rule base (ours, ``marine_vehicles/xauv/README.md``, baselines)."""

    PARAMETERS = FUZZY_PID_PARAMETERS

    model: FinnedAUVModel
    rules: FuzzyRuleBase
    k0: tuple[Triple, Triple, Triple]          # (Kp0, Ki0, Kd0), each (u, q, r)
    k_range: tuple[Triple, Triple, Triple]
    e_scale: Triple
    ec_scale: Triple
    integral_limit: Triple
    derivative_filter_time_constant: float

    def __post_init__(self) -> None:
        """Refuses gains that break the law's rules (however the config is built)."""
        for name, k0, rng in zip(GAIN_OUTPUTS, self.k0, self.k_range):
            check_entries(f"{name}0", k0, AXES, "> 0" if name == "kp" else ">= 0")
            check_entries(f"{name}_range", rng, AXES, ">= 0")
        for name in ("e_scale", "ec_scale", "integral_limit"):
            check_entries(name, getattr(self, name), AXES, "> 0")
        for name, k0, rng, table in zip(GAIN_OUTPUTS, self.k0, self.k_range, GAIN_OUTPUTS):
            lowest = min(min(row) for row in self.rules.tables[table])
            for axis, base, r in zip("uqr", k0, rng):
                # the scheduled gain never changes sign: K0 + range * min(dK) >= 0 (> 0 for Kp)
                floor = base + r * lowest
                if floor < 0.0 or (name == "kp" and floor <= 0.0):
                    op = ">" if name == "kp" else ">="
                    msg = (f"parameters '{name}0[{axis}]' = {base}, '{name}_range[{axis}]' = {r} break the rule "
                           f"{name}0 + {name}_range * min(d{name}) {op} 0 (min(d{name}) = {lowest} in the rule base)")
                    raise ParameterError(msg)

    @classmethod
    def from_parameters(cls, given: Mapping[str, Any], model: FinnedAUVModel) -> FuzzyPIDConfig:
        """Build from a flat parameter mapping for ``model`` (checked in ``__post_init__``)."""
        p = resolve_parameters(FUZZY_PID_PARAMETERS, given)
        k0 = tuple(vector_parameter(p, f"{k}0", AXES) for k in GAIN_OUTPUTS)
        ranges = tuple(vector_parameter(p, f"{k}_range", AXES) for k in GAIN_OUTPUTS)
        return cls(
            model=model,
            rules=load_rule_base(p["rules_file"] or None),
            k0=(k0[0], k0[1], k0[2]),
            k_range=(ranges[0], ranges[1], ranges[2]),
            e_scale=vector_parameter(p, "e_scale", AXES),
            ec_scale=vector_parameter(p, "ec_scale", AXES),
            integral_limit=vector_parameter(p, "integral_limit", AXES),
            derivative_filter_time_constant=p["derivative_filter_time_constant"],
        )


class FuzzyPIDLaw:
    """Fuzzy gain-scheduled PID on (u, q, r); keeps the integrals and the derivative filter."""

    def __init__(self, config: FuzzyPIDConfig) -> None:
        self.config = config
        self.model = config.model
        self.reset()

    def reset(self) -> None:
        """Integrals and filter to their initial state, forget the stamps."""
        self._gate = StepGate()
        # integrates z = nu - nu_d = -e (the shared helper's convention); the law uses -int z
        self._integral = RateErrorIntegral(self.config.integral_limit)
        self._lagged: list[float] | None = None
        self._previous = (0.0, 0.0, 0.0)
        self.gains: tuple[Triple, Triple, Triple] = self.config.k0   # last scheduled (Kp, Ki, Kd) per axis

    def step(
        self, stamp_ns: int, *, state: Sequence[float], command: Sequence[float],
        command_rates: Sequence[float], estimate_forces: Sequence[float],
    ) -> ControlOutput:
        """(X_T, tau_q_d, tau_r_d) at ``stamp_ns``; MessageRejected (state unchanged) on bad inputs, or a finite
        sample so far outside any motion that the output or the state would not be finite."""
        dt = self._gate.check(stamp_ns, state, command, command_rates, estimate_forces)
        c = self.config
        a = axis_inputs(self.model, state, command, command_rates, estimate_forces)
        z = a.z
        e = (-z[0], -z[1], -z[2])
        # ec: derivative of the lagged error
        if self._lagged is None or dt <= 0.0:
            lagged = list(e)
            ec = (0.0, 0.0, 0.0)
        else:
            T = c.derivative_filter_time_constant
            gain = 1.0 - math.exp(-dt / T) if T > 0.0 else 1.0
            prev = self._lagged
            lagged = [prev[i] + gain * (e[i] - prev[i]) for i in range(3)]
            ec = ((lagged[0] - prev[0]) / dt, (lagged[1] - prev[1]) / dt, (lagged[2] - prev[2]) / dt)
        limits = actuator_limits(self.model, a.nu[0])
        checkpoint = Checkpoint(self, ("_integral",))
        int_z = self._integral.advance(dt, z, self._previous, limits)
        out = [0.0, 0.0, 0.0]
        kp_s, ki_s, kd_s = [0.0] * 3, [0.0] * 3, [0.0] * 3
        (kp0, ki0, kd0), (rp, ri, rd) = c.k0, c.k_range
        for i in range(3):
            dkp, dki, dkd = c.rules.infer(sat(e[i] / c.e_scale[i], 1.0), sat(ec[i] / c.ec_scale[i], 1.0))
            kp = kp0[i] + rp[i] * dkp
            ki = ki0[i] + ri[i] * dki
            kd = kd0[i] + rd[i] * dkd
            out[i] = a.inertia[i] * (kp * e[i] - ki * int_z[i] + kd * ec[i])
            kp_s[i], ki_s[i], kd_s[i] = kp, ki, kd
        checkpoint.keep_if_finite(f"controller output or state at {stamp_ns} ns", out, lagged, int_z)
        self.gains = ((kp_s[0], kp_s[1], kp_s[2]), (ki_s[0], ki_s[1], ki_s[2]), (kd_s[0], kd_s[1], kd_s[2]))
        self._lagged = lagged
        self._previous = (out[0], out[1], out[2])
        self._gate.accept(stamp_ns)
        return ControlOutput(stamp_ns, out[0], out[1], out[2], 0.0, 0.0, 0.0, 0.0)
