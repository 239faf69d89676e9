"""LOS guidance and reference generators: cores and nodes."""

from marine_msgs_py import accelerated

accelerated.install()   # before the XAUV cores import: their compiled build, when there is a valid one
