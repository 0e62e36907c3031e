"""Command line: ``pyicing COMMAND``. Parses and dispatches; each command lives with its idea."""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence

from . import commands, generate, lint
from .errors import COMPUTATION_ERRORS, EXIT_COMPUTATION, EXIT_USAGE, EnvelopeWarning, PyicingError
from .provenance import package_version
from .report import commands as report_commands
from .studies import commands as study_commands


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="pyicing",
        description="Icing effects on the dynamic response and climb of a Cessna 208B (Lampton & Valasek 2007).",
    )
    parser.add_argument("--version", action="version", version=f"pyicing {package_version()}")
    sub = parser.add_subparsers(dest="command", required=True)
    commands.register(sub)
    report_commands.register(sub)
    study_commands.register(sub)
    lint.register(sub)
    generate.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run a command; exit 0 on success, 1 when a computation failed (no trim, a diverged
    run, a run outside the envelope under ``--strict``), 2 for a usage error, 130 on Ctrl-C."""
    args = build_parser().parse_args(argv)
    name = f"pyicing {args.command}"

    def one_line(message, category, *_args, **_kwargs) -> None:
        print(f"{name}: warning: {message}", file=sys.stderr)

    with warnings.catch_warnings():
        warnings.simplefilter("always", EnvelopeWarning)
        warnings.showwarning = one_line
        try:
            return int(args.func(args))
        except KeyboardInterrupt:
            print(f"{name}: interrupted", file=sys.stderr)
            return 130
        except COMPUTATION_ERRORS as exc:
            print(f"{name}: {exc}", file=sys.stderr)
            return EXIT_COMPUTATION
        except (PyicingError, ValueError, OSError) as exc:
            print(f"{name}: {exc}", file=sys.stderr)
            return EXIT_USAGE


if __name__ == "__main__":
    sys.exit(main())
