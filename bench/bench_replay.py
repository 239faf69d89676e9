"""Replay throughput: messages per second (inputs fed + outputs compared) of ``marine replay`` per node.

    python bench/bench_replay.py [BAG ...] [--repeat N]      # default: the golden xauv_case2 and rov5_ndob

Each figure is the best of N replays of one node from an already opened bag (CRC validation and
the MCAP scan are excluded; rclpy deserialization of the node's inputs and recorded outputs, node
construction, the callbacks and the field comparison are included).  Prints one line per node and
the total over all nodes.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))

from marine_bags import BagReader
from marine_tools.golden import BAGS_DIR
from marine_tools.replay import replay_node, replayable_nodes
from marine_tools.scenario import scenario_of_bag


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bags", nargs="*", type=Path,
                        default=[BAGS_DIR / "xauv_case2", BAGS_DIR / "rov5_ndob"])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args(argv)
    total_msgs, total_time = 0, 0.0
    for bag in args.bags:
        t0 = time.perf_counter()
        reader = BagReader(bag)
        opened = time.perf_counter() - t0
        print(f"{bag.name}: {reader.message_count} messages, opened + CRC-checked in {opened * 1e3:.0f} ms")
        for node in sorted(replayable_nodes(scenario_of_bag(reader))):
            best = None
            for _ in range(args.repeat):
                result = replay_node(reader, node)
                assert result.ok, result.summary()
                if best is None or result.wall_time < best.wall_time:
                    best = result
            assert best is not None
            rate = best.messages / best.wall_time
            total_msgs += best.messages
            total_time += best.wall_time
            print(f"  {node:<10} {best.messages:6d} msgs in {best.wall_time * 1e3:7.1f} ms = {rate:8.0f} msgs/s "
                  f"({best.wall_time / max(1, best.inputs_fed) * 1e6:6.1f} us per input)")
        reader.close()
    print(f"total: {total_msgs} msgs in {total_time:.2f} s = {total_msgs / total_time:.0f} msgs/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
