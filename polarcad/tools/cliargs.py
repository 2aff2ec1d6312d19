"""The ``polarcad`` command's grammar: its sub-commands, their options, and negative numbers as values.

:func:`build_parser` makes the parser :func:`polarcad.tools.cli.main` runs (the sub-command's name is
``command``); :func:`joined_values` rewrites ``--from -1e308`` as ``--from=-1e308`` for every option that
takes a value, so that argparse reads it as a value and not as an option.

>>> build_parser().parse_args(joined_values(["trim", "in.step", "--edge", "0", "--from", "-1e308", "--to", "2", "-o", "o.step"])).start
-1e+308
"""

from __future__ import annotations

import argparse
import re
import sys
import textwrap
from collections.abc import Sequence
from typing import Any

from polarcad.core.types import BY
from polarcad.occt import STEP_TIMEOUT
from polarcad.tools.verify import add_verify_command

__all__ = ["build_parser", "joined_values", "memory_size", "version_text"]


_BY_TEXT = """\
--by says what A and B are, positions measured along the edge as polarcad edges lists it (from its
range's first parameter to its last, whatever its orientation in its shape):
  parameter   the native parameter of the edge's OCCT curve (the default): an angle on a circle,
              the distance along a line written by OCCT, t in [0, 1] on a Bezier curve
  normalized  0 at the start of the edge's range, 1 at its end (linear in the native parameter)
  length      the arc length from the edge's start, in the file's unit
  fraction    the fraction of the edge's arc length: 0.5 is halfway along it
  point       points on the edge written x,y,z (or x,y): the closest point of the edge
A value written x,y,z is a point whatever --by. Negative values are values: --from -1 or --from=-1e308.
A position outside the edge is an error naming the edge's range (exit 2), unless --extrapolate;
a whole circle (a closed periodic edge) wraps."""


def _wrapped(paragraph: str) -> str:
    """A sub-command's description: its paragraph wrapped, then what --by means (kept as laid out)."""
    return textwrap.fill(paragraph, width=100) + "\n\n" + _BY_TEXT


