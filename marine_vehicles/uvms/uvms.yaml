# Planar floating-base UVMS of seed 003 (Mahmoodi et al. 2020), Table 1 (README.md, "Parameters and their sources").
# Boxes: lx along the body's own x axis, ly along its y axis, lz out of the motion plane.
# The links lie along their body x axis (zero joint angles: the arm stretched along the base's x axis).
gravity: 9.81                 # m/s^2, along -y (vertical plane)
water_density: 1000.0         # kg/m^3 (Table 1)
drag_coefficient: 1.0         # Cd of every face (our choice: Table 1 and the text give none)
strips_per_face: 8            # strip-theory points per projected face
base:
  mass: 26.04                 # m0 (kg)
  lx: 0.2                     # Lx0, width along the base x axis (m)
  ly: 0.81                    # Ly0, length along the base y axis (m)
  lz: 0.42                    # Lz0, height out of the plane (m)
links:
  - {name: joint1, mass: 4.25, length: 0.25, width: 0.04, height: 0.12, com: 0.125,   # m1, L1, Lx1, Lz1, a1
     range: 1.5707963267948966}   # |theta1| <= pi/2 (ours): beyond it link 1 folds into the base's side face
  - {name: joint2, mass: 1.23, length: 0.25, width: 0.04, height: 0.12, com: 0.125,   # m2, L2, Lx2, Lz2, a2
     range: 2.8}                  # |theta2| <= 2.8 rad (ours): link 2 folds back onto link 1 at pi
joint1_offset: 0.1            # L0: joint 1 on the base's side face, 0.1 m from the base centre along x_b
thrusters:                    # ours: T1, T2 along x_b at y_b = +-R, T3 along y_b at the centre
  names: [thruster1, thruster2, thruster3]
  lever: 0.3                  # R (Table 1)
  max_thrust: 500.0           # N per thruster (our choice; scenario parameter)
max_joint_torque: 20.0        # N m per joint (our choice; scenario parameter)
