# XAUV of seed 002 = REMUS 100 of Prestero (2001), Appendix B, with the signs restored (README.md, "Model").
# The plant, the controllers, the observers and the allocator all read this one file.
name: xauv
mass: 30.48                 # kg
inertia_yy: 3.45            # kg m^2
inertia_zz: 3.45            # kg m^2
hydrodynamics:
  X_udot: -0.93
  Y_vdot: -35.5
  Z_wdot: -35.5
  M_qdot: -4.88
  N_rdot: -4.88
  X_uabsu: -1.62
  X_wq: -35.5
  X_qq: -1.93
  X_vr: 35.5
  X_rr: -1.93
  Y_vabsv: -1310.0
  Y_rabsr: 0.632
  Y_ur: 5.22
  Y_uv: -28.6
  Z_wabsw: -131.0
  Z_qabsq: -0.632
  Z_uq: -5.22
  Z_uw: -28.6
  M_wabsw: 3.18
  M_qabsq: -188.0
  M_uq: -2.0
  M_uw: 24.0
  N_vabsv: -3.18
  N_rabsr: -94.0
  N_ur: -2.0
  N_uv: -24.0
fins:
  names: [fin1, fin2, fin3, fin4]
  # roll angle of each fin in the body y-z plane, from +y (starboard) toward +z (down), degrees:
  # fin1 lower starboard, fin2 lower port, fin3 upper port, fin4 upper starboard
  roll_angles_deg: [45.0, 135.0, 225.0, 315.0]
  x_position: -0.638        # m, longitudinal position of the fin lift centre
  lift_coefficient: 4.82    # N / ((m/s)^2 rad): lift = c u^2 delta along (0, -sin phi, cos phi)
  max_angle_deg: 35.0
  max_rate_deg_s: 10.0
propeller:
  name: propeller
  max_thrust: 6.48          # N
