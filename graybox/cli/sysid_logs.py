"""`graybox sysid --data/--test`: the files a user gives, as the pipeline's transitions.

Argument handling only; the work is :func:`graybox.data.log_load.load_transitions`.
"""

from __future__ import annotations

import argparse
import math
import sys

from graybox.cli.run_settings import file_digest

# graybox.data.derivatives.VelocityEstimator's values (a test checks they agree); not imported
# here, so that building the parser does not import scipy and MuJoCo.
VELOCITY_ESTIMATORS = ("savgol", "central")
MODEL = "model"  # Savitzky–Golay, then graybox.sysid.velocities (not imported here: see above)
AUTO = "auto"  # MODEL where the white box allows it within AUTO_BUDGET, else Savitzky–Golay
AUTO_BUDGET = 1800.0  # s: the most the refit may be estimated to take under AUTO (a bound:
# the estimate counts every LM step of both window lengths; UR5 and Panda took far less)


def add_data_arguments(p: argparse.ArgumentParser) -> None:
    """Add ``--data``, ``--test``, ``--input-delay`` and ``--velocity`` to ``p``."""
    p.add_argument(
        "--data",
        help="training data, FILE[,FILE...]: NPZ transitions (x, u, x_next[, mode]) or "
        "trajectory logs (CSV, or NPZ, with t, q:<coord>, u:<joint>[, v:<coord>, episode]), "
        "resampled onto --dt (default: the spec's, or a log's median period)",
    )
    p.add_argument(
        "--test",
        help="test data, as --data (default: simulated, or 20%% of --data without a simulator, "
        "in whole windows of 64 consecutive transitions where --data are trajectories)",
    )
    p.add_argument(
        "--input-delay",
        default="0",
        help="logs: the input's delay in periods, N or auto (picked in 0..4 by held-out error)",
    )
    p.add_argument(
        "--velocity",
        choices=(*VELOCITY_ESTIMATORS, MODEL, AUTO),
        default=AUTO,
        help="logs without v: columns: how velocities are estimated from positions (model: "
        "Savitzky–Golay, then the training log's velocities refitted by the white box's "
        "output-error fit to the positions; auto, the default: model where the white box has "
        f"one step for every mode and the refit is estimated at <= {AUTO_BUDGET:.0f} s, else "
        "savgol; see docs/noisy_log.md)",
    )


def _say(line: str) -> None:
    print(line, file=sys.stderr)


def log_options(args, spec, train=None, logs: bool = True):
    """Return the :class:`~graybox.data.log_load.LogOptions` of ``args`` for ``spec``; a test
    log takes the input delay the training data used (``train.meta``) unless it is given.
    ``logs``: the files are logs (their continuous joints' angles are named from the URDF)."""
    from graybox.data.derivatives import VelocityEstimator
    from graybox.data.log_load import LogOptions, parse_input_delay

    delay = parse_input_delay(getattr(args, "input_delay", "0"))
    if train is not None and delay == "auto" and "input_delay_steps" in train.meta:
        delay = int(train.meta["input_delay_steps"])
    dt = args.dt if args.dt else spec.simulation.dt
    return LogOptions(
        dt=float(dt),
        dt_label="--dt" if args.dt else f"{spec.name}'s dt",
        input_delay=delay,
        velocity=VelocityEstimator(_derivative(getattr(args, "velocity", None))),
        drop_nonfinite=args.drop_nonfinite,
        angles=_angles(spec) if logs else (),
    )


def _derivative(velocity: str | None) -> str:
    """The derivative estimator a ``--velocity`` starts from (model, auto: Savitzky–Golay)."""
    return VELOCITY_ESTIMATORS[0] if velocity in (None, MODEL, AUTO) else velocity


def load_data(args, spec, paths: str, train=None):
    """Return (transitions of ``paths`` for ``spec``, rows dropped as non-finite).

    Raises:
        GrayboxError: a file that cannot be used (one line naming it and the column or row).
    """
    from graybox.data import ops as D
    from graybox.data.log import is_log
    from graybox.data.log_load import load_transitions, split_paths

    names: tuple = ((), ())  # transition files need no names
    logs = any(is_log(p) for p in split_paths(paths))
    if logs:
        from graybox.sim.simulator import spec_state_names

        names = (spec_state_names(spec), tuple(spec.actuated_joints))
    data = load_transitions(paths, *names, log_options(args, spec, train, logs))
    data, dropped = D.finite(data, paths, args.drop_nonfinite)
    log = data.meta.get("log")
    velocity = getattr(args, "velocity", None)
    if log and train is None and velocity in (MODEL, AUTO) and log["velocities"] != "logged":
        data = _model_velocities(args, spec, data, paths, velocity == AUTO)
        log = data.meta["log"]
    if log:
        dropped += log["dropped_nonfinite_rows"]
        how = "logged" if log["velocities"] == "logged" else _estimated(log)
        auto = f" (auto; held-out errors {_errors(log)})" if log["delay_errors"] else ""
        _say(
            f"{paths}: {log['rows']} rows in {log['pieces']} episode piece(s) -> {len(data)} "
            f"transitions at dt {data.meta['dt']:g} s; velocities {how}; input delay "
            f"{data.meta['input_delay_steps']} period(s){auto}"
        )
        if log.get("ignored_columns"):
            _say(
                f"{paths}: columns ignored (none of {spec.name}'s): "
                + ", ".join(log["ignored_columns"])
            )
    _warn_saturation(spec, data, paths)
    return data, dropped


