"""The seed papers' published figures (SPEC 9), as data, in one place.

Every report that puts our figures beside the paper's reads them from here
(``marine_tools.eval_cli``, ``marine_tools.rov5_report``).  Channel names: seed 002 ``x_e``,
``y_e``, ``z_e`` (Serret-Frenet position errors, m); seed 004 ``x``, ``y``, ``z``, ``theta``, ``psi``
(Table 1 rows e1,1 .. e1,5 of e = eta - eta_r).
"""

from __future__ import annotations

from collections.abc import Mapping

__all__ = [
    "SEED002_CASE_WINDOWS", "SEED002_METHODS", "SEED002_TABLE6", "SEED002_TABLE8", "SEED004_CHANNELS",
    "SEED004_METHODS", "SEED004_TABLE1", "SEED004_TIME_MS", "SEED002_CHANNELS",
]

SEED002_CHANNELS: tuple[str, ...] = ("x_e", "y_e", "z_e")
SEED004_CHANNELS: tuple[str, ...] = ("x", "y", "z", "theta", "psi")

#: Steady-state windows (s) of seed 002's tables: Table 6 (Case 1) and Table 8 (Case 2).
SEED002_CASE_WINDOWS: Mapping[str, tuple[float, float]] = {
    "1.1": (40.0, 150.0), "1.2": (40.0, 150.0), "1.3": (40.0, 150.0), "1.4": (40.0, 150.0),
    "2": (50.0, 300.0),
}

#: Seed 002 Table 6 (Case 1, 40-150 s): case -> (metric, channel) -> value.
SEED002_TABLE6: Mapping[str, Mapping[tuple[str, str], float]] = {
    "1.1": {("MAE", "x_e"): 0.0018, ("VAR", "x_e"): 3.7462e-6, ("MAE", "y_e"): 0.0212, ("VAR", "y_e"): 1e-4,
            ("MAE", "z_e"): 0.0085, ("VAR", "z_e"): 3.1243e-5},
    "1.2": {("MAE", "x_e"): 0.0025, ("VAR", "x_e"): 7.6557e-6, ("MAE", "y_e"): 0.0492, ("VAR", "y_e"): 3e-4,
            ("MAE", "z_e"): 0.0195, ("VAR", "z_e"): 8.5429e-5},
    "1.3": {("MAE", "x_e"): 0.0012, ("VAR", "x_e"): 1.9200e-6, ("MAE", "y_e"): 0.0061, ("VAR", "y_e"): 3.9061e-5,
            ("MAE", "z_e"): 0.0070, ("VAR", "z_e"): 1.9558e-5},
    "1.4": {("MAE", "x_e"): 0.2502, ("VAR", "x_e"): 6.2452e-5, ("MAE", "y_e"): 0.0086, ("VAR", "y_e"): 7.6014e-5,
            ("MAE", "z_e"): 0.0064, ("VAR", "z_e"): 1.5026e-5},
}

#: Seed 002 Case 2 methods (Table 8 columns).
SEED002_METHODS: tuple[str, ...] = ("proposed", "LOS+ISMC", "LOS+FPID", "LOS+backstepping")

#: Seed 002 Table 8 (Case 2, 50-300 s): method -> (metric, channel) -> value.
SEED002_TABLE8: Mapping[str, Mapping[tuple[str, str], float]] = {
    "proposed": {("MAE", "x_e"): 0.0017, ("VAR", "x_e"): 7.1582e-6, ("MAE", "y_e"): 0.0034,
                 ("VAR", "y_e"): 1.0279e-5, ("MAE", "z_e"): 0.0014, ("VAR", "z_e"): 7.9887e-7},
    "LOS+ISMC": {("MAE", "x_e"): 0.0021, ("VAR", "x_e"): 3.9549e-5, ("MAE", "y_e"): 0.0035,
                 ("VAR", "y_e"): 3.1699e-5, ("MAE", "z_e"): 0.0031, ("VAR", "z_e"): 1.3651e-5},
    "LOS+FPID": {("MAE", "x_e"): 0.2725, ("VAR", "x_e"): 0.0010, ("MAE", "y_e"): 0.1655,
                 ("VAR", "y_e"): 0.0168, ("MAE", "z_e"): 0.0379, ("VAR", "z_e"): 0.0014},
    "LOS+backstepping": {("MAE", "x_e"): 0.0020, ("VAR", "x_e"): 2.6512e-5, ("MAE", "y_e"): 0.0254,
                         ("VAR", "y_e"): 0.0009, ("MAE", "z_e"): 0.0316, ("VAR", "z_e"): 0.0014},
}

#: Seed 004 Table 1 columns.
SEED004_METHODS: tuple[str, ...] = ("SMC", "BFTSMC", "AFSMC", "NDOB-BFTSMC")

#: Seed 004 Table 1: metric -> method -> (e1,1 .. e1,5) = (x, y, z, theta, psi).
SEED004_TABLE1: Mapping[str, Mapping[str, tuple[float, ...]]] = {
    "IAE": {
        "SMC": (6.17896, 0.08343, 61.87908, 0.24909, 0.46998),
        "BFTSMC": (1.81943, 0.42633, 15.16351, 3.76569, 3.98120),
        "AFSMC": (47.15735, 19.68233, 121.03432, 15.34152, 11.85191),
        "NDOB-BFTSMC": (0.54927, 0.10454, 7.2905, 0.68086, 0.71812),
    },
    "ISE": {
        "SMC": (0.35888, 0.00003, 16.81229, 0.00140, 0.00338),
        "BFTSMC": (0.02260, 0.00035, 5.27161, 0.17486, 0.19674),
        "AFSMC": (4.52796, 0.81758, 31.73684, 0.76993, 0.57654),
        "NDOB-BFTSMC": (0.00641, 0.00003, 2.59959, 0.04092, 0.04398),
    },
    "RMSE": {
        "SMC": (0.02389, 0.00022, 0.16349, 0.00149, 0.00232),
        "BFTSMC": (0.00599, 0.00075, 0.09155, 0.01667, 0.01769),
        "AFSMC": (0.08484, 0.03605, 0.22462, 0.03499, 0.03028),
        "NDOB-BFTSMC": (0.00319, 0.00022, 0.06429, 0.00807, 0.00836),
    },
}

#: Seed 004 "computational time" (ms, the paper's machine, unit base not stated).
SEED004_TIME_MS: Mapping[str, float] = {"SMC": 45.74, "BFTSMC": 43.15, "AFSMC": 129.37, "NDOB-BFTSMC": 48.29}
