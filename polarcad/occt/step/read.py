"""The STEP reader's parent side: file checks, the reader process with a time limit, curves from its records.

:func:`import_step` reads the file in the reader's worker process
(``python -P -m polarcad.occt.step.child``, this Python, kept across calls,
each call with its own time limit; see :mod:`polarcad.occt.step.worker` and
:mod:`polarcad.occt.step.child`): OCCT's reader runs there, and a file that
makes it crash, hang or fail costs the caller a clear
:class:`~polarcad.StepError`, never the process (the worker is replaced).
:func:`~polarcad.occt.step.worker.close_reader` stops the worker,
:func:`~polarcad.occt.step.worker.keep_reader` turns its reuse off. The worker sends back plain
data (:mod:`polarcad.occt.step.records`: lists of floats, ints, strings,
pickled): poles, weights, knots and ranges; the parent builds the curves.
Coordinates are the file's own numbers in the file's own length unit (the
reader's system unit is set to the file's, so nothing is rescaled) when
polarcad can write that unit back, else millimetres; :class:`StepCurves`
says which (see :func:`import_step`).
Degenerated edges (a point in 3D, e.g. a cone's apex) have no curve and are
left out; the edges are numbered in the order of the list.

The worker runs with the parent's ``sys.path`` as its ``PYTHONPATH`` (and
``-P``: the working folder is not prepended), so it imports the very polarcad
and OCP the parent runs, installed or not.

>>> read_step_records("/no/such/file.step")
Traceback (most recent call last):
...
polarcad.errors.StepError: no STEP file at /no/such/file.step: the file does not exist
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from polarcad import errors
from polarcad.core._checks import as_parameter
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError
from polarcad.occt import STEP_TIMEOUT
from polarcad.occt.step import worker
from polarcad.occt.step.checks import MAX_TIMEOUT, _check_step_file, _check_timeout, _check_tokens, _refuse_skipped
from polarcad.occt.step.records import LENGTH_UNITS, ChildResult, CurveData, Position, Request, StepRecords
from polarcad.occt.step.surface_data import Unconverted, file_surfaces

__all__ = [
    "DEFAULT_TIMEOUT",
    "MAX_TIMEOUT",  # polarcad.occt.step.checks's
    "StepCurves",
    "read_step_records",
    "read_trimmed_piece",
    "read_trimmed_piece_with_unit",
    "read_trimmed_edge",
    "TrimmedEdge",
    "curve_from_record",
    "import_step",
]

Curve = BezierCurve | BSplineCurve

DEFAULT_TIMEOUT = STEP_TIMEOUT
"""Seconds the child process may take to read a file before it is stopped (:data:`polarcad.occt.STEP_TIMEOUT`)."""

def _read_whole(target: Path, request: Request, timeout: Any) -> StepRecords:
    """The records of a file whose every token is valid and whose every geometric entity OCCT read; else StepError."""
    seconds = _check_timeout(timeout)
    text = _check_tokens(target)
    records = _run_child(target, request, seconds)
    _refuse_skipped(target, text, records)
    return records


# --------------------------------------------------------------------------------------------- the child process


def _error_class(name: str) -> type[PolarcadError]:
    kind = getattr(errors, name, None)
    if isinstance(kind, type) and issubclass(kind, PolarcadError):
        return kind
    return StepError


_environment = worker.environment  # the worker's environment: this process's, with its sys.path as PYTHONPATH


def _run_child(path: Path, request: Request, timeout: float) -> StepRecords:
    """Read ``path`` in the reader's worker process with a time limit; its data, or a clear error naming ``path``.

    The worker (:mod:`polarcad.occt.step.worker`) is kept across calls; a crash
    or a time-out ends it (a clear StepError), and the next call starts another.
    """
    seconds = _check_timeout(timeout)
    result: ChildResult = worker.ask(path, ("read", str(path), request), seconds)
    if result["status"] == "ok":
        return result["data"]
    raise _error_class(result["class"])(f"{path}: {result['message']}")


# --------------------------------------------------------------------------------------------- records and curves


def read_step_records(
    path: str | os.PathLike[str],
    *,
    samples: bool = False,
    entities: bool = False,
    timeout: float = DEFAULT_TIMEOUT,
) -> StepRecords:
    """What OCCT reads from a STEP file, as plain data: one record per curve edge, in order.

    Each edge record (:class:`~polarcad.occt.step.records.EdgeRecord`) holds the OCCT curve kind (``type``),
    the edge's range, the untrimmed curve's raw poles, weights, knots and multiplicities as OCCT
    holds them (NaN included: nothing is checked), polarcad's exact piece on
    the range (``curve``: kind, points, weights, knots) or the error that
    refused it (``error``: class name and message), both vertices (index,
    point, tolerance), the curve's ``Geom_Curve::Value`` and derivative
    (``D1``) at both ends and, with ``samples``, (polarcad parameter, native
    parameter, Geom value, Geom derivative) at sample points. ``entities`` adds every B-spline curve
    entity of the file as parsed (before any transfer: OCCT drops curves it
    cannot hold, e.g. with a negative weight), and every B-spline surface entity (``surface_entities``).
    ``faces`` holds one record per face (:class:`~polarcad.occt.step.records.FaceRecord`: its surface
    bit for bit, and with ``samples`` its boundary edges against it; :mod:`polarcad.occt.step.surfaces`). ``messages`` lists what OCCT's
    reader reported (model entity number, stage, fails, warnings). The data is
    what OCCT read, judged by nothing: unlike :func:`import_step`, a file with
    invalid tokens or skipped entities is read as OCCT reads it (the validator
    reports them).

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    samples, entities : bool
        Add the probes at sample points; add the parsed B-spline entities.
    timeout : float
        Seconds the reader may take before it is stopped.

    Returns
    -------
    StepRecords
        See :mod:`polarcad.occt.step.records`.

    Raises
    ------
    StepError
        Missing, empty, not ISO 10303-21, truncated, unparsable, or the reader
        crashed or took longer than ``timeout`` seconds.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.occt.step import read_step_records
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]]), pathlib.Path(folder) / "a.step")
    ...     records = read_step_records(path)
    >>> [(edge["type"], edge["range"]) for edge in records["edges"]]
    [('Geom_BSplineCurve', [0.0, 1.0])]
    """
    target = _check_step_file(path)
    return _run_child(target, {"samples": bool(samples), "entities": bool(entities)}, timeout)


def _position(value: Any, what: str) -> Position:
    """A trim request's position: a finite float, or a point as a list of 2 or 3 finite floats."""
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)) or np.ndim(value) == 0:
        return float(as_parameter(value.item() if isinstance(value, np.ndarray) else value, False, what))
    point = [float(as_parameter(coordinate, False, f"{what}'s coordinate")) for coordinate in np.asarray(value, dtype=object).ravel()]
    if np.ndim(value) != 1 or not 2 <= len(point) <= 3:
        raise InvalidParameterError(f"{what} as a point has 2 or 3 coordinates, got shape {np.shape(value)}")
    return point


