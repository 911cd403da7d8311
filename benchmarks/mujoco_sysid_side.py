"""mujoco.sysid's side of ``benchmarks/vs_mujoco_sysid.py``: its model, parameters, fit and step.

mujoco.sysid (shipped in the mujoco wheel, its extras installed by
``bash benchmarks/sysid_env.sh`` into ``build/sysid-extras``) identifies parameters of an
MJCF model by nonlinear least squares on rollouts. Used here as its documentation and
integration tests show: a ``ParameterDict`` whose ``Parameter`` modifiers write into an
``MjSpec``, one ``ModelSequences`` of measured control and state time series,
``build_residual_fn`` and ``optimize(optimizer="mujoco")``.

What a user has to supply, as the log gives it:

* the model: the simulator's own MJCF (graybox's ``build_model`` steps, one motor per joint),
  with the parameters to identify set to the initial guess;
* controls on the physics grid: a command held over a control period is passed as steps
  (mujoco.sysid interpolates controls linearly onto its timestep);
* state observations (``<joint>_qpos``, ``<joint>_qvel``) from the logged positions and
  velocities, cut into windows that each start from a logged state (whole 3 s episodes
  stop in a local minimum: see the shared notes).

Masses scale the body's inertia with them, as graybox's ``mass:<link>`` does (mujoco.sysid's
``body_inertia_param(..., InertiaType.Mass)`` raises a TypeError when applied).
"""

from __future__ import annotations

import contextlib
import io
import logging
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import torch

from graybox.data.log import Trajectory
from graybox.sim.build import model_spec
from graybox.spec import SystemSpec

EXTRAS = Path(__file__).resolve().parents[1] / "build" / "sysid-extras"
BOUNDS = {  # graybox's priors for the drive terms; masses within [0.1, 10] x nominal
    "armature": (0.0, 1.0),
    "damping": (0.0, 10.0),
    "friction": (0.0, 5.0),
}


def import_sysid():
    """Return ``mujoco.sysid`` with its extras on the path (appended: the venv's packages win).

    Raises:
        SystemExit: the extras are missing (the module is then empty), with the fix.
    """
    if EXTRAS.is_dir() and str(EXTRAS) not in sys.path:
        sys.path.append(str(EXTRAS))
    from mujoco import sysid

    if not hasattr(sysid, "optimize"):
        raise SystemExit("mujoco.sysid needs its extras: run `bash benchmarks/sysid_env.sh`")
    logging.getLogger("absl").setLevel(logging.ERROR)  # one warning per sequence otherwise
    return sysid


def simulator_mjspec(spec: SystemSpec) -> mujoco.MjSpec:
    """Return the ground-truth model of ``spec`` as an ``MjSpec``: the simulator's own
    (:func:`graybox.sim.build.model_spec` with its effects), which mujoco.sysid edits."""
    return model_spec(spec)


def write_parameter(mj: mujoco.MjSpec, name: str, value: float, nominal: dict) -> None:
    """Write graybox's parameter ``name`` (``mass:<link>``, ``armature:<joint>``,
    ``damping:<joint>``, ``friction:<joint>``) into ``mj``; ``nominal`` maps each link to its
    URDF (mass, full inertia)."""
    kind, target = name.split(":", 1)
    if kind == "mass":
        mass, inertia = nominal[target]
        body = mj.body(target)
        body.mass = value
        body.fullinertia = inertia * (value / mass)
    elif kind == "armature":
        mj.joint(target).armature = value
    elif kind == "damping":
        mj.joint(target).damping = [value, 0.0, 0.0]
    elif kind == "friction":
        mj.joint(target).frictionloss = value
    else:
        raise ValueError(f"mujoco.sysid's side has no setter for {name}")


@dataclass(frozen=True)
class SysidFit:
    """mujoco.sysid's result: identified values, the identified model, fit time [s]."""

    identified: dict[str, float]
    model: mujoco.MjModel
    seconds: float
    iterations: int


