rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 1425
  topics_with_message_count:
  - topic_metadata:
      name: /clock
      type: rosgraph_msgs/msg/Clock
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
      type_description_hash: RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564
    message_count: 201
  - topic_metadata:
      name: /odom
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
    message_count: 201
  - topic_metadata:
      name: /reference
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
    message_count: 201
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
    message_count: 201
  - topic_metadata:
      name: /disturbance/truth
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
    message_count: 201
  - topic_metadata:
      name: /wrench/command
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
    message_count: 201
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
    message_count: 200
  - topic_metadata:
      name: /diagnostics
      type: diagnostic_msgs/msg/DiagnosticArray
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
      type_description_hash: RIHS01_5a8a36efb05fb25070fa0fb3810290c0e6cd4862b54a8fb975a1ee8dc55a333e
    message_count: 19
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - rov5_bftsmc_0.mcap
  files:
  - path: rov5_bftsmc_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 1425
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: fd3715dc16a7648069ef31b887418f0c7aa4476b-dirty
    marine.scenario: "# scenario rov5_bftsmc with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    name: rov5_bftsmc\n    vehicle: rov5\n    description:\
      \ 'BFTSMC baseline: eq. (26)-(31) without the NDO (tau_hat_d = 0),\n      same\
      \ gains'\n    executables:\n    - plant_sim_node/rov5_plant\n    - guidance_node/rov5_reference\n\
      \    - controller_nodes/rov5_controller\n    - marine_bags/recorder\nplant:\n\
      \  ros__parameters:\n    use_sim_time: false\n    vehicle_file: ''\n    control_period:\
      \ 0.01\n    integration_step: 0.005\n    duration: 2.0\n    initial_state:\n\
      \    - 0.0\n    - 1.0\n    - 1.5\n    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n\
      \    - 0.0\n    - 0.0\n    - 0.0\n    max_wrench:\n    - 0.0\n    - 0.0\n  \
      \  - 0.0\n    - 0.0\n    - 0.0\n    uncertainty:\n      coriolis: -0.2\n   \
      \   damping: 0.2\n      restoring: 0.1\n    disturbance:\n      constant:\n\
      \      - 3.0\n      - 2.0\n      - 4.0\n      - 5.0\n      - 2.0\n      sin_amplitude:\n\
      \      - 5.0\n      - 0.0\n      - 7.0\n      - 0.0\n      - 2.0\n      sin_frequency:\n\
      \      - 4.0\n      - 0.0\n      - 3.0\n      - 0.0\n      - 0.5\n      sin_phase:\n\
      \      - -1.0471975511965976\n      - 0.0\n      - -0.7853981633974483\n   \
      \   - 0.0\n      - 0.5235987755982988\n      cos_amplitude:\n      - 0.0\n \
      \     - 3.0\n      - 0.0\n      - 2.0\n      - 0.0\n      cos_frequency:\n \
      \     - 0.0\n      - 2.0\n      - 0.0\n      - 0.5\n      - 0.0\n      cos_phase:\n\
      \      - 0.0\n      - -0.5235987755982988\n      - 0.0\n      - -0.7853981633974483\n\
      \      - 0.0\n    start_after_nodes:\n    - guidance\n    - controller\n   \
      \ - recorder\nguidance:\n  ros__parameters:\n    use_sim_time: true\n    offset:\n\
      \    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    sin_amplitude:\n\
      \    - 1.0\n    - 0.0\n    - 1.0\n    - 0.2\n    - -0.1\n    sin_frequency:\n\
      \    - 0.02\n    - 0.01\n    - 0.01\n    - 0.01\n    - 0.01\n    cos_amplitude:\n\
      \    - 0.0\n    - 1.0\n    - 2.0\n    - -0.1\n    - 0.1\n    cos_frequency:\n\
      \    - 0.01\n    - 0.01\n    - 0.01\n    - 0.01\n    - 0.01\n    start_peers:\n\
      \    - plant\n    - controller\n    - recorder\ncontroller:\n  ros__parameters:\n\
      \    use_sim_time: true\n    vehicle_file: ''\n    method: bftsmc\n    max_wrench:\n\
      \    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    - 0.0\n    bftsmc:\n      kappa_eta:\n\
      \      - 2.0\n      - 2.0\n      - 2.0\n      - 1.1\n      - 1.1\n      mu_eta:\
      \ 0.05\n      lambda:\n      - 3.0\n      - 3.0\n      - 3.0\n      - 3.0\n\
      \      - 3.0\n      gamma:\n      - 30.0\n      - 30.0\n      - 30.0\n     \
      \ - 30.0\n      - 30.0\n      rho:\n      - 5.0\n      - 5.0\n      - 5.0\n\
      \      - 5.0\n      - 5.0\n      k:\n      - 30.0\n      - 30.0\n      - 30.0\n\
      \      - 30.0\n      - 30.0\n    start_peers:\n    - plant\n    - guidance\n\
      \    - recorder\nrecorder:\n  ros__parameters:\n    use_sim_time: true\n   \
      \ topics:\n    - /clock\n    - odom\n    - reference\n    - reference/acceleration\n\
      \    - disturbance/truth\n    - wrench/command\n    - wrench/applied\n    -\
      \ diagnostics\n    durability: transient_local\n    start_peers:\n    - plant\n\
      \    - guidance\n    - controller\n    topic_types:\n    - ''\n"
    marine.vehicle: rov5
    marine.scenario_name: rov5_bftsmc
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
