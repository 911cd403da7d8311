"""Optimal excitation: the Fourier trajectory whose base regressor is best conditioned.

The design variables are every actuated joint's coefficients ``x_j = (q0, a_1..a_H, b_1..b_H)``
(:mod:`graybox.excite.fourier`; the trajectory starts and ends at rest by construction). At
``design_samples`` times the trajectory must keep within the limits, tightened by ``margin``:
position and velocity (linear in x) and the nominal model's inverse-dynamics effort
``u = Y(q, v, a) theta_nominal`` (Pinocchio's RNEA, through the regressor so that its
derivatives come with it). SLSQP minimizes the criterion from ``starts`` random feasible
trajectories; the gradient is exact in the coefficients and uses forward differences of the
regressor in q and v (:func:`graybox.excite.regressor.regressor_derivatives`).

The criteria (cond, logdet, eigmin, trace) are :class:`~graybox.excite.problem.Criterion`'s;
every design reports its condition number and log det. The result is then checked on the
output grid (every ``dt``) and, where it overshoots a limit between design samples, its
oscillation is shrunk about ``q0`` until it keeps every limit.

The reference is the median over ``random_trajectories`` random Fourier trajectories: normal
coefficients with the rest constraints projected out, each joint's oscillation scaled to its
position and velocity limits, then all scaled down together until the effort keeps its limit.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import scipy.optimize

from graybox.excite.baseline import random_coefficients, shrink_to_fit
from graybox.excite.fourier import FourierBasis, check_sampling
from graybox.excite.limits import LimitError, Limits, rest_position
from graybox.excite.problem import Criterion, Problem, criteria
from graybox.excite.regressor import (
    BaseParameters,
    Layout,
    base_parameters,
    random_states,
    regressor,
)

DESIGN_SAMPLES_PER_PERIOD = 12  # design samples per period of the highest harmonic
MAX_DESIGN_SAMPLES = 400


@dataclass(frozen=True)
class DesignOptions:
    """How to design: the basis, the output grid, the optimizer.

    Attributes:
        harmonics, base_frequency [Hz], duration [s]: the Fourier basis.
        dt: output sample period [s].
        criterion: what to minimize.
        starts: random feasible starts of SLSQP; iterations: its iteration limit per start.
        random_trajectories: how many random trajectories make the reference median.
        margin: fraction by which the design tightens every limit.
        seed: the random generator's seed.
    """

    harmonics: int = 5
    base_frequency: float = 0.1
    duration: float = 10.0
    dt: float = 0.01
    criterion: Criterion = Criterion.CONDITION
    starts: int = 3
    iterations: int = 100
    random_trajectories: int = 20
    margin: float = 0.03
    seed: int = 0

    def basis(self) -> FourierBasis:
        """Return the basis; raise UsageError for a bad one (see ``check_basis``)."""
        basis = FourierBasis(self.harmonics, self.base_frequency, self.duration)
        check_sampling(basis, self.dt)
        return basis

    def output_times(self) -> np.ndarray:
        return np.linspace(0.0, self.duration, int(round(self.duration / self.dt)) + 1)

    def design_times(self) -> np.ndarray:
        top = self.harmonics * self.base_frequency
        n = int(np.ceil(DESIGN_SAMPLES_PER_PERIOD * top * self.duration)) + 1
        return np.linspace(0.0, self.duration, min(max(n, 20), MAX_DESIGN_SAMPLES))


@dataclass(frozen=True)
class Trajectory:
    """A sampled joint trajectory of the actuated joints.

    Attributes:
        t: times [s], shape (N,); q, v, a: positions, velocities, accelerations, (N, n);
        u: the nominal model's feedforward torque (RNEA) [N m or N], (N, n);
        coefficients: the Fourier coefficients, (n, 2 H + 1).
    """

    t: np.ndarray
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    u: np.ndarray
    coefficients: np.ndarray


@dataclass(frozen=True)
class Design:
    """A designed trajectory and how it compares with random ones (on the output grid)."""

    trajectory: Trajectory
    condition_number: float
    log_det: float
    random_condition_numbers: np.ndarray
    random_log_dets: np.ndarray
    usage: dict[str, float]
    base: BaseParameters
    seconds: float
    criterion: Criterion = Criterion.CONDITION

    @property
    def random_median(self) -> float:
        return float(np.median(self.random_condition_numbers))


def feedforward(layout: Layout, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Return the nominal model's inverse dynamics (pin.rnea) at the actuated joints, (N, n)."""
    model, data = layout.model, layout.model.createData()
    qf, vf, af = layout.configuration(q), layout.velocity(v), layout.velocity(a)
    rows = list(layout.idx_v)
    return np.array([pin.rnea(model, data, qf[i], vf[i], af[i])[rows] for i in range(len(q))])


