# Seed 000 joint step case, baseline AFTSMC (marine_vehicles/arm6/README.md, "Scenarios"): every joint 0 -> 0.8 rad, 3 s, on
# the 0.8-scaled nominal model; exact plant (Morison drag, anisotropic added mass, friction, d(t)).
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    vehicle: arm6
    name: arm6_step_aftsmc
    description: "Seed 000 joint step 0 -> 0.8 rad, baseline AFTSMC"
    executables: [plant_sim_node/arm6_plant, guidance_node/arm6_reference, controller_nodes/arm6_controller, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    vehicle_file: ""
    control_period: 0.001
    integration_step: 0.001
    duration: 3.0
    initial_position: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    added_mass: exact
    drag: true
    friction: true
    disturbance: true
guidance:
  ros__parameters:
    use_sim_time: true
    trajectory: joint_step
    step:
      target: [0.8, 0.8, 0.8, 0.8, 0.8, 0.8]
controller:
  ros__parameters:
    use_sim_time: true
    method: aftsmc
    aftsmc:                 # ref. [28] family, the surface of README.md; gains ours (the paper prints none)
      l1: 3.0
      r: 0.5
      eps_f: 0.01
      l2: 1.0
      g: 1.5
      c: [10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
      gamma: [5.0, 5.0, 10.0, 200.0, 200.0, 200.0]
      initial_gain: [1.0, 1.0, 2.0, 20.0, 20.0, 20.0]
      max_gain: [5.0, 5.0, 15.0, 150.0, 150.0, 150.0]   # rad/s^2: friction + d over the wrist's small inertia
      boundary: 0.0
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, joint_states, joint_reference, joint_commands, disturbance/truth, ee_pose, ee_pose/desired, controller/funnel, controller/auxiliary, diagnostics]
    topic_types:            # the arm's topics (ARM6_TOPIC_TYPES of marine_vehicles/arm6/topics.py)
      - disturbance/truth=sensor_msgs/msg/JointState
      - ee_pose=geometry_msgs/msg/PoseStamped
      - ee_pose/desired=geometry_msgs/msg/PoseStamped
      - controller/funnel=sensor_msgs/msg/JointState
      - controller/auxiliary=sensor_msgs/msg/JointState
