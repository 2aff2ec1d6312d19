"""``polarcad verify A.step [B.step]``: the round-trip certificate of a STEP file, on the terminal or as JSON.

With one file, polarcad rewrites it (in the STEP reader's isolated process, in
the file's unit) and reads the rewrite back; with two, the second is compared
with the first (:func:`polarcad.occt.step.verify.verify_step`). The exit code:
0 certified, 1 not certified, 2 a file could not be read (as ``validate``).

:func:`add_verify_command` adds the sub-command to the ``polarcad`` parser's
sub-parsers, :func:`run_verify` runs it.

>>> import argparse
>>> parser = argparse.ArgumentParser(prog="polarcad")
>>> _ = add_verify_command(parser.add_subparsers(dest="command"))
>>> arguments = parser.parse_args(["verify", "a.step", "--json", "-"])
>>> arguments.source, arguments.written, arguments.json, arguments.timeout
('a.step', None, '-', 120.0)
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from polarcad.occt import STEP_TIMEOUT

__all__ = ["add_verify_command", "run_verify"]


def add_verify_command(commands: Any) -> argparse.ArgumentParser:
    """Add the ``verify`` sub-command to an ``argparse`` sub-parsers object (``ArgumentParser.add_subparsers()``); return its parser.

    >>> import argparse
    >>> parser = argparse.ArgumentParser(prog="polarcad")
    >>> _ = add_verify_command(parser.add_subparsers(dest="command"))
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
    return verify


def run_verify(arguments: argparse.Namespace) -> int:
    """Run ``polarcad verify``: the certificate on stdout (or as JSON); 0 certified, 1 not.

    A file that cannot be read, or a ``--json`` target that cannot be written
    (checked before any reading; never one of the files compared), raises its
    :class:`~polarcad.errors.PolarcadError`: ``polarcad.tools.cli.main`` prints
    it as one line (with the traceback under ``--debug``) and exits 2, as for
    every command.

    >>> import argparse
    >>> run_verify(argparse.Namespace(source="/no/such.step", written=None, json=None, timeout=10.0, quiet=False))
    Traceback (most recent call last):
    ...
    polarcad.errors.StepError: no STEP file at /no/such.step: the file does not exist
    """
    from polarcad.occt.output import refuse_same_file, writable_target, write_atomically
    from polarcad.occt.step.verify import verify_step
    from polarcad.tools.jsonio import dumps

    target = getattr(arguments, "json", None)
    if target is not None and target != "-":
        compared = [path for path in (arguments.source, arguments.written) if path is not None]
        refuse_same_file(target, compared, "the JSON certificate (--json)")
        writable_target(target, "the JSON certificate (--json)")
    certificate = verify_step(arguments.source, arguments.written, timeout=arguments.timeout)
    if target is not None:
        text = dumps(certificate.to_dict()) + "\n"
        if target == "-":
            sys.stdout.write(text)
        else:
            write_atomically(target, text, "the JSON certificate (--json)")
    if target != "-" and not getattr(arguments, "quiet", False):
        print(certificate.to_text())
    return 0 if certificate.ok else 1
