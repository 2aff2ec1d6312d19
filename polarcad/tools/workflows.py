"""The STEP workflows behind the ``polarcad trim`` and ``polarcad bezierize`` commands.

Each reads a file with :mod:`polarcad.occt.step` (in its child process) and
writes a lossless STEP file of exact pieces.

>>> import tempfile, pathlib, polarcad
>>> with tempfile.TemporaryDirectory() as folder:
...     source = polarcad.export_step(polarcad.BezierCurve([[0.0], [4.0]]), pathlib.Path(folder) / "in.step")
...     trim_step(source, pathlib.Path(folder) / "out.step", 0, 0.5, 0.75).points[:, 0].tolist()
[2.0, 3.0]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from polarcad import errors
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import PolarcadError, StepError
from polarcad.occt import STEP_TIMEOUT

__all__ = ["trim_step", "position_text", "bezierize_step", "BezierizeResult"]


def trim_step(
    source: str | os.PathLike[str],
    target: str | os.PathLike[str],
    edge: int,
    start: Any,
    end: Any,
    *,
    by: str = "parameter",
    timeout: float = STEP_TIMEOUT,
    extrapolate: bool = False,
) -> BezierCurve | BSplineCurve:
    """Write the exact piece of edge ``edge`` of ``source`` from ``start`` to ``end`` to ``target`` (``polarcad trim``).

    ``edge`` numbers the curve edges as :func:`polarcad.import_step` and
    ``polarcad edges`` list them (from 0). ``start`` and ``end`` are
    positions in the convention ``by`` (:data:`polarcad.occt.positions.BY`),
    measured along the edge as the file lists it (the curve's direction):

    * ``parameter`` (the default): the native parameter of the edge's OCCT
      curve (an angle on a circle, the distance from the origin on a line
      written by OCCT, t in [0, 1] on a Bezier curve);
    * ``normalized``: 0 at the start of the edge's range, 1 at its end;
    * ``length``: the arc length from the edge's start, in the file's unit;
    * ``fraction``: the fraction of the edge's arc length;
    * ``point``: points on the edge (2 or 3 coordinates; a point is a point whatever ``by``).

    start > end (in the edge's direction) gives the reversed piece. The
    piece is :func:`polarcad.occt.step.read.read_trimmed_piece`'s: exact,
    polynomial or rational (a conic's arc is a rational B-spline). The output
    file holds the piece alone, written losslessly in the source's length
    unit (the numbers unchanged, the unit declared: every reader sees the
    piece at its size). A position outside the edge is an error naming the
    edge and its range in the convention's units (ends at most 4 ulps out
    are clamped); with ``extrapolate`` (``polarcad trim --extrapolate``) the
    edge's curve extends (by ``length`` or ``fraction`` only lines and
    circles, points never). A closed periodic edge (a whole circle) wraps.

    Returns
    -------
    BezierCurve or BSplineCurve
        The piece written.

    Raises
    ------
    StepError
        ``source`` cannot be read or ``target`` cannot be written.
    InvalidParameterError
        No such edge, an unknown ``by``, positions not finite, equal, not on
        the edge, or outside its range without ``extrapolate``: the message
        names the edge and the range; ``target`` is ``source`` (any spelling,
        link or hard link), refused before anything is written.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.workflows import trim_step
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]), pathlib.Path(folder) / "in.step")
    ...     piece = trim_step(source, pathlib.Path(folder) / "out.step", 0, 0.25, 0.75)
    ...     by_point = trim_step(source, pathlib.Path(folder) / "out.step", 0, (0.0, 0.0), (2.0, 1.0), by="point")
    >>> piece.points[:, :2].tolist(), by_point.points[:, :2].tolist()
    ([[1.0, 0.75], [2.0, 1.25], [3.0, 0.75]], [[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
    >>> type(piece).__name__
    'BezierCurve'
    """
    from polarcad.occt.output import refuse_same_file
    from polarcad.occt.step import export_step
    from polarcad.occt.step.read import read_trimmed_piece_with_unit

    refuse_same_file(target, [source], "the STEP file written")  # before anything is read or written
    pieces = read_trimmed_piece_with_unit(source, edge, start, end, by=by, timeout=timeout, extrapolate=extrapolate)
    export_step(pieces, target, unit=pieces.unit)  # the source's unit, the numbers unchanged: the piece keeps its size
    return pieces[0]


def position_text(value: Any) -> str:
    """A position as the command line takes it (every digit kept): a number, or a point's coordinates joined by commas.

    >>> position_text(0.25), position_text([1, -2.5, 0.0])
    ('0.25', '1.0,-2.5,0.0')
    """
    if isinstance(value, (list, tuple, np.ndarray)):
        return ",".join(repr(float(coordinate)) for coordinate in value)
    return repr(float(value))


@dataclass(frozen=True)
class BezierizeResult:
    """What :func:`bezierize_step` wrote: the shapes kept and the edges replaced.

    Attributes
    ----------
    solids, shells, faces : int
        Solids, shells and faces in the written model (rebuilt, or kept as they were).
    replaced_edges, pieces : int
        Curve edges replaced by exact Bezier pieces, and the number of pieces.
    unconverted_edges : int
        Edges of kinds polarcad does not convert (offset curves, ...), kept as they were.
    invalid : int
        Solids, shells or faces that ``BRepCheck_Analyzer`` refused once rebuilt:
        written as they were, with their edges' pieces next to them.
    wireframe_pieces : int
        The pieces written next to those parts.
    summary : str
        One line saying all this (what ``polarcad bezierize`` prints).

    Examples
    --------
    >>> BezierizeResult(1, 1, 6, 12, 12, 0, 0, 0, "1 solid ...").faces
    6
    """

    solids: int
    shells: int
    faces: int
    replaced_edges: int
    pieces: int
    unconverted_edges: int
    invalid: int
    wireframe_pieces: int
    summary: str


def _declared_uncertainty_mm(source: Path) -> float | None:
    """The source's declared length uncertainty in mm, as the validator chooses it (None when it declares none)."""
    from polarcad.tools.validate.context import context_tolerances, parse_instances

    try:
        text = source.read_bytes()
    except OSError as error:
        raise StepError(f"cannot read the STEP file {source}: {error.strerror or error}") from None
    contexts, declared = context_tolerances(parse_instances(text), 1.0)
    values = [context.value for context in contexts] or declared
    return max(values) if values else None


def _run_rebuild(source: Path, target: Path, timeout: float) -> dict[str, Any]:
    """``python -m polarcad.occt.rebuild`` in a child process with a time limit: its answer, or a clear error.

    The child is tied to this process (:func:`polarcad.occt.step.worker.tied_command`): it dies with it
    (SIGTERM, SIGKILL, SIGHUP of the command) and stops itself 1 s past ``timeout`` even when no parent is left.
    """
    from polarcad.occt.step import worker

    arguments = [os.fspath(source), os.fspath(target)]
    uncertainty = _declared_uncertainty_mm(source)
    if uncertainty is not None:  # the output declares its source's uncertainty: judged by the same tolerance
        arguments.append(repr(uncertainty))
    if not sys.executable:
        raise StepError(f"{source}: cannot run bezierize's child process: no Python executable (sys.executable is empty)")
    try:
        done = subprocess.run(
            worker.tied_command("polarcad.occt.rebuild", timeout, arguments),
            capture_output=True,
            timeout=timeout,
            env=worker.environment(),
        )
    except subprocess.TimeoutExpired:
        raise StepError(f"{source}: bezierize did not finish within {timeout} s (the child process was killed)") from None
    except OSError as error:  # the child cannot be started (a Python that is not executable, no memory, ...)
        raise StepError(f"{source}: cannot start bezierize's child process ({sys.executable}): {error}") from None
    lines = done.stdout.decode(errors="replace").strip().splitlines()
    if done.returncode != 0 or not lines:
        last = (done.stderr.decode(errors="replace").strip().splitlines() or ["no message"])[-1]
        raise StepError(f"{source}: the bezierize child process failed (exit status {done.returncode}): {last}")
    answer: dict[str, Any] = json.loads(lines[-1])
    if answer["status"] != "ok":
        kind = getattr(errors, answer["class"], StepError)
        raise (kind if isinstance(kind, type) and issubclass(kind, PolarcadError) else StepError)(answer["message"])
    return dict(answer["data"])


def bezierize_step(
    source: str | os.PathLike[str], target: str | os.PathLike[str], *, timeout: float = STEP_TIMEOUT
) -> BezierizeResult:
    """Write the model of ``source`` to ``target`` with every curve edge replaced by its exact Bezier pieces.

    The model is kept: the same solids, shells and faces (and loose edges),
    each curve edge replaced by the chain of its exact Bezier pieces (its curve
    on its range cut at the knots, :func:`polarcad.occt.edges.bezier_pieces`;
    joins bitwise equal). Consecutive pieces of one edge share ONE vertex
    (one ``TopoDS_Vertex``; one ``VERTEX_POINT`` in the file wherever the edge
    bounds a face), and the chain ends at the original edge's vertices, so the
    faces still close. Each piece's curve on its faces follows the original's
    exactly where the piece is an affine reparametrization of it (lines,
    Bezier curves, B-splines) or lies on a plane; for circles and ellipses on
    other surfaces it is interpolated, within the edge's tolerance
    (:mod:`polarcad.occt.rebuild`).

    Each solid, shell or free face is kept rebuilt only if ``BRepCheck_Analyzer``
    finds it valid; otherwise it is written as it was, losslessly, with its
    edges' Bezier pieces next to it as a wireframe -- never silently as loose
    edges. The result says what was kept and what replaced. The work runs in a
    child process (``python -m polarcad.occt.rebuild``) killed after ``timeout``
    seconds: a crash or hang in OCCT is a clear error.

    Loose edges (a wireframe file) are written as OCCT's STEP writer writes
    curves without faces, a ``GEOMETRIC_CURVE_SET``: it has no vertices, so
    the join of two pieces is written as each piece's end point (bitwise equal).
    The output declares the source's length uncertainty (the one
    :func:`polarcad.tools.validate.validate_step` judges the source by), in
    the output's unit, so that both are judged by the same tolerance.

    Returns
    -------
    BezierizeResult
        The counts and a one-line summary.

    Raises
    ------
    StepError
        ``source`` cannot be read or holds no curve edge, holds tokens ISO 10303-21
        does not allow or geometric entities OCCT's reader skipped (as
        :func:`polarcad.import_step` refuses them: the output would silently lack
        curves), ``target`` cannot be written, or the child process crashed or ran
        out of time.
    InvalidParameterError
        ``target`` is ``source`` (any spelling, link or hard link), refused before anything is written.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.workflows import bezierize_step
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(spline, pathlib.Path(folder) / "in.step")
    ...     bezierize_step(source, pathlib.Path(folder) / "out.step").summary
    '0 solids, 0 shells, 0 faces kept; 1 edge replaced by 2 exact Bezier pieces'
    """
    from polarcad.occt.output import refuse_same_file
    from polarcad.occt.step.read import _check_step_file, _check_timeout, _read_whole

    path = _check_step_file(source)
    refuse_same_file(target, [path], "the STEP file written")  # before anything is read or written
    seconds = _check_timeout(timeout)
    _read_whole(path, {"samples": False, "entities": False}, seconds)  # invalid tokens, skipped entities: refused
    return BezierizeResult(**_run_rebuild(path, Path(os.fspath(target)), seconds))
