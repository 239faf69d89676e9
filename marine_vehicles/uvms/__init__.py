"""Planar floating-base vehicle-manipulator system of seed 003 (README.md): description, Pinocchio model,
plant core, reference, the wiring of its nodes, its evaluation, report and GA tuning.  Pinocchio is
imported only by the model (and in ``marine_vehicles/arm6``)."""