def _trim_request(edge: Any, start: Any, end: Any, by: Any, extrapolate: bool) -> Request:
    """The child's request for edge ``edge``'s piece from ``start`` to ``end``, checked before the child sees it."""
    from polarcad.occt.positions import BY  # here, not at the top: importing this module needs no OCP

    if isinstance(edge, bool) or not isinstance(edge, (int, np.integer)) or edge < 0:
        raise InvalidParameterError(f"the edge number must be an integer >= 0, got {edge!r}")
    if by not in BY:
        raise InvalidParameterError(f"expected by among {', '.join(map(repr, BY))}, got {by!r}")
    first, last = _position(start, "the piece's start"), _position(end, "the piece's end")
    if first == last:
        raise InvalidParameterError(f"a piece needs a non-empty interval (start != end), got start = end = {first}")
    return {"samples": False, "entities": False, "trim": (int(edge), first, last), "by": str(by), "extrapolate": bool(extrapolate)}


class TrimmedEdge(NamedTuple):
    """An edge of a STEP file and its piece, as :func:`read_trimmed_edge` reads them in one pass of the reader."""

    curve: Curve
    """The edge's curve on its range, as :func:`import_step` lists it."""
    piece: Curve
    """The exact piece asked for: what ``polarcad trim`` writes."""
    unit: str
    """The :data:`~polarcad.occt.step.records.LENGTH_UNITS` name of both curves' numbers."""


