"""The ``vtcs`` command line.

Each sub-command lives in its own module of this package exposing
``register(subparsers)``; the module adds its parser and sets ``func`` to a
callable taking the parsed arguments and returning an exit code. Modules import
heavy dependencies inside ``func`` only, so ``vtcs --help`` stays fast.

Exit codes: 0 done; 1 internal error (a bug: rerun with ``--debug``); 2 bad input (the message
names the file, key, value and what was expected); 3 the run stopped on its physics (diverged or
derailed: the message says when and where, the result file keeps what was computed);
130 interrupted (Ctrl-C or SIGTERM).
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys

from .._version import __version__

#: sub-command modules, in the order ``vtcs --help`` lists them
COMMAND_MODULES = ("info", "check", "run", "stability", "study", "compare", "contact", "modes", "export", "track", "turnout", "bifurcation")


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every registered sub-command."""
    parser = argparse.ArgumentParser(prog="vtcs", description="Rigid-flexible vehicle-track co-simulation.")
    parser.add_argument("--version", action="version", version=f"vtcs {__version__}")
    parser.add_argument("--debug", action="store_true", help="show the full traceback on errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        importlib.import_module(f"{__name__}.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``vtcs`` console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    from ..errors import DerailmentError, DivergenceError

    previous = _sigterm_as_interrupt()
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("vtcs: interrupted; files written so far are complete", file=sys.stderr)
        return 130
    except (DivergenceError, DerailmentError) as exc:   # the physics ended the run, not the input nor a bug
        print(f"vtcs: stopped: {exc}", file=sys.stderr)
        return 3
    except Exception as exc:  # the CLI boundary: one line, no traceback unless --debug
        if args.debug:
            raise
        user_error = isinstance(exc, (ValueError, OSError, KeyError, LookupError))
        hint = "" if user_error else " (internal error; rerun with --debug for the traceback)"
        print(f"vtcs: error: {exc}{hint}", file=sys.stderr)
        return 2 if user_error else 1
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _sigterm_as_interrupt():
    """Make SIGTERM (a scheduler's or ``kill``'s stop) end a command as Ctrl-C does: files closed and
    marked interrupted. Returns the previous handler (None off the main thread)."""
    def interrupt(signum, frame):
        raise KeyboardInterrupt(f"signal {signum}")

    try:
        return signal.signal(signal.SIGTERM, interrupt)
    except ValueError:     # not the main thread (a CLI called from a worker): leave signals alone
        return None


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
