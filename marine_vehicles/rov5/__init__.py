"""Seed 004 fully actuated 5-DOF vehicle (README.md): description, model (eq. (1)-(8)) and plant core."""