def read_trimmed_edge(
    path: str | os.PathLike[str],
    edge: int,
    start: Any,
    end: Any,
    *,
    by: str = "parameter",
    timeout: float = DEFAULT_TIMEOUT,
    extrapolate: bool = False,
) -> TrimmedEdge:
    """Edge ``edge`` of a STEP file and its exact piece from ``start`` to ``end``, read in one pass.

    The piece is :func:`read_trimmed_piece`'s (the same request to the
    reader's child); the curve is the edge's, as :func:`import_step` gives it.
    ``polarcad plot --from/--to`` draws these two: the piece that
    ``polarcad trim`` with the same options writes.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [4.0]]), pathlib.Path(folder) / "a.step")
    ...     found = read_trimmed_edge(path, 0, 0.25, 0.5, by="fraction")
    >>> found.curve.points[:, 0].tolist(), found.piece.points[:, 0].tolist(), found.unit
    ([0.0, 4.0], [1.0, 2.0], 'mm')
    """
    request = _trim_request(edge, start, end, by, extrapolate)
    target = _check_step_file(path)
    data = _read_whole(target, request, timeout)
    record = data["edges"][int(edge)]
    if record["curve"] is None:  # pragma: no cover - the child's trim refused such an edge already
        name, message = record["error"] or ("StepError", "no curve")
        raise _error_class(name)(f"{target}: edge {edge} ({record['type']}) is not a polarcad curve: {message}")
    return TrimmedEdge(curve_from_record(record["curve"]), curve_from_record(data["trim"]), _unit_of(data))


def read_trimmed_piece(
    path: str | os.PathLike[str],
    edge: int,
    start: Any,
    end: Any,
    *,
    by: str = "parameter",
    timeout: float = DEFAULT_TIMEOUT,
    extrapolate: bool = False,
) -> Curve:
    """The exact piece of edge ``edge`` of a STEP file from ``start`` to ``end``: what ``polarcad trim`` writes.

    ``edge`` numbers the curve edges as :func:`import_step` lists them (from
    0). ``start`` and ``end`` are positions in the convention ``by``
    (:data:`polarcad.occt.positions.BY`: ``parameter`` the edge curve's
    native parameter, ``normalized`` 0..1 over its range, ``length`` the arc
    length from its start, ``fraction`` the fraction of its arc length,
    ``point`` a point on it), measured along the edge as :func:`import_step`
    and ``polarcad edges`` list it (the curve's direction, whatever the
    edge's orientation in its shape); a point (2 or 3 numbers) is a point
    whatever ``by``. start > end (in the edge's direction) gives the
    reversed piece. The child converts them with
    :func:`polarcad.occt.positions.native_parameters` (``oriented=False``)
    and cuts with :func:`polarcad.occt.edges.trim_edge` (``keep_kind=False``):
    the piece is polynomial or rational (a conic's arc is a rational
    B-spline), exact; a B-spline of one span on [0, 1] (STEP's Bezier curve)
    is cut by its polar form, a Bezier piece.

    A position outside the edge is an error naming the edge and the range in
    the convention's units (ends at most 4 ulps outside are clamped, as
    :func:`polarcad.occt.convert.clamp_to_domain` does), unless
    ``extrapolate``: the edge's curve extends (a B-spline's first or last
    span's polynomial, a Bezier curve's polynomial, a line, a conic; by
    ``length`` or ``fraction`` only lines and circles, points never: see
    :func:`polarcad.occt.positions.native_parameters`). Closed periodic
    edges (a whole circle) wrap.

    Raises
    ------
    StepError
        The file cannot be read (see :func:`read_step_records`), holds tokens
        ISO 10303-21 does not allow or geometric entities OCCT's reader skipped
        (see :func:`import_step`).
    InvalidParameterError
        No such edge, an unknown ``by``, positions not finite, equal, not on
        the edge, or outside its range without ``extrapolate``.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [4.0]]), pathlib.Path(folder) / "a.step")
    ...     read_trimmed_piece(path, 0, 0.25, 0.5).points[:, 0].tolist()
    [1.0, 2.0]
    """
    return read_trimmed_piece_with_unit(path, edge, start, end, by=by, timeout=timeout, extrapolate=extrapolate)[0]


