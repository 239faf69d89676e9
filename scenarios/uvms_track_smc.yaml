# Seed 003 section 5.3 (SPEC 8.5): the paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order) time-scaled by 1/4 (t -> t/4, 40 s, peak base speed 0.79 m/s) on the physical plant; the paper's
# speed needs about 1.7 kN of drag force, beyond the 500 N thrusters (see uvms_track_paper_speed).
# GA-tuned (smc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 72 evaluations, wall 1155 s; best J = 15715.7
# GA bounds (log-uniform genes per group angles/positions): angles.lambda [0.5, 20], angles.k [0.5, 200], angles.rate [5, 250], positions.lambda [0.5, 20], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method smc --scenario uvms_setpoint_smc --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga_smc.json --write scenarios/uvms_setpoint_smc.yaml scenarios/uvms_track_smc.yaml
# GA genes: [0.854968, 0.741287, 0.685934, 0.192519, 0.645923, 0.987183]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_track_smc
    description: SMC tracking of the 1/4 time-scaled paper curve (gains GA-tuned on
      uvms_setpoint_smc)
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
    method: smc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    smc:
      lambda: [11.7133, 11.7133, 11.7133, 1.01718, 1.01718]
      k: [42.4467, 42.4467, 42.4467, 23.9717, 23.9717]
      phi: [0.580086, 0.580086, 0.580086, 0.100817, 0.100817]
allocator:
  ros__parameters: {max_thrust: 500.0, max_joint_torque: 20.0}
