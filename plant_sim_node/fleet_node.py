"""The plants of a fleet in one process on one clock (docs/FLEETS.md): ``plant_sim_node fleet_plants``.

    ros2 run plant_sim_node fleet_plants --plant auv1 fossen6 plant_sim_node/plant \\
        --plant auv2 fossen6 plant_sim_node/plant --ros-args --params-file fleet.yaml

Each ``--plant NAMESPACE VEHICLE EXECUTABLE`` is one :class:`~plant_sim_node.plant_node.PlantNode`, named and
parameterised as that executable's node under ``NAMESPACE`` (``/auv1/plant``: its section of the params file;
``--remap NAMESPACE FROM:=TO`` gives it a remap rule), with its own topics and diagnostics; they share one
executor and one :class:`~marine_msgs_py.lockstep.StepBarrier`, so in lock-step every plant publishes step k+1
only once every plant has integrated step k, and the first one publishes ``/clock``.  The fleet is lock-step
only.  Exit code: the first non-zero one of a plant (1 diverged, 3 lock-step timeout), 2 for invalid arguments
or parameters, else 0.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping, Sequence

from marine_msgs_py.errors import ParameterError
from marine_msgs_py.executables import missing_ros, split_arguments

__all__ = ["main", "run_fleet_plants"]


def run_fleet_plants(plants: Sequence[tuple[str, str, str]], ros_args: Sequence[str], *,
                     remaps: Mapping[str, Sequence[str]] | None = None) -> int:
    """Create the plants ``(namespace, vehicle, executable)`` (``remaps``: namespace -> its rules ``from:=to``),
    spin them until all are done (or one fails)."""
    import rclpy
    from rclpy.experimental import EventsExecutor

    from marine_msgs_py.lockstep import StepBarrier
    from marine_msgs_py.node_base import SPIN_SLICE_S, exit_code_of, log_cpu_time
    from marine_msgs_py.registry import get_vehicle
    from plant_sim_node.plant_node import PlantNode

    rclpy.init(args=["fleet_plants", "--ros-args", *ros_args])
    barrier = StepBarrier()
    nodes: list[PlantNode] = []

    def body() -> int:
        for namespace, vehicle, executable in plants:
            role, defaults = get_vehicle(vehicle).executable(executable)
            if role.role != "plant":
                msg = f"fleet_plants: {executable} is the {role.role} of {vehicle}, not its plant"
                raise ParameterError(msg)
            rules = [arg for rule in (remaps or {}).get(namespace, ()) for arg in ("-r", rule)]
            node = PlantNode("plant", vehicle=vehicle, defaults=defaults, namespace=namespace, barrier=barrier,
                             cli_args=["--ros-args", *rules] if rules else None)
            if node.mode != "lockstep":
                msg = f"fleet_plants: {node.get_fully_qualified_name()} is in mode {node.mode}: a fleet is lock-step"
                raise ParameterError(msg)
            nodes.append(node)
        executor = EventsExecutor()
        for node in nodes:
            executor.add_node(node)
        while rclpy.ok() and not all(n.done.done() for n in nodes):
            failed = [n for n in nodes if n.done.done() and n.done.result() != 0]
            if failed:
                return int(failed[0].done.result())
            executor.spin_once(timeout_sec=SPIN_SLICE_S)
        return next((int(n.done.result()) for n in nodes if n.done.done() and n.done.result() != 0), 0)

    try:
        code = exit_code_of(body)
    finally:
        if nodes:
            log_cpu_time(nodes[0].get_logger())
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


def main(argv: Sequence[str] | None = None) -> int:
    """Console-script entry point of ``plant_sim_node/fleet_plants``."""
    ours, ros_args = split_arguments(list(sys.argv[1:] if argv is None else argv))
    parser = argparse.ArgumentParser(
        prog="ros2 run plant_sim_node fleet_plants", description=__doc__.split("\n\n")[0],
        epilog="parameters: each plant's, in its section of the params file (/NAMESPACE/plant), are those of its "
               "vehicle's plant: ros2 run plant_sim_node plant --help --ros-args -p vehicle:=VEHICLE")
    parser.add_argument("--plant", nargs=3, action="append", default=[],
                        metavar=("NAMESPACE", "VEHICLE", "EXECUTABLE"), help="one plant of the fleet (repeat)")
    parser.add_argument("--remap", nargs=2, action="append", default=[], metavar=("NAMESPACE", "RULE"),
                        help="a remap rule FROM:=TO of the plant of NAMESPACE (repeat)")
    parser.add_argument("--version", action="store_true", help="print the version and exit")
    args = parser.parse_args(ours)
    if args.version:
        from marine_msgs_py.build_info import version_line
        print(version_line("plant_sim_node/fleet_plants"))
        return 0
    if not args.plant:
        parser.error("the fleet needs at least one --plant NAMESPACE VEHICLE EXECUTABLE")
    problem = missing_ros()
    if problem is not None:
        print(f"fleet_plants: {problem}", file=sys.stderr)
        return 2
    try:
        remaps: dict[str, list[str]] = {}
        for namespace, rule in args.remap:
            remaps.setdefault(namespace, []).append(rule)
        return run_fleet_plants([tuple(p) for p in args.plant], ros_args, remaps=remaps)
    except ParameterError as exc:
        print(f"fleet_plants: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
