"""Controllers (sliding-mode laws and baselines) and disturbance observers: cores and nodes."""
