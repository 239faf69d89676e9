rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 200000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 1051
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
    message_count: 101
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
    message_count: 101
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
    message_count: 101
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
    message_count: 101
  - topic_metadata:
      name: /generalized_force/command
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
    message_count: 101
  - topic_metadata:
      name: /controller/surface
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
    message_count: 101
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
    message_count: 101
  - topic_metadata:
      name: /allocator/unallocated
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
    message_count: 101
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
    message_count: 100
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
    message_count: 101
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
    message_count: 42
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - uvms_track_smc_0.mcap
  files:
  - path: uvms_track_smc_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 200000000
    message_count: 1051
  custom_data:
    marine.package_version: 0.1.0
    marine.git_commit: b4a2a5af1f13f271c9d711176c7177158e85c7fc-dirty
    marine.versions: python=3.11.7 numpy=2.4.6 scipy=1.17.1 pin=4.1.0 ros-jazzy-rclpy=7.1.6
    marine.scenario: "# scenario uvms_track_smc with the run's overrides\nscenario:\n\
      \  ros__parameters:\n    name: uvms_track_smc\n    vehicle: uvms\n    description:\
      \ SMC tracking of the 1/4 time-scaled paper curve (gains GA-tuned on\n     \
      \ uvms_setpoint_smc)\n    executables:\n    - plant_sim_node/uvms_plant\n  \
      \  - guidance_node/uvms_reference\n    - controller_nodes/uvms_controller\n\
      \    - allocator_node/uvms_allocator\n    - marine_bags/recorder\nplant:\n \
      \ ros__parameters:\n    use_sim_time: false\n    variant: physical\n    control_period:\
      \ 0.002\n    integration_step: 0.002\n    duration: 0.2\n    initial_position:\n\
      \    - 0.5235987755982988\n    - 0.7853981633974483\n    - 0.5235987755982988\n\
      \    - 0.05\n    - 0.05\n    initial_velocity:\n    - 0.0\n    - 0.0\n    -\
      \ 0.0\n    - 0.0\n    - 0.0\n    max_thrust: 500.0\n    max_joint_torque: 20.0\n\
      \    disturbance:\n      amplitude: 0.5\n      frequency: 0.15707963267948966\n\
      \      delay: 20.0\n    start_after_nodes:\n    - guidance\n    - controller\n\
      \    - allocator\n    - recorder\nguidance:\n  ros__parameters:\n    use_sim_time:\
      \ true\n    offset:\n    - 0.0\n    - 0.0\n    - 1.0\n    - 0.0\n    - 0.0\n\
      \    sin_amplitude:\n    - 0.0\n    - 1.0\n    - 0.0\n    - 1.0\n    - 0.0\n\
      \    cos_amplitude:\n    - 1.0\n    - 0.0\n    - -1.0\n    - 0.0\n    - 1.0\n\
      \    frequency: 3.141592653589793\n    time_scale: 0.25\n    start_peers:\n\
      \    - plant\n    - controller\n    - allocator\n    - recorder\ncontroller:\n\
      \  ros__parameters:\n    use_sim_time: true\n    method: smc\n    variant: physical\n\
      \    nominal_scale: 0.85\n    control_period: 0.002\n    max_thrust: 500.0\n\
      \    max_joint_torque: 20.0\n    governor: false\n    joint_saturation: false\n\
      \    smc:\n      lambda:\n      - 2.8951\n      - 71.2198\n      - 98.1068\n\
      \      - 7.20768\n      - 7.20768\n      k:\n      - 26.8781\n      - 184.611\n\
      \      - 178.124\n      - 22.5003\n      - 22.5003\n      phi:\n      - 1.34281\n\
      \      - 7.66924\n      - 1.3167\n      - 0.773467\n      - 0.773467\n    start_peers:\n\
      \    - plant\n    - guidance\n    - allocator\n    - recorder\nallocator:\n\
      \  ros__parameters:\n    use_sim_time: true\n    max_thrust: 500.0\n    max_joint_torque:\
      \ 20.0\n    start_peers:\n    - plant\n    - guidance\n    - controller\n  \
      \  - recorder\nrecorder:\n  ros__parameters:\n    use_sim_time: true\n    topics:\n\
      \    - /clock\n    - joint_states\n    - odom\n    - joint_reference\n    -\
      \ generalized_force/command\n    - controller/surface\n    - actuators/command\n\
      \    - allocator/unallocated\n    - actuators/applied\n    - disturbance/truth\n\
      \    - diagnostics\n    topic_types:\n    - allocator/unallocated=sensor_msgs/msg/JointState\n\
      \    - controller/surface=sensor_msgs/msg/JointState\n    - disturbance/truth=sensor_msgs/msg/JointState\n\
      \    - generalized_force/command=sensor_msgs/msg/JointState\n    durability:\
      \ transient_local\n    start_peers:\n    - plant\n    - guidance\n    - controller\n\
      \    - allocator\n"
    marine.vehicle: uvms
    marine.scenario_name: uvms_track_smc
    marine.recorder_node: /recorder
    marine.state: closed
  ros_distro: jazzy
