"""Bag tooling: the recorder node, MCAP writing with crash safety, reading and recovery."""
