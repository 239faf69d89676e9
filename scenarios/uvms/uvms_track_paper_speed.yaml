# Seed 003 section 5.3 (marine_vehicles/uvms/README.md) at the paper's speed: [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order), base circling at pi m/s, on the REPLICA plant (gravity only, no drag or buoyancy) with the
# actuator limits lifted (0 = none): the physical plant's drag (about 1.7 kN) and the 500 N thrusters forbid it.
# Put beside the paper's Fig. 9-13; uvms_track is the physical-plant case.
scenario:
  ros__parameters:
    name: uvms_track_paper_speed
    vehicle: uvms
    description: MS-ISMC tracking of the paper curve at the paper speed (pi m/s) on
      the replica plant, limits lifted (gains of uvms_setpoint)
    executables: [plant_sim_node/uvms_plant, guidance_node/uvms_reference, controller_nodes/uvms_controller,
      allocator_node/uvms_allocator, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    variant: replica
    control_period: 0.002
    integration_step: 0.002
    duration: 10.0
    initial_position: [0.5235987755982988, 0.7853981633974483, 0.5235987755982988,
      0.05, 0.05]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0]
    max_thrust: 0.0
    max_joint_torque: 0.0
    disturbance: {amplitude: 0.5, frequency: 0.15707963267948966, delay: 20.0}
guidance:
  ros__parameters:
    use_sim_time: true
    offset: [0.0, 0.0, 1.0, 0.0, 0.0]
    sin_amplitude: [0.0, 1.0, 0.0, 1.0, 0.0]
    cos_amplitude: [1.0, 0.0, -1.0, 0.0, 1.0]
    frequency: 3.141592653589793
    time_scale: 1.0
controller:
  ros__parameters:
    use_sim_time: true
    method: msismc
    variant: replica
    nominal_scale: 0.85
    control_period: 0.002
    max_thrust: 0.0
    max_joint_torque: 0.0
    msismc:
      kp: [15.5686, 47.0009, 37.9624, 7.71312, 7.71312]
      ki: [18.6189, 138.66, 111.016, 48.4279, 48.4279]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [6.02796, 28.0251, 112.991, 0.576103, 0.576103]
      phi: [0.0325342, 2.95693, 5.98561, 0.0122213, 0.0122213]
      conditional_integration: true
allocator:
  ros__parameters: {use_sim_time: true, max_thrust: 0.0, max_joint_torque: 0.0}
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, joint_states, odom, joint_reference, generalized_force/command,
      controller/surface, actuators/command, allocator/unallocated, actuators/applied,
      disturbance/truth, diagnostics]
    topic_types: [generalized_force/command=sensor_msgs/msg/JointState, controller/surface=sensor_msgs/msg/JointState,
      allocator/unallocated=sensor_msgs/msg/JointState, disturbance/truth=sensor_msgs/msg/JointState]
