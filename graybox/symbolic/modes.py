"""Contact modes: which frames hold contact. A mode is a tuple of distinct frame names."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from itertools import combinations

from graybox.errors import GrayboxError


def check_mode(mode: Sequence[str], frame_names: Iterable[str]) -> tuple[str, ...]:
    """Return ``mode`` as a tuple after checking it names distinct, existing frames."""
    from graybox.errors import FrameNotFound

    if isinstance(mode, str):
        raise GrayboxError(
            f"a contact mode is a tuple of frame names, not a string: use ({mode!r},)"
        )
    mode = tuple(mode)
    known = set(frame_names)
    for name in mode:
        if name not in known:
            raise FrameNotFound(name, known)
    if len(set(mode)) != len(mode):
        dup = sorted({n for n in mode if mode.count(n) > 1})
        raise GrayboxError(f"contact mode {mode} lists frame(s) twice: {', '.join(dup)}")
    return mode


def enumerate_modes(frames: Sequence[str], include_free: bool = True) -> list[tuple[str, ...]]:
    """Return every non-empty subset of ``frames`` by size, then the free mode ``()``.

    For (toe, heel) this is [(toe,), (heel,), (toe, heel), ()], the paper's Hopper modes.
    """
    frames = tuple(frames)
    if len(set(frames)) != len(frames):
        raise GrayboxError(f"contact frames listed twice: {frames}")
    modes = [c for k in range(1, len(frames) + 1) for c in combinations(frames, k)]
    return modes + [()] if include_free else modes
