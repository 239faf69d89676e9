"""The executables of ``allocator_node``: the generic role node and the vehicles' aliases.

``EXECUTABLES.<name>`` is the ``main`` of ``allocator_node/<name>`` (the console-script targets of pyproject.toml;
:mod:`marine_msgs_py.executables`).
"""

from marine_msgs_py.executables import Executables

__all__ = ["EXECUTABLES"]

EXECUTABLES = Executables("allocator_node")
