"""X-rudder fin allocation: cores and node."""

from marine_msgs_py import accelerated

accelerated.install()   # before the fin allocation imports: its compiled build, when there is a valid one
