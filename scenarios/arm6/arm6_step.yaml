# Seed 000 joint step case (marine_vehicles/arm6/README.md, "Scenarios"): every joint 0 -> 0.8 rad, 3 s, FT-PP-SMC-IS on
# the 0.8-scaled nominal model; exact plant (Morison drag, anisotropic added mass, friction, d(t)).
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    vehicle: arm6
    name: arm6_step
    description: "Seed 000 joint step 0 -> 0.8 rad, FT-PP-SMC-IS"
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
    method: ftppsmc_is
    ftppsmc:
      ppf:
        rho_inf: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01]
        settling_time: 2.0
        kappa: 3.0
        delta: 0.1
        initial_ratio: 0.63
        conservatism: 0.9
      robust:
        d_bar: [30.0, 40.0, 25.0, 8.0, 8.0, 4.0]
        phi_q: [0.01, 0.01, 0.02, 0.08, 0.08, 0.08]
        implicit_above: 2.0   # safeguard (README eq. (15a)): robust term implicit where the sampled loop gain reaches 2
      auxiliary:
        enabled: true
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
