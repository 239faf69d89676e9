"""The vehicles: one folder each, holding everything specific to that vehicle.

``marine_vehicles/<name>/`` holds its description table and model, its plant core, the topics it adds,
the wiring of its nodes (``roles.py``: which law, observer, guidance and allocation each role runs), its
evaluation and paper tables, its report, its documentation (``README.md``) and its registry entry
(``vehicle.py``, found by :mod:`marine_msgs_py.registry` without any list to edit).  Shared pieces live
below it: the role cores in the role packages (``controller_nodes``, ``guidance_node``,
``allocator_node``, ``plant_sim_node``), the conventions and converters in ``marine_msgs_py``, the tools
in ``marine_tools``.  No rclpy here.
"""
