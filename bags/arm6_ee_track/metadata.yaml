rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 300000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 2767
  topics_with_message_count:
  - topic_metadata:
      name: /clock
      type: rosgraph_msgs/msg/Clock
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564
    message_count: 301
  - topic_metadata:
      name: /joint_states
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /joint_reference
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /joint_commands
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /disturbance/truth
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /ee_pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
    message_count: 301
  - topic_metadata:
      name: /ee_pose/desired
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8
    message_count: 301
  - topic_metadata:
      name: /controller/funnel
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /controller/auxiliary
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 301
  - topic_metadata:
      name: /diagnostics
      type: diagnostic_msgs/msg/DiagnosticArray
      serialization_format: cdr
      offered_qos_profiles:
      - history: unknown
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e
    message_count: 58
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - arm6_ee_track_0.mcap
  files:
  - path: arm6_ee_track_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 300000000
    message_count: 2767
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: b4a2a5af1f13f271c9d711176c7177158e85c7fc-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# scenario arm6_ee_track with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    vehicle: arm6\n    name: arm6_ee_track\n    description:\
      \ Seed 000 end-effector helix, 10 s, FT-PP-SMC-IS\n    executables:\n    - plant_sim_node/arm6_plant\n\
      \    - guidance_node/arm6_reference\n    - controller_nodes/arm6_controller\n\
      \    - marine_bags/recorder\nplant:\n  ros__parameters:\n    use_sim_time: false\n\
      \    vehicle_file: ''\n    control_period: 0.001\n    integration_step: 0.001\n\
      \    duration: 0.3\n    initial_position:\n    - 0.05\n    - -0.037222546175\n\
      \    - 0.812745786409\n    - -0.05\n    - -0.725523240213\n    - -0.05\n   \
      \ initial_velocity:\n    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n\
      \    - 0.0\n    added_mass: exact\n    drag: true\n    friction: true\n    disturbance:\
      \ true\n    start_after_nodes:\n    - guidance\n    - controller\n    - recorder\n\
      guidance:\n  ros__parameters:\n    use_sim_time: true\n    trajectory: ee_helix\n\
      \    helix:\n      centre:\n      - 0.75\n      - 0.0\n      - -0.2\n      radius:\
      \ 0.15\n      z_amplitude: 0.1\n      omega: 1.2566370614359172\n      rpy:\n\
      \      - 3.141592653589793\n      - 0.0\n      - 0.0\n    ik:\n      seed:\n\
      \      - 0.0\n      - 0.3\n      - 1.8\n      - 0.0\n      - 0.6\n      - 0.0\n\
      \      damping: 0.001\n      tolerance: 1.0e-09\n      max_iterations: 50\n\
      \    start_peers:\n    - plant\n    - controller\n    - recorder\ncontroller:\n\
      \  ros__parameters:\n    use_sim_time: true\n    method: ftppsmc_is\n    ftppsmc:\n\
      \      ppf:\n        rho_inf:\n        - 0.01\n        - 0.01\n        - 0.01\n\
      \        - 0.02\n        - 0.02\n        - 0.02\n        settling_time: 2.0\n\
      \        kappa: 3.0\n        delta: 0.1\n        initial_ratio: 0.63\n     \
      \   conservatism: 0.9\n      robust:\n        d_bar:\n        - 30.0\n     \
      \   - 40.0\n        - 25.0\n        - 8.0\n        - 8.0\n        - 4.0\n  \
      \      phi_q:\n        - 0.01\n        - 0.01\n        - 0.02\n        - 0.08\n\
      \        - 0.12\n        - 0.2\n        implicit_above: 2.0\n      auxiliary:\n\
      \        enabled: true\n    start_peers:\n    - plant\n    - guidance\n    -\
      \ recorder\nrecorder:\n  ros__parameters:\n    use_sim_time: true\n    topics:\n\
      \    - /clock\n    - joint_states\n    - joint_reference\n    - joint_commands\n\
      \    - disturbance/truth\n    - ee_pose\n    - ee_pose/desired\n    - controller/funnel\n\
      \    - controller/auxiliary\n    - diagnostics\n    topic_types:\n    - controller/auxiliary=sensor_msgs/msg/JointState\n\
      \    - controller/funnel=sensor_msgs/msg/JointState\n    - disturbance/truth=sensor_msgs/msg/JointState\n\
      \    - ee_pose/desired=geometry_msgs/msg/PoseStamped\n    - ee_pose=geometry_msgs/msg/PoseStamped\n\
      \    durability: transient_local\n    start_peers:\n    - plant\n    - guidance\n\
      \    - controller\n"
    marine.vehicle: arm6
    marine.scenario_name: arm6_ee_track
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