def experiment_base(layout: Layout, limits: Limits, *, seed: int) -> BaseParameters:
    """Return the base parameters of the layout's regressor at random states within limits."""
    n = max(200, 3 * layout.n_columns // len(layout.joints))
    q, v, a = random_states(layout, limits.lower, limits.upper, limits.velocity, n, seed=seed)
    y = regressor(layout, q, v, a)
    return base_parameters(y.reshape(-1, layout.n_columns))


def design_excitation(layout: Layout, limits: Limits, options: DesignOptions) -> Design:
    """Design the trajectory (see the module docstring) and measure it against random ones.

    Raises:
        UsageError: a basis the options cannot build (too short a duration, no harmonics,
            too coarse a dt).
        LimitError: limits within which no position can even be held still, or no
            trajectory found that keeps them on the output grid.
    """
    t0 = time.perf_counter()
    basis = options.basis()
    base = experiment_base(layout, limits, seed=options.seed)
    rest = rest_position(layout, limits, seed=options.seed)
    problem = Problem(
        layout,
        basis,
        limits.shrunk(options.margin),
        base,
        options.criterion,
        options.design_times(),
    )
    rng = np.random.default_rng(options.seed)
    randoms = [random_coefficients(problem, rest, rng) for _ in range(options.random_trajectories)]
    best_f, best_x = np.inf, None
    for _ in range(options.starts):
        f, x = _optimize(problem, random_coefficients(problem, rest, rng), options.iterations)
        if f < best_f:
            best_f, best_x = f, x
    times = options.output_times()
    coefficients = fit_output(layout, basis, limits, best_x.reshape(problem.n, problem.m), times)
    traj = trajectory(layout, basis, coefficients, times)
    usage = limits.usage(traj.q, traj.v, traj.u)
    if max(usage.values()) > 1.0 + 1e-9:  # only if even the offset alone breaks a limit
        worst = max(usage, key=usage.get)
        raise LimitError(
            f"no trajectory found within the {worst} limits (it uses {usage[worst]:.2f} x "
            "the limit); widen the limits or try another --seed"
        )
    cond, logdet = trajectory_criteria(layout, base, traj)
    reference = [
        trajectory_criteria(
            layout, base, trajectory(layout, basis, x.reshape(problem.n, problem.m), times)
        )
        for x in randoms
    ]
    return Design(
        trajectory=traj,
        condition_number=cond,
        log_det=logdet,
        random_condition_numbers=np.array([r[0] for r in reference]),
        random_log_dets=np.array([r[1] for r in reference]),
        usage=usage,
        base=base,
        seconds=time.perf_counter() - t0,
        criterion=options.criterion,
    )


def _optimize(problem: Problem, x0: np.ndarray, iterations: int) -> tuple[float, np.ndarray]:
    """Return (criterion, coefficients) of SLSQP from the feasible x0; x0 itself if SLSQP
    ends outside the limits or no better."""
    f0 = problem.objective(x0)[0]
    res = scipy.optimize.minimize(
        problem.objective,
        x0,
        jac=True,
        method="SLSQP",
        constraints=[{"type": "ineq", "fun": problem.constraints, "jac": problem.jacobian}],
        options={"maxiter": iterations, "ftol": 1e-7},
    )
    x = np.asarray(res.x, float)
    f = problem.objective(x)[0]
    if not np.all(problem.constraints(x) >= -1e-6) or not f < f0:
        return f0, x0
    return f, x


def trajectory(
    layout: Layout, basis: FourierBasis, coefficients: np.ndarray, times: np.ndarray
) -> Trajectory:
    """Return the trajectory of coefficients (n, 2H + 1) sampled at times [s]."""
    bq, bv, ba = basis.matrices(times)
    q, v, a = bq @ coefficients.T, bv @ coefficients.T, ba @ coefficients.T
    return Trajectory(times.copy(), q, v, a, feedforward(layout, q, v, a), coefficients.copy())


def trajectory_criteria(
    layout: Layout, base: BaseParameters, traj: Trajectory
) -> tuple[float, float]:
    """Return (condition number, log det(W^T W / rows)) of a trajectory's base regressor."""
    y = regressor(layout, traj.q, traj.v, traj.a)[..., list(base.independent)]
    return criteria(y.reshape(-1, base.rank))


def fit_output(
    layout: Layout, basis: FourierBasis, limits: Limits, coefficients: np.ndarray, times: np.ndarray
) -> np.ndarray:
    """Return the coefficients with the oscillation shrunk (if need be) so that the trajectory
    keeps every limit on the output grid, not only at the design samples."""

    def fits(x: np.ndarray) -> bool:
        traj = trajectory(layout, basis, x.reshape(coefficients.shape), times)
        return max(limits.usage(traj.q, traj.v, traj.u).values()) <= 1.0

    return shrink_to_fit(coefficients, fits)
