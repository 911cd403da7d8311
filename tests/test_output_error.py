"""Output-error velocities of position-only logs (graybox.data.output_error) against oracles."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from conftest import pendulum_samples

from graybox.data.output_error import SCHEDULE, fit_velocities, window_rows
from graybox.nn import perturbed_theta


@pytest.fixture(scope="module")
def pendulum_log():
    """(step, ParameterSet, x, u, x_next) of two 60-period episodes of the double pendulum's
    nominal 10 ms step under random torques: exact positions and velocities."""
    ps, op, *_ = pendulum_samples(1)

    def step(x, u, theta):
        with torch.no_grad():
            rows = torch.as_tensor(theta, dtype=torch.float64).expand(len(x), -1)
            return op(torch.from_numpy(x), torch.from_numpy(u), rows).numpy()

    rng = np.random.default_rng(0)
    xs, us, nexts = [], [], []
    for _ in range(2):
        state = np.r_[rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2)][None]
        for _ in range(60):
            u = rng.uniform(-1, 1, (1, 2))
            following = step(state, u, ps.theta_nominal)
            xs.append(state[0]), us.append(u[0]), nexts.append(following[0])
            state = following
    return step, ps, np.array(xs), np.array(us), np.array(nexts)


def test_windows_are_consecutive_and_do_not_cross_episodes(pendulum_log):
    """Windows of 5 linked rows, none across the break between the 60-row episodes."""
    _, _, x, _, x_next = pendulum_log
    starts = window_rows(x, x_next, nq=2, length=5)
    np.testing.assert_array_equal(starts, [*range(0, 60, 5), *range(60, 120, 5)])
    assert len(window_rows(x[:4], x_next[:4], nq=2, length=5)) == 0
    x_gap = x.copy()
    x_gap[7, 0] += 1e-3  # row 6 -> 7 no longer linked
    starts = window_rows(x_gap, x_next, nq=2, length=5)
    assert starts[:3].tolist() == [0, 7, 12]  # rows 5-9 would cross the break
    assert all(s + 5 <= 7 or s >= 7 for s in starts)


def test_exact_positions_give_the_true_velocities_and_theta(pendulum_log):
    """From velocities 0.05 rad/s RMS off and masses ±30 % off, the fit to the exact
    positions finds the true velocities (to 1e-6) and masses (to 1e-6), keeps the positions,
    and leaves the transitions chained (x_next[i] == x[i+1] within an episode)."""
    step, ps, x, u, x_next = pendulum_log
    rng = np.random.default_rng(1)
    noisy_x, noisy_next = x.copy(), x_next.copy()
    noise = 0.05 * rng.normal(size=(len(x) + 1, 2))
    noisy_x[:, 2:] += noise[:-1]
    noisy_next[:, 2:] += noise[1:]
    noisy_next[59, 2:] = x_next[59, 2:] + 0.05  # the episode's end: not linked to row 60
    theta0 = perturbed_theta(ps, 0.3, torch.Generator().manual_seed(2)).numpy()
    fx, fnext, theta, record = fit_velocities(step, noisy_x, u, noisy_next, 2, theta0)
    np.testing.assert_allclose(fx[:, 2:], x[:, 2:], atol=1e-6)
    np.testing.assert_allclose(fnext[:, 2:], x_next[:, 2:], atol=1e-6)
    np.testing.assert_allclose(ps.physical(theta), ps.nominal, rtol=1e-6)
    np.testing.assert_array_equal(fx[:, :2], x[:, :2])
    np.testing.assert_array_equal(
        fnext[:-1][[i != 59 for i in range(119)]], fx[1:][[i != 59 for i in range(119)]]
    )
    assert record.windows == 24 and record.rows == 120 and record.steps >= 1
    assert record.cost_after < 1e-12 < record.cost_before


def test_a_log_without_a_window_is_returned_unchanged(pendulum_log):
    """Fewer rows than a window: nothing to fit, the inputs back as they were."""
    step, ps, x, u, x_next = pendulum_log
    fx, fnext, theta, record = fit_velocities(step, x[:3], u[:3], x_next[:3], 2, ps.theta_nominal)
    np.testing.assert_array_equal(fx, x[:3])
    np.testing.assert_array_equal(theta, ps.theta_nominal)
    assert record.windows == 0 and record.steps == 0


def test_a_fit_over_its_budget_is_skipped(pendulum_log):
    """With a budget below the estimated time nothing is fitted and the record says so."""
    step, ps, x, u, x_next = pendulum_log
    noisy_next = x_next.copy()
    noisy_next[:, 2:] += 0.01  # velocities off, positions (the windows' links) as logged
    fx, fnext, theta, record = fit_velocities(
        step, x, u, noisy_next, 2, ps.theta_nominal, max_seconds=0.0
    )
    np.testing.assert_array_equal(fnext, noisy_next)
    np.testing.assert_array_equal(fx, x)
    assert record.skipped and record.steps == 0 and record.estimated_seconds > 0


def test_convergence_is_reported(pendulum_log):
    """Stopped by the iteration cap (one step per window length) far from the optimum: not
    converged (the sysid then keeps Savitzky–Golay's velocities); run to the end: converged."""
    step, ps, x, u, x_next = pendulum_log
    noisy_x = x.copy()
    noisy_x[:, 2:] += 0.05
    theta0 = perturbed_theta(ps, 0.3, torch.Generator().manual_seed(2)).numpy()
    *_, capped = fit_velocities(step, noisy_x, u, x_next, 2, theta0, iterations=1)
    *_, full = fit_velocities(step, noisy_x, u, x_next, 2, theta0)
    assert capped.steps == len(SCHEDULE) and not capped.converged
    assert full.converged and full.cost_after < 1e-6 * capped.cost_after


def test_one_window_length_alone_fits_too(pendulum_log):
    """The schedule's last length alone (no windows of 2 first) reaches the same exact fit, and
    its record counts that length's windows."""
    step, ps, x, u, x_next = pendulum_log
    noisy_x = x.copy()
    noisy_x[:, 2:] += 0.05
    theta0 = perturbed_theta(ps, 0.3, torch.Generator().manual_seed(2)).numpy()
    fx, _, theta, single = fit_velocities(step, noisy_x, u, x_next, 2, theta0, lengths=(5,))
    *_, scheduled = fit_velocities(step, noisy_x, u, x_next, 2, theta0)
    np.testing.assert_allclose(ps.physical(theta), ps.nominal, rtol=1e-6)
    np.testing.assert_allclose(fx[:, 2:], x[:, 2:], atol=1e-6)
    assert single.converged and scheduled.converged and single.windows == scheduled.windows == 24
