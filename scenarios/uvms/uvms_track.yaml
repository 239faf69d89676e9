# Seed 003 section 5.3 (marine_vehicles/uvms/README.md): the paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order) time-scaled by 1/4 (t -> t/4, 40 s, peak base speed 0.79 m/s) on the physical plant; the paper's
# speed needs about 1.7 kN of drag force, beyond the 500 N thrusters (see uvms_track_paper_speed).
# GA-tuned (msismc): DEAP, population 16 x 6 generations, seed 9, horizon 10 s, 100 evaluations, wall 225 s; best cost = 392.791
# GA cost: seed 003's J (eta 1e3, gamma 1e-6) + steady-error term, weight 100 on (e_i / 2 % band)^2 from 0.5 x horizon
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.omega [0.5, 100], base.zeta [0.4, 2], base.rho [0.5, 200], base.rate [5, 250], joint1.omega [0.5, 100], joint1.zeta [0.4, 2], joint1.rho [0.5, 200], joint1.rate [5, 250], joint2.omega [0.5, 100], joint2.zeta [0.4, 2], joint2.rho [0.5, 200], joint2.rate [5, 250], positions.omega [0.5, 100], positions.zeta [0.4, 2], positions.rho [0.5, 200], positions.rate [5, 250]
# GA command: marine tune uvms --method msismc --scenario uvms_track --population 16 --generations 6 --seed 9 --workers 1 (the 10 s horizon and the steady-error term, weight 100 from half the horizon, are the spec's defaults, marine_vehicles/uvms/tuning.py; this round also started from the earlier rounds' best individual, the 'GA initial individuals' line below, which marine tune does not take; round 7, on the tracking case, started from the set-point round 6's best; rounds 1-6 on the set point; marine_vehicles/uvms/README.md, GA tuning)
# GA genes: [0.238012, 0.911804, 0.505243, 0.925135, 0.590428, 0.99645, 0.932297, 0.489732, 0.852871, 0.959169, 0.790649, 0.777686, 0.459273, 0.369405, 0.673975, 0.204719]
# GA initial individuals (earlier rounds' best): [[0.252301, 0.91162, 0.516727, 0.794619, 0.86925, 0.990895, 0.439893, 0.467413, 0.817155, 0.959173, 0.831053, 0.596242, 0.607041, 0.821809, 0.63787, 0.575477]]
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
    max_thrust: 500.0
    max_joint_torque: 20.0
    # the paper's exact setting (marine_vehicles/uvms/README.md, "Saturation safeguards"): the saturation
    # safeguards would change this case's figures by more than 1 %, so they are off here
    governor: false
    joint_saturation: false
    msismc:
      kp: [6.1243, 45.409, 171.78, 8.26158, 8.26158]
      ki: [3.11377, 130.355, 2103.31, 32.4743, 32.4743]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [10.3191, 133.31, 57.0541, 28.3592, 28.3592]
      phi: [0.055322, 3.92512, 0.544568, 2.54632, 2.54632]
      conditional_integration: true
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
