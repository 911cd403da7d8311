"""The files of a finished sysid run folder: report.json, the models, identified.urdf and
identified.xml, the figures, report.html (the I/O edge of :func:`graybox.sysid.run.run`)."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from graybox.errors import GrayboxError
from graybox.spec.schema import SystemSpec


def white_box_kind(result) -> str | None:
    """Return the kind whose identified parameters are the spec's own (the first in report
    order: NMOE before MWB before LS), which writes identified.urdf and identified.xml;
    None when no kind identified them."""
    if result.assembly is None:
        return None
    names = set(result.assembly.params.names)
    return next(
        (k for k, e in result.report.models.items() if e.parameters and set(e.parameters) == names),
        None,
    )


def kind_recipe(spec: SystemSpec, recipe: dict, overrides: dict | None) -> dict:
    """Return the recipe that rebuilds a kind's model: the run's, with the residual it was
    built with where the fit chose one (``residual = "auto"``: ``overrides``), and the hash
    of the spec that recipe rebuilds (:func:`graybox.sysid.load.spec_of`, as loading checks
    it)."""
    from graybox.spec.variants import residual_of
    from graybox.sysid.load import spec_of

    chosen = (overrides or {}).get("residual")
    if chosen is None or chosen == residual_of(spec):
        return recipe
    chosen_recipe = {**recipe, "residual": chosen}
    return {**chosen_recipe, "spec_hash": spec_of(chosen_recipe).hash}


def write_outputs(
    spec: SystemSpec,
    result,
    out: Path,
    *,
    plots: bool = True,
    log: Callable[[str], None] = lambda s: None,
) -> list[str]:
    """Write a sysid result's files into ``out``; return what was written, one entry each.

    Args:
        spec: the system the result was fitted on.
        result: a :class:`graybox.sysid.pipeline.SysidResult`.
        out: the run folder (it exists).
        plots: also write learning_curves.png, parameters.png, (one-joint robots with
            several modes) gating_phase.png and (trajectory test data)
            heldout_trajectory.png.
        log: receives a line when identified.xml cannot be written.
    """
    from graybox.sysid.files import run_recipe, save_model, write_json_atomic
    from graybox.sysid.report_html import write_report_html

    report = result.report
    recipe = run_recipe(spec, out) if result.models else None  # copies the spec to out/spec
    for kind, model in result.models.items():
        save_model(
            out / "models" / f"{kind}.pt",
            kind,
            model,
            kind_recipe(spec, recipe, result.overrides.get(kind)),
        )
    written = ["report.json", f"models/ ({', '.join(result.models) or 'none'})"]
    wb_kind = white_box_kind(result)
    if wb_kind is not None:
        written += _identified_files(spec, result, wb_kind, out, log)
    write_json_atomic(out / "report.json", report.to_dict())
    if plots and report.models:
        written += _figures(spec, result, out)
    write_report_html(out, [n for n in written if n.endswith(".png")])  # embeds the figures
    return [*written, "report.html"]


def _identified_files(spec, result, wb_kind: str, out: Path, log) -> list[str]:
    """Write identified.urdf and identified.xml from ``wb_kind``'s identified values."""
    from graybox.atomic import atomic_write
    from graybox.sysid.files import write_identified_urdf
    from graybox.sysid.identified_mjcf import drive_dynamics, identified_mjcf

    params = result.assembly.white.params
    table = result.report.models[wb_kind].parameters
    values = {n: table[n].identified for n in params.names}
    write_identified_urdf(
        spec.urdf,
        out / "identified.urdf",
        params,
        [values[n] for n in params.names],
        drive_dynamics(spec, values),
    )
    written = [f"identified.urdf (from {wb_kind})"]
    dropped: list[str] = []
    try:
        xml = identified_mjcf(spec, out / "identified.urdf", values, dropped)
    except GrayboxError as exc:  # e.g. a URDF MuJoCo refuses: the URDF still holds
        log(f"identified.xml not written: {exc}")
    else:
        atomic_write(out / "identified.xml", lambda fh: fh.write(xml), text=True)
        written.append("identified.xml")
        if dropped:
            log(
                f"identified.xml: {len(dropped)} collision mesh(es) left out, not found or not"
                f" a format MuJoCo reads (first: {dropped[0]}); the dynamics do not use them"
            )
    return written


def _figures(spec, result, out: Path) -> list[str]:
    from graybox.sysid import plots

    report = result.report
    plots.learning_curves(report, out / "learning_curves.png")
    written = ["learning_curves.png"]
    if plots.parameter_trajectories(result.fits, report, out / "parameters.png"):
        written.append("parameters.png")
    if len(spec.modes) > 1 and len(spec.sampling.q) == 1 and "nmoe" in result.models:
        plots.gate_phase_plot(result.models["nmoe"], spec, out / "gating_phase.png")
        written.append("gating_phase.png")
    robot = result.assembly.robot if result.assembly is not None else None
    if robot is not None and plots.heldout_trajectory(
        result.models,
        result.test,
        robot,
        spec.simulation.dt,
        out / "heldout_trajectory.png",
        title=spec.name,
    ):
        written.append("heldout_trajectory.png")
    return written
