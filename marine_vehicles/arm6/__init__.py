"""The 6-DOF underwater manipulator of seed 000 as README.md defines it (Pinocchio lives only here).

* :mod:`.description`: the validated parameter table of ``arm6.yaml`` (DH table, cylinders, fluid,
  friction, disturbance, limits);
* :mod:`.model`: the Pinocchio models built in code (true and nominal), Morison drag at 4 Gauss
  points per link, the exact anisotropic added mass and the fast augmented-inertia variant;
* :mod:`.plant`: the plant core, ``derivative(t, x, u, params)`` stepped by fixed-step RK4;
* :mod:`.urdf`: a URDF export of the same model for RViz / Foxglove users.
"""
