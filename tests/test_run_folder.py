"""A run folder is the truth: its own copy of the spec, hash-checked loads, one-line load
errors, one writer at a time, and no MBRL run written into a folder of other files.

One tiny sysid run (MWB on a copy of the cart: a white box, so the URDF's masses shape every
prediction) serves the module; tests that edit or move the original spec put it back.
"""

from __future__ import annotations

import contextlib
import io
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from graybox.cli import main
from graybox.data import load_npz
from graybox.errors import GrayboxError
from graybox.folder_lock import LOCK_NAME, FolderBusy, folder_lock
from graybox.spec import load_spec
from graybox.sysid.load import load
from graybox.sysid.spec_copy import RunFolderMismatch

REPO = Path(__file__).resolve().parents[1]
ARGS = ["--n-train", "64", "--n-test", "64", "--epochs", "2", "--models", "mwb"]
ARGS += ["--no-progress", "--no-plots"]


def run_cli(argv: list[str]) -> tuple[int, str]:
    """Return (exit code, stderr) of ``graybox <argv>`` run in-process."""
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        code = main(argv)
    return code, err.getvalue()


@pytest.fixture(scope="module")
def cart(tmp_path_factory):
    """(spec TOML, URDF, run folder) of a tiny MWB run on a copy of the cart's files."""
    root = tmp_path_factory.mktemp("cart")
    for folder, name in (("models", "cart_elastic_wall.toml"), ("urdf", "cart_elastic_wall.urdf")):
        (root / folder).mkdir()
        shutil.copy(REPO / folder / name, root / folder / name)
    toml, urdf = (
        root / "models" / "cart_elastic_wall.toml",
        root / "urdf" / "cart_elastic_wall.urdf",
    )
    out = root / "run"
    code, err = run_cli(["sysid", str(toml), "--out", str(out), *ARGS])
    assert code == 0, err
    return toml, urdf, out


def loaded_rmse(run: Path, kind: str = "mwb") -> float:
    """Return the RMSE of ``load(run)`` on the run's test set."""
    test = load_npz(run / "data" / "test.npz")
    return float(np.sqrt(np.mean((load(run, kind)(test.x, test.u) - test.x_next) ** 2)))


@contextlib.contextmanager
def edited(path: Path, old: str, new: str):
    """Replace ``old`` by ``new`` in ``path`` while the block runs."""
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    try:
        yield
    finally:
        path.write_text(text)


def doubled_mass(urdf: Path) -> tuple[str, str]:
    """Return (old, new) text of the URDF's largest mass doubled (the cart body's: it changes
    every white-box prediction)."""
    value = max(re.findall(r'<mass value="([^"]+)"', urdf.read_text()), key=float)
    return f'<mass value="{value}"', f'<mass value="{2 * float(value)!r}"'


def heavier_cart(urdf: Path):
    """The cart's URDF with its body's mass doubled while the block runs."""
    return edited(urdf, *doubled_mass(urdf))


def coarser_white_box(toml: Path):
    """The cart's spec with 2 white-box substeps instead of 10 while the block runs (every
    white-box prediction changes; the saved weights still fit)."""
    return edited(toml, "substeps = 10                  # 1 ms", "substeps = 2  # 5 ms")


def test_the_run_folder_holds_its_spec_byte_for_byte(cart):
    """sysid copies the spec TOML and its URDF into <run>/spec/ in their relative layout; the
    saved model's recipe names the copies with their SHA-256."""
    toml, urdf, run = cart
    copy_toml = run / "spec" / "models" / toml.name
    copy_urdf = run / "spec" / "urdf" / urdf.name
    assert copy_toml.read_bytes() == toml.read_bytes()
    assert copy_urdf.read_bytes() == urdf.read_bytes()
    assert load_spec(copy_toml).hash == load_spec(toml).hash  # its relative urdf: the copy
    assert load_spec(copy_toml).urdf == str(copy_urdf)
    recipe = torch.load(run / "models" / "mwb.pt", weights_only=True)["recipe"]
    assert recipe["copy"]["spec"] == f"spec/models/{toml.name}"
    assert set(recipe["copy"]["sha256"]) == {f"spec/models/{toml.name}", f"spec/urdf/{urdf.name}"}


