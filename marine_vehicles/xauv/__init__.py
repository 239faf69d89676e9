"""Seed 002 XAUV (REMUS 100 of SPEC 8.1): description, model (eq. (7)-(10)) and plant core."""
