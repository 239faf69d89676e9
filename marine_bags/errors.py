"""The one error class of ``marine_bags``."""

from __future__ import annotations

from marine_msgs_py.errors import MarineError

__all__ = ["BagError"]


class BagError(MarineError):
    """A bag cannot be written, read, checked or recovered.

    The message names the file and what is wrong with it (truncated, CRC mismatch, missing
    ``metadata.yaml``, unknown message type, ...).
    """
