"""Options shared by several sub-commands, defined once so that they have one name everywhere."""

from __future__ import annotations

import argparse

__all__ = ["add_quiet"]


def add_quiet(parser: argparse.ArgumentParser) -> None:
    """``-q/--quiet``: no progress bars or progress lines (results and errors are still printed);
    ``--no-progress``, its earlier name on ``vtcs run`` and ``vtcs study``, still works."""
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bars or progress lines")
    parser.add_argument("--no-progress", dest="quiet", action="store_true", help=argparse.SUPPRESS)
