# Seed 003 section 5.3 (SPEC 8.5): the paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order) time-scaled by 1/4 (t -> t/4, 40 s, peak base speed 0.79 m/s) on the physical plant; the paper's
# speed needs about 1.7 kN of drag force, beyond the 500 N thrusters (see uvms_track_paper_speed).
# GA-tuned (msismc): DEAP, population 12 x 6 generations, seed 3, horizon 10 s, 74 evaluations, wall 849 s; best J = 16143.3
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.omega [0.5, 20], base.zeta [0.4, 2], base.rho [0.5, 200], base.rate [5, 250], joint1.omega [0.5, 20], joint1.zeta [0.4, 2], joint1.rho [0.5, 200], joint1.rate [5, 250], joint2.omega [0.5, 20], joint2.zeta [0.4, 2], joint2.rho [0.5, 200], joint2.rate [5, 250], positions.omega [0.5, 20], positions.zeta [0.4, 2], positions.rho [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method msismc --scenario uvms_setpoint --population 12 --generations 6 --seed 3 --horizon 10 --checkpoint /tmp/ga3_msismc.json --write scenarios/uvms_setpoint.yaml scenarios/uvms_track.yaml
# GA genes: [0.584252, 0.935924, 0.415517, 0.923419, 0.856401, 0.998671, 0.671998, 0.163474, 0.826263, 0.935048, 0.904696, 0.339597, 0.713817, 0.202573, 0.023647, 0.573532]
# gains in the paper's order ['theta0', 'theta1', 'theta2', 'x', 'y']
scenario:
  ros__parameters:
    name: uvms_track
    vehicle: uvms
    description: MS-ISMC tracking of the 1/4 time-scaled paper curve (gains GA-tuned
      on uvms_setpoint)
    executables: [plant_sim_node/uvms_plant, guidance_node/uvms_reference, controller_nodes/uvms_controller,
      allocator_node/uvms_allocator, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    variant: physical
    control_period: 0.002
    integration_step: 0.002
    duration: 40.0
    initial_position: [0.5235987755982988, 0.7853981633974483, 0.5235987755982988,
      0.05, 0.05]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0]
    max_thrust: 500.0
    max_joint_torque: 20.0
    disturbance: {amplitude: 0.5, frequency: 0.15707963267948966, delay: 20.0}
guidance:
  ros__parameters:
    use_sim_time: true
    offset: [0.0, 0.0, 1.0, 0.0, 0.0]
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
    msismc:
      kp: [15.5686, 47.0009, 37.9624, 7.71312, 7.71312]
      ki: [18.6189, 138.66, 111.016, 48.4279, 48.4279]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [6.02796, 28.0251, 112.991, 0.576103, 0.576103]
      phi: [0.0325342, 2.95693, 5.98561, 0.0122213, 0.0122213]
      conditional_integration: true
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
