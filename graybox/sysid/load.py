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
from graybox.spec.variants import residual_of, with_residual, with_whitebox
from graybox.vocabulary import Backend, DriveTerm, RootJoint


def recipe(spec: SystemSpec) -> dict:
    """Return how to rebuild ``spec``: its TOML path, or the URDF-only defaults' arguments."""
    if spec.path:
        return {
            "spec": str(Path(spec.path).resolve()),
            "spec_hash": spec.hash,
            "whitebox": "paper" if spec.whitebox.is_paper else "spec",
            "residual": residual_of(spec),
        }
    return {
        "urdf": spec.urdf,
        "spec_hash": spec.hash,
        "contacts": list(spec.contact_frames),
        "actuated": list(spec.actuated_joints),
        "dt": spec.simulation.dt,
        "name": spec.name,
        "root_joint": spec.root_joint or RootJoint.FIXED.value,
        "modes": ",".join(m.name for m in spec.modes),
        "residual": residual_of(spec),
        "input_gain": DriveTerm.GAIN.value in spec.whitebox.drives,
        "saturate": spec.whitebox.effort_limits_from_urdf,
        "contact_radius": _start_radii(spec),
    }


def _start_radii(spec: SystemSpec) -> str:
    """The learned contact radii's starts as ``--contact-radius`` takes them ("" for none).

    A model rebuilt from the recipe learns the same frames from the same starts without
    estimating them again: the URDF copied beside a run has no meshes to fit."""
    from graybox.kinds.physics import learned_radii

    return ",".join(f"{frame}={start!r}" for frame, start in learned_radii(spec).items())


def spec_of(recipe: dict) -> SystemSpec:
    """Return the spec a recipe describes (recipes of older versions lack the white-box
    variant, the root joint, the modes and the radii's starts: the defaults of then)."""
    if "spec" in recipe:
        spec = with_whitebox(load_spec(recipe["spec"]), recipe.get("whitebox", "spec"))
        return with_residual(spec, recipe.get("residual", "spec"))
    spec = spec_from_urdf(
        recipe["urdf"],
        recipe["contacts"],
        recipe["actuated"],
        recipe["dt"],
        recipe["name"],
        root_joint=recipe.get("root_joint", RootJoint.FIXED.value),
        modes=recipe.get("modes"),
        input_gain=recipe.get("input_gain", False),
        contact_radius=recipe.get("contact_radius") or None,
        saturate=recipe.get("saturate", False),
    )
    return with_residual(spec, recipe.get("residual", "spec"))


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
        """Return x_next for x and u; integer inputs are cast to the model's float dtype (a
        torch tensor's x_next is then of that dtype, a float tensor's of its own)."""
        from graybox.fit import model_dtype

        is_numpy = not isinstance(x, torch.Tensor)
        dtype = model_dtype(self.module)
        xt, ut = (_as_input(v, name, dtype, self.device) for v, name in ((x, "x"), (u, "u")))
        single = xt.ndim == 1
        if single:
            xt, ut = xt[None], ut[None]
        with torch.no_grad():
            out = self.module(xt, ut)
        out = out[0] if single else out
        if is_numpy:
            return out.cpu().numpy()
        return out.to(x.dtype) if x.is_floating_point() else out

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
    from graybox.sysid.spec_copy import check_hash, locate

    state = _read_model(path)
    device = _device(device)
    # the run's copy of the spec (hash-checked), else the original, checked by the spec's hash
    run_dir = path.parent.parent if path.parent.name == "models" else None
    recipe, copied = locate(state["recipe"], run_dir, path)
    spec = spec_of(recipe)
    if not copied:
        check_hash(spec, recipe, path)
    backend = backend or (Backend.C if device.type == "cpu" else Backend.TORCH).value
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


MODEL_KEYS = ("kind", "recipe", "nx", "nu", "state_dict")  # what save_model writes


def _read_model(path: Path) -> dict:
    """Return a saved model's payload; GrayboxError (one line) for anything else."""
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated or foreign file: zip, pickle and OS errors vary
        reason = " ".join(str(exc).split()[:12]) or type(exc).__name__
        raise GrayboxError(
            f"cannot read the fitted model {path}: truncated, or not a file graybox saved "
            f"(torch: {reason})"
        ) from None
    if not isinstance(state, dict) or any(k not in state for k in MODEL_KEYS):
        raise GrayboxError(
            f"{path} is not a saved model (a fit checkpoint such as checkpoints/<kind>/last.pt "
            "or best.pt?): load the run folder or its models/<kind>.pt"
        )
    return state


def _device(device: str | torch.device) -> torch.device:
    """Return ``device`` if tensors can be made there; GrayboxError naming it otherwise."""
    try:
        device = torch.device(device)
        torch.empty(0, device=device)
    except Exception as exc:  # torch raises RuntimeError, AssertionError, NotImplementedError
        reason = " ".join(str(exc).split()[:12]) or type(exc).__name__
        raise GrayboxError(
            f"device={str(device)!r} is not available here ({reason}); CUDA available: "
            f"{torch.cuda.is_available()}; use device='cpu'"
        ) from None
    if device.type == "meta":
        raise GrayboxError("device='meta' holds no data: use 'cpu' or 'cuda'")
    return device


def _as_input(value, name: str, dtype: torch.dtype, device: torch.device) -> torch.Tensor:
    """Return ``value`` (numpy array, list or tensor of real numbers) as a tensor of
    ``dtype`` on ``device``; integers and booleans are cast, anything else is refused."""
    if not isinstance(value, torch.Tensor):
        array = np.asarray(value)
        if array.dtype.kind not in "biuf":
            raise GrayboxError(f"{name}: expected real numbers, got an array of {array.dtype}")
        value = torch.from_numpy(np.ascontiguousarray(array))
    elif value.is_complex():
        raise GrayboxError(f"{name}: expected real numbers, got a tensor of {value.dtype}")
    return value.to(device=device, dtype=dtype)
