# Seed 003 vehicle-manipulator off the paper's script (marine_vehicles/uvms/README.md, "Saturation safeguards",
# "Pass criteria"): 200 situations x {msismc, smc}, each law with its shipped GA-tuned set-point gains (unchanged)
# and the saturation safeguards on; only the situation varies, never a gain.  Every run starts from the paper's
# initial state (pi/6, pi/4, pi/6, 0.05, 0.05) under the 15 % mismatch, the disturbance and the limits.
#   set point (paper order theta0 theta1 theta2 x y): theta0 U(-0.8, 0.8), theta1 U(-1.4, 1.4),
#     theta2 U(-2.6, 2.6) rad, x, y U(-3, 3) m (the paper's is [0, 0, 0, 3, 3]);
#   tracking: the paper's curve (theta0 cos, theta1 sin, theta2 -cos, x sin, y cos, 1/4 speed) around that set
#     point at amplitude times one of {0, 0, 1, 1.5} (half the draws are set points alone).
# Each run is judged by the vehicle's pass criteria (metric "passed": settled, inside the limits, not diverged)
# and its situation by the feasibility check ("feasible": the reference inside the workspace and joint ranges).
# Shortened to 6 s a run (the base scenarios' 10 s; the pass criteria ask every coordinate settled by 5 s) to fit
# the machine's time.
# Run: nice -n 15 marine campaign campaigns/uvms_off_script.yaml --workers 1 --out campaigns/results/DIR
name: uvms_off_script
description: "Seed 003 UVMS: 200 off-script set points and curves (1x, 1.5x the paper's amplitude), MS-ISMC and SMC"
vehicle: uvms
seed: 2026
draws: 200
methods:
  msismc: uvms_off_script
  smc: uvms_off_script_smc
set:
  plant.duration: 6.0
random:
  theta0: {uniform: [-0.8, 0.8]}
  theta1: {uniform: [-1.4, 1.4]}
  theta2: {uniform: [-2.6, 2.6]}
  x: {uniform: [-3.0, 3.0]}
  y: {uniform: [-3.0, 3.0]}
  amplitude: {choice: [0.0, 0.0, 1.0, 1.5]}
apply:
  guidance.offset: [theta0, theta1, theta2, x, y]
  guidance.sin_amplitude: {scale: amplitude}   # the base scenario's: the paper's curve
  guidance.cos_amplitude: {scale: amplitude}
metrics: [passed, feasible, settled, within_limits, diverged, worst_settling, worst_final_error,
          peak_joint_excursion, saturated_share, reference_excursion]
objective: worst_settling
success:
  passed: {above: 0.5}