def read_trimmed_piece_with_unit(
    path: str | os.PathLike[str],
    edge: int,
    start: Any,
    end: Any,
    *,
    by: str = "parameter",
    timeout: float = DEFAULT_TIMEOUT,
    extrapolate: bool = False,
) -> StepCurves:
    """:func:`read_trimmed_piece` as a :class:`StepCurves` of one curve: the piece and the unit of its numbers.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [4.0]]), pathlib.Path(folder) / "a.step", unit="cm")
    ...     pieces = read_trimmed_piece_with_unit(path, 0, 0.25, 0.5)
    >>> pieces[0].points[:, 0].tolist(), pieces.unit, pieces.millimetres_per_unit
    ([1.0, 2.0], 'cm', 10.0)
    """
    found = read_trimmed_edge(path, edge, start, end, by=by, timeout=timeout, extrapolate=extrapolate)
    return StepCurves([found.piece], unit=found.unit)


def curve_from_record(data: CurveData) -> Curve:
    """The polarcad curve of a record's ``curve`` data; one B-spline span on [0, 1] (STEP's Bezier) is a BezierCurve.

    >>> curve_from_record({"kind": "bspline", "points": [[0.0], [1.0]], "weights": None, "knots": [0.0, 0.0, 1.0, 1.0]})
    BezierCurve(degree=1, dim=1, polynomial, float64, points=[[0.0], [1.0]])
    """
    knots = data["knots"]
    # the record's floats as float64 arrays: the constructors' fast path for floats, the same numbers bit for bit
    points = np.array(data["points"], dtype=np.float64)
    weights = None if data["weights"] is None else np.array(data["weights"], dtype=np.float64)
    if data["kind"] == "bezier" or knots is None:
        return BezierCurve(points, weights)
    degree = len(knots) - len(points) - 1
    if knots == [0.0] * (degree + 1) + [1.0] * (degree + 1):
        return BezierCurve(points, weights)
    return BSplineCurve(points, np.array(knots, dtype=np.float64), weights)


class StepCurves(list[Curve]):
    """The curves of a STEP file (a ``list``), with the length unit their numbers are in.

    Every existing use of a list holds (indexing, ``len``, unpacking,
    iteration, ``==`` against a list); a slice or a copy is a plain list.

    Parameters
    ----------
    curves : iterable of BezierCurve or BSplineCurve
        The curves.
    unit : str
        A :data:`~polarcad.occt.step.records.LENGTH_UNITS` name (``"mm"``,
        ``"cm"``, ``"m"``, ``"inch"``, ...): the unit of every coordinate.
    surfaces, unconverted : iterable, optional
        The file's surfaces and the faces left out (:func:`import_step`).

    Attributes
    ----------
    unit : str
        The unit's name.
    millimetres_per_unit : float
        Millimetres per unit: multiply a coordinate by it for millimetres.
    surfaces : tuple
        The B-spline and Bezier surfaces of the file's faces (BezierSurface or BSplineSurface), in the unit.
    unconverted : tuple of Unconverted
        The faces whose surface is not among ``surfaces`` (face number, OCCT type, why).

    Examples
    --------
    >>> import polarcad
    >>> curves = StepCurves([polarcad.BezierCurve([[0.0], [1.0]])], unit="inch")
    >>> len(curves), curves.unit, curves.millimetres_per_unit, isinstance(curves, list)
    (1, 'inch', 25.4, True)
    """

    unit: str
    millimetres_per_unit: float
    surfaces: tuple[Any, ...]
    unconverted: tuple[Unconverted, ...]

    def __init__(self, curves: Any = (), *, unit: str = "mm", surfaces: Any = (), unconverted: Any = ()) -> None:
        if unit not in LENGTH_UNITS:
            raise InvalidParameterError(f"expected a length unit among {', '.join(LENGTH_UNITS)}, got {unit!r}")
        super().__init__(curves)
        self.unit = unit
        self.millimetres_per_unit = LENGTH_UNITS[unit][1]
        self.surfaces, self.unconverted = tuple(surfaces), tuple(unconverted)


def _unit_of(records: StepRecords) -> str:
    """The unit of the records' numbers (records from a child without the field are in millimetres)."""
    return records.get("unit", "mm")


