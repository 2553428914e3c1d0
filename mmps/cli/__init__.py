"""The ``mmps`` command. Thin: each subcommand lives in its own module ``mmps/cli/<name>.py`` with
``register(subparsers)`` and ``run(args) -> int``; user errors (:class:`MmpsError`) print one clear
message and exit with code 2, never a traceback."""

from __future__ import annotations

import argparse
import contextlib
import importlib
import os
import sys

from mmps.cli.common import fail
from mmps.errors import MmpsError

#: subcommand modules, in the order ``mmps --help`` lists them (missing ones are skipped)
COMMANDS = ["demo", "validate", "compile", "solve", "maneuvers", "fit", "simulate", "bench", "report"]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line and exit 2, like every other error
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="mmps", description="Hybrid MPC with MMPS models: compile, solve, simulate, benchmark.")
    from mmps import __version__

    parser.add_argument("--version", action="version", version=f"mmps {__version__}")
    parser.add_argument("--allow-files", action="append", default=[], metavar="DIR",
                        help="a folder outside the spec's own that its file:/csv: references may use (repeatable)")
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
    if args.allow_files:  # through the environment, so that sweep workers load specs alike
        from mmps.spec.context import ALLOW_ENV

        os.environ[ALLOW_ENV] = os.pathsep.join([*args.allow_files, os.environ.get(ALLOW_ENV, "")]).rstrip(os.pathsep)
    import warnings

    def one_line(message, category, filename, lineno, file=None, line=None) -> None:
        print(f"mmps {args.command}: warning: {' '.join(str(message).split())}", file=sys.stderr)

    previous, warnings.showwarning = warnings.showwarning, one_line  # warnings too: one line each
    try:
        return _run(args)
    finally:
        warnings.showwarning = previous


def _run(args: argparse.Namespace) -> int:
    """Run the subcommand; every failure from the input or the environment becomes one line (:func:`fail`)."""
    try:
        code = int(args.run(args) or 0)
        sys.stdout.flush()
        return code
    except MmpsError as exc:
        return fail(args.command, str(exc))
    except ModuleNotFoundError as exc:  # an optional back end that is not installed (e.g. gurobipy)
        if exc.name is None or exc.name.split(".")[0] == "mmps":
            raise
        return fail(args.command, f"this needs the package {exc.name!r}, which is not installed: "
                                  f"pip install {exc.name}")
    except BrokenPipeError:  # the reader (e.g. `| head`) went away: stop quietly
        with contextlib.suppress(OSError, ValueError):  # and the interpreter's last flush with it
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except OSError as exc:  # the file system or the environment (disk full, permissions)
        where = f" ({exc.filename})" if exc.filename else ""
        return fail(args.command, f"{exc.strerror or exc}{where}")
    except KeyboardInterrupt:
        print(f"mmps {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
