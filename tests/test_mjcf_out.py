"""identified.xml: the MJCF of the identified white box (graybox.sysid.identified_mjcf).

Oracles: stepping the written MJCF in MuJoCo equals graybox's white box step (its
``semi_implicit`` integrator is MuJoCo's Euler) at seeded states and inputs from graybox's
samplers, on the UR5 (fixed base) and the Hopper (planar floating base, contact, limits).
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from types import MappingProxyType

import mujoco
import numpy as np
import pytest

from graybox.cli import main
from graybox.data import collect
from graybox.kinds.assemble import Assembly
from graybox.kinds.physics import contact_radii, radius_entry
from graybox.kinds.white_box import mode_steps
from graybox.spec import load_spec
from graybox.spec.whitebox_schema import TermSpec
from graybox.symbolic.physics import GroundContact
from graybox.symbolic.soft_constraints import SOLIMP as MUJOCO_SOLIMP
from graybox.sysid.files import write_identified_urdf
from graybox.sysid.identified_mjcf import identified_mjcf
from graybox.vocabulary import FrictionModel

REPO = Path(__file__).resolve().parents[1]
HOPPER = str(REPO / "models" / "hopper.toml")
UR5 = str(REPO / "models" / "ur5.toml")
# MuJoCo's XML writer keeps 6 significant digits: a relative rounding of every number
RTOL_XML = 1e-5
# |x_mjcf - x_white| <= TOL_STEP (1 + |x_white - x|) on steps without contact or limits
TOL_STEP = 1e-5
NO_FRICTION = 1e-12  # [N m] a drive's Coulomb friction that acts on neither side


@pytest.fixture(scope="module")
def hopper_run(tmp_path_factory):
    """A tiny `graybox sysid` run of MWB on the Hopper: (run folder, report)."""
    out = tmp_path_factory.mktemp("mjcf") / "run"
    argv = ["sysid", HOPPER, "--out", str(out), "--models", "mwb", "--no-plots"]
    argv += ["--n-train", "32", "--n-test", "16", "--epochs", "1", "--no-progress"]
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        code = main(argv)
    assert code == 0, err.getvalue()[-2000:]
    report = json.loads((out / "report.json").read_text())
    return out, {n: r["identified"] for n, r in report["models"]["mwb"]["parameters"].items()}


def test_identified_xml_holds_the_reports_values(hopper_run):
    """MuJoCo loads identified.xml; its masses, drive terms, softness, friction and motors
    are the report's identified values (to the XML's 6 digits)."""
    out, values = hopper_run
    spec = load_spec(HOPPER)
    m = mujoco.MjModel.from_xml_path(str(out / "identified.xml"))
    for name, value in values.items():
        kind, _, rest = name.partition(":")
        if kind == "mass":  # the link and the fixed-joint children fused to it (toe, heel)
            body = m.body(rest).id
            fused = [b for b in range(m.nbody) if b == body or _fixed_child(m, b, body)]
            assert m.body_mass[fused].sum() == pytest.approx(value, rel=RTOL_XML)
        elif kind in ("armature", "damping", "friction"):
            field = {"armature": m.dof_armature, "damping": m.dof_damping}.get(
                kind, m.dof_frictionloss
            )
            assert field[m.joint(rest).dofadr[0]] == pytest.approx(value, rel=RTOL_XML), name
    contact = _solref(values["contact:stiffness"], values["contact:damping"])
    limit = _solref(values["limit:stiffness"], values["limit:damping"])
    np.testing.assert_allclose(m.geom_solref[m.geom("floor").id], contact, rtol=RTOL_XML)
    np.testing.assert_allclose(m.geom_solimp[m.geom("floor").id], MUJOCO_SOLIMP, rtol=RTOL_XML)
    assert m.geom_friction[m.geom("floor").id, 0] == pytest.approx(
        values["contact:friction"], rel=RTOL_XML
    )
    for act in spec.actuators:
        jnt = m.joint(act.joint).id
        np.testing.assert_allclose(m.jnt_solref[jnt], limit, rtol=RTOL_XML)
        a = m.actuator(act.joint)
        assert m.actuator_trnid[a.id, 0] == jnt and m.actuator_gear[a.id, 0] == 1.0
        np.testing.assert_allclose(m.actuator_ctrlrange[a.id], [-act.limit, act.limit])
    assert m.nu == len(spec.actuators)


def _solref(k: float, b: float) -> np.ndarray:
    """MuJoCo's (time constant, damping ratio) whose K dmax is k and B is b (dmax = 0.95)."""
    tc = 2.0 / (0.95 * b)
    return np.array([tc, 1.0 / (tc * np.sqrt(0.95 * k))])


