"""System specs in models/: every one loads, and malformed specs fail with file and key."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from graybox import kinds
from graybox.errors import SpecError
from graybox.kinds import assemble, kind_options
from graybox.spec import SystemSpec, load_spec, system_names

REPO = Path(__file__).resolve().parents[1]
SPECS = sorted((REPO / "models").glob("*.toml"))
PAPER_MODES = {  # the paper's four systems keep the paper's modes
    "reacher": ("free",),
    "cart_elastic_wall": ("wall", "free"),
    "hopper": ("toe", "heel", "heel_toe", "free"),
    "half_cheetah": ("front", "rear", "both", "free"),
}


def spec_text(name: str, tmp_path: Path, old: str = "", new: str = "") -> Path:
    """Copy models/<name>.toml into tmp_path (URDF path made absolute), replacing old by new."""
    text = (REPO / "models" / f"{name}.toml").read_text()
    text = re.sub(r'"\.\./urdf/([^"]+)"', lambda m: f'"{REPO / "urdf" / m[1]}"', text)
    assert old in text
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def test_the_catalog_lists_every_spec_file():
    """The bundled systems are exactly models/*.toml, the paper's four among them."""
    assert set(system_names()) == {p.stem for p in SPECS}
    assert set(PAPER_MODES) <= set(system_names())


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.stem)
def test_spec_loads(path):
    """Each spec parses; name is the stem, the URDF is absolute, the paper's systems keep the
    paper's modes, and every kind's options are valid."""
    spec = load_spec(path)
    assert isinstance(spec, SystemSpec)
    assert spec.name == path.stem
    assert Path(spec.urdf).is_absolute() and Path(spec.urdf).is_file()
    assert spec.mode_names == PAPER_MODES.get(spec.name, spec.mode_names)
    assert len(spec.hash) == 16
    assert spec.networks.gate_hidden == (16,)
    assert assemble(spec).gate_hidden == 16
    for name in kinds.names():
        assert set(kind_options(spec, name)) == set(kinds.get(name).options)


def test_network_sizes_follow_the_appendix():
    """nmoe/bb/mbb widths: [32]/[32]/[32] for Reacher and cart, [32]/[256, 256]/[128] for the
    legged robots (the paper's appendix A.1)."""
    for name, bb, mbb in [
        ("reacher", (32,), (32,)),
        ("cart_elastic_wall", (32,), (32,)),
        ("hopper", (256, 256), (128,)),
        ("half_cheetah", (256, 256), (128,)),
    ]:
        spec = load_spec(REPO / "models" / f"{name}.toml")
        assert kind_options(spec, "nmoe")["hidden"] == (32,)
        assert (kind_options(spec, "bb")["hidden"], kind_options(spec, "mbb")["hidden"]) == (
            bb,
            mbb,
        )


@pytest.mark.parametrize(
    "old,new,key,fragment",
    [
        (
            "nmoe = { hidden = [32] }",
            "nmoe = { hidden = [32], depth = 2 }",
            "networks.nmoe.depth",
            "unknown option",
        ),
        (
            "nmoe = { hidden = [32] }",
            "nmoe = { hidden = [0] }",
            "networks.nmoe.hidden",
            "layer widths",
        ),
        ("nmoe = { hidden = [32] }", "gp = { hidden = [32] }", "networks.gp", "not a model kind"),
    ],
)
def test_bad_kind_options_name_the_key(tmp_path, old, new, key, fragment):
    """An unknown option, a bad width or a table of an unknown kind names its dotted key."""
    spec = load_spec(spec_text("hopper", tmp_path, old, new))
    with pytest.raises(SpecError) as err:
        assemble(spec)
        kind_options(spec, "nmoe")
    assert err.value.key == key and fragment in str(err.value)


@pytest.mark.parametrize("prior", [0.7, 0.0, 1.0])
def test_nmoe_white_box_prior_is_a_checked_option(tmp_path, prior):
    """``[networks.nmoe] white_box_prior`` sets where every cooperative gate starts (0: the
    plain initialisation); 1 or more is refused with the dotted key."""
    import torch

    from graybox.data import collect
    from graybox.data import ops as D
    from graybox.nn import Normalizer

    old = "nmoe = { hidden = [32] }"
    spec = load_spec(spec_text("hopper", tmp_path, old, f"nmoe = {{ white_box_prior = {prior} }}"))
    x, u, x_next = D.tensors(collect(spec, 64, seed=0))[:3]
    built = assemble(spec)
    if prior >= 1.0:
        with pytest.raises(SpecError) as err:
            built.build("nmoe", Normalizer.fit(x, u, x_next))
        assert err.value.key == "networks.nmoe.white_box_prior"
        return
    model = built.build("nmoe", Normalizer.fit(x, u, x_next))
    with torch.no_grad():
        share = model.experts[0].gate(x.to(torch.float64), u.to(torch.float64))[:, 1]
    if prior:
        assert torch.allclose(share, torch.full_like(share, prior), atol=0.05)
    else:  # the default initialisation: no bias towards either expert
        assert 0.2 < float(share.mean()) < 0.8 and abs(float(share.mean()) - 0.7) > 0.05


def test_mode_index_maps_contact_sets():
    """mode_index finds the mode with exactly the given contact set, else -1."""
    spec = load_spec(REPO / "models" / "hopper.toml")
    assert spec.mode_index({"heel", "toe"}) == 2
    assert spec.mode_index(set()) == 3
    assert spec.mode_index({"knee"}) == -1


def test_unknown_key_names_file_and_key(tmp_path):
    """An unknown key raises SpecError naming the file and the dotted key."""
    path = spec_text("hopper", tmp_path, "substeps = 5", "substeps = 5\nsubstep = 5")
    with pytest.raises(SpecError) as err:
        load_spec(path)
    assert err.value.key == "simulation.substep"
    assert str(path) in str(err.value) and "unknown key" in str(err.value)


def test_wrong_type_names_expected_type(tmp_path):
    """A value of the wrong type raises SpecError naming the key and the expected type."""
    path = spec_text("hopper", tmp_path, "dt = 0.01", 'dt = "fast"')
    with pytest.raises(SpecError) as err:
        load_spec(path)
    assert err.value.key == "simulation.dt"
    assert "expected a number" in str(err.value)


def test_bool_is_not_an_integer(tmp_path):
    """substeps = true is rejected (TOML booleans are not integers)."""
    path = spec_text("hopper", tmp_path, "substeps = 5", "substeps = true")
    with pytest.raises(SpecError, match="simulation.substeps"):
        load_spec(path)


def test_mode_frame_must_be_a_contact_frame(tmp_path):
    """A mode naming a frame outside contacts.frames is an error listing the frames."""
    path = spec_text("hopper", tmp_path, 'contacts = ["toe"]', 'contacts = ["knee"]')
    with pytest.raises(SpecError, match="knee.*toe"):
        load_spec(path)


def test_missing_required_table(tmp_path):
    """A spec without [mppi] names the missing key."""
    path = spec_text("reacher", tmp_path, "[mppi]", "[mppi_settings]")
    with pytest.raises(SpecError) as err:
        load_spec(path)
    assert err.value.key in ("mppi", "mppi_settings")


def test_hash_tracks_content(tmp_path):
    """The content hash changes when the spec changes and not otherwise."""
    a = load_spec(spec_text("cart_elastic_wall", tmp_path))
    b = load_spec(spec_text("cart_elastic_wall", tmp_path))
    c = load_spec(
        spec_text("cart_elastic_wall", tmp_path, "stiffness = 500.0", "stiffness = 400.0")
    )
    assert a.hash == b.hash != c.hash
    assert c.wall.stiffness == 400.0


def test_effects_scalar_or_per_joint():
    """A scalar effect applies to every actuated joint; a table sets joints one by one."""
    hop = load_spec(REPO / "models" / "hopper.toml").effects
    assert dict(hop.damping) == dict.fromkeys(("thigh_joint", "leg_joint", "foot_joint"), 0.1)
    ch = load_spec(REPO / "models" / "half_cheetah.toml").effects
    assert ch.damping["bthigh"] == 6.0 and ch.damping["ffoot"] == 1.5  # gym's


@pytest.mark.parametrize(
    "old,new,key",
    [
        ("input_scale = 0.2", "input_scale = 1.5", "mppi.input_scale"),
        ("input_scale = 0.2", "input_scale = 0", "mppi.input_scale"),
        ("input_scale = 0.2", "speed_bound = -1.0", "mppi.speed_bound"),
        ("max_base_pitch = 0.4", "max_base_pitch = -0.4", "reward.max_base_pitch"),
    ],
)
def test_mbrl_settings_out_of_range_name_the_key(tmp_path, old, new, key):
    """[mppi] input_scale outside (0, 1], a speed_bound or max_base_pitch <= 0 are errors."""
    with pytest.raises(SpecError) as err:
        load_spec(spec_text("hopper", tmp_path, old, new))
    assert err.value.key == key


def test_mbrl_settings_default_when_absent(tmp_path):
    """Without them: the full input range, speeds bounded at 2x the sampling range, no pitch
    limit."""
    path = spec_text("hopper", tmp_path, "max_base_pitch = 0.4", "")
    text = path.read_text().replace("input_scale = 0.2", "")
    path.write_text(text)
    spec = load_spec(path)
    assert (spec.mppi.input_scale, spec.mppi.speed_bound) == (1.0, 2.0)
    assert spec.reward.max_base_pitch is None


def test_max_base_pitch_needs_a_ground_placed_base(tmp_path):
    """A pitch limit on a system without a ground-placed base (no pitch joint) is an error."""
    path = spec_text("reacher", tmp_path, "[reward]", "[reward]\nmax_base_pitch = 0.3")
    with pytest.raises(SpecError) as err:
        load_spec(path)
    assert err.value.key == "reward.max_base_pitch"


@pytest.mark.parametrize("harmonics", [2, 0, "4"])
def test_nmoe_actuator_harmonics_is_a_checked_option(tmp_path, harmonics):
    """``[networks.nmoe] actuator_harmonics`` sets the actuator network's position harmonics;
    anything but an integer >= 1 is refused with the dotted key."""
    from graybox.data import collect
    from graybox.data import ops as D
    from graybox.nn import Normalizer

    old = 'nmoe = { hidden = [32], residual = "actuator" }'
    value = f'"{harmonics}"' if isinstance(harmonics, str) else harmonics
    new = f'nmoe = {{ hidden = [32], residual = "actuator", actuator_harmonics = {value} }}'
    spec = load_spec(spec_text("hopper_actuators", tmp_path, old, new))
    x, u, x_next = D.tensors(collect(spec, 32, seed=0))[:3]
    built = assemble(spec)
    if harmonics != 2:
        with pytest.raises(SpecError) as err:
            built.build("nmoe", Normalizer.fit(x, u, x_next))
        assert err.value.key == "networks.nmoe.actuator_harmonics"
        return
    model = built.build("nmoe", Normalizer.fit(x, u, x_next))
    assert model.net.orders.tolist() == [1.0, 2.0]
