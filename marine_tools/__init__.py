"""Tools above the node packages: scenario loading, in-process runs, evaluation, replay."""
