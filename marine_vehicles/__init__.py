"""Vehicle homes: one subpackage per vehicle with its description table, model and plant core.

``marine_vehicles.xauv`` (seed 002), ``marine_vehicles.rov5`` (seed 004), ``marine_vehicles.target5``
(seed 001), ``marine_vehicles.arm6`` (seed 000) and ``marine_vehicles.uvms`` (seed 003; these two are the
only homes that import Pinocchio) each hold their YAML
description, model (``model.py``) and plant core (``plant.py``); shared pieces live here: the
description-table readers (:mod:`~marine_vehicles.description`), the plants' sim clock
(:mod:`~marine_vehicles.sim_clock`) and the fixed-step integrator (:mod:`~marine_vehicles.integration`).
Everything here imports only ``marine_msgs_py`` (and numpy/scipy/pinocchio): the node packages stand
on it, the tools in ``marine_tools`` above them.  No rclpy.
"""

from marine_msgs_py import accelerated

accelerated.install()   # first: the compiled build of accelerated.MODULES, when there is a valid one
