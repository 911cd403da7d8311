"""What a benchmark study did (the record every ``graybox bench`` study returns)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from graybox.spec.schema import SystemSpec


@dataclass
class RunSummary:
    """What a benchmark run did: runs fitted now, runs found done, figures written."""

    fitted: int = 0
    skipped: int = 0
    figures: list[Path] = field(default_factory=list)


def applicable(
    models: Sequence[str],
    specs: Mapping[str, SystemSpec],
    log: Callable[[str], None],
    always: Sequence[str] = (),
) -> dict[str, list[str]]:
    """Return, per system, the models (in ``models`` order) whose kind can model it
    (``ModelKind.applies``; LS needs a robot without contact), logging one line per system
    that leaves some out. Models in ``always`` (MBRL's "truth") apply everywhere."""
    from graybox import kinds

    out = {}
    for system, spec in specs.items():
        out[system] = [m for m in models if m in always or kinds.get(m).applies(spec) is None]
        left = [m for m in models if m not in out[system]]
        if left:
            log(f"{system}: {', '.join(left)} cannot model it: skipped")
    return out