def test_editing_the_spec_after_a_run_keeps_the_loaded_model(cart):
    """load() after the original spec and URDF were edited gives the same test RMSE as
    before (and as the report): it rebuilds from the run's copy."""
    toml, urdf, run = cart
    report = json.loads((run / "report.json").read_text())
    before = loaded_rmse(run)
    assert before == pytest.approx(report["models"]["mwb"]["test_rmse"], rel=1e-9)
    with coarser_white_box(toml), heavier_cart(urdf):
        assert load_spec(toml).hash != report_hash(run)  # the edits did change the spec
        assert loaded_rmse(run) == before


def report_hash(run: Path) -> str:
    """Return the spec hash the run's saved MWB was fitted on."""
    return torch.load(run / "models" / "mwb.pt", weights_only=True)["recipe"]["spec_hash"]


def test_moving_the_spec_keeps_loading(cart):
    """load() works, with the same RMSE, after the original spec's folder was moved away."""
    toml, _, run = cart
    before = loaded_rmse(run)
    moved = toml.parent.with_name("models-moved")
    toml.parent.rename(moved)
    try:
        assert loaded_rmse(run) == before
    finally:
        moved.rename(toml.parent)


def test_a_tampered_copy_is_refused(cart, tmp_path):
    """A run whose copied URDF was edited is refused with one line naming that file."""
    _, urdf, run = cart
    shutil.copytree(run, tmp_path / "run")
    copy = tmp_path / "run" / "spec" / "urdf" / urdf.name
    old, new = doubled_mass(copy)
    copy.write_text(copy.read_text().replace(old, new, 1))
    with pytest.raises(RunFolderMismatch, match="not the file the run saved") as info:
        load(tmp_path / "run", "mwb")
    assert "\n" not in str(info.value) and urdf.name in str(info.value)


def test_a_run_without_a_copy_is_checked_by_the_spec_hash(cart, tmp_path):
    """A run folder of an older graybox (no spec/ copy) loads from the original spec while it
    is unchanged, and is refused (one line) once the spec was edited."""
    _, urdf, run = cart
    old = tmp_path / "old-run"
    shutil.copytree(run, old)
    shutil.rmtree(old / "spec")
    assert loaded_rmse(old) == loaded_rmse(run)
    with heavier_cart(urdf), pytest.raises(RunFolderMismatch, match="changed since the run") as e:
        load(old, "mwb")
    assert "\n" not in str(e.value)


def test_a_model_file_moved_out_of_its_run_is_checked_by_the_spec_hash(cart, tmp_path):
    """A models/<kind>.pt copied elsewhere loads from the original spec, hash-checked."""
    _, urdf, run = cart
    shutil.copy(run / "models" / "mwb.pt", tmp_path / "mwb.pt")
    load(tmp_path / "mwb.pt")
    with heavier_cart(urdf), pytest.raises(RunFolderMismatch):
        load(tmp_path / "mwb.pt")


@pytest.mark.parametrize("name", ["checkpoints/mwb/last.pt", "checkpoints/mwb/best.pt"])
def test_a_checkpoint_passed_as_a_model_is_one_line(cart, name):
    """load() of a fit checkpoint (last.pt or best.pt) is a one-line GrayboxError, not a
    KeyError."""
    _, _, run = cart
    with pytest.raises(GrayboxError, match="not a saved model") as info:
        load(run / name)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("keep", [0, 100, 0.5])
def test_a_truncated_model_file_is_one_line(cart, tmp_path, keep):
    """load() of an empty, a 100-byte or a half models/<kind>.pt is a one-line GrayboxError."""
    _, _, run = cart
    data = (run / "models" / "mwb.pt").read_bytes()
    (tmp_path / "mwb.pt").write_bytes(data[: int(keep * len(data)) if keep < 1 else keep])
    with pytest.raises(GrayboxError, match="cannot read the fitted model") as info:
        load(tmp_path / "mwb.pt")
    assert "\n" not in str(info.value)


@pytest.mark.skipif(torch.cuda.is_available(), reason="this machine has CUDA")
@pytest.mark.parametrize("device", ["cuda", "cuda:1", "gpu"])
def test_an_unavailable_device_is_one_line(cart, device):
    """load(device=...) naming a device this machine lacks is a one-line GrayboxError."""
    _, _, run = cart
    with pytest.raises(GrayboxError, match="device=") as info:
        load(run, "mwb", device=device)
    assert "\n" not in str(info.value)


