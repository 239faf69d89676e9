"""Allocation cores (X-rudder fins, UVMS thrusters and joints) and the generic allocator node's executables."""