def _fixed_child(m: mujoco.MjModel, b: int, body: int) -> bool:
    """Whether body ``b`` hangs from ``body`` through jointless bodies (fixed joints)."""
    while b > 0 and m.body_jntnum[b] == 0:
        b = m.body_parentid[b]
        if b == body:
            return True
    return False


def test_identified_urdf_dynamics_tags_are_the_identified_drive_terms(hopper_run):
    """identified.urdf's <dynamics damping friction> per actuated joint equal the report's."""
    out, values = hopper_run
    joints = {j.get("name"): j for j in ET.parse(out / "identified.urdf").getroot().iter("joint")}
    for joint in load_spec(HOPPER).actuated_joints:
        tag = joints[joint].find("dynamics")
        assert float(tag.get("damping")) == pytest.approx(values[f"damping:{joint}"], rel=1e-12)
        assert float(tag.get("friction")) == pytest.approx(values[f"friction:{joint}"], rel=1e-12)


def _written(spec, tmp_path: Path, friction: float, seed: int = 0, overrides=None):
    """Write identified.urdf and .xml at seeded values (``overrides`` by name win); return
    (MjModel, step, theta, values)."""
    assembly = Assembly(spec)
    params = assembly.params
    rng = np.random.default_rng(seed)
    values = {}
    for name, nominal in zip(params.names, params.nominal):
        kind = name.split(":")[0]
        if kind == "mass":
            values[name] = float(nominal * rng.uniform(0.7, 1.3))
        elif kind in ("armature", "damping"):  # a tenth of the prior's top: the truth's order
            values[name] = 0.1 * spec.whitebox.drives[kind].prior[1]
        elif name.startswith("contact:radius:"):  # identified away from its estimate
            values[name] = 1.5 * float(nominal)
        else:
            values[name] = friction if kind == "friction" else float(nominal)
    values.update(overrides or {})
    urdf = tmp_path / "identified.urdf"
    write_identified_urdf(spec.urdf, urdf, params, [values[n] for n in params.names])
    model = mujoco.MjModel.from_xml_string(identified_mjcf(spec, urdf, values))
    theta = params.to_theta([values[n] for n in params.names])
    return model, mode_steps(spec, assembly.robot, params)[0], theta, values


def _compare(spec, model, step, theta, n: int):
    """Step MJCF and white box from collect()'s seeded (x, u); return rows of
    (x, x_mjcf, x_white, constrained), constrained: a contact or limit row acted."""
    data, rows = collect(spec, n, seed=3, effects=False), []
    d = mujoco.MjData(model)
    limit = mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT
    for x, u in zip(data.x, data.u):
        mujoco.mj_resetData(model, d)
        d.qpos[:], d.qvel[:], d.ctrl[:] = x[: model.nq], x[model.nq :], u
        constrained = False
        for _ in range(spec.whitebox.substeps):
            mujoco.mj_step(model, d)
            constrained |= d.ncon > 0 or bool(np.any(d.efc_type[: d.nefc] == limit))
        white = np.asarray(step(x, u, theta)).ravel()[: len(x)]
        rows.append((x, np.concatenate([d.qpos, d.qvel]), white, constrained))
    return rows


@pytest.mark.parametrize("system", [UR5, HOPPER])
def test_mjcf_steps_as_the_white_box_without_contact(system, tmp_path):
    """Without friction, contact or limits acting, one MJCF step (substeps of MuJoCo's
    Euler) equals the white box's step to TOL_STEP (the XML's rounding)."""
    spec = load_spec(system)
    model, step, theta, _ = _written(spec, tmp_path, NO_FRICTION)
    rows = [r for r in _compare(spec, model, step, theta, 96) if not r[3]]
    assert len(rows) >= 16
    for x, mj, white, _ in rows:
        assert np.abs(mj - white).max() <= TOL_STEP * (1 + np.abs(white - x).max())


