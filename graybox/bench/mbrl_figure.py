"""The MBRL study's figure and summary (paper, figure 5), from ``results.csv`` alone.

Per system: the cumulative return over the episodes (mean ± std over seeds) for each model,
and the final performance, the last episode's return (mean ± std). A failed episode (MPPI gave
a non-finite input) counts with the return it earned before it stopped.

The truth model learns nothing, so its episodes are samples of one performance: its reference
return is the mean over all its episodes and seeds, and where it ran fewer episodes than the
learned models its cumulative curve is continued (dashed) at that mean.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from graybox.bench.style import model_order, model_style, pyplot, save, system_order


def returns(path: Path) -> dict[tuple[str, str], np.ndarray]:
    """Return {(system, model): returns (seeds, episodes)}: the seeds that ran episodes 0..n-1,
    n the most any seed of that (system, model) ran (an unfinished seed is left out)."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    runs: dict[tuple[str, str, int], dict[int, float]] = {}
    for r in rows:
        runs.setdefault((r["system"], r["model"], int(r["seed"])), {})[int(r["episode"])] = float(
            r["return"]
        )
    out: dict[tuple[str, str], list] = {}
    for (system, model, _), by_episode in sorted(runs.items()):
        out.setdefault((system, model), []).append(by_episode)
    table = {}
    for key, seeds in out.items():
        n = max(len(s) for s in seeds)
        full = [[s[e] for e in range(n)] for s in seeds if all(e in s for e in range(n))]
        if full:
            table[key] = np.array(full)
    return table


def _std(values: np.ndarray, axis: int = 0) -> np.ndarray:
    """The sample standard deviation (ddof 1) over seeds; 0 for a single seed."""
    return values.std(axis=axis, ddof=1) if values.shape[axis] > 1 else 0 * values.mean(axis)


def summary(path: Path) -> list[dict]:
    """Return one row per (system, model): seeds, episodes, the final (last-episode) return's
    mean and sample std over seeds, the total return's, the total over the first ``common``
    episodes (the fewest any learned model of the system ran, for learning-speed comparisons;
    the truth's continued at its mean where it ran fewer), and the final return as a fraction
    of the truth's reference (its mean episode return)."""
    table = returns(path)
    systems = system_order({s for s, _ in table})
    models = model_order({m for _, m in table})
    rows = []
    for (system, model), r in sorted(table.items(), key=lambda kv: _key(kv[0], systems, models)):
        truth = table.get((system, "truth"))
        reference = float(truth.mean()) if truth is not None else float("nan")
        learned = [v.shape[1] for (s, m), v in table.items() if s == system and m != "truth"]
        common = min(learned) if learned else r.shape[1]
        final = r[:, -1]
        common_total = r[:, :common].sum(1).mean() + (
            max(0, common - r.shape[1]) * float(r.mean()) if model == "truth" else 0.0
        )
        rows.append(
            {
                "system": system,
                "model": model,
                "seeds": r.shape[0],
                "episodes": r.shape[1],
                "final_mean": float(final.mean()),
                "final_std": float(_std(final)),
                "total_mean": float(r.sum(1).mean()),
                "total_std": float(_std(r.sum(1))),
                "common_episodes": common,
                "common_total_mean": float(common_total),
                "final_vs_truth": float(final.mean() / reference)
                if reference > 0
                else float("nan"),
            }
        )
    return rows


def _key(key: tuple[str, str], systems: list[str], models: list[str]) -> tuple[int, int]:
    system, model = key
    return systems.index(system), models.index(model)


def figure(path: Path, png: Path) -> Path | None:
    """Draw the study's figure from ``path`` to ``png``; None if the CSV has no full run."""
    if not Path(path).is_file():
        return None
    table = returns(path)
    systems = system_order({s for s, _ in table})
    if not systems:
        return None
    plt = pyplot()
    fig, axes = plt.subplots(2, len(systems), figsize=(4.2 * len(systems), 7), squeeze=False)
    for col, system in enumerate(systems):
        top, bottom = axes[0, col], axes[1, col]
        models = model_order({m for s, m in table if s == system})
        longest = max(table[(system, m)].shape[1] for m in models)
        for i, model in enumerate(models):
            label, color = model_style(model)
            r = table[(system, model)]
            cum = np.cumsum(r, axis=1)
            ep = np.arange(1, r.shape[1] + 1)
            top.plot(ep, cum.mean(0), "o-", color=color, label=label, ms=3)
            top.fill_between(
                ep, cum.mean(0) - _std(cum), cum.mean(0) + _std(cum), color=color, alpha=0.15
            )
            if model == "truth" and r.shape[1] < longest:  # continued at its mean return
                more = np.arange(r.shape[1], longest + 1)
                top.plot(
                    more, cum.mean(0)[-1] + r.mean() * (more - r.shape[1]), "--", color=color, lw=1
                )
            bottom.bar(i, r[:, -1].mean(), yerr=_std(r[:, -1]), color=color, capsize=3)
        top.set(title=system, xlabel="episode", ylabel="cumulative return")
        bottom.set(xticks=range(len(models)), ylabel="final-episode return")
        bottom.set_xticklabels([model_style(m)[0].split(" ")[0] for m in models])
        if col == 0:
            top.legend(fontsize=8)
    n = {r.shape[0] for r in table.values()}
    fig.suptitle(f"MBRL with MPPI, mean ± std (sample) over {'/'.join(map(str, sorted(n)))} seeds")
    fig.tight_layout()
    return save(fig, plt, png)
