"""Run independent tasks serially, in a local process pool, or on a Dask cluster.

One user command, no special code paths: the day run and scenario sweeps hand their tasks to
:func:`run_tasks`, which yields each task's outcome as it finishes. A task that raises does not
stop the others: its exception comes back as the outcome, for the caller to record.

Backends
--------
``workers=1``                 in this process (deterministic order, easiest to debug);
``workers=N``                 a local ``concurrent.futures`` process pool of N processes;
``scheduler="tcp://host:p"``  an existing Dask cluster (``distributed.Client(address)``);
``scheduler="local"``         a local Dask cluster of ``workers`` processes.

Local pools and local Dask clusters are kept for the life of the process (one per worker
count), so that the stages of a day and the rounds of its feedback loop reuse warm workers.

Tasks must be picklable top-level functions with picklable arguments; results must be
plain data (dicts of numbers/lists), so that they can be stored as JSON as they arrive.
"""

from __future__ import annotations

import atexit
import concurrent.futures as cf
import os
import threading
import uuid
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Outcome:
    """What came of one task: its id and either a result or the exception it raised."""

    task_id: str
    result: Any = None
    error: BaseException | None = None

    @property
    def ok(self) -> bool:
        return self.error is None


def default_workers() -> int:
    """Worker processes to use by default: the machine's cores."""
    return max(1, os.cpu_count() or 1)


class TaskError(Exception):
    """A task's exception, reduced to plain data so that it crosses process boundaries.

    Attributes
    ----------
    kind : str
        Class name of the original exception.
    reason : str
        Its message.
    stage : str or None
        The ``stage`` attribute of the original exception, where it had one.
    """

    def __init__(self, kind: str, reason: str, stage: str | None = None) -> None:
        super().__init__(kind, reason, stage)
        self.kind = kind
        self.reason = reason
        self.stage = stage

    def __str__(self) -> str:
        return f"{self.kind}: {self.reason}"


def _call(fn: Callable[..., Any], task_id: str, args: tuple) -> Outcome:
    try:
        return Outcome(task_id, result=fn(*args))
    except Exception as exc:  # one bad task never kills the batch
        reason = getattr(exc, "reason", None) if getattr(exc, "stage", None) else None
        err = TaskError(type(exc).__name__, reason or str(exc), getattr(exc, "stage", None))
        return Outcome(task_id, error=err)


def run_tasks(
    fn: Callable[..., Any],
    tasks: Iterable[tuple[str, tuple]],
    *,
    workers: int = 1,
    scheduler: str | None = None,
) -> Iterator[Outcome]:
    """Run ``fn(*args)`` for each ``(task_id, args)``; yield :class:`Outcome` as they finish.

    Parameters
    ----------
    fn : callable
        Top-level (picklable) function.
    tasks : iterable of (str, tuple)
        Task id and positional arguments.
    workers : int
        Number of worker processes (1 = in this process).
    scheduler : str, optional
        Dask scheduler address, or ``"local"`` for a local Dask cluster.
    """
    tasks = list(tasks)
    if scheduler:
        yield from _run_dask(fn, tasks, workers, scheduler)
    elif workers <= 1 or len(tasks) <= 1:
        for task_id, args in tasks:
            yield _call(fn, task_id, args)
    else:
        pool = _local_pool(workers)
        futures = {pool.submit(_call, fn, tid, args): tid for tid, args in tasks}
        try:
            for fut in cf.as_completed(futures):
                try:
                    yield fut.result()
                except BrokenProcessPool as exc:  # a worker died (killed, out of memory)
                    _POOLS.pop(workers, None)
                    yield Outcome(futures[fut], error=TaskError(type(exc).__name__, str(exc)))
        finally:
            for fut in futures:
                fut.cancel()


#: local process pools kept for the life of the process, one per worker count: the stages of a
#: day (and the rounds of its feedback loop) reuse warm workers -- imports, compiled numba code
#: and data caches are paid once per worker, not once per stage
_POOLS: dict[int, cf.ProcessPoolExecutor] = {}


def _local_pool(workers: int) -> cf.ProcessPoolExecutor:
    pool = _POOLS.get(workers)
    if pool is None or getattr(pool, "_broken", False):
        pool = cf.ProcessPoolExecutor(max_workers=workers)
        _POOLS[workers] = pool
    return pool


def shutdown_pools() -> None:
    """Shut the kept local process pools down (also done at interpreter exit)."""
    while _POOLS:
        _, pool = _POOLS.popitem()
        pool.shutdown(wait=True, cancel_futures=True)


atexit.register(shutdown_pools)


#: local Dask clusters (``scheduler="local"``) kept for the life of the process, one per worker
#: count, like the process pools: the stages of a day reuse warm workers
_CLUSTERS: dict[int, Any] = {}
_CLUSTER_LOCK = threading.Lock()


def _local_cluster(workers: int):
    from distributed import LocalCluster

    with _CLUSTER_LOCK:
        cluster = _CLUSTERS.get(workers)
        if cluster is None or cluster.status.name != "running":
            cluster = LocalCluster(
                n_workers=max(1, workers),
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
            )
            _CLUSTERS[workers] = cluster
        return cluster


def shutdown_clusters() -> None:
    """Close the kept local Dask clusters (also done at interpreter exit)."""
    with _CLUSTER_LOCK:
        while _CLUSTERS:
            _, cluster = _CLUSTERS.popitem()
            cluster.close()


atexit.register(shutdown_clusters)


def _run_dask(
    fn: Callable[..., Any], tasks: list[tuple[str, tuple]], workers: int, scheduler: str
) -> Iterator[Outcome]:
    from distributed import Client, as_completed

    address = _local_cluster(workers).scheduler_address if scheduler == "local" else scheduler
    client = Client(address)
    # task keys unique to this call: runs sharing a cluster (a sweep's scenarios, concurrent
    # days) have movements of the same id with other inputs, which Dask must not merge
    token = uuid.uuid4().hex[:12]
    try:
        futures = [
            client.submit(_call, fn, tid, args, key=f"etaxi-{tid}-{token}", pure=False)
            for tid, args in tasks
        ]
        for fut in as_completed(futures):
            yield fut.result()
    finally:
        client.close()
