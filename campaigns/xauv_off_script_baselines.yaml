# The Table 7 baselines beside campaigns/xauv_off_script.yaml, on its first 30 draws (same seed, variables
# and situations; only `methods`, `draws` and the names differ).  What varies and why: that file.
# A draw is judged by the pass criteria (success) and by the feasibility of its situation (metric
# `feasible`, marine_vehicles/xauv/situation.py); the README gives the rates over the feasible draws.
# Run: nice -n 15 marine campaign campaigns/xauv_off_script_baselines.yaml --workers 1 --out campaigns/results/DIR
name: xauv_off_script_baselines
description: "Seed 002 Table 7 baselines on random paths, speeds, starts and steady currents (situation only, shipped gains)"
vehicle: xauv
seed: 2026
draws: 30
methods:
  ismc: xauv_case2_ismc
  fuzzy_pid: xauv_case2_fpid
  backstepping: xauv_case2_backstepping
set:
  plant.duration: 60.0
  guidance.reference.origin: [0.0, 0.0, 10.0]
  guidance.reference.phase: [0.0, 0.0, 0.0]
  plant.water_track: true
  observer.water_velocity_input: true
  allocator.water_velocity_input: true
random:
  speed: {uniform: [0.8, 1.6]}
  climb: {uniform: [-0.1, 0.1]}
  ay: {uniform: [0.0, 15.0]}
  wy: {uniform: [0.01, 0.04]}
  az: {uniform: [0.0, 4.0]}
  wz: {uniform: [0.01, 0.04]}
  x0: {uniform: [-3.0, 3.0]}
  y0: {uniform: [-3.0, 3.0]}
  z0: {uniform: [7.0, 13.0]}
  cn: {uniform: [-0.5, 0.5]}
  ce: {uniform: [-0.5, 0.5]}
apply:
  guidance.reference.velocity: [speed, 0.0, climb]
  guidance.reference.amplitude: [0.0, ay, az]
  guidance.reference.frequency: [0.0, wy, wz]
  plant.initial_state: [x0, y0, z0, 0.0, 0.0, speed, ce, 0.0, 0.0, 0.0]
  plant.current.velocity: [cn, ce, 0.0]
metrics: [mae_x, mae_y, mae_z, mae_sum, max_position_error, final_position_error, fin_energy, peak_thrust, max_fin,
          feasible]
window: [35.0, null]           # after the start-up transient (35-60 s)
objective: mae_sum
success:
  max_position_error: {below: 0.5}   # |p - p_d| < 0.5 m over 35-60 s (README, "Off the paper's script")
