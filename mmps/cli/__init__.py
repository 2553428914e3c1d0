"""The ``mmps`` command. Thin: each subcommand lives in its own module ``mmps/cli/<name>.py`` with
``register(subparsers)`` and ``run(args) -> int``; user errors (:class:`MmpsError`) print one clear
message and exit with code 2, never a traceback."""

from __future__ import annotations

import argparse
import importlib
import sys

from mmps.errors import MmpsError

#: subcommand modules, in the order ``mmps --help`` lists them (missing ones are skipped)
COMMANDS = ["demo", "validate", "compile", "solve", "maneuvers", "fit", "simulate", "bench", "report"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse exits 2 with usage; keep that, add a hint
        self.print_usage(sys.stderr)
        self.exit(2, f"mmps: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="mmps", description="Hybrid MPC with MMPS models: compile, solve, simulate, benchmark.")
    from mmps import __version__

    parser.add_argument("--version", action="version", version=f"mmps {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"mmps.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name == f"mmps.cli.{name}":
                continue
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "command", None):
        parser.print_help()
        return 2
    try:
        return int(args.run(args) or 0)
    except MmpsError as exc:
        print(f"mmps {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"mmps {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
