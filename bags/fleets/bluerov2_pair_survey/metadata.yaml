rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 3862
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
      name: /auv1/odom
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
      name: /auv1/reference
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
      name: /auv1/reference/acceleration
      type: geometry_msgs/msg/AccelStamped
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
      type_description_hash: RIHS01_ef1df9eabae0a708cc049a061ebcddc4e2a5f745730100ba680e086a9698b165
    message_count: 201
  - topic_metadata:
      name: /auv1/disturbance/estimate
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
      name: /auv1/disturbance/truth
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
      name: /auv1/wrench/command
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
      name: /auv1/wrench/applied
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
      name: /auv1/actuators/command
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
      name: /auv1/actuators/applied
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
      name: /auv2/odom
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
      name: /auv2/reference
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
      name: /auv2/reference/acceleration
      type: geometry_msgs/msg/AccelStamped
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
      type_description_hash: RIHS01_ef1df9eabae0a708cc049a061ebcddc4e2a5f745730100ba680e086a9698b165
    message_count: 201
  - topic_metadata:
      name: /auv2/disturbance/estimate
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
      name: /auv2/disturbance/truth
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
      name: /auv2/wrench/command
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
      name: /auv2/wrench/applied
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
      name: /auv2/actuators/command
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
      name: /auv2/actuators/applied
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
    message_count: 47
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - bluerov2_pair_survey_0.mcap
  files:
  - path: bluerov2_pair_survey_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 3862
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: b4a2a5af1f13f271c9d711176c7177158e85c7fc-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# fleet bluerov2_pair_survey with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    name: bluerov2_pair_survey\n    description: Two BlueROV2\
      \ Heavy lawnmower surveys on neighbouring lines (16 m\n      apart), one clock\n\
      \    vehicles:\n    - auv1\n    - auv2\n    executables:\n    - marine_bags/recorder\n\
      auv1:\n  scenario:\n    ros__parameters:\n      vehicle: fossen6\n      executables:\n\
      \      - plant_sim_node/plant\n      - guidance_node/reference\n      - controller_nodes/observer\n\
      \      - controller_nodes/controller\n      - allocator_node/allocator\n  plant:\n\
      \    ros__parameters:\n      use_sim_time: false\n      vehicle_file: bluerov2_heavy\n\
      \      control_period: 0.01\n      integration_step: 0.005\n      duration:\
      \ 2.0\n      initial_state:\n      - 0.0\n      - 0.0\n      - 5.0\n      -\
      \ 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n   \
      \   - 0.0\n      - 0.0\n      - 0.0\n      current:\n        velocity:\n   \
      \     - 0.0\n        - 0.1\n        - 0.0\n      start_after_nodes:\n      -\
      \ reference\n      - observer\n      - controller\n      - allocator\n     \
      \ - /recorder\n  reference:\n    ros__parameters:\n      use_sim_time: true\n\
      \      trajectory:\n        kind: lawnmower\n        path:\n          speed:\
      \ 0.4\n          ramp_time: 5.0\n        lawnmower:\n          start:\n    \
      \      - 0.0\n          - 0.0\n          depth: 5.0\n          heading: 0.0\n\
      \          leg_length: 20.0\n          spacing: 4.0\n          legs: 4\n   \
      \       first_turn: starboard\n      start_peers:\n      - plant\n      - observer\n\
      \      - controller\n      - allocator\n      - recorder\n  observer:\n    ros__parameters:\n\
      \      use_sim_time: true\n      vehicle_file: bluerov2_heavy\n      gain:\n\
      \      - 80.0\n      - 80.0\n      - 80.0\n      - 80.0\n      - 80.0\n    \
      \  - 80.0\n      start_peers:\n      - plant\n      - reference\n      - controller\n\
      \      - allocator\n      - recorder\n  controller:\n    ros__parameters:\n\
      \      use_sim_time: true\n      vehicle_file: bluerov2_heavy\n      method:\
      \ ndob_bftsmc\n      bftsmc:\n        kappa_eta:\n        - 0.5\n        - 0.5\n\
      \        - 0.5\n        - 1.0\n        - 1.0\n        - 1.0\n        mu_eta:\
      \ 0.05\n        lambda:\n        - 1.0\n        - 1.0\n        - 1.0\n     \
      \   - 1.0\n        - 1.0\n        - 1.0\n        gamma:\n        - 2.0\n   \
      \     - 2.0\n        - 2.0\n        - 2.0\n        - 2.0\n        - 2.0\n  \
      \      rho:\n        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n  \
      \      - 1.0\n        - 1.0\n        k:\n        - 2.0\n        - 2.0\n    \
      \    - 2.0\n        - 2.0\n        - 2.0\n        - 2.0\n      start_peers:\n\
      \      - plant\n      - reference\n      - observer\n      - allocator\n   \
      \   - recorder\n  allocator:\n    ros__parameters:\n      use_sim_time: true\n\
      \      vehicle_file: bluerov2_heavy\n      method: box_qp\n      start_peers:\n\
      \      - plant\n      - reference\n      - observer\n      - controller\n  \
      \    - recorder\nauv2:\n  scenario:\n    ros__parameters:\n      vehicle: fossen6\n\
      \      executables:\n      - plant_sim_node/plant\n      - guidance_node/reference\n\
      \      - controller_nodes/observer\n      - controller_nodes/controller\n  \
      \    - allocator_node/allocator\n  plant:\n    ros__parameters:\n      use_sim_time:\
      \ false\n      vehicle_file: bluerov2_heavy\n      control_period: 0.01\n  \
      \    integration_step: 0.005\n      duration: 2.0\n      initial_state:\n  \
      \    - 0.0\n      - 16.0\n      - 6.0\n      - 0.0\n      - 0.0\n      - 0.0\n\
      \      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n\
      \      current:\n        velocity:\n        - 0.0\n        - 0.1\n        -\
      \ 0.0\n      start_after_nodes:\n      - reference\n      - observer\n     \
      \ - controller\n      - allocator\n      - /recorder\n  reference:\n    ros__parameters:\n\
      \      use_sim_time: true\n      trajectory:\n        kind: lawnmower\n    \
      \    path:\n          speed: 0.4\n          ramp_time: 5.0\n        lawnmower:\n\
      \          start:\n          - 0.0\n          - 16.0\n          depth: 6.0\n\
      \          heading: 0.0\n          leg_length: 20.0\n          spacing: 4.0\n\
      \          legs: 4\n          first_turn: starboard\n      start_peers:\n  \
      \    - plant\n      - observer\n      - controller\n      - allocator\n    \
      \  - recorder\n  observer:\n    ros__parameters:\n      use_sim_time: true\n\
      \      vehicle_file: bluerov2_heavy\n      gain:\n      - 80.0\n      - 80.0\n\
      \      - 80.0\n      - 80.0\n      - 80.0\n      - 80.0\n      start_peers:\n\
      \      - plant\n      - reference\n      - controller\n      - allocator\n \
      \     - recorder\n  controller:\n    ros__parameters:\n      use_sim_time: true\n\
      \      vehicle_file: bluerov2_heavy\n      method: ndob_bftsmc\n      bftsmc:\n\
      \        kappa_eta:\n        - 0.5\n        - 0.5\n        - 0.5\n        -\
      \ 1.0\n        - 1.0\n        - 1.0\n        mu_eta: 0.05\n        lambda:\n\
      \        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n\
      \        - 1.0\n        gamma:\n        - 2.0\n        - 2.0\n        - 2.0\n\
      \        - 2.0\n        - 2.0\n        - 2.0\n        rho:\n        - 1.0\n\
      \        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n\
      \        k:\n        - 2.0\n        - 2.0\n        - 2.0\n        - 2.0\n  \
      \      - 2.0\n        - 2.0\n      start_peers:\n      - plant\n      - reference\n\
      \      - observer\n      - allocator\n      - recorder\n  allocator:\n    ros__parameters:\n\
      \      use_sim_time: true\n      vehicle_file: bluerov2_heavy\n      method:\
      \ box_qp\n      start_peers:\n      - plant\n      - reference\n      - observer\n\
      \      - controller\n      - recorder\nrecorder:\n  ros__parameters:\n    use_sim_time:\
      \ true\n    topics:\n    - /clock\n    - /auv1/odom\n    - /auv1/reference\n\
      \    - /auv1/reference/acceleration\n    - /auv1/disturbance/estimate\n    -\
      \ /auv1/disturbance/truth\n    - /auv1/wrench/command\n    - /auv1/wrench/applied\n\
      \    - /auv1/actuators/command\n    - /auv1/actuators/applied\n    - /auv2/odom\n\
      \    - /auv2/reference\n    - /auv2/reference/acceleration\n    - /auv2/disturbance/estimate\n\
      \    - /auv2/disturbance/truth\n    - /auv2/wrench/command\n    - /auv2/wrench/applied\n\
      \    - /auv2/actuators/command\n    - /auv2/actuators/applied\n    - /diagnostics\n\
      \    durability: transient_local\n    topic_types:\n    - /auv1/actuators/applied=sensor_msgs/msg/JointState\n\
      \    - /auv1/actuators/command=sensor_msgs/msg/JointState\n    - /auv1/disturbance/estimate=geometry_msgs/msg/WrenchStamped\n\
      \    - /auv1/disturbance/truth=geometry_msgs/msg/WrenchStamped\n    - /auv1/odom=nav_msgs/msg/Odometry\n\
      \    - /auv1/reference/acceleration=geometry_msgs/msg/AccelStamped\n    - /auv1/reference=nav_msgs/msg/Odometry\n\
      \    - /auv1/wrench/applied=geometry_msgs/msg/WrenchStamped\n    - /auv1/wrench/command=geometry_msgs/msg/WrenchStamped\n\
      \    - /auv2/actuators/applied=sensor_msgs/msg/JointState\n    - /auv2/actuators/command=sensor_msgs/msg/JointState\n\
      \    - /auv2/disturbance/estimate=geometry_msgs/msg/WrenchStamped\n    - /auv2/disturbance/truth=geometry_msgs/msg/WrenchStamped\n\
      \    - /auv2/odom=nav_msgs/msg/Odometry\n    - /auv2/reference/acceleration=geometry_msgs/msg/AccelStamped\n\
      \    - /auv2/reference=nav_msgs/msg/Odometry\n    - /auv2/wrench/applied=geometry_msgs/msg/WrenchStamped\n\
      \    - /auv2/wrench/command=geometry_msgs/msg/WrenchStamped\n"
    marine.scenario_name: bluerov2_pair_survey
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
