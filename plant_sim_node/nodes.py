"""The executables of ``plant_sim_node``: the generic role node and the vehicles' aliases.

``EXECUTABLES.<name>`` is the ``main`` of ``plant_sim_node/<name>`` (the console-script targets of pyproject.toml;
:mod:`marine_msgs_py.executables`).
"""

from marine_msgs_py.executables import Executables

__all__ = ["EXECUTABLES"]

EXECUTABLES = Executables("plant_sim_node")
