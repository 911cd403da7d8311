"""Fit one model kind; for a kind with variants, let the data choose among them.

A kind with variants (:attr:`graybox.kinds.registry.ModelKind.variants`: NMOE's residual
structures under ``residual = "auto"``) is chosen on the fit's validation split, in rounds
that each cost more than the last and see more data:

1. **warm start**: each variant is warm-started as the kind always is (NMOE: MWB's theta and
   gate h, its network pretrained by regression) and scored; one whose validation error is
   above :data:`SCREEN` x the lowest is not trained;
2. **race**: with more than one left, each trains the first 1/:data:`RACE` of its epochs
   (checkpointed); one whose validation error is then above SCREEN x the lowest stops there;
3. **fit**: the rest finish their fits, each resumed from its race checkpoint, so that it
   goes on exactly as one uninterrupted fit would (optimizer, schedule, early stopping and
   random stream restored); the lowest validation error after the fit is kept (ties: the
   first).

The kind's fit time counts every variant's warm start, the race of those stopped there and
the whole fit of the others. (Measured, an xArm 7 with a cable: both structures passed the
warm-start screen; fitting both to the end took NMOE's fit to 1.66-1.84 x MWB's, with the
race, which stopped the actuator network after 14 of its 53 epochs, 1.54-1.56 x.)
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from graybox import kinds as K
from graybox.atomic import atomic_write
from graybox.errors import GrayboxError
from graybox.fit import FitResult, validation_error
from graybox.fit.checkpoint import LAST
from graybox.kinds.options import kind_options
from graybox.nn import Expert
from graybox.vocabulary import StopReason

# a variant whose validation error is above SCREEN x the lowest (after the warm starts, or
# after the race) is not fitted further
SCREEN = 2.0
RACE = 4  # the race is the first 1/RACE of each variant's epochs
RECORD = "race.json"  # in the kind's checkpoint folder: the race's outcome, for a resume


@dataclass(frozen=True)
class KindFit:
    """One kind's fit: the model kept, its record, its fit time [s] (the warm start's reused
    fits once, every variant's warm start and fit), whether Ctrl-C stopped it, and, for a
    kind with variants, the options kept and each variant's validation errors (mean squared
    next-state error) by its option values: ``{"start": after its warm start, "race": after
    the race (None: no race ran), "fitted": after its fit (None: not fitted to the end),
    "screened": whether a screen stopped it}``."""

    model: Expert
    fitted: FitResult
    seconds: float
    overrides: dict | None = None
    candidates: dict[str, dict] | None = None
    interrupted: bool = False


@dataclass(frozen=True)
class RaceResult:
    """A variant's race: its validation error after it (mean squared next-state error of its
    best weights; NaN if it diverged), the epochs it ran and its time [s]."""

    val_error: float
    epochs: int
    seconds: float


@dataclass(eq=False)
class _Entrant:
    """A warm-started variant: its label (None for a kind without variants), options,
    model, warm start, validation error after it and its time [s]; after the race, its
    result (and the race's fit record when it ran in this process)."""

    label: str | None
    overrides: dict | None
    model: Expert
    ws: K.WarmStart
    start: float | None
    took: float
    race: RaceResult | None = None
    race_fit: FitResult | None = None


def fit_kind(
    assembly, kind, normalizer, train_t, config, result, seconds, log, progress, ckpt, resume
) -> KindFit:
    """Fit ``kind`` (with variants: the rounds of the module docstring). ``ckpt``: the
    kind's checkpoint folder (None: none is kept; a race then checkpoints to a temporary
    folder); ``resume``: continue from its checkpoints (a race already decided is not run
    again: its outcome is read back from RECORD). Ctrl-C inside a fit's epochs ends it as
    interrupted (the best finished variant kept); anywhere else (a warm start, a restore, a
    checkpoint write) it raises FitInterrupted."""
    variants = K.get(kind).variants(kind_options(assembly.spec, kind)) or (None,)
    if len(variants) > 1 and config.val_fraction <= 0:
        raise GrayboxError(
            f"{kind}: choosing among {len(variants)} variants needs a validation split "
            "(val_fraction > 0)"
        )
    started, reused = _warm_starts(
        assembly, kind, variants, normalizer, train_t, config, result, seconds, progress
    )
    own = sum(e.took for e in started)  # the warm starts' time; the fits' is added below
    lowest = min(_finite(e.start) for e in started)
    candidates: dict[str, dict] = {}
    entrants = []
    for e in started:
        if e.label is not None and _finite(e.start) > SCREEN * lowest:
            candidates[e.label] = _candidate(e, screened=True)
            log(f"{_said(kind, e)}, above {SCREEN:g} x the lowest: not fitted")
        else:
            entrants.append(e)
    try:
        with contextlib.ExitStack() as stack:
            raced = len(entrants) > 1
            if raced and ckpt is None:
                ckpt = Path(
                    stack.enter_context(tempfile.TemporaryDirectory(prefix="graybox-race-"))
                )
            if raced:
                entrants, spent, stopped = _race(assembly, kind, entrants, ckpt, resume, log)
                if stopped is not None:
                    return _after_ctrl_c(stopped, entrants, started, candidates, own + reused)
                own += spent
                for e in started:
                    if e.race is not None and all(e is not k for k in entrants):
                        candidates[e.label] = _candidate(e, screened=True)
            best, stopped = None, None
            for i, e in enumerate(entrants):
                where = ckpt / e.label if ckpt is not None and e.label else ckpt
                fitted = assembly.train(
                    kind,
                    e.model,
                    e.ws,
                    checkpoint_dir=where,
                    resume=raced or (resume and where is not None),
                )
                own += fitted.seconds  # with a race: the race's time included
                fit = KindFit(e.model, fitted, own + reused, e.overrides)
                if fitted.stopped_reason == StopReason.INTERRUPTED:
                    stopped = fit
                    for r in entrants[i:] if raced else ():  # their races ran (the stopped
                        candidates[r.label] = _candidate(r)  # one's is in its time)
                        own += r.race.seconds if r is not e else 0.0
                    break
                if e.label is None:
                    return fit
                candidates[e.label] = _candidate(e, fitted=fitted.val_error)
                raced_to = f", {e.race.val_error:.4g} after its race" if e.race is not None else ""
                log(
                    f"{_said(kind, e)}{raced_to}, {fitted.val_error:.4g} fitted, "
                    f"network {fitted.residual}"
                )
                if best is None or _finite(fitted.val_error) < _finite(best.fitted.val_error):
                    best = fit
    except KeyboardInterrupt:  # outside an epoch loop: a restore, a checkpoint write
        raise K.FitInterrupted from None
    kept = best if best is not None else stopped
    return dataclasses.replace(
        kept,
        seconds=own + reused,
        candidates=_in_order(started, candidates),
        interrupted=stopped is not None,
    )


def _race(assembly, kind, entrants, root: Path, resume: bool, log):
    """Train each entrant for the first 1/RACE of its epochs, checkpointed to root/label
    (no fall-back, no polish: those belong to the fit's end), and record the outcome in
    root/RECORD; return (the entrants within SCREEN x the lowest validation error then, the
    race time of the others [s], the entrant stopped by Ctrl-C or None). Resumed: an
    outcome recorded for these very entrants is taken as it is (their checkpoints have
    moved on since), else the race goes on from its checkpoints."""
    record = root / RECORD
    if not resume:  # an earlier run's checkpoints must not be resumed by this one's fits
        record.unlink(missing_ok=True)
        for e in entrants:
            (root / e.label / LAST).unlink(missing_ok=True)
    recorded = _read_record(record) if resume else {}
    if set(recorded) == {e.label for e in entrants}:
        for e in entrants:
            e.race = recorded[e.label]
    else:
        for e in entrants:
            short = dataclasses.replace(
                e.ws.config,
                epochs=race_epochs(e.ws.config.epochs),
                white_box_fallback=False,
                polish_iterations=0,
            )
            fitted = assembly.train(
                kind,
                e.model,
                dataclasses.replace(e.ws, config=short),
                checkpoint_dir=root / e.label,
                resume=resume,
            )
            e.race_fit = fitted
            if fitted.stopped_reason == StopReason.INTERRUPTED:
                return [r for r in entrants if r.race is not None], 0.0, e
            diverged = fitted.stopped_reason == StopReason.NAN or fitted.val_error is None
            error = math.nan if diverged else fitted.val_error
            e.race = RaceResult(error, len(fitted.history), fitted.seconds)
        _write_record(record, entrants)
    lowest = min(_finite(e.race.val_error) for e in entrants)
    kept, spent = [], 0.0
    for e in entrants:
        if _finite(e.race.val_error) > SCREEN * lowest:
            spent += e.race.seconds
            log(
                f"{_said(kind, e)}, {e.race.val_error:.4g} after {e.race.epochs} of its "
                f"{e.ws.config.epochs} epochs ({e.race.seconds:.1f} s), above {SCREEN:g} x "
                "the lowest: stopped there"
            )
        else:
            kept.append(e)
    return kept, spent, None


def _read_record(path: Path) -> dict[str, RaceResult]:
    """The race outcome recorded at ``path`` by label ({} if there is none)."""
    if not path.is_file():
        return {}
    return {k: RaceResult(**v) for k, v in json.loads(path.read_text()).items()}


def _write_record(path: Path, entrants: list[_Entrant]) -> None:
    text = json.dumps({e.label: dataclasses.asdict(e.race) for e in entrants}, indent=1)
    atomic_write(path, lambda f: f.write(text), text=True)


def race_epochs(epochs: int) -> int:
    """Return the race's epochs for a fit of ``epochs``: the first 1/RACE of them."""
    return max(1, math.ceil(epochs / RACE))


def _after_ctrl_c(stopped: _Entrant, raced, started, candidates, seconds) -> KindFit:
    """Ctrl-C in the race: keep the entrant with the lowest validation error among those
    whose race finished, else the one stopped; the run is marked interrupted. ``seconds``:
    the time before the race [s]; every race run so far is added."""
    done = sorted(raced, key=lambda e: _finite(e.race.val_error))
    e = done[0] if done else stopped
    for r in done:
        candidates[r.label] = _candidate(r)
    seconds += sum(r.race_fit.seconds for r in [*raced, stopped])
    fitted = dataclasses.replace(
        e.race_fit, stopped_reason=StopReason.INTERRUPTED, message=stopped.race_fit.message
    )
    return KindFit(
        e.model, fitted, seconds, e.overrides, _in_order(started, candidates), interrupted=True
    )


def _in_order(started: list[_Entrant], candidates: dict) -> dict | None:
    """The candidates in the variants' order (None if there are none)."""
    return {e.label: candidates[e.label] for e in started if e.label in candidates} or None


def _candidate(e: _Entrant, fitted: float | None = None, screened: bool = False) -> dict:
    race = e.race.val_error if e.race is not None else None
    return {"start": e.start, "race": race, "fitted": fitted, "screened": screened}


def _said(kind: str, e: _Entrant) -> str:
    """The log line's start for a variant: its validation error after its warm start."""
    return (
        f"{kind} ({e.label}): validation error {e.start:.4g} after its warm start ({e.took:.1f} s)"
    )


def _warm_starts(assembly, kind, variants, normalizer, train_t, config, result, seconds, progress):
    """Return ([an _Entrant per variant], the run's reused fits' time [s], once). A warm
    start's own fit (MWB, when the run has none) is made once and handed to the next
    variant. Ctrl-C raises FitInterrupted."""
    started, reused = [], None
    shared = (
        dict(result.models),
        dict(seconds),
        {k: len(f.history) for k, f in result.fits.items()},
    )
    try:
        for overrides in variants:
            model = assembly.build(kind, normalizer, overrides)
            t0 = time.perf_counter()
            ws = assembly.warm_start(
                kind, model, normalizer, train_t, config, *shared[:2], progress, shared[2]
            )
            start = validation_error(model, train_t, ws.config) if overrides else None
            took = time.perf_counter() - t0
            shared = (ws.fitted, ws.fit_seconds, ws.fit_epochs)
            reused = ws.seconds if reused is None else reused
            label = "-".join(str(v) for v in overrides.values()) if overrides else None
            started.append(_Entrant(label, overrides, model, ws, start, took))
    except KeyboardInterrupt:
        raise K.FitInterrupted from None
    return started, reused


def _finite(v: float | None) -> float:
    """A validation error, +inf where it is not finite (a fit that diverged)."""
    return v if v is not None and math.isfinite(v) else math.inf
