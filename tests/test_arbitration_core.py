"""The command arbitration core (marine_msgs_py/arbitration.py, no rclpy): who a command input takes its
messages from, the priority state machine with its timeout, the counts and levels diagnostics report,
the pairing of messages with their publishers' GIDs, and the parameters' form (docs/FAULTS.md)."""

from __future__ import annotations

import pytest

from marine_msgs_py.arbitration import (
    IdentityQueue,
    SourceArbiter,
    Verdict,
    gid_text,
    parse_sources,
    qualified_node,
)
from marine_msgs_py.errors import ParameterError

ALLOCATOR, TELEOP, JOYSTICK, STRANGER = "/allocator", "/teleop", "/joystick", "/outside"
G_ALLOC, G_TELEOP, G_JOY, G_STRANGER = b"\x01" * 16, b"\x02" * 16, b"\x03" * 16, b"\x04" * 16


def arbiter(*priority: str, timeout_s: float = 0.5) -> SourceArbiter:
    a = SourceArbiter("actuators/command", ALLOCATOR, priority, timeout_s)
    a.observe([(G_ALLOC, ALLOCATOR)])
    return a


def test_only_the_source_is_accepted_and_intruders_are_counted_by_name() -> None:
    a = arbiter()
    assert a.admit(ALLOCATOR, 0.0, G_ALLOC) is Verdict.ACCEPTED
    assert a.level() == ("ok", "") and a.flags(0.0) == {}          # a clean input reports nothing
    a.observe([(G_ALLOC, ALLOCATOR), (G_STRANGER, STRANGER)])
    assert a.level()[0] == "warn" and STRANGER in a.level()[1]      # matched, before it sends
    assert a.flags(0.0) == {"foreign_publishers/actuators/command": STRANGER}
    for _ in range(3):
        assert a.admit(STRANGER, 0.1, G_STRANGER) is Verdict.REFUSED
    assert a.admit(ALLOCATOR, 0.1, G_ALLOC) is Verdict.ACCEPTED
    level, text = a.level()
    assert level == "error" and STRANGER in text and ALLOCATOR in text
    assert a.refused == {STRANGER: 3} and a.total_refused == 3
    assert a.flags(0.1)["intruders/actuators/command"] == f"{STRANGER} (3)"
    assert a.flags(0.1)["refused/actuators/command"] == "3"
    a.observe([(G_ALLOC, ALLOCATOR)])                               # the intruder left: ERROR ends, count stays
    assert a.level() == ("warn", "actuators/command: 3 messages refused")


def test_unknown_publisher_falls_back_to_the_source_only_while_the_graph_matches_no_other_node() -> None:
    a = arbiter()
    assert a.fallback_source() == ALLOCATOR
    a.observe([])                                                   # in-process or direct delivery
    assert a.fallback_source() == ALLOCATOR
    a.observe([(G_ALLOC, ALLOCATOR), (G_STRANGER, STRANGER)])
    assert a.fallback_source() is None
    assert a.node_of(G_STRANGER) == STRANGER and a.node_of(b"\x09" * 16) is None


def test_newly_matched_foreign_publishers_are_returned_once() -> None:
    a = arbiter(TELEOP)
    assert a.observe([(G_ALLOC, ALLOCATOR), (G_TELEOP, TELEOP)]) == []     # a priority source is no stranger
    assert a.observe([(G_ALLOC, ALLOCATOR), (G_STRANGER, STRANGER)]) == [STRANGER]
    assert a.observe([(G_ALLOC, ALLOCATOR), (G_STRANGER, STRANGER)]) == []


def test_priority_source_overrides_while_it_publishes_and_hands_back_after_the_timeout() -> None:
    a = arbiter(TELEOP, timeout_s=0.3)
    assert a.active(0.0) == ALLOCATOR
    assert a.admit(TELEOP, 1.0) is Verdict.ACCEPTED
    assert a.active(1.0) == TELEOP
    assert a.admit(ALLOCATOR, 1.1) is Verdict.OVERRIDDEN
    assert a.admit(TELEOP, 1.2) is Verdict.ACCEPTED
    assert a.admit(ALLOCATOR, 1.49) is Verdict.OVERRIDDEN                # within 0.3 s of the teleop's last
    assert a.admit(ALLOCATOR, 1.51) is Verdict.ACCEPTED                  # past the timeout: handed back
    assert a.active(1.51) == ALLOCATOR
    assert a.overridden == 2 and a.level() == ("ok", "")                 # overriding is no fault
    assert a.flags(2.0) == {"active_source/actuators/command": ALLOCATOR, "overridden/actuators/command": "2"}


def test_the_first_priority_source_wins_over_a_later_one() -> None:
    a = arbiter(JOYSTICK, TELEOP)
    assert a.admit(TELEOP, 0.0) is Verdict.ACCEPTED
    assert a.admit(JOYSTICK, 0.1) is Verdict.ACCEPTED                    # higher priority takes over
    assert a.admit(TELEOP, 0.2) is Verdict.OVERRIDDEN
    assert a.active(0.2) == JOYSTICK
    assert a.admit(TELEOP, 0.7) is Verdict.ACCEPTED                      # the joystick timed out
    assert a.active(0.7) == TELEOP


def test_state_changes_with_what_diagnostics_report() -> None:
    a = arbiter(TELEOP)
    clean = a.state(0.0)
    a.admit(TELEOP, 0.0)
    assert a.state(0.0) != clean                                        # the teleop took over
    assert a.state(10.0) == clean                                       # handed back
    a.admit(STRANGER, 10.0, G_STRANGER)
    assert a.state(10.0)[0] == "error"


def test_source_cannot_be_its_own_priority() -> None:
    with pytest.raises(ParameterError, match="both the command source and a priority source"):
        SourceArbiter("actuators/command", ALLOCATOR, (ALLOCATOR,))


def test_identity_queue_pairs_bytes_with_their_publisher_oldest_first() -> None:
    q = IdentityQueue(capacity=3)
    q.extend([(b"a", G_ALLOC), (b"b", G_STRANGER), (b"a", G_TELEOP)])
    assert q.pop(b"a") == G_ALLOC                                       # the oldest equal message first
    assert q.pop(b"a") == G_TELEOP
    assert q.pop(b"a") is None
    q.extend([(b"c", G_ALLOC), (b"d", G_ALLOC), (b"e", G_ALLOC)])       # capacity 3: "b" dropped
    assert q.pop(b"b") is None and len(q) == 3


def test_parameters_and_names() -> None:
    assert parse_sources(["", "actuators/command=allocator", "reference = guidance",
                          "actuators/command=/auv1/teleop"], "priority_sources") == {
        "actuators/command": ("allocator", "/auv1/teleop"), "reference": ("guidance",)}
    for bad in ("actuators/command", "=allocator", "actuators/command="):
        with pytest.raises(ParameterError, match="'priority_sources' entry"):
            parse_sources([bad], "priority_sources")
    assert qualified_node("allocator", "/") == "/allocator"
    assert qualified_node("allocator", "/auv1") == "/auv1/allocator"
    assert qualified_node("/x/teleop", "/auv1") == "/x/teleop"
    assert gid_text(b"\x01\x0f\xff") == "01.0f.ff"
