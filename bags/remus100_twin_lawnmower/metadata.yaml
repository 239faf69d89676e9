rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 2032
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
    message_count: 201
  - topic_metadata:
      name: /odom
      type: nav_msgs/msg/Odometry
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
      type_description_hash: RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0
    message_count: 201
  - topic_metadata:
      name: /reference
      type: nav_msgs/msg/Odometry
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
      type_description_hash: RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0
    message_count: 201
  - topic_metadata:
      name: /guidance/command
      type: geometry_msgs/msg/TwistStamped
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
      type_description_hash: RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64
    message_count: 201
  - topic_metadata:
      name: /guidance/command_rate
      type: geometry_msgs/msg/TwistStamped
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
      type_description_hash: RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64
    message_count: 201
  - topic_metadata:
      name: /wrench/command
      type: geometry_msgs/msg/WrenchStamped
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
      type_description_hash: RIHS01_8dc3deaf06b2ab281f9f9a742a8961c328ca7cec16e3fd6586d3a5c83fa78f77
    message_count: 201
  - topic_metadata:
      name: /wrench/applied
      type: geometry_msgs/msg/WrenchStamped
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
      type_description_hash: RIHS01_8dc3deaf06b2ab281f9f9a742a8961c328ca7cec16e3fd6586d3a5c83fa78f77
    message_count: 200
  - topic_metadata:
      name: /actuators/command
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
    message_count: 201
  - topic_metadata:
      name: /actuators/applied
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
    message_count: 200
  - topic_metadata:
      name: /dvl/water_track
      type: geometry_msgs/msg/TwistWithCovarianceStamped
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
      type_description_hash: RIHS01_77b67434531e6529b7a0091357b186b6ebdb17fd9ffd3e0c7ce9d3fb11a44563
    message_count: 201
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
    message_count: 24
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - remus100_twin_lawnmower_0.mcap
  files:
  - path: remus100_twin_lawnmower_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 2032
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: a9948b48a22036768e0414716fd04c88df0d692e-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# scenario remus100_twin_lawnmower with the run's overrides\n\
      scenario:\n  ros__parameters:\n    name: remus100_twin_lawnmower\n    vehicle:\
      \ fossen6\n    description: 'REMUS 100 hull with thrusters: FTLOS + velocity\
      \ tracking on u, q,\n      r along a lawnmower'\n    executables:\n    - plant_sim_node/plant\n\
      \    - guidance_node/guidance\n    - controller_nodes/controller\n    - allocator_node/allocator\n\
      \    - marine_bags/recorder\nplant:\n  ros__parameters:\n    use_sim_time: false\n\
      \    vehicle_file: remus100_twin\n    control_period: 0.01\n    integration_step:\
      \ 0.005\n    duration: 2.0\n    initial_state:\n    - 0.0\n    - -2.0\n    -\
      \ 2.0\n    - 0.0\n    - 0.0\n    - 0.0\n    - 1.0\n    - 0.0\n    - 0.0\n  \
      \  - 0.0\n    - 0.0\n    - 0.0\n    water_track: true\n    start_after_nodes:\n\
      \    - guidance\n    - controller\n    - allocator\n    - recorder\nguidance:\n\
      \  ros__parameters:\n    use_sim_time: true\n    reference:\n      type: path\n\
      \      waypoints:\n      - 0.0\n      - 0.0\n      - 2.0\n      - 40.0\n   \
      \   - 0.0\n      - 2.0\n      - 41.91341716182545\n      - 0.3806023374435661\n\
      \      - 2.0\n      - 43.53553390593274\n      - 1.4644660940672622\n      -\
      \ 2.0\n      - 44.61939766255644\n      - 3.086582838174551\n      - 2.0\n \
      \     - 45.0\n      - 5.0\n      - 2.0\n      - 44.61939766255644\n      - 6.913417161825448\n\
      \      - 2.0\n      - 43.53553390593274\n      - 8.535533905932738\n      -\
      \ 2.0\n      - 41.91341716182545\n      - 9.619397662556434\n      - 2.0\n \
      \     - 40.0\n      - 10.0\n      - 2.0\n      - 0.0\n      - 10.0\n      -\
      \ 2.0\n      - -1.913417161825449\n      - 10.380602337443566\n      - 2.0\n\
      \      - -3.5355339059327373\n      - 11.464466094067262\n      - 2.0\n    \
      \  - -4.619397662556434\n      - 13.08658283817455\n      - 2.0\n      - -5.0\n\
      \      - 15.0\n      - 2.0\n      - -4.619397662556434\n      - 16.91341716182545\n\
      \      - 2.0\n      - -3.5355339059327378\n      - 18.535533905932738\n    \
      \  - 2.0\n      - -1.9134171618254494\n      - 19.619397662556434\n      - 2.0\n\
      \      - 0.0\n      - 20.0\n      - 2.0\n      - 40.0\n      - 20.0\n      -\
      \ 2.0\n      path_speed: 1.0\n    los_law: ftlos\n    delta_y: 5.0\n    delta_z:\
      \ 5.0\n    u_d_min: 0.5\n    u_d_max: 1.5\n    start_peers:\n    - plant\n \
      \   - controller\n    - allocator\n    - recorder\ncontroller:\n  ros__parameters:\n\
      \    use_sim_time: true\n    vehicle_file: remus100_twin\n    method: los_velocity\n\
      \    water_velocity_input: true\n    los_velocity:\n      controlled:\n    \
      \  - u\n      - q\n      - r\n      kp:\n      - 1.0\n      - 2.0\n      - 2.0\n\
      \      ki:\n      - 0.2\n      - 0.5\n      - 0.5\n    start_peers:\n    - plant\n\
      \    - guidance\n    - allocator\n    - recorder\nallocator:\n  ros__parameters:\n\
      \    use_sim_time: true\n    vehicle_file: remus100_twin\n    dof_weights:\n\
      \    - 1.0\n    - 0.0\n    - 0.0\n    - 0.0\n    - 1.0\n    - 1.0\n    start_peers:\n\
      \    - plant\n    - guidance\n    - controller\n    - recorder\nrecorder:\n\
      \  ros__parameters:\n    use_sim_time: true\n    topics:\n    - /clock\n   \
      \ - odom\n    - reference\n    - guidance/command\n    - guidance/command_rate\n\
      \    - wrench/command\n    - wrench/applied\n    - actuators/command\n    -\
      \ actuators/applied\n    - dvl/water_track\n    - diagnostics\n    durability:\
      \ transient_local\n    start_peers:\n    - plant\n    - guidance\n    - controller\n\
      \    - allocator\n    topic_types:\n    - dvl/water_track=geometry_msgs/msg/TwistWithCovarianceStamped\n"
    marine.vehicle: fossen6
    marine.scenario_name: remus100_twin_lawnmower
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
