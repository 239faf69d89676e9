"""The executables of ``guidance_node``: the generic role nodes and the vehicles' aliases (:mod:`marine_msgs_py.executables`)."""

from marine_msgs_py.executables import Executables

__all__ = ["EXECUTABLES"]

#: ``EXECUTABLES.<name>`` is the ``main`` of ``guidance_node/<name>`` (the console-script targets of pyproject.toml).
EXECUTABLES = Executables("guidance_node")
