"""graybox.cli.settings_flags: the MBRL flags are generated from OnlineConfig's fields, so the
command line, the study's overrides and the settings cannot drift apart."""

from __future__ import annotations

import argparse
from dataclasses import asdict, dataclass, field, fields

import pytest

from graybox.cli import build_parser
from graybox.cli.settings_flags import add_setting_flags, check_setting_counts
from graybox.control.config import STUDY_SETTINGS, OnlineConfig
from graybox.errors import UsageError


def _subparser(parser: argparse.ArgumentParser, *path: str) -> argparse.ArgumentParser:
    """Return the parser of ``graybox <path...>``."""
    for name in path:
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        parser = sub.choices[name]
    return parser


def _dests(parser: argparse.ArgumentParser) -> dict[str, argparse.Action]:
    return {a.dest: a for a in parser._actions}


def test_mbrl_has_one_flag_per_setting_with_its_default():
    """`graybox mbrl` has a flag for every OnlineConfig field but the backend, and parsing
    none of them gives OnlineConfig()'s settings."""
    parser = build_parser("mbrl")
    actions = _dests(_subparser(parser, "mbrl"))
    names = [f.name for f in fields(OnlineConfig) if f.name != "backend"]
    assert set(names) <= set(actions)
    args = parser.parse_args(["mbrl", "reacher", "--model", "bb", "--out", "x"])
    given = OnlineConfig(**{n: getattr(args, n) for n in names})
    assert asdict(given) == asdict(OnlineConfig())


def test_bench_mbrl_overrides_every_study_setting():
    """`graybox bench mbrl` has a flag for every study setting, defaulting to None (the
    study's value), and passes each given one through."""
    parser = build_parser("bench")
    actions = _dests(_subparser(parser, "bench", "mbrl"))
    assert all(actions[n].default is None for n in STUDY_SETTINGS)
    args = parser.parse_args(["bench", "mbrl", "--refit-every", "3", "--initial", "7"])
    assert (args.refit_every, args.initial_samples, args.episodes) == (3, 7, None)


def test_a_new_field_gets_its_flag_and_its_check():
    """A field added to a settings dataclass gets a flag with its help and default, and a
    count below its least is refused naming the flag."""

    @dataclass(frozen=True)
    class Settings:
        warmup: int = field(
            default=5, metadata={"help": "warm-up steps", "least": 2, "flags": ("-w",)}
        )

    parser = argparse.ArgumentParser()
    add_setting_flags(parser, Settings, ["warmup"], {})
    assert parser.parse_args([]).warmup == 5 and parser.parse_args(["-w", "4"]).warmup == 4
    assert "warm-up steps (default: 5)" in " ".join(parser.format_help().split())
    with pytest.raises(UsageError, match="--warmup must be >= 2, got 1"):
        check_setting_counts(parser.parse_args(["--warmup", "1"]), Settings, ["warmup"])


@pytest.mark.parametrize(
    "settings, name", [({"refit_every": -1}, "refit_every"), ({"backend": "cuda"}, "backend")]
)
def test_online_config_refuses_what_its_fields_forbid(settings, name):
    """OnlineConfig refuses a count below its field's least and an unknown backend, naming
    the field."""
    with pytest.raises(UsageError, match=name):
        OnlineConfig(**settings)
