"""`graybox sysid` end to end, in-process: outputs, saved models, bad input, own robots, Ctrl-C.

Every run is tiny (tens of samples, a few epochs): these tests check the plumbing and the
files, not the quality of the fits.
"""

from __future__ import annotations

import contextlib
import io
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from graybox.cli import main
from graybox.data import collect, load_npz
from graybox.kinds import default_kinds
from graybox.spec import load_spec

REPO = Path(__file__).resolve().parents[1]
CART = str(REPO / "models" / "cart_elastic_wall.toml")
KINDS = default_kinds(load_spec(CART))  # every default kind that models the cart (not ls)
HOPPER = str(REPO / "models" / "hopper.toml")
TINY = ["--n-train", "64", "--n-test", "128", "--no-progress"]


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    """Return (exit code, stdout, stderr) of ``graybox <argv>`` run in-process."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def cart_run(tmp_path_factory):
    """A tiny run of all four kinds on the cart: (run folder, exit code, stdout)."""
    out = tmp_path_factory.mktemp("cart") / "run"
    code, stdout, _ = run_cli(["sysid", CART, "--out", str(out), *TINY, "--epochs", "5"])
    return out, code, stdout


@pytest.fixture(scope="module")
def hopper_run(tmp_path_factory):
    """A tiny nmoe + mwb run on the hopper: (run folder, exit code, stdout)."""
    out = tmp_path_factory.mktemp("hopper") / "run"
    code, stdout, _ = run_cli(
        ["sysid", HOPPER, "--out", str(out), *TINY, "--epochs", "3", "--models", "nmoe,mwb"]
    )
    return out, code, stdout


def check_report(report: dict, kinds: list[str], modes: list[str], n_train: int) -> None:
    """Assert that ``report`` follows graybox.sysid.report's schema for these kinds."""
    assert report["n_train"] == n_train and report["seed"] == 0
    assert report["modes"] == modes and report["dropped_nonfinite"] == 0
    assert list(report["models"]) == kinds
    assert report["threads"]["torch"] == 1 and report["threads"]["graybox"] >= 1
    for kind, entry in report["models"].items():
        assert np.isfinite(entry["test_rmse"]) and entry["test_rmse"] > 0
        assert set(entry["test_rmse_per_mode"]) <= set(modes)
        assert entry["fit_seconds"] > 0 and entry["n_params"] > 0
        assert len(entry["val_rmse"]) == entry["epochs"]
        assert ("parameters" in entry) == (kind in ("nmoe", "mwb"))
    nmoe = report["models"]["nmoe"]
    assert set(nmoe["white_box_share_per_mode"]) <= set(modes)
    for row in nmoe["parameters"].values():
        assert {"nominal", "initial", "identified", "true"} <= set(row)
        assert all(np.isfinite(row[k]) for k in ("nominal", "initial", "identified"))