def fit(
    spec: SystemSpec,
    train: list[Trajectory],
    initial: dict[str, float],
    *,
    window: int = 50,
    max_iters: int = 100,
) -> SysidFit:
    """Identify ``initial``'s parameters of ``spec``'s MJCF from logged episodes.

    Args:
        spec: the system (its URDF and simulator settings).
        train: logged episodes with velocities, rows at ``spec.simulation.dt``.
        initial: graybox parameter name -> starting value (graybox's perturbed start).
        window: control periods per window, each starting from a logged state.
        max_iters: the optimizer's iteration limit.
    """
    sysid = import_sysid()
    mj = simulator_mjspec(spec)
    nominal = {b.name: (b.mass, np.array(b.fullinertia)) for b in mj.bodies if b.name != "world"}
    params = sysid.ParameterDict()
    for name, start in initial.items():
        kind, target = name.split(":", 1)
        lo, hi = (
            (0.1 * nominal[target][0], 10 * nominal[target][0]) if kind == "mass" else BOUNDS[kind]
        )
        params.add(
            sysid.Parameter(
                name,
                nominal=start,
                min_value=lo,
                max_value=hi,
                modifier=lambda s, p, n=name: write_parameter(s, n, p.value[0], nominal),
            )
        )
        params[name].value[:] = start
    model = mj.compile()
    sequences = _windows(sysid, spec, model, train, window)
    residual_fn = sysid.build_residual_fn(models_sequences=[sequences])
    start = time.perf_counter()
    with contextlib.redirect_stdout(io.StringIO()):  # it prints every iteration regardless
        found, result = sysid.optimize(
            initial_params=params,
            residual_fn=residual_fn,
            optimizer="mujoco",
            verbose=False,
            max_iters=max_iters,
        )
    seconds = time.perf_counter() - start
    identified = {n: float(found[n].value[0]) for n in initial}
    for n, v in identified.items():
        write_parameter(mj, n, v, nominal)
    iterations = len(result.extras.get("objective", ()))  # one entry per iteration
    return SysidFit(identified, mj.compile(), seconds, iterations)


def _windows(sysid, spec: SystemSpec, model, train: list[Trajectory], window: int):
    """One ``ModelSequences`` of ``window``-period pieces of every episode."""
    m = spec.simulation.substeps
    h = spec.simulation.timestep
    joints = spec.actuated_joints
    names = [f"{j}_qpos" for j in joints] + [f"{j}_qvel" for j in joints]
    labels, starts, controls, observed = [], [], [], []
    for e, tr in enumerate(train):
        for k0 in range(0, len(tr) - window, window):
            ks = np.arange(k0, k0 + window)
            held = np.repeat(tr.u[ks], m, axis=0)  # each command held over its period
            fine = np.arange(window * m) * h
            starts.append(sysid.create_initial_state(model, tr.q[k0], tr.v[k0]))
            controls.append(sysid.TimeSeries.from_control_names(fine, held, model))
            t = (ks + 1 - k0) * spec.simulation.dt
            x = np.concatenate([tr.q[ks + 1], tr.v[ks + 1]], axis=1)
            observed.append(sysid.TimeSeries.from_names(t, x, model, names))
            labels.append(f"episode {e} from {k0}")
    return sysid.ModelSequences(
        "arm",
        simulator_mjspec(spec),
        labels,
        starts,
        controls,
        observed,
        allow_missing_sensors=True,
    )


def mujoco_step(model: mujoco.MjModel, substeps: int):
    """Return ``step(x (B, nx), u (B, nu)) -> x_next`` that steps ``model`` ``substeps`` times
    per row (fresh constraint warm start, no applied forces), for ``rollout_rmse``."""
    data = mujoco.MjData(model)
    nq = model.nq

    def step(x: torch.Tensor, u: torch.Tensor) -> torch.Tensor:
        xs, us = x.detach().cpu().double().numpy(), u.detach().cpu().double().numpy()
        out = np.empty_like(xs)
        for i in range(xs.shape[0]):
            mujoco.mj_resetData(model, data)
            data.qpos[:], data.qvel[:] = xs[i, :nq], xs[i, nq:]
            data.ctrl[:] = us[i]
            for _ in range(substeps):
                mujoco.mj_step(model, data)
            out[i, :nq], out[i, nq:] = data.qpos, data.qvel
        return torch.from_numpy(out).to(x.dtype)

    return step
