"""``graybox export``'s work: a sysid run folder's fitted model to a serialized casadi.Function
file, checked against the torch model on the run's test set first (the I/O edge)."""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as cs

from graybox.atomic import atomic_write
from graybox.errors import GrayboxError
from graybox.export.context import Symbolic, check_symbolic
from graybox.export.function import max_deviation, to_casadi
from graybox.export.registry import NoCasadiForm

TOLERANCE = 1e-9  # the largest |casadi - torch| an export may have on the test set


class ExportMismatch(RuntimeError):
    """The exported function differs from the torch model: a bug in an exporter."""


@dataclass(frozen=True)
class ExportReport:
    """What one export wrote.

    Attributes:
        path: the file (``casadi.Function.load(path)`` reads it).
        function: the exported Function.
        kind: the model kind.
        n_test: test samples it was checked on (0: the run holds no test set).
        max_error: max |casadi - torch| over them (NaN without a test set).
    """

    path: Path
    function: cs.Function
    kind: str
    n_test: int
    max_error: float


def fitted_kinds(run: Path) -> list[str]:
    """Return the kinds a run folder holds a fitted model of (``models/<kind>.pt``)."""
    return sorted(p.stem for p in (run / "models").glob("*.pt")) if run.is_dir() else []


def check_destination(path: Path) -> None:
    """Raise a GrayboxError naming ``path`` unless a file can be written there."""
    folder = path.parent
    if path.is_dir():
        raise GrayboxError(f"--casadi {path}: is a folder, not a file")
    if not folder.is_dir():
        raise GrayboxError(f"--casadi {path}: no such folder {folder}")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise GrayboxError(f"--casadi {path}: the folder {folder} is not writable")


def export_run(
    run: str | os.PathLike, kind: str, path: str | os.PathLike, symbolic: Symbolic = "sx"
) -> ExportReport:
    """Write the fitted ``kind`` of a ``graybox sysid`` run folder to ``path``.

    The function is checked against the torch model on the run's test set before it is
    written: ``data/test.npz`` (simulated) or ``data/heldout.npz`` (the test transitions of a
    run given ``--data``, split from it or from ``--test``).

    Raises:
        GrayboxError: no such run folder or fitted kind, a kind with no CasADi form (naming
            the module class), an unwritable ``path``.
        ExportMismatch: the function differs from the torch model by more than TOLERANCE.
    """
    from graybox.data import load_npz
    from graybox.sysid.load import load
    from graybox.sysid.run import HELDOUT_SET, TEST_SET

    run, path = Path(run), Path(path)
    check_symbolic(symbolic)
    if not run.is_dir():
        raise GrayboxError(f"RUN {run}: no such run folder")
    if not (run / "models" / f"{kind}.pt").is_file():
        have = ", ".join(fitted_kinds(run)) or "none"
        raise GrayboxError(f"--kind {kind}: {run} holds no fitted {kind} (it has: {have})")
    check_destination(path)
    model = load(run, kind)
    try:
        fn = to_casadi(model.module, symbolic, name=f"{model.spec.name}_{kind}")
    except NoCasadiForm as exc:
        raise GrayboxError(f"--kind {kind}: {exc}") from None
    n_test, error = 0, float("nan")
    found = [run / name for name in (TEST_SET, HELDOUT_SET) if (run / name).is_file()]
    if found:
        test = load_npz(found[0])
        n_test, error = len(test.x), max_deviation(fn, model.module, test.x, test.u)
        if not error <= TOLERANCE:
            raise ExportMismatch(
                f"the exported {kind} differs from the torch model by {error:.3g} "
                f"(> {TOLERANCE:g}) on {found[0]}"
            )
    write_function(fn, path)
    return ExportReport(path, fn, kind, n_test, error)


def write_function(fn: cs.Function, path: Path) -> None:
    """Write ``fn`` atomically in ``casadi.Function.save``'s format (``Function.load`` reads it)."""
    with tempfile.TemporaryDirectory() as tmp:
        fn.save(str(Path(tmp) / "function.casadi"))
        data = (Path(tmp) / "function.casadi").read_bytes()
    try:
        atomic_write(path, lambda fh: fh.write(data))
    except OSError as exc:
        raise GrayboxError(f"--casadi {path}: cannot write: {exc.strerror}") from None
