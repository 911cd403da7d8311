"""Load a fitted model from a sysid run folder for prediction: ``model(x, u) -> x_next``."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from graybox import kinds as K
from graybox.errors import GrayboxError
from graybox.nn import Expert, Normalizer
from graybox.spec import load_spec
from graybox.spec.from_urdf import spec_from_urdf
from graybox.spec.schema import SystemSpec
from graybox.spec.variants import with_whitebox


def recipe(spec: SystemSpec) -> dict:
    """Return how to rebuild ``spec``: its TOML path, or the URDF-only defaults' arguments."""
    if spec.path:
        return {
            "spec": str(Path(spec.path).resolve()),
            "spec_hash": spec.hash,
            "whitebox": "paper" if spec.whitebox.is_paper else "spec",
        }
    return {
        "urdf": spec.urdf,
        "contacts": list(spec.contact_frames),
        "actuated": list(spec.actuated_joints),
        "dt": spec.simulation.dt,
        "name": spec.name,
        "root_joint": spec.root_joint or "fixed",
        "modes": ",".join(m.name for m in spec.modes),
    }


def spec_of(recipe: dict) -> SystemSpec:
    """Return the spec a recipe describes (recipes of older versions lack the white-box
    variant, the root joint and the modes: the defaults of then)."""
    if "spec" in recipe:
        return with_whitebox(load_spec(recipe["spec"]), recipe.get("whitebox", "spec"))
    return spec_from_urdf(
        recipe["urdf"],
        recipe["contacts"],
        recipe["actuated"],
        recipe["dt"],
        recipe["name"],
        root_joint=recipe.get("root_joint", "fixed"),
        modes=recipe.get("modes"),
    )


class FittedModel:
    """A fitted model for prediction, batched, on CPU or GPU.

    Call it as ``model(x, u)`` with x (B, nx) and u (B, nu), numpy arrays or torch tensors
    (one sample: (nx,), (nu,)); it returns x_next of the same kind and shape, without
    gradients. ``.module`` is the underlying torch module for training or autograd.
    """

    def __init__(self, module: Expert, kind: str, spec: SystemSpec):
        self.module, self.kind, self.spec = module, kind, spec

    @property
    def device(self) -> torch.device:
        """Where the model computes (that of its first parameter or buffer)."""
        from graybox.fit import model_device

        return model_device(self.module)

    def __call__(self, x, u):
        is_numpy = not isinstance(x, torch.Tensor)
        xt = torch.as_tensor(
            np.asarray(x) if is_numpy else x, dtype=torch.float64, device=self.device
        )
        ut = torch.as_tensor(
            np.asarray(u) if is_numpy else u, dtype=torch.float64, device=self.device
        )
        single = xt.ndim == 1
        if single:
            xt, ut = xt[None], ut[None]
        with torch.no_grad():
            out = self.module(xt, ut)
        out = out[0] if single else out
        return out.cpu().numpy() if is_numpy else out.to(x.dtype)

    def parameters(self) -> dict[str, float]:
        """Return the identified physical parameters by name (empty without a white box)."""
        for m in self.module.white_boxes().values():
            return dict(zip(m.param_names, m.physical().tolist()))
        return {}


def load(
    run: str | Path,
    kind: str = "nmoe",
    device: str | torch.device = "cpu",
    backend: str | None = None,
) -> FittedModel:
    """Return the fitted ``kind`` of a ``graybox sysid`` run folder.

    Args:
        run: the run folder (``--out``) or a ``models/<kind>.pt`` file.
        device: where to predict; the white box then uses backend "torch" off the CPU.
        backend: "c" or "torch" (default: "c" on the CPU, "torch" elsewhere).
    """
    path = Path(run)
    path = path if path.is_file() else path / "models" / f"{kind}.pt"
    if not path.is_file():
        raise GrayboxError(f"no fitted model at {path}")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a corrupt or foreign file: pickle and zip errors vary
        raise GrayboxError(f"cannot read the fitted model {path}: {exc}") from None
    spec = spec_of(state["recipe"])
    device = torch.device(device)
    backend = backend or ("c" if device.type == "cpu" else "torch")
    # theta and the weights come from the file: start at the URDF's values, seed 0
    assembly = K.assemble(spec, backend, 0, initial_error=0.0)
    module = assembly.build(state["kind"], Normalizer(state["nx"], state["nu"]))
    try:
        module.load_state_dict(state["state_dict"])
    except RuntimeError as exc:
        raise GrayboxError(
            f"{path} does not fit {spec.name}'s current spec (did its modes or "
            f"networks change since the run?): {str(exc).splitlines()[0]}"
        ) from None
    return FittedModel(module.to(device).eval(), state["kind"], spec)
