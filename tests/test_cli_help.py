"""The command line's conventions, checked on the whole parser: every subcommand, every
visible option (not -h/--help/--version).

The rule:

* every option and positional has help text;
* every option that takes a value names its default in its help, as ``(default: ...)``;
  where the default is a value (not None, not a flag's False) that is the value as typed
  (a list as its items separated by spaces);
* an option takes a *quantity* when it takes a number (its type turns "1" into an int or a
  float), unless it is a count (:data:`COUNTS`: a number of steps or of processes). A
  quantity's name ends with its unit, one of :data:`UNIT_SUFFIXES`: a physical unit (-sec,
  -ft, -kts, -deg, -fpm, -lbs, -hz, -dpi) or the scale of a dimensionless one (-norm: a
  control's travel 0..1; -mac: a fraction of the mean aerodynamic chord; -severity and
  -severities: the paper's ice severity eta, 0..1). Conversely, an option whose name ends
  with a unit takes a number;
* an old spelling (``pyicing.cli.main.OLD_SPELLINGS``) is hidden from the help, parses to what
  the new one does, and says its new name on stderr in one line once the command has run
  (not after a usage error, which stays the one line).
"""

from __future__ import annotations

import argparse
import json
import re

import pytest

from pyicing.cli.main import OLD_SPELLINGS, build_parser, main

UNIT_SUFFIXES = ("sec", "ft", "kts", "deg", "fpm", "lbs", "hz", "dpi", "norm", "mac", "severity", "severities")
COUNTS = frozenset({"--wing-steps", "--tail-steps", "--workers", "--cases"})
NOT_WALKED = frozenset({"-h", "--help", "--version"})


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


PARSER = build_parser()
COMMANDS = _subparsers(PARSER)


