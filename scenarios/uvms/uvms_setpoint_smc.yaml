# Seed 003 section 5.2 (marine_vehicles/uvms/README.md): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
# GA-tuned (smc): DEAP, population 16 x 6 generations, seed 8, horizon 10 s, 100 evaluations, wall 238 s; best cost = 12548.4
# GA cost: seed 003's J (eta 1e3, gamma 1e-6) + steady-error term, weight 100 on (e_i / 2 % band)^2 from 0.5 x horizon
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.lambda [0.5, 100], base.k [0.5, 200], base.rate [5, 250], joint1.lambda [0.5, 100], joint1.k [0.5, 200], joint1.rate [5, 250], joint2.lambda [0.5, 100], joint2.k [0.5, 200], joint2.rate [5, 250], positions.lambda [0.5, 100], positions.k [0.5, 200], positions.rate [5, 250]
# GA command: marine tune uvms --method smc --scenario uvms_setpoint_smc --population 16 --generations 6 --seed 8 --workers 1 (the 10 s horizon and the steady-error term, weight 100 from half the horizon, are the spec's defaults, marine_vehicles/uvms/tuning.py; this round also started from the earlier rounds' best individual, the 'GA initial individuals' line below, which marine tune does not take; round 6 of 6: rounds 1-3 16 x 8 generations, seeds 3, 4, 5, round 4 16 x 3, seed 6, round 5 16 x 4, seed 7 with half the population round 4's best, each started from the previous best; marine_vehicles/uvms/README.md, GA tuning)
# GA genes: [0.240945, 0.665023, 0.354354, 0.935942, 0.986637, 0.332722, 0.996398, 0.97798, 0.842896, 0.503612, 0.63535, 0.343134]
# GA initial individuals (earlier rounds' best): [[0.240945, 0.685396, 0.354354, 0.935942, 0.986637, 0.226651, 0.996398, 0.97798, 0.842896, 0.502601, 0.63535, 0.314574]]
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
    max_thrust: 500.0
    max_joint_torque: 20.0
    # the paper's exact setting (marine_vehicles/uvms/README.md, "Saturation safeguards"): the saturation
    # safeguards would change this case's figures by more than 1 %, so they are off here
    governor: false
    joint_saturation: false
    smc:
      lambda: [1.79222, 71.2198, 98.1098, 7.20768, 7.20768]
      k: [26.8781, 184.611, 175.281, 22.5003, 22.5003]
      phi: [1.34398, 10.0462, 1.29631, 1.17556, 1.17556]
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
