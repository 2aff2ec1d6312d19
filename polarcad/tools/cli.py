"""The ``polarcad`` command: parse, call the library, set the exit code.

Exit codes:

===  ====================================================================
0    success (``validate``: no error found)
1    ``validate`` found an error (or, with ``--strict``, a warning)
2    an error: a file that cannot be read or written, a bad argument
3    an internal error (a bug in polarcad: please report it with ``--debug``)
130  interrupted (Ctrl-C)
===  ====================================================================

Errors print one line on stderr, with the traceback before it only under ``--debug``
(the exit code is the same with or without it)
(accepted before the sub-command and after it, by every sub-command).
``polarcad --version`` prints polarcad's version and its packages' versions.

>>> main(["--help"])  # doctest: +ELLIPSIS
usage: polarcad ...
0
"""

from __future__ import annotations

import argparse
import re
import sys
import textwrap
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from polarcad.core.types import BY
from polarcad.errors import PolarcadError
from polarcad.occt import STEP_TIMEOUT
from polarcad.tools.progress import working

__all__ = ["main"]


def _demo(arguments: argparse.Namespace) -> int:
    from polarcad.examples.lecture import lecture_text
    from polarcad.tools.demo import build_model_files, run_demo

    if arguments.examples_only:
        sys.stdout.write(lecture_text())
        return 0
    if arguments.model is not None:  # one model's files (the demo runs this in the other stack's environment)
        build_model_files(arguments.model, Path(arguments.out), None if arguments.models is None else Path(arguments.models))
        return 0
    echo: Any = (lambda text: None) if arguments.quiet else print
    return run_demo(Path(arguments.out), None if arguments.models is None else Path(arguments.models), echo=echo)


def _plot(arguments: argparse.Namespace) -> int:
    from polarcad.tools.stepplot import plot_step

    with _step(arguments, f"plotting {Path(arguments.input).name} (OCCT)"):
        written = plot_step(
            arguments.input,
            arguments.output,
            arguments.edge,
            _piece(arguments),
            arguments.nli,
            arguments.deviation,
            by=arguments.by or "parameter",
            extrapolate=arguments.extrapolate,
        )
    _say(arguments, f"wrote {written}")
    return 0


def _piece(arguments: argparse.Namespace) -> tuple[Any, Any] | None:
    """``plot``'s piece (--from, --to), None without one; one of them alone is an error."""
    if (arguments.start is None) != (arguments.end is None):
        from polarcad.errors import InvalidParameterError

        raise InvalidParameterError("a piece needs both --from and --to, got only one of them")
    return None if arguments.start is None else (arguments.start, arguments.end)


def _trim(arguments: argparse.Namespace) -> int:
    from polarcad.tools.workflows import position_text, trim_step

    with _step(arguments, f"trimming edge {arguments.edge} of {Path(arguments.input).name} (OCCT)"):
        piece = trim_step(
            arguments.input,
            arguments.output,
            arguments.edge,
            arguments.start,
            arguments.end,
            by=arguments.by,
            timeout=arguments.timeout,
            extrapolate=arguments.extrapolate,
        )
    kind = "Bezier curve" if type(piece).__name__ == "BezierCurve" else "B-spline"
    rational = "rational" if piece.weights is not None else "polynomial"
    _say(
        arguments,
        f"wrote {arguments.output}: the exact piece of edge {arguments.edge} from {position_text(arguments.start)} "
        f"to {position_text(arguments.end)} (by {arguments.by}), "
        f"a {rational} degree-{piece.degree} {kind} with {len(piece.points)} control points",
    )
    return 0


def _bezierize(arguments: argparse.Namespace) -> int:
    from polarcad.tools.workflows import bezierize_step

    with _step(arguments, f"bezierizing {Path(arguments.input).name} (OCCT)"):
        result = bezierize_step(arguments.input, arguments.output, timeout=arguments.timeout)
    _say(arguments, f"wrote {arguments.output}: {result.summary}")
    return 0


def _edges(arguments: argparse.Namespace) -> int:
    from polarcad.tools.edges import list_edges
    from polarcad.tools.jsonio import dumps

    with _step(arguments, f"reading {Path(arguments.input).name} (OCCT)"):
        listing = list_edges(arguments.input, timeout=arguments.timeout)
    if arguments.json:
        sys.stdout.write(dumps(listing) + "\n")
    else:
        sys.stdout.write(listing.to_text() + "\n")
    return 0


def _validate(arguments: argparse.Namespace) -> int:
    from polarcad.tools.jsonio import dumps

    with working(f"validating {Path(arguments.input).name}", enabled=False, report=arguments.verbose):
        report = _validated(arguments)
    if arguments.json is not None:
        _write_json_report(arguments.json, dumps(report) + "\n")
    if arguments.json != "-":
        sys.stdout.write(report.to_text(quiet=arguments.quiet))
    return report.exit_code


def _validated(arguments: argparse.Namespace) -> Any:
    from polarcad.tools.validate import validate_step

    return validate_step(
        arguments.input,
        timeout=arguments.timeout,
        progress=not arguments.quiet,
        tolerance=arguments.tolerance,
        angle=arguments.angle,
        strict=arguments.strict,
        select=arguments.select,
        ignore=arguments.ignore,
    )