def test_integer_inputs_are_cast_to_the_model_dtype(cart):
    """Integer numpy arrays and torch tensors predict as their float64 values (not truncated
    to integers); a float32 tensor keeps its dtype."""
    _, _, run = cart
    model = load(run, "mwb")
    test = load_npz(run / "data" / "test.npz")
    x, u = np.round(test.x * 4).astype(np.int64), np.round(test.u).astype(np.int32)
    want = model(x.astype(np.float64), u.astype(np.float64))
    np.testing.assert_array_equal(model(x, u), want)
    got = model(torch.from_numpy(x), torch.from_numpy(u))
    assert got.dtype == torch.float64 and not np.array_equal(want, np.round(want))
    np.testing.assert_array_equal(got.numpy(), want)
    assert model(torch.from_numpy(x).float(), torch.from_numpy(u).float()).dtype == torch.float32
    with pytest.raises(GrayboxError, match="x: expected real numbers"):
        model(np.full(x.shape, "a"), u)


def test_a_second_run_on_a_locked_out_is_refused(cart, tmp_path):
    """sysid --overwrite on a folder another run holds exits 2 naming it, and deletes or
    writes nothing; once the lock is released the same command runs."""
    toml, _, run = cart
    out = tmp_path / "run"
    shutil.copytree(run, out)
    before = sorted(str(p.relative_to(out)) for p in out.rglob("*"))
    argv = ["sysid", str(toml), "--out", str(out), *ARGS, "--overwrite"]
    with folder_lock(out):  # what the first run holds while it works
        code, err = run_cli(argv)
    assert code == 2 and str(out) in err and "in use by another graybox run" in err
    assert len(err.strip().splitlines()) == 1
    assert sorted(str(p.relative_to(out)) for p in out.rglob("*")) == before
    code, err = run_cli(argv)
    assert code == 0, err
    assert (out / LOCK_NAME).is_file() and (out / "report.json").is_file()


def test_the_lock_excludes_another_process(tmp_path):
    """folder_lock refuses while another process holds the folder's lock, and is free after
    that process ends (the kernel's lock, not a file's existence)."""
    holder = (
        "import fcntl, os, sys; fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT); "
        "fcntl.flock(fd, fcntl.LOCK_EX); print('held', flush=True); sys.stdin.read()"
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", holder, str(tmp_path / LOCK_NAME)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert proc.stdout.readline().strip() == "held"
        with pytest.raises(FolderBusy, match=str(tmp_path)), folder_lock(tmp_path):
            pass
    finally:
        proc.communicate("")
    with folder_lock(tmp_path):
        pass


def test_resuming_a_finished_run_keeps_fit_seconds(cart, tmp_path, monkeypatch):
    """sysid --resume of a finished run reports the fit_seconds it had, however slow the
    resumed call's clock (the fit loop's time is its checkpoint's)."""
    from graybox.fit import loop

    toml, _, run = cart
    shutil.copytree(run, tmp_path / "run")
    first = json.loads((run / "report.json").read_text())["models"]["mwb"]["fit_seconds"]

    class SlowClock:  # every reading 100 s after the last
        now = 0.0

        def perf_counter(self):
            self.now += 100.0
            return self.now

    monkeypatch.setattr(loop, "time", SlowClock())
    code, err = run_cli(["sysid", str(toml), "--out", str(tmp_path / "run"), *ARGS, "--resume"])
    assert code == 0, err
    again = json.loads((tmp_path / "run" / "report.json").read_text())["models"]["mwb"]
    # the fit's part is exact; the pipeline still times the (empty) warm start anew: < 1 s
    assert again["fit_seconds"] == pytest.approx(first, abs=1.0)


def test_mbrl_refuses_a_folder_of_other_files(tmp_path, capsys):
    """graybox mbrl --out a folder of unrelated files exits 2 naming one, writes nothing."""
    out = tmp_path / "notes"
    out.mkdir()
    (out / "thesis.tex").write_text("mine")
    argv = ["mbrl", str(REPO / "models" / "reacher.toml"), "--model", "bb", "--out", str(out)]
    argv += ["--episodes", "1", "--initial", "16", "--no-progress"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert "thesis.tex" in err and "not a graybox MBRL run folder" in err and "\n" not in err
    assert [p.name for p in out.iterdir()] == ["thesis.tex"]