def _position(text: str) -> float | tuple[float, ...]:
    """A --from/--to value: a number, or a point written x,y,z (or x,y); argparse names the option on an error."""
    parts = text.split(",")
    try:
        values = tuple(float(part) for part in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number or a point x,y,z, got {text!r}") from None
    if len(values) == 1:
        return values[0]
    if len(values) not in (2, 3):
        raise argparse.ArgumentTypeError(f"expected a point of 2 or 3 coordinates (x,y,z), got {len(values)} in {text!r}")
    return values


def _piece_options(parser: argparse.ArgumentParser, required: bool, default_by: str | None) -> None:
    """--from, --to, --by and --extrapolate: the same in ``trim`` and ``plot``."""
    what = "" if required else " (drawn: the piece polarcad trim would write)"
    parser.add_argument(
        "--from", dest="start", type=_position, required=required, default=None, metavar="A",
        help=f"where the piece starts{what}: a position in the --by convention, or a point x,y,z",
    )  # fmt: skip
    parser.add_argument(
        "--to", dest="end", type=_position, required=required, default=None, metavar="B",
        help="where the piece ends: a position in the --by convention, or a point x,y,z",
    )  # fmt: skip
    parser.add_argument(
        "--by", choices=BY, default=default_by,
        help="what A and B are: parameter (native, the default), normalized (0..1 over the range), length "
        "(arc length from the start), fraction (of the arc length), point (x,y,z on the edge); see above",
    )  # fmt: skip
    parser.add_argument(
        "--extrapolate", action="store_true",
        help="let the piece reach past the edge's range, its curve extended (a B-spline's first or last span's "
        "polynomial, a Bezier curve's, a line, a conic; by length or fraction only lines and circles extend, "
        "points never); without it a position outside the edge is an error (ends at most 4 ulps out are clamped)",
    )  # fmt: skip


_NEGATIVE_VALUE = re.compile(r"-(?:\d|\.\d|inf|nan)", re.IGNORECASE)


def _value_options(parser: argparse.ArgumentParser) -> tuple[set[str], set[str]]:
    """The option strings of ``parser`` that take a value, and all its option strings."""
    taking = {name for action in parser._actions if action.nargs != 0 for name in action.option_strings}
    return taking, {name for action in parser._actions for name in action.option_strings}


def _takes_value(token: str, options: tuple[set[str], set[str]]) -> bool:
    """Whether ``token`` names an option taking a value: exactly, or as argparse's unique abbreviation of one."""
    taking, every = options
    if token in taking:
        return True
    matches = [name for name in every if token.startswith("--") and name.startswith(token)]
    return len(matches) == 1 and matches[0] in taking


def joined_values(argv: Sequence[str], parser: argparse.ArgumentParser | None = None) -> list[str]:
    """``--from -1e308`` as ``--from=-1e308`` for every option that takes a value, in its sub-command.

    argparse takes '-1e308', '-inf' or '-1,2,3' for an option, not a value: every option of the sub-command that
    takes a value (--from, --to, --nli, --edge, --timeout, --tolerance, --angle, -o, ... and their unique
    abbreviations) gets its negative-number-like value joined to it (``-o-1.step`` for a short option).

    >>> joined_values(["trim", "x.step", "--from", "-1e308", "--to", "-1,2,3", "--timeout", "-inf", "--", "--from", "-1"])
    ['trim', 'x.step', '--from=-1e308', '--to=-1,2,3', '--timeout=-inf', '--', '--from', '-1']
    >>> joined_values(["validate", "x.step", "--tol", "-1e-3", "--angle", "-.5", "--strict", "-1"])
    ['validate', 'x.step', '--tol=-1e-3', '--angle=-.5', '--strict', '-1']
    """
    parser = build_parser() if parser is None else parser
    commands = next((action.choices for action in parser._actions if isinstance(action, argparse._SubParsersAction)), {})
    options, command = _value_options(parser), None
    joined: list[str] = []
    tokens = list(argv)
    index = 0
    while index < len(tokens):
        token = tokens[index]
        if token == "--":
            return joined + tokens[index:]
        if command is None and token in commands:
            command, options = token, _value_options(commands[token])
        following = tokens[index + 1] if index + 1 < len(tokens) else ""
        if _takes_value(token, options) and _NEGATIVE_VALUE.match(following):
            joined.append(f"{token}={following}" if token.startswith("--") else token + following)
            index += 2
            continue
        joined.append(token)
        index += 1
    return joined


def _step_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--timeout",
        type=float,
        default=STEP_TIMEOUT,
        metavar="SECONDS",
        help=f"stop OCCT's STEP reader after this long (default {STEP_TIMEOUT:g})",
    )
    _common_options(parser)


def _common_options(parser: argparse.ArgumentParser, default: Any = argparse.SUPPRESS) -> None:
    """The options every sub-command takes, after its name as well as before it (``polarcad --debug plot ...``).

    The top-level parser sets the defaults (``default=False``); a sub-command's
    copy keeps what was given before its name unless given again after it.
    """
    parser.add_argument("--debug", action="store_true", default=default, help="show the traceback of an error")
    loudness = parser.add_mutually_exclusive_group()
    loudness.add_argument(
        "-q", "--quiet", action="store_true", default=default,
        help="print only errors and findings: no 'wrote ...' lines, summaries or progress",
    )  # fmt: skip
    loudness.add_argument("-v", "--verbose", action="store_true", default=default, help="also print how long each step took (on stderr)")


def version_text() -> str:
    """What ``polarcad --version`` prints: polarcad's version and those of the packages it runs on.

    Read from the installed distributions' metadata (nothing heavy is imported).

    >>> version_text().startswith("polarcad ")
    True
    """
    from importlib import metadata

    import polarcad

    found = []
    for name in ("numpy", "build123d", "cadquery", "cadquery-ocp", "cadquery-ocp-novtk"):
        try:
            found.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            continue
    return f"polarcad {polarcad.__version__} (Python {sys.version.split()[0]}; {'; '.join(found)})"


