# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# GA-tuned (smc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 72 evaluations, wall 1155 s; best J = 15715.7
# GA bounds (log-uniform genes per group angles/positions): angles.lambda [0.5, 20], angles.k [0.5, 200], angles.rate [5, 250], positions.lambda [0.5, 20], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method smc --scenario uvms_setpoint_smc --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga_smc.json --write scenarios/uvms_setpoint_smc.yaml scenarios/uvms_track_smc.yaml
# GA genes: [0.854968, 0.741287, 0.685934, 0.192519, 0.645923, 0.987183]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_setpoint_smc
    description: SMC baseline set point (GA-tuned gains, same budget as MS-ISMC)
    executables: []
plant:
  ros__parameters:
    variant: physical
    control_period: 0.002
    integration_step: 0.002
    duration: 10.0
    initial_position: [0.5235987755982988, 0.7853981633974483, 0.5235987755982988,
      0.05, 0.05]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0]
    max_thrust: 500.0
    max_joint_torque: 20.0
    disturbance: {amplitude: 0.5, frequency: 0.15707963267948966, delay: 20.0}
guidance:
  ros__parameters:
    offset: [0.0, 0.0, 0.0, 3.0, 3.0]
    sin_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
    cos_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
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
