"""Seed 001 (Guo et al. 2022): the underactuated 5-DOF target-tracking vehicle and its target.

The nominal model is the seed 004 vehicle's (README.md), imported from ``marine_vehicles.rov5.model``;
this home adds what seed 001 changes: no sway actuator, +-6000 N (N m), the model uncertainty of
eq. (47), the disturbance of eq. (46) (``plant``) and the target of eq. (45) (``target``).
"""
