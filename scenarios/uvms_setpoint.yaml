# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# GA-tuned (msismc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 75 evaluations, wall 1207 s; best J = 15725.5
# GA bounds (log-uniform genes per group angles/positions): angles.omega [0.5, 20], angles.zeta [0.4, 2], angles.rho [0.5, 200], angles.rate [5, 250], positions.omega [0.5, 20], positions.zeta [0.4, 2], positions.rho [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method msismc --scenario uvms_setpoint --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga_msismc.json --write scenarios/uvms_setpoint.yaml scenarios/uvms_track.yaml
# GA genes: [0.741755, 0.904202, 0.681982, 0.93317, 0.859843, 0.99099, 0.576657, 0.156377]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_setpoint
    description: MS-ISMC set point (GA-tuned gains)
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
    method: msismc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    msismc:
      kp: [26.4488, 26.4488, 26.4488, 47.0166, 47.0166]
      ki: [59.5131, 59.5131, 59.5131, 142.226, 142.226]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [29.7528, 29.7528, 29.7528, 15.8294, 15.8294]
      phi: [0.154572, 0.154572, 0.154572, 1.71718, 1.71718]
allocator:
  ros__parameters: {max_thrust: 500.0, max_joint_torque: 20.0}
