"""Vehicle homes: one sub-package per vehicle with its description, model and plant core."""
