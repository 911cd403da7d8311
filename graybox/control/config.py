"""The online MBRL loop's settings, one dataclass: the command-line flags of ``graybox mbrl``
and ``graybox bench mbrl`` and the study's overridable settings are generated from its fields.

Light on purpose (the standard library and graybox's vocabulary only): the CLI reads the
fields to build its flags and checks the values before any heavy import.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

from graybox.errors import UsageError
from graybox.vocabulary import Backend, InitialSampler, parse


def _setting(
    default,
    help: str,
    *,
    least: int | None = 1,
    flags: tuple[str, ...] = (),
    unset: str = "",
):
    """A field of :class:`OnlineConfig`: its default, its flag's help, the least legal count
    (None: not a count), any extra flags (the first is always ``--<name>``) and what the
    default None means (``unset``)."""
    metadata = {"help": help, "least": least, "flags": flags, "unset": unset}
    return field(default=default, metadata=metadata)


@dataclass(frozen=True)
class OnlineConfig:
    """Settings of :func:`graybox.control.online.run_loop`.

    Attributes:
        episodes: episodes to run in total (a resumed run continues up to this many).
        seed: seeds the initial data, model initialisation, fits, start states and MPPI noise.
        initial_samples: size of the random-input dataset.
        episode_steps: episode length (None: the spec's ``[env] episode_steps``).
        horizon, samples: MPPI T and K (None: the spec's).
        fit_steps: optimizer-step budget of the first fit (None: ``default_fit_config``'s).
        refit_steps: optimizer-step budget of each warm-started refit.
        backend: white-box op backend ("c" on the CPU).
        initial_sampler: the random-input dataset: "uniform" (the paper's: states uniform in
            the spec's ranges, :func:`graybox.data.collect`) or "env" (random-input episodes
            from the task's start states, inputs within ``[mppi] input_scale`` of the limits:
            :func:`graybox.control.episode.random_episodes`).
        refit_every: also refit every this many steps within an episode, on the buffer and the
            episode so far, and plan with the refitted model from then on (0: only after
            each episode, the paper's).
        rollout_horizon: the fits' multi-step loss horizon (:mod:`graybox.fit.rollout`;
            1: the one-step loss only, the paper's).
    """

    episodes: int = _setting(20, "episodes in total")
    seed: int = _setting(0, "random seed", least=0)
    initial_samples: int = _setting(
        256, "random-input transitions before the first episode", flags=("--initial",)
    )
    episode_steps: int | None = _setting(None, "episode length", unset="the spec's")
    horizon: int | None = _setting(None, "MPPI horizon T", unset="the spec's")
    samples: int | None = _setting(None, "MPPI samples K", unset="the spec's")
    fit_steps: int | None = _setting(None, "first-fit step budget", unset="graybox's default fit")
    refit_steps: int = _setting(2000, "optimizer steps per refit")
    backend: str = _setting(Backend.C.value, "white-box op backend", least=None)
    initial_sampler: str = _setting(
        InitialSampler.UNIFORM.value,
        "initial data: uniform in the spec's ranges (the paper's) or random-input episodes "
        "from the task's start states",
        least=None,
    )
    refit_every: int = _setting(
        0, "also refit every N steps within an episode (0: only after each episode)", least=0
    )
    rollout_horizon: int = _setting(
        1, "multi-step loss over windows of N transitions (1: one-step loss only)"
    )

    def __post_init__(self):
        """Refuse counts out of range, an unknown sampler or backend, naming the field."""
        for f in fields(self):
            value, least = getattr(self, f.name), f.metadata["least"]
            if least is None or value is None:
                continue
            if isinstance(value, bool) or not isinstance(value, int) or value < least:
                raise UsageError(f"{f.name} must be an integer >= {least}, got {value!r}")
        for name, enum in (("initial_sampler", InitialSampler), ("backend", Backend)):
            try:
                parse(enum, getattr(self, name), name)
            except ValueError as exc:
                raise UsageError(str(exc)) from None


CHOICES = {"initial_sampler": InitialSampler, "backend": Backend}  # the enumerated settings
STUDY_SETTINGS = tuple(f.name for f in fields(OnlineConfig) if f.name not in ("seed", "backend"))
"""The settings a study's ``[study]`` table gives and ``graybox bench mbrl`` overrides."""
