"""Independent fits as Ray tasks: a quiet local Ray or a cluster, results as they finish.

Each call ``fn(*args)`` becomes one Ray task with ``num_cpus=1`` that runs with one torch
thread (the networks are small: one thread per fit and one fit per core is fastest).
Top-level :class:`ray.ObjectRef` arguments (a test set put once) are resolved by Ray.
"""

from __future__ import annotations

import contextlib
import logging
import socket
from collections.abc import Callable, Iterator, Sequence

from graybox.errors import GrayboxError


class ClusterUnavailable(GrayboxError):
    """Ray could not start locally or connect to the given address."""

    def __init__(self, address: str | None, message: str):
        self.address = address
        where = f"the Ray cluster at {address}" if address else "a local Ray"
        first = message.strip().splitlines()[0] if message.strip() else "unknown error"
        super().__init__(f"cannot start {where}: {first}")


class TasksFailed(GrayboxError):
    """Some tasks raised; their runs are missing from the results (a rerun retries them)."""

    def __init__(self, failures: Sequence[tuple[object, str]], total: int):
        self.failures = list(failures)
        what, message = self.failures[0]
        super().__init__(f"{len(self.failures)} of {total} tasks failed; first: {what}: {message}")


@contextlib.contextmanager
def ray_session(address: str | None = None, workers: int | None = None) -> Iterator[None]:
    """Use a running Ray, start a local one, or connect to ``address``; shut down what we start.

    Args:
        address: None for a local Ray on this machine's cores (or the Ray this process already
            runs), "auto", "host:port" or "ray://host:port".
        workers: local Ray's CPUs (None: all cores); ignored when connecting.

    Raises:
        ClusterUnavailable: the address does not answer or Ray does not start.
    """
    import ray

    if address is None and ray.is_initialized():
        yield
        return
    if address not in (None, "auto"):
        _check_reachable(address)
    kwargs = dict(include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    if address is None and workers is not None:
        kwargs["num_cpus"] = workers
    try:
        ray.init(address=address, **kwargs)
    except Exception as exc:  # ray raises ConnectionError, RuntimeError, ValueError, ...
        raise ClusterUnavailable(address, f"{type(exc).__name__}: {exc}") from exc
    try:
        yield
    finally:
        ray.shutdown()


def _check_reachable(address: str, timeout: float = 3.0) -> None:
    """Raise ClusterUnavailable fast if ``host:port`` refuses TCP (Ray itself retries long)."""
    hostport = address.split("://", 1)[-1]
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        raise ClusterUnavailable(address, "expected host:port, ray://host:port or auto")
    try:
        socket.create_connection((host, int(port)), timeout=timeout).close()
    except OSError as exc:
        raise ClusterUnavailable(address, f"{exc.strerror or exc}") from None


def _call(fn, *args):
    import torch

    from graybox.torchop.threads import set_threads

    torch.set_num_threads(1)  # one worker per core: torch and graybox's C calls on one thread
    set_threads(1)
    return fn(*args)


def run_tasks(
    calls: Sequence[tuple[Callable, tuple]],
    on_result: Callable[[int, object], None],
    *,
    max_in_flight: int | None = None,
) -> None:
    """Run each ``fn(*args)`` of ``calls`` as a Ray task; ``on_result(i, value)`` as they finish.

    Needs a Ray session (:func:`ray_session`). Tasks that raise are collected and reported
    together once every other task has finished; Ctrl-C cancels the tasks in flight.

    Args:
        max_in_flight: at most this many tasks submitted at once (None: all).

    Raises:
        TasksFailed: one or more tasks raised.
    """
    import ray

    remote = ray.remote(num_cpus=1, max_retries=0)(_call)
    pending = list(range(len(calls)))[::-1]
    limit = max_in_flight or len(calls)
    flight: dict = {}
    failures = []
    try:
        while pending or flight:
            while pending and len(flight) < limit:
                i = pending.pop()
                fn, args = calls[i]
                flight[remote.remote(fn, *args)] = i
            (ref,), _ = ray.wait(list(flight), num_returns=1)
            i = flight.pop(ref)
            try:
                value = ray.get(ref)
            except ray.exceptions.RayError as exc:
                cause = getattr(exc, "cause", None) or exc
                line = f"{type(cause).__name__}: {cause}".splitlines()[0]
                failures.append((calls[i][1][0], line))
                continue
            on_result(i, value)
    except KeyboardInterrupt:
        for ref in flight:
            ray.cancel(ref, force=True)
        raise
    if failures:
        raise TasksFailed(failures, len(calls))
