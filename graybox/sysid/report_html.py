"""The report page of a sysid run folder: report.html, one self-contained file.

:func:`render` is pure: report.json's dict (schema: :mod:`graybox.sysid.report`) and the
figures' PNG bytes in, an HTML page out, with its CSS inline, the figures as base64 data URIs
and no script or external reference, so the file opens anywhere, offline, as it is. Every text
is escaped: parameter, joint and mode names come from user URDFs. :func:`write_report_html`
is the file edge: it reads a run folder's report.json and figures and writes report.html.
"""

from __future__ import annotations

import base64
import json
import math
from collections.abc import Sequence
from html import escape
from pathlib import Path

from graybox.errors import DataError
from graybox.sysid.report import candidate_scores

FIGURES = ("learning_curves.png", "parameters.png", "gating_phase.png", "heldout_trajectory.png")
ROLLOUT_STEPS = ("1", "10", "50")
CSS = """
body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1400px;padding:0 1em;color:#222}
h1{font-size:1.5em}h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}
h3{font-size:1em}.scroll{overflow-x:auto}
table{border-collapse:collapse;margin:.5em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.2em .5em;text-align:right;white-space:nowrap}
th{background:#f3f3f3}td.name{text-align:left}img{max-width:100%;border:1px solid #eee}
"""


def render(report: dict, figures: dict[str, bytes]) -> str:
    """Return the report page of one run.

    Args:
        report: report.json's dict (see :mod:`graybox.sysid.report`); fields a run did not
            write are left out of the page.
        figures: PNG bytes by file name (e.g. ``"learning_curves.png"``), shown in
            :data:`FIGURES`' order, then the others by name.

    Returns:
        The page, a complete HTML document.
    """
    models = report.get("models", {})
    title = f"graybox sysid: {report.get('system', '?')}"
    parts = [
        f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>{escape(title)}"
        f"</title><style>{CSS}</style></head><body><h1>{escape(title)}</h1>",
        "<h2>Run</h2>",
        _key_values(_settings(report)),
        "<h2>Models</h2>",
        _metrics_table(report.get("modes", []), models),
    ]
    for kind, entry in models.items():
        parts += _model_sections(kind, entry)
    parts += ["<h2>White box</h2>", _key_values(_flat(report.get("whitebox", {})))]
    parts += _figure_section(figures)
    parts.append("</body></html>\n")
    return "\n".join(parts)


def _settings(report: dict) -> dict:
    keys = (
        "system",
        "graybox_version",
        "n_train",
        "n_test",
        "seed",
        "backend",
        "modes",
        "label_weight",
        "dropped_nonfinite",
        "normalized_quaternions",
        "input_delay_steps",
        "interrupted",
    )
    return {k: report[k] for k in keys if k in report}


def _flat(block: dict, prefix: str = "") -> dict:
    """Flatten nested dicts to ``{"drives.armature": "learned", ...}``."""
    out = {}
    for key, value in block.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def _text(value) -> str:
    """One escaped cell: numbers to 4 significant digits, None as a dash."""
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.4g}" if math.isfinite(value) else escape(str(value))
    if isinstance(value, (list, tuple)):
        return ", ".join(_text(v) for v in value)
    return escape(str(value))


def _table(head: list[str], rows: list[list]) -> str:
    """An HTML table: numbers right-aligned, texts left-aligned."""
    lines = ["<div class='scroll'><table><tr>", *(f"<th>{escape(h)}</th>" for h in head), "</tr>"]
    for row in rows:
        cells = "".join(f"<td{_align(v)}>{_text(v)}</td>" for v in row)
        lines.append(f"<tr>{cells}</tr>")
    lines.append("</table></div>")
    return "".join(lines)


def _align(value) -> str:
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    return "" if number or value is None else " class='name'"


def _key_values(block: dict) -> str:
    return _table(["field", "value"], [[k, v] for k, v in block.items()])


def _metrics_table(modes: list[str], models: dict) -> str:
    """One row per model: test RMSEs, rollout RMSEs and the fit's record."""
    per_mode = [
        m for m in modes if any(m in e.get("test_rmse_per_mode", {}) for e in models.values())
    ]
    fixed = {"test_rmse", "test_rmse_normalized", "test_rmse_per_mode"}
    others = sorted({k for e in models.values() for k in e if k.startswith("test_rmse_")} - fixed)
    rollout = any("rollout_rmse" in e for e in models.values())
    head = ["model", "test RMSE", "normalized", *(f"mode {m}" for m in per_mode), *others]
    head += [f"rollout {n}" for n in ROLLOUT_STEPS] if rollout else []
    head += ["params", "fit [s]", "epochs", "best epoch", "stopped", "network", "gate acc."]
    rows = []
    for kind, e in models.items():
        row = [kind, e.get("test_rmse"), e.get("test_rmse_normalized")]
        row += [e.get("test_rmse_per_mode", {}).get(m) for m in per_mode]
        row += [e.get(k) for k in others]
        row += [(e.get("rollout_rmse") or {}).get(n) for n in ROLLOUT_STEPS] if rollout else []
        residual = e.get("residual")
        network = f"{residual.get('structure')}: {residual.get('network')}" if residual else None
        if residual and residual.get("candidates"):
            network += f" (auto: {candidate_scores(residual['candidates'])})"
        row += [e.get("n_params"), e.get("fit_seconds"), e.get("epochs"), e.get("best_epoch")]
        row += [e.get("stopped_reason"), network, e.get("gate_accuracy")]
        rows.append(row)
    return _table(head, rows)


