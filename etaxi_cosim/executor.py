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
import queue
import threading
import time
import uuid
from collections.abc import Callable, Iterable, Iterator, Mapping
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

    ``tasks`` may be a lazy iterable that blocks while it waits for work to appear (e.g. the
    traces of a traffic round still running): it is consumed in a feeder thread, and each task
    is submitted as soon as it is produced, so workers start before the iterable is exhausted.
    An exception raised by the iterable itself is re-raised here.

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
    if scheduler:
        yield from _run_streaming(fn, tasks, _DaskBackend(workers, scheduler))
    elif workers <= 1:
        for task_id, args in tasks:
            yield _call(fn, task_id, args)
    else:
        yield from _run_streaming(fn, tasks, _PoolBackend(workers))


class _Raised:
    """An exception of the task iterable, passed from the feeder thread to the consumer."""

    def __init__(self, exc: BaseException) -> None:
        self.exc = exc


_END = object()


def _feed(tasks: Iterable[tuple[str, tuple]], q: queue.Queue, stop: threading.Event) -> None:
    try:
        for item in tasks:
            if stop.is_set():
                return
            q.put(item)
    except BaseException as exc:  # re-raised in the consuming thread
        q.put(_Raised(exc))
    finally:
        q.put(_END)


def _run_streaming(fn: Callable[..., Any], tasks, backend) -> Iterator[Outcome]:
    q: queue.Queue = queue.Queue()
    stop = threading.Event()
    feeder = threading.Thread(target=_feed, args=(tasks, q, stop), daemon=True)
    feeder.start()
    running: dict[Any, str] = {}
    feeding = True
    try:
        while feeding or running:
            while feeding:
                try:
                    item = q.get(timeout=0.05) if not running else q.get_nowait()
                except queue.Empty:
                    break
                if item is _END:
                    feeding = False
                elif isinstance(item, _Raised):
                    raise item.exc
                else:
                    task_id, args = item
                    running[backend.submit(fn, task_id, args)] = task_id
            if running:
                for fut in backend.wait(list(running), timeout=0.05):
                    yield backend.outcome(fut, running.pop(fut))
    finally:
        stop.set()
        backend.close(running)


class _PoolBackend:
    def __init__(self, workers: int) -> None:
        self.workers = workers
        self.pool = _local_pool(workers)

    def submit(self, fn, task_id: str, args: tuple):
        return self.pool.submit(_call, fn, task_id, args)

    def wait(self, futures: list, timeout: float) -> set:
        return cf.wait(futures, timeout=timeout, return_when=cf.FIRST_COMPLETED)[0]

    def outcome(self, fut, task_id: str) -> Outcome:
        try:
            return fut.result()
        except BrokenProcessPool as exc:  # a worker died (killed, out of memory)
            _POOLS.pop(self.workers, None)
            return Outcome(task_id, error=TaskError(type(exc).__name__, str(exc)))

    def close(self, running: Mapping) -> None:
        for fut in running:
            fut.cancel()


class _DaskBackend:
    def __init__(self, workers: int, scheduler: str) -> None:
        from distributed import Client

        address = _local_cluster(workers).scheduler_address if scheduler == "local" else scheduler
        self.client = Client(address)
        # task keys unique to this call: runs sharing a cluster (a sweep's scenarios, concurrent
        # days) have movements of the same id with other inputs, which Dask must not merge
        self.token = uuid.uuid4().hex[:12]

    def submit(self, fn, task_id: str, args: tuple):
        return self.client.submit(
            _call, fn, task_id, args, key=f"etaxi-{task_id}-{self.token}", pure=False
        )

    def wait(self, futures: list, timeout: float) -> list:
        # the futures' own done state (polled): distributed.wait binds to one event loop, and
        # a day submits from two threads (the traffic round's and the movements')
        done = [f for f in futures if f.done()]
        if not done:
            time.sleep(timeout)
        return done

    def outcome(self, fut, task_id: str) -> Outcome:
        return fut.result()

    def close(self, running: Mapping) -> None:
        for fut in running:
            fut.cancel()
        self.client.close()


#: local process pools kept for the life of the process, one per worker count: the stages of a
#: day (and the rounds of its feedback loop) reuse warm workers -- imports, compiled numba code
#: and data caches are paid once per worker, not once per stage
_POOLS: dict[int, cf.ProcessPoolExecutor] = {}


#: scheduling priority of local pool workers, below that of the submitting process and its
#: traffic round (``os.nice`` increment): a day's SUMO round runs on one core while the workers
#: already compute the movements it has finished, and the round is the day's critical path
WORKER_NICE = 5


def _lower_priority() -> None:
    try:
        os.nice(WORKER_NICE)
    except OSError:  # not permitted here: run at the normal priority
        pass


def _local_pool(workers: int) -> cf.ProcessPoolExecutor:
    pool = _POOLS.get(workers)
    if pool is None or getattr(pool, "_broken", False):
        pool = cf.ProcessPoolExecutor(max_workers=workers, initializer=_lower_priority)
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
