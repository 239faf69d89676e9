# Seed 001 PNTSMC target tracking on estimated state: target_tracking with the sensors node (IMU/AHRS at the
# 100 Hz control rate, DVL 5 Hz over a seabed at 150 m, pressure 10 Hz, USBL fix every 5 s, 1 s late;
# docs/NAVIGATION.md) and the navigation EKF, whose odometry/filtered the guidance and controller read.
# Seed 001 section 4 (Guo et al. 2022): PNTSMC target tracking of the underactuated 5-DOF vehicle
# (seed 004 nominal model, T_v = 0, +-6000 N / N m) under eq. (46)-(47), target eq. (45);
# marine_vehicles/target5/README.md.
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    name: target_tracking_estimated
    vehicle: target5
    description: "Seed 001 PNTSMC (Table 1 gains), 60 s, control period 0.01 s"
    executables: [plant_sim_node/target5_plant, plant_sim_node/sensors, controller_nodes/estimator, guidance_node/target5_target, guidance_node/target5_guidance, controller_nodes/target5_controller, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    vehicle_file: ""                # nominal model: the seed 004 vehicle, marine_vehicles/rov5/rov5.yaml
    description_file: ""            # marine_vehicles/target5/target5.yaml: limits, eq. (46)-(47)
    control_period: 0.01            # valid up to 0.01 s (tracking is lost at 0.015-0.02 s)
    integration_step: 0.005
    duration: 60.0                  # the run length of the figures beside Table 2
    initial_state: [1.25, 1.25, 100.1, 0.0, 1.5707963267948966, 0.0, 0.0, 0.0, 0.0, 0.0]
target:
  ros__parameters:
    use_sim_time: true
    target:                         # eq. (45)
      centre: [-3.0, 2.0, 100.0]
      radius: 5.0
      angular_rate: 0.3141592653589793
      phase: 0.0
      drift: [0.0, 0.0, -0.05]
sensors:
  ros__parameters:
    use_sim_time: true
    sensors:
      seed: 2
      imu:
        rate: 100.0
      dvl:
        seabed_depth: 150.0
estimator:
  ros__parameters:
    use_sim_time: true
    estimator:
      initial_state: [1.25, 1.25, 100.1, 0.0, 0.0, 1.5707963267948966, 0.0, 0.0, 0.0]
      gyro_noise_density: 1.745e-4    # the sensors node's IMU (plant_sim_node/sensors.py defaults)
      accel_noise_density: 5.884e-4
      gyro_bias_walk: 4.848e-6
      accel_bias_walk: 1.471e-5
guidance:
  ros__parameters:
    use_sim_time: true
    odometry_topic: odometry/filtered
    error_transform: prescribed
    funnel:                         # Table 1, prescribed performance function
      eta_0: [1.0, 1.0, 1.0, 1.0]
      eta_inf: [0.2, 0.1, 0.1, 0.1]
      rate: [0.2, 0.2, 0.2, 0.2]
    transform:                      # Table 1, error transformation function
      upper: [2.0, 0.4, 1.2, 0.2]
      lower: [0.01, 4.0, 1.2, 0.2]
      slope: [1.0, 1.0, 1.0, 1.0]
      epsilon_1: 0.5
    target:                         # fail-safe (ours): jump -> hold station, silent -> zero thrust
      max_jump: 1.0
      stale_after: 0.5
      fail_safe_after: 2.0
controller:
  ros__parameters:
    use_sim_time: true
    odometry_topic: odometry/filtered
    vehicle_file: ""
    method: pntsmc
    max_wrench: 6000.0
    pitch_warning: 60.0
    pitch_envelope:                 # ours (README.md, "Off the paper's script"): on, but at 75 deg instead of the
      enabled: true                 # node default 45 deg: the paper's start-up pitches to 70.7 deg, and Table 2
      limit: 75.0                   # is reproduced only with that transient (the envelope never acts here)
    sampled_gain:                   # ours (README.md, "Off the paper's script"): off here. On the estimate the yaw
      enabled: false                # command flips between its limits from 1.07 s (973 flips in 60 s); with the
                                    # limit on, the 60 s run lost the target (RMSE delta 2.73 m, the estimate 29 m
                                    # off): left for later, the figures of README.md are those without it
    smc:                            # Table 1, non-singular terminal sliding mode function
      k: [0.01, 0.1, 0.01, 0.1]
      p: [5.0, 5.0, 5.0, 5.0]
      q: [3.0, 3.0, 3.0, 3.0]
      c: [1.0, 10.0, 10.0, 10.0]
      kappa: [0.5, 0.5, 0.005, 0.001]
    rbf:                            # Table 1, RBF neural network function (centres (l, l, l, l, l))
      neurons: 100
      centre_start: [0.0, -0.5, -0.1, -0.5]
      centre_stop: [1.8, 0.7, 0.7, 1.6]
      width: [0.5, 1.5, 0.4, 1.0]
      gamma: [0.7, 0.01, 0.8, 0.08]
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, odom, target/odom, target_tracking/errors, target_tracking/funnel, target_tracking/transformed, disturbance/truth, wrench/command, wrench/applied, imu, dvl, pressure, position_fix, odometry/filtered, diagnostics]
