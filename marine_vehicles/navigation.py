"""The sensors and estimator nodes of any vehicle (docs/NAVIGATION.md): the sensor models on the plant's truth,
and the navigation EKF on those measurements, publishing ``odometry/filtered`` in the vehicle's own odometry
format, which its guidance, observer, controller and allocator read when their ``odometry_topic`` says so.

A vehicle opts in with two roles in its ``vehicle.py`` (``"sensors": "marine_vehicles.navigation:SENSORS_5DOF"``
and ``"estimator": "marine_vehicles.navigation:ESTIMATOR_5DOF"``, or the ``_6DOF`` pair for a quaternion state).

The lock-step schedule: the IMU samples at every control step (``sensors.imu.rate`` is the control rate) and
drives the estimator's step; the DVL, pressure and position fix come on their own grids, every
round(1e9 / rate) ns from t = 0 (a position fix ``sensors.fix.latency`` later, stamped with its measurement time),
and are soft inputs of the estimator on that schedule (:class:`~marine_msgs_py.channel.Port`): only the steps of
a sensor's grid wait for it, and at each of them the sensors node publishes (a DVL without bottom lock as a
sample marked invalid), so a lock-step run stays deterministic.  :func:`check_scenario` (the roles' rule, run
by the scenario loader) holds the sections to that: grids that are multiples of the plant's control period, the
same schedule in both sections.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import partial
from typing import Any

from controller_nodes.navigation_ekf import ESTIMATOR_PARAMETERS, NavigationEKF, NavigationEKFConfig
from marine_msgs_py.channel import Channel, Port, expected_at
from marine_msgs_py.channels import state5_channel, state6_channel
from marine_msgs_py.component import Component, Outputs
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.parameters import ParameterSpec
from marine_msgs_py.registry import Role
from marine_msgs_py.sensor_channels import (
    DVL,
    IMU,
    POSITION_FIX,
    PRESSURE,
    dvl_channel,
    filtered_odometry_channel,
    imu_channel,
    position_fix_channel,
    pressure_channel,
)
from marine_msgs_py.timeutil import ns_from_seconds
from marine_msgs_py.topics import FrameIds, odometry_topic
from plant_sim_node.sensors import (
    SENSOR_PARAMETERS,
    SensorSuite,
    SensorSuiteConfig,
    TrueKinematics,
    depth_from_pressure,
    grid_period_ns,
    kinematics_from_state5,
    kinematics_from_state6,
)

__all__ = ["ESTIMATOR_5DOF", "ESTIMATOR_6DOF", "SENSORS_5DOF", "SENSORS_6DOF", "check_scenario"]

#: The parameters of the sensors node the estimator's schedule copies (check_scenario holds them equal).
SCHEDULE_NAMES = ("sensors.dvl.rate", "sensors.pressure.rate", "sensors.fix.rate", "sensors.fix.latency")
_SCHEDULE = tuple(s for s in SENSOR_PARAMETERS if s.name in SCHEDULE_NAMES)
#: The pressure-to-depth constants the estimator needs, as the sensor's parameters (same names, same defaults).
_DEPTH_NAMES = ("sensors.pressure.water_density", "sensors.pressure.atmospheric", "sensors.gravity")
_DEPTH = tuple(s for s in SENSOR_PARAMETERS if s.name in _DEPTH_NAMES)


class _VehicleState:
    """The state format of a vehicle: its odometry channel and the truth kinematics of a decoded state."""

    def __init__(self, six_dof: bool) -> None:
        self.six_dof = six_dof
        self.channel: Callable[[str, FrameIds], Channel] = state6_channel if six_dof else state5_channel
        self.kinematics: Callable[[Any], TrueKinematics] = kinematics_from_state6 if six_dof else kinematics_from_state5


# --- sensors --------------------------------------------------------------------------------------

class SensorsComponent(Component):
    """The sensor suite on the truth of ``odometry_topic`` (default ``odom``): ``imu`` every step, ``dvl``,
    ``pressure`` and ``position_fix`` on their grids (module docstring)."""

    def __init__(self, p: Mapping[str, Any], state: _VehicleState) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = SensorSuiteConfig.from_parameters(p)
        self.suite = SensorSuite(self.config)
        self.state = state
        self.inputs = {"odom": Port(state.channel(odometry_topic(p), frames))}
        outputs = {"imu": imu_channel(frames), "dvl": dvl_channel(frames), "pressure": pressure_channel(frames)}
        if self.config.fix.rate > 0.0:
            outputs["fix"] = position_fix_channel(frames)
        self.outputs = outputs
        imu = self.config.imu
        self._imu_variances = ((imu.roll_pitch_sigma ** 2,) * 2 + (imu.heading_sigma ** 2,),
                               (imu.gyro_sigma ** 2,) * 3, (imu.accel_sigma ** 2,) * 3)
        self._dvl_every_ns = grid_period_ns(self.config.dvl.rate)
        self.dvl_lost = 0

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        out = self.suite.step(stamp_ns, self.state.kinematics(inputs["odom"]))
        values: dict[str, Any] = {}
        if out.imu is not None:
            i = out.imu
            values["imu"] = (i.stamp_ns, i.orientation, i.angular_rate, i.specific_force, *self._imu_variances)
        if out.dvl is not None:
            d = out.dvl
            values["dvl"] = (d.stamp_ns, True, d.velocity, tuple(s * s for s in d.sigma))
        elif self._dvl_every_ns and expected_at(stamp_ns, self._dvl_every_ns, 0):
            self.dvl_lost += 1             # a grid time without bottom lock: published, marked invalid
            values["dvl"] = (stamp_ns, False, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        if out.pressure is not None:
            values["pressure"] = (out.pressure.stamp_ns, out.pressure.pressure_pa, out.pressure.variance)
        if out.fix is not None:
            values["fix"] = (out.fix.stamp_ns, out.fix.position, out.fix.covariance)
        return values

    def flags(self) -> Mapping[str, str]:
        return {"seed": str(self.suite.seed), "dvl_without_bottom_lock": str(self.dvl_lost),
                "fixes_pending": str(self.suite.fix.pending)}


# --- estimator ------------------------------------------------------------------------------------

class EstimatorComponent(Component):
    """The navigation EKF: an IMU step each control step (predict, then the AHRS attitude), the DVL, depth and
    position fixes of the step (a late fix at the state of its time), and ``odometry/filtered``."""

    def __init__(self, p: Mapping[str, Any], state: _VehicleState) -> None:
        frames = FrameIds.from_parameters(p)
        self.config = NavigationEKFConfig.from_parameters(p)
        self.ekf = NavigationEKF(self.config)
        self.six_dof = state.six_dof
        schedule = {n: float(p[n]) for n in SCHEDULE_NAMES}
        latency_ns = ns_from_seconds(schedule["sensors.fix.latency"])
        inputs = {"imu": Port(imu_channel(frames)),
                  "dvl": Port(dvl_channel(frames), soft=True, every_ns=grid_period_ns(schedule["sensors.dvl.rate"]),
                              source_node="sensors"),
                  "pressure": Port(pressure_channel(frames), soft=True,
                                   every_ns=grid_period_ns(schedule["sensors.pressure.rate"]), source_node="sensors")}
        if schedule["sensors.fix.rate"] > 0.0:
            inputs["fix"] = Port(position_fix_channel(frames), soft=True,
                                 every_ns=grid_period_ns(schedule["sensors.fix.rate"]), latency_ns=latency_ns,
                                 source_node="sensors")
        self.inputs = inputs
        self.outputs = {"odometry": filtered_odometry_channel(frames, six_dof=state.six_dof)}
        self._depth = (float(p["sensors.pressure.water_density"]), float(p["sensors.gravity"]),
                       float(p["sensors.pressure.atmospheric"]))
        self._refused: list[tuple[str, str]] = []
        self.refused_updates: dict[str, int] = {}
        self.started = False

    @property
    def core_source(self) -> str:
        return IMU

    def step(self, stamp_ns: int, inputs: Mapping[str, Any]) -> Outputs:
        _, q, omega, f, var_att, _, _ = inputs["imu"]
        ekf = self.ekf
        sigma_roll_pitch, sigma_yaw = _sigma("IMU attitude", var_att[0]), _sigma("IMU attitude", var_att[2])
        if self.started:
            ekf.predict(stamp_ns, omega, f)
        else:                                   # the first sample starts the filter: attitude from the AHRS,
            ekf.initialise(stamp_ns, q_wxyz=q)  # position and velocity from estimator.initial_state
            self.started = True
        self._update(IMU, partial(ekf.update_orientation, stamp_ns, q, sigma_roll_pitch, sigma_yaw))
        for _, (t, valid, v, var) in inputs["dvl"].samples:
            if valid:
                self._update(DVL, partial(self._update_dvl, t, v, var))
        for _, (t, pressure, var) in inputs["pressure"].samples:
            self._update(PRESSURE, partial(self._update_depth, t, pressure, var))
        if "fix" in inputs:
            for _, (t, position, var) in inputs["fix"].samples:
                self._update(POSITION_FIX, partial(ekf.update_position, t, position, var))
        e = ekf.estimate()
        if self.six_dof:
            state: tuple[float, ...] = (*e.position, *e.quaternion, *e.velocity, *e.angular_rate)
        else:
            state = (*e.position, e.euler[1], e.euler[2], *e.velocity, e.angular_rate[1], e.angular_rate[2])
        return {"odometry": (state, e.pose_covariance, e.twist_covariance)}

    def _update_dvl(self, stamp_ns: int, velocity: Any, variances: Any) -> None:
        self.ekf.update_dvl(stamp_ns, velocity, tuple(_sigma("DVL", x) for x in variances))

    def _update_depth(self, stamp_ns: int, pressure: float, variance: float) -> None:
        rho, g, atmospheric = self._depth
        self.ekf.update_depth(stamp_ns, depth_from_pressure(pressure, rho, g, atmospheric),
                              max(_sigma("pressure", variance), 1e-6) / (rho * g))

    def _update(self, topic: str, update: Callable[[], Any]) -> None:
        """One measurement update; one the filter refuses (its gate, a fix older than its history) is counted
        against its topic and the step goes on."""
        try:
            update()
        except MessageRejected as exc:
            self._refused.append((topic, str(exc)))
            self.refused_updates[topic] = self.refused_updates.get(topic, 0) + 1

    def rejections(self) -> list[tuple[str, str]]:
        out, self._refused = self._refused, []
        return out

    def flags(self) -> Mapping[str, str]:
        return {f"refused_updates/{topic}": str(n) for topic, n in sorted(self.refused_updates.items())}


def _sigma(what: str, variance: float) -> float:
    """The standard deviation of a variance a sensor message carries; MessageRejected unless it is finite and >= 0."""
    if not 0.0 <= variance < math.inf:
        msg = f"{what} variance {variance} is not a finite value >= 0"
        raise MessageRejected(msg)
    return math.sqrt(variance)


# --- the rules across sections ---------------------------------------------------------------------

def check_scenario(scenario: Any) -> None:
    """With a sensors and an estimator node: the IMU at the plant's control rate, every other grid (and the fix
    latency) a multiple of the control period, and the estimator's schedule the sensors node's (module
    docstring); ParameterError naming the parameter otherwise.  Nothing to check without them."""
    sections = {role.role: section for section, (_, role, _) in scenario.nodes.items()}
    if "sensors" not in sections:
        return
    plant = scenario.resolved(sections["plant"])
    period_ns = ns_from_seconds(plant["control_period"])
    sensors = scenario.resolved(sections["sensors"])
    if grid_period_ns(float(sensors["sensors.imu.rate"])) != period_ns:
        msg = (f"sensors.imu.rate = {sensors['sensors.imu.rate']} Hz breaks the rule: the plant's control rate "
               f"({1e9 / period_ns:g} Hz; the IMU drives the estimator's steps)")
        raise ParameterError(msg)
    for name in ("sensors.dvl.rate", "sensors.pressure.rate", "sensors.fix.rate"):
        every = grid_period_ns(float(sensors[name]))
        if every % period_ns:
            msg = (f"{name} = {sensors[name]} Hz breaks the rule: its period a multiple of the control period "
                   f"{period_ns * 1e-9:g} s")
            raise ParameterError(msg)
    if ns_from_seconds(float(sensors["sensors.fix.latency"])) % period_ns:
        msg = (f"sensors.fix.latency = {sensors['sensors.fix.latency']} s breaks the rule: a multiple of the "
               "control period")
        raise ParameterError(msg)
    if "estimator" in sections:
        estimator = scenario.resolved(sections["estimator"])
        for name in (*SCHEDULE_NAMES, *_DEPTH_NAMES):
            if float(estimator[name]) != float(sensors[name]):
                msg = (f"estimator {name} = {estimator[name]} breaks the rule: equal to the sensors node's "
                       f"{sensors[name]} (each node reads only its own section)")
                raise ParameterError(msg)


def _fixed(*specs: ParameterSpec) -> Callable[[Mapping[str, Any]], tuple[ParameterSpec, ...]]:
    return lambda values: specs


def _roles(six_dof: bool) -> tuple[Role, Role]:
    state = _VehicleState(six_dof)
    sensors = Role("sensors", "sensors", _fixed(*SENSOR_PARAMETERS), lambda p: SensorsComponent(p, state),
                   check_scenario=check_scenario)
    estimator = Role("estimator", "estimator", _fixed(*ESTIMATOR_PARAMETERS, *_SCHEDULE, *_DEPTH),
                     lambda p: EstimatorComponent(p, state), check_scenario=check_scenario)
    return sensors, estimator


SENSORS_5DOF, ESTIMATOR_5DOF = _roles(six_dof=False)
SENSORS_6DOF, ESTIMATOR_6DOF = _roles(six_dof=True)
