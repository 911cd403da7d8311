"""An online MBRL run's folder (the file edge of :mod:`graybox.control.online`).

After the first fit and after every episode the folder gets ``buffer.npz`` (all transitions so
far), ``checkpoint.pt`` (the resume point: settings, rows, model weights, buffer size),
``episodes.csv`` and ``learning_curve.png``. A run started again on the same folder resumes
after its last finished episode, if it has the same settings (spec content hash, seed, sizes
and budgets; only ``episodes`` may grow); a folder of other settings is an error, never
reused.
"""

from __future__ import annotations

import csv
from collections.abc import Callable
from pathlib import Path

import numpy as np

from graybox.atomic import atomic_write
from graybox.control.online import (
    COLUMNS,
    OnlineConfig,
    OnlineState,
    run_loop,
    run_settings,
)
from graybox.data import load_npz, save_npz
from graybox.data import ops as D
from graybox.errors import GrayboxError
from graybox.fit import load_checkpoint, save_atomic
from graybox.spec.schema import SystemSpec

CHECKPOINT, BUFFER, CSV, PLOT = "checkpoint.pt", "buffer.npz", "episodes.csv", "learning_curve.png"
RUN_FILES = (CHECKPOINT, BUFFER, CSV, PLOT)  # what a run writes into its folder
FORMAT = 2


class RunFolder:
    """The files of one online run (a :class:`~graybox.control.online.RunStore`).

    Raises:
        GrayboxError: ``out`` is a file.
    """

    def __init__(self, out: str | Path):
        self.out = Path(out)
        if self.out.exists() and not self.out.is_dir():
            raise GrayboxError(f"{self.out} is a file, not a run folder")

    def checkpoint(self) -> dict | None:
        """Return the folder's checkpoint payload, None if it holds no run yet."""
        path = self.out / CHECKPOINT
        return load_checkpoint(path) if path.is_file() else None

    def load(self, settings: dict) -> OnlineState | None:
        """Return the run to resume, None for a new one.

        Raises:
            GrayboxError: the folder holds a run of other settings (named), or files of no
                run (named: nothing is written into a folder of other files).
        """
        saved = self.checkpoint()
        if saved is None:
            self._check_foreign()
            return None
        if not isinstance(saved, dict) or saved.get("settings") != settings:
            old = saved.get("settings") or {} if isinstance(saved, dict) else {}
            diff = sorted(k for k in settings if old.get(k) != settings[k])
            raise GrayboxError(
                f"{self.out} holds another run (it differs in "
                f"{', '.join(diff)}); use a new --out, or delete the folder to "
                "start over"
            )
        buffer = None
        if saved["n_buffer"]:
            buffer = D.subset(load_npz(self.out / BUFFER), np.arange(saved["n_buffer"]))
        return OnlineState(settings, list(saved["rows"]), buffer, saved["model"])

    def _check_foreign(self) -> None:
        """Raise GrayboxError if the folder, holding no checkpoint, holds other files than a
        run's own (a first save cut short leaves some of them: those are overwritten)."""
        if not self.out.is_dir():
            return
        temps = tuple(f".{name}." for name in RUN_FILES)  # atomic_write's, left by a kill
        foreign = sorted(
            p.name
            for p in self.out.iterdir()
            if p.name not in RUN_FILES and not p.name.startswith(temps)
        )
        if foreign:
            more = f" and {len(foreign) - 1} more" if len(foreign) > 1 else ""
            raise GrayboxError(
                f"{self.out} is not a graybox MBRL run folder (no {CHECKPOINT}; it holds "
                f"{foreign[0]!r}{more}): refusing to write into it; use an empty or a new folder"
            )

    def save(self, state: OnlineState) -> None:
        """Write the buffer, then the checkpoint (the resume point), then the CSV and plot."""
        self.out.mkdir(parents=True, exist_ok=True)
        if state.buffer is not None:
            save_npz(self.out / BUFFER, state.buffer)
        save_atomic(
            {
                "format": FORMAT,
                "settings": state.settings,
                "rows": state.rows,
                "n_buffer": len(state.buffer) if state.buffer is not None else 0,
                "model": state.model,
            },
            self.out / CHECKPOINT,
        )
        write_csv(self.out / CSV, state.rows)
        if state.rows:
            plot_learning_curve(state.rows, self.out / PLOT)


def resume_state(out: Path, spec: SystemSpec, kind: str, config: OnlineConfig) -> dict | None:
    """Return the checkpoint of the run in ``out`` (None: no run there yet).

    Raises:
        GrayboxError: ``out`` holds a run of other settings (named), or another checkpoint.
    """
    folder = RunFolder(out)
    if folder.load(run_settings(spec, kind, config)) is None:
        return None
    return folder.checkpoint()


def run_online(
    spec: SystemSpec,
    kind: str,
    out: str | Path,
    config: OnlineConfig,
    *,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    threads: int | None = 1,
) -> list[dict]:
    """Run (or resume) the online MBRL loop in the folder ``out``; return the episode rows.

    See :func:`graybox.control.online.run_loop` for the arguments.

    Raises:
        UsageError: an unknown kind or a count below 1.
        GrayboxError: a spec without reward terms, or ``out`` holding another run.
    """
    return run_loop(spec, kind, config, RunFolder(out), progress=progress, log=log, threads=threads)


def write_csv(path: Path, rows: list[dict]) -> None:
    """Write the episode rows (:data:`COLUMNS`) to ``path`` atomically."""

    def write(fh) -> None:
        writer = csv.DictWriter(fh, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)

    atomic_write(path, write, text=True)


def plot_learning_curve(rows: list[dict], path: Path) -> None:
    """Plot the return per episode (failed episodes marked x) to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ep = np.array([r["episode"] for r in rows])
    ret = np.array([r["return"] for r in rows])
    failed = np.array([bool(r["failed"]) for r in rows])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ep, ret, "o-", label=rows[0]["model"])
    if failed.any():
        ax.plot(ep[failed], ret[failed], "rx", label="MPPI failed")
    ax.set(xlabel="episode", ylabel="return", title=f"{rows[0]['system']}, seed {rows[0]['seed']}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
