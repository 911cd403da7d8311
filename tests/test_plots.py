"""The sysid run's parameter figure: truths and guesses on their own axes, distinct styles."""

from __future__ import annotations

from types import SimpleNamespace

import matplotlib.image
import numpy as np

from graybox.sysid import plots
from graybox.sysid.report import ParameterRow


def _run(with_truth: bool, n: int = 18):
    rows = {
        f"mass:link{i}": ParameterRow(1.0, 0.8, 1.1, true=(1.2 if with_truth and i % 2 else None))
        for i in range(n)
    }
    report = SimpleNamespace(models={"nmoe": SimpleNamespace(parameters=rows, warm_start="mwb")})
    traj = np.linspace(0.9, 1.1, 6)[:, None] * np.ones((1, n))
    fits = {"nmoe": SimpleNamespace(theta_trajectory={"wb": traj}, best_epoch=3)}
    return fits, report


def test_parameters_without_truth_get_their_own_row(tmp_path):
    """Parameters with a truth are plotted as value / true, those without as value / nominal,
    and a run with no truth at all draws only the nominal row; the figure is written."""
    fits, report = _run(with_truth=True)
    rows = plots._parameter_rows([(None, report.models["nmoe"].parameters)])
    assert [has for _, has in rows] == [True, False]
    assert plots.parameter_trajectories(fits, report, tmp_path / "p.png")
    assert matplotlib.image.imread(tmp_path / "p.png").shape[0] > 400  # two rows
    fits, report = _run(with_truth=False)
    assert plots._parameter_rows([(None, report.models["nmoe"].parameters)]) == [
        ("value / nominal (no truth)", False)
    ]


def test_every_parameter_has_its_own_style():
    """18 parameters get 18 different (colour, line style) pairs, 45 too."""
    for n in (18, 45):
        assert len(set(plots._styles(n))) == n


def test_heldout_coordinates_skip_the_quaternion():
    """A floating base's held-out subplots are its x, y, z and each one-dof joint's q,
    never its quaternion (solo12: q indices 3..6)."""
    from graybox.robot import Robot

    coords = plots.position_coordinates(Robot.from_urdf("solo12", root_joint="auto"))
    assert [i for i, _ in coords] == [0, 1, 2, *range(7, 19)]
    assert coords[0][1] == "root_joint:x" and coords[3][1] == "FL_HAA"