def test_input_gain_and_offset_step_as_mujocos_motor(tmp_path):
    """A learned drive gain and offset (applied = gain * u + offset) written as the motor's
    gear and affine bias: the MJCF steps as the white box, and differently from gain 1."""
    spec = load_spec(UR5)
    joints = spec.actuated_joints
    learned = {
        "gain": TermSpec(MappingProxyType(dict.fromkeys(joints, 1.0)), True),
        "offset": TermSpec(MappingProxyType(dict.fromkeys(joints, 0.0)), True),
    }
    wb = spec.whitebox
    spec = dataclasses.replace(
        spec, whitebox=dataclasses.replace(wb, drives=MappingProxyType({**wb.drives, **learned}))
    )
    overrides = {f"gain:{j}": 0.7 + 0.1 * i for i, j in enumerate(joints)}
    overrides |= {f"offset:{j}": (-1.0) ** i * 0.4 for i, j in enumerate(joints)}
    model, step, theta, _ = _written(spec, tmp_path, NO_FRICTION, overrides=overrides)
    act = [model.actuator(j) for j in joints]
    assert [float(a.gear[0]) for a in act] == pytest.approx(
        [overrides[f"gain:{j}"] for j in joints], rel=RTOL_XML
    )
    rows = [r for r in _compare(spec, model, step, theta, 64) if not r[3]]
    assert len(rows) >= 16
    for x, mj, white, _ in rows:
        assert np.abs(mj - white).max() <= TOL_STEP * (1 + np.abs(white - x).max())
    plain, _, _, _ = _written(spec, tmp_path, NO_FRICTION)  # gain 1, offset 0
    gained = [r[1] for r in _compare(spec, model, step, theta, 16)]
    same = [r[1] for r in _compare(spec, plain, step, theta, 16)]
    assert min(np.abs(a - b).max() for a, b in zip(gained, same, strict=True)) > 1e-4


def test_saturating_drives_step_as_mujocos_actuator_force_range(tmp_path):
    """Drives that saturate (``[whitebox] effort_limits``: the applied effort clipped at 5 N m)
    are written as each joint's actuatorfrcrange: the MJCF steps as the white box, and
    differently from drives without the limit (collect's inputs reach 150 N m)."""
    spec = load_spec(UR5)
    limits = MappingProxyType(dict.fromkeys(spec.actuated_joints, 5.0))
    spec = dataclasses.replace(
        spec, whitebox=dataclasses.replace(spec.whitebox, effort_limits=limits)
    )
    model, step, theta, _ = _written(spec, tmp_path, NO_FRICTION)
    ranges = [tuple(model.jnt_actfrcrange[model.joint(j).id]) for j in spec.actuated_joints]
    assert ranges == [(-5, 5)] * 6
    rows = [r for r in _compare(spec, model, step, theta, 64) if not r[3]]
    assert len(rows) >= 16
    for x, mj, white, _ in rows:
        assert np.abs(mj - white).max() <= TOL_STEP * (1 + np.abs(white - x).max())
    free = dataclasses.replace(
        spec, whitebox=dataclasses.replace(spec.whitebox, effort_limits=MappingProxyType({}))
    )
    plain, _, _, _ = _written(free, tmp_path, NO_FRICTION)
    clipped = [r[1] for r in _compare(spec, model, step, theta, 16)]
    same = [r[1] for r in _compare(spec, plain, step, theta, 16)]
    assert min(np.abs(a - b).max() for a, b in zip(clipped, same, strict=True)) > 1e-4


def test_effort_limits_from_the_urdf_and_the_spec_table(tmp_path):
    """``--saturate`` (``effort_limits = "urdf"``) takes the URDF's <limit effort>; a table
    sets them per joint; a limit <= 0 or an unknown joint is refused naming the key."""
    from graybox.errors import SpecError
    from graybox.kinds.physics import effort_limit
    from graybox.spec.from_urdf import spec_from_urdf

    ur5 = load_spec(UR5)
    joints = ur5.actuated_joints
    spec = spec_from_urdf("ur5", [], joints, 0.01, saturate=True)
    assert spec.hash != spec_from_urdf("ur5", [], joints, 0.01).hash
    assert effort_limit(spec, joints[0], 150.0) == 150.0
    assert effort_limit(spec, joints[0], 0.0) == np.inf  # a URDF without one: none
    text = (REPO / "models" / "ur5.toml").read_text()
    text = re.sub(
        r'^urdf = "(.*)"', lambda m: f'urdf = "{REPO / "models" / m.group(1)}"', text, flags=re.M
    )
    text = re.sub(r"^\[whitebox\].*$", "[whitebox]", text, flags=re.M)
    for value, expected in (
        ('"urdf"', None),
        ("12.5", dict.fromkeys(joints, 12.5)),
        (f"{{ {joints[1]} = 3.0 }}", {joints[1]: 3.0}),
    ):
        path = tmp_path / "ur5.toml"
        path.write_text(text.replace("[whitebox]\n", f"[whitebox]\neffort_limits = {value}\n"))
        wb = load_spec(str(path)).whitebox
        assert wb.effort_limits_from_urdf == (expected is None)
        assert dict(wb.effort_limits) == (expected or {})
    for bad in ("0.0", "{ nope = 1.0 }", '"mjcf"'):
        path.write_text(text.replace("[whitebox]\n", f"[whitebox]\neffort_limits = {bad}\n"))
        with pytest.raises(SpecError, match="whitebox.effort_limits"):
            load_spec(str(path))


