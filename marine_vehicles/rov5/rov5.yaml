# Fully actuated 5-DOF underwater vehicle of seed 004 section 4 (Tokyo University of Marine
# Science and Technology vehicle, ref. [42] of the paper), with the readings of README.md (deviations).
# The plant, the NDO and the controllers all read this one file through marine_msgs_py.rov5_model.
name: rov5
mass: 390.0                 # kg
inertia_yy: 305.67          # kg m^2
inertia_zz: 305.67          # kg m^2
gravity: 9.81               # m/s^2 (not printed in seed 004)
added_mass:                 # seed 004 prints "N_r = -200" among these: read as M_qdot = N_rdot = -200
  X_udot: -49.12
  Y_vdot: -311.52
  Z_wdot: -311.52
  M_qdot: -200.0
  N_rdot: -200.0
linear_damping:
  X_u: -20.0
  Y_v: -200.0
  Z_w: -200.0
  M_q: -200.0
  N_r: -200.0
quadratic_damping:
  X_absu_u: -30.0
  Y_absv_v: -300.0
  Z_absw_w: -300.0
  M_absq_q: -300.0
  N_absr_r: -300.0
centre_of_buoyancy_z: -0.15  # m, body FRD (above the centre of gravity, which is the origin)
weight_minus_buoyancy: 0.0   # N: P - B of eq. (8); neutrally buoyant
