"""``racemj`` command line: one subcommand per task; each lives in a small module of this package.

The CLI composes library functions and formats their results; it holds no physics of its own.
Every user error (:class:`racemj.errors.RacemjError`, or a bad flag value) ends as one line
``racemj: error: …`` on stderr and exit status 2; a failed or interrupted command removes the
folders it created and left empty (:mod:`racemj.io`). Anything else is a bug and keeps its
traceback.

Start-up: the command modules import only the standard library at module level; each command
imports what it uses when it runs, so ``racemj --help`` does not load MuJoCo, numba or matplotlib.
"""

from __future__ import annotations

import argparse
import os
import sys

from ..errors import RacemjError

# Modules that add subcommands: each has ``register(subparsers)``; a subcommand sets ``func``.
_COMMAND_MODULES = ("airframes", "fly", "design", "sweep", "viz", "bench", "optimal", "optimize")

_MUJOCO_GL = ("egl", "osmesa", "glfw", "glx", "disable", "disabled", "off", "false", "0", "enable", "enabled", "on",
              "true", "1", "")


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own errors: one line, exit 2, as ours
        self.exit(2, f"racemj: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    import importlib

    parser = _Parser(prog="racemj", description="Design racing-drone airframes and fly them through FPV tracks in MuJoCo.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in _COMMAND_MODULES:
        importlib.import_module(f".{name}", __name__).register(sub)
    return parser


def _check_environment() -> None:
    """Environment variables a user sets by hand, checked before any library reads them."""
    gl = os.environ.get("MUJOCO_GL")
    if gl is not None and gl.lower().strip() not in _MUJOCO_GL:
        raise RacemjError(f"MUJOCO_GL = {gl!r}: unknown OpenGL backend; use egl (headless GPU/CPU), osmesa "
                          "(software) or glfw (a screen), or unset it")


def _caused_by_interrupt(exc: BaseException) -> bool:
    """True when a KeyboardInterrupt is among the causes or contexts of ``exc``."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def main(argv: list[str] | None = None) -> int:
    from .. import io

    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a bad flag (2, its one line already printed)
        return exc.code if isinstance(exc.code, int) else 2
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    ok = False
    try:
        _check_environment()
        rc = int(args.func(args) or 0)
        ok = True
        return rc
    except RacemjError as exc:
        print(f"racemj: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("racemj: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        if not _caused_by_interrupt(exc):
            raise
        print("racemj: interrupted", file=sys.stderr)  # e.g. Ctrl-C inside a C extension's import, which
        return 130  # pybind11 reports as "ImportError: initialization failed" caused by the KeyboardInterrupt
    finally:
        if ok:
            io.forget_created_dirs()
        else:
            io.remove_created_dirs()


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
