"""Wall time of ``marine eval`` on a 300 s / 50 Hz Case 2-shaped bag (15000 steps, 12 topics).

    python bench/bench_eval.py [BAG] [--out DIR] [--repeat 3] [--steps 15000] [--plots] [--rclpy]

Without BAG it writes a synthetic bag first (``--out``, default a temporary directory) that stores the
shipped ``xauv_case2`` scenario: the Case 2 reference (x_d = 1.5 t, y_d = 20 sin(0.023562 t), z_d = 10 +
0.075 t) with the vehicle offset from it, and every topic the XAUV run records at each step (``/clock``,
``odom``, ``reference``, ``reference/acceleration``, ``guidance/command``, ``guidance/command_rate``,
``disturbance/estimate``, ``disturbance/kinematic_estimate``, ``disturbance/truth``, ``wrench/command``,
``actuators/command``, ``actuators/applied``).  Prints the wall time of
:func:`marine_tools.evaluate.evaluate_bag` (bag open + CRC validation + decoding through the scenario's
channels + the vehicle's evaluation and the channel metrics), messages/s, the share of opening the bag,
and, with ``--rclpy``, what rclpy deserialization of the same topics alone would cost.
"""

from __future__ import annotations

import argparse
import math
import statistics
import tempfile
import time
from pathlib import Path

from marine_bags import BagReader, BagWriter
from marine_msgs_py import topics as T
from marine_msgs_py.conversions import (
    joint_state_from_values,
    odometry_from_state5,
    reference_messages_from_ned,
    time_from_ns,
    twist_stamped_from_frd,
    vector3_stamped_from_values,
    wrench_stamped_from_frd,
)
from marine_tools.evaluate import evaluate_bag, write_plots
from marine_tools.scenario import find_scenario

CASE2 = "xauv_case2"
NEEDED = (T.ODOM, T.REFERENCE, T.ACTUATORS_APPLIED, T.ACTUATORS_COMMAND, T.WRENCH_COMMAND, T.DISTURBANCE_TRUTH,
          T.DISTURBANCE_ESTIMATE)


