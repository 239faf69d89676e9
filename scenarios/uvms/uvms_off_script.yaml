# Off the paper's script (marine_vehicles/uvms/README.md, "Saturation safeguards", "Pass criteria"): MS-ISMC with the
# GA-tuned set-point gains of uvms_setpoint (unchanged) and the saturation safeguards on (the node defaults, written out:
# the reference governor, the limited joint torques in the inverse dynamics, the saturation anti-windup),
# from the paper's start to a far set point with the paper's curve (1/4 speed) around it.
# The base scenario of campaigns/uvms_off_script.yaml, which varies the set point and the amplitude.
scenario:
  ros__parameters:
    name: uvms_off_script
    vehicle: uvms
    description: MS-ISMC off the paper's script (far set point, the paper's curve around it), safeguards on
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
    method: msismc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    max_thrust: 500.0
    max_joint_torque: 20.0
    governor: true
    governor_share: 0.5
    joint_saturation: true
    msismc:
      kp: [6.604, 197.168, 142.165, 37.4367, 37.4367]
      ki: [3.62279, 2501.97, 1440.58, 155.445, 155.445]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [11.0542, 6.97587, 72.681, 22.8426, 22.8426]
      phi: [0.0987464, 0.224134, 1.41076, 0.480902, 0.480902]
      conditional_integration: true
      saturation_anti_windup: true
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
