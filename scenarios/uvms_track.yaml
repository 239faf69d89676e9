# Seed 003 section 5.3 (SPEC 8.5): the paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order) time-scaled by 1/4 (t -> t/4, 40 s, peak base speed 0.79 m/s) on the physical plant; the paper's
# speed needs about 1.7 kN of drag force, beyond the 500 N thrusters (see uvms_track_paper_speed).
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
# GA-tuned (msismc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 72 evaluations, wall 1131 s; best J = 12505.3
# GA bounds (log-uniform genes per group base/joints/positions): base.omega [0.5, 20], base.zeta [0.4, 2], base.rho [0.5, 200], base.rate [5, 250], joints.omega [0.5, 20], joints.zeta [0.4, 2], joints.rho [0.5, 200], joints.rate [5, 250], positions.omega [0.5, 20], positions.zeta [0.4, 2], positions.rho [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method msismc --scenario uvms_setpoint --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga2_msismc.json --write scenarios/uvms_setpoint.yaml scenarios/uvms_track.yaml
# GA genes: [0.294047, 0.072337, 0.806249, 0.229502, 0.718824, 0.860051, 0.747416, 0.918047, 0.394963, 0.385126, 0.445401, 0.580956]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_track
    description: MS-ISMC tracking of the 1/4 time-scaled paper curve (gains GA-tuned
      on uvms_setpoint)
    executables: []
plant:
  ros__parameters:
    variant: physical
    control_period: 0.002
    integration_step: 0.002
    duration: 40.0
    initial_position: [0.5235987755982988, 0.7853981633974483, 0.5235987755982988,
      0.05, 0.05]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0]
    max_thrust: 500.0
    max_joint_torque: 20.0
    disturbance: {amplitude: 0.5, frequency: 0.15707963267948966, delay: 20.0}
guidance:
  ros__parameters:
    offset: [0.0, 0.0, 1.0, 0.0, 0.0]
    sin_amplitude: [0.0, 1.0, 0.0, 1.0, 0.0]
    cos_amplitude: [1.0, 0.0, -1.0, 0.0, 1.0]
    frequency: 3.141592653589793
    time_scale: 0.25
controller:
  ros__parameters:
    method: msismc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    msismc:
      kp: [1.32954, 22.6365, 22.6365, 3.19159, 3.19159]
      ki: [2.18828, 50.2502, 50.2502, 4.60734, 4.60734]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [62.6437, 44.0343, 44.0343, 7.20993, 7.20993]
      phi: [5.10493, 0.242709, 0.242709, 0.148571, 0.148571]
      conditional_integration: true
allocator:
  ros__parameters: {max_thrust: 500.0, max_joint_torque: 20.0}