def check_identified_masses(run: Path, report: dict) -> None:
    """Assert that identified.urdf holds the report's identified masses (Pinocchio bodies)."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(run / "identified.urdf"))
    masses = {
        name: row["identified"]
        for name, row in report["models"]["nmoe"]["parameters"].items()
        if name.startswith("mass:")
    }
    assert masses
    for name, identified in masses.items():
        frame = model.frames[model.getFrameId(name.split(":", 1)[1])]
        # rel 1e-6: the massless contact frames fused into the body are not rescaled
        assert model.inertias[frame.parentJoint].mass == pytest.approx(identified, rel=1e-6)


def test_cart_run_writes_report_models_urdf_plots_and_table(cart_run):
    """A cart run exits 0 and writes a schema-conformant report, models, URDF, plots, table
    (no heldout_trajectory.png: its uniform test samples hold no episode)."""
    run, code, stdout = cart_run
    assert code == 0
    report = json.loads((run / "report.json").read_text())
    assert report["system"] == "cart_elastic_wall"
    check_report(report, list(KINDS), ["wall", "free"], 64)
    for kind in KINDS:
        assert (run / "models" / f"{kind}.pt").is_file()
    check_identified_masses(run, report)
    assert (run / "learning_curves.png").stat().st_size > 0
    assert not (run / "heldout_trajectory.png").exists()  # uniform test samples: no episode
    assert "test RMSE" in stdout
    assert all(any(line.startswith(kind) for line in stdout.splitlines()) for kind in KINDS)


def test_hopper_run_with_model_subset(hopper_run):
    """A hopper run with --models nmoe,mwb reports and saves exactly those two models."""
    run, code, stdout = hopper_run
    assert code == 0
    report = json.loads((run / "report.json").read_text())
    check_report(report, ["nmoe", "mwb"], ["toe", "heel", "heel_toe", "free"], 64)
    assert sorted(p.name for p in (run / "models").iterdir()) == ["mwb.pt", "nmoe.pt"]
    params = report["models"]["nmoe"]["parameters"]
    for name, row in params.items():  # every entry has a truth: the coupled rows are MuJoCo's
        assert row["true"] is not None, name
    assert params["damping:thigh_joint"]["true"] == 0.1  # the simulator's [effects]
    assert params["contact:friction"]["true"] == 0.9  # the spec's contact_friction
    assert params["contact:damping"]["true"] == pytest.approx(2 / (0.95 * 0.02))  # solref's B
    check_identified_masses(run, report)
    assert (run / "learning_curves.png").is_file() and "hopper" in stdout
    polish = report["models"]["mwb"]["polish"]  # MWB's theta after Adam (graybox.fit.polish)
    assert set(polish) == {"steps", "train_before", "train_after", "val_before", "val_after"} | {
        "kept",
        "seconds",
        "restored",
    }
    assert polish["val_after"] <= polish["val_before"] or not polish["kept"]


def test_loaded_model_reproduces_report_rmse(cart_run):
    """load(run, "nmoe") predicts the saved test set with the report's RMSE, numpy and torch."""
    from graybox.sysid.load import load

    run, _, _ = cart_run
    report = json.loads((run / "report.json").read_text())
    test = load_npz(run / "data" / "test.npz")
    model = load(run, "nmoe")
    pred = model(test.x, test.u)
    assert isinstance(pred, np.ndarray) and pred.shape == test.x_next.shape
    rmse = float(np.sqrt(np.mean((pred - test.x_next) ** 2)))
    assert rmse == pytest.approx(report["models"]["nmoe"]["test_rmse"], rel=1e-9)
    pred_t = model(torch.tensor(test.x), torch.tensor(test.u))
    assert isinstance(pred_t, torch.Tensor)
    np.testing.assert_allclose(pred_t.numpy(), pred, rtol=1e-12, atol=1e-12)
    one = model(test.x[0], test.u[0])
    assert one.shape == test.x[0].shape
    np.testing.assert_allclose(one, pred[0], rtol=1e-12, atol=1e-12)
    identified = {k: v["identified"] for k, v in report["models"]["nmoe"]["parameters"].items()}
    assert model.parameters() == pytest.approx(identified)
    with torch.no_grad():  # the reported gate accuracy is argmax h against the test labels
        h = model.module.mode_responsibilities(torch.tensor(test.x), torch.tensor(test.u))
    accuracy = float((h.argmax(1).numpy() == test.mode).mean())
    assert accuracy == pytest.approx(report["models"]["nmoe"]["gate_accuracy"], abs=1e-12)


def assert_usage_error(code: int, stderr: str, *fragments: str) -> None:
    """Assert exit code 2 and a one-line error message holding ``fragments``, no traceback."""
    assert code == 2
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("graybox sysid: error:"), stderr
    assert "Traceback" not in stderr
    for fragment in fragments:
        assert fragment in lines[0]


def save_cart_npz(
    path: Path, n: int, seed: int, *, x_width: int | None = None, nan_rows: tuple[int, ...] = ()
) -> None:
    """Save n cart transitions to path, optionally widening x or setting rows of x to NaN."""
    data = collect(load_spec(CART), n, seed=seed)
    x, x_next = data.x.copy(), data.x_next.copy()
    if x_width is not None:
        x, x_next = np.resize(x, (n, x_width)), np.resize(x_next, (n, x_width))
    x[list(nan_rows)] = np.nan
    np.savez(path, x=x, u=data.u, x_next=x_next)


