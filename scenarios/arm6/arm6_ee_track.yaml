# Seed 000 end-effector 3-D tracking case (marine_vehicles/arm6/README.md, "Scenarios"): 10 s helix x = 0.75 + 0.15 cos wt, y = 0.15 sin wt,
# z = -0.20 + 0.10 sin(wt/2), w = 2 pi / 5, tool down, joint references by DLS IK, initial joint error +-0.05 rad; FT-PP-SMC-IS on
# the 0.8-scaled nominal model; exact plant (Morison drag, anisotropic added mass, friction, d(t)).
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    vehicle: arm6
    name: arm6_ee_track
    description: "Seed 000 end-effector helix, 10 s, FT-PP-SMC-IS"
    executables: [plant_sim_node/arm6_plant, guidance_node/arm6_reference, controller_nodes/arm6_controller, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    vehicle_file: ""
    control_period: 0.001
    integration_step: 0.001
    duration: 10.0
    initial_position: [0.05, -0.037222546175, 0.812745786409, -0.05, -0.725523240213, -0.05]   # IK at t = 0 +- 0.05 rad
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    added_mass: exact
    drag: true
    friction: true
    disturbance: true
guidance:
  ros__parameters:
    use_sim_time: true
    trajectory: ee_helix
    helix:
      centre: [0.75, 0.0, -0.20]
      radius: 0.15
      z_amplitude: 0.10
      omega: 1.2566370614359172      # 2 pi / 5
      rpy: [3.141592653589793, 0.0, 0.0]   # tool z pointing down
    ik:
      seed: [0.0, 0.3, 1.8, 0.0, 0.6, 0.0]
      damping: 0.001
      tolerance: 1.0e-09
      max_iterations: 50
controller:
  ros__parameters:
    use_sim_time: true
    method: ftppsmc_is
    ftppsmc:
      ppf:
        rho_inf: [0.01, 0.01, 0.01, 0.02, 0.02, 0.02]
        settling_time: 2.0
        kappa: 3.0
        delta: 0.1
        initial_ratio: 0.63
        conservatism: 0.9
      robust:
        d_bar: [30.0, 40.0, 25.0, 8.0, 8.0, 4.0]
        phi_q: [0.01, 0.01, 0.02, 0.08, 0.12, 0.2]   # wrists wider than the reconstruction's start: D_bar h / (phi_q M) < 2 on the moving arm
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
