"""Floating-base robots through the URDF-in workflow (issue 13): the root joint, mode choice,
unit quaternions in the data and in every model's prediction, a sign-blind RMSE."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import torch

from graybox.cli import main
from graybox.data import Dataset, save_npz
from graybox.data import ops as D
from graybox.errors import DataError, GrayboxError
from graybox.fit.evaluate import evaluate
from graybox.nn.expert import Expert
from graybox.nn.manifold import align_signs, project_units
from graybox.robot import Robot
from graybox.spec.from_urdf import MAX_DEFAULT_FRAMES, parse_modes, spec_from_urdf

DATA = Path(__file__).parent / "data"
LEG = DATA / "floating_leg.urdf"


def test_unit_blocks_name_the_free_flyers_quaternion():
    assert Robot.from_urdf(LEG, root_joint="free_flyer").unit_blocks == ((3, 4),)
    assert Robot.from_urdf(LEG, root_joint=None).unit_blocks == ()
    assert Robot.from_urdf("solo12").unit_blocks == ((3, 4),)


def test_project_units_normalizes_only_the_blocks_and_is_differentiable():
    x = torch.randn(5, 9, dtype=torch.float64, requires_grad=True)
    y = project_units(x, ((3, 4),))
    assert torch.allclose(y[:, 3:7].norm(dim=1), torch.ones(5, dtype=torch.float64))
    assert torch.equal(y[:, :3], x[:, :3]) and torch.equal(y[:, 7:], x[:, 7:])
    assert torch.autograd.gradcheck(lambda t: project_units(t, ((3, 4),)), (x,))
    assert project_units(x, ()) is x


class Flipped(Expert):
    """Predicts a stored target with its quaternion negated (the same rotation)."""

    unit_blocks = ((3, 4),)

    def __init__(self, target: torch.Tensor):
        super().__init__()
        self.nx, self.nu = target.shape[1], 1
        self.target = target
        self.dummy = torch.nn.Parameter(torch.zeros(1, dtype=torch.float64))

    def forward(self, x, u):
        out = self.target.clone()
        out[:, 3:7] *= -1
        return out + 0 * self.dummy


def test_rmse_neither_rewards_nor_punishes_the_quaternions_sign():
    rng = np.random.default_rng(0)
    target = torch.tensor(rng.standard_normal((6, 10)))
    target[:, 3:7] /= target[:, 3:7].norm(dim=1, keepdim=True)
    x, u = torch.zeros(6, 10, dtype=torch.float64), torch.zeros(6, 1, dtype=torch.float64)
    assert evaluate(Flipped(target), x, u, target).rmse < 1e-15
    aligned = align_signs(-target, target, ((3, 4),))
    assert torch.allclose(aligned[:, 3:7], target[:, 3:7])
    assert torch.equal(aligned[:, :3], -target[:, :3])  # only the quaternion flips


def test_non_unit_quaternions_in_the_data_are_counted_and_normalized():
    rng = np.random.default_rng(1)
    x = rng.standard_normal((8, 9))
    x[:, 3:7] /= np.linalg.norm(x[:, 3:7], axis=1, keepdims=True)
    xn = x.copy()
    x[2, 3:7] *= 1.01
    xn[5, 3:7] *= 0.9
    lines = []
    fixed, count = D.normalize_units(Dataset(x, x[:, :1], xn), ((3, 4),), "train", lines.append)
    assert count == 2 and "2 row(s)" in lines[0] and "normalized" in lines[0]
    assert np.allclose(np.linalg.norm(fixed.x[:, 3:7], axis=1), 1)
    assert np.allclose(np.linalg.norm(fixed.x_next[:, 3:7], axis=1), 1)
    x[4, 3:7] = 0
    with pytest.raises(DataError, match="zero norm"):
        D.normalize_units(Dataset(x, x[:, :1], xn), ((3, 4),), "train")


def test_modes_default_to_every_subset_and_can_be_chosen():
    frames = ("a", "b", "c", "d")
    assert len(parse_modes(None, frames)) == 2**4
    chosen = parse_modes("a+b+c+d,a+b,free", frames)
    assert [m.name for m in chosen] == ["a+b+c+d", "a+b", "free"]
    assert chosen[-1].contacts == ()
    with pytest.raises(GrayboxError, match="names e, not among"):
        parse_modes("a+e", frames)
    with pytest.raises(GrayboxError, match="repeats"):
        parse_modes("a,a", frames)
    many = tuple("abcdefg"[: MAX_DEFAULT_FRAMES + 1])
    with pytest.raises(GrayboxError, match="--modes"):
        parse_modes(None, many)


def test_root_joint_values_are_checked_and_named_robots_float():
    spec = spec_from_urdf("solo12", ("FL_FOOT",), ("FL_HAA",), 0.01, modes="FL_FOOT,free")
    assert spec.root_joint == "free_flyer"
    # a plain str, not the enum: a saved model's recipe must load with torch's weights_only
    # (graybox sysid --urdf go1 once wrote models that graybox.load refused)
    assert type(spec.root_joint) is str
    from graybox.sysid.load import recipe

    buffer = io.BytesIO()
    torch.save(recipe(spec), buffer)
    buffer.seek(0)
    assert torch.load(buffer, weights_only=True)["root_joint"] == "free_flyer"
    assert spec_from_urdf(LEG, ("foot",), ("hip",), 0.01).root_joint is None
    with pytest.raises(GrayboxError, match="auto, fixed, free_flyer"):
        spec_from_urdf(LEG, ("foot",), ("hip",), 0.01, root_joint="planar")


def white_box_data(spec, n: int, seed: int) -> Dataset:
    """Transitions of the nominal white box itself from standing-ish floating-base states."""
    from graybox.kinds.white_box import WhiteBox, spec_robot

    wb = WhiteBox.build(spec, spec_robot(spec), "c")
    rng = np.random.default_rng(seed)
    q = np.zeros((n, 8))
    q[:, 2] = rng.uniform(0.2, 0.3, n)
    for i in range(n):
        rot = pin.rpy.rpyToMatrix(rng.normal(0, 0.2, 3))
        q[i, 3:7] = pin.Quaternion(rot).coeffs()
    q[:, 7] = rng.uniform(-1, 1, n)
    x = np.hstack([q, rng.normal(0, 0.5, (n, 7))])
    u = rng.uniform(-2, 2, (n, 1))
    with torch.no_grad():
        out = wb.ops[0](torch.tensor(x), torch.tensor(u), wb.theta0)
    return Dataset(x, u, out[:, :15].numpy(), None, {"dt": 0.01})  # without the contact forces


def test_sysid_cli_identifies_a_floating_base_robot_from_logs(tmp_path):
    spec = spec_from_urdf(LEG, ("foot",), ("hip",), 0.01, root_joint="free_flyer")
    train, test = white_box_data(spec, 160, 0), white_box_data(spec, 64, 1)
    test.x[0, 3:7] *= 1.001  # a drifted log row: normalized, counted in the report
    save_npz(tmp_path / "train.npz", train)
    save_npz(tmp_path / "test.npz", test)
    out = tmp_path / "run"
    args = ["sysid", "--urdf", str(LEG), "--root-joint", "free_flyer", "--contacts", "foot"]
    args += ["--actuated", "hip", "--data", str(tmp_path / "train.npz")]
    args += ["--test", str(tmp_path / "test.npz"), "--models", "nmoe,bb,mwb", "--epochs", "3"]
    args += ["--no-progress", "--no-plots", "--out", str(out)]
    assert main(args) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["normalized_quaternions"] == 1
    assert report["modes"] == ["foot", "free"]
    assert report["models"]["mwb"]["test_rmse"] < 1e-3  # its own physics, nominal values
    assert (out / "identified.urdf").is_file()
    assert "mass:body" in report["models"]["nmoe"]["parameters"]
    from graybox.sysid.load import load

    for kind in ("nmoe", "bb"):
        model = load(out, kind)
        pred = model(torch.tensor(test.x), torch.tensor(test.u))
        assert torch.allclose(pred[:, 3:7].norm(dim=1), torch.ones(64, dtype=pred.dtype))
    assert main([*args, "--resume"]) == 0  # a finished run resumes to the same report
    again = json.loads((out / "report.json").read_text())
    assert again["models"]["nmoe"]["test_rmse"] == report["models"]["nmoe"]["test_rmse"]
    torch_out = [a if a != str(out) else str(tmp_path / "torch") for a in args]
    assert main([*torch_out, "--backend", "torch", "--models", "mwb"]) == 0
    on_torch = json.loads((tmp_path / "torch" / "report.json").read_text())
    assert on_torch["models"]["mwb"]["test_rmse"] < 1e-3
    bad = [a if a != "free_flyer" else "planar" for a in args]
    assert main([*bad, "--overwrite"]) == 2


def test_torch_backend_predicts_the_floating_base_as_the_c_backend():
    from graybox.kinds.white_box import WhiteBox, spec_robot

    spec = spec_from_urdf(LEG, ("foot",), ("hip",), 0.01, root_joint="free_flyer")
    data = white_box_data(spec, 16, 2)
    robot = spec_robot(spec)
    c = WhiteBox.build(spec, robot, "c")
    t = WhiteBox.build(spec, robot, "torch")
    x, u = torch.tensor(data.x), torch.tensor(data.u)
    assert torch.allclose(c.ops[0](x, u, c.theta0), t.ops[0](x, u, t.theta0), atol=1e-10)


@pytest.mark.parametrize("kind", ["nmoe", "bb", "mwb"])
def test_every_kind_and_expert_knows_the_quaternion_block(kind):
    """Every model kind, and every expert inside it (white boxes too), carries the state's
    unit blocks, so that its metrics align the quaternion's sign like every other kind's."""
    from graybox.kinds import assemble
    from graybox.nn import Normalizer

    spec = spec_from_urdf(LEG, ("foot",), ("hip",), 0.01, root_joint="free_flyer")
    assembly = assemble(spec, "c", 0)
    data = white_box_data(spec, 16, 3)
    model = assembly.build(kind, Normalizer.fit(*D.tensors(data)[:3]))
    experts = [m for m in model.modules() if isinstance(m, Expert)]
    assert experts and all(
        m.unit_blocks == assembly.robot.unit_blocks == ((3, 4),) for m in experts
    )
