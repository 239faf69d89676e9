# Seed 000 arm off the paper's script (marine_vehicles/arm6/README.md, "Off the paper's script"): 200 situations
# for FT-PP-SMC-IS on its shipped tracking scenario with its own gains; only the situation varies, never a gain.
# The baselines run the same situations (same seed, same variables: draw d is the same situation) in
# campaigns/arm6_off_script_baselines.yaml.  Every run starts from the tracking case's start pose (the IK of
# the paper's helix at t = 0 +- 0.05 rad), the IK warm-started from it; each draw is one of:
#   case ee_helix: the helix (22) with centre x U(0.60, 0.90), y U(-0.15, 0.15), z U(-0.35, -0.05) m, radius
#     U(0.05, 0.20) m and the paper's w times speed U(1, 2) (periods 5 s to 2.5 s);
#   case joint_step: a joint step to targets U per joint (rad) from the start pose.
# Each run is judged by the arm's pass criteria (metric "passed": per-joint torque TV <= 50 /s over every
# second, inside the prescribed funnel, final error <= 0.05 rad, finite) and its situation by the feasibility
# check ("feasible").
# Shortened to 2.5 s a run (the PPF's T = 2 s and 0.5 s on rho_inf) to fit the machine's time.
# Run: nice -n 15 marine campaign campaigns/arm6_off_script.yaml --workers 1 --out campaigns/results/DIR
name: arm6_off_script
description: "Seed 000 arm: 200 off-script helices (centre, radius, up to 2x speed) and joint steps, FT-PP-SMC-IS"
vehicle: arm6
seed: 2026
draws: 200
methods:
  ftppsmc_is: arm6_ee_track
set:
  plant.duration: 2.5
  guidance.ik.seed: [0.05, -0.037222546175, 0.812745786409, -0.05, -0.725523240213, -0.05]
random:
  case: {choice: [ee_helix, joint_step]}
  cx: {uniform: [0.60, 0.90]}
  cy: {uniform: [-0.15, 0.15]}
  cz: {uniform: [-0.35, -0.05]}
  radius: {uniform: [0.05, 0.20]}
  speed: {uniform: [1.0, 2.0]}
  q1: {uniform: [-0.8, 0.8]}
  q2: {uniform: [-0.4, 0.8]}
  q3: {uniform: [0.2, 1.6]}
  q4: {uniform: [-0.8, 0.8]}
  q5: {uniform: [-1.2, 0.4]}
  q6: {uniform: [-0.8, 0.8]}
apply:
  guidance.trajectory: case
  guidance.helix.centre: [cx, cy, cz]
  guidance.helix.radius: radius
  guidance.helix.omega: {scale: speed}
  guidance.step.target: [q1, q2, q3, q4, q5, q6]
metrics: [passed, feasible, max_torque_tv, funnel_violations, final_error, peak_torque_ratio, saturated_share,
          ee_error_rms, demand_ratio, ik_residual, reference_jump]
objective: max_torque_tv
success:
  passed: {above: 0.5}
