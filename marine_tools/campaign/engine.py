"""Evaluate one function over many items on Dask distributed (docs/CAMPAIGNS.md): the campaign engine.

:func:`evaluate_many` is the whole interface.  With no ``scheduler`` it starts an embedded
``distributed.LocalCluster`` (one single-threaded worker *process* per core: the runs are pure
Python and hold the GIL, so threads would not overlap) and closes it afterwards; with
``scheduler="tcp://HOST:PORT"`` it connects to a running cluster (``dask scheduler`` plus
``dask worker`` processes started by hand or by a batch system) and leaves it running; an open
``distributed.Client`` may be passed as well, so an optimiser that evaluates one population per
generation pays the cluster start-up once.

The function and the items travel by pickle: a module-level function of the project is sent as a
reference and imported by the worker, so a worker needs the project importable (installed, or on
``PYTHONPATH``) and nothing else.  Results come back in submission order, whatever the order of
completion; ``on_result(index, result)`` is called in the client as each one arrives (a campaign
writes its row there).  A call that raises returns a :class:`RunError` in its place; it never
cancels the other items.
"""

from __future__ import annotations

import os
import traceback
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any, TypeVar
from uuid import uuid4

__all__ = ["RunError", "evaluate_many", "open_client"]

T = TypeVar("T")
R = TypeVar("R")


@dataclass(frozen=True)
class RunError:
    """Stands in for the result of a call that raised: ``TypeName: message`` and the traceback."""

    error: str
    traceback: str

    def __str__(self) -> str:
        return self.error


def _guarded(fn: Callable[[T], R], item: T) -> R | RunError:
    """``fn(item)``, or the :class:`RunError` of whatever it raised (runs on the worker)."""
    try:
        return fn(item)
    except Exception as exc:  # noqa: BLE001 - one failing run is a result row, never a lost campaign
        return RunError(f"{type(exc).__name__}: {exc}", traceback.format_exc())


@contextmanager
def open_client(scheduler: Any = None, workers: int | None = None) -> Iterator[Any]:
    """A ``distributed.Client``: of an embedded LocalCluster (``scheduler`` None), of the cluster at
    the address ``scheduler``, or ``scheduler`` itself if it already is a Client (left open)."""
    from distributed import Client, LocalCluster

    if isinstance(scheduler, Client):
        yield scheduler
        return
    if workers is not None and workers < 1:
        msg = f"workers = {workers} must be >= 1"
        raise ValueError(msg)
    if scheduler is None:
        n = workers or os.cpu_count() or 1
        # dashboard ":0": any free port (with None, distributed 2026.11 still binds its HTTP server to
        # 8787 and warns when another cluster holds it)
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                               host="127.0.0.1")
        try:
            with Client(cluster) as client:
                yield client
        finally:
            cluster.close()
        return
    if not isinstance(scheduler, str):
        msg = f"scheduler = {scheduler!r} must be None, an address 'tcp://HOST:PORT' or a distributed.Client"
        raise TypeError(msg)
    with Client(scheduler) as client:
        if workers is not None:
            client.wait_for_workers(workers, timeout=60)
        yield client


def evaluate_many(fn: Callable[[T], R], items: Iterable[T], *, scheduler: Any = None, workers: int | None = None,
                  on_result: Callable[[int, R | RunError], None] | None = None) -> list[R | RunError]:
    """``[fn(item) for item in items]`` on Dask, in submission order; a raising call gives a :class:`RunError`.

    ``scheduler``: None (embedded LocalCluster of ``workers`` processes, default one per core), an
    address ``tcp://HOST:PORT`` (``workers``, if given, is the number of workers to wait for), or an
    open ``distributed.Client``.  ``on_result(index, result)`` runs in the caller's process as each
    result arrives.
    """
    from distributed import as_completed

    items = list(items)
    results: list[Any] = [None] * len(items)
    if not items:
        return results
    batch = uuid4().hex[:12]
    with open_client(scheduler, workers) as client:
        keys = [f"evaluate-{batch}-{i}" for i in range(len(items))]
        futures = [client.submit(_guarded, fn, item, key=key, pure=False) for key, item in zip(keys, items)]
        index = {key: i for i, key in enumerate(keys)}
        try:
            for future in as_completed(futures):
                i = index[future.key]
                results[i] = future.result()
                if on_result is not None:
                    on_result(i, results[i])
        finally:
            client.cancel([f for f in futures if not f.done()])
    return results
