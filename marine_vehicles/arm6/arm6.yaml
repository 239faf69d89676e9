# 6-DOF underwater manipulator of seed 000 as README.md defines it (the paper lost its DH table and
# every number: this table is OUR definition).  Standard DH, T = Rz(theta) Tz(d) Tx(a) Rx(alpha),
# no offsets; reach 1.20 m from the shoulder.  Base frame z up, gravity along -z.
name: arm6
joints: [joint1, joint2, joint3, joint4, joint5, joint6]
dh:                       # per joint: a (m), alpha (rad), d (m)
  a: [0.0, 0.55, 0.0, 0.0, 0.0, 0.0]
  alpha: [1.5707963267948966, 0.0, 1.5707963267948966, -1.5707963267948966, 1.5707963267948966, 0.0]
  d: [0.30, 0.0, 0.0, 0.50, 0.0, 0.15]
links:                    # uniform solid cylinders in the joint-i frame (body i)
  radius: [0.080, 0.065, 0.060, 0.055, 0.050, 0.045]
  length: [0.30, 0.55, 0.15, 0.50, 0.12, 0.15]
  axis: [z, x, z, z, z, z]
  centre:
    - [0.0, 0.0, 0.15]
    - [0.275, 0.0, 0.0]
    - [0.0, 0.0, 0.0]       # actuator housing on the joint axis
    - [0.0, 0.0, 0.25]
    - [0.0, 0.0, 0.0]       # housing
    - [0.0, 0.0, 0.075]
tool_offset: [0.0, 0.0, 0.15]   # tool frame at body 6's far end (Tz(d6))
arm_density: 2000.0       # kg/m^3 (43.3 kg in all; weight > buoyancy)
water_density: 1025.0     # kg/m^3
gravity: 9.81             # m/s^2
drag_coefficient: 1.1     # Cd, normal flow only
added_mass_coefficient: 1.0   # Cm
gauss_points: 4           # Gauss-Legendre points per link for the Morison strip integral
armature: [0.30, 0.30, 0.15, 0.03, 0.03, 0.02]     # kg m^2
torque_limit: [150.0, 200.0, 100.0, 30.0, 30.0, 15.0]   # N m
joint_limit: 3.141592653589793   # rad (angles wrapped)
friction:
  coulomb: [6.0, 8.0, 5.0, 2.0, 2.0, 1.0]         # Fc, N m
  static_ratio: 1.3                               # Fs = 1.3 Fc
  viscous: [8.0, 10.0, 6.0, 2.0, 2.0, 1.0]        # Fv, N m s/rad
  stribeck_velocity: 0.05                         # rad/s
  tanh_velocity: 0.02                             # rad/s
disturbance:              # d_i = A_i (sin(t + 0.5 (i - 1)) + 0.3 sin 5t)
  amplitude: [8.0, 10.0, 6.0, 2.0, 2.0, 1.0]      # N m
  phase_step: 0.5
  harmonic_ratio: 0.3
  harmonic_frequency: 5.0
nominal_scale: 0.8        # the controllers' model: masses, inertias and armature x 0.8
