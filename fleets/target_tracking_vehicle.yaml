# Seed 001's target tracking with the target as a second simulated vehicle: the tracker is the PNTSMC of
# scenarios/target5/target_tracking.yaml (Table 1 gains), its target a BlueROV2 Heavy following a rising helix about
# eq. (45)'s centre with its own NDOB-BFTSMC (scenarios/fossen6/bluerov2_helix.yaml's laws), at the BlueROV2's pace
# (0.3 m/s, not the paper's 1.57 m/s target, which no BlueROV2 reaches).  The tracker's guidance reads the target
# vehicle's odometry (remap target/odom:=/target/odom); both vehicles step on one clock (docs/FLEETS.md).
scenario:
  ros__parameters:
    name: target_tracking_vehicle
    description: "Seed 001 PNTSMC tracking a BlueROV2 Heavy on a helix, two vehicles on one clock"
    vehicles: [target, tracker]
    executables: [marine_bags/recorder]
target:
  scenario:
    ros__parameters:
      vehicle: fossen6
      executables: [plant_sim_node/plant, guidance_node/reference, controller_nodes/observer,
                    controller_nodes/controller, allocator_node/allocator]
  plant:
    ros__parameters:
      use_sim_time: false
      vehicle_file: bluerov2_heavy
      control_period: 0.01
      integration_step: 0.005
      duration: 60.0
      initial_state: [2.0, 2.0, 100.0, 0.0, 0.0, 1.5707963267948966, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  reference:
    ros__parameters:
      use_sim_time: true
      trajectory:
        kind: helix
        path:
          speed: 0.3
          ramp_time: 5.0
        helix:
          centre: [-3.0, 2.0, 100.0]
          radius: 5.0
          pitch: -1.5
          turns: 1.0
          start_bearing: 0.0
          clockwise: false
  observer:
    ros__parameters:
      use_sim_time: true
      vehicle_file: bluerov2_heavy
      gain: [80.0, 80.0, 80.0, 80.0, 80.0, 80.0]    # seed 004 section 4
  controller:
    ros__parameters:
      use_sim_time: true
      vehicle_file: bluerov2_heavy
      method: ndob_bftsmc
      bftsmc:                          # kappa_eta 0.5 m/s: the approach stays inside the thrust limits
        kappa_eta: [0.5, 0.5, 0.5, 1.0, 1.0, 1.0]
        mu_eta: 0.05
        lambda: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
        gamma: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
        rho: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
        k: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
  allocator:
    ros__parameters:
      use_sim_time: true
      vehicle_file: bluerov2_heavy
      method: box_qp
tracker:
  scenario:
    ros__parameters:
      vehicle: target5
      executables: [plant_sim_node/target5_plant, guidance_node/target5_guidance, controller_nodes/target5_controller]
      remap: ["target/odom:=/target/odom"]
  plant:
    ros__parameters:
      use_sim_time: false
      vehicle_file: ""                # nominal model: the seed 004 vehicle, marine_vehicles/rov5/rov5.yaml
      description_file: ""            # marine_vehicles/target5/target5.yaml: limits, eq. (46)-(47)
      control_period: 0.01            # valid up to 0.01 s (tracking is lost at 0.015-0.02 s)
      integration_step: 0.005
      duration: 60.0                  # the run length of the figures beside Table 2
      initial_state: [1.25, 1.25, 100.1, 0.0, 1.5707963267948966, 0.0, 0.0, 0.0, 0.0, 0.0]
  guidance:
    ros__parameters:
      use_sim_time: true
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
        source_node: plant            # the target vehicle's plant (a node of the run)
  controller:
    ros__parameters:
      use_sim_time: true
      vehicle_file: ""
      method: pntsmc
      max_wrench: 6000.0
      pitch_warning: 60.0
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
    topics: [/clock, /target/odom, /target/reference, /target/reference/acceleration, /target/disturbance/estimate,
             /target/disturbance/truth, /target/wrench/command, /target/wrench/applied, /target/actuators/command,
             /target/actuators/applied, /tracker/odom, /tracker/target_tracking/errors,
             /tracker/target_tracking/funnel, /tracker/target_tracking/transformed, /tracker/disturbance/truth,
             /tracker/wrench/command, /tracker/wrench/applied, /diagnostics]
