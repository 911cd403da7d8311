"""How closely identified.xml, stepped in MuJoCo, reproduces graybox's white box.

Run: .venv/bin/python benchmarks/mjcf_agreement.py [--n 300] [--seed 3]

For the UR5 and the Hopper: identified.urdf and identified.xml are written (graybox's
writers) at seeded values (masses within 30 % of the URDF's, armature and damping a tenth of
their priors' tops, drive friction as given), then both models step from the same uniform
states and inputs (``graybox.data.collect``'s sampler, ``effects=False``). Prints, per system,
drive friction and class of step (free: no contact or limit row acted in MuJoCo during the
step; contact; limit), the largest and median |v_mjcf - v_white| [rad/s or m/s] over the
step's velocities and the largest relative error |x_mjcf - x_white| / (1 + |x_white - x|).
Then, at the Hopper's states with one contact and no limit (drive friction off), the ratio of
the white box's normal force to MuJoCo's (``mj_contactForce``) at the same state, one 2 ms
substep: how far apart the two ways of combining the constraint rows put the force.
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile
from pathlib import Path

import mujoco
import numpy as np

from graybox.data import collect
from graybox.kinds.assemble import Assembly
from graybox.kinds.physics import spec_physics
from graybox.kinds.white_box import mode_steps
from graybox.spec import load_spec
from graybox.sysid.files import write_identified_urdf
from graybox.sysid.identified_mjcf import identified_mjcf

MODELS = Path(__file__).resolve().parents[1] / "models"


def written(spec, folder: Path, friction: float, seed: int):
    """Write identified.urdf/.xml at seeded values; return (MjModel, step, theta)."""
    assembly = Assembly(spec)
    params, rng, values = assembly.params, np.random.default_rng(seed), {}
    for name, nominal in zip(params.names, params.nominal):
        kind = name.split(":")[0]
        if kind == "mass":
            values[name] = float(nominal * rng.uniform(0.7, 1.3))
        elif kind in ("armature", "damping"):
            values[name] = 0.1 * spec.whitebox.drives[kind].prior[1]
        else:
            values[name] = friction if kind == "friction" else float(nominal)
    urdf = folder / "identified.urdf"
    write_identified_urdf(spec.urdf, urdf, params, [values[n] for n in params.names])
    model = mujoco.MjModel.from_xml_string(identified_mjcf(spec, urdf, values))
    theta = params.to_theta([values[n] for n in params.names])
    return model, mode_steps(spec, assembly.robot, params)[0], theta


def errors(spec, model, step, theta, n: int, seed: int):
    """Return {class: [(|dv|_inf, relative error)]} over n sampled transitions."""
    data, d, out = collect(spec, n, seed=seed, effects=False), mujoco.MjData(model), {}
    limit = mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT
    for x, u in zip(data.x, data.u):
        mujoco.mj_resetData(model, d)
        d.qpos[:], d.qvel[:], d.ctrl[:] = x[: model.nq], x[model.nq :], u
        contact = at_limit = False
        for _ in range(spec.whitebox.substeps):
            mujoco.mj_step(model, d)
            contact |= d.ncon > 0
            at_limit |= bool(np.any(d.efc_type[: d.nefc] == limit))
        white = np.asarray(step(x, u, theta)).ravel()[: len(x)]
        diff = np.abs(np.concatenate([d.qpos, d.qvel]) - white)
        label = "contact" if contact else ("limit" if at_limit else "free")
        rel = diff.max() / (1 + np.abs(white - x).max())
        out.setdefault(label, []).append((diff[model.nq :].max(), rel))
    return out


def frictionless(params) -> dict:
    """The nominal values with the drives' friction off."""
    return {
        name: 1e-12 if name.startswith("friction:") else float(value)
        for name, value in zip(params.names, params.nominal)
    }


def force_ratios(spec, model, n: int, seed: int) -> np.ndarray:
    """White box / MuJoCo normal force at single-contact states without limits, shape (k,)."""
    assembly = Assembly(spec)
    params = assembly.params
    physics = dataclasses.replace(
        spec_physics(spec, assembly.robot, params.names), substeps=1, limits=()
    )
    step = assembly.robot.step(
        model.opt.timestep,
        spec.actuated_joints,
        params=params,
        physics=physics,
        contact_forces=True,
    )
    values = frictionless(params)
    theta = params.to_theta([values[n] for n in params.names])
    d, force, out = mujoco.MjData(model), np.zeros(6), []
    limit = mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT
    data = collect(spec, n, seed=seed, effects=False)
    for x, u in zip(data.x, data.u):
        mujoco.mj_resetData(model, d)
        d.qpos[:], d.qvel[:], d.ctrl[:] = x[: model.nq], x[model.nq :], u
        mujoco.mj_forward(model, d)
        if d.ncon != 1 or np.any(d.efc_type[: d.nefc] == limit):
            continue
        mujoco.mj_contactForce(model, d, 0, force)
        frame = model.body(model.geom_bodyid[d.contact.geom[0]].max()).name
        white = np.asarray(step(x, u, theta)).ravel()[len(x) + spec.contact_frames.index(frame)]
        if force[0] > 1.0:
            out.append(white / force[0])
    return np.array(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=300)
    parser.add_argument("--seed", type=int, default=3)
    args = parser.parse_args()
    print("| system | drive friction | steps | n | max dv | median dv | max relative |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for system, frictions in (("ur5", (1e-12, 0.5)), ("hopper", (1e-12, 0.05))):
        spec = load_spec(MODELS / f"{system}.toml")
        for friction in frictions:
            with tempfile.TemporaryDirectory() as folder:
                model, step, theta = written(spec, Path(folder), friction, seed=0)
                table = errors(spec, model, step, theta, args.n, args.seed)
            for label in ("free", "limit", "contact"):
                rows = np.array(table.get(label, []))
                if len(rows):
                    print(
                        f"| {system} | {friction:g} | {label} | {len(rows)} | "
                        f"{rows[:, 0].max():.2g} | {np.median(rows[:, 0]):.2g} | "
                        f"{rows[:, 1].max():.2g} |"
                    )
    spec = load_spec(MODELS / "hopper.toml")
    with tempfile.TemporaryDirectory() as folder:
        params = Assembly(spec).params
        urdf = Path(folder) / "identified.urdf"
        write_identified_urdf(spec.urdf, urdf, params, params.nominal)
        xml = identified_mjcf(spec, urdf, frictionless(params))
        model = mujoco.MjModel.from_xml_string(xml)
    ratios = force_ratios(spec, model, args.n, args.seed)
    q10, q50, q90 = np.quantile(ratios, [0.1, 0.5, 0.9])
    print(
        f"hopper, one contact, {len(ratios)} states: white box / MuJoCo normal force "
        f"median {q50:.2f} (10 % {q10:.2f}, 90 % {q90:.2f})"
    )


if __name__ == "__main__":
    main()
