"""Numpy columns straight from CDR payloads, without building message objects.

CDR (XCDR1, as rmw_fastrtps writes it): a 4-byte encapsulation header (byte 1: 1 = little
endian), then the fields in order, each primitive aligned (:func:`marine_msgs_py.cdr.aligned`, the
one home of the rule) counted from the end of the header; strings are uint32 length (with the
NUL) + bytes; sequences uint32 count + elements; fixed arrays the elements alone.  Messages of one
topic whose variable-length parts (string lengths, sequence counts) agree share one layout, so a
layout computed from one message is checked against the others in numpy (every length field
compared) and every numeric leaf is then one strided copy.  The layout comes from the bag's own
schema (rosbags' parser), so bags of other stacks work.
"""

from __future__ import annotations

import struct
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from mcap.records import Schema

from marine_bags.errors import BagError
from marine_msgs_py.cdr import HEADER_SIZE, aligned

__all__ = ["columns_of_payloads", "field_definitions"]

_PRIMITIVES: dict[str, str] = {
    "bool": "u1", "byte": "u1", "char": "u1", "octet": "u1", "uint8": "u1", "int8": "i1",
    "uint16": "u2", "int16": "i2", "uint32": "u4", "int32": "i4", "uint64": "u8", "int64": "i8",
    "float32": "f4", "float64": "f8",
}


@dataclass(frozen=True)
class _Leaf:
    key: str
    kind: str          # "num" (count values at offset), "str" (bytes at offset, length count)
    offset: int
    dtype: str
    count: int
    scalar: bool       # a plain field (1-D column), not an array or sequence


class _Layout:
    """Leaves and length fields of one concrete message buffer (see the module docstring).

    Positions are counted from the end of the encapsulation header (as CDR aligns them); the
    offsets stored in leaves and checks are offsets into the whole buffer.
    """

    def __init__(self, fielddefs: Mapping[str, Any], msgtype: str, buf: bytes, end: str) -> None:
        self.leaves: list[_Leaf] = []
        self.checks: list[tuple[int, int]] = []   # (offset of a uint32 length field, its value)
        self._defs = fielddefs
        self._buf = buf
        self._u32 = struct.Struct(end + "I")
        self.size = HEADER_SIZE + self._message(msgtype, 0, "")
        if self.size > len(buf):
            msg = f"message of {len(buf)} bytes is shorter than its {msgtype} layout ({self.size} bytes)"
            raise ValueError(msg)

    def _length(self, pos: int) -> tuple[int, int]:
        pos = aligned(pos, 4)
        (n,) = self._u32.unpack_from(self._buf, HEADER_SIZE + pos)
        self.checks.append((HEADER_SIZE + pos, n))
        return pos + 4, n

    def _string(self, pos: int, key: str, scalar: bool) -> int:
        pos, n = self._length(pos)
        self.leaves.append(_Leaf(key, "str", HEADER_SIZE + pos, "S", max(n - 1, 0), scalar))
        return pos + n

    def _message(self, msgtype: str, pos: int, prefix: str) -> int:
        try:
            _, fields = self._defs[msgtype]
        except KeyError:
            msg = f"no definition of {msgtype!r} in the bag's schema"
            raise ValueError(msg) from None
        if not fields:   # an empty message is one uint8 on the wire
            return pos + 1
        for name, (node, spec) in fields:
            key = prefix + name
            pos = self._field(int(node), spec, pos, key)
        return pos

    def _field(self, node: int, spec: Any, pos: int, key: str) -> int:
        if node == 1:            # BASE
            typ = spec[0]
            if typ == "string":
                return self._string(pos, key, True)
            dtype = _primitive(typ)
            size = int(dtype[1])
            pos = aligned(pos, size)
            self.leaves.append(_Leaf(key, "num", HEADER_SIZE + pos, dtype, 1, True))
            return pos + size
        if node == 2:            # NAME (nested message)
            return self._message(spec, pos, key + ".")
        if node in (3, 4):       # ARRAY (fixed) or SEQUENCE
            (sub_node, sub_spec), count = spec
            if node == 4:
                pos, count = self._length(pos)
            if int(sub_node) == 1 and sub_spec[0] != "string":
                dtype = _primitive(sub_spec[0])
                size = int(dtype[1])
                if count:
                    pos = aligned(pos, size)
                self.leaves.append(_Leaf(key, "num", HEADER_SIZE + pos, dtype, int(count), False))
                return pos + size * int(count)
            if int(sub_node) == 1:   # strings
                for i in range(int(count)):
                    pos = self._string(pos, f"{key}[{i}]", False)
                self.leaves.append(_Leaf(key, "strs", HEADER_SIZE + pos, "S", int(count), False))
                return pos
            msg = f"field {key!r} is an array of messages: not columnar (use deserialized())"
            raise ValueError(msg)
        msg = f"field {key!r}: unsupported node type {node}"
        raise ValueError(msg)


def _primitive(typ: str) -> str:
    try:
        return _PRIMITIVES[typ]
    except KeyError:
        msg = f"unsupported primitive type {typ!r} (wstring?): not columnar"
        raise ValueError(msg) from None


