"""LOS guidance and reference generators: cores and nodes."""
