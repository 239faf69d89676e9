"""Ground floor of the project: frames, conversions, topic names, QoS, vehicle descriptions,
shared math, the role contract, the vehicle registry and the lock-step protocol.

Nothing in this package imports another package of the project.  Modules that need rclpy
(``qos``, ``node_base``) are imported explicitly by nodes; the algorithm modules never touch it.
"""

from marine_msgs_py.errors import MarineError, MessageRejected, ParameterError

__all__ = ["MarineError", "MessageRejected", "ParameterError"]
