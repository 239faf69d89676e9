# Seed 001 (Guo et al., J. Mar. Sci. Eng. 2022, 10, 252) underactuated target-tracking vehicle.
# The "Qilin" M0, C0, D0, G are not published: the plant takes the seed 004 vehicle's nominal
# model (marine_vehicles/rov5/rov5.yaml) and removes its sway actuator (README.md, "Model").
name: target5
max_wrench: 6000.0          # |T_u|, |T_w| (N) and |T_q|, |T_r| (N m), section 4; T_v = 0 (no sway thruster)
uncertainty:                # eq. (47): Delta_i = linear i + quadratic |i| i + cubic i^3, i = u v w q r
  linear: 5.0
  quadratic: 2.5
  cubic: 1.5
disturbance:                # eq. (46): tau_ex,i = coulomb sign(i) + amplitude sin(frequency t), i = u v w q r
  coulomb: 0.25
  amplitude: 0.5
  frequency: 0.1            # rad/s
