"""Speed figures of the UVMS stack (seed 003): plant step of both variants (goal: physical < 150 us),
hydrodynamics and ABA alone, controller and allocator steps, one GA cost evaluation, and optionally a
small GA campaign serially and on the campaign engine with N local workers (the speed-up ratio).

    nice -n 5 python bench/bench_uvms.py [--cost-horizon 10] [--campaign --workers 2]

The VM's speed drifts with load (SPEC 10): the script also prints numpy's ``a * 2.0 + a`` on five
floats as a yardstick, so compare ratios within one run.
"""

from __future__ import annotations

import argparse
import time
import timeit

import numpy as np
import pinocchio as pin

from allocator_node.uvms_allocation import UVMSAllocator, UVMSAllocatorConfig
from controller_nodes.uvms_laws import make_law
from marine_tools.campaign.tuning import engine_evaluator
from marine_tools.uvms_loop import load_scenario
from marine_tools.uvms_tuning import run_ga, serial_map, uvms_cost
from marine_vehicles.uvms.plant import UVMSPlant, UVMSPlantConfig


def _us(fn, number: int) -> float:
    """Best of 3 repeats, microseconds per call."""
    return min(timeit.repeat(fn, number=number, repeat=3)) / number * 1e6


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cost-horizon", type=float, default=10.0, help="horizon of the timed cost evaluation (s)")
    parser.add_argument("--campaign", action="store_true", help="also time a small GA with 1 and N workers")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    a = np.ones(5)
    print(f"yardstick numpy a * 2.0 + a (5 floats): {_us(lambda: a * 2.0 + a, 20000):.2f} us")
    q = np.array([0.1, 0.2, 0.5, 0.7, 0.5])
    v = np.array([0.3, -0.2, 0.4, -0.6, 0.8])
    for variant in ("replica", "physical"):
        plant = UVMSPlant(
            UVMSPlantConfig.from_parameters({"variant": variant, "control_period": 0.001, "integration_step": 0.001})
        )
        command = np.array([10.0, -10.0, 5.0, 1.0, -1.0])
        model = plant.params.model
        print(
            f"{variant:9} plant step (RK4, 1 substep): {_us(lambda p=plant, c=command: p.step(c), 2000):7.1f} us; "
            f"hydro {_us(lambda m=model: m.hydro_forces(q, v), 5000):6.1f} us; "
            f"ABA {_us(lambda m=model, c=command: pin.aba(m.model, m.data, q, v, c), 20000):5.1f} us"
        )
    state = {
        "position": q,
        "velocity": v,
        "reference_position": np.zeros(5),
        "reference_velocity": np.zeros(5),
        "reference_acceleration": np.zeros(5),
    }
    for method in ("msismc", "smc"):
        law = make_law(
            method, load_scenario(f"uvms_setpoint{'' if method == 'msismc' else '_smc'}").sections["controller"]
        )
        stamp = [0]

        def step(law=law, stamp=stamp) -> None:
            stamp[0] += 2_000_000
            law.step(stamp[0], **state)

        print(f"{method:9} controller step: {_us(step, 5000):7.1f} us")
    alloc = UVMSAllocator(UVMSAllocatorConfig.from_parameters({}))
    tau = np.array([100.0, 300.0, 20.0, 3.0, -1.0])
    print(f"allocation step: {_us(lambda: alloc.allocate(theta0=0.3, tau=tau), 5000):7.1f} us")
    for method, genes in (("msismc", [0.5] * 16), ("smc", [0.5] * 12)):
        scenario = "uvms_setpoint" if method == "msismc" else "uvms_setpoint_smc"
        uvms_cost(genes, method=method, scenario=scenario, horizon=0.01)  # load and cache the scenario
        t0 = time.perf_counter()
        cost = uvms_cost(genes, method=method, scenario=scenario, horizon=args.cost_horizon)
        wall = time.perf_counter() - t0
        steps = args.cost_horizon / 0.002
        print(
            f"{method:9} one cost evaluation ({args.cost_horizon:g} s horizon): {wall:6.2f} s "
            f"({wall / steps * 1e6:.0f} us per closed-loop step), J = {cost:.6g}"
        )
    if args.campaign:
        kwargs = dict(method="smc", scenario="uvms_setpoint_smc", population=8, generations=1, seed=3, horizon=2.0)
        t0 = time.perf_counter()
        serial = run_ga(**kwargs, evaluate=serial_map)
        with engine_evaluator(None, args.workers) as evaluate:   # cluster start-up not counted
            t1 = time.perf_counter()
            parallel = run_ga(**kwargs, evaluate=evaluate)
            t2 = time.perf_counter()
        assert serial.best_cost == parallel.best_cost
        print(
            f"GA campaign (8 x 1 generation, 2 s horizon, {serial.evaluations} evaluations): serial {t1 - t0:.1f} s, "
            f"engine with {args.workers} workers {t2 - t1:.1f} s, speed-up {(t1 - t0) / (t2 - t1):.2f}"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
