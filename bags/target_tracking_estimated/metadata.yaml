rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 2310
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
      name: /target_tracking/errors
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
      name: /target_tracking/funnel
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
      name: /target_tracking/transformed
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
      name: /imu
      type: sensor_msgs/msg/Imu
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
      type_description_hash: RIHS01_7d9a00ff131080897a5ec7e26e315954b8eae3353c3f995c55faf71574000b5b
    message_count: 201
  - topic_metadata:
      name: /dvl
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
    message_count: 11
  - topic_metadata:
      name: /pressure
      type: sensor_msgs/msg/FluidPressure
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
      type_description_hash: RIHS01_22dfb2b145a0bd5a31a1ac3882a1b32148b51d9b2f3bab250290d66f3595bc32
    message_count: 21
  - topic_metadata:
      name: /position_fix
      type: geometry_msgs/msg/PoseWithCovarianceStamped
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
      type_description_hash: RIHS01_26432f9803e43727d3c8f668d1fdb3c630f548af631e2f4e31382371bfea3b6e
    message_count: 1
  - topic_metadata:
      name: /odometry/filtered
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
    message_count: 67
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - target_tracking_estimated_0.mcap
  files:
  - path: target_tracking_estimated_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 2310
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: d430eaa56d97cc791f4571460b2714c702e97d7f-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# scenario target_tracking_estimated with the run's overrides\n\
      scenario:\n  ros__parameters:\n    name: target_tracking_estimated\n    vehicle:\
      \ target5\n    description: Seed 001 PNTSMC (Table 1 gains), 60 s, control period\
      \ 0.01 s\n    executables:\n    - plant_sim_node/target5_plant\n    - plant_sim_node/sensors\n\
      \    - controller_nodes/estimator\n    - guidance_node/target5_target\n    -\
      \ guidance_node/target5_guidance\n    - controller_nodes/target5_controller\n\
      \    - marine_bags/recorder\nplant:\n  ros__parameters:\n    use_sim_time: false\n\
      \    vehicle_file: ''\n    description_file: ''\n    control_period: 0.01\n\
      \    integration_step: 0.005\n    duration: 2.0\n    initial_state:\n    - 1.25\n\
      \    - 1.25\n    - 100.1\n    - 0.0\n    - 1.5707963267948966\n    - 0.0\n \
      \   - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    start_after_nodes:\n    - sensors\n\
      \    - estimator\n    - target\n    - guidance\n    - controller\n    - recorder\n\
      target:\n  ros__parameters:\n    use_sim_time: true\n    target:\n      centre:\n\
      \      - -3.0\n      - 2.0\n      - 100.0\n      radius: 5.0\n      angular_rate:\
      \ 0.3141592653589793\n      phase: 0.0\n      drift:\n      - 0.0\n      - 0.0\n\
      \      - -0.05\n    start_peers:\n    - plant\n    - sensors\n    - estimator\n\
      \    - guidance\n    - controller\n    - recorder\nsensors:\n  ros__parameters:\n\
      \    use_sim_time: true\n    sensors:\n      seed: 2\n      imu:\n        rate:\
      \ 100.0\n      dvl:\n        seabed_depth: 150.0\n    start_peers:\n    - plant\n\
      \    - estimator\n    - target\n    - guidance\n    - controller\n    - recorder\n\
      estimator:\n  ros__parameters:\n    use_sim_time: true\n    estimator:\n   \
      \   initial_state:\n      - 1.25\n      - 1.25\n      - 100.1\n      - 0.0\n\
      \      - 0.0\n      - 1.5707963267948966\n      - 0.0\n      - 0.0\n      -\
      \ 0.0\n      gyro_noise_density: 0.0001745\n      accel_noise_density: 0.0005884\n\
      \      gyro_bias_walk: 4.848e-06\n      accel_bias_walk: 1.471e-05\n    start_peers:\n\
      \    - plant\n    - sensors\n    - target\n    - guidance\n    - controller\n\
      \    - recorder\nguidance:\n  ros__parameters:\n    use_sim_time: true\n   \
      \ odometry_topic: odometry/filtered\n    error_transform: prescribed\n    funnel:\n\
      \      eta_0:\n      - 1.0\n      - 1.0\n      - 1.0\n      - 1.0\n      eta_inf:\n\
      \      - 0.2\n      - 0.1\n      - 0.1\n      - 0.1\n      rate:\n      - 0.2\n\
      \      - 0.2\n      - 0.2\n      - 0.2\n    transform:\n      upper:\n     \
      \ - 2.0\n      - 0.4\n      - 1.2\n      - 0.2\n      lower:\n      - 0.01\n\
      \      - 4.0\n      - 1.2\n      - 0.2\n      slope:\n      - 1.0\n      - 1.0\n\
      \      - 1.0\n      - 1.0\n      epsilon_1: 0.5\n    target:\n      max_jump:\
      \ 1.0\n      stale_after: 0.5\n      fail_safe_after: 2.0\n    start_peers:\n\
      \    - plant\n    - sensors\n    - estimator\n    - target\n    - controller\n\
      \    - recorder\ncontroller:\n  ros__parameters:\n    use_sim_time: true\n \
      \   odometry_topic: odometry/filtered\n    vehicle_file: ''\n    method: pntsmc\n\
      \    max_wrench: 6000.0\n    pitch_warning: 60.0\n    pitch_envelope:\n    \
      \  enabled: true\n      limit: 75.0\n    sampled_gain:\n      enabled: false\n\
      \    smc:\n      k:\n      - 0.01\n      - 0.1\n      - 0.01\n      - 0.1\n\
      \      p:\n      - 5.0\n      - 5.0\n      - 5.0\n      - 5.0\n      q:\n  \
      \    - 3.0\n      - 3.0\n      - 3.0\n      - 3.0\n      c:\n      - 1.0\n \
      \     - 10.0\n      - 10.0\n      - 10.0\n      kappa:\n      - 0.5\n      -\
      \ 0.5\n      - 0.005\n      - 0.001\n    rbf:\n      neurons: 100\n      centre_start:\n\
      \      - 0.0\n      - -0.5\n      - -0.1\n      - -0.5\n      centre_stop:\n\
      \      - 1.8\n      - 0.7\n      - 0.7\n      - 1.6\n      width:\n      - 0.5\n\
      \      - 1.5\n      - 0.4\n      - 1.0\n      gamma:\n      - 0.7\n      - 0.01\n\
      \      - 0.8\n      - 0.08\n    start_peers:\n    - plant\n    - sensors\n \
      \   - estimator\n    - target\n    - guidance\n    - recorder\nrecorder:\n \
      \ ros__parameters:\n    use_sim_time: true\n    topics:\n    - /clock\n    -\
      \ odom\n    - target/odom\n    - target_tracking/errors\n    - target_tracking/funnel\n\
      \    - target_tracking/transformed\n    - disturbance/truth\n    - wrench/command\n\
      \    - wrench/applied\n    - imu\n    - dvl\n    - pressure\n    - position_fix\n\
      \    - odometry/filtered\n    - diagnostics\n    durability: transient_local\n\
      \    start_peers:\n    - plant\n    - sensors\n    - estimator\n    - target\n\
      \    - guidance\n    - controller\n    topic_types:\n    - dvl=geometry_msgs/msg/TwistWithCovarianceStamped\n\
      \    - imu=sensor_msgs/msg/Imu\n    - odometry/filtered=nav_msgs/msg/Odometry\n\
      \    - position_fix=geometry_msgs/msg/PoseWithCovarianceStamped\n    - pressure=sensor_msgs/msg/FluidPressure\n\
      \    - target_tracking/errors=sensor_msgs/msg/JointState\n    - target_tracking/funnel=sensor_msgs/msg/JointState\n\
      \    - target_tracking/transformed=sensor_msgs/msg/JointState\n"
    marine.vehicle: target5
    marine.scenario_name: target_tracking_estimated
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