def _curves(path: Path, records: StepRecords) -> StepCurves:
    curves = []
    for index, record in enumerate(records["edges"]):
        if record["curve"] is None:
            name, message = record["error"] or ("StepError", "no curve")
            raise _error_class(name)(f"{path}: edge {index} ({record['type']}) is not a polarcad curve: {message}")
        curves.append(curve_from_record(record["curve"]))
    surfaces, unconverted = file_surfaces(records)
    return StepCurves(curves, unit=_unit_of(records), surfaces=surfaces, unconverted=unconverted)


def import_step(path: str | os.PathLike[str], *, timeout: float = DEFAULT_TIMEOUT) -> StepCurves:
    """The polarcad curve of every edge of a STEP file, in order, each exactly on its edge's range.

    Each curve is :func:`polarcad.occt.convert.from_occt` of the edge OCCT's
    reader builds (the exact piece over the edge's range: a B-spline's
    ``trim``, a conic's rational B-spline); an edge over its B-spline's
    whole domain gives that B-spline bit for bit, and a B-spline of one span
    on [0, 1] -- how STEP stores a Bezier curve -- gives a
    :class:`~polarcad.BezierCurve`. Order: the file's roots in order, each
    root's edges in OCCT's exploration order, each edge once; degenerated
    edges (no curve) are left out. The file is read in a child process (see
    the module docstring).

    Units: coordinates are the file's own numbers, unchanged, in the file's
    own length unit, when the file declares one unit that polarcad's writer
    can write (mm, cm, m, km, um, inch, foot, mile, mil, microinch:
    :data:`~polarcad.occt.step.records.LENGTH_UNITS`); otherwise (several
    units, none, or another such as a yard) OCCT's reader converts them to
    millimetres. The result says which: ``.unit`` and
    ``.millimetres_per_unit``; :func:`polarcad.export_step` with
    ``unit=curves.unit`` writes them back at their size.

    Surfaces: ``.surfaces`` holds the surface of every face, in OCCT's face
    order (one per face, shared surfaces repeated), in the same unit. A
    B-spline surface is bit for bit the file's poles, weights and knots
    (:mod:`polarcad.occt.step.surfaces`: a closed one, which OCCT's reader
    makes periodic, is read from the file's entity); one span pair on
    [0, 1] x [0, 1] -- how STEP stores a Bezier surface -- is a
    :class:`~polarcad.BezierSurface`. Planes, cylinders, cones, spheres, tori
    and surfaces of revolution or extrusion are their exact rational B-spline
    surfaces over the face's UV bounds
    (:func:`polarcad.occt.surface_kinds.analytic_surface`). The faces left out
    (offset surfaces; NaN poles or weights that are not positive) are in
    ``.unconverted`` (face number, OCCT type, why): never an error.

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    timeout : float
        Seconds the reader may take before it is stopped.

    Returns
    -------
    StepCurves
        A list of 3D curves (BezierCurve or BSplineCurve, dim 3), with
        ``.unit``, ``.millimetres_per_unit``, ``.surfaces`` and ``.unconverted``.

    Raises
    ------
    StepError
        Missing, empty, not ISO 10303-21, truncated or unparsable file, a
        token ISO 10303-21's grammar does not allow (``.5``, ``1..2``, ``E5``,
        ``INF``: OCCT's lexer reads them as other numbers; the message names
        the line and the token), a damaged file whose geometric entities OCCT's
        reader skipped (the curves would be fewer than the file holds; the
        message names the entities), a reader crash or time-out; the message
        names the path.
    InvalidCurveError, UnsupportedCurveError
        An edge whose curve is not a polarcad curve (NaN poles, an offset
        curve, ...): the message names the path and the edge.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step([spline], pathlib.Path(folder) / "spline.step")
    ...     curves = polarcad.import_step(path)
    >>> curves[0].knots.tolist(), curves.unit, curves.millimetres_per_unit
    ([0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0], 'mm', 1.0)
    >>> try:
    ...     polarcad.import_step("/no/such/file.step")
    ... except polarcad.StepError as error:
    ...     print(error)
    no STEP file at /no/such/file.step: the file does not exist
    """
    target = _check_step_file(path)
    return _curves(target, _read_whole(target, {"samples": False, "entities": False}, timeout))
