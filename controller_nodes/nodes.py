"""The executables of ``controller_nodes``: the generic role node and the vehicles' aliases.

``EXECUTABLES.<name>`` is the ``main`` of ``controller_nodes/<name>`` (the console-script targets of pyproject.toml;
:mod:`marine_msgs_py.executables`).
"""

from marine_msgs_py.executables import Executables

__all__ = ["EXECUTABLES"]

EXECUTABLES = Executables("controller_nodes")
