# Two BlueROV2 Heavy on neighbouring survey lines: each the lawnmower of scenarios/fossen6/bluerov2_survey.yaml
# (four 20 m legs 4 m apart at 0.4 m/s, 5 m depth, 0.1 m/s beam current, NDOB-BFTSMC + NDO), auv2's pattern 16 m
# east of auv1's and 1 m deeper, each vehicle under its namespace with its own nodes on one clock (docs/FLEETS.md).
scenario:
  ros__parameters:
    name: bluerov2_pair_survey
    description: "Two BlueROV2 Heavy lawnmower surveys on neighbouring lines (16 m apart), one clock"
    vehicles: [auv1, auv2]
    executables: [marine_bags/recorder]
auv1:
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
      duration: 280.0
      initial_state: [0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      current:
        velocity: [0.0, 0.1, 0.0]     # NED: 0.1 m/s setting east, across the first leg
  reference:
    ros__parameters:
      use_sim_time: true
      trajectory:
        kind: lawnmower
        path:
          speed: 0.4
          ramp_time: 5.0
        lawnmower:
          start: [0.0, 0.0]
          depth: 5.0
          heading: 0.0
          leg_length: 20.0
          spacing: 4.0
          legs: 4
          first_turn: starboard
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
auv2:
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
      duration: 280.0
      initial_state: [0.0, 16.0, 6.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
      current:
        velocity: [0.0, 0.1, 0.0]     # NED: 0.1 m/s setting east, across the first leg
  reference:
    ros__parameters:
      use_sim_time: true
      trajectory:
        kind: lawnmower
        path:
          speed: 0.4
          ramp_time: 5.0
        lawnmower:
          start: [0.0, 16.0]
          depth: 6.0
          heading: 0.0
          leg_length: 20.0
          spacing: 4.0
          legs: 4
          first_turn: starboard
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
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, /auv1/odom, /auv1/reference, /auv1/reference/acceleration, /auv1/disturbance/estimate,
             /auv1/disturbance/truth, /auv1/wrench/command, /auv1/wrench/applied, /auv1/actuators/command,
             /auv1/actuators/applied, /auv2/odom, /auv2/reference, /auv2/reference/acceleration,
             /auv2/disturbance/estimate, /auv2/disturbance/truth, /auv2/wrench/command, /auv2/wrench/applied,
             /auv2/actuators/command, /auv2/actuators/applied, /diagnostics]
