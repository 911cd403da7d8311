"""How figures name and colour the model kinds and order the systems (from the registry and
the bundled specs, so a new kind or system needs nothing here)."""

from __future__ import annotations

from graybox import kinds as K
from graybox.spec import system_names

TRUTH_STYLE = ("truth (MuJoCo)", "k")


def model_style(kind: str) -> tuple[str, str | None]:
    """Return (label, colour) of a model kind; "truth" is MuJoCo; an unknown name as it is."""
    if kind == "truth":
        return TRUTH_STYLE
    if kind in K.names():
        k = K.get(kind)
        return k.label, k.color
    return kind, None


def model_order(kinds) -> list[str]:
    """Return ``kinds`` in registry order (truth first), unknown names last, sorted."""
    known = ["truth", *K.names()]
    return [k for k in known if k in kinds] + sorted(set(kinds) - set(known))


def system_order(systems) -> list[str]:
    """Return ``systems`` in the bundled specs' order, others after them, sorted."""
    bundled = list(system_names())
    return [s for s in bundled if s in systems] + sorted(set(systems) - set(bundled))


def pyplot():
    """Return matplotlib's pyplot on the Agg backend (figures go to files only)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, plt, png):
    """Save ``fig`` to ``png`` (creating its folder), close it, return the path."""
    from pathlib import Path

    png = Path(png)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120)
    plt.close(fig)
    return png
