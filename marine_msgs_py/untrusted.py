"""Files a user or another machine gave: bounded reads, bounded YAML and plain output names (no rclpy).

The one home of what every loader of such input applies (scenarios, vehicle description files,
campaign files, fuzzy rule bases, a bag's ``metadata.yaml`` and stored YAML): a file is read only
up to :data:`MAX_TEXT_BYTES`; YAML is composed with a loader that counts the nodes as aliases expand
them (an anchor bomb, "billion laughs", is refused after :data:`MAX_YAML_NODES`, before anything
walks the tree), refuses an alias to a node that is still being composed (a recursive tree) and a
nesting deeper than :data:`MAX_YAML_DEPTH`; a name that becomes part of an output path must be a
plain file name (:func:`plain_name`).  Each refusal is one error of the caller's class
(:class:`~marine_msgs_py.errors.ParameterError` by default) naming the input and the limit.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml

from marine_msgs_py.errors import MarineError, ParameterError

__all__ = ["MAX_TEXT_BYTES", "MAX_YAML_DEPTH", "MAX_YAML_NODES", "load_untrusted_yaml", "plain_name",
           "read_untrusted_text"]

#: Largest file read as text (the shipped YAML files are below 25 kB).
MAX_TEXT_BYTES = 4 * 2**20
#: Most YAML nodes (scalars, sequences, mappings, each key) counted with every alias expanded.
MAX_YAML_NODES = 100_000
#: Deepest nesting of YAML sequences and mappings.
MAX_YAML_DEPTH = 64


class _Refused(yaml.YAMLError):
    """A limit of :func:`_check_events` was broken (turned into the caller's error)."""


#: libyaml's parser and composer when PyYAML has them (pure Python PyYAML needs about 40 s for a flow list
#: of 300 000 numbers); the constructor is PyYAML's safe one either way, so both give the same values.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def _check_events(text: str) -> None:
    """Walk the YAML events of ``text`` (the parser keeps no tree) counting each alias as the nodes it
    stands for; :class:`_Refused` at the first limit broken, before any tree is composed."""
    expanded, depth = 0, 0
    open_nodes: list[tuple[str | None, int]] = []   # (anchor, nodes before it) of each open collection
    sizes: dict[str, int | None] = {}                # anchor -> its expanded size (None: still open)
    for event in yaml.parse(text, Loader=_LOADER):
        if isinstance(event, yaml.DocumentStartEvent):
            sizes.clear()
        elif isinstance(event, yaml.AliasEvent):
            size = sizes.get(event.anchor or "", 1)  # an undefined alias: the composer names it
            if size is None:
                raise _Refused(f"an alias refers to a node that contains it (a recursive tree){event.start_mark}")
            expanded += size
        elif isinstance(event, yaml.ScalarEvent):
            expanded += 1
            if event.anchor is not None:
                sizes[event.anchor] = 1
        elif isinstance(event, yaml.CollectionStartEvent):
            depth += 1
            if depth > MAX_YAML_DEPTH:
                raise _Refused(f"nested deeper than {MAX_YAML_DEPTH} levels{event.start_mark}")
            open_nodes.append((event.anchor, expanded))
            if event.anchor is not None:
                sizes[event.anchor] = None
        elif isinstance(event, yaml.CollectionEndEvent):
            depth -= 1
            anchor, before = open_nodes.pop()
            expanded += 1
            if anchor is not None:
                sizes[anchor] = expanded - before
        if expanded > MAX_YAML_NODES:
            raise _Refused(f"more than {MAX_YAML_NODES} nodes with its aliases expanded (an anchor bomb?)")


def load_untrusted_yaml(text: str, what: str, *, error: type[MarineError] = ParameterError) -> Any:
    """The one YAML document of ``text`` (safe tags only, the limits of the module docstring); ``error``
    naming ``what`` (the input, e.g. ``scenario /path/x.yaml``) if it breaks one or is not YAML."""
    if len(text) > MAX_TEXT_BYTES:
        msg = f"{what}: {len(text)} characters, more than the {MAX_TEXT_BYTES} a YAML input may have"
        raise error(msg)
    try:
        _check_events(text)
        return yaml.load(text, Loader=_LOADER)
    except _Refused as exc:
        msg = f"{what}: refused: {_one_line(exc)}"
        raise error(msg) from None
    except (yaml.YAMLError, ValueError) as exc:   # ValueError: an integer of more digits than Python converts
        msg = f"{what}: not valid YAML ({_one_line(exc)})"
        raise error(msg) from None


def _one_line(exc: Exception) -> str:
    """The message of ``exc`` on one line (PyYAML's marks span several)."""
    return " ".join(str(exc).split())


def read_untrusted_text(path: str | os.PathLike[str], what: str, *, limit: int = MAX_TEXT_BYTES,
                        error: type[MarineError] = ParameterError) -> str:
    """The UTF-8 text of the file ``path``, read at most ``limit`` bytes far; ``error`` naming ``what`` if
    it cannot be read, is larger or is not UTF-8."""
    try:
        with Path(path).open("rb") as f:
            data = f.read(limit + 1)
    except OSError as exc:
        msg = f"{what}: cannot read '{path}': {exc.strerror or exc}"
        raise error(msg) from None
    if len(data) > limit:
        msg = f"{what}: '{path}' is larger than the {limit} bytes it may have"
        raise error(msg)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        msg = f"{what}: '{path}' is not UTF-8 text ({exc})"
        raise error(msg) from None


def plain_name(name: str, what: str, *, error: type[MarineError] = ParameterError) -> str:
    """``name`` if it can name a file inside an output folder (not empty, no '/', '\\\\' or NUL, not '.' or
    '..'); ``error`` naming ``what`` otherwise, so no name of an input can place an output outside ``--out``."""
    if not name or name in (".", "..") or any(c in name for c in "/\\\0"):
        msg = f"{what} {name!r} must be a plain file name (no '/', '\\', NUL, and not '.' or '..')"
        raise error(msg)
    return name
