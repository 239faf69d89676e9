# Seed 001 off the paper's script (docs/CAMPAIGNS.md; marine_vehicles/target5/README.md, "Off the paper's
# script"): 200 situations x {pntsmc, ptsmc, tsmc}, each on its shipped scenario with the node's default
# pitch envelope (45 deg; the paper scenarios widen it to 75 deg for Table 2's transient) and the runs
# shortened from 60 s to 30 s (set), judged over the last 5 s, from 25 s (window: 3 / a_i = 15 s after a
# funnel widened as late as 10 s, which restarts the funnel's transient; the vehicle README, "Off the
# paper's script").  Situation parameters only, never gains:
#   turn_rate: the target circle's rate, both directions (rad/s; eq. (45): pi/10 = 0.314, counter-clockwise)
#   depth_rate: the target's depth rate, up (< 0) and down (> 0) (m/s, NED; eq. (45): -0.05)
#   start_dx, start_dy, start_dz: the vehicle's start offset from the paper's (1.25, 1.25, 100.1) m: either
#     side of the target (at (2, 2, 100) m), 0-2.5 m away, from 0.6 m below to 0.4 m above it
#   start_heading: offset of the start heading from the paper's pi/2 (rad)
# Run: marine campaign campaigns/target5_off_script.yaml [--runs N] [--out DIR]
name: target5_off_script
description: "Seed 001 off script: target turn rate and direction, depth rate, start side and range"
vehicle: target5
seed: 2001
draws: 200
methods:
  pntsmc: target_tracking
  ptsmc: target_tracking_ptsmc
  tsmc: target_tracking_tsmc
set:
  plant.duration: 30.0
  controller.pitch_envelope.limit: 45.0
random:
  turn_rate: {uniform: [-0.5, 0.5]}
  depth_rate: {uniform: [-0.2, 0.2]}
  start_dx: {uniform: [-1.5, 1.5]}
  start_dy: {uniform: [-1.5, 1.5]}
  start_dz: {uniform: [-0.5, 0.5]}
  start_heading: {uniform: [-0.5, 0.5]}
apply:
  target.target.angular_rate: turn_rate
  target.target.drift: [0.0, 0.0, depth_rate]
  plant.initial_state: {add: [start_dx, start_dy, start_dz, 0.0, start_heading, 0.0, 0.0, 0.0, 0.0, 0.0]}
metrics: [passed, feasible, late_funnel_violations, late_widening, peak_widening, late_saturated_share,
          peak_pitch_deg, final_range, target_speed, late_rmse_delta, late_rmse_beta_deg, late_rmse_alpha_deg,
          late_rmse_Z_e]
window: [25.0, null]
objective: late_rmse_alpha_deg
success:
  passed: {above: 0.5}
