"""Seed 002 XAUV (the REMUS 100 of Prestero 2001): description, model (eq. (7)-(10)), plant, roles, evaluation
(README.md)."""
