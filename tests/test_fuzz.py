"""Property-based fuzzing of every core (hypothesis, derandomized, bounded examples; no rclpy).

For each core: finite inputs of plausible size give finite outputs within the actuator bounds (or a
MessageRejected, e.g. the pitch singularity of seed 004's J), and garbage (NaN, Inf, huge values,
wrong lengths, wrong types) never raises anything but MessageRejected / ParameterError.  The number
of calls made per core is counted in :data:`CALLS` (docs/FAULTS.md quotes it).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from allocator_node.x_rudder import XRudderAllocator, XRudderAllocatorConfig
from controller_nodes.ftedo import FTEDO, FTEDOConfig
from controller_nodes.ndo import NDO, NDOConfig
from controller_nodes.tracking_laws import controller_config, make_controller
from guidance_node.ftlos import FTLOSGuidance, FTLOSGuidanceConfig
from guidance_node.path_reference import PathReference, PathReferenceConfig
from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_vehicles.rov5.model import ROV5Model, load_rov5_description
from marine_vehicles.rov5.plant import ROV5Plant, ROV5PlantConfig
from marine_vehicles.xauv.description import load_xauv_description
from marine_vehicles.xauv.model import XAUVModel
from marine_vehicles.xauv.plant import XAUVPlant, XAUVPlantConfig
from marine_vehicles.xauv.roles import LAWS, law_spec

FUZZ = settings(derandomize=True, max_examples=60, deadline=None, database=None,
                suppress_health_check=[HealthCheck.too_slow])
DT = 20_000_000
CALLS: dict[str, int] = {}

#: The models the cores are built against (the shipped description tables), as their nodes build them.
XAUV_MODEL = XAUVModel(load_xauv_description())
ROV5_MODEL = ROV5Model(load_rov5_description())

finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)
small = st.floats(min_value=-2.0, max_value=2.0, allow_nan=False, allow_infinity=False)
scalar_garbage = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(min_value=-10**30, max_value=10**30),
    st.just(float("nan")), st.just(float("inf")), st.just(1e308), st.text(max_size=3), st.none(), st.booleans(),
)


def garbage_vector(size: int) -> st.SearchStrategy[Any]:
    """Right-size vectors with garbage elements, wrong sizes, and things that are not vectors."""
    return st.one_of(
        st.lists(scalar_garbage, min_size=size, max_size=size),
        st.lists(finite, max_size=2 * size + 2).filter(lambda v: len(v) != size),
        scalar_garbage,
        st.dictionaries(st.text(max_size=2), finite, max_size=3),
    )


def vector(size: int, elements: st.SearchStrategy[float] = small) -> st.SearchStrategy[list[float]]:
    return st.lists(elements, min_size=size, max_size=size)


def state10() -> st.SearchStrategy[list[float]]:
    """A plausible 5-DOF state [x y z theta psi u v w q r] (pitch away from +-90 deg)."""
    return st.tuples(vector(3, st.floats(-50, 50)), vector(2, st.floats(-1.2, 1.2)),
                     st.floats(0.0, 2.5), vector(4, st.floats(-0.5, 0.5))).map(
        lambda t: [*t[0], *t[1], t[2], *t[3]])


def expect_validation(call: Callable[[], Any], name: str) -> Any:
    """Run ``call``; only MessageRejected / ParameterError may escape (anything else fails the test)."""
    CALLS[name] = CALLS.get(name, 0) + 1
    try:
        return call()
    except (MessageRejected, ParameterError):
        return None


def all_finite(values: Any) -> bool:
    return all(math.isfinite(v) for v in values)


# --- plants ------------------------------------------------------------------------------------

def test_xauv_plant_fuzz():
    plant_config = XAUVPlantConfig.from_parameters({"duration": 1e6})
    limits = plant_config.description

    @FUZZ
    @given(st.lists(st.tuples(vector(4, finite), finite), min_size=1, max_size=4))
    def finite_inputs(commands):
        plant = XAUVPlant(plant_config)
        for fins, thrust in commands:
            expect_validation(lambda: plant.step(fins, thrust), "XAUVPlant")
            assert all_finite(plant.state)
            assert all(abs(f) <= limits.fins.max_angle + 1e-12 for f in plant.fins)
            assert abs(plant.thrust) <= limits.max_thrust

    @FUZZ
    @given(garbage_vector(4), scalar_garbage)
    def garbage(fins, thrust):
        plant = XAUVPlant(plant_config)
        before = plant.state
        if expect_validation(lambda: plant.step(fins, thrust) or True, "XAUVPlant") is None:
            assert plant.state == before
        assert all_finite(plant.state)

    finite_inputs()
    garbage()


#: A finite |X| |Y| |Z| |M| |N| limit (N, N m) for the seed 004 plant and controller: the shipped
#: scenarios have none (0 = no limit), which would make the wrench bound below vacuous.
MAX_WRENCH = (400.0, 400.0, 400.0, 150.0, 150.0)


def test_rov5_plant_fuzz():
    config = ROV5PlantConfig.from_parameters({"max_wrench": list(MAX_WRENCH)})
    assert config.max_wrench == MAX_WRENCH                     # finite: the bound below means something
    saturated = []

    @FUZZ
    @given(st.one_of(vector(5, finite), garbage_vector(5)))
    def inputs(wrench):
        plant = ROV5Plant(config)
        before = plant.state
        if expect_validation(lambda: plant.step(wrench) or True, "ROV5Plant") is None:
            assert plant.state == before
        assert all_finite(plant.state)
        assert all(abs(a) <= m for a, m in zip(plant.applied_wrench, MAX_WRENCH, strict=True))
        saturated.append(any(abs(a) == m for a, m in zip(plant.applied_wrench, MAX_WRENCH, strict=True)))

    inputs()
    assert any(saturated)                                      # some examples did hit the limit


# --- allocator, guidance, observers -----------------------------------------------------------

@pytest.mark.parametrize("method", ["optimal", "pseudo_inverse"])
def test_allocator_fuzz(method):
    config = XRudderAllocatorConfig.from_parameters({"method": method}, XAUV_MODEL)
    max_angle = config.model.max_fin_angle

    @FUZZ
    @given(st.lists(st.tuples(finite, finite, st.floats(-3, 3), st.floats(0, 1e3)), min_size=1, max_size=4))
    def finite_inputs(calls):
        allocator = XRudderAllocator(config)
        for k, (tq, tr, u, e) in enumerate(calls):
            result = expect_validation(lambda: allocator.allocate((k + 1) * DT, tq, tr, u, e),
                                       f"XRudderAllocator[{method}]")
            assert result is not None
            assert all_finite(result.fins) and all(abs(f) <= max_angle + 1e-9 for f in result.fins)

    @FUZZ
    @given(scalar_garbage, scalar_garbage, scalar_garbage, scalar_garbage, scalar_garbage)
    def garbage(stamp, tq, tr, u, e):
        allocator = XRudderAllocator(config)
        result = expect_validation(lambda: allocator.allocate(stamp, tq, tr, u, e), f"XRudderAllocator[{method}]")
        if result is not None:
            assert all_finite(result.fins) and all(abs(f) <= max_angle + 1e-9 for f in result.fins)

    finite_inputs()
    garbage()


def test_guidance_fuzz():
    reference = PathReference(PathReferenceConfig.from_parameters({}))
    config = FTLOSGuidanceConfig.from_parameters({})

    @FUZZ
    @given(st.lists(st.tuples(state10(), small, small), min_size=1, max_size=3))
    def finite_inputs(steps):
        guidance = FTLOSGuidance(config)
        for k, (state, da, db) in enumerate(steps):
            out = expect_validation(
                lambda: guidance.step((k + 1) * DT, state, reference.sample((k + 1) * 0.02), da, db), "FTLOSGuidance")
            if out is not None:
                assert all_finite((out.u_d, out.q_d, out.r_d, out.u_d_dot, out.q_d_dot, out.r_d_dot))
                # the relative bounds (the default) lie in [u_d_floor, u_d_max]: u_d_min lowered on a slow path or
                # where the vehicle's own sideslip and attack make the surge that holds the path small
                assert config.u_d_floor <= out.u_d <= config.u_d_max

    @FUZZ
    @given(scalar_garbage, garbage_vector(10), st.one_of(scalar_garbage, st.just(reference.sample(1.0))),
           scalar_garbage, scalar_garbage)
    def garbage(stamp, state, ref, da, db):
        guidance = FTLOSGuidance(config)
        expect_validation(lambda: guidance.step(stamp, state, ref, da, db), "FTLOSGuidance")

    finite_inputs()
    garbage()


def test_xauv_observer_fuzz():
    config = FTEDOConfig.from_parameters({}, XAUV_MODEL)

    @FUZZ
    @given(st.lists(st.tuples(state10(), vector(4, st.floats(-0.6, 0.6)), st.floats(-6.48, 6.48)),
                    min_size=1, max_size=3))
    def finite_inputs(steps):
        observer = FTEDO(config)
        for k, (state, fins, thrust) in enumerate(steps):
            out = expect_validation(lambda: observer.step((k + 1) * DT, state=state, fins=fins, thrust=thrust),
                                    "FTEDO")
            if out is not None:
                assert all_finite((out.force_u, out.moment_q, out.moment_r, out.d_alpha, out.d_beta))

    @FUZZ
    @given(scalar_garbage, garbage_vector(10), garbage_vector(4), scalar_garbage)
    def garbage(stamp, state, fins, thrust):
        expect_validation(lambda: FTEDO(config).step(stamp, state=state, fins=fins, thrust=thrust),
                          "FTEDO")

    finite_inputs()
    garbage()


def test_ndo_fuzz():
    config = NDOConfig.from_parameters({}, ROV5_MODEL)

    @FUZZ
    @given(st.lists(st.tuples(state10(), vector(5, st.floats(-1e3, 1e3))), min_size=1, max_size=3))
    def finite_inputs(steps):
        ndo = NDO(config)
        for k, (state, wrench) in enumerate(steps):
            out = expect_validation(lambda: ndo.step((k + 1) * DT // 2, eta=state[:5], nu=state[5:], wrench=wrench),
                                    "NDO")
            if out is not None:
                assert all_finite(out.estimate)

    @FUZZ
    @given(scalar_garbage, garbage_vector(5), garbage_vector(5), garbage_vector(5))
    def garbage(stamp, eta, nu, wrench):
        ndo = NDO(config)
        expect_validation(lambda: ndo.step(0, eta=[0.0] * 5, nu=[0.0] * 5, wrench=[0.0] * 5), "NDO")
        expect_validation(lambda: ndo.step(stamp, eta=eta, nu=nu, wrench=wrench), "NDO")

    finite_inputs()
    garbage()


# --- laws ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("method", sorted(LAWS))
def test_xauv_law_fuzz(method):
    spec = law_spec(method)
    config = spec.config_class.from_parameters({}, XAUV_MODEL)
    name = f"XAUV law[{method}]"

    @FUZZ
    @given(st.lists(st.tuples(state10(), vector(3, small), vector(3, small), vector(3, st.floats(-10, 10))),
                    min_size=1, max_size=3))
    def finite_inputs(steps):
        law = spec.core_class(config)
        for k, (state, command, rates, estimate) in enumerate(steps):
            out = expect_validation(lambda: law.step((k + 1) * DT, state=state, command=command, command_rates=rates,
                                                     estimate_forces=estimate), name)
            if out is not None:
                assert all_finite((out.thrust, out.tau_q, out.tau_r))   # a demand: the plant saturates thrust

    finite_inputs()


@pytest.mark.parametrize("method", sorted(LAWS))
def test_xauv_law_garbage(method):
    spec = law_spec(method)
    config = spec.config_class.from_parameters({}, XAUV_MODEL)
    name = f"XAUV law[{method}]"

    @FUZZ
    @given(scalar_garbage, garbage_vector(10), garbage_vector(3), garbage_vector(3), garbage_vector(3))
    def garbage(stamp, state, command, rates, estimate):
        law = spec.core_class(config)
        expect_validation(lambda: law.step(stamp, state=state, command=command, command_rates=rates,
                                           estimate_forces=estimate), name)

    try:
        garbage()
    except BaseExceptionGroup as group:            # hypothesis reports several distinct failures together
        raise group.exceptions[0] from None


@pytest.mark.parametrize("method", ["ndob_bftsmc", "bftsmc", "smc", "afsmc"])
def test_rov5_controller_fuzz(method):
    config = controller_config({"method": method, "max_wrench": list(MAX_WRENCH)}, ROV5_MODEL)
    assert config.max_wrench == MAX_WRENCH
    name = f"ROV5Controller[{method}]"
    saturated = []

    @FUZZ
    @given(st.lists(st.tuples(state10(), vector(5, small), vector(5, small), vector(5, small),
                              vector(5, st.floats(-1e3, 1e3))),
                    min_size=1, max_size=3))
    def finite_inputs(steps):
        controller = make_controller(config)
        for k, (state, eta_r, eta_r_dot, eta_r_ddot, estimate) in enumerate(steps):
            out = expect_validation(lambda: controller.step(
                (k + 1) * DT // 2, eta=state[:5], nu=state[5:], eta_r=eta_r, eta_r_dot=eta_r_dot,
                eta_r_ddot=eta_r_ddot, disturbance_estimate=estimate), name)
            if out is not None:
                tau = out.wrench
                assert all_finite(tau)
                assert all(abs(t) <= m for t, m in zip(tau, MAX_WRENCH, strict=True))
                saturated.append(any(abs(t) == m for t, m in zip(tau, MAX_WRENCH, strict=True)))

    @FUZZ
    @given(scalar_garbage, garbage_vector(5), garbage_vector(5), garbage_vector(5), garbage_vector(5),
           garbage_vector(5))
    def garbage(stamp, eta, nu, eta_r, eta_r_dot, estimate):
        controller = make_controller(config)
        expect_validation(lambda: controller.step(stamp, eta=eta, nu=nu, eta_r=eta_r, eta_r_dot=eta_r_dot,
                                                  eta_r_ddot=eta_r, disturbance_estimate=estimate), name)

    finite_inputs()
    garbage()
    assert any(saturated) and not all(saturated)               # the limit was reached, and not always


def test_fuzz_counts_reported():
    """Runs last in this file: every core was called (the figures of docs/FAULTS.md)."""
    print("\nfuzzed calls per core:", dict(sorted(CALLS.items())), "total", sum(CALLS.values()))
    assert sum(CALLS.values()) > 0


@pytest.mark.parametrize("method", ["optimal", "pseudo_inverse"])
def test_allocation_that_overflows_is_refused_and_changes_nothing(method: str) -> None:
    allocator = XRudderAllocator(XRudderAllocatorConfig.from_parameters({"method": method}, XAUV_MODEL))
    with pytest.raises(MessageRejected, match="overflows"):
        allocator.allocate(0, 1e308, 0.0, 1e308, 0.0)
    result = allocator.allocate(0, 10.0, 0.0, 1.5, 0.0)        # the same stamp is still new: nothing changed
    assert all_finite(result.fins)
