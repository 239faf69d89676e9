"""X-rudder fin allocation: cores and node."""

from marine_msgs_py import accelerated

accelerated.install()   # first: the compiled build of accelerated.MODULES, when there is a valid one
