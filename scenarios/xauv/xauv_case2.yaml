# Seed 002 Case 2: 3-D curve x_d = 1.5 t, y_d = 20 sin(0.023562 t), z_d = 10 + 9 t / 120,
# time-varying and state-dependent disturbances, initial eta = [1.4, 10, 10, 0, 0], nu = [1, 0, 0, 0, 0].
# Disturbance reading (marine_vehicles/xauv/README.md, deviations): D = coefficient / inertia * (bracket);
# the lost sign before the last 0.01 of D_v and D_w is read as minus.
scenario:
  ros__parameters:
    name: xauv_case2
    vehicle: xauv
    executables: [plant_sim_node/xauv_plant, guidance_node/xauv_guidance, controller_nodes/xauv_observer, controller_nodes/xauv_controller, allocator_node/xauv_allocator, marine_bags/recorder]
    description: "Seed 002 Case 2, proposed method (FTLOS + FTTSMC + FTEDO + RBFNN + optimal allocation)"
plant:
  ros__parameters:
    use_sim_time: false
    control_period: 0.02
    integration_step: 0.02
    duration: 300.0
    initial_state: [1.4, 10.0, 10.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    initial_fins: [0.0, 0.0, 0.0, 0.0]
    disturbance:
      segment_ends: [1.0e9]
      u: {coefficient: [31.41], constant: 0.01, sin_amplitude: 0.01, sin_frequency: 0.3, cos_amplitude: 0.01, cos_frequency: 0.2, square_amplitude: 0.01, square_state: u}
      v: {coefficient: [13.20], constant: -0.01, sin_amplitude: 0.01, sin_frequency: 0.3, cos_amplitude: 0.01, cos_frequency: 0.2, square_amplitude: 0.01, square_state: v}
      w: {coefficient: [16.49], constant: -0.01, sin_amplitude: 0.01, sin_frequency: 0.3, cos_amplitude: 0.01, cos_frequency: 0.2, square_amplitude: 0.01, square_state: w}
      q: {coefficient: [8.33], constant: 0.01, sin_amplitude: 0.01, sin_frequency: 0.2, cos_amplitude: 0.01, cos_frequency: 0.3, square_amplitude: 0.01, square_state: r}
      r: {coefficient: [8.33], constant: 0.01, sin_amplitude: 0.01, sin_frequency: 0.2, cos_amplitude: 0.01, cos_frequency: 0.3, square_amplitude: 0.01, square_state: r}
guidance:
  ros__parameters:
    use_sim_time: true
    reference:
      type: parametric
      origin: [0.0, 0.0, 10.0]
      velocity: [1.5, 0.0, 0.075]
      amplitude: [0.0, 20.0, 0.0]
      frequency: [0.0, 0.023562, 0.0]
      phase: [0.0, 0.0, 0.0]
    los_law: ftlos
    k1: 0.05
    k2: 0.105
    k3: 0.1225
    k4: 0.0228
    k5: 0.0168
    k6: 0.031
    r1: 0.95
    r2: 0.95
    r3: 0.95
    r4: 0.98
    r5: 0.98
    delta_y: 9.702
    delta_z: 5.267
    position_weight: 0.01
    command_filter_time_constant: 0.05
    u_d_min: 1.0
    u_d_max: 2.0
    speed_bounds: relative_to_path   # off-script safeguard (marine_vehicles/xauv/README.md): a vehicle ahead of a
    speed_ratio_min: 0.85            # path slower than u_d_min / 0.85 can fall back; on this path it is the clip above
observer:
  ros__parameters:
    use_sim_time: true
    lambda_factors: [3.0, 1.5, 1.1]
    lipschitz: {u: 0.05, q: 0.05, r: 0.05, alpha: 0.0005, beta: 0.0005}
    current_compensation: true       # off-script safeguard (README): exactly 0 without a current, as here
controller:
  ros__parameters:
    use_sim_time: true
    c1: 0.01
    c2: 0.008
    c3: 0.01
    c4: 0.008
    c5: 0.01
    c6: 0.5
    k7: 0.01
    k8: 2.0
    k9: 0.01
    k10: 2.0
    k11: 0.01
    k12: 4.5
    k13: 0.5
    k14: 1.2
    r6: 0.95
    r7: 0.95
    r8: 0.98
    r9: 0.98
    r10: 0.98
    r11: 0.98
allocator:
  ros__parameters:
    use_sim_time: true
    method: optimal
    xi_min: 0.5
    xi_max: 0.99
    varpi: 1.0
recorder:
  ros__parameters:
    use_sim_time: true
