# Seed 002 Case 2 under 200 draws of disturbance amplitude, phase and initial offset (docs/CAMPAIGNS.md).
# The proposed method (FTLOS + FTTSMC + FTEDO + optimal allocation) and the three Table 7 baselines,
# each on its own shipped scenario; every draw runs all four methods (paired comparison).
#   amplitude: every disturbance channel's coefficient times U(0.5, 2)
#   sin_phase, cos_phase: a phase added to the sin (cos) term of every channel, U(0, 2 pi)
#     (plant parameters disturbance.<ch>.sin_phase / cos_phase; 0 in seed 002)
#   dx0, dy0, dz0: initial position offset from the paper's (1.4, 10, 10) m, U(-2, 2) m each
# Run: marine campaign campaigns/xauv_case2_disturbance.yaml [--runs N] [--out DIR]
name: xauv_case2_disturbance
description: "Seed 002 Case 2: fttsmc vs ismc, fuzzy_pid, backstepping under disturbance amplitude, phase, initial offset"
vehicle: xauv
seed: 2002
draws: 200
methods:
  fttsmc: xauv_case2
  ismc: xauv_case2_ismc
  fuzzy_pid: xauv_case2_fpid
  backstepping: xauv_case2_backstepping
random:
  amplitude: {uniform: [0.5, 2.0]}
  sin_phase: {uniform: [0.0, 6.283185307179586]}
  cos_phase: {uniform: [0.0, 6.283185307179586]}
  dx0: {uniform: [-2.0, 2.0]}
  dy0: {uniform: [-2.0, 2.0]}
  dz0: {uniform: [-2.0, 2.0]}
apply:
  plant.disturbance.u.coefficient: {scale: amplitude}
  plant.disturbance.v.coefficient: {scale: amplitude}
  plant.disturbance.w.coefficient: {scale: amplitude}
  plant.disturbance.q.coefficient: {scale: amplitude}
  plant.disturbance.r.coefficient: {scale: amplitude}
  plant.disturbance.u.sin_phase: sin_phase
  plant.disturbance.v.sin_phase: sin_phase
  plant.disturbance.w.sin_phase: sin_phase
  plant.disturbance.q.sin_phase: sin_phase
  plant.disturbance.r.sin_phase: sin_phase
  plant.disturbance.u.cos_phase: cos_phase
  plant.disturbance.v.cos_phase: cos_phase
  plant.disturbance.w.cos_phase: cos_phase
  plant.disturbance.q.cos_phase: cos_phase
  plant.disturbance.r.cos_phase: cos_phase
  plant.initial_state: {add: [dx0, dy0, dz0, 0, 0, 0, 0, 0, 0, 0]}
metrics: [mae_x, mae_y, mae_z, mae_sum, max_position_error, final_position_error, fin_energy, peak_thrust, max_fin]
window: [50.0, null]           # seed 002's steady-state window (50-300 s)
objective: mae_sum
success:
  max_position_error: {below: 1.0}   # |p - p_d| < 1 m over 50-300 s (the baseline tuning's feasibility bound)
