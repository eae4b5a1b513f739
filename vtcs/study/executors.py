"""Study executors, as a registry: where the points of a study are evaluated.

Contract: an executor is a callable ``executor(function, items, workers, scheduler)``
returning an iterator over ``(item, result)`` pairs in completion order; ``function``
and ``items`` are picklable. ``"process"`` (default) uses a local process pool (its workers
die with the parent; an interrupted study terminates them at once),
``"serial"`` runs in this process, ``"dask"`` submits to a Dask distributed
scheduler (``scheduler = "tcp://host:8786"``, or a ``distributed.Client``).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Iterator

__all__ = ["EXECUTORS", "register_executor"]

Executor = Callable[[Callable, list, int | None, object], Iterator[tuple[object, object]]]
EXECUTORS: dict[str, Executor] = {}


def register_executor(name: str) -> Callable[[Executor], Executor]:
    """Decorator adding an executor to :data:`EXECUTORS`."""
    def deco(fn: Executor) -> Executor:
        EXECUTORS[name] = fn
        return fn
    return deco


@register_executor("serial")
def _serial(function: Callable, items: Iterable, workers, scheduler) -> Iterator:
    for item in items:
        yield item, function(item)


def _tagged(function: Callable, item):
    """``(item, function(item))``: a worker's result with the item it belongs to."""
    return item, function(item)


def _worker_start() -> None:
    """Set up a pool worker: it dies with its parent (a killed study leaves no workers behind; Linux
    ``PR_SET_PDEATHSIG``) and leaves Ctrl-C to the parent, which stops the pool at once."""
    import signal
    import sys

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if sys.platform.startswith("linux"):
        import ctypes

        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)   # 1 = PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            return
        if os.getppid() == 1:     # the parent died before prctl took effect
            os._exit(1)


#: thread-count variables of the BLAS / OpenMP libraries numpy and scipy load
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")


def _spawn_single_threaded(create):
    """``create()`` with the BLAS thread counts set to 1 for the processes it spawns (one worker per
    core: two workers each running two BLAS threads on two cores ran every point 46 % slower,
    benchmarks/bench_study.py); a value the user set is kept."""
    unset = [v for v in THREAD_VARIABLES if v not in os.environ]
    os.environ.update({v: "1" for v in unset})
    try:
        return create()
    finally:
        for v in unset:
            os.environ.pop(v, None)


@register_executor("process")
def _process(function: Callable, items: list, workers: int | None, scheduler) -> Iterator:
    import functools
    import multiprocessing

    n = workers or os.cpu_count() or 1
    # spawn: a clean interpreter per worker, safe with numba and BLAS threads
    pool = _spawn_single_threaded(lambda: multiprocessing.get_context("spawn").Pool(
        min(n, max(1, len(items))), initializer=_worker_start))
    try:
        yield from pool.imap_unordered(functools.partial(_tagged, function), items)
        pool.close()
    finally:
        pool.terminate()     # an interrupted study stops its workers now, not after their points
        pool.join()


@register_executor("dask")
def _dask(function: Callable, items: list, workers, scheduler) -> Iterator:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ImportError("the 'dask' executor needs dask.distributed: pip install 'vtcs[dist]'") from None
    if scheduler is None:
        raise ValueError("the 'dask' executor needs a scheduler address, e.g. --scheduler tcp://host:8786")
    own = not isinstance(scheduler, Client)
    client = Client(scheduler) if own else scheduler
    try:
        futures = client.map(function, items, pure=False)
        index = {f.key: item for f, item in zip(futures, items)}
        for fut in as_completed(futures):
            yield index[fut.key], fut.result()
    finally:
        if own:
            client.close()


def local_cluster(n_workers: int):
    """A Dask ``LocalCluster`` of ``n_workers`` single-threaded worker processes (``--dask-local N``);
    the caller closes it."""
    try:
        from distributed import LocalCluster
    except ImportError:
        raise ImportError("--dask-local needs dask.distributed: pip install 'vtcs[dist]'") from None
    if n_workers < 1:
        raise ValueError(f"--dask-local {n_workers}: need at least 1 worker")
    return _spawn_single_threaded(lambda: LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                                       dashboard_address=None))