def _warn_saturation(spec, data, paths: str) -> None:
    """One line naming the actuated joints whose logged effort exceeds their limit (the white
    box's effort limit where it has one, else the spec's, else the URDF's ``<limit effort>``):
    a drive that saturates applies less than the log says, and a white box without that
    limit does not fit it."""
    from graybox.data.ops import effort_excess

    joints = tuple(spec.actuated_joints)
    if not joints or data.u.shape[1] < len(joints):
        return
    limits, saturating = _effort_limits(spec)
    excess = effort_excess(data.u[:, : len(joints)], joints, limits)
    if not excess:
        return
    each = ", ".join(
        f"u:{joint} on {share:.1%} of the rows (largest {largest:.4g} > {limit:g})"
        for joint, limit, share, largest in excess
    )
    if all(saturating[joint] for joint, *_ in excess):
        then = "the white box's drives saturate there (effort limits)"
    else:
        how = "--saturate" if not spec.path else "[whitebox] effort_limits"
        then = (
            "a drive that saturates applies less than the log says: log the applied "
            f"effort if the robot reports it, or let the white box saturate ({how})"
        )
    _say(f"{paths}: efforts beyond the effort limits: {each}; {then}")


def _effort_limits(spec) -> tuple[list[float], dict[str, bool]]:
    """Each actuated joint's effort limit (inf where none) and whether the white box
    saturates there (:func:`graybox.kinds.physics.effort_limit`)."""
    from graybox.kinds.physics import effort_limit
    from graybox.robot import Robot

    model = Robot.from_urdf(spec.urdf, root_joint=spec.root_joint).model
    limits, saturating = [], {}
    for act in spec.actuators:
        joint = model.joints[model.getJointId(act.joint)]
        urdf = float(model.effortLimit[joint.idx_v]) if joint.nv == 1 else 0.0
        own = effort_limit(spec, act.joint, urdf)
        saturating[act.joint] = math.isfinite(own)
        fallback = act.limit if math.isfinite(act.limit) else (urdf or math.inf)
        limits.append(own if math.isfinite(own) else float(fallback))
    return limits, saturating


def _angles(spec) -> tuple[int, ...]:
    from graybox.robot import Robot

    return Robot.from_urdf(spec.urdf, root_joint=spec.root_joint).angle_coordinates


def _model_velocities(args, spec, data, paths: str, auto: bool):
    """Return ``data`` with the white box's output-error velocities (training logs only). A
    white box with a step per mode, the paper's, is refused by ``refit_velocities`` (a
    UsageError); under ``auto`` it, and a refit estimated over :data:`AUTO_BUDGET`, keep
    Savitzky–Golay's velocities with a line saying why."""
    from graybox.errors import UsageError
    from graybox.sysid.velocities import refit_velocities

    budget = AUTO_BUDGET if auto else None
    _say(
        f"{paths}: estimating velocities: Savitzky–Golay's, refitted by the white box's "
        "output-error fit to the logged positions (--velocity savgol skips the refit)"
    )
    try:
        data, record = refit_velocities(spec, data, getattr(args, "backend", "c"), budget)
    except UsageError as e:
        if not auto:
            raise
        _say(f"{paths}: Savitzky–Golay velocities (--velocity auto): {e}")
        return data
    if record.skipped:
        _say(
            f"{paths}: Savitzky–Golay velocities (--velocity auto): the output-error fit of "
            f"{record.windows} windows was estimated at up to {record.estimated_seconds:.0f} s, "
            f"over the budget of {AUTO_BUDGET:.0f} s (--velocity model runs it)"
        )
        return data
    if not record.converged:
        _say(
            f"{paths}: Savitzky–Golay velocities kept: the output-error fit of "
            f"{record.windows} windows did not converge in {record.steps} steps (position cost "
            f"{record.cost_before:.3g} -> {record.cost_after:.3g})"
        )
        return data
    _say(
        f"{paths}: output-error velocities on {record.windows} windows ({record.rows} rows): "
        f"position cost {record.cost_before:.3g} -> {record.cost_after:.3g} in {record.steps} "
        f"steps, velocities moved {record.velocity_change:.3g} (RMS), {record.seconds:.1f} s"
    )
    return data


def _estimated(log: dict) -> str:
    window = log.get("savgol_window")
    return f"{log['velocities']}" + (f" (window {window})" if window else "")


def _errors(log: dict) -> str:
    return ", ".join(f"{d}: {e:.3g}" for d, e in enumerate(log["delay_errors"]))


def files_digest(paths: str | None) -> str | None:
    """Return :func:`file_digest` of one file, or those of several, comma-joined."""
    from graybox.data.log_load import split_paths

    if not paths:
        return None
    return ",".join(file_digest(p) for p in split_paths(paths))
