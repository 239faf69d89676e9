# Seed 003 section 5.3 (SPEC 8.5): the paper's trajectory [cos pi t, sin pi t, 1 - cos pi t, sin pi t, cos pi t]
# (paper order) time-scaled by 1/4 (t -> t/4, 40 s, peak base speed 0.79 m/s) on the physical plant; the paper's
# speed needs about 1.7 kN of drag force, beyond the 500 N thrusters (see uvms_track_paper_speed).
# GA-tuned (msismc): DEAP, population 16 x 3 generations, seed 6, horizon 10 s, 56 evaluations, wall 247 s; best cost = 16172
# GA cost: SPEC 8.5 J (eta 1e3, gamma 1e-6) + steady-error term, weight 100 on (e_i / 2 % band)^2 from 0.5 x horizon
# GA bounds (log-uniform genes per group base/joint1/joint2/positions): base.omega [0.5, 100], base.zeta [0.4, 2], base.rho [0.5, 200], base.rate [5, 250], joint1.omega [0.5, 100], joint1.zeta [0.4, 2], joint1.rho [0.5, 200], joint1.rate [5, 250], joint2.omega [0.5, 100], joint2.zeta [0.4, 2], joint2.rho [0.5, 200], joint2.rate [5, 250], positions.omega [0.5, 100], positions.zeta [0.4, 2], positions.rho [0.5, 200], positions.rate [5, 250]
# GA command: python -m marine_tools.uvms_tuning --method msismc --scenario uvms_setpoint --population 16 --generations 3 --seed 6 --horizon 10 --steady-weight 100 --steady-from 0.5 --workers 2 --initial ROUND3.json --checkpoint ROUND4.json (round 4 of 4: rounds 1-3 16 x 8 generations, seeds 3, 4, 5, each started from the previous best; docs/deviations/uvms-smc-tuning.md)
# GA genes: [0.252301, 0.90601, 0.293759, 0.814055, 0.867679, 0.990895, 0.458519, 0.110996, 0.788126, 0.98549, 0.831504, 0.603878, 0.659218, 0.246326, 0.693255, 0.543906]
# GA initial individuals (earlier rounds' best): [[0.252696, 0.90601, 0.293759, 0.814055, 0.867689, 0.990895, 0.673124, 0.110996, 0.788126, 0.98549, 0.831504, 0.569073, 0.701493, 0.246326, 0.693266, 0.543906]]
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
      kp: [6.54464, 195.534, 127.171, 19.5486, 19.5486]
      ki: [3.62279, 2460.66, 1059.11, 270.211, 270.211]
      kd: [1.0, 1.0, 1.0, 1.0, 1.0]
      rho: [2.90635, 7.79944, 72.8777, 31.8317, 31.8317]
      phi: [0.0240615, 1.01045, 1.37295, 0.758245, 0.758245]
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
