rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 6000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 3391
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
    message_count: 301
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
    message_count: 301
  - topic_metadata:
      name: /reference/acceleration
      type: geometry_msgs/msg/AccelStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_ef1df9eabae0a708cc049a061ebcddc4e2a5f745730100ba680e086a9698b165
    message_count: 0
  - topic_metadata:
      name: /target/odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0
    message_count: 0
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
    message_count: 301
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
    message_count: 301
  - topic_metadata:
      name: /guidance/path
      type: nav_msgs/msg/Path
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_1957a5bb3cee5da65c4e52e52b65a93df227efce4c20f8458b36e73066ca334b
    message_count: 0
  - topic_metadata:
      name: /disturbance/estimate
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
    message_count: 302
  - topic_metadata:
      name: /disturbance/kinematic_estimate
      type: geometry_msgs/msg/Vector3Stamped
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
      type_description_hash: RIHS01_d4829622288cbb443886e7ea94ea5671a3b1be6bab4ad04224432a65f7d7887a
    message_count: 302
  - topic_metadata:
      name: /disturbance/truth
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
    message_count: 301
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
    message_count: 301
  - topic_metadata:
      name: /wrench/applied
      type: geometry_msgs/msg/WrenchStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_8dc3deaf06b2ab281f9f9a742a8961c328ca7cec16e3fd6586d3a5c83fa78f77
    message_count: 0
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
    message_count: 301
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
    message_count: 301
  - topic_metadata:
      name: /joint_states
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 0
  - topic_metadata:
      name: /joint_reference
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 0
  - topic_metadata:
      name: /joint_commands
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_a13ee3a330e346c9d87b5aa18d24e11690752bd33a0350f11c5882bc9179260e
    message_count: 0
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
    message_count: 78
  - topic_metadata:
      name: /current
      type: geometry_msgs/msg/TwistStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64
    message_count: 0
  - topic_metadata:
      name: /current/truth
      type: geometry_msgs/msg/TwistStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 1000
        reliability: reliable
        durability: volatile
        deadline:
          sec: 0
          nsec: 0
        lifespan:
          sec: 0
          nsec: 0
        liveliness: automatic
        liveliness_lease_duration:
          sec: 0
          nsec: 0
        avoid_ros_namespace_conventions: false
      type_description_hash: RIHS01_5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64
    message_count: 0
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - xauv_case2_ismc_0.mcap
  files:
  - path: xauv_case2_ismc_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 6000000000
    message_count: 3391
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: b4a2a5af1f13f271c9d711176c7177158e85c7fc-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# scenario xauv_case2_ismc with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    name: xauv_case2_ismc\n    vehicle: xauv\n    executables:\n\
      \    - plant_sim_node/xauv_plant\n    - guidance_node/xauv_guidance\n    - controller_nodes/xauv_observer\n\
      \    - controller_nodes/xauv_controller\n    - allocator_node/xauv_allocator\n\
      \    - marine_bags/recorder\n    description: 'Seed 002 Case 2, Method 1 of\
      \ Table 7: LOS + adaptive integral SMC\n      (ref. [39]) + pseudo-inverse allocation'\n\
      plant:\n  ros__parameters:\n    use_sim_time: false\n    control_period: 0.02\n\
      \    integration_step: 0.02\n    duration: 6.0\n    initial_state:\n    - 1.4\n\
      \    - 10.0\n    - 10.0\n    - 0.0\n    - 0.0\n    - 1.0\n    - 0.0\n    - 0.0\n\
      \    - 0.0\n    - 0.0\n    initial_fins:\n    - 0.0\n    - 0.0\n    - 0.0\n\
      \    - 0.0\n    disturbance:\n      segment_ends:\n      - 1.0e9\n      u:\n\
      \        coefficient:\n        - 31.41\n        constant: 0.01\n        sin_amplitude:\
      \ 0.01\n        sin_frequency: 0.3\n        cos_amplitude: 0.01\n        cos_frequency:\
      \ 0.2\n        square_amplitude: 0.01\n        square_state: u\n      v:\n \
      \       coefficient:\n        - 13.2\n        constant: -0.01\n        sin_amplitude:\
      \ 0.01\n        sin_frequency: 0.3\n        cos_amplitude: 0.01\n        cos_frequency:\
      \ 0.2\n        square_amplitude: 0.01\n        square_state: v\n      w:\n \
      \       coefficient:\n        - 16.49\n        constant: -0.01\n        sin_amplitude:\
      \ 0.01\n        sin_frequency: 0.3\n        cos_amplitude: 0.01\n        cos_frequency:\
      \ 0.2\n        square_amplitude: 0.01\n        square_state: w\n      q:\n \
      \       coefficient:\n        - 8.33\n        constant: 0.01\n        sin_amplitude:\
      \ 0.01\n        sin_frequency: 0.2\n        cos_amplitude: 0.01\n        cos_frequency:\
      \ 0.3\n        square_amplitude: 0.01\n        square_state: r\n      r:\n \
      \       coefficient:\n        - 8.33\n        constant: 0.01\n        sin_amplitude:\
      \ 0.01\n        sin_frequency: 0.2\n        cos_amplitude: 0.01\n        cos_frequency:\
      \ 0.3\n        square_amplitude: 0.01\n        square_state: r\n    start_after_nodes:\n\
      \    - guidance\n    - observer\n    - controller\n    - allocator\n    - recorder\n\
      guidance:\n  ros__parameters:\n    use_sim_time: true\n    reference:\n    \
      \  type: parametric\n      origin:\n      - 0.0\n      - 0.0\n      - 10.0\n\
      \      velocity:\n      - 1.5\n      - 0.0\n      - 0.075\n      amplitude:\n\
      \      - 0.0\n      - 20.0\n      - 0.0\n      frequency:\n      - 0.0\n   \
      \   - 0.023562\n      - 0.0\n      phase:\n      - 0.0\n      - 0.0\n      -\
      \ 0.0\n    los_law: los\n    k1: 0.05\n    k2: 0.105\n    k3: 0.1225\n    k4:\
      \ 0.0228\n    k5: 0.0168\n    k6: 0.031\n    r1: 0.95\n    r2: 0.95\n    r3:\
      \ 0.95\n    r4: 0.98\n    r5: 0.98\n    delta_y: 9.702\n    delta_z: 5.267\n\
      \    position_weight: 0.01\n    command_filter_time_constant: 0.05\n    u_d_min:\
      \ 1.0\n    u_d_max: 2.0\n    speed_bounds: relative_to_path\n    speed_ratio_min:\
      \ 0.85\n    start_peers:\n    - plant\n    - observer\n    - controller\n  \
      \  - allocator\n    - recorder\nobserver:\n  ros__parameters:\n    use_sim_time:\
      \ true\n    lambda_factors:\n    - 3.0\n    - 1.5\n    - 1.1\n    lipschitz:\n\
      \      u: 0.05\n      q: 0.05\n      r: 0.05\n      alpha: 0.0005\n      beta:\
      \ 0.0005\n    current_compensation: true\n    start_peers:\n    - plant\n  \
      \  - guidance\n    - controller\n    - allocator\n    - recorder\ncontroller:\n\
      \  ros__parameters:\n    use_sim_time: true\n    method: ismc\n    lambda:\n\
      \    - 0.8\n    - 0.25\n    - 0.125\n    k:\n    - 1.0\n    - 1.0\n    - 0.5\n\
      \    rho0:\n    - 0.0\n    - 0.0\n    - 0.0\n    gamma:\n    - 1.0\n    - 1.0\n\
      \    - 1.0\n    rho_max:\n    - 0.2\n    - 0.2\n    - 0.2\n    phi:\n    - 0.005\n\
      \    - 0.04\n    - 0.005\n    use_disturbance_estimate: true\n    start_peers:\n\
      \    - plant\n    - guidance\n    - observer\n    - allocator\n    - recorder\n\
      allocator:\n  ros__parameters:\n    use_sim_time: true\n    method: pseudo_inverse\n\
      \    xi_min: 0.5\n    xi_max: 0.99\n    varpi: 1.0\n    start_peers:\n    -\
      \ plant\n    - guidance\n    - observer\n    - controller\n    - recorder\n\
      recorder:\n  ros__parameters:\n    use_sim_time: true\n    durability: transient_local\n\
      \    start_peers:\n    - plant\n    - guidance\n    - observer\n    - controller\n\
      \    - allocator\n    topic_types:\n    - ''\n"
    marine.vehicle: xauv
    marine.scenario_name: xauv_case2_ismc
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
