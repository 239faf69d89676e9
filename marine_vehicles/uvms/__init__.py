"""Planar floating-base vehicle-manipulator system of seed 003 (SPEC 8.5): description, Pinocchio
model, plant core.  Pinocchio is imported only here (and in ``marine_vehicles/arm6``)."""
