"""The paper's MBRL study (section 4.4, figure 5): ``graybox mbrl`` runs for every system, model
and seed, as Ray tasks, gathered into one CSV.

Each (system, model, seed) is one Ray task running :func:`graybox.control.online.run_online`
in ``<out>/runs/<system>-<model>-seed<seed>/``; a run folder resumes after its last finished
episode, so an interrupted study picks up where it stopped. When a run finishes, its rows join
``<out>/results.csv`` (the columns of :data:`graybox.control.online.COLUMNS`), rebuilt from
every run folder's ``episodes.csv``.

Each spec's ``[study]`` table holds its reduced settings in the committed study (the paper's
episode counts and MPPI sizes cost hours per run on two cores): fewer and shorter episodes,
smaller T and K than ``[mppi]``, and shorter refits. Any of them can be overridden for all
systems at once.

``results.csv`` gathers every run folder under ``<out>/runs`` (also those of an earlier call
with other systems or models); use a fresh ``--out`` for a separate study.

This module plans and runs; the figure and summary are :mod:`graybox.bench.mbrl_figure`.
"""

from __future__ import annotations

import csv
import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path

from graybox.bench import mbrl_figure
from graybox.bench.figures import write_table
from graybox.bench.summary import RunSummary, applicable
from graybox.control.config import STUDY_SETTINGS, OnlineConfig
from graybox.control.online import TRUTH, model_choices
from graybox.control.run_folder import CSV, resume_state, run_online, write_csv
from graybox.errors import UsageError
from graybox.spec import SystemSpec, load_spec, spec_path, system_names

OVERRIDABLE = STUDY_SETTINGS  # what a study's caller may override (OnlineConfig's fields)


def run_name(system: str, model: str, seed: int) -> str:
    """Return the run folder's name under ``<out>/runs``."""
    return f"{system}-{model}-seed{seed}"


def study_config(spec: SystemSpec, seed: int, **overrides) -> OnlineConfig:
    """Return the study's settings for ``spec`` (its ``[study]`` table) and ``seed``; None
    overrides are ignored."""
    given = {k: v for k, v in overrides.items() if v is not None}
    unknown = sorted(set(given) - set(OVERRIDABLE))
    if unknown:
        raise UsageError(
            f"cannot override {', '.join(unknown)}; overridable: {', '.join(OVERRIDABLE)}"
        )
    st = spec.study
    config = OnlineConfig(
        episodes=st.episodes,
        seed=seed,
        initial_samples=st.initial_samples,
        episode_steps=st.episode_steps,
        horizon=st.horizon,
        samples=st.samples,
        refit_steps=st.refit_steps,
        initial_sampler=st.initial_sampler,
        refit_every=st.refit_every,
        rollout_horizon=st.rollout_horizon,
    )
    return dataclasses.replace(config, **given)


def mbrl_systems() -> list[str]:
    """Return the MBRL study's default systems: the bundled ones with a ``[reward]`` whose
    ``[study] mbrl`` is true."""
    specs = [load_spec(spec_path(s)) for s in system_names()]
    return [s.name for s in specs if s.reward.terms and s.study.mbrl]


def _task(spec_file: str, model: str, out: str, config: OnlineConfig) -> list[dict]:
    """One Ray task: run (or resume) one online run; return its rows."""
    return run_online(load_spec(spec_file), model, out, config, progress=False)


def mbrl_study(
    out: Path,
    systems: Sequence[str],
    models: Sequence[str],
    seeds: Sequence[int],
    *,
    address: str | None = None,
    workers: int | None = None,
    progress: bool = True,
    log: Callable[[str], None] = lambda s: None,
    **overrides,
) -> RunSummary:
    """Run every (system, model, seed) not finished under ``out``; write results.csv, the
    figure ``mbrl.png`` and ``summary.csv`` (:mod:`graybox.bench.mbrl_figure`).

    Returns:
        the runs done now (``fitted``), found finished (``skipped``), and the figure.

    Raises:
        UsageError, UnknownSystem: bad arguments (nothing is run).
        ClusterUnavailable, TasksFailed: as ``graybox bench data-efficiency``.
    """
    from graybox.bench.ray_pool import ray_session, run_tasks

    out = Path(out).resolve()  # Ray workers may run elsewhere
    systems, models, seeds = (list(dict.fromkeys(v)) for v in (systems, models, seeds))
    unknown = sorted(set(models) - set(model_choices()))
    if unknown or not models:
        raise UsageError(
            f"unknown model(s) {', '.join(unknown) or '(none)'}; choose from "
            f"{', '.join(model_choices())}"
        )
    if not seeds or not systems:
        raise UsageError("at least one system and one seed are needed")
    specs = {s: load_spec(spec_path(s)) for s in systems}
    for system in systems:  # bad overrides: one error line before anything else
        study_config(specs[system], seeds[0], **overrides)
    calls, skipped = [], 0
    mine = applicable(models, specs, log, always=(TRUTH,))
    for seed in seeds:  # seed-major: an interrupted study has whole seeds of every system
        for system in systems:
            config = study_config(specs[system], seed, **overrides)
            for model in mine[system]:
                folder = out / "runs" / run_name(system, model, seed)
                # a folder of other settings (an edited spec, other sizes) is an error here,
                # before anything runs; never a silently reused result
                state = resume_state(folder, specs[system], model, config)
                if state is not None and len(state["rows"]) >= config.episodes:
                    skipped += 1
                    continue
                calls.append((_task, (specs[system].path, model, str(folder), config)))
    if skipped:
        log(f"{skipped} runs already finished under {out}/runs: skipped")
    if calls:
        from tqdm.std import tqdm

        bar = tqdm(total=len(calls), disable=not progress, desc="mbrl study", unit="run")

        def done(i: int, rows: list[dict]) -> None:
            gather(out)
            bar.update(1)

        try:
            with ray_session(address, workers):
                run_tasks(calls, done, max_in_flight=workers)
        finally:
            bar.close()
    results = gather(out)
    summary = RunSummary(fitted=len(calls), skipped=skipped)
    png = mbrl_figure.figure(results, out / "mbrl.png")
    summary.figures += [png] if png else []
    rows = mbrl_figure.summary(results)
    if rows:
        write_table(out / "summary.csv", {k: [r[k] for r in rows] for k in rows[0]})
    return summary


def read_rows(path: Path) -> list[dict]:
    """Return the rows of one ``episodes.csv`` (none if it does not exist)."""
    if not Path(path).is_file():
        return []
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def gather(out: Path) -> Path:
    """Rebuild ``<out>/results.csv`` from every ``<out>/runs/*/episodes.csv``; return its path."""
    rows = [
        row for folder in sorted((Path(out) / "runs").glob("*")) for row in read_rows(folder / CSV)
    ]
    path = Path(out) / "results.csv"
    Path(out).mkdir(parents=True, exist_ok=True)
    write_csv(path, rows)
    return path
