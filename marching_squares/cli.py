"""The ``marching-squares`` command."""

from __future__ import annotations

import argparse
import sys

from . import __version__

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``marching-squares`` command."""
    parser = argparse.ArgumentParser(
        prog="marching-squares",
        description="Marching squares: closed, oriented polygons from 2-D images.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    figures = sub.add_parser(
        "figures", help="regenerate the blog post's figures", add_help=False
    )
    figures.add_argument("args", nargs=argparse.REMAINDER)
    return parser


def main(argv=None) -> int:
    """Run the command; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    if args.command == "figures":
        from . import figures

        return figures.main(args.args)
    parser.error(f"unknown command {args.command!r}")  # pragma: no cover
    return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
