"""graybox bench: the sweep on a local Ray, resuming, the results CSV's checks, errors, figures."""

from __future__ import annotations

import csv
import logging
from pathlib import Path

import numpy as np
import pytest

from graybox.bench import figures
from graybox.bench.regenerate import regenerate
from graybox.bench.results import COLUMNS, ResultsCorrupted, ResultsStore
from graybox.bench.sweep import plan
from graybox.cli import main

REPO = Path(__file__).resolve().parents[1]
DEMO = REPO / "tests" / "data" / "bench_demo"
TINY = [
    "--systems",
    "cart_elastic_wall",
    "--sizes",
    "16,32",
    "--seeds",
    "1",
    "--models",
    "bb,mwb",
    "--epochs",
    "2",
    "--n-test",
    "64",
    "--no-progress",
]


@pytest.fixture(scope="module")
def local_ray():
    """A local Ray with 2 workers for this module (its startup costs seconds)."""
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level=logging.ERROR)
    yield ray
    ray.shutdown()


def _row(system="cart_elastic_wall", model="bb", n_train=16, seed=0, rmse=0.1, **extra):
    row = dict.fromkeys(COLUMNS)
    row.update(
        system=system,
        model=model,
        n_train=n_train,
        seed=seed,
        effects_scale=1.0,
        n_test=64,
        test_rmse=rmse,
        fit_seconds=0.5,
        epochs=2,
        stopped_reason="max_epochs",
        n_params=10,
        graybox_version="0",
    )
    row.update(extra)
    return row


def test_sweep_writes_rows_then_rerun_skips(local_ray, tmp_path, capsys):
    """A tiny sweep writes one row per run with the columns; a rerun fits nothing."""
    out = tmp_path / "de"
    assert main(["bench", "data-efficiency", *TINY, "--out", str(out)]) == 0
    lines = (out / "results.csv").read_text().splitlines()
    assert lines[0].split(",") == list(COLUMNS)
    rows = ResultsStore(out / "results.csv").rows
    assert sorted((r["model"], r["n_train"]) for r in rows) == [
        ("bb", 16),
        ("bb", 32),
        ("mwb", 16),
        ("mwb", 32),
    ]
    assert all(r["test_rmse"] > 0 and r["fit_seconds"] > 0 for r in rows)
    assert all(r["gate_accuracy"] is not None for r in rows if r["model"] == "mwb")
    assert (out / "data_efficiency.png").stat().st_size > 0
    assert "4 runs fitted, 0 skipped" in capsys.readouterr().out
    before = (out / "results.csv").read_text()
    assert main(["bench", "data-efficiency", *TINY, "--out", str(out)]) == 0
    assert "0 runs fitted, 4 skipped" in capsys.readouterr().out
    assert (out / "results.csv").read_text() == before


