# Seed 004 under 200 draws of model error and disturbance (docs/CAMPAIGNS.md): NDOB-BFTSMC vs the
# SMC, BFTSMC and AFSMC baselines, each on its shipped scenario; every draw runs all four methods.
#   c_scale, d_scale, g_scale: Delta C, Delta D, Delta g of the true plant = the paper's
#     (-0.2 C, 0.2 D, 0.1 g) times U(0, 2) each (plant uncertainty.coriolis / damping / restoring)
#   tau_scale: eq. (45)'s constant, sin and cos amplitudes times U(0.5, 2)
#   sin_shift, cos_shift: a phase added to every DOF's sin (cos) phase of eq. (45), U(0, 2 pi)
# Run: marine campaign campaigns/rov5_model_error.yaml [--runs N] [--out DIR]
name: rov5_model_error
description: "Seed 004: NDOB-BFTSMC vs smc, bftsmc, afsmc under model error (Delta C, D, g x 0-2) and disturbance"
vehicle: rov5
seed: 2004
draws: 200
methods:
  ndob_bftsmc: rov5_ndob
  smc: rov5_smc
  bftsmc: rov5_bftsmc
  afsmc: rov5_afsmc
random:
  c_scale: {uniform: [0.0, 2.0]}
  d_scale: {uniform: [0.0, 2.0]}
  g_scale: {uniform: [0.0, 2.0]}
  tau_scale: {uniform: [0.5, 2.0]}
  sin_shift: {uniform: [0.0, 6.283185307179586]}
  cos_shift: {uniform: [0.0, 6.283185307179586]}
apply:
  plant.uncertainty.coriolis: {scale: c_scale}
  plant.uncertainty.damping: {scale: d_scale}
  plant.uncertainty.restoring: {scale: g_scale}
  plant.disturbance.constant: {scale: tau_scale}
  plant.disturbance.sin_amplitude: {scale: tau_scale}
  plant.disturbance.cos_amplitude: {scale: tau_scale}
  plant.disturbance.sin_phase: {add: [sin_shift, sin_shift, sin_shift, sin_shift, sin_shift]}
  plant.disturbance.cos_phase: {add: [cos_shift, cos_shift, cos_shift, cos_shift, cos_shift]}
metrics: [rmse_x, rmse_y, rmse_z, rmse_theta, rmse_psi, rmse_position, rmse_attitude, peak_force, peak_moment]
objective: rmse_position
success:
  rmse_position: {below: 0.1}      # m over the run
  rmse_attitude: {below: 0.05}     # rad over the run
