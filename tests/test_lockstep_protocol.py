"""The pure lock-step pieces: synchronizer, stamp order, command gate; parameter schemas."""

from __future__ import annotations

import pytest

from marine_msgs_py.errors import MessageRejected, ParameterError
from marine_msgs_py.lockstep import CommandGate, InputSynchronizer
from marine_msgs_py.parameters import (
    ParameterSpec,
    flatten_parameters,
    resolve_parameters,
    unknown_parameters,
    vector_parameter,
)
from marine_msgs_py.stamps import StampOrder


def test_synchronizer_completes_per_stamp_in_any_arrival_order():
    sync = InputSynchronizer(("odom", "command"))
    assert sync.add("command", 10, "c10") is None
    assert sync.add("odom", 20, "o20") is None
    assert sync.add("odom", 10, "o10") == {"command": "c10", "odom": "o10"}
    assert sync.add("command", 20, "c20") == {"odom": "o20", "command": "c20"}


def test_synchronizer_rejects_stale_repeated_and_unknown_inputs():
    sync = InputSynchronizer(("odom", "command"))
    sync.add("odom", 10, 1)
    with pytest.raises(MessageRejected, match="twice"):
        sync.add("odom", 10, 1)
    sync.add("command", 10, 2)
    with pytest.raises(MessageRejected, match="stale or repeated"):
        sync.add("odom", 10, 1)
    with pytest.raises(MessageRejected, match="not one of"):
        sync.add("wrench", 30, 1)


def test_synchronizer_drops_incomplete_older_stamps_when_a_later_one_completes():
    sync = InputSynchronizer(("a", "b"))
    sync.add("a", 10, 1)
    sync.add("a", 20, 1)
    assert sync.add("b", 20, 2) is not None
    assert sync.dropped_incomplete == 1
    with pytest.raises(MessageRejected):
        sync.add("b", 10, 2)


def test_stamp_order():
    order = StampOrder("x")
    assert order.check(5) is None               # nothing accepted yet: no step length
    order.accept(5)
    assert order.check(25_000_005) == 25_000_000 * 1e-9
    order.admit(10)
    with pytest.raises(MessageRejected, match="x stamp 10 ns is not later .* repeats"):
        order.check(10)
    with pytest.raises(MessageRejected, match="backwards"):
        order.check(4)
    with pytest.raises(MessageRejected, match="integer"):
        order.check(11.0)
    assert order.last_ns == 10
    order.reset()
    assert order.check(4) is None


def test_command_gate_accepts_only_the_awaited_step():
    gate = CommandGate()
    with pytest.raises(MessageRejected, match="no step is awaited"):
        gate.accept(0)
    gate.await_stamp(40)
    with pytest.raises(MessageRejected, match="stale"):
        gate.accept(20)
    with pytest.raises(MessageRejected, match="future"):
        gate.accept(60)
    gate.accept(40)
    assert gate.awaited_ns is None


SPECS = (
    ParameterSpec("gain", 1.0, "a gain", 0.0, 10.0),
    ParameterSpec("count", 3, "an int", 1, 5),
    ParameterSpec("name", "x", "a string"),
    ParameterSpec("vector", [0.0, 0.0], "a vector"),
    ParameterSpec("flag", False, "a bool"),
)


def test_parameters_resolve_with_types_and_ranges():
    p = resolve_parameters(SPECS, {"gain": 2, "vector": [1, 2]})
    assert p == {"gain": 2.0, "count": 3, "name": "x", "vector": (1.0, 2.0), "flag": False}
    for given, match in (({"gain": 11.0}, "<= 10.0"), ({"gain": "a"}, "number"), ({"count": 2.5}, "integer"),
                         ({"vector": [1, "a"]}, "finite numbers"), ({"flag": 1}, "bool"),
                         ({"gain": float("nan")}, "finite")):
        with pytest.raises(ParameterError, match=match):
            resolve_parameters(SPECS, given)


def test_flatten_and_unknown_parameters():
    flat = flatten_parameters({"a": {"b": 1, "c": {"d": 2}}, "e": 3})
    assert flat == {"a.b": 1, "a.c.d": 2, "e": 3}
    assert unknown_parameters(["gain", "gian", "use_sim_time"], SPECS) == ["gian"]


def test_vector_parameter_broadcasts_checks_size_and_rule():
    p = {"k": (2.0,), "lim": (1.0, 0.0, 3.0), "short": (1.0, 2.0)}
    assert vector_parameter(p, "k", 3) == (2.0, 2.0, 2.0)
    assert vector_parameter(p, "lim", ("u", "q", "r"), rule=">= 0") == (1.0, 0.0, 3.0)
    with pytest.raises(ParameterError, match=r"'lim\[q\]' = 0.0 breaks the rule lim\[q\] > 0"):
        vector_parameter(p, "lim", ("u", "q", "r"), rule="> 0")
    with pytest.raises(ParameterError, match=r"'short' has 2 values, expected 1 or 3"):
        vector_parameter(p, "short", 3)
    with pytest.raises(ParameterError, match=r"'k' has 1 values, expected 5 \(X Y Z M N\)"):
        vector_parameter(p, "k", ("X", "Y", "Z", "M", "N"), broadcast=False)
