"""The ``polarcad`` command: parse, call the library, set the exit code.

>>> main(["--help"])  # doctest: +ELLIPSIS
usage: polarcad ...
0
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from polarcad.errors import PolarcadError

__all__ = ["main"]


def _demo(arguments: argparse.Namespace) -> int:
    from polarcad.demo import seed_examples_text

    sys.stdout.write(seed_examples_text())
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="polarcad",
        description="Exact control polygons of curve pieces through polar forms (blossoms).",
    )
    parser.add_argument("--debug", action="store_true", help="show the traceback of an error")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    demo = commands.add_parser("demo", help="the seed's two curves, their control points and a piece's polygon")
    demo.set_defaults(run=_demo)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code (0 success, 1 findings, 2 errors)."""
    parser = _parser()
    try:
        arguments = parser.parse_args(argv)
    except SystemExit as exit_:
        return int(exit_.code or 0)
    try:
        return arguments.run(arguments)
    except PolarcadError as error:
        if arguments.debug:
            raise
        print(f"polarcad: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
