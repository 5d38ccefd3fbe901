"""``racemj`` command line: one subcommand per task; each lives in a small module of this package.

The CLI composes library functions and formats their results; it holds no physics of its own.
Every user error (:class:`racemj.errors.RacemjError`) ends as one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import sys

from ..errors import RacemjError

# Modules that add subcommands: each has ``register(subparsers)``; a subcommand sets ``func``.
_COMMAND_MODULES = ("airframes", "fly", "design", "sweep", "viz", "bench", "optimal")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own errors: one line, exit 2, as ours
        self.print_usage(sys.stderr)
        self.exit(2, f"racemj: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    import importlib

    parser = _Parser(prog="racemj", description="Design racing-drone airframes and fly them through FPV tracks in MuJoCo.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in _COMMAND_MODULES:
        try:
            module = importlib.import_module(f".{name}", __name__)
        except ModuleNotFoundError as exc:  # a command module not written yet
            if exc.name == f"{__name__}.{name}":
                continue
            raise
        module.register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        return int(args.func(args) or 0)
    except RacemjError as exc:
        print(f"racemj: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("racemj: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
