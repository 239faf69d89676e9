"""The publisher GID of each message of a topic (imports rclpy: nodes only).

rclpy 7.1 (Jazzy) hands a subscription callback no publisher GID (its message info has the timestamps
and sequence numbers only), while rcl fills one in ``rmw_message_info_t`` on every take.  An
:class:`IdentityReader` is a second subscription of the topic (:func:`identity_qos`), that no executor
takes from: the node drains it with ``rcl_take_serialized_message`` (through ctypes, on the handle
rclpy made) when its own subscription delivers, and gets ``(CDR bytes, publisher GID)`` pairs, which
:class:`~marine_msgs_py.arbitration.IdentityQueue` matches with what the callback received.  The GIDs
are those ``Node.get_publishers_info_by_topic`` lists (``endpoint_gid``).  Layouts: rcl 9 /
rmw 7 (Jazzy), GID storage 16 bytes.

The second reader is best-effort and volatile, with the subscription's history and depth: as a reliable reader
it took part in the writer's protocol traffic a second time, and a six-process lock-step run took 1.17x the CPU
(bench/results/bench_lockstep.md). A message it does not get (a sample it dropped, or the history a
transient-local subscription receives when it joins) is unidentified: taken as the command source's while the
graph matches no other node's publisher, refused otherwise, so it never lets another node's message through.
"""

from __future__ import annotations

import ctypes
import functools
from typing import Any

from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.type_support import check_is_valid_msg_type

from marine_msgs_py.errors import MarineError

__all__ = ["IdentityReader", "identity_qos"]

_GID_SIZE = 16                    # RMW_GID_STORAGE_SIZE of Jazzy
_RCL_RET_OK = 0
_RCL_RET_SUBSCRIPTION_TAKE_FAILED = 401
_INITIAL_CAPACITY = 512


class _Allocator(ctypes.Structure):
    _fields_ = [("allocate", ctypes.c_void_p), ("deallocate", ctypes.c_void_p), ("reallocate", ctypes.c_void_p),
                ("zero_allocate", ctypes.c_void_p), ("state", ctypes.c_void_p)]


class _Uint8Array(ctypes.Structure):           # rcutils_uint8_array_t = rcl_serialized_message_t
    _fields_ = [("buffer", ctypes.POINTER(ctypes.c_uint8)), ("buffer_length", ctypes.c_size_t),
                ("buffer_capacity", ctypes.c_size_t), ("allocator", _Allocator)]


class _Gid(ctypes.Structure):
    _fields_ = [("implementation_identifier", ctypes.c_char_p), ("data", ctypes.c_uint8 * _GID_SIZE)]


class _MessageInfo(ctypes.Structure):          # rmw_message_info_t
    _fields_ = [("source_timestamp", ctypes.c_int64), ("received_timestamp", ctypes.c_int64),
                ("publication_sequence_number", ctypes.c_uint64), ("reception_sequence_number", ctypes.c_uint64),
                ("publisher_gid", _Gid), ("from_intra_process", ctypes.c_bool)]


@functools.cache
def _libraries() -> tuple[Any, Any]:
    """librcl and librcutils, as rclpy loaded them (by soname)."""
    try:
        rcl, rcutils = ctypes.CDLL("librcl.so"), ctypes.CDLL("librcutils.so")
    except OSError as exc:
        msg = f"command arbitration needs librcl and librcutils (loaded by rclpy): {exc}"
        raise MarineError(msg) from None
    rcl.rcl_take_serialized_message.argtypes = [ctypes.c_void_p, ctypes.POINTER(_Uint8Array),
                                                ctypes.POINTER(_MessageInfo), ctypes.c_void_p]
    rcl.rcl_take_serialized_message.restype = ctypes.c_int
    rcutils.rcutils_get_default_allocator.restype = _Allocator
    rcutils.rcutils_uint8_array_init.argtypes = [ctypes.POINTER(_Uint8Array), ctypes.c_size_t,
                                                 ctypes.POINTER(_Allocator)]
    rcutils.rcutils_uint8_array_fini.argtypes = [ctypes.POINTER(_Uint8Array)]
    return rcl, rcutils


def identity_qos(qos: QoSProfile) -> QoSProfile:
    """The second reader's QoS for a subscription of ``qos`` (module docstring): its history and depth,
    best-effort, volatile (it then matches every publisher the subscription matches)."""
    return QoSProfile(history=qos.history, depth=qos.depth, reliability=ReliabilityPolicy.BEST_EFFORT,
                      durability=DurabilityPolicy.VOLATILE)


class IdentityReader:
    """A second subscription of ``topic`` (:func:`identity_qos` of ``qos``, the node's subscription's) whose
    messages come with their publisher's GID; only :meth:`take_all` takes from it.  ``topic_name`` (resolved),
    ``msg_type`` and ``qos_profile`` are those of a subscription, so a composed process's bus counts it as one
    of its endpoints (the ROS graph does)."""

    def __init__(self, node: Any, msg_type: Any, topic: str, qos: Any) -> None:
        self._rcl, rcutils = _libraries()
        check_is_valid_msg_type(msg_type)        # loads the type support the subscription needs
        qos = identity_qos(qos)
        with node.handle:
            self._handle = _rclpy.Subscription(node.handle, msg_type, topic, qos.get_c_qos_profile())
        self._buffer = _Uint8Array()
        allocator = rcutils.rcutils_get_default_allocator()
        if rcutils.rcutils_uint8_array_init(ctypes.byref(self._buffer), _INITIAL_CAPACITY,
                                            ctypes.byref(allocator)) != _RCL_RET_OK:
            msg = f"cannot allocate the identity buffer of '{topic}'"
            raise MarineError(msg)
        self._info = _MessageInfo()
        self.topic = topic
        self.msg_type = msg_type      # what an in-process bus matches it by, as a subscription
        self.qos_profile = qos
        self.topic_name: str = self._handle.get_topic_name()

    def take_all(self) -> list[tuple[bytes, bytes]]:
        """Every message waiting, oldest first, as (CDR bytes, publisher GID)."""
        taken = []
        with self._handle:
            pointer = self._handle.pointer
            while True:
                ret = self._rcl.rcl_take_serialized_message(pointer, ctypes.byref(self._buffer),
                                                            ctypes.byref(self._info), None)
                if ret != _RCL_RET_OK:
                    break
                data = ctypes.string_at(self._buffer.buffer, self._buffer.buffer_length)
                taken.append((data, bytes(self._info.publisher_gid.data)))
        if ret != _RCL_RET_SUBSCRIPTION_TAKE_FAILED:
            msg = f"taking from the identity reader of '{self.topic}' failed (rcl code {ret})"
            raise MarineError(msg)
        return taken

    def destroy(self) -> None:
        """Release the subscription and the buffer (the node's destroy calls it)."""
        _, rcutils = _libraries()
        self._handle.destroy_when_not_in_use()
        rcutils.rcutils_uint8_array_fini(ctypes.byref(self._buffer))
