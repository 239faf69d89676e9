# Seed 004's laws off the paper's script: 200 draws of reference shape, speed, start and steady ocean current
# (situation only: every gain, eq. (45)'s disturbance and the model error are the shipped scenarios'; docs/CAMPAIGNS.md,
# marine_vehicles/rov5/README.md, "Off the paper's script").  NDOB-BFTSMC and the SMC, BFTSMC, AFSMC baselines, each on
# its shipped scenario; every draw runs all four (a paired comparison).  The reference, per channel
# offset + a sin(w t + phi) + b cos(v t + chi) + r t (marine_vehicles/rov5/reference.py), is here:
#   x = vx t + R sin(wc t),  y = vy t + R cos(wc t) - R: a transit at (vx, vy) U(-0.8, 0.8) m/s each with a circle of
#     radius |R|, R U(-2, 2) m, at wc U(-0.4, 0.4) rad/s (either sense; near 0 a straight transit), starting at (0, 0)
#   z = 5 + climb t + az sin(wz t): climb U(-0.2, 0.2) m/s, a depth weave az U(0, 1.5) m at wz U(0.05, 0.5) rad/s
#   theta = at sin(wt t): at U(-0.3, 0.3) rad, wt U(0.05, 0.5) rad/s
#   psi = yaw_rate t + ap sin(wp t): yaw_rate U(-0.15, 0.15) rad/s (a steady turn), ap U(-0.5, 0.5) rad, wp U(0.05, 0.5)
#   so eta_r(0) = (0, 0, 5, 0, 0); the start eta(0) = eta_r(0) + (dx, dy, dz, dth, dpsi), dx, dy, dz U(-1, 1) m,
#   dth U(-0.2, 0.2) rad, dpsi U(-0.5, 0.5) rad, at rest (nu(0) = 0)
#   cn, ce, cd: the steady current north, east U(-0.5, 0.5) m/s each (up to 0.71 m/s, any direction), down U(-0.1, 0.1)
# 25 s per run (shortened from the paper's 200 pi s for the machine's time: 800 runs on 2 shared cores; the window
# 10-25 s, after the start-up transient, which closes within a few seconds; the slowest terms, 0.05 rad/s, cover a
# fifth of their period, the fastest, 0.5 rad/s, two periods).  A draw is judged by the pass criteria (metric `passed`,
# success) and its situation by the feasibility check (metric `feasible`, marine_vehicles/rov5/situation.py, from the
# parameters only); `python bench/bench_off_script.py rates campaigns/rov5_off_script.yaml RESULTS.csv` gives the share
# of the feasible draws that passed.
# Run: nice -n 10 marine campaign campaigns/rov5_off_script.yaml --workers 2 --no-plots --out DIR
name: rov5_off_script
description: "Seed 004 laws on random reference shapes, speeds, starts and steady currents (situation only, shipped gains)"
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
