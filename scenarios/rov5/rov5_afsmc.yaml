# Seed 004 section 4: AFSMC baseline tracking eq. (46) under the uncertainty and disturbance of eq. (45).
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    name: rov5_afsmc
    vehicle: rov5
    description: "AFSMC baseline: adaptive fuzzy SMC, rule base and gains ours (seed 004 prints none)"
    executables: [plant_sim_node/rov5_plant, guidance_node/rov5_reference, controller_nodes/rov5_controller, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    vehicle_file: ""
    control_period: 0.01
    integration_step: 0.005
    duration: 628.3185307179587     # 200 pi s (marine_vehicles/rov5/README.md)
    initial_state: [0.0, 1.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    max_wrench: [0.0, 0.0, 0.0, 0.0, 0.0]   # 0 = no limit (seed 004 gives none)
    uncertainty:
      coriolis: -0.2
      damping: 0.2
      restoring: 0.1
    disturbance:                    # eq. (45)
      constant: [3.0, 2.0, 4.0, 5.0, 2.0]
      sin_amplitude: [5.0, 0.0, 7.0, 0.0, 2.0]
      sin_frequency: [4.0, 0.0, 3.0, 0.0, 0.5]
      sin_phase: [-1.0471975511965976, 0.0, -0.7853981633974483, 0.0, 0.5235987755982988]
      cos_amplitude: [0.0, 3.0, 0.0, 2.0, 0.0]
      cos_frequency: [0.0, 2.0, 0.0, 0.5, 0.0]
      cos_phase: [0.0, -0.5235987755982988, 0.0, -0.7853981633974483, 0.0]
guidance:
  ros__parameters:
    use_sim_time: true
    offset: [0.0, 0.0, 0.0, 0.0, 0.0]          # eq. (46)
    sin_amplitude: [1.0, 0.0, 1.0, 0.2, -0.1]
    sin_frequency: [0.02, 0.01, 0.01, 0.01, 0.01]
    cos_amplitude: [0.0, 1.0, 2.0, -0.1, 0.1]
    cos_frequency: [0.01, 0.01, 0.01, 0.01, 0.01]
controller:
  ros__parameters:
    use_sim_time: true
    vehicle_file: ""
    method: afsmc
    max_wrench: [0.0, 0.0, 0.0, 0.0, 0.0]
    afsmc:                           # not printed in seed 004: marine_vehicles/rov5/README.md, Baselines
      lambda: [2.0, 2.0, 2.0, 1.1, 1.1]
      k: [3.0, 3.0, 3.0, 3.0, 3.0]
      input_scale: [0.05, 0.05, 0.05, 0.05, 0.05]
      input_labels: [NB, NS, ZE, PS, PB]
      input_centres: [-1.0, -0.5, 0.0, 0.5, 1.0]
      input_widths: [0.25, 0.25, 0.25, 0.25, 0.25]
      rule_consequents: [PB, PS, ZE, NS, NB]    # IF s is NB THEN u_f is PB, ...
      output_labels: [NB, NS, ZE, PS, PB]
      output_values: [-1.0, -0.5, 0.0, 0.5, 1.0]
      rho: [0.1, 0.1, 0.1, 0.1, 0.1]
      adaptation_rate: [2.0, 2.0, 2.0, 2.0, 2.0]
      leakage: 0.1
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, odom, reference, reference/acceleration, disturbance/truth, wrench/command, wrench/applied, diagnostics]
