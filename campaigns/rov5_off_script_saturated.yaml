# campaigns/rov5_off_script.yaml with the vehicle given the rated wrench as its actuator limit: plant.max_wrench and
# controller.max_wrench = 2000 N / 2000 N m per axis (marine_vehicles/rov5/situation.py, RATED_WRENCH: the limits of
# the README's saturated run; the paper gives none).  Everything else, the seed and the variables included, is
# campaigns/rov5_off_script.yaml's, so draw d is the same situation in both; the feasibility check is the same
# (it already holds the reference's feed-forward to half the rated wrench), and the criterion on the demanded
# wrench holds by construction (the laws clip their output to controller.max_wrench): what this campaign asks is
# whether the laws still hold the reference after a start-up spent at the limits.
# Run: nice -n 10 marine campaign campaigns/rov5_off_script_saturated.yaml --workers 2 --no-plots --out DIR
name: rov5_off_script_saturated
description: "rov5_off_script with the rated wrench (2000 N, 2000 N m) as the actuator limit of the plant and the laws"
vehicle: rov5
seed: 4004
draws: 200
methods:
  ndob_bftsmc: rov5_ndob
  smc: rov5_smc
  bftsmc: rov5_bftsmc
  afsmc: rov5_afsmc
set:
  plant.duration: 25.0
  plant.max_wrench: [2000.0, 2000.0, 2000.0, 2000.0, 2000.0]
  controller.max_wrench: [2000.0, 2000.0, 2000.0, 2000.0, 2000.0]
  plant.initial_state: [0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  guidance.offset: [0.0, -1.0, 5.0, 0.0, 0.0]
  guidance.cos_amplitude: [0.0, 1.0, 0.0, 0.0, 0.0]
  guidance.cos_frequency: [0.0, 1.0, 0.0, 0.0, 0.0]
random:
  vx: {uniform: [-0.8, 0.8]}
  vy: {uniform: [-0.8, 0.8]}
  R: {uniform: [-2.0, 2.0]}
  wc: {uniform: [-0.4, 0.4]}
  climb: {uniform: [-0.2, 0.2]}
  az: {uniform: [0.0, 1.5]}
  wz: {uniform: [0.05, 0.5]}
  at: {uniform: [-0.3, 0.3]}
  wt: {uniform: [0.05, 0.5]}
  yaw_rate: {uniform: [-0.15, 0.15]}
  ap: {uniform: [-0.5, 0.5]}
  wp: {uniform: [0.05, 0.5]}
  dx: {uniform: [-1.0, 1.0]}
  dy: {uniform: [-1.0, 1.0]}
  dz: {uniform: [-1.0, 1.0]}
  dth: {uniform: [-0.2, 0.2]}
  dpsi: {uniform: [-0.5, 0.5]}
  cn: {uniform: [-0.5, 0.5]}
  ce: {uniform: [-0.5, 0.5]}
  cd: {uniform: [-0.1, 0.1]}
apply:
  guidance.rate: [vx, vy, climb, 0.0, yaw_rate]
  guidance.offset: {scale: [1.0, R, 1.0, 1.0, 1.0]}
  guidance.sin_amplitude: [R, 0.0, az, at, ap]
  guidance.sin_frequency: [wc, 0.0, wz, wt, wp]
  guidance.cos_amplitude: {scale: [1.0, R, 1.0, 1.0, 1.0]}
  guidance.cos_frequency: {scale: [1.0, wc, 1.0, 1.0, 1.0]}
  plant.initial_state: {add: [dx, dy, dz, dth, dpsi, 0.0, 0.0, 0.0, 0.0, 0.0]}
  plant.current.velocity: [cn, ce, cd]
metrics: [rmse_position, rmse_attitude, late_position_error, late_attitude_error, late_force_share, peak_force,
          peak_moment, passed, feasible]
window: [10.0, null]           # after the start-up transient (10-25 s)
objective: late_position_error
success:
  passed: {above: 0.5}         # the pass criteria (README, "Off the paper's script")