def test_gating_phase_writes_trajectories(local_ray, tmp_path):
    """The phase gating study (the cart's [study] gating) writes h on three zero-input
    trajectories and its figure."""
    out = tmp_path / "gating"
    assert (
        main(
            [
                "bench",
                "gating",
                "--parts",
                "phase",
                "--seeds",
                "1",
                "--n-train",
                "16",
                "--epochs",
                "1",
                "--n-test",
                "64",
                "--no-progress",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    traj = figures.read_table(out / "gating_cart_elastic_wall_trajectories.csv")
    assert set(traj["trajectory"]) == {0.0, 1.0, 2.0}
    assert ((traj["h1"] + traj["h2"] - 1.0) ** 2).max() < 1e-12
    assert (out / "gating_cart_elastic_wall.png").is_file()


def test_plan_fits_only_missing_kinds():
    """A cell with some kinds finished is planned with the missing kinds only."""
    done = {
        ("cart_elastic_wall", "bb", 16, 0, 1.0, "h"),
        ("cart_elastic_wall", "mwb", 16, 0, 1.0, "h"),
        ("cart_elastic_wall", "bb", 32, 0, 1.0, "h"),
    }
    cells = plan(
        ["cart_elastic_wall"], [16, 32], [0], ["bb", "mwb"], done, hashes={"cart_elastic_wall": "h"}
    )
    assert [(c.n_train, c.kinds) for c in cells] == [(32, ("mwb",))]
    edited = plan(
        ["cart_elastic_wall"],
        [16, 32],
        [0],
        ["bb", "mwb"],
        done,
        hashes={"cart_elastic_wall": "other"},
    )  # an edited spec: nothing is done
    assert [(c.n_train, c.kinds) for c in edited] == [(16, ("bb", "mwb")), (32, ("bb", "mwb"))]


def test_append_keeps_rows_and_leaves_no_temp_files(tmp_path):
    """Appending rewrites the file with the old rows first; no temporary file stays."""
    store = ResultsStore(tmp_path / "r.csv")
    store.append([_row(seed=0)])
    store.append([_row(seed=1), _row(seed=2, rmse=float("nan"))])
    again = ResultsStore(tmp_path / "r.csv")
    assert [r["seed"] for r in again.rows] == [0, 1, 2]
    assert again.rows[0]["gate_accuracy"] is None
    assert [p.name for p in tmp_path.iterdir()] == ["r.csv"]


@pytest.mark.parametrize(
    "bad, line, what",
    [
        ("header", 1, "header"),
        ("columns", 3, "fields"),
        ("number", 3, "not a number"),
    ],
)
def test_corrupted_csv_names_the_line(tmp_path, bad, line, what):
    """A bad header, a short row or an unparsable number is reported with its line number."""
    path = tmp_path / "results.csv"
    ResultsStore(path).append([_row(seed=0), _row(seed=1)])
    lines = path.read_text().splitlines()
    if bad == "header":
        lines[0] = lines[0].replace("test_rmse,", "rmse,")
    elif bad == "columns":
        lines[2] = lines[2].rsplit(",", 1)[0]
    else:
        lines[2] = lines[2].replace(",0.1,", ",zero point one,")
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ResultsCorrupted, match=f"line {line}: .*{what}"):
        ResultsStore(path)


def test_cli_refuses_a_corrupted_csv_and_keeps_it(tmp_path, capsys):
    """The sweep exits 2 with one line naming the bad line and leaves the file unchanged."""
    out = tmp_path / "de"
    ResultsStore(out / "results.csv").append([_row()])
    text = (out / "results.csv").read_text().replace(",0.1,", ",x,")
    (out / "results.csv").write_text(text)
    assert main(["bench", "data-efficiency", *TINY, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "line 2" in err and "test_rmse" in err
    assert (out / "results.csv").read_text() == text


@pytest.mark.parametrize(
    "args, message",
    [
        (["--systems", "cartpole"], "unknown system 'cartpole'; systems: cart_elastic_wall"),
        (["--models", "bb,gp"], "unknown model kind(s) gp"),
        (["--address", "127.0.0.1:1"], "cannot start the Ray cluster at 127.0.0.1:1"),
    ],
)
def test_bad_arguments_give_one_line_and_exit_2(tmp_path, capsys, args, message):
    """An unknown system or model, or an unreachable --address: one error line, exit 2."""
    assert main(["bench", "data-efficiency", *TINY, *args, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert not (tmp_path / "results.csv").exists()


def test_data_efficiency_figure_from_a_partial_csv(tmp_path):
    """The figure is drawn from whatever rows exist (missing seeds, NaN RMSEs, one model)."""
    store = ResultsStore(tmp_path / "results.csv")
    store.append(
        [
            _row(n_train=n, seed=s, rmse=0.1 / n**0.5 * (1 + s))
            for n in (16, 32, 64)
            for s in range(3 if n < 64 else 1)
        ]
    )
    store.append(
        [
            _row(model="nmoe", n_train=16, rmse=float("nan")),
            _row(system="reacher", model="nmoe", n_train=16, rmse=0.05),
        ]
    )
    png = figures.data_efficiency(store.path, tmp_path / "fig.png")
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert figures.data_efficiency(tmp_path / "missing.csv", tmp_path / "none.png") is None


def test_regenerate_draws_every_figure_from_the_demo_csvs(tmp_path):
    """The committed demo CSVs give all four figures; a missing folder gives notes only."""
    done = regenerate(DEMO, tmp_path)
    assert sorted(p.name for p in done.values() if p) == [
        "data_efficiency.png",
        "gating_cart_elastic_wall.png",
        "gating_reacher.png",
        "mbrl.png",
    ]
    notes = []
    assert not any(regenerate(tmp_path / "nothing", tmp_path, log=notes.append).values())
    assert len(notes) == 3 and all("skipped" in n for n in notes)


def test_regenerate_draws_the_second_configurations_beside_the_first(tmp_path):
    """gating_paper/ and mbrl_paper_kt/ are drawn too; into one folder with their names."""
    import shutil

    results = tmp_path / "results"
    for src, dst in [("gating", "gating"), ("gating", "gating_paper"), ("mbrl", "mbrl_paper_kt")]:
        shutil.copytree(DEMO / src, results / dst)
    done = regenerate(results, tmp_path / "out")
    names = sorted(p.name for p in done.values() if p)
    assert names == [
        "gating_cart_elastic_wall.png",
        "gating_paper-gating_cart_elastic_wall.png",
        "gating_paper-gating_reacher.png",
        "gating_reacher.png",
        "mbrl_paper_kt-mbrl.png",
    ]
    in_place = regenerate(results)
    assert in_place["mbrl_paper_kt/mbrl.png"] == results / "mbrl_paper_kt" / "mbrl.png"
    assert (results / "gating_paper" / "gating_reacher.png").is_file()


def test_a_legacy_csv_without_spec_hash_is_read_and_upgraded(tmp_path):
    """A results CSV of an older graybox (no spec_hash column) reads with spec_hash None, and
    the next append rewrites it with the column."""
    path = tmp_path / "results.csv"
    legacy = [c for c in COLUMNS if c != "spec_hash"]
    row = _row()
    path.write_text(
        ",".join(legacy)
        + "\n"
        + ",".join("" if row[c] is None else str(row[c]) for c in legacy)
        + "\n"
    )
    store = ResultsStore(path)
    assert store.rows[0]["spec_hash"] is None and store.rows[0]["test_rmse"] == 0.1
    store.append([_row(seed=1, spec_hash="abc")])
    again = ResultsStore(path)
    assert path.read_text().splitlines()[0].split(",") == list(COLUMNS)
    assert [r["spec_hash"] for r in again.rows] == [None, "abc"]


def test_a_failing_task_is_reported_after_the_others_finish(local_ray):
    """One task that raises gives TasksFailed naming it; the other results still arrive."""
    from graybox.bench.ray_pool import TasksFailed, run_tasks

    def halve(label, n):
        if n < 0:
            raise ValueError(f"negative: {n}")
        return n / 2

    got = {}
    with pytest.raises(TasksFailed, match="1 of 3 tasks failed; first: bad: ValueError"):
        run_tasks(
            [(halve, ("a", 2)), (halve, ("bad", -1)), (halve, ("c", 4))],
            lambda i, v: got.__setitem__(i, v),
            max_in_flight=2,
        )
    assert got == {0: 1.0, 2: 2.0}


MBRL_TINY = [
    "--systems",
    "cart_elastic_wall",
    "--models",
    "mwb,truth",
    "--seeds",
    "2",
    "--episodes",
    "2",
    "--episode-steps",
    "4",
    "--horizon",
    "3",
    "--samples",
    "4",
    "--fit-steps",
    "10",
    "--refit-steps",
    "3",
    "--initial-samples",
    "32",
    "--no-progress",
]


def test_mbrl_study_gathers_every_run_then_rerun_skips(local_ray, tmp_path, capsys):
    """The study runs each (model, seed) once, gathers the rows, summarizes against the truth,
    and a rerun skips every finished run."""
    from graybox.bench import mbrl_figure

    out = tmp_path / "mbrl"
    assert main(["bench", "mbrl", *MBRL_TINY, "--out", str(out)]) == 0
    assert "4 runs done, 0 skipped" in capsys.readouterr().out
    with open(out / "results.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert {(r["model"], r["seed"], r["episode"]) for r in rows} == {
        (m, s, e) for m in ("mwb", "truth") for s in "01" for e in "01"
    }
    assert all(int(r["steps"]) == 4 for r in rows)
    summary = {r["model"]: r for r in mbrl_figure.summary(out / "results.csv")}
    truth = [float(r["return"]) for r in rows if r["model"] == "truth"]
    truth_final = np.mean(
        [float(r["return"]) for r in rows if r["model"] == "truth" and r["episode"] == "1"]
    )
    assert summary["truth"]["final_mean"] == pytest.approx(truth_final)
    assert summary["mwb"]["final_vs_truth"] == pytest.approx(
        summary["mwb"]["final_mean"] / np.mean(truth)
    )
    assert summary["mwb"]["seeds"] == 2 and summary["mwb"]["episodes"] == 2
    assert (out / "mbrl.png").stat().st_size > 0 and (out / "summary.csv").is_file()
    before = (out / "results.csv").read_text()
    assert main(["bench", "mbrl", *MBRL_TINY, "--out", str(out)]) == 0
    assert "0 runs done, 4 skipped" in capsys.readouterr().out
    assert (out / "results.csv").read_text() == before
    other = [a if a != "3" else "5" for a in MBRL_TINY]  # another horizon, the same folders
    assert main(["bench", "mbrl", *other, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "holds another run" in err and "horizon" in err
    assert (out / "results.csv").read_text() == before


@pytest.mark.parametrize(
    "args", [["--models", "bogus"], ["--systems", "nope"], ["--seeds", "0"], ["--episodes", "0"]]
)
def test_mbrl_study_bad_arguments_exit_2(tmp_path, capsys, args):
    out = ["--out", str(tmp_path / "m"), "--no-progress"]
    assert main(["bench", "mbrl", *args, *out]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_applicable_leaves_out_kinds_that_cannot_model_a_system_and_says_so():
    """LS cannot model the Hopper's contact modes: it is left out there, with one line, and
    kept on the Reacher; a model in ``always`` applies everywhere."""
    from graybox.bench.summary import applicable
    from graybox.spec import load_spec, spec_path

    specs = {s: load_spec(spec_path(s)) for s in ("reacher", "hopper")}
    lines = []
    out = applicable(["nmoe", "ls", "truth"], specs, lines.append, always=("truth",))
    assert out == {"reacher": ["nmoe", "ls", "truth"], "hopper": ["nmoe", "truth"]}
    assert lines == ["hopper: ls cannot model it: skipped"]