@pytest.mark.parametrize("friction_model", ["constraint", "smooth"])
def test_friction_loss_steps_as_mujocos(friction_model, tmp_path):
    """With drive friction (0.5 N m) the UR5's white box steps as MuJoCo's friction loss: with
    the friction-loss constraint rows (graybox's default) the median velocity difference is
    the XML's rounding and the largest 5 % of the friction's impulse dt |M^-1 S^T| 2 |mu|
    (rows solved one by one, MuJoCo's jointly); with the smoothed tanh torque it stays within
    that impulse, both being bounded by mu."""
    spec = load_spec(UR5)
    wb = dataclasses.replace(spec.whitebox, friction_model=FrictionModel(friction_model))
    spec = dataclasses.replace(spec, whitebox=wb)
    model, step, theta, values = _written(spec, tmp_path, 0.5)
    mu = np.array([values[f"friction:{j}"] for j in spec.actuated_joints])
    d, dofs = mujoco.MjData(model), [model.joint(j).dofadr[0] for j in spec.actuated_joints]
    ratios, dvs = [], []
    for x, mj, white, constrained in _compare(spec, model, step, theta, 64):
        assert not constrained
        d.qpos[:] = x[: model.nq]
        mujoco.mj_forward(model, d)
        full = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, d, full)
        impulse = spec.simulation.dt * np.linalg.norm(np.linalg.inv(full)[:, dofs], 2)
        dvs.append(np.abs((mj - white)[model.nq :]).max())
        ratios.append(np.linalg.norm((mj - white)[model.nq :]) / (impulse * 2 * np.linalg.norm(mu)))
    if friction_model == "constraint":
        assert np.median(dvs) <= 1e-5 and max(ratios) <= 0.05
    else:
        assert 0.0 < max(ratios) <= 1.0


def _contact_variant(variant: str, tmp_path: Path):
    """The Hopper as the URDF gives it, with a spec radius, or with its contact spheres
    removed (each frame's radius then the default, learned: MJCF adds the sphere)."""
    spec = load_spec(HOPPER)
    if variant == "spec radius":
        wb = dataclasses.replace(spec.whitebox, contact_radius={"": 0.02})
        return dataclasses.replace(spec, whitebox=wb)
    if variant == "no spheres":
        text = Path(spec.urdf).read_text()
        urdf = tmp_path / "hopper.urdf"
        urdf.write_text(re.sub(r"<collision>.*?</collision>", "", text, flags=re.S))
        return dataclasses.replace(spec, urdf=str(urdf))
    return spec


@pytest.mark.parametrize("variant", ["urdf", "spec radius", "no spheres"])
def test_contact_rows_have_the_white_box_reference_and_distance(variant, tmp_path):
    """At the Hopper's contact states, MuJoCo's contact distance is the white box's signed
    distance phi (its sphere radii, identified or not), and every contact row's reference
    (k, b, impedance) is the white box's."""
    spec = _contact_variant(variant, tmp_path)
    model, _, theta, values = _written(spec, tmp_path, NO_FRICTION)
    assembly = Assembly(spec)
    radii = [
        values.get(radius_entry(f), r) for f, r in zip(spec.contact_frames, contact_radii(spec))
    ]
    ground = GroundContact(tuple(spec.contact_frames), tuple(radii), 0.0, 0.0, 0.0)
    geometry = assembly.robot.geometry(ground, assembly.params)
    frames = [model.body(f).id for f in spec.contact_frames]
    d, checked = mujoco.MjData(model), 0
    for x in collect(load_spec(HOPPER), 64, seed=5, effects=False).x:
        d.qpos[:], d.qvel[:] = x[: model.nq], x[model.nq :]
        mujoco.mj_forward(model, d)
        phi = np.asarray(geometry(x, theta)).ravel()[: len(frames)]
        for i in range(d.ncon):
            body = model.geom_bodyid[d.contact.geom[i]].max()
            assert d.contact.dist[i] == pytest.approx(phi[frames.index(body)], abs=1e-6)
            checked += 1
        rows = d.efc_type[: d.nefc] == mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL
        kbip = d.efc_KBIP[: d.nefc][rows]
        np.testing.assert_allclose(kbip[:, 0] * 0.95, values["contact:stiffness"], 1e-5)
        np.testing.assert_allclose(kbip[:, 1], values["contact:damping"], rtol=1e-5)
        assert np.all((kbip[:, 2] >= 0.9 - 1e-12) & (kbip[:, 2] <= 0.95 + 1e-12))
    assert checked >= 16