def _columns_of_group(layout: _Layout, rows: Any, end: str) -> dict[str, Any]:
    """Extract every leaf of ``layout`` from ``rows`` (uint8 array, one message per row)."""
    import numpy as np

    out: dict[str, Any] = {}
    strings: dict[str, list[Any]] = {}
    for leaf in layout.leaves:
        if leaf.kind == "num":
            size = int(leaf.dtype[1]) * leaf.count
            block = np.ascontiguousarray(rows[:, leaf.offset:leaf.offset + size])
            values = block.view(end + leaf.dtype)
            out[leaf.key] = values[:, 0] if leaf.scalar else values.reshape(len(rows), leaf.count)
        elif leaf.kind == "str":
            block = np.ascontiguousarray(rows[:, leaf.offset:leaf.offset + leaf.count])
            text = block.view(f"S{leaf.count}")[:, 0] if leaf.count else np.full(len(rows), b"", dtype="S1")
            decoded = np.char.decode(text, "utf-8")
            if leaf.scalar:
                out[leaf.key] = decoded
            else:
                base = leaf.key.rsplit("[", 1)[0]
                strings.setdefault(base, []).append(decoded)
        else:  # "strs": the end of a string sequence
            parts = strings.pop(leaf.key, [])
            out[leaf.key] = (np.stack(parts, axis=1) if parts else np.empty((len(rows), 0), dtype=str))
    return out


def _merge_groups(n: int, parts: list[tuple[Any, dict[str, Any]]], where: str) -> dict[str, Any]:
    """Scatter per-layout columns back into log-time order; ragged fields become object arrays."""
    import numpy as np

    keys: list[str] = []
    for _, cols in parts:
        keys.extend(k for k in cols if k not in keys)
    out: dict[str, Any] = {}
    for key in keys:
        present = [(idx, cols[key]) for idx, cols in parts if key in cols]
        if sum(len(idx) for idx, _ in present) != n:
            msg = f"{where}: field {key!r} is missing in some messages (different layouts)"
            raise BagError(msg)
        shapes = {v.shape[1:] for _, v in present}
        kinds = {v.dtype.kind for _, v in present}
        if len(shapes) == 1 and len(kinds) == 1 and "U" not in kinds:
            first = present[0][1]
            arr = np.empty((n, *first.shape[1:]), dtype=np.result_type(*[v.dtype for _, v in present]))
            for idx, v in present:
                arr[idx] = v
        elif len(shapes) == 1 and kinds == {"U"}:
            width = max(v.dtype.itemsize for _, v in present) // 4
            arr = np.empty((n, *present[0][1].shape[1:]), dtype=f"<U{max(width, 1)}")
            for idx, v in present:
                arr[idx] = v
        else:   # ragged sequences: one array per message
            arr = np.empty(n, dtype=object)
            for idx, v in present:
                for i, row in zip(idx, v):
                    arr[i] = row
        out[key] = arr
    return out


def columns_of_payloads(fielddefs: Mapping[str, Any], msgtype: str, payloads: Sequence[bytes],
                        where: str) -> dict[str, Any]:
    """Every field of ``payloads`` (CDR messages of ``msgtype``, in order) as numpy columns.

    Keys are dotted field paths; see :meth:`marine_bags.reader.BagReader.columns` for the shapes.
    BagError (prefixed with ``where``) if a payload is not plain CDR or does not decode.
    """
    import numpy as np

    groups: dict[tuple[int, bytes], list[int]] = {}
    for i, d in enumerate(payloads):
        groups.setdefault((len(d), d[:2]), []).append(i)
    parts: list[tuple[Any, dict[str, Any]]] = []
    for (length, encap), members in groups.items():
        if length < HEADER_SIZE or encap not in (b"\x00\x00", b"\x00\x01"):
            msg = f"{where}: encapsulation {encap!r} is not plain CDR (XCDR2 is not supported)"
            raise BagError(msg)
        end = "<" if encap == b"\x00\x01" else ">"
        rows = np.frombuffer(b"".join(payloads[i] for i in members), dtype=np.uint8).reshape(len(members), length)
        index = np.asarray(members)
        pending = np.arange(len(members))
        while len(pending):
            try:
                layout = _Layout(fielddefs, msgtype, payloads[members[int(pending[0])]], end)
            except (ValueError, struct.error) as exc:
                msg = f"{where}: message {members[int(pending[0])]} does not decode: {exc}"
                raise BagError(msg) from None
            sub = rows[pending]
            same = np.ones(len(pending), dtype=bool)
            for off, value in layout.checks:
                same &= np.ascontiguousarray(sub[:, off:off + 4]).view(end + "u4")[:, 0] == value
            parts.append((index[pending[same]], _columns_of_group(layout, sub[same], end)))
            pending = pending[~same]
    return _merge_groups(len(payloads), parts, where) if payloads else {}


def field_definitions(schema: Schema | None, msgtype: str, where: str) -> Mapping[str, Any]:
    """rosbags field definitions holding ``msgtype``: from the bag's ``ros2msg`` schema, else Jazzy's types.

    BagError (prefixed with ``where``) if no usable definition can be built.
    """
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    try:
        if schema is not None and schema.data and schema.encoding == "ros2msg":
            store = get_typestore(Stores.EMPTY)
            store.register(get_types_from_msg(schema.data.decode(), msgtype))
        else:
            store = get_typestore(Stores.ROS2_JAZZY)
        defs = store.fielddefs
        if msgtype not in defs:
            raise KeyError(msgtype)
    except Exception as exc:  # noqa: BLE001 - any parse failure means: no usable message definition
        msg = f"{where}: no usable message definition ({type(exc).__name__}: {exc})"
        raise BagError(msg) from None
    return defs
