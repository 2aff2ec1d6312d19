"""The ``polarcad`` command: parse, call the library, set the exit code.

Exit codes:

===  ====================================================================
0    success (``validate``: no error found; a corpus: every file ok;
     ``verify``: certified)
1    ``validate`` found an error (or, with ``--strict``, a warning); a
     corpus run also when a file was not validated (unreadable, crashed,
     timed-out, out-of-memory: the run goes on and records it);
     ``verify``: not certified (the certificate says what differs)
2    an error: a file that cannot be read or written, a bad argument
     (also ``--resume`` without ``--results``, a missing path given to a
     corpus run, contradictory corpus options)
3    an internal error (a bug in polarcad: please report it with ``--debug``)
129  ended by SIGHUP (128 + the signal's number)
130  interrupted (Ctrl-C), also during start-up (OCP's import)
143  ended by SIGTERM
===  ====================================================================

A signal ends the command through the code running (:mod:`polarcad.tools.signals`): temporary files,
folders and child processes are removed on the way out. Outputs (``-o``, ``--json``) are written whole or
not at all (:mod:`polarcad.occt.output`) and checked before any work: an output that is the input file,
a FIFO, a device, a socket or a folder is refused (exit 2), a symbolic link is followed (the file it
points to is replaced), ``-o -`` is refused (STEP files and pictures are written to files only; only
``validate --json -`` and ``verify --json -`` write to stdout, the JSON report or certificate).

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
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from polarcad.errors import PolarcadError
from polarcad.occt.output import refuse_same_file, writable_target, write_atomically
from polarcad.tools.cliargs import build_parser, joined_values
from polarcad.tools.progress import working
from polarcad.tools.signals import Caught, Terminated, interrupted_by, signals_as_exceptions
from polarcad.tools.verify import run_verify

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

    if _corpus_run(arguments):
        return _validate_corpus(arguments)
    arguments.input = arguments.inputs[0]
    with working(f"validating {Path(arguments.input).name}", enabled=False, report=arguments.verbose):
        report = _validated(arguments)
    if arguments.json is not None:
        _write_json_report(arguments.json, dumps(report) + "\n")
    if arguments.json != "-":
        sys.stdout.write(report.to_text(quiet=arguments.quiet))
    return report.exit_code


_CORPUS_OPTIONS = ("jobs", "results", "scheduler", "workers", "path_map", "html")


def _corpus_run(arguments: argparse.Namespace) -> bool:
    """Whether ``validate`` runs a corpus: several paths, one that is no STEP file's name or a folder, a corpus option."""
    from polarcad.tools.corpus.paths import is_step_name

    given = any(getattr(arguments, name) is not None for name in _CORPUS_OPTIONS) or hasattr(arguments, "memory")
    if len(arguments.inputs) > 1 or arguments.resume or given:
        return True
    only = arguments.inputs[0]
    return not is_step_name(only) or Path(only).is_dir()


def _validate_corpus(arguments: argparse.Namespace) -> int:
    """A corpus run: records streamed to --results, the summary on stdout (and --html, --json), the corpus's exit code."""
    from polarcad.tools.corpus import validate_corpus
    from polarcad.tools.corpus.summary import summarize
    from polarcad.tools.jsonio import dumps

    _check_corpus_options(arguments)
    with working("validating the corpus", enabled=False, report=arguments.verbose):  # the bar is validate_corpus's
        records = list(validate_corpus(arguments.inputs, **_corpus_keywords(arguments)))
    if arguments.resume:
        records = _with_recorded(arguments, records)
    summary = summarize(records)
    if arguments.html is not None:
        write_atomically(arguments.html, summary.to_html(), "the HTML summary (--html)")
    if arguments.json is not None:
        _write_json_report(arguments.json, dumps(summary.to_dict()) + "\n")
    if arguments.json != "-":
        sys.stdout.write(summary.to_text(quiet=arguments.quiet))
    return summary.exit_code(strict=arguments.strict)


def _check_corpus_options(arguments: argparse.Namespace) -> None:
    """Refuse corpus options that do not go together, by name, before any work."""
    from polarcad.errors import InvalidParameterError

    problems = [
        (arguments.resume and arguments.results is None, "--resume needs --results FILE.jsonl (the records to resume from)"),
        (arguments.workers is not None and arguments.scheduler != "local", "--workers N needs --scheduler local (a cluster "
         "started here; an existing cluster has the workers it has)"),
        (arguments.path_map is not None and arguments.scheduler is None, "--path-map needs --scheduler (a Dask cluster's "
         "workers; the local processes read the paths given)"),
        (arguments.jobs is not None and arguments.scheduler is not None, "--jobs N and --scheduler do not go together (on a "
         "cluster its workers run the files: --workers N with --scheduler local)"),
    ]  # fmt: skip
    for failed, message in problems:
        if failed:
            raise InvalidParameterError(f"expected options that go together: {message}")
    for target, what in ((arguments.results, "the results (--results)"), (arguments.html, "the HTML summary (--html)")):
        if target is not None:
            refuse_same_file(target, arguments.inputs, what)
            writable_target(target, what)


