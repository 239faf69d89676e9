# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# GA-tuned (smc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 75 evaluations, wall 833 s; best J = 15322.8
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.lambda [0.5, 20], base.k [0.5, 200], base.rate [5, 250], joint1.lambda [0.5, 20], joint1.k [0.5, 200], joint1.rate [5, 250], joint2.lambda [0.5, 20], joint2.k [0.5, 200], joint2.rate [5, 250], positions.lambda [0.5, 20], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method smc --scenario uvms_setpoint_smc --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga3_smc.json --write scenarios/uvms_setpoint_smc.yaml scenarios/uvms_track_smc.yaml
# GA genes: [0.924257, 0.459634, 0.636337, 0.226487, 0.606418, 0.87813, 0.520675, 0.796656, 0.578637, 0.173885, 0.758502, 0.717086]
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
      lambda: [15.1246, 1.15297, 3.41289, 0.949606, 0.949606]
      k: [7.85175, 18.9193, 59.1449, 47.0584, 47.0584]
      phi: [0.13028, 0.121905, 1.22988, 0.569324, 0.569324]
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
