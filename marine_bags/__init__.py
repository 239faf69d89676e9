"""Bag tooling: the recorder node, MCAP writing with crash safety, reading and recovery.

``BagWriter`` writes rosbag2 MCAP directories (CRC'd 64-256 KiB chunks), ``BagReader`` is the
one reader of the project (validates CRCs, deserializes to rclpy messages), ``check_bag`` and
``recover_bag`` back ``marine bag recover BAG_DIR`` (``marine bag check``).  See docs/BAGS.md.
The recorder node lives in ``marine_bags.recorder_node`` (imports rclpy's node machinery).
"""

from marine_bags.errors import BagError
from marine_bags.mcap_scan import CheckReport, check_bag
from marine_bags.reader import BagMessage, BagReader, stamp_ns
from marine_bags.recover import recover_bag
from marine_bags.writer import BagWriter, install_stop_handlers

__all__ = [
    "BagError", "BagMessage", "BagReader", "BagWriter", "CheckReport", "check_bag", "install_stop_handlers",
    "recover_bag", "stamp_ns",
]