def _corpus_keywords(arguments: argparse.Namespace) -> dict[str, Any]:
    """validate_corpus's keywords from the command's options (--memory only when given: polarcad's default else)."""
    keywords: dict[str, Any] = {
        "jobs": arguments.jobs or 1,
        "results": arguments.results,
        "resume": arguments.resume,
        "scheduler": arguments.scheduler,
        "workers": arguments.workers or 2,
        "path_map": None if arguments.path_map is None else dict(arguments.path_map),
        "progress": not arguments.quiet,
        "timeout": arguments.timeout,
        "tolerance": arguments.tolerance,
        "angle": arguments.angle,
        "strict": arguments.strict,
        "select": arguments.select,
        "ignore": arguments.ignore,
    }
    if hasattr(arguments, "memory"):  # given (none: no cap); else polarcad's default
        keywords["memory"] = arguments.memory
    return keywords


def _with_recorded(arguments: argparse.Namespace, records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """With --resume: this run's records and those --results holds for the files it skipped (the whole corpus)."""
    from polarcad.tools.corpus.paths import expand_paths
    from polarcad.tools.corpus.records import recorded
    from polarcad.tools.corpus.tasks import file_digest

    fresh = {record["path"] for record in records}
    earlier = recorded(arguments.results)
    for path in expand_paths(arguments.inputs):
        if str(path) in fresh:
            continue
        try:
            digest = file_digest(path)[1]
        except OSError:  # a manifest's missing entry: recorded unreadable, without a digest
            digest = ""
        if (str(path), digest) in earlier:
            records.append(earlier[(str(path), digest)])
    return records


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
    """The JSON report to stdout (``-``) or a file (whole or not at all), a clear error when it cannot be written."""
    if target == "-":
        sys.stdout.write(text)
        return
    write_atomically(target, text, "the JSON report (--json)")


_OUTPUTS = {
    "trim": ("output", "the STEP file (-o)"),
    "bezierize": ("output", "the STEP file (-o)"),
    "plot": ("output", "the plot (-o)"),
    "validate": ("json", "the JSON report (--json)"),
}


def _check_output(arguments: argparse.Namespace) -> None:
    """Refuse a command's output before any work: ``-o -``, the input file itself, a FIFO, device or folder."""
    name, what = _OUTPUTS.get(arguments.command, (None, ""))
    output = None if name is None else getattr(arguments, name)
    if output is None or (output == "-" and name == "json"):
        return
    if output == "-":
        from polarcad.errors import InvalidParameterError

        raise InvalidParameterError(
            f"expected {what} to be a file, got '-' (stdout): polarcad {arguments.command} writes files only (a file named '-' is ./-)"
        )
    refuse_same_file(output, getattr(arguments, "inputs", None) or [arguments.input], what)
    writable_target(output, what)


def _step(arguments: argparse.Namespace, description: str) -> Any:
    """The progress of one slow step, as the global options ask (``working`` of :mod:`polarcad.tools.progress`)."""
    return working(description, enabled=not arguments.quiet, report=arguments.verbose)


def _say(arguments: argparse.Namespace, text: str) -> None:
    """An informational line on stdout, unless ``--quiet``."""
    if not arguments.quiet:
        print(text)


_RUNS = {"demo": _demo, "plot": _plot, "trim": _trim, "bezierize": _bezierize, "edges": _edges, "validate": _validate, "verify": run_verify}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code (0, 1, 2, 3 or 130: see the module docstring).

    >>> main(["demo", "--examples-only"])  # doctest: +ELLIPSIS
    power form: degree 2
    ...
    0
    """
    parser = build_parser()
    try:
        arguments = parser.parse_args(joined_values(sys.argv[1:] if argv is None else argv, parser))
        if arguments.quiet and arguments.verbose:  # one before the sub-command, the other after it
            parser.error("argument -v/--verbose: not allowed with argument -q/--quiet")
    except SystemExit as exit_:
        return int(exit_.code or 0)
    with signals_as_exceptions() as caught:
        try:
            _check_output(arguments)
            return int(_RUNS[arguments.command](arguments))
        except Terminated as ended:
            return _failed(arguments, f"polarcad: terminated by {ended.name}", 128 + ended.number)
        except KeyboardInterrupt:
            return _failed(arguments, "polarcad: interrupted", 130)
        except Exception as error:
            return _failed(arguments, *_error_line(arguments, error, caught))


def _error_line(arguments: argparse.Namespace, error: Exception, caught: Caught) -> tuple[str, int]:
    """The line and exit code of an error: 2 for a PolarcadError, 3 for a bug, the signal's for an interrupted one.

    An error a signal caused (pybind11's ``ImportError('initialization failed')`` around a ``KeyboardInterrupt``
    during OCP's import, then reported as a missing OCP) is the signal's: 130 after Ctrl-C, not 2.
    """
    if caught.exit_code is not None or interrupted_by(error):
        if caught.number in (None, 2):
            return "polarcad: interrupted", 130
        return f"polarcad: terminated by {caught.signal_name}", caught.exit_code or 130
    if isinstance(error, PolarcadError):
        return f"polarcad: error: {error}", 2
    tail = "" if arguments.debug else " (run with --debug for the traceback)"
    return f"polarcad: internal error: {type(error).__name__}: {error}{tail}", 3


def _failed(arguments: argparse.Namespace, line: str, code: int) -> int:
    """Report the exception being handled: one line on stderr (``--debug``: its traceback first); the same code either way."""
    if arguments.debug:
        traceback.print_exc()
    print(line, file=sys.stderr)
    return code


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