def _model_sections(kind: str, entry: dict) -> list[str]:
    """A model's identified parameters, identifiability and base parameters."""
    parts = []
    params = entry.get("parameters")
    if params:
        parts.append(f"<h2>{escape(kind)}: identified parameters</h2>")
        if entry.get("uncertainty"):
            keys = ("uncertainty", "uncertainty_estimator")
            how = "; ".join(entry[k] for k in keys if entry.get(k))
            parts.append(f"<p>std and 95 % interval: {escape(how)}.</p>")
        parts.append(_parameter_table(params))
    ident = entry.get("identifiability")
    if ident:
        parts.append(f"<h2>{escape(kind)}: identifiability</h2>")
        facts = {
            "rank": f"{ident.get('rank')} of {len(params or {})}",
            "condition number": ident.get("condition_number"),
            "not identifiable": ident.get("unidentifiable") or "none",
            "uncertainty seconds": entry.get("uncertainty_seconds"),
            "distance to optimum [std]": entry.get("distance_to_optimum"),
        }
        polish = entry.get("polish")
        if polish:  # the Levenberg–Marquardt steps on theta after the gradient fit
            facts["theta polished (LM steps)"] = polish.get("steps") if polish.get("kept") else 0
            facts["validation loss before, after the polish"] = (
                f"{_text(polish.get('val_before'))}, {_text(polish.get('val_after'))}"
                + ("" if polish.get("kept") else " (refused)")
            )
        parts.append(_key_values(facts))
        combos = ident.get("combinations") or []
        if combos:
            parts.append("<h3>Near-null combinations (the data do not determine them)</h3>")
            rows = [[c.get("singular_value"), _loadings(c.get("loadings", {}))] for c in combos]
            parts.append(_table(["singular value", "loadings"], rows))
    base = entry.get("base_parameters")
    if base:
        parts.append(f"<h2>{escape(kind)}: base parameters</h2>")
        rank, n_columns = _text(base.get("rank")), _text(base.get("n_columns"))
        parts.append(f"<p>rank {rank} of {n_columns} regressor columns</p>")
        rows = [[b.get("combination"), b.get("value")] for b in base.get("parameters", [])]
        parts.append(_table(["combination", "value"], rows))
    return parts


def _loadings(loadings: dict) -> str:
    """``+0.71 mass:link1  -0.71 armature:joint0`` (a plain string; the cell escapes it)."""
    return "  ".join(f"{w:+.2f} {name}" for name, w in loadings.items())


def _parameter_table(params: dict) -> str:
    uncertain = any("identifiable" in row for row in params.values())
    head = ["parameter", "unit", "nominal", "initial", "identified", "true"]
    head += ["rel. error initial", "rel. error identified"]
    head += ["std", "interval95", "identifiable"] if uncertain else []
    rows = []
    for name, r in params.items():
        row = [name, r.get("unit"), r.get("nominal"), r.get("initial"), r.get("identified")]
        row += [r.get("true"), r.get("relative_error_initial"), r.get("relative_error_identified")]
        row += [r.get("std"), r.get("interval95"), r.get("identifiable")] if uncertain else []
        rows.append(row)
    return _table(head, rows)


def _figure_section(figures: dict[str, bytes]) -> list[str]:
    if not figures:
        return []
    order = [n for n in FIGURES if n in figures] + sorted(set(figures) - set(FIGURES))
    parts = ["<h2>Figures</h2>"]
    for name in order:
        data = base64.b64encode(figures[name]).decode("ascii")
        parts.append(
            f"<figure><img src='data:image/png;base64,{data}' alt='{escape(name)}'>"
            f"<figcaption>{escape(name)}</figcaption></figure>"
        )
    return parts


def write_report_html(run: Path, figures: Sequence[str] | None = None) -> Path:
    """Write ``run``/report.html from its report.json and figures; return its path.

    Args:
        run: a sysid run folder.
        figures: the figure files in ``run`` to embed; None: those of :data:`FIGURES` there.

    Raises:
        DataError: the folder holds no report.json.
    """
    from graybox.atomic import atomic_write

    run = Path(run)
    if not (run / "report.json").is_file():
        raise DataError(f"{run} holds no report.json (is it a graybox sysid run folder?)")
    report = json.loads((run / "report.json").read_text())
    names = [n for n in FIGURES if (run / n).is_file()] if figures is None else figures
    page = render(report, {n: (run / n).read_bytes() for n in names}).encode("utf-8")
    return atomic_write(run / "report.html", lambda fh: fh.write(page))
