"""Diagnostic for benchmarks/identifiability.py: is MWB's fit at the Gauss–Newton optimum of
its whitened one-step residuals, and is the damping's bias the optimizer's or the model's?

Run: .venv/bin/python benchmarks/identifiability_optimum.py [--n-train 2048] [--steps 3]

For the UR5 (+ mass:shoulder_link) with and without MuJoCo's frictionloss, it fits MWB as the
benchmark does (same data, seed 0), then takes ``--steps`` Gauss–Newton steps on the white
box's theta (the near-null directions left where they are) and prints, per step, the damping,
its std and the step's size in std units. About 12 minutes on 2 cores.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch
from identifiability import tied_spec

from graybox.data import collect
from graybox.data import ops as D
from graybox.fit import default_fit_config
from graybox.fit.identifiability import scaled_svd
from graybox.fit.uncertainty import noise_scale, output_jacobian, parameter_uncertainty
from graybox.sysid.pipeline import identify


def gauss_newton_step(model, path, x, u, x_next) -> np.ndarray:
    """Return the Gauss–Newton step (p,) on theta over the kept directions."""
    pred, jac = output_jacobian(model, path, x, u)
    resid, jac = (x_next - pred).numpy(), jac.numpy()
    sigma = noise_scale(resid, jac.shape[2])
    white = (jac / sigma[None, :, None]).reshape(-1, jac.shape[2])
    svd = scaled_svd(white)
    v = svd.v[:, svd.kept]
    z = v @ np.linalg.lstsq(white / svd.scale @ v, (resid / sigma).ravel(), rcond=None)[0]
    return z / svd.scale


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-train", type=int, default=2048)
    parser.add_argument("--steps", type=int, default=3)
    args = parser.parse_args(argv)
    for dry in (True, False):
        spec = tied_spec("ur5", dry)
        train = collect(spec, args.n_train, seed=0)
        test = collect(spec, 256, seed=10_000)
        config = default_fit_config(args.n_train, 0)
        model = identify(spec, train, test, ["mwb"], seed=0, config=config).models["mwb"]
        path = next(iter(model.white_boxes()))
        white = model.white_boxes()[path]
        x, u, x_next = D.tensors(train)[:3]
        damping = [i for i, n in enumerate(white.params.names) if n.startswith("damping:")]
        print(f"ur5 {'with' if dry else 'without'} frictionloss, {args.n_train} samples:")
        for k in range(args.steps + 1):
            spread = parameter_uncertainty(model, path, x, u, x_next)
            step = gauss_newton_step(model, path, x, u, x_next)
            value, std = spread.identified[damping], spread.std[damping]
            print(
                f"  after {k} Gauss-Newton steps: damping {np.round(value, 4)}, std "
                f"{np.array2string(std, precision=2)}, next step / std "
                f"{np.round(step[damping] * value / std, 2)}"
            )
            with torch.no_grad():
                white.theta += torch.as_tensor(step)


if __name__ == "__main__":
    main()
