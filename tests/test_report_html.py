"""report.html: escaped, every table present, self-contained, and its figures load in Chromium."""

from __future__ import annotations

import base64
import contextlib
import io
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from graybox.cli import main
from graybox.sysid.report_html import render

REPO = Path(__file__).resolve().parents[1]
REACHER = str(REPO / "models" / "reacher.toml")
HOSTILE = "<script>alert(1)</script>&amp"
# a 1x1 PNG (a valid image), and bytes no browser decodes
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg=="
)
COUNT_LOADED = (
    "<script>window.addEventListener('load',()=>{document.title='loaded:'+"
    "[...document.images].filter(i=>i.naturalWidth>0).length})</script>"
)


def hostile_report() -> dict:
    """A report.json dict with every optional block, its names hostile HTML."""
    row = {"nominal": 1.0, "initial": 1.1, "identified": 0.9, "true": 1.0, "unit": "kg"}
    rows = {
        f"mass:{HOSTILE}": {**row, "std": 0.01, "interval95": [0.88, 0.92], "identifiable": True},
        "armature:j&1": {**row, "std": None, "interval95": None, "identifiable": False},
    }
    ident = {
        "rank": 1,
        "condition_number": 1e9,
        "unidentifiable": ["armature:j&1"],
        "combinations": [{"singular_value": 1e-9, "loadings": {"armature:j&1": 0.71}}],
    }
    model = {
        "test_rmse": 0.5,
        "test_rmse_normalized": 0.2,
        "test_rmse_per_mode": {HOSTILE: 0.5},
        "fit_seconds": 1.5,
        "n_params": 10,
        "epochs": 3,
        "best_epoch": 2,
        "stopped_reason": "max_epochs",
        "val_rmse": [1.0, 0.8, 0.9],
        "parameters": rows,
        "identifiability": ident,
        "uncertainty": "white box parameters",
        "uncertainty_estimator": "Newey–West over 12 lags, rows correlated along trajectories",
        "uncertainty_seconds": 0.01,
        "distance_to_optimum": 0.37,
        "polish": {"steps": 7, "kept": True, "val_before": 0.125, "val_after": 0.0625},
        "base_parameters": {
            "rank": 1,
            "n_columns": 2,
            "parameters": [{"combination": f"{HOSTILE} + 2 x", "value": 3.0}],
        },
        "residual": {"structure": "state", "network": "reverted"},
        "rollout_rmse": {"1": 0.1, "10": 0.4, "50": 1.25},
        "test_rmse_onpolicy": 0.75,
    }
    return {
        "system": HOSTILE,
        "n_train": 64,
        "n_test": 128,
        "seed": 0,
        "modes": [HOSTILE],
        "models": {"mwb": model},
        "whitebox": {"variant": "graybox", "drives": {"armature": "learned"}},
    }


def check_self_contained(page: str) -> None:
    """Assert that ``page`` runs no script and loads nothing but data URIs."""
    assert "<script" not in page.lower() and "<link" not in page.lower()
    assert "href=" not in page and "url(" not in page
    assert "http://" not in page and "https://" not in page
    assert 'src="' not in page
    sources = re.findall(r"src='([^']*)'", page)
    assert all(src.startswith("data:image/png;base64,") for src in sources)


def test_render_escapes_names_and_holds_every_table():
    """Hostile names arrive escaped; runs, metrics, parameters, identifiability, base
    parameters, white box and figures are all on the page."""
    page = render(hostile_report(), {"learning_curves.png": PNG, "parameters.png": PNG})
    assert "<script>" not in page and "&lt;script&gt;alert(1)&lt;/script&gt;&amp;amp" in page
    assert "armature:j&amp;1" in page and "armature:j&1" not in page
    for heading in (
        "<h2>Run</h2>",
        "<h2>Models</h2>",
        "mwb: identified parameters",
        "mwb: identifiability",
        "Near-null combinations",
        "mwb: base parameters",
        "<h2>White box</h2>",
        "<h2>Figures</h2>",
    ):
        assert heading in page
    for cell in ("interval95", "0.88, 0.92", "test_rmse_onpolicy", "rollout 50", "1.25", "0.37"):
        assert cell in page
    assert "state: reverted" in page and "drives.armature" in page and "+0.71 armature" in page
    assert "white box parameters; Newey–West over 12 lags" in page
    assert "theta polished (LM steps)" in page and "0.125, 0.0625" in page
    assert page.count("src='data:image/png;base64,") == 2
    check_self_contained(page)


def chromium() -> str:
    """The headless Chromium binary; skip without one (fail on CI, which installs it)."""
    found = shutil.which("chromium-headless-shell") or shutil.which("chromium")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("CI must have chromium-headless-shell (.ci/run installs it)")
        pytest.skip("no chromium-headless-shell or chromium on PATH")
    return found


def images_loaded(page: str, tmp_path: Path) -> int:
    """Return how many of ``page``'s images Chromium decoded (a probe in a copy of it)."""
    probe = tmp_path / "probe.html"
    probe.write_text(page.replace("</body>", COUNT_LOADED + "</body>"), encoding="utf-8")
    dom = subprocess.run(
        [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--dump-dom", probe.as_uri()],
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    ).stdout
    titles = re.findall(r"<title>loaded:(\d+)</title>", dom)
    assert len(titles) == 1, dom[:300]
    return int(titles[0])


def test_chromium_probe_counts_only_decoded_images(tmp_path):
    """The probe tells a broken figure from a good one (so a pass below means something)."""
    page = render(hostile_report(), {"good.png": PNG, "broken.png": b"not a png"})
    assert images_loaded(page, tmp_path) == 1


@pytest.fixture(scope="module")
def reacher_run(tmp_path_factory) -> Path:
    """A tiny `graybox sysid` run on the reacher (MWB and LS, 1 epoch): its folder."""
    out = tmp_path_factory.mktemp("reacher") / "run"
    argv = ["sysid", REACHER, "--out", str(out), "--n-train", "32", "--n-test", "32"]
    argv += ["--epochs", "1", "--models", "mwb,ls", "--no-progress"]
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        assert main(argv) == 0
    return out


def test_sysid_run_writes_a_self_contained_page(reacher_run):
    """The run folder's report.html holds both models and embeds every figure written."""
    page = (reacher_run / "report.html").read_text(encoding="utf-8")
    figures = sorted(p.name for p in reacher_run.glob("*.png"))
    assert figures and page.count("src='data:image/png;base64,") == len(figures)
    assert "mwb: identifiability" in page and "ls: base parameters" in page
    check_self_contained(page)


def test_sysid_page_figures_load_in_chromium(reacher_run, tmp_path):
    """Headless Chromium decodes every figure of the run's report.html."""
    page = (reacher_run / "report.html").read_text(encoding="utf-8")
    assert images_loaded(page, tmp_path) == len(list(reacher_run.glob("*.png")))


def test_report_command_rewrites_the_page(reacher_run, capsys):
    """`graybox report RUN` rewrites the same page from report.json; no report.json: exit 2."""
    before = (reacher_run / "report.html").read_bytes()
    (reacher_run / "report.html").unlink()
    assert main(["report", str(reacher_run)]) == 0
    assert (reacher_run / "report.html").read_bytes() == before
    assert main(["report", str(reacher_run / "models")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "no report.json" in err
