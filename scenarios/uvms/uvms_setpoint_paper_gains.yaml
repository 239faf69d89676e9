# Seed 003 section 5.2 with the gains of Table 2 as printed (OCR digits kept, e.g. ki[3] = 0.9, kp[1] = 0.006001).
# Seed 003 section 5.2 (marine_vehicles/uvms/README.md): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
scenario:
  ros__parameters:
    name: uvms_setpoint_paper_gains
    vehicle: uvms
    description: MS-ISMC set point with the printed Table 2 gains (shows that they
      fail; see marine_vehicles/uvms/README.md)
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
    method: msismc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    max_thrust: 500.0
    max_joint_torque: 20.0
    # the paper's exact setting (marine_vehicles/uvms/README.md, "Saturation safeguards"): the saturation
    # safeguards would change this case's figures by more than 1 %, so they are off here
    governor: false
    joint_saturation: false
    msismc:
      ki: [0.095, 0.095, 0.092, 0.9, 0.09]
      kp: [1.0e-05, 0.006001, 1.0e-05, 1.0e-05, 1.0e-05]
      kd: [0.0068, 0.0068, 0.0065, 0.0061, 0.0061]
      rho: [300.0, 300.0, 300.0, 150.0, 150.0]
      phi: [100.0, 100.0, 98.0, 105.0, 105.0]
      saturation_anti_windup: false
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
