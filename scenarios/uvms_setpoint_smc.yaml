# Seed 003 section 5.2 (SPEC 8.5): set point from (theta0, theta1, theta2, x, y) = (pi/6, pi/4, pi/6, 0.05, 0.05)
# to [0, 0, 0, 3, 3] (paper order) on the physical plant, 15 % model mismatch, disturbance, limits.
scenario:
  ros__parameters:
    name: uvms_setpoint_smc
    description: "SMC baseline set point (GA-tuned gains, same budget as MS-ISMC)"
    executables: []
plant:
  ros__parameters:
    variant: physical
    control_period: 0.002
    integration_step: 0.002
    duration: 10.0
    initial_position: [0.5235987755982988, 0.7853981633974483, 0.5235987755982988, 0.05, 0.05]
    initial_velocity: [0.0, 0.0, 0.0, 0.0, 0.0]
    max_thrust: 500.0
    max_joint_torque: 20.0
    disturbance: {amplitude: 0.5, frequency: 0.15707963267948966, delay: 20.0}
guidance:
  ros__parameters:
    offset: [0.0, 0.0, 0.0, 3.0, 3.0]
    sin_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
    cos_amplitude: [0.0, 0.0, 0.0, 0.0, 0.0]
controller:
  ros__parameters:
    method: smc
    variant: physical
    nominal_scale: 0.85
    control_period: 0.002
    smc:
      lambda: [5.0, 5.0, 5.0, 5.0, 5.0]
      k: [5.0, 5.0, 5.0, 5.0, 5.0]
      phi: [0.05, 0.05, 0.05, 0.05, 0.05]
allocator:
  ros__parameters:
    max_thrust: 500.0
    max_joint_torque: 20.0
