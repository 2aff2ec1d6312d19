"""``polarcad verify A.step [B.step]``: the round-trip certificate of a STEP file, on the terminal or as JSON.

With one file, polarcad rewrites it (in the STEP reader's isolated process, in
the file's unit) and reads the rewrite back; with two, the second is compared
with the first (:func:`polarcad.occt.step.verify.verify_step`). The exit code:
0 certified, 1 not certified, 2 a file could not be read (as ``validate``).

:func:`add_verify_command` adds the sub-command to the ``polarcad`` parser's
sub-parsers, :func:`run_verify` runs it.

>>> import argparse
>>> parser = argparse.ArgumentParser(prog="polarcad")
>>> add_verify_command(parser.add_subparsers(dest="command"))
>>> arguments = parser.parse_args(["verify", "a.step", "--json", "-"])
>>> arguments.source, arguments.written, arguments.json, arguments.timeout
('a.step', None, '-', 120.0)
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from polarcad.errors import PolarcadError
from polarcad.occt import STEP_TIMEOUT

__all__ = ["add_verify_command", "run_verify"]


def add_verify_command(commands: Any) -> None:
    """Add the ``verify`` sub-command to an ``argparse`` sub-parsers object (``ArgumentParser.add_subparsers()``).

    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="polarcad")
    >>> add_verify_command(parser.add_subparsers(dest="command"))
    >>> parser.parse_args(["verify", "a.step", "b.step", "--timeout", "5"]).written
    'b.step'
    """
    verify = commands.add_parser(
        "verify",
        help="certify that a STEP file reads back as written (its rewrite by polarcad, or a second file)",
        description=(
            "Read A.step in an isolated process, rewrite it with polarcad's lossless writer (in its own unit) and "
            "read that back -- or read B.step, a rewrite of A.step -- and compare: topology (counts, adjacency, "
            "signature), volume, area and centroid per solid, every curve and surface bit for bit. Exit 0: certified; "
            "1: not certified; 2: a file could not be read."
        ),
    )
    verify.add_argument("source", metavar="A.step", help="the STEP file")
    verify.add_argument("written", nargs="?", default=None, metavar="B.step", help="a rewrite of A.step to compare with it")
    verify.add_argument("--json", default=None, metavar="FILE", help="write the certificate as JSON to FILE ('-': stdout, nothing else)")
    verify.add_argument(
        "--timeout", type=float, default=STEP_TIMEOUT, metavar="SECONDS", help=f"stop each read after this long (default {STEP_TIMEOUT:g})"
    )
    verify.set_defaults(command="verify")


def run_verify(arguments: argparse.Namespace) -> int:
    """Run ``polarcad verify``: the certificate on stdout (or as JSON), the exit code 0, 1 or 2.

    An unreadable file (or a --json target that cannot be written) is one line on stderr
    (``polarcad: error: ...``) and exit code 2.

    >>> import argparse
    >>> run_verify(argparse.Namespace(source="/no/such.step", written=None, json=None, timeout=10.0, quiet=False))
    2
    """
    from polarcad.occt.output import writable_target, write_atomically
    from polarcad.occt.step.verify import verify_step
    from polarcad.tools.jsonio import dumps

    target = getattr(arguments, "json", None)
    try:
        if target is not None and target != "-":
            writable_target(target, "the JSON certificate (--json)")  # refused before any reading
        certificate = verify_step(arguments.source, arguments.written, timeout=arguments.timeout)
        if target is not None:
            text = dumps(certificate.to_dict()) + "\n"
            if target == "-":
                sys.stdout.write(text)
            else:
                write_atomically(target, text, "the JSON certificate (--json)")
    except PolarcadError as error:  # a file missing or unreadable, the reader crashed or timed out, --json refused
        print(f"polarcad: error: {error}", file=sys.stderr)
        return 2
    if target != "-" and not getattr(arguments, "quiet", False):
        print(certificate.to_text())
    return 0 if certificate.ok else 1
