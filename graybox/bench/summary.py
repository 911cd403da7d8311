"""What a benchmark study did (the record every ``graybox bench`` study returns)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class RunSummary:
    """What a benchmark run did: runs fitted now, runs found done, figures written."""

    fitted: int = 0
    skipped: int = 0
    figures: list[Path] = field(default_factory=list)
