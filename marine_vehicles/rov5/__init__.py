"""Seed 004 fully actuated 5-DOF vehicle (SPEC 8.2): description, model (eq. (1)-(8)) and plant core."""
