"""The executables of ``controller_nodes``: the generic role nodes and the vehicles' aliases (:mod:`marine_msgs_py.executables`)."""

from marine_msgs_py.executables import Executables

__all__ = ["EXECUTABLES"]

#: ``EXECUTABLES.<name>`` is the ``main`` of ``controller_nodes/<name>`` (the console-script targets of pyproject.toml).
EXECUTABLES = Executables("controller_nodes")
