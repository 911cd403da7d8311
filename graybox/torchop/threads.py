"""Batched C calls shared among threads: one process-wide pool, and the shares of a batch.

ctypes releases the GIL while a C function runs, so threads that each call a compiled
function on their own rows of a batch run on separate cores. The rows are independent in
every graybox kernel (a white-box step per row, a rollout per sample), so the split changes
no result, only where it is computed.

How many threads: :func:`get_threads`, by default the cores this process may use (or the
environment variable ``GRAYBOX_THREADS``), set with :func:`set_threads`. It is graybox's own
setting, apart from torch's: graybox's networks are small, and torch at one thread beside
graybox's threads is the fast combination (a busy torch pool spins on the cores the white
box needs). Workers of a parallel sweep set both to 1.
"""

from __future__ import annotations

import operator
import os
import re
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from functools import cache

from graybox.errors import UsageError


def shares(rows: int, threads: int, block: int = 1, least: int = 1) -> list[tuple[int, int]]:
    """Return (first row, count) of each thread's contiguous share of ``rows``: whole blocks
    of ``block`` rows, as even as they go, none empty, and no more shares than leave each
    ``least`` rows (a share smaller than that costs more to hand out than it saves)."""
    blocks = -(-rows // block)
    n = max(1, min(threads, blocks, rows // max(least, 1)))
    cuts = [block * (blocks * i // n) for i in range(n + 1)]
    cuts[-1] = rows
    return [(a, b - a) for a, b in zip(cuts, cuts[1:]) if b > a]


def run_shares(call: Callable[[int, int], int], parts: Sequence[tuple[int, int]]) -> list[int]:
    """Return ``call(first, count)`` of every share, in order of ``parts``: the first on the
    calling thread, the others on the pool's. Called from a pool thread, or once the pool is
    shut down (at interpreter exit), all run on the calling thread (a nested call must not
    wait for the threads that wait for it)."""
    if len(parts) < 2 or threading.current_thread().name.startswith(PREFIX):
        return [call(*p) for p in parts]
    try:
        futures = [pool(len(parts) - 1).submit(call, *p) for p in parts[1:]]
    except RuntimeError:  # "cannot schedule new futures after (interpreter) shutdown"
        return [call(*p) for p in parts]
    first = call(*parts[0])
    return [first, *(f.result() for f in futures)]


_threads: int | None = None  # set_threads's count; None: the default


def get_threads() -> int:
    """Return the threads of graybox's batched C calls (see the module docstring)."""
    if _threads is not None:
        return _threads
    env = os.environ.get("GRAYBOX_THREADS", "")
    if env:
        value = int(env) if re.fullmatch(r"\s*[0-9]+\s*", env) else env
        return check_threads(value, "GRAYBOX_THREADS")
    return _cores(os.getpid())


@cache
def _cores(pid: int) -> int:
    """The cores this process may use (once per process: it is asked on every C call)."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()


def set_threads(threads: int | None) -> None:
    """Set the threads of graybox's batched C calls (None: back to the default)."""
    global _threads
    _threads = None if threads is None else check_threads(threads)


def check_threads(threads, what: str = "threads") -> int:
    """Return ``threads`` as an int if it is an integer >= 1 (numpy's too), else raise a
    UsageError naming ``what``."""
    try:
        count = operator.index(threads) if not isinstance(threads, bool) else 0
    except TypeError:
        count = 0
    if count < 1:
        raise UsageError(f"{what} must be an integer >= 1, got {threads!r}")
    return count


def pool(workers: int) -> ThreadPoolExecutor:
    """Return this process's pool, with at least ``workers`` threads: one pool, replaced by a
    larger one when a call needs more (a forked child gets its own: it inherits the parent's
    pool without its threads)."""
    global _pool
    with _pool_lock:
        pid, size, executor = _pool
        if pid != os.getpid() or size < workers:
            if pid == os.getpid() and executor is not None:
                executor.shutdown(wait=False)  # its queued shares still run
            executor = ThreadPoolExecutor(workers, thread_name_prefix=PREFIX)
            _pool = (os.getpid(), workers, executor)
        return executor


PREFIX = "graybox_c"  # the pool threads' names
_pool: tuple[int, int, ThreadPoolExecutor | None] = (-1, 0, None)  # (pid, workers, pool)
_pool_lock = threading.Lock()
