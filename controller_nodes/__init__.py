"""Controllers (sliding-mode laws and baselines) and disturbance observers: cores and nodes."""

from marine_msgs_py import accelerated

accelerated.install()   # first: the compiled build of accelerated.MODULES, when there is a valid one