def test_unknown_model_kind_lists_kinds(tmp_path):
    """An unknown --models kind exits 2 with a message listing the kinds."""
    code, _, err = run_cli(["sysid", CART, "--out", str(tmp_path / "o"), "--models", "nmoe,gp"])
    from graybox.kinds import names

    assert_usage_error(code, err, "gp", ", ".join(names()))


def test_existing_out_needs_overwrite(tmp_path):
    """A non-empty --out without --overwrite exits 2 and keeps the folder's files."""
    (tmp_path / "keep.txt").write_text("mine")
    code, _, err = run_cli(["sysid", CART, "--out", str(tmp_path), *TINY])
    assert_usage_error(code, err, str(tmp_path), "--overwrite")
    assert (tmp_path / "keep.txt").read_text() == "mine"


def test_nonfinite_rows_rejected_then_dropped(tmp_path):
    """NaN rows in --data exit 2 naming count and first rows; --drop-nonfinite drops them."""
    data = tmp_path / "nan.npz"
    save_cart_npz(data, 48, seed=3, nan_rows=(3, 7, 11))
    argv = [
        "sysid",
        CART,
        "--data",
        str(data),
        "--out",
        str(tmp_path / "o"),
        "--models",
        "bb",
        "--n-test",
        "32",
        "--epochs",
        "2",
        "--no-progress",
        "--no-plots",
    ]
    code, _, err = run_cli(argv)
    assert_usage_error(code, err, "3 row(s)", "3, 7, 11", "--drop-nonfinite")
    code, _, err = run_cli([*argv, "--drop-nonfinite", "--overwrite"])
    assert code == 0, err
    report = json.loads((tmp_path / "o" / "report.json").read_text())
    assert report["dropped_nonfinite"] == 3 and report["n_train"] == 45


def test_data_widths_must_match_spec(tmp_path):
    """x wider than the spec's state exits 2 naming the data's and the spec's widths."""
    data = tmp_path / "wide.npz"
    save_cart_npz(data, 32, seed=4, x_width=3)
    code, _, err = run_cli(
        [
            "sysid",
            CART,
            "--data",
            str(data),
            "--test",
            str(data),
            "--out",
            str(tmp_path / "o"),
            "--no-progress",
        ]
    )
    assert_usage_error(code, err, "x has width 3", "nx = 2", "nu = 1")


def test_data_widths_checked_for_black_box_only(tmp_path):
    """A black-box-only run also rejects x wider than the spec's state."""
    data = tmp_path / "wide.npz"
    save_cart_npz(data, 32, seed=4, x_width=3)
    code, _, err = run_cli(
        [
            "sysid",
            CART,
            "--data",
            str(data),
            "--test",
            str(data),
            "--models",
            "bb",
            "--epochs",
            "1",
            "--out",
            str(tmp_path / "o"),
            "--no-progress",
            "--no-plots",
        ]
    )
    assert_usage_error(code, err, "x has width 3", "nx = 2")


def test_urdf_without_data(tmp_path):
    """--urdf without --data exits 2: there is nothing to simulate."""
    code, _, err = run_cli(
        [
            "sysid",
            "--urdf",
            str(REPO / "urdf" / "hopper.urdf"),
            "--actuated",
            "thigh_joint",
            "--out",
            str(tmp_path / "o"),
        ]
    )
    assert_usage_error(code, err, "--data")


@pytest.mark.parametrize("value", ["0", "-2"])
def test_non_positive_rollout_horizon(tmp_path, value):
    """--rollout-horizon below 1 exits 2 naming the value."""
    argv = ["sysid", CART, "--rollout-horizon", value, "--out", str(tmp_path / "o")]
    code, _, err = run_cli(argv)
    assert_usage_error(code, err, "--rollout-horizon", value)


@pytest.mark.parametrize("n_train", ["0", "-5"])
def test_non_positive_n_train(tmp_path, n_train):
    """--n-train of 0 or less exits 2 naming the value."""
    code, _, err = run_cli(["sysid", CART, "--n-train", n_train, "--out", str(tmp_path / "o")])
    assert_usage_error(code, err, "--n-train", n_train)