def _write_json_report(target: str, text: str) -> None:
    """The JSON report to stdout (``-``) or a file, a clear error when the file cannot be written."""
    if target == "-":
        sys.stdout.write(text)
        return
    try:
        Path(target).write_text(text)
    except OSError as error:
        from polarcad.errors import StepError

        raise StepError(f"cannot write the JSON report {target}: {error.strerror or error}") from None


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


_VALUE_OPTIONS = ("--from", "--to", "--nli")
_NEGATIVE_VALUE = re.compile(r"-(?:\d|\.\d|inf|nan)", re.IGNORECASE)


def _joined_values(argv: Sequence[str]) -> list[str]:
    """``--from -1e308`` as ``--from=-1e308``: argparse takes '-1e308' or '-1,2,3' for an option, not a value.

    >>> _joined_values(["trim", "x.step", "--from", "-1e308", "--to", "-1,2,3", "--", "--from", "-1"])
    ['trim', 'x.step', '--from=-1e308', '--to=-1,2,3', '--', '--from', '-1']
    """
    joined: list[str] = []
    tokens = list(argv)
    index = 0
    while index < len(tokens):
        token = tokens[index]
        if token == "--":
            return joined + tokens[index:]
        following = tokens[index + 1] if index + 1 < len(tokens) else ""
        if token in _VALUE_OPTIONS and _NEGATIVE_VALUE.match(following):
            joined.append(f"{token}={following}")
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
    loudness.add_argument(
        "-v", "--verbose", action="store_true", default=default, help="also print how long each step took (on stderr)"
    )


def _step(arguments: argparse.Namespace, description: str) -> Any:
    """The progress of one slow step, as the global options ask (``working`` of :mod:`polarcad.tools.progress`)."""
    return working(description, enabled=not arguments.quiet, report=arguments.verbose)


def _say(arguments: argparse.Namespace, text: str) -> None:
    """An informational line on stdout, unless ``--quiet``."""
    if not arguments.quiet:
        print(text)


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
    demo.set_defaults(run=_demo)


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
    plot.add_argument("-o", "--output", required=True, metavar="OUT.png|OUT.svg")
    plot.add_argument("--edge", type=int, default=None, metavar="N", help="the edge, 0-based in file order (default 0)")
    _piece_options(plot, required=False, default_by=None)
    plot.add_argument("--nli", type=float, default=None, metavar="T", help="draw the NLI triangle at parameter T")
    plot.add_argument("--deviation", action="store_true", help="plot every edge's deviation from OCCT's Value")
    _common_options(plot)
    plot.set_defaults(run=_plot)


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
    trim.add_argument("-o", "--output", required=True, metavar="OUT.step")
    _step_options(trim)
    trim.set_defaults(run=_trim)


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
    bezierize.add_argument("-o", "--output", required=True, metavar="OUT.step")
    _step_options(bezierize)
    bezierize.set_defaults(run=_bezierize)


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
    edges.set_defaults(run=_edges)


def _validate_command(commands: Any) -> None:
    validate = commands.add_parser(
        "validate",
        help="check the curves of a STEP file (exit 0 no error, 1 errors, 2 unreadable)",
        description="Check every curve edge of a STEP file: kind, degree, rational, polarcad against OCCT's Geom "
        "values, NaN/inf and non-positive weights, degree > 25, vertex, C0 and G1 gaps, lossy REALs, the reader's "
        "messages. Each finding has a severity (error, warning, info). Exit 0 without errors (with --strict: without "
        "errors and warnings), 1 otherwise, 2 could not read.",
    )
    validate.add_argument("input", metavar="IN.step")
    validate.add_argument(
        "--json", metavar="FILE", help="also write the full report as JSON to FILE ('-': stdout only)"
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
    _step_options(validate)
    validate.set_defaults(run=_validate)


def _parser() -> argparse.ArgumentParser:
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
    return parser

def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code (0, 1, 2, 3 or 130: see the module docstring).

    >>> main(["demo", "--examples-only"])  # doctest: +ELLIPSIS
    power form: degree 2
    ...
    0
    """
    parser = _parser()
    try:
        arguments = parser.parse_args(_joined_values(sys.argv[1:] if argv is None else argv))
        if arguments.quiet and arguments.verbose:  # one before the sub-command, the other after it
            parser.error("argument -v/--verbose: not allowed with argument -q/--quiet")
    except SystemExit as exit_:
        return int(exit_.code or 0)
    try:
        return arguments.run(arguments)
    except PolarcadError as error:
        return _failed(arguments, f"polarcad: error: {error}", 2)
    except KeyboardInterrupt:
        return _failed(arguments, "polarcad: interrupted", 130)
    except Exception as error:
        tail = "" if arguments.debug else " (run with --debug for the traceback)"
        return _failed(arguments, f"polarcad: internal error: {type(error).__name__}: {error}{tail}", 3)


def _failed(arguments: argparse.Namespace, line: str, code: int) -> int:
    """Report the exception being handled: one line on stderr (``--debug``: its traceback first); the same code either way."""
    if arguments.debug:
        traceback.print_exc()
    print(line, file=sys.stderr)
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
