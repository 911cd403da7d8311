"""graybox.spec.catalog: the bundled systems, and the cached order that follows their files."""

from __future__ import annotations

from pathlib import Path

from graybox.spec import load_spec, system_names

REPO = Path(__file__).resolve().parents[1]


def _copy(name: str, to: Path) -> None:
    """Write bundled spec ``name`` to ``to`` with its URDF path made absolute."""
    text = (REPO / "models" / f"{name}.toml").read_text()
    to.write_text(text.replace('"../urdf/', f'"{REPO}/urdf/'))


def test_order_is_simplest_first():
    """The bundled systems come fewest contact modes first, then fewest velocities."""
    names = system_names()
    keys = [(len(s.modes), len(s.sampling.v)) for s in map(_bundled, names)]
    assert keys == sorted(keys) and len(names) == len(list((REPO / "models").glob("*.toml")))


def _bundled(name: str):
    return load_spec(REPO / "models" / f"{name}.toml")


def test_editing_a_spec_invalidates_the_cached_order(tmp_path):
    """After two specs swap contents, system_names orders the folder again (the cache is keyed
    by each file's modification time and size, not its path alone)."""
    _copy("reacher", tmp_path / "a.toml")
    _copy("hopper", tmp_path / "b.toml")
    first = system_names(tmp_path)
    _copy("hopper", tmp_path / "a.toml")
    _copy("reacher", tmp_path / "b.toml")
    again = system_names(tmp_path)
    expected = sorted("ab", key=lambda n: len(load_spec(tmp_path / f"{n}.toml").modes))
    assert first == tuple(reversed(expected)) and again == tuple(expected)
