# Seed 002's laws off the paper's script: 200 draws of path shape, path speed, start and ocean current
# (situation only: every gain is the shipped scenario's; docs/CAMPAIGNS.md, marine_vehicles/xauv/README.md,
# "Off the paper's script").  The proposed method on 200 draws; the Table 7 baselines on the same draws
# (the first 30: a draw depends only on the seed, its index and the variable's name) are
# campaigns/xauv_off_script_baselines.yaml, which differs from this file in `methods` and `draws` only.
#   speed: path speed north U(0.8, 1.6) m/s; climb: U(-0.1, 0.1) m/s (down positive)
#   ay, wy: a sideways sine y = ay sin(wy t), ay U(0, 15) m, wy U(0.01, 0.04) rad/s
#   az, wz: a depth sine z = 10 + climb t + az sin(wz t), az U(0, 4) m, wz U(0.01, 0.04) rad/s
#   x0, y0, z0: the start, x0 U(-3, 3) m (up to 3 m ahead of p_d(0) = (0, 0, 10)), y0 U(-3, 3), z0 U(7, 13)
#   cn, ce: the steady current north and east, U(-0.5, 0.5) m/s each (up to 0.71 m/s, any direction);
#     the vehicle starts at surge `speed`, moving with the water sideways (v0 = ce)
#   the vehicle carries a DVL with water track (plant.water_track; the observer and the allocator read it): the
#     current is measured, not estimated (marine_vehicles/xauv/README.md, "Off the paper's script");
#     campaigns/xauv_off_script_no_water_track.yaml is this file without it (the current estimated)
# 60 s per run (shortened from the Case 2 scenarios' 300 s for the time budget; the window 35-60 s).
# A draw is judged by the pass criteria (success) and by the feasibility of its situation (metric
# `feasible`, marine_vehicles/xauv/situation.py); the README gives the rates over the feasible draws.
# Run: nice -n 15 marine campaign campaigns/xauv_off_script.yaml --workers 1 --out campaigns/results/DIR
name: xauv_off_script
description: "Seed 002 laws on random paths, speeds, starts and steady currents (situation only, shipped gains)"
vehicle: xauv
seed: 2026
draws: 200
methods:
  fttsmc: xauv_case2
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
