"""graybox's batched C calls over threads (graybox.torchop.threads): the same bits for every
thread count, a broadcast input's cotangent summed in row order, and bad counts refused."""

import threading

import casadi as cs
import numpy as np
import pytest
import torch
from conftest import pendulum_samples

from graybox.errors import UsageError
from graybox.torchop import c_backend, threads


@pytest.fixture
def thread_count():
    """Restore graybox's thread setting after the test."""
    yield threads.set_threads
    threads.set_threads(None)


def test_shares_cover_the_rows_in_whole_blocks():
    """Contiguous shares, whole blocks but the last, no empty one, none below ``least``."""
    assert threads.shares(13, 3, 4) == [(0, 4), (4, 4), (8, 5)]
    assert threads.shares(13, 8, 4) == [(0, 4), (4, 4), (8, 4), (12, 1)]
    assert threads.shares(64, 8, least=16) == [(0, 16), (16, 16), (32, 16), (48, 16)]
    assert threads.shares(10, 4, least=100) == [(0, 10)]
    assert threads.shares(0, 2) == []
    for rows, n in ((1, 1), (7, 2), (100, 7)):
        parts = threads.shares(rows, n)
        assert sum(c for _, c in parts) == rows
        assert all(a + c == b for (a, c), (b, _) in zip(parts, parts[1:]))


def test_the_white_box_op_gives_the_same_bits_on_any_thread_count(monkeypatch, thread_count):
    """Outputs and every input's cotangent (the broadcast theta's too: summed in row order)
    are bit-identical on 1, 2 and 3 threads; gradcheck holds when the batch is split."""
    ps, op, x, u, _, _ = pendulum_samples(37)
    monkeypatch.setattr(c_backend, "SHARE_WORK", 1)  # split even this small step
    theta = torch.tensor(ps.theta_nominal)
    results = []
    for n in (1, 2, 3):
        thread_count(n)
        assert len(op._shares(37)) == n  # the batch is split n ways
        inputs = [t.clone().requires_grad_() for t in (x, u, theta)]
        y = op(*inputs)
        (y * torch.linspace(-1, 1, y.shape[1], dtype=y.dtype)).sum().backward()
        results.append((y.detach(), [t.grad for t in inputs]))
    for y, grads in results[1:]:
        assert torch.equal(y, results[0][0])
        for g, ref in zip(grads, results[0][1]):
            assert torch.equal(g, ref)
    assert torch.count_nonzero(results[0][1][2]) > 0  # theta's cotangent is not trivially 0
    small = [t[:5].clone().requires_grad_() for t in (x, u)] + [theta.clone().requires_grad_()]
    assert torch.autograd.gradcheck(lambda *a: op(*a), small, eps=1e-6, atol=1e-6)


@pytest.mark.parametrize("bad", [0, -2, 1.5, True, "4"])
def test_a_thread_count_that_is_no_integer_of_at_least_one_is_refused(bad, thread_count):
    with pytest.raises(UsageError, match="threads"):
        thread_count(bad)


def test_graybox_threads_from_the_environment(monkeypatch):
    monkeypatch.setenv("GRAYBOX_THREADS", "3")
    assert threads.get_threads() == 3
    monkeypatch.setenv("GRAYBOX_THREADS", "0")
    with pytest.raises(UsageError, match="GRAYBOX_THREADS"):
        threads.get_threads()
    monkeypatch.setenv("GRAYBOX_THREADS", "many")
    with pytest.raises(UsageError, match="GRAYBOX_THREADS"):
        threads.get_threads()
    monkeypatch.delenv("GRAYBOX_THREADS")
    assert threads.get_threads() >= 1


def test_shares_run_in_order_and_a_nested_call_stays_on_its_thread():
    """Results come back in the shares' order; a call from a pool thread runs its shares
    there (with one pool thread busy waiting, handing them to the pool would never return)."""

    names = []

    def inner(start, n):
        names.append((start, threading.current_thread().name))
        return start + 10 * n

    def outer(start, n):
        return sum(threads.run_shares(inner, [(start, n), (start + n, n)]))

    assert threads.run_shares(inner, [(0, 1), (1, 2), (3, 3)]) == [10, 21, 33]
    names.clear()
    assert threads.run_shares(outer, [(0, 1), (1, 1)]) == [10 + 11, 11 + 12]
    on_pool = {start for start, name in names if name.startswith(threads.PREFIX)}
    assert on_pool == {1, 2}  # outer's second share and both of its nested shares: one thread
    assert len({name for start, name in names if start in on_pool}) == 1
    assert threads.run_shares(inner, []) == []


def test_an_op_without_instructions_runs():
    """A step whose outputs are structural zeros (no SX instructions) still evaluates."""
    op = c_backend.COp(cs.Function("zeros", [cs.SX.sym("x", 3)], [cs.SX(2, 1)]))
    assert torch.equal(op(torch.ones(4, 3, dtype=torch.float64)), torch.zeros(4, 2))


def test_numpy_integers_count_and_the_environment_needs_digits(monkeypatch, thread_count):
    thread_count(np.int64(2))
    assert threads.get_threads() == 2 and type(threads.get_threads()) is int
    thread_count(None)
    monkeypatch.setenv("GRAYBOX_THREADS", "\u00b2")  # a digit to str.isdigit, not to int
    with pytest.raises(UsageError, match="GRAYBOX_THREADS"):
        threads.get_threads()
