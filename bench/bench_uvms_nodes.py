"""Speed figures of the UVMS nodes and their in-process chain (seed 003; prints figures, not a test).

* in process: wall microseconds per control step of ``marine_tools.uvms_loop.run_loop`` (the GA's cost
  evaluation, ``record=False``) for the MS-ISMC and SMC set points, and of the plant step alone;
* ``--lockstep``: the lock-step run of ``uvms_setpoint`` with the launcher (plant, reference, controller,
  allocator, recorder as processes): the plant's own "ms per step" line (step 0 to the last step,
  process start-up excluded);
* ``--ab REV``: the in-process figures of this tree against git revision REV's, interleaved in pairs
  (``bench/ab.py``; REV's loop is its own, so the ratio is the price of the chain and the messages).

    nice -n 5 python bench/bench_uvms_nodes.py [--horizon 2] [--lockstep --duration 1] [--ab ef4ef2f --pairs 3]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import tempfile
import time
from pathlib import Path


def in_process(horizon: float) -> dict[str, float]:
    """Microseconds per step of the cost evaluation (both laws) and of the physical plant step."""
    import numpy as np

    from marine_tools.uvms_loop import load_scenario, run_loop
    from marine_vehicles.uvms.plant import UVMSPlant, UVMSPlantConfig

    out = {}
    for name in ("uvms_setpoint", "uvms_setpoint_smc"):
        scenario = load_scenario(name)
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            run_loop(scenario, duration=horizon, record=False)
            best = min(best, time.perf_counter() - start)
        steps = horizon / float(scenario.sections["plant"]["control_period"])
        out[f"{name} loop us/step"] = 1e6 * best / steps
    plant = UVMSPlant(UVMSPlantConfig.from_parameters({"control_period": 0.002, "integration_step": 0.002}))
    command = np.array([10.0, -10.0, 5.0, 1.0, -1.0])
    start = time.perf_counter()
    for _ in range(2000):
        plant.step(command)
    out["physical plant step us"] = 1e6 * (time.perf_counter() - start) / 2000
    return out


def lockstep(duration: float) -> dict[str, float]:
    """The plant's lock-step ms per step of ``uvms_setpoint`` over ``duration`` sim seconds (with recorder)."""
    from marine_tools.launcher import run_scenario

    with tempfile.TemporaryDirectory() as tmp:
        result = run_scenario("uvms_setpoint", bag_dir=Path(tmp) / "bag", overrides={"plant": {"duration": duration}},
                              domain_id=int(os.environ.get("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))),
                              log_dir=Path(tmp) / "logs", progress=False)
        if result.returncode != 0:
            raise SystemExit(f"lock-step run failed: {result.failures}")
        log = (Path(tmp) / "logs" / "plant_sim_node__uvms_plant.log").read_text()
    found = re.search(r"([0-9.]+) ms per step", log)
    if found is None:
        raise SystemExit("the plant log has no 'ms per step' line")
    return {"lockstep ms/step": float(found.group(1)), "lockstep wall s (with start-up)": result.wall_time}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--horizon", type=float, default=2.0, help="sim seconds of each in-process run")
    parser.add_argument("--lockstep", action="store_true", help="also time a lock-step run with the launcher")
    parser.add_argument("--duration", type=float, default=1.0, help="sim seconds of the lock-step run")
    parser.add_argument("--ab", default="", help="git revision to compare the in-process figures against")
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--json", action="store_true", help="print the in-process figures as one JSON line")
    args = parser.parse_args()
    if args.json:
        print(json.dumps(in_process(args.horizon)))
        return
    if args.ab:
        from ab import interleaved, print_pairs

        pairs = interleaved(Path(__file__), ["--horizon", str(args.horizon)], baseline=args.ab, pairs=args.pairs)
        print_pairs("UVMS in-process (us per step)", pairs, args.ab)
    else:
        for key, value in in_process(args.horizon).items():
            print(f"{key:40s} {value:10.1f}")
    if args.lockstep:
        for key, value in lockstep(args.duration).items():
            print(f"{key:40s} {value:10.3f}")


if __name__ == "__main__":
    main()