def _visible(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    return [
        a for a in parser._actions if a.help is not argparse.SUPPRESS and not NOT_WALKED.intersection(a.option_strings)
    ]


ACTIONS = [
    pytest.param(command, action, id=f"{command} {action.option_strings[0] if action.option_strings else action.dest}")
    for command, parser in COMMANDS.items()
    for action in _visible(parser)
]


def _rendered(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    """The action's entry in ``--help``, on one line."""
    formatter = parser.formatter_class(prog=parser.prog, width=10_000)
    formatter.add_argument(action)
    return " ".join(formatter.format_help().split())


def _takes_a_number(action: argparse.Action) -> bool:
    if action.type is None or action.nargs == 0:
        return False
    try:
        value = action.type("1")
    except (TypeError, ValueError, argparse.ArgumentTypeError):
        return False
    return isinstance(value, int | float) and not isinstance(value, bool)


def _typed(default) -> str:
    return " ".join(map(str, default)) if isinstance(default, list | tuple) else str(default)


def test_the_walk_sees_every_command_and_option():
    # A walk that found nothing would pass every test below.
    assert {"trim", "linear", "run", "derive", "reproduce", "sweep", "overshoot", "lint", "generate"} <= set(COMMANDS)
    names = {s for _, parser in COMMANDS.items() for a in _visible(parser) for s in a.option_strings}
    assert {"--cg-fraction-mac", "--run-time-sec", "--sizes-deg", "--dpi", "--format", "--json"} <= names
    assert len(ACTIONS) > 40


def test_every_command_has_help_in_the_listing():
    (action,) = [a for a in PARSER._actions if isinstance(a, argparse._SubParsersAction)]
    helps = {choice.dest: choice.help for choice in action._choices_actions}
    assert set(helps) == set(COMMANDS) and all(h and h.strip() for h in helps.values())


@pytest.mark.parametrize(("command", "action"), ACTIONS)
def test_help_is_given(command, action):
    assert action.help and action.help.strip(), f"pyicing {command} {action.option_strings}: no help"


@pytest.mark.parametrize(("command", "action"), ACTIONS)
def test_help_names_the_default(command, action):
    if not action.option_strings or action.nargs == 0:
        return  # positionals are required; a flag's default is off
    text = _rendered(COMMANDS[command], action)
    assert "(default: " in text, text
    if action.default is not None and action.default is not False:
        assert f"(default: {_typed(action.default)})" in text, text


@pytest.mark.parametrize(("command", "action"), ACTIONS)
def test_a_quantity_names_its_unit(command, action):
    if not action.option_strings:
        return
    name = max(action.option_strings, key=len)
    suffix = name.rsplit("-", 1)[-1]
    numeric_default = isinstance(action.default, int | float) and not isinstance(action.default, bool)
    if (_takes_a_number(action) or numeric_default) and name not in COUNTS:
        assert suffix in UNIT_SUFFIXES, f"pyicing {command} {name}: a quantity without its unit in its name"
    if suffix in UNIT_SUFFIXES:
        assert _takes_a_number(action), f"pyicing {command} {name}: named with a unit but takes no number"


def test_the_rule_catches_a_quantity_without_its_unit():
    parser = argparse.ArgumentParser()
    bad = parser.add_argument("--duration", type=float, default=1.0, help="x")
    assert _takes_a_number(bad) and "duration" not in UNIT_SUFFIXES


OLD = [
    pytest.param(command, old, new, id=f"{command} {old}")
    for command, renamed in OLD_SPELLINGS.items()
    for old, new in renamed.items()
]


@pytest.mark.parametrize(("command", "old", "new"), OLD)
def test_an_old_spelling_is_hidden_and_parses_as_the_new(command, old, new):
    help_text = COMMANDS[command].format_help()
    assert re.search(rf"(?<![\w-]){re.escape(new)}(?![\w-])", help_text)
    assert not re.search(rf"(?<![\w-]){re.escape(old)}(?![\w-])", help_text), f"{old} shown in the help"
    parser = build_parser()
    assert vars(parser.parse_args([command, old, "0.5"])) == vars(parser.parse_args([command, new, "0.5"]))
    assert parser.old_spellings_used == [(old, new)]  # recorded once, for main to report


def test_an_old_spelling_is_reported_after_the_command_and_not_over_an_error(capsys):
    assert main(["trim", "--condition", "table3", "--cg", "0.34", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["request"]["cg_fraction_mac"] == 0.34
    assert (
        captured.err
        == "pyicing trim: warning: --cg is now --cg-fraction-mac; the old spelling goes in the next release\n"
    )
    # A bad value under the old spelling: the error is the one line.
    assert main(["trim", "--condition", "table3", "--throttle", "2"]) == 2
    err = capsys.readouterr().err
    # Named by its option (the new spelling: the old one goes in the next release).
    assert err.count("\n") == 1 and err.startswith("pyicing trim: --throttle-norm=2.0 outside"), err


@pytest.mark.parametrize(
    "argv",
    [
        ["trim", "--condition", "table9"],
        ["trim", "--altitude-ft", "high"],
        ["reproduce", "--dpi", "0"],
        ["overshoot", "--format", "gif"],
        ["sweep", "--no-such-option"],
        [],
    ],
)
def test_a_usage_error_is_one_line_and_exit_2(argv, capsys):
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("pyicing") and "--help" in err, err


def test_version_is_kept(capsys):
    with pytest.raises(SystemExit) as stop:
        build_parser().parse_args(["--version"])
    assert stop.value.code == 0 and capsys.readouterr().out.startswith("pyicing ")


def test_figure_options_of_the_commands_that_write_figures():
    """--format and --dpi on reproduce and the studies, as args.figure_format and args.dpi."""
    for command in ("reproduce", "sweep", "overshoot"):
        args = build_parser().parse_args([command, "--format", "svg", "--dpi", "150"])
        assert (args.figure_format, args.dpi) == ("svg", 150)
        args = build_parser().parse_args([command])
        assert (args.figure_format, args.dpi) == ("png", 300)
