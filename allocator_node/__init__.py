"""X-rudder fin allocation: cores and node."""
