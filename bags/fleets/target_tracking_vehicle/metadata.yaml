rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 3470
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
      name: /target/odom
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
      name: /target/reference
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
      name: /target/reference/acceleration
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
      name: /target/disturbance/estimate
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
      name: /target/disturbance/truth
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
      name: /target/wrench/command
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
      name: /target/wrench/applied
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
      name: /target/actuators/command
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
      name: /target/actuators/applied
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
      name: /tracker/odom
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
      name: /tracker/target_tracking/errors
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
      name: /tracker/target_tracking/funnel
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
      name: /tracker/target_tracking/transformed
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
      name: /tracker/disturbance/truth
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
      name: /tracker/wrench/command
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
      name: /tracker/wrench/applied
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
      type_description_hash: RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e
    message_count: 56
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - target_tracking_vehicle_0.mcap
  files:
  - path: target_tracking_vehicle_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 3470
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: 53b86e512ddb4679d629e0dc3e02f3ba823b022b-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# fleet target_tracking_vehicle with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    name: target_tracking_vehicle\n    description: Seed\
      \ 001 PNTSMC tracking a BlueROV2 Heavy on a helix, two vehicles\n      on one\
      \ clock\n    vehicles:\n    - target\n    - tracker\n    executables:\n    -\
      \ marine_bags/recorder\ntarget:\n  scenario:\n    ros__parameters:\n      vehicle:\
      \ fossen6\n      executables:\n      - plant_sim_node/plant\n      - guidance_node/reference\n\
      \      - controller_nodes/observer\n      - controller_nodes/controller\n  \
      \    - allocator_node/allocator\n  plant:\n    ros__parameters:\n      use_sim_time:\
      \ false\n      vehicle_file: bluerov2_heavy\n      control_period: 0.01\n  \
      \    integration_step: 0.005\n      duration: 2.0\n      initial_state:\n  \
      \    - 2.0\n      - 2.0\n      - 100.0\n      - 0.0\n      - 0.0\n      - 1.5707963267948966\n\
      \      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n      - 0.0\n\
      \      start_after_nodes:\n      - reference\n      - observer\n      - controller\n\
      \      - allocator\n      - /recorder\n  reference:\n    ros__parameters:\n\
      \      use_sim_time: true\n      trajectory:\n        kind: helix\n        path:\n\
      \          speed: 0.3\n          ramp_time: 5.0\n        helix:\n          centre:\n\
      \          - -3.0\n          - 2.0\n          - 100.0\n          radius: 5.0\n\
      \          pitch: -1.5\n          turns: 1.0\n          start_bearing: 0.0\n\
      \          clockwise: false\n      start_peers:\n      - plant\n      - observer\n\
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
      \    - recorder\ntracker:\n  scenario:\n    ros__parameters:\n      vehicle:\
      \ target5\n      executables:\n      - plant_sim_node/target5_plant\n      -\
      \ guidance_node/target5_guidance\n      - controller_nodes/target5_controller\n\
      \      remap:\n      - target/odom:=/target/odom\n  plant:\n    ros__parameters:\n\
      \      use_sim_time: false\n      vehicle_file: ''\n      description_file:\
      \ ''\n      control_period: 0.01\n      integration_step: 0.005\n      duration:\
      \ 2.0\n      initial_state:\n      - 1.25\n      - 1.25\n      - 100.1\n   \
      \   - 0.0\n      - 1.5707963267948966\n      - 0.0\n      - 0.0\n      - 0.0\n\
      \      - 0.0\n      - 0.0\n      start_after_nodes:\n      - guidance\n    \
      \  - controller\n      - /recorder\n  guidance:\n    ros__parameters:\n    \
      \  use_sim_time: true\n      error_transform: prescribed\n      funnel:\n  \
      \      eta_0:\n        - 1.0\n        - 1.0\n        - 1.0\n        - 1.0\n\
      \        eta_inf:\n        - 0.2\n        - 0.1\n        - 0.1\n        - 0.1\n\
      \        rate:\n        - 0.2\n        - 0.2\n        - 0.2\n        - 0.2\n\
      \      transform:\n        upper:\n        - 2.0\n        - 0.4\n        - 1.2\n\
      \        - 0.2\n        lower:\n        - 0.01\n        - 4.0\n        - 1.2\n\
      \        - 0.2\n        slope:\n        - 1.0\n        - 1.0\n        - 1.0\n\
      \        - 1.0\n        epsilon_1: 0.5\n      target:\n        max_jump: 1.0\n\
      \        stale_after: 0.5\n        fail_safe_after: 2.0\n        source_node:\
      \ plant\n      start_peers:\n      - plant\n      - controller\n      - recorder\n\
      \  controller:\n    ros__parameters:\n      use_sim_time: true\n      vehicle_file:\
      \ ''\n      method: pntsmc\n      max_wrench: 6000.0\n      pitch_warning: 60.0\n\
      \      smc:\n        k:\n        - 0.01\n        - 0.1\n        - 0.01\n   \
      \     - 0.1\n        p:\n        - 5.0\n        - 5.0\n        - 5.0\n     \
      \   - 5.0\n        q:\n        - 3.0\n        - 3.0\n        - 3.0\n       \
      \ - 3.0\n        c:\n        - 1.0\n        - 10.0\n        - 10.0\n       \
      \ - 10.0\n        kappa:\n        - 0.5\n        - 0.5\n        - 0.005\n  \
      \      - 0.001\n      rbf:\n        neurons: 100\n        centre_start:\n  \
      \      - 0.0\n        - -0.5\n        - -0.1\n        - -0.5\n        centre_stop:\n\
      \        - 1.8\n        - 0.7\n        - 0.7\n        - 1.6\n        width:\n\
      \        - 0.5\n        - 1.5\n        - 0.4\n        - 1.0\n        gamma:\n\
      \        - 0.7\n        - 0.01\n        - 0.8\n        - 0.08\n      start_peers:\n\
      \      - plant\n      - guidance\n      - recorder\nrecorder:\n  ros__parameters:\n\
      \    use_sim_time: true\n    topics:\n    - /clock\n    - /target/odom\n   \
      \ - /target/reference\n    - /target/reference/acceleration\n    - /target/disturbance/estimate\n\
      \    - /target/disturbance/truth\n    - /target/wrench/command\n    - /target/wrench/applied\n\
      \    - /target/actuators/command\n    - /target/actuators/applied\n    - /tracker/odom\n\
      \    - /tracker/target_tracking/errors\n    - /tracker/target_tracking/funnel\n\
      \    - /tracker/target_tracking/transformed\n    - /tracker/disturbance/truth\n\
      \    - /tracker/wrench/command\n    - /tracker/wrench/applied\n    - /diagnostics\n\
      \    durability: transient_local\n    topic_types:\n    - /target/actuators/applied=sensor_msgs/msg/JointState\n\
      \    - /target/actuators/command=sensor_msgs/msg/JointState\n    - /target/disturbance/estimate=geometry_msgs/msg/WrenchStamped\n\
      \    - /target/disturbance/truth=geometry_msgs/msg/WrenchStamped\n    - /target/odom=nav_msgs/msg/Odometry\n\
      \    - /target/reference/acceleration=geometry_msgs/msg/AccelStamped\n    -\
      \ /target/reference=nav_msgs/msg/Odometry\n    - /target/wrench/applied=geometry_msgs/msg/WrenchStamped\n\
      \    - /target/wrench/command=geometry_msgs/msg/WrenchStamped\n    - /tracker/disturbance/truth=geometry_msgs/msg/WrenchStamped\n\
      \    - /tracker/odom=nav_msgs/msg/Odometry\n    - /tracker/target_tracking/errors=sensor_msgs/msg/JointState\n\
      \    - /tracker/target_tracking/funnel=sensor_msgs/msg/JointState\n    - /tracker/target_tracking/transformed=sensor_msgs/msg/JointState\n\
      \    - /tracker/wrench/applied=geometry_msgs/msg/WrenchStamped\n    - /tracker/wrench/command=geometry_msgs/msg/WrenchStamped\n"
    marine.scenario_name: target_tracking_vehicle
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
