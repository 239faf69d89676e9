# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
# GA-tuned (smc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 75 evaluations, wall 1122 s; best J = 14301.3
# GA bounds (log-uniform genes per group base/joints/positions): base.lambda [0.5, 20], base.k [0.5, 200], base.rate [5, 250], joints.lambda [0.5, 20], joints.k [0.5, 200], joints.rate [5, 250], positions.lambda [0.5, 20], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method smc --scenario uvms_setpoint_smc --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga2_smc.json --write scenarios/uvms_setpoint_smc.yaml scenarios/uvms_track_smc.yaml
# GA genes: [0.236641, 0.339106, 0.603111, 0.584252, 0.993211, 0.695271, 0.923058, 0.828561, 0.155596]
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
      lambda: [1.19697, 4.31496, 4.31496, 15.0579, 15.0579]
      k: [3.81367, 192.028, 192.028, 71.6038, 71.6038]
      phi: [0.072062, 2.53017, 2.53017, 7.79135, 7.79135]
allocator:
  ros__parameters: {max_thrust: 500.0, max_joint_torque: 20.0}
