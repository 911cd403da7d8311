"""A new system is a TOML and a URDF: a spec copied under a new name, with its own settings,
runs through collect, sysid and mbrl, and every setting comes from the spec, not from code."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from graybox.cli import main
from graybox.data import load_npz
from graybox.envs import SystemEnv

REPO = Path(__file__).resolve().parents[1]


def write_system(folder: Path) -> Path:
    """Copy the cart spec and URDF as "sled", with [env]/[study]/[networks] of its own."""
    text = (REPO / "models" / "cart_elastic_wall.toml").read_text()
    (folder / "urdf").mkdir()
    (folder / "models").mkdir()
    (folder / "urdf" / "sled.urdf").write_text(
        (REPO / "urdf" / "cart_elastic_wall.urdf").read_text()
    )
    text = text.replace('"../urdf/cart_elastic_wall.urdf"', '"../urdf/sled.urdf"')
    text = text.replace("episode_steps = 300", "episode_steps = 7")
    text = text.replace("start = { slider = 0.3 }", "start = { slider = 0.45 }")
    text = text.replace("bb = { hidden = [32] }", "bb = { hidden = [5] }")
    path = folder / "models" / "sled.toml"
    path.write_text(text)
    return path


def test_a_copied_spec_runs_collect_sysid_and_mbrl_with_its_own_settings(tmp_path, capsys):
    """collect, sysid and mbrl run on the new system; the network size, episode length and
    start state are the new spec's own."""
    spec = str(write_system(tmp_path))
    data = tmp_path / "sled.npz"
    assert main(["collect", spec, "--n", "48", "--seed", "1", "--out", str(data)]) == 0
    assert load_npz(data).meta["system"] == "sled"
    run = tmp_path / "run"
    assert (
        main(
            [
                "sysid",
                spec,
                "--models",
                "bb",
                "--data",
                str(data),
                "--n-test",
                "32",
                "--epochs",
                "2",
                "--no-progress",
                "--no-plots",
                "--out",
                str(run),
            ]
        )
        == 0
    )
    report = json.loads((run / "report.json").read_text())
    assert report["system"] == "sled"
    assert report["models"]["bb"]["n_params"] == (3 * 5 + 5) + (5 * 2 + 2)  # hidden = [5]
    mbrl = tmp_path / "mbrl"
    assert (
        main(
            [
                "mbrl",
                spec,
                "--model",
                "bb",
                "--episodes",
                "1",
                "--initial",
                "16",
                "--horizon",
                "3",
                "--samples",
                "4",
                "--fit-steps",
                "4",
                "--refit-steps",
                "2",
                "--no-progress",
                "--out",
                str(mbrl),
            ]
        )
        == 0
    ), capsys.readouterr().err
    with open(mbrl / "episodes.csv") as fh:
        (row,) = list(csv.DictReader(fh))
    assert row["system"] == "sled" and row["steps"] == "7"  # [env] episode_steps
    env = SystemEnv(spec)
    assert env.max_episode_steps == 7
    np.testing.assert_allclose(env.nominal_state(), [0.45, 0.0])  # [env] start
