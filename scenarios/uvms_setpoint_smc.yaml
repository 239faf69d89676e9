# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# GA-tuned (smc): DEAP, population 16 x 3 generations, seed 6, horizon 10 s, 59 evaluations, wall 238 s; best cost = 12926
# GA cost: SPEC 8.5 J (eta 1e3, gamma 1e-6) + steady-error term, weight 100 on (e_i / 2 % band)^2 from 0.5 x horizon
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.lambda [0.5, 100], base.k [0.5, 200], base.rate [5, 250], joint1.lambda [0.5, 100], joint1.k [0.5, 200], joint1.rate [5, 250], joint2.lambda [0.5, 100], joint2.k [0.5, 200], joint2.rate [5, 250], positions.lambda [0.5, 100], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method smc --scenario uvms_setpoint_smc --population 16 --generations 3 --seed 6 --horizon 10 --steady-weight 100 --steady-from 0.5 --workers 2 --initial ROUND3.json --checkpoint ROUND4.json (round 4 of 4: rounds 1-3 16 x 8 generations, seeds 3, 4, 5, each started from the previous best; docs/deviations/uvms-smc-tuning.md)
# GA genes: [0.240428, 0.685396, 0.357152, 0.920454, 0.986637, 0.226651, 0.996398, 0.97798, 0.842896, 0.502601, 0.63535, 0.314574]
# GA initial individuals (earlier rounds' best): [[0.334246, 0.685396, 0.410603, 0.920454, 0.986637, 0.21935, 0.996407, 0.97798, 0.842896, 0.502601, 0.63535, 0.314574]]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_setpoint_smc
    vehicle: uvms
    description: SMC baseline set point (GA-tuned gains, same budget as MS-ISMC)
    executables: [plant_sim_node/uvms_plant, guidance_node/uvms_reference, controller_nodes/uvms_controller,
      allocator_node/uvms_allocator, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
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
    use_sim_time: true
    offset: [0.0, 0.0, 0.0, 3.0, 3.0]
    sin_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
    cos_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
controller:
  ros__parameters:
    use_sim_time: true
    method: smc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    smc:
      lambda: [1.78732, 65.6087, 98.1098, 7.16919, 7.16919]
      k: [30.3676, 184.611, 175.281, 22.5003, 22.5003]
      phi: [1.50193, 15.213, 1.29631, 1.31452, 1.31452]
allocator:
  ros__parameters: {use_sim_time: true, max_thrust: 500.0, max_joint_torque: 20.0}
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, joint_states, odom, joint_reference, generalized_force/command,
      controller/surface, actuators/command, allocator/unallocated, actuators/applied,
      disturbance/truth, diagnostics]
    topic_types: [generalized_force/command=sensor_msgs/msg/JointState, controller/surface=sensor_msgs/msg/JointState,
      allocator/unallocated=sensor_msgs/msg/JointState, disturbance/truth=sensor_msgs/msg/JointState]
