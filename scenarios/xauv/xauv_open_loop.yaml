# Open-loop XAUV run (foundation demo): constant thrust of 3.86 N and neutral fins from the
# stand-in controller; the vehicle accelerates from rest toward Prestero's 1.544 m/s at 20 m depth.
scenario:
  ros__parameters:
    name: xauv_open_loop
    vehicle: xauv
    executables: [plant_sim_node/xauv_plant, controller_nodes/standin_controller, marine_bags/recorder]
    description: "XAUV open loop: 3.86 N thrust, neutral fins, no disturbance"
plant:
  ros__parameters:
    control_period: 0.02
    integration_step: 0.02
    duration: 60.0
    initial_state: [0.0, 0.0, 20.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
controller:
  ros__parameters:
    use_sim_time: true
    thrust: 3.86
    fins: [0.0, 0.0, 0.0, 0.0]
recorder:
  ros__parameters:
    use_sim_time: true
