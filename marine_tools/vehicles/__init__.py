"""Registry entries, one module per vehicle (``VEHICLE``: a :class:`marine_tools.registry.VehicleSpec`)."""
