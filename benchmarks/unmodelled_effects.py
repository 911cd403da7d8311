"""How large the bundled out-of-class effects are: torques, next-state gaps and MWB's error.

Run: .venv/bin/python benchmarks/unmodelled_effects.py [--systems hopper_actuators,...]
     [--n 2048] [--fit] [--n-train 256] [--n-test 1024] [--seed 0]

For each out-of-class variant (models/<base>_actuators.toml) and ``--n`` uniform samples (the
"uniform" sampler, seed ``--seed``):

1. the unmodelled torque of each effect (:class:`graybox.sim.unmodelled.UnmodelledDrive`, at
   the transition's start state and input): its RMS over samples, relative to the joint's
   torque limit, averaged over the actuated joints; "total" is drive_torque - tau;
2. the next-state gap: the variant's x_next minus its in-class base's (the same spec with
   ``[effects.unmodelled]`` removed) from the same (x, u), as an RMS relative to the RMS of
   the base's state change x_next - x (positions and velocities separately);
3. with ``--fit``: the test RMSE of ``graybox sysid <system> --models mwb`` on the base and
   on the variant (``--n-train`` training, ``--n-test`` test samples, graybox's defaults).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import tempfile
from pathlib import Path

import numpy as np

from graybox.cli import main as graybox
from graybox.data import collect
from graybox.sim import Simulator
from graybox.sim.unmodelled import UnmodelledDrive
from graybox.spec import load_spec
from graybox.spec.unmodelled_schema import UnmodelledSpec

REPO = Path(__file__).resolve().parents[1]
SYSTEMS = "hopper_actuators,half_cheetah_actuators,ur5_actuators"
EFFECTS = ("ripple", "stribeck", "droop", "gear_loss", "dead_zone", "total")


def effect_torques(drive: UnmodelledDrive, q, v, tau) -> dict[str, np.ndarray]:
    """Each effect's torque [N·m], shape (n, nu), at positions, velocities and drive torques."""
    s = np.tanh(v / drive.sign_velocity)
    tau_dz = np.sign(tau) * np.maximum(np.abs(tau) - drive.dead_zone, 0.0)
    tau_m = tau_dz / (1.0 + drive.droop * np.abs(v))
    return {
        "ripple": drive.ripple_amplitude * np.sin(drive.ripple_harmonic * q),
        "stribeck": -drive.stribeck_excess * np.exp(-((v / drive.stribeck_velocity) ** 2)) * s,
        "droop": tau_m - tau_dz,
        "gear_loss": -drive.gear_loss * np.abs(tau_m) * s,
        "dead_zone": tau_dz - tau,
        "total": drive.extra_torque(q, v, tau),
    }


def without_unmodelled(spec):
    """The in-class base of a variant: its spec with no ``[effects.unmodelled]``."""
    effects = dataclasses.replace(spec.effects, unmodelled=UnmodelledSpec())
    return dataclasses.replace(spec, effects=effects)


def sizes(spec, n: int, seed: int) -> tuple[dict[str, float], float, float]:
    """Return (effect -> RMS / limit, q gap ratio, v gap ratio) on n uniform samples."""
    data = collect(spec, n, seed=seed)
    sim = Simulator(spec)
    ids = [sim.model.joint(j).id for j in spec.actuated_joints]
    q = data.x[:, sim.model.jnt_qposadr[ids]]
    v = data.x[:, sim.nq + sim.model.jnt_dofadr[ids]]
    limit = np.array([a.limit for a in spec.actuators])
    tau = spec.effects.actuator_gain * np.clip(data.u, -limit, limit)
    drive = UnmodelledDrive.of(spec.effects.unmodelled, spec.actuated_joints)
    torques = effect_torques(drive, q, v, tau)
    ratio = {k: float(np.mean(np.sqrt(np.mean(t**2, 0)) / limit)) for k, t in torques.items()}
    base = Simulator(without_unmodelled(spec))
    gap, change = np.empty_like(data.x), np.empty_like(data.x)
    for i in range(n):
        base.set_state(data.x[i])
        x1 = base.step(data.u[i])
        gap[i], change[i] = data.x_next[i] - x1, x1 - data.x[i]
    nq = sim.nq

    def rel(a, b):
        return float(np.sqrt(np.mean(a**2)) / np.sqrt(np.mean(b**2)))

    return ratio, rel(gap[:, :nq], change[:, :nq]), rel(gap[:, nq:], change[:, nq:])


def mwb_rmse(system: str, n_train: int, n_test: int, seed: int) -> float:
    """Test RMSE of ``graybox sysid <system> --models mwb``."""
    with tempfile.TemporaryDirectory() as tmp:
        args = ["sysid", system, "--models", "mwb", "--n-train", str(n_train)]
        args += ["--n-test", str(n_test), "--seed", str(seed), "--out", tmp, "--overwrite"]
        if graybox([*args, "--no-plots", "--no-progress"]) != 0:
            raise SystemExit(f"graybox sysid {system} failed")
        report = json.loads((Path(tmp) / "report.json").read_text())
    return float(report["models"]["mwb"]["test_rmse"])


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--systems", default=SYSTEMS)
    parser.add_argument("--n", type=int, default=2048)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--fit", action="store_true")
    parser.add_argument("--n-train", type=int, default=256)
    parser.add_argument("--n-test", type=int, default=1024)
    args = parser.parse_args(argv)
    print(f"unmodelled torque RMS / limit (mean over joints), {args.n} uniform samples")
    print(f"{'system':<24}" + "".join(f"{k:>10}" for k in EFFECTS) + f"{'gap q':>8}{'gap v':>8}")
    for system in args.systems.split(","):
        spec = load_spec(REPO / "models" / f"{system}.toml")
        ratio, gap_q, gap_v = sizes(spec, args.n, args.seed)
        cells = "".join(f"{ratio[k]:>10.3f}" for k in EFFECTS)
        print(f"{system:<24}{cells}{gap_q:>8.3f}{gap_v:>8.3f}")
    if not args.fit:
        return
    print(f"\nMWB test RMSE, {args.n_train} training / {args.n_test} test samples")
    for system in args.systems.split(","):
        base = system.removesuffix("_actuators")
        a = mwb_rmse(base, args.n_train, args.n_test, args.seed)
        b = mwb_rmse(system, args.n_train, args.n_test, args.seed)
        print(f"{base:<14} {a:.4g}   {system:<24} {b:.4g}   ratio {b / a:.2f}")


if __name__ == "__main__":
    main()