@pytest.mark.parametrize("contacts", ["toe", "toe,heel"])
def test_own_robot_from_urdf_and_bare_npz(tmp_path, contacts):
    """--urdf/--contacts/--actuated/--dt on an x/u/x_next NPZ fits; true values are null."""
    spec = load_spec(HOPPER)
    data = collect(spec, 80, seed=5)
    path = tmp_path / "logs.npz"
    np.savez(path, x=data.x, u=data.u, x_next=data.x_next)
    out = tmp_path / "o"
    code, stdout, err = run_cli(
        [
            "sysid",
            "--urdf",
            str(REPO / "urdf" / "hopper.urdf"),
            "--contacts",
            contacts,
            "--actuated",
            "thigh_joint,leg_joint,foot_joint",
            "--dt",
            str(spec.simulation.dt),
            "--data",
            str(path),
            "--models",
            "nmoe",
            "--epochs",
            "3",
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert code == 0, err
    report = json.loads((out / "report.json").read_text())
    assert report["n_train"] == 64 and report["n_test"] == 16  # 20 % held out
    params = report["models"]["nmoe"]["parameters"]
    assert params and all(row["true"] is None for row in params.values())
    assert all(row["initial"] == pytest.approx(row["nominal"]) for row in params.values())
    assert (out / "identified.urdf").is_file() and "nmoe" in stdout
    from graybox.sysid.load import load

    model = load(out, "nmoe")  # rebuilt from the URDF-only recipe
    assert model.parameters() == pytest.approx({k: v["identified"] for k, v in params.items()})


def test_input_gain_is_learned_reported_and_reloaded(tmp_path):
    """--urdf ... --input-gain learns gain:<joint> (from 1) and offset:<joint> (from 0) on
    every actuated joint; they are in report.json, and load() rebuilds the same model."""
    spec = load_spec(REPO / "models" / "reacher.toml")
    data = collect(spec, 40, seed=5)
    path = tmp_path / "logs.npz"
    np.savez(path, x=data.x, u=data.u, x_next=data.x_next)
    out = tmp_path / "o"
    argv = ["sysid", "--urdf", str(REPO / "urdf" / "reacher.urdf"), "--actuated"]
    argv += ["joint0,joint1", "--dt", str(spec.simulation.dt), "--data", str(path)]
    argv += ["--models", "mwb", "--epochs", "2", "--out", str(out), "--no-progress"]
    code, _, err = run_cli([*argv, "--input-gain", "--no-plots"])
    assert code == 0, err
    params = json.loads((out / "report.json").read_text())["models"]["mwb"]["parameters"]
    for joint in ("joint0", "joint1"):
        assert params[f"gain:{joint}"]["initial"] == pytest.approx(1.0)
        assert params[f"offset:{joint}"]["initial"] == 0.0
    from graybox.sysid.load import load

    model = load(out, "mwb")
    assert model.parameters() == pytest.approx({k: v["identified"] for k, v in params.items()})
    code, _, err = run_cli(["sysid", CART, "--input-gain", "--out", str(tmp_path / "c")])
    assert_usage_error(code, err, "--input-gain", "[whitebox.drives]")


def test_ctrl_c_keeps_report_and_checkpoint(tmp_path, monkeypatch):
    """Ctrl-C in epoch 2 exits 130 with the interrupted model in report.json and last.pt."""
    import graybox.fit as fitting

    real_fit = fitting.fit

    def interrupt_at_epoch_2(epoch, record):
        if epoch == 2:
            raise KeyboardInterrupt

    def fit_until_ctrl_c(model, train, config=None, **kwargs):
        if kwargs.get("checkpoint_dir") is None:  # NMOE's MWB warm start runs to the end
            return real_fit(model, train, config, **kwargs)
        return real_fit(model, train, config, callback=interrupt_at_epoch_2, **kwargs)

    monkeypatch.setattr(fitting, "fit", fit_until_ctrl_c)
    out = tmp_path / "o"
    code, _, err = run_cli(
        # NMOE after its warm start trains a quarter of the epochs: 8 -> 2, so epoch 2 is its
        ["sysid", CART, "--out", str(out), *TINY, "--epochs", "8", "--models", "nmoe,bb"]
    )
    assert code == 130
    assert "interrupted during nmoe" in err
    report = json.loads((out / "report.json").read_text())
    assert report["interrupted"] == "nmoe" and list(report["models"]) == ["nmoe"]
    assert report["models"]["nmoe"]["stopped_reason"] == "interrupted"
    assert report["models"]["nmoe"]["epochs"] == 2
    assert (out / "checkpoints" / "nmoe" / "last.pt").is_file()
    assert (out / "models" / "nmoe.pt").is_file()


def test_identified_urdf_scales_fused_body_mass(tmp_path):
    """identified.urdf's body masses equal the identified values when a fixed child has mass."""
    import pinocchio as pin

    from graybox.robot import Robot
    from graybox.sysid.files import write_identified_urdf

    text = (REPO / "urdf" / "hopper.urdf").read_text()
    heavy_toe = text.replace(
        '<link name="toe">\n    <inertial>\n      <origin xyz="0 0 0"/>\n'
        '      <mass value="1e-6"/>',
        '<link name="toe">\n    <inertial>\n      <origin xyz="0 0 0"/>\n      <mass value="1.0"/>',
    )
    assert heavy_toe != text
    src = tmp_path / "heavy_toe.urdf"
    src.write_text(heavy_toe)
    params = Robot.from_urdf(src).parameters(masses=True)
    doubled = 2.0 * params.nominal
    write_identified_urdf(str(src), tmp_path / "identified.urdf", params, doubled)
    model = pin.buildModelFromUrdf(str(tmp_path / "identified.urdf"))
    foot = model.frames[model.getFrameId("foot")].parentJoint
    assert model.inertias[foot].mass == pytest.approx(doubled[params.names.index("mass:foot")])


def test_identified_urdf_keeps_mesh_references_portable(tmp_path):
    """Mesh references: package:// URIs as the source wrote them (not this machine's paths),
    relative paths re-based so that they still name the source's meshes from the new folder."""
    import re

    from graybox.robot import Robot
    from graybox.robot.sources import resolve
    from graybox.sysid.files import write_identified_urdf

    ur5, _ = resolve("ur5")
    params = Robot.from_urdf("ur5").parameters(masses=True)
    write_identified_urdf(str(ur5), tmp_path / "ur5.urdf", params, params.nominal)
    meshes = r'<mesh filename="([^"]*)"'
    written = re.findall(meshes, (tmp_path / "ur5.urdf").read_text())
    assert written and set(written) <= set(re.findall(meshes, ur5.read_text()))
    assert all(f.startswith("package://example-robot-data/") for f in written)

    src_dir, out_dir = tmp_path / "robot" / "urdf", tmp_path / "runs" / "a"
    (src_dir / "meshes").mkdir(parents=True)
    out_dir.mkdir(parents=True)
    (src_dir / "meshes" / "foot.stl").write_text("solid foot\nendsolid foot\n")
    hopper = (REPO / "urdf" / "hopper.urdf").read_text()
    link = '<link name="toe">'
    assert link in hopper
    mesh = '<visual><geometry><mesh filename="meshes/foot.stl"/></geometry></visual>'
    (src_dir / "hopper.urdf").write_text(hopper.replace(link, link + mesh, 1))
    params = Robot.from_urdf(src_dir / "hopper.urdf").parameters(masses=True)
    write_identified_urdf(str(src_dir / "hopper.urdf"), out_dir / "id.urdf", params, params.nominal)
    (ref,) = re.findall(r'filename="([^"]*)"', (out_dir / "id.urdf").read_text())
    assert not Path(ref).is_absolute()
    assert (out_dir / ref).resolve() == (src_dir / "meshes" / "foot.stl").resolve()


def test_resume_continues_an_interrupted_run(tmp_path, monkeypatch):
    """--resume reuses the run's data and continues a fit from its last checkpoint."""
    import graybox.fit as fitting

    real_fit = fitting.fit
    calls = []

    def interrupt_once(model, train, config=None, **kwargs):
        calls.append(kwargs.get("resume", False))
        if kwargs.get("checkpoint_dir") is not None and len(calls) == 1:

            def stop(epoch, record):
                if epoch == 2:
                    raise KeyboardInterrupt

            return real_fit(model, train, config, callback=stop, **kwargs)
        return real_fit(model, train, config, **kwargs)

    monkeypatch.setattr(fitting, "fit", interrupt_once)
    out = tmp_path / "o"
    args = ["sysid", CART, "--out", str(out), *TINY, "--epochs", "4", "--models", "bb"]
    code, _, _ = run_cli(args)
    assert code == 130
    code, _, err = run_cli([*args, "--resume"])
    assert code == 0, err
    report = json.loads((out / "report.json").read_text())
    assert calls[-1] is True and "interrupted" not in report
    assert report["models"]["bb"]["epochs"] == 4  # 2 before the interrupt, 2 after resuming


def test_torch_backend_run_matches_the_c_backend(tmp_path):
    """--backend torch (the GPU path, on the CPU here) gives the C backend's results."""
    results = {}
    for backend in ("c", "torch"):
        out = tmp_path / backend
        code, _, err = run_cli(
            [
                "sysid",
                CART,
                "--out",
                str(out),
                *TINY,
                "--epochs",
                "3",
                "--models",
                "mwb",
                "--backend",
                backend,
            ]
        )
        assert code == 0, err
        results[backend] = json.loads((out / "report.json").read_text())["models"]["mwb"]
    assert results["torch"]["test_rmse"] == pytest.approx(results["c"]["test_rmse"], rel=1e-9)


def test_out_that_is_a_file_or_a_foreign_folder_is_refused(tmp_path, capsys):
    """--out naming a file, or --overwrite on a folder that is no run, exits 2."""
    a_file = tmp_path / "f"
    a_file.write_text("x")
    assert main(["sysid", CART, "--out", str(a_file), "--no-progress"]) == 2
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("precious")
    assert main(["sysid", CART, "--out", str(foreign), "--overwrite", "--no-progress"]) == 2
    assert (foreign / "thesis.tex").is_file()
    assert "not a graybox run folder" in capsys.readouterr().err


def test_out_of_range_mode_labels_are_refused(tmp_path, capsys):
    """Mode labels beyond the spec's modes exit 2 before any fit."""
    from graybox.data import collect
    from graybox.spec import load_spec

    data = collect(load_spec(CART), 16, seed=0)
    path = tmp_path / "d.npz"
    np.savez(path, x=data.x, u=data.u, x_next=data.x_next, mode=np.full(16, 5))
    code = main(
        [
            "sysid",
            CART,
            "--data",
            str(path),
            "--test",
            str(path),
            "--out",
            str(tmp_path / "o"),
            "--no-progress",
            "--models",
            "bb",
        ]
    )
    assert code == 2
    assert "mode labels" in capsys.readouterr().err


def test_resume_under_other_settings_is_refused(tmp_path):
    """--resume with another seed (or size) exits 2 naming what differs; the run is kept."""
    out = tmp_path / "o"
    args = [
        "sysid",
        CART,
        "--out",
        str(out),
        *TINY,
        "--epochs",
        "2",
        "--models",
        "bb",
        "--no-plots",
    ]
    assert run_cli([*args, "--seed", "0"])[0] == 0
    before = (out / "report.json").read_text()
    code, _, err = run_cli([*args, "--seed", "1", "--resume"])
    assert_usage_error(code, err, "other settings", "seed: 0 there, 1 now")
    code, _, err = run_cli([*args, "--seed", "0", "--n-test", "64", "--resume"])
    assert_usage_error(code, err, "n_test: 128 there, 64 now")
    assert (out / "report.json").read_text() == before
    assert run_cli([*args, "--seed", "0", "--resume"])[0] == 0  # the same settings resume


@pytest.mark.parametrize("models", ["bb", "mwb"])
@pytest.mark.parametrize(
    "flag, value, fragment",
    [
        ("--actuated", "thigh_joint,nosuch", "--actuated: unknown nosuch"),
        ("--actuated", "thigh_joint,thigh_joint", "--actuated: thigh_joint named twice"),
        ("--contacts", "toe,nosuch", "--contacts: unknown nosuch"),
    ],
)
def test_urdf_names_are_checked_for_every_kind(tmp_path, models, flag, value, fragment):
    """Unknown or repeated --actuated joints and unknown --contacts frames exit 2 whatever the
    kinds, before anything is written."""
    data = tmp_path / "logs.npz"
    d = collect(load_spec(HOPPER), 16, seed=0)
    np.savez(data, x=d.x, u=d.u, x_next=d.x_next)
    names = {
        "--actuated": "thigh_joint,leg_joint,foot_joint",
        "--contacts": "toe,heel",
        flag: value,
    }
    out = tmp_path / "o"
    code, _, err = run_cli(
        [
            "sysid",
            "--urdf",
            str(REPO / "urdf" / "hopper.urdf"),
            "--actuated",
            names["--actuated"],
            "--contacts",
            names["--contacts"],
            "--dt",
            "0.01",
            "--data",
            str(data),
            "--models",
            models,
            "--out",
            str(out),
            "--no-progress",
        ]
    )
    assert_usage_error(code, err, fragment)
    assert not out.exists()


def test_a_rejected_run_leaves_no_folder_behind(tmp_path):
    """Data with NaN exits 2 without creating --out; the corrected rerun needs no --overwrite."""
    data = tmp_path / "nan.npz"
    save_cart_npz(data, 48, seed=3, nan_rows=(3,))
    out = tmp_path / "o"
    argv = [
        "sysid",
        CART,
        "--data",
        str(data),
        "--out",
        str(out),
        "--models",
        "bb",
        "--n-test",
        "32",
        "--epochs",
        "2",
        "--no-progress",
        "--no-plots",
    ]
    assert run_cli(argv)[0] == 2
    assert not out.exists()
    code, _, err = run_cli([*argv, "--drop-nonfinite"])
    assert code == 0, err


def test_own_data_matches_urdf_modes_by_contact_set(tmp_path):
    """graybox's own data (modes named heel_toe, ...) fits a --urdf run, whose modes are named
    by their frames (toe+heel): labels are matched by contact set, and gate accuracy reported."""
    spec = load_spec(HOPPER)
    data = tmp_path / "hopper.npz"
    assert main(["collect", HOPPER, "--n", "60", "--seed", "2", "--out", str(data)]) == 0
    out = tmp_path / "o"
    code, _, err = run_cli(
        [
            "sysid",
            "--urdf",
            spec.urdf,
            "--contacts",
            "toe,heel",
            "--actuated",
            "thigh_joint,leg_joint,foot_joint",
            "--data",
            str(data),
            "--models",
            "mbb",
            "--epochs",
            "2",
            "--out",
            str(out),
            "--no-progress",
            "--no-plots",
        ]
    )
    assert code == 0, err
    report = json.loads((out / "report.json").read_text())
    assert report["modes"] == ["toe", "heel", "toe+heel", "free"]
    own = load_npz(data)
    test_labels = set(own.meta["mode_names"][m] for m in own.mode)
    named = {"heel_toe": "toe+heel"}
    assert set(report["models"]["mbb"]["test_rmse_per_mode"]) <= {
        named.get(m, m) for m in test_labels
    }
    assert "gate_accuracy" in report["models"]["mbb"]


def test_n_train_beyond_the_data_is_said(tmp_path):
    """--n-train larger than the data uses all of it and says so."""
    data = tmp_path / "d.npz"
    save_cart_npz(data, 40, seed=1)
    code, _, err = run_cli(
        [
            "sysid",
            CART,
            "--data",
            str(data),
            "--n-train",
            "100",
            "--n-test",
            "16",
            "--models",
            "bb",
            "--epochs",
            "1",
            "--out",
            str(tmp_path / "o"),
            "--no-progress",
            "--no-plots",
        ]
    )
    assert code == 0
    assert "--n-train 100: the data hold only 40 transitions; using all of them" in err


def test_the_run_says_where_its_outputs_are(cart_run):
    """The last line names the run folder and the files written there."""
    run, _, stdout = cart_run
    last = stdout.strip().splitlines()[-1]
    assert last.startswith(f"wrote {run}:")
    for name in ("report.json", "models/", "identified.urdf", "learning_curves.png"):
        assert name in last