def test_mjcf_steps_as_the_white_box_with_contact_and_limits(tmp_path):
    """With the coupled rows (graybox's default) the Hopper's MJCF steps as its white box on
    contact and limit steps too. Measured (benchmarks/mjcf_agreement.py, 200 states): limit
    steps to 1.3e-5, contact steps median 5.4e-6 and at most 0.13 m/s or rad/s (the
    solver's tolerance on a few states), where the independent rows differed by 0.37 and 11."""
    spec = load_spec(HOPPER)
    model, step, theta, _ = _written(spec, tmp_path, NO_FRICTION)
    rows = [r for r in _compare(spec, model, step, theta, 96) if r[3]]
    assert len(rows) >= 48
    dv = np.array([np.abs(mj - white).max() for _, mj, white, _ in rows])
    assert np.median(dv) < 1e-4 and np.percentile(dv, 90) < 1e-2 and dv.max() < 0.5


@pytest.mark.parametrize("toml", sorted((REPO / "models").glob("*.toml")), ids=lambda p: p.stem)
def test_every_bundled_spec_writes_a_loadable_mjcf(toml, tmp_path):
    """Every spec's identified.xml (at nominal values) loads in MuJoCo with one motor per
    actuated joint, the white box's timestep dt / substeps and implicit damping off."""
    spec = load_spec(toml)
    params = Assembly(spec).params
    urdf = tmp_path / "identified.urdf"
    write_identified_urdf(spec.urdf, urdf, params, params.nominal)
    (tmp_path / "identified.xml").write_text(
        identified_mjcf(spec, urdf, dict(zip(params.names, params.nominal)))
    )
    m = mujoco.MjModel.from_xml_path(str(tmp_path / "identified.xml"))
    assert [m.actuator(i).name for i in range(m.nu)] == list(spec.actuated_joints)
    assert m.opt.timestep == pytest.approx(spec.simulation.dt / spec.whitebox.substeps)
    damping_explicit = bool(m.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_EULERDAMP)
    assert damping_explicit == (not spec.whitebox.implicit_damping)
    assert m.numeric("graybox_substeps").data[0] == spec.whitebox.substeps


def test_a_urdf_only_floating_robot_writes_a_loadable_mjcf(tmp_path):
    """`graybox sysid --urdf go1`'s identified.xml: spec_from_urdf's drives have no effort
    limit (the motors stay unlimited, not a range of "0 0"), and go1's dummy root link has a
    rank-one inertia that MuJoCo refuses unless balanced."""
    from graybox.spec.from_urdf import spec_from_urdf

    feet = ("FL_foot", "FR_foot", "RL_foot", "RR_foot")
    legs = [f"{leg}_{j}_joint" for leg in ("FL", "FR", "RL", "RR") for j in ("hip", "thigh")]
    spec = spec_from_urdf("go1", feet, legs, 0.01, modes="free")
    params = Assembly(spec).params
    urdf = tmp_path / "identified.urdf"
    write_identified_urdf(spec.urdf, urdf, params, params.nominal)
    xml = identified_mjcf(spec, urdf, dict(zip(params.names, params.nominal)))
    m = mujoco.MjModel.from_xml_string(xml)
    assert [m.actuator(i).name for i in range(m.nu)] == legs
    assert not m.actuator_ctrllimited.any()
    assert m.nq == 19 and m.body_mass.sum() == pytest.approx(13.100529, rel=1e-6)


def test_a_saved_recipe_keeps_saturate():
    """A --urdf --saturate run's models rebuild with saturating drives (the recipe says so;
    the spec's hash, which the saved model is checked against, differs without it)."""
    from graybox.spec.from_urdf import spec_from_urdf
    from graybox.sysid.load import recipe, spec_of

    joints = load_spec(UR5).actuated_joints
    spec = spec_from_urdf("ur5", [], joints, 0.01, saturate=True)
    rebuilt = spec_of(recipe(spec))
    assert rebuilt.whitebox.effort_limits_from_urdf and rebuilt.hash == spec.hash
    assert not spec_of(
        recipe(spec_from_urdf("ur5", [], joints, 0.01))
    ).whitebox.effort_limits_from_urdf