def write_case2_bag(path: Path, *, steps: int = 15000, period: float = 0.02) -> int:
    """Write the synthetic bag; return the number of messages."""
    from rclpy.serialization import serialize_message
    from rosgraph_msgs.msg import Clock

    names = ["fin1", "fin2", "fin3", "fin4", "propeller"]
    w = 0.023562
    text = Path(find_scenario(CASE2)).read_text()
    with BagWriter(path, scenario_text=text,
                   custom_data={"marine.scenario_name": CASE2, "marine.vehicle": "xauv"}) as bag:
        for topic in (T.CLOCK, T.ODOM, T.REFERENCE, T.REFERENCE_ACCELERATION, T.GUIDANCE_COMMAND,
                      T.GUIDANCE_COMMAND_RATE, T.DISTURBANCE_ESTIMATE, T.DISTURBANCE_KINEMATIC_ESTIMATE,
                      T.DISTURBANCE_TRUTH, T.WRENCH_COMMAND, T.ACTUATORS_COMMAND, T.ACTUATORS_APPLIED):
            bag.add_topic(topic, T.TOPIC_TYPES[topic])
        for k in range(steps):
            t = k * period
            ns = k * int(round(period * 1e9))
            eta = (1.5 * t, 20.0 * math.sin(w * t), 10.0 + 0.075 * t, 0.0, 0.0)
            eta_dot = (1.5, 20.0 * w * math.cos(w * t), 0.075, 0.0, 0.0)
            eta_ddot = (0.0, -20.0 * w * w * math.sin(w * t), 0.0, 0.0, 0.0)
            ref, acc = reference_messages_from_ned(ns, eta, eta_dot, eta_ddot)
            psi = math.atan2(eta_dot[1], eta_dot[0])
            state = (eta[0] + 0.01 * math.sin(0.1 * t), eta[1] + 0.02, eta[2] - 0.01, 0.01, psi,
                     1.5, 0.0, 0.0, 0.0, 0.0)
            fins = tuple(0.1 * math.sin(0.05 * t + i) for i in range(4))
            thrust = 3.0 + 0.5 * math.sin(0.3 * t)
            clock = Clock()
            clock.clock = time_from_ns(ns)
            d = (0.3 * math.sin(0.3 * t), 0.1, 0.2, 0.0, 0.05 * math.cos(0.2 * t), 0.04)
            msgs = {
                T.CLOCK: clock,
                T.ODOM: odometry_from_state5(ns, state),
                T.REFERENCE: ref,
                T.REFERENCE_ACCELERATION: acc,
                T.GUIDANCE_COMMAND: twist_stamped_from_frd(ns, (1.5, 0.0, 0.0), (0.0, 0.01, 0.02)),
                T.GUIDANCE_COMMAND_RATE: twist_stamped_from_frd(ns, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
                T.DISTURBANCE_ESTIMATE: wrench_stamped_from_frd(ns, d[0:3], d[3:6]),
                T.DISTURBANCE_KINEMATIC_ESTIMATE: vector3_stamped_from_values(ns, (0.0, 0.0, 0.0)),
                T.DISTURBANCE_TRUTH: wrench_stamped_from_frd(ns, d[0:3], d[3:6]),
                T.WRENCH_COMMAND: wrench_stamped_from_frd(ns, (thrust, 0.0, 0.0), (0.0, 0.1, 0.2)),
                T.ACTUATORS_COMMAND: joint_state_from_values(ns, names, positions=(*fins, 0.0),
                                                             efforts=(0.0, 0.0, 0.0, 0.0, thrust)),
                T.ACTUATORS_APPLIED: joint_state_from_values(ns, names, positions=(*fins, 0.0),
                                                             velocities=(0.0,) * 5,
                                                             efforts=(0.0, 0.0, 0.0, 0.0, thrust)),
            }
            for topic, msg in msgs.items():
                bag.write(topic, serialize_message(msg), ns)
        return bag.message_count


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bag", nargs="?", help="bag to evaluate (default: write the synthetic one)")
    parser.add_argument("--out", help="where to write the synthetic bag (default: a temporary directory)")
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--steps", type=int, default=15000, help="steps of the synthetic bag (15000: 300 s at 50 Hz)")
    parser.add_argument("--plots", action="store_true", help="also time the PNG plots")
    parser.add_argument("--rclpy", action="store_true", help="also time rclpy deserialization of the needed topics")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        if args.bag:
            bag = Path(args.bag)
        else:
            bag = Path(args.out) if args.out else Path(tmp) / "case2_synthetic"
            t0 = time.perf_counter()
            n = write_case2_bag(bag, steps=args.steps)
            print(f"wrote {bag}: {n} messages in {time.perf_counter() - t0:.1f} s")
        with BagReader(bag) as reader:
            total = reader.message_count
            counts = reader.counts()
        needed = sum(n for topic, n in counts.items() if topic.lstrip("/") in NEEDED)
        import os

        load = os.getloadavg()[0]
        walls, cpus = [], []
        for _ in range(args.repeat):
            t0, c0 = time.perf_counter(), time.process_time()
            res = evaluate_bag(bag)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
        wall = statistics.median(walls)
        samples = len(res.evaluation.t)
        print(f"evaluate_bag (as marine eval without its plots): median wall {wall:.3f} s (min {min(walls):.3f}, "
              f"max {max(walls):.3f}), CPU {statistics.median(cpus):.3f} s over {args.repeat}; "
              f"{total / wall:,.0f} bag msgs/s; {samples} samples")
        print(f"  bag: {total} messages, {needed} on the topics evaluation reads; load average {load:.1f} "
              f"on {os.cpu_count()} CPUs at the start")
        t0 = time.perf_counter()
        with BagReader(bag) as reader:
            t_open = time.perf_counter() - t0
            t0 = time.perf_counter()
            for topic in NEEDED:
                if topic in reader.topics or "/" + topic in reader.topics:
                    reader.columns(topic)
            t_cols = time.perf_counter() - t0
            print(f"  of which: open + CRC validation {t_open:.3f} s, columns() of {len(NEEDED)} topics {t_cols:.3f} s")
            if args.rclpy:
                t0 = time.perf_counter()
                m = sum(1 for _ in reader.deserialized([t for t in NEEDED if t in reader.topics]))
                dt = time.perf_counter() - t0
                print(f"  rclpy deserialization of the same {m} messages: {dt:.2f} s ({dt / m * 1e6:.0f} us/msg)")
        if args.plots:
            t0 = time.perf_counter()
            files = write_plots(res, Path(tmp) / "plots")
            print(f"  plots: {len(files)} PNG in {time.perf_counter() - t0:.2f} s")


if __name__ == "__main__":
    main()
