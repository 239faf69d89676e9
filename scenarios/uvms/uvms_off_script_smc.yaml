# Off the paper's script (marine_vehicles/uvms/README.md, "Saturation safeguards", "Pass criteria"): SMC with the
# GA-tuned set-point gains of uvms_setpoint_smc (unchanged) and the saturation safeguards on (the node defaults, written out:
# the reference governor, the limited joint torques in the inverse dynamics),
# from the paper's start to a far set point with the paper's curve (1/4 speed) around it.
# The base scenario of campaigns/uvms_off_script.yaml, which varies the set point and the amplitude.
scenario:
  ros__parameters:
    name: uvms_off_script_smc
    vehicle: uvms
    description: SMC off the paper's script (far set point, the paper's curve around it), safeguards on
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
    offset: [0.3, 0.0, 1.0, -5.0, 4.0]
    sin_amplitude: [0.0, 1.0, 0.0, 1.0, 0.0]
    cos_amplitude: [1.0, 0.0, -1.0, 0.0, 1.0]
    frequency: 3.141592653589793
    time_scale: 0.25
controller:
  ros__parameters:
    use_sim_time: true
    method: smc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    max_thrust: 500.0
    max_joint_torque: 20.0
    governor: true
    governor_share: 0.5
    joint_saturation: true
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