def _demo_command(commands: Any) -> None:
    demo = commands.add_parser(
        "demo",
        help="the lecture's two example curves, then every example model: lossless STEP, validation, a report",
        description="Print the polar-forms lecture's two example curves (control points and a piece's polygon, "
        "exactly), then build every example model (polarcad/examples/models), export the trimmed curves they use "
        "to lossless STEP files, validate them and write a report (HTML, JSON, plots, GLB) into DIR. A model of "
        "the CAD stack this environment lacks is built with POLARCAD_<STACK>_PYTHON or ./.venv/<stack>, "
        "or skipped with a line saying so.",
    )
    demo.add_argument("--out", default="out", metavar="DIR", help="the folder for the files and the report (default ./out)")
    demo.add_argument("--models", default=None, metavar="DIR", help="the folder of models (default: the examples shipped with polarcad)")
    demo.add_argument("--model", default=None, metavar="NAME", help="build only this model's STEP files (no report)")
    demo.add_argument("--examples-only", action="store_true", help="only print the lecture's two example curves")
    demo.add_argument("--seed-only", dest="examples_only", action="store_true", help=argparse.SUPPRESS)  # the old name
    _common_options(demo)


def _plot_command(commands: Any) -> None:
    plot = commands.add_parser(
        "plot",
        help="plot an edge of a STEP file (with a piece's polygon or its NLI triangle) or every edge's deviation",
        description=_wrapped(
            "Write a PNG or SVG: edge N's curve and control polygon; with --from/--to (and --by, --extrapolate, "
            "meaning what they mean to polarcad trim) also the piece polarcad trim would write and its control "
            "polygon Q_i = F[a^(d-i), b^i]; or its NLI triangle at a parameter of its polarcad curve (--nli); or "
            "every edge's deviation from OCCT (--deviation)."
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    plot.add_argument("input", metavar="IN.step")
    plot.add_argument("-o", "--output", required=True, metavar="OUT.png|OUT.svg", help="the picture (a file: '-' is refused)")
    plot.add_argument("--edge", type=int, default=None, metavar="N", help="the edge, 0-based in file order (default 0)")
    _piece_options(plot, required=False, default_by=None)
    plot.add_argument("--nli", type=float, default=None, metavar="T", help="draw the NLI triangle at parameter T")
    plot.add_argument("--deviation", action="store_true", help="plot every edge's deviation from OCCT's Value")
    _common_options(plot)


def _trim_command(commands: Any) -> None:
    trim = commands.add_parser(
        "trim",
        help="write the exact piece of one edge of a STEP file, from A to B (native parameters, or --by ...)",
        description=_wrapped(
            "Write the exact piece of edge N (0-based, in the order polarcad edges lists the file) from position A "
            "to position B (A after B: the reversed piece) to a lossless STEP file, in the source's unit."
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    trim.add_argument("input", metavar="IN.step")
    trim.add_argument("--edge", type=int, required=True, metavar="N", help="the edge, 0-based in file order")
    _piece_options(trim, required=True, default_by="parameter")
    trim.add_argument("-o", "--output", required=True, metavar="OUT.step", help="the STEP file written (a file: '-' is refused)")
    _step_options(trim)


def _bezierize_command(commands: Any) -> None:
    bezierize = commands.add_parser(
        "bezierize",
        help="write every curve edge of a STEP file as its exact Bezier pieces",
        description="Write the model of IN.step to a lossless STEP file with every curve edge replaced by its exact "
        "Bezier pieces (cut at the knots, joins bitwise equal, consecutive pieces sharing one vertex): the same solids, "
        "shells and faces. A solid or face that would not stay valid (BRepCheck) is written as it was, with its edges' "
        "pieces next to it as a wireframe. The line printed says what was kept and what replaced.",
    )
    bezierize.add_argument("input", metavar="IN.step")
    bezierize.add_argument("-o", "--output", required=True, metavar="OUT.step", help="the STEP file written (a file: '-' is refused)")
    _step_options(bezierize)


def _edges_command(commands: Any) -> None:
    edges = commands.add_parser(
        "edges",
        help="list the curve edges of a STEP file: number, kind, degree, native range, length, orientation",
        description="List every curve edge of a STEP file in the order polarcad reads it (the N of --edge N in trim "
        "and plot): kind (a one-span B-spline is a Bezier curve), degree, rational, the native parameter range, the "
        "certified arc length in the file's unit, the orientation in its shape, and the curve's points at the range's ends.",
    )
    edges.add_argument("input", metavar="IN.step")
    edges.add_argument("--json", action="store_true", help="print the listing as JSON instead of a table")
    _step_options(edges)


_VALIDATE_TEXT = """\
One STEP file (IN.step or IN.stp) without a corpus option: the file's report, as before.
Several paths, a folder (every *.step / *.stp below it, any case), a manifest (one path a
line, first tab-separated field; a header line, blank lines and # comments skipped), or any
corpus option: a corpus run. Each file is validated in an isolated process (a hard time limit
per file that kills the process, a memory cap, a crash recorded with its signal; the batch
always continues); one JSON record per file goes to --results as it finishes; a summary table
(files by status, findings by check, the slowest and the worst files) ends the run.

exit codes:
  0  no error found (one file), every file ok (a corpus; with --strict: no warning either)
  1  an error finding (with --strict: or a warning); in a corpus also a file that was not
     validated (unreadable, crashed, timed-out, out-of-memory)
  2  bad usage, or (one file) the file could not be read"""


def _count(text: str) -> int:
    """A --jobs/--workers value: a whole number of at least 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least 1, got {value}")
    return value


_SIZE = re.compile(r"(\d+(?:\.\d*)?|\.\d+)\s*([kmgt]?)(i?b?)", re.IGNORECASE)
_POWERS = {"": 0, "k": 1, "m": 2, "g": 3, "t": 4}


def memory_size(text: str) -> int | None:
    """A --memory value in bytes: ``4GiB``, ``512M``, ``1.5G``, ``2GB``, ``1000000``; ``none`` for no cap (None).

    K, M, G, T alone or with iB are powers of 1024 (``512M`` = ``512MiB``, as ``ulimit`` and Docker read them);
    with B alone, powers of 1000 (``2GB`` = 2e9 bytes); a bare number is bytes (the run checks the least cap).

    >>> memory_size("4GiB"), memory_size("512M"), memory_size("2GB"), memory_size("none")
    (4294967296, 536870912, 2000000000, None)
    >>> memory_size("lots")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: expected a memory size such as 4GiB, 512M, 2GB or none, got 'lots'
    """
    if text.strip().lower() == "none":
        return None
    match = _SIZE.fullmatch(text.strip())
    if match is None or match.group(3).lower() == "i" or (match.group(3).lower() == "ib" and not match.group(2)):
        raise argparse.ArgumentTypeError(f"expected a memory size such as 4GiB, 512M, 2GB or none, got {text!r}")
    number, prefix, suffix = match.groups()
    base = 1000 if suffix.lower() == "b" else 1024
    value = int(float(number) * base ** _POWERS[prefix.lower()])
    return value


def _path_pair(text: str) -> tuple[str, str]:
    """A --path-map value FROM=TO: a path prefix here and what it is on the cluster's workers."""
    source, equals, target = text.partition("=")
    if not equals or not source or not target:
        raise argparse.ArgumentTypeError(f"expected FROM=TO (a path prefix here = the same folder on the workers), got {text!r}")
    return source, target


def _corpus_options(parser: argparse.ArgumentParser) -> None:
    """The options of a corpus run (``polarcad validate PATH...``); any of them makes one STEP file a corpus of one."""
    corpus = parser.add_argument_group("corpus runs (several files, a folder or a manifest)")
    corpus.add_argument(
        "--jobs", type=_count, default=None, metavar="N", help="validate N files at once, each in its own process (default 1)"
    )
    corpus.add_argument("--results", default=None, metavar="FILE.jsonl", help="append one JSON record per file as it finishes")
    corpus.add_argument("--resume", action="store_true", help="skip the files --results already records with the same SHA-256")
    corpus.add_argument(
        "--scheduler", default=None, metavar="ADDRESS|local",
        help="run the files on a Dask cluster (tcp://host:8786), or 'local' for a LocalCluster (needs polarcad[dask])",
    )  # fmt: skip
    corpus.add_argument(
        "--workers", type=_count, default=None, metavar="N", help="with --scheduler local: the cluster's workers (default 2)"
    )
    corpus.add_argument(
        "--path-map", dest="path_map", type=_path_pair, action="append", default=None, metavar="FROM=TO",
        help="with --scheduler: a path prefix here and the same folder on the workers (repeatable); "
        "files the workers cannot read are sent as bytes",
    )  # fmt: skip
    corpus.add_argument(
        "--memory", type=memory_size, default=argparse.SUPPRESS, metavar="SIZE",
        help="cap each validating process's address space (RLIMIT_AS): 4GiB, 512M, 2GB, or none (default 4 GiB, at most "
        "the machine's memory / the processes; at least 256 MiB)",
    )  # fmt: skip
    corpus.add_argument("--html", default=None, metavar="FILE.html", help="also write the summary as a self-contained HTML page")


def _validate_command(commands: Any) -> None:
    validate = commands.add_parser(
        "validate",
        help="check the curves of a STEP file or a corpus of them (exit 0 no error, 1 errors, 2 unreadable or bad usage)",
        description=textwrap.fill(
            "Check every curve edge of a STEP file: kind, degree, rational, polarcad against OCCT's Geom "
            "values, NaN/inf and non-positive weights, degree > 25, vertex, C0 and G1 gaps, lossy REALs, the reader's "
            "messages. Each finding has a severity (error, warning, info).",
            width=100,
        )
        + "\n\n"
        + _VALIDATE_TEXT,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    validate.add_argument("inputs", nargs="+", metavar="PATH", help="IN.step, or several files, folders and manifests")
    validate.add_argument(
        "--json", metavar="FILE", help="also write the full report (a corpus: its summary) as JSON to FILE ('-': stdout only)"
    )
    validate.add_argument(
        "--tolerance",
        type=float,
        default=None,
        metavar="DISTANCE",
        help="largest acceptable vertex and C0 gap, in the file's unit (default: the uncertainty the file declares "
        "for its shapes' context; none declared: 1e-6 of the model size)",
    )
    validate.add_argument(
        "--angle",
        type=float,
        default=None,
        metavar="RADIANS",
        help="largest turn of a tangent join (default: derived per join from the round-off of its pieces)",
    )
    validate.add_argument("--strict", action="store_true", help="fail (exit 1) on warnings too")
    validate.add_argument("--select", default=None, metavar="CHECK[,CHECK]", help="report only these checks")
    validate.add_argument("--ignore", default=None, metavar="CHECK[,CHECK]", help="leave these checks out")
    _corpus_options(validate)
    _step_options(validate)


def build_parser() -> argparse.ArgumentParser:
    """The parser of the ``polarcad`` command: global options, then one of its seven sub-commands (``command``).

    >>> build_parser().parse_args(["validate", "in.step", "--json", "-"]).json
    '-'
    """
    parser = argparse.ArgumentParser(
        prog="polarcad",
        description="Exact control polygons of curve pieces through polar forms (blossoms).",
        formatter_class=argparse.RawDescriptionHelpFormatter,  # --version's line unwrapped
    )
    _common_options(parser, default=False)
    parser.add_argument("--version", action="version", version=version_text(), help="print the versions and exit")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    _demo_command(commands)
    _plot_command(commands)
    _trim_command(commands)
    _bezierize_command(commands)
    _edges_command(commands)
    _validate_command(commands)
    _common_options(add_verify_command(commands))
    return parser
