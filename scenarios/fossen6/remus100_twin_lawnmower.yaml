# An underactuated AUV (marine_vehicles/fossen6/vehicles/remus100_twin.yaml: the REMUS 100 hull with two stern
# thrusters and two vertical tunnel thrusters; no sway, heave or roll control) follows a lawnmower at 2 m depth:
# three 40 m legs 10 m apart joined by half circles (guidance_node/path_reference.py lawnmower), at 1 m/s, by
# FTLOS guidance (depth through pitch) and the velocity-tracking law on u, q and r; it starts 2 m off the first
# leg (marine_vehicles/fossen6/README.md, "Scenarios").  The plant publishes a DVL's water track and the law takes its
# model on it (README.md there, "Currents"): without it the law loses the path in a 0.2 m/s current.
# ROS 2 params-file layout: one section per node; the in-process runner reads the same file.
scenario:
  ros__parameters:
    name: remus100_twin_lawnmower
    vehicle: fossen6
    description: "REMUS 100 hull with thrusters: FTLOS + velocity tracking on u, q, r along a lawnmower"
    executables: [plant_sim_node/plant, guidance_node/guidance, controller_nodes/controller,
                  allocator_node/allocator, marine_bags/recorder]
plant:
  ros__parameters:
    use_sim_time: false
    vehicle_file: remus100_twin
    control_period: 0.01
    integration_step: 0.005
    duration: 170.0
    initial_state: [0.0, -2.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    water_track: true
guidance:
  ros__parameters:
    use_sim_time: true
    reference:
      type: path
      waypoints: [0.0, 0.0, 2.0, 40.0, 0.0, 2.0, 41.91341716182545, 0.3806023374435661, 2.0, 43.53553390593274,
                  1.4644660940672622, 2.0, 44.61939766255644, 3.086582838174551, 2.0, 45.0, 5.0, 2.0,
                  44.61939766255644, 6.913417161825448, 2.0, 43.53553390593274, 8.535533905932738, 2.0,
                  41.91341716182545, 9.619397662556434, 2.0, 40.0, 10.0, 2.0, 0.0, 10.0, 2.0, -1.913417161825449,
                  10.380602337443566, 2.0, -3.5355339059327373, 11.464466094067262, 2.0, -4.619397662556434,
                  13.08658283817455, 2.0, -5.0, 15.0, 2.0, -4.619397662556434, 16.91341716182545, 2.0,
                  -3.5355339059327378, 18.535533905932738, 2.0, -1.9134171618254494, 19.619397662556434, 2.0, 0.0,
                  20.0, 2.0, 40.0, 20.0, 2.0]
      path_speed: 1.0
    los_law: ftlos
    delta_y: 5.0
    delta_z: 5.0
    u_d_min: 0.5
    u_d_max: 1.5
controller:
  ros__parameters:
    use_sim_time: true
    vehicle_file: remus100_twin
    method: los_velocity
    water_velocity_input: true
    los_velocity:
      controlled: [u, q, r]
      kp: [1.0, 2.0, 2.0]
      ki: [0.2, 0.5, 0.5]
allocator:
  ros__parameters:
    use_sim_time: true
    vehicle_file: remus100_twin
    dof_weights: [1.0, 0.0, 0.0, 0.0, 1.0, 1.0]   # surge, pitch and yaw: what the thrusters are for
recorder:
  ros__parameters:
    use_sim_time: true
    topics: [/clock, odom, reference, guidance/command, guidance/command_rate, wrench/command, wrench/applied, actuators/command, actuators/applied, dvl/water_track, diagnostics]
