"""What runs in the STEP reader's child process: OCCT reads the file, plain data goes back.

The parent (:mod:`polarcad.occt.step.read`, through
:mod:`polarcad.occt.step.worker`) starts this module as ``python -P -m
polarcad.occt.step.child``: the reader's worker, kept across calls, reading each
requested file with ``STEPControl_Reader`` and answering a pickled
:class:`~polarcad.occt.step.records.ChildResult` (see :func:`child_main`; with
``PATH REQUEST RESULT`` arguments it reads one file, request and result in
files). A crash or a hang here costs the parent a clear error, never its process.

What is read per curve edge (:func:`edge_record`): OCCT's curve kind and raw
data, polarcad's exact piece (or the error that refused it), both vertices,
OCCT's ``Value`` and ``D1`` derivative at the ends and, on request, at sample
points (:func:`sample_parameters`) -- the probes the validator compares. Per
face: its surface, bit for bit, and its boundary probes (:mod:`polarcad.occt.step.surfaces`).

>>> from polarcad.occt.step.child import LENGTH_UNITS_MM
>>> LENGTH_UNITS_MM["inch"]
25.4
"""

from __future__ import annotations

import math
import os
import pickle
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError
from polarcad.occt import compat
from polarcad.occt.helpers import compound, knots, multiplicities, poles, quiet_messenger, type_name, weights, xyz
from polarcad.occt.step import surfaces, worker
from polarcad.occt.step.pieces import curve_on_range, native_range, trimmed_piece
from polarcad.occt.step.records import (
    LENGTH_UNITS,
    ChildResult,
    ClampRecord,
    CurveData,
    EdgeRecord,
    EndRecord,
    EntityRecord,
    MessageRecord,
    RawGeom,
    Request,
    Sample,
    StepRecords,
    VertexRecord,
)

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve, Geom_Line, Geom_Parabola
from OCP.gp import gp_Pnt, gp_Vec
from OCP.IFSelect import IFSelect_ReturnStatus
from OCP.STEPControl import STEPControl_Reader
from OCP.StepGeom import StepGeom_BSplineCurve
from OCP.TopAbs import TopAbs_EDGE, TopAbs_VERTEX
from OCP.TopExp import TopExp

__all__ = [
    "LENGTH_UNITS_MM", "kept_unit", "curve_data", "edge_record", "sample_parameters", "read_in_child", "child_main",
]

Curve = BezierCurve | BSplineCurve

LENGTH_UNITS_MM = {
    "millimetre": 1.0,
    "millimeter": 1.0,
    "metre": 1000.0,
    "meter": 1000.0,
    "centimetre": 10.0,
    "centimeter": 10.0,
    "decimetre": 100.0,
    "decimeter": 100.0,
    "kilometre": 1.0e6,
    "kilometer": 1.0e6,
    "micrometre": 1.0e-3,
    "micrometer": 1.0e-3,
    "micron": 1.0e-3,
    "nanometre": 1.0e-6,
    "nanometer": 1.0e-6,
    "inch": 25.4,
    "foot": 304.8,
    "feet": 304.8,
    "yard": 914.4,
    "mile": 1609344.0,
    "mil": 0.0254,
    "microinch": 2.54e-5,
}
"""Millimetres per length unit, by the unit names OCCT's ``FileUnits`` reports (lower case)."""


# --------------------------------------------------------------------------------------------- units and curves


def _file_unit_mm(reader: STEPControl_Reader) -> float | None:
    """The file's one length unit in millimetres, or None (unknown, several, or none declared)."""
    lengths, angles, solid_angles = compat.ascii_sequence(), compat.ascii_sequence(), compat.ascii_sequence()
    reader.FileUnits(lengths, angles, solid_angles)
    names = {lengths.Value(i).ToCString().strip().lower() for i in range(1, lengths.Length() + 1)}
    factors = {LENGTH_UNITS_MM.get(name) for name in names}
    if len(factors) != 1 or None in factors:
        return None
    return factors.pop()


def kept_unit(unit_mm: float | None) -> str:
    """The :data:`~polarcad.occt.step.records.LENGTH_UNITS` name the child reads a file in, given its one unit in mm.

    The file's own unit when it declares one that polarcad's writer can write
    (its numbers are then read as written: the reader's system unit is set to
    it, nothing is rescaled); otherwise ``"mm"``: OCCT's reader converts every
    length to millimetres (several units, an undeclared one, a yard or a
    nanometre).

    >>> kept_unit(25.4), kept_unit(914.4), kept_unit(None)
    ('inch', 'mm', 'mm')
    """
    for name, (_, factor) in LENGTH_UNITS.items():
        if unit_mm == factor:
            return name
    return "mm"


def curve_data(curve: Curve) -> CurveData:
    """A polarcad curve as plain data (the inverse of :func:`polarcad.occt.step.read.curve_from_record`).

    >>> import polarcad
    >>> curve_data(polarcad.BezierCurve([[0.0], [1.0]]))
    {'kind': 'bezier', 'points': [[0.0], [1.0]], 'weights': None, 'knots': None}
    """
    return {
        "kind": "bezier" if isinstance(curve, BezierCurve) else "bspline",
        "points": np.asarray(curve.points, dtype=float).tolist(),
        "weights": None if curve.weights is None else np.asarray(curve.weights, dtype=float).tolist(),
        "knots": None if isinstance(curve, BezierCurve) else np.asarray(curve.knots, dtype=float).tolist(),
    }


def _raw_geom(geom: Any) -> RawGeom:
    """Poles, weights, knots as OCCT holds them: read directly, nothing checked (NaN stays NaN)."""
    raw: RawGeom = {"degree": None, "poles": None, "weights": None, "knots": None, "multiplicities": None, "periodic": False}
    if not isinstance(geom, (Geom_BezierCurve, Geom_BSplineCurve)):
        return raw
    raw["degree"], raw["poles"], raw["weights"] = geom.Degree(), poles(geom), weights(geom)
    if isinstance(geom, Geom_BSplineCurve):
        raw["knots"], raw["multiplicities"], raw["periodic"] = knots(geom), multiplicities(geom), bool(geom.IsPeriodic())
    return raw


# --------------------------------------------------------------------------------------------- probes


def _value_and_derivative(geom: Any, u: float) -> tuple[list[float], list[float]]:
    """``Geom_Curve::Value`` (accurate) and the derivative of ``Geom_Curve::D1``.

    D1's point is not used: at degree 25 it is 1e-6 off where Value is exact to round-off (measured).
    """
    nan = [math.nan] * 3
    try:
        value = xyz(geom.Value(u))
    except Exception:  # OCCT raises Standard_Failure subclasses on bad data: a NaN probe, the validator reports it
        return nan, nan
    point, vector = gp_Pnt(), gp_Vec()
    try:
        geom.D1(u, point, vector)
    except Exception:  # as above
        return value, nan
    return value, xyz(vector)


_AFFINE = (Geom_BezierCurve, Geom_Line, Geom_Parabola)


def sample_parameters(geom: Any, first: float, last: float, curve: Curve) -> list[tuple[float, float]]:
    """(polarcad parameter, native parameter) pairs where the piece and the OCCT curve are the same point.

    Bezier curves, lines and parabolas map affinely onto [0, 1]
    (``max(9, 2 * degree + 3)`` samples); B-splines keep the native parameter
    (``max(8, degree + 1)`` samples per span); circles, ellipses and
    hyperbolas agree with it at the knots and the middle of every piece (see
    :mod:`polarcad.occt.convert`).

    >>> import polarcad
    >>> line = polarcad.BezierCurve([[0.0], [1.0]])
    >>> sample_parameters(polarcad.to_occt(line), 2.0, 4.0, line)[:2]
    [(0.0, 2.0), (0.125, 2.25)]
    """
    if isinstance(geom, _AFFINE) or not isinstance(curve, BSplineCurve):
        count = max(9, 2 * curve.degree + 3)
        return [(s, (1.0 - s) * first + s * last) for s in (k / (count - 1) for k in range(count))]
    breaks = sorted(set(np.asarray(curve.knots, dtype=float).tolist()))
    spans = list(zip(breaks, breaks[1:], strict=False))
    if isinstance(geom, Geom_BSplineCurve):
        count = max(8, curve.degree + 1)  # per span
        inner = [left + (right - left) * k / count for left, right in spans for k in range(1, count)]
    else:
        inner = [(left + right) / 2 for left, right in spans]
    return [(u, u) for u in sorted(breaks + inner)]


def _vertex_record(vertex: Any, vertices: Any) -> VertexRecord | None:
    if vertex.IsNull():
        return None
    return {"index": vertices.FindIndex(vertex), "point": xyz(BRep_Tool.Pnt_s(vertex)), "tolerance": BRep_Tool.Tolerance_s(vertex)}


def _end_record(geom: Any, parameter: float) -> EndRecord:
    value, derivative = _value_and_derivative(geom, parameter)
    return {"parameter": parameter, "value": value, "derivative": derivative}


def _samples(geom: Any, first: float, last: float, curve: Curve) -> list[Sample]:
    return [(s, u, *_value_and_derivative(geom, u)) for s, u in sample_parameters(geom, first, last, curve)]


def edge_record(edge: Any, vertices: Any, samples: bool) -> EdgeRecord | None:
    """What the child reads of one edge (see :class:`~polarcad.occt.step.records.EdgeRecord`); None without a 3D curve.

    ``vertices`` is the file's indexed map of vertices; ``samples`` asks for the probes at sample points.
    A range at most 4 ulps past a non-periodic B-spline's domain is clamped for the curve and the clamp
    recorded in ``clamped`` (the end, the value as read, the distance in ulps; empty if none); ``range`` stays as read.

    >>> import polarcad
    >>> from polarcad.occt import compat
    >>> record = edge_record(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])), compat.shape_map(), False)
    >>> record["type"], record["range"], record["curve"]["kind"]
    ('Geom_BezierCurve', [0.0, 1.0], 'bezier')
    """
    if BRep_Tool.Degenerated_s(edge) or BRep_Tool.Curve_s(edge, 0.0, 0.0) is None:
        return None
    geom, first, last = native_range(edge)
    curve: Curve | None = None
    data: CurveData | None = None
    error: tuple[str, str] | None = None
    clamped: list[ClampRecord] = []
    try:
        curve, clamped = curve_on_range(edge)
        data = curve_data(curve)
    except PolarcadError as refused:
        error = (type(refused).__name__, str(refused))
    return {
        "type": type_name(geom),
        "range": [first, last],
        "reversed": edge.Orientation().name.endswith("REVERSED"),
        "raw": _raw_geom(geom),
        "curve": data,
        "error": error,
        "vertices": [_vertex_record(TopExp.FirstVertex_s(edge), vertices), _vertex_record(TopExp.LastVertex_s(edge), vertices)],
        "ends": [_end_record(geom, first), _end_record(geom, last)],
        "samples": _samples(geom, first, last, curve) if samples and curve is not None else [],
        "clamped": clamped,  # the range is kept as OCCT gave it; the curve is the piece on the clamped range
    }


def _control_points(entity: StepGeom_BSplineCurve) -> list[list[float] | None]:
    """The entity's control points as written (2 or 3 coordinates each); None for a missing one.

    A damaged file may name no point (an unresolved or ill-typed reference: OCCT's parser leaves a null)
    or no list at all; each such point is None, for the validator to report, never a Python error here.
    """
    if entity.ControlPointsList() is None:
        return []
    points: list[list[float] | None] = []
    for i in range(1, entity.NbControlPointsList() + 1):
        point = entity.ControlPointsListValue(i)
        if point is None:
            points.append(None)
            continue
        points.append([point.CoordinatesValue(k) for k in range(1, point.NbCoordinates() + 1)])
    return points


def _entity_records(model: Any) -> list[EntityRecord]:
    """Every B-spline curve entity as parsed: degree, control points, weights (before any transfer)."""
    records: list[EntityRecord] = []
    for number in range(1, model.NbEntities() + 1):
        entity = model.Value(number)
        if not isinstance(entity, StepGeom_BSplineCurve):
            continue
        points = _control_points(entity)
        found = None  # a rational curve is a complex entity holding a RATIONAL_B_SPLINE_CURVE, or one itself
        rational = entity.RationalBSplineCurve() if hasattr(entity, "RationalBSplineCurve") else entity
        if rational is not None and hasattr(rational, "NbWeightsData") and rational.WeightsData() is not None:
            found = [rational.WeightsDataValue(i) for i in range(1, rational.NbWeightsData() + 1)]
        records.append({"number": number, "type": type_name(entity), "degree": entity.Degree(), "points": points, "weights": found})
    return records


def _messages(check_list: Any, stage: Literal["load", "transfer"]) -> list[MessageRecord]:
    found: list[MessageRecord] = []
    check_list.Start()
    while check_list.More():
        check = check_list.Value()
        fails = [check.CFail(i) for i in range(1, check.NbFails() + 1)]
        warnings = [check.CWarning(i) for i in range(1, check.NbWarnings() + 1)]
        if fails or warnings:
            found.append({"number": check_list.Number(), "stage": stage, "fails": fails, "warnings": warnings})
        check_list.Next()
    return found


# --------------------------------------------------------------------------------------------- the child's job


def _load(path: str) -> tuple[STEPControl_Reader, float | None, list[MessageRecord]]:
    """The reader after parsing and transferring ``path`` in :func:`kept_unit`, the file's unit in mm, and the messages."""
    reader = STEPControl_Reader()
    status = reader.ReadFile(path)
    if status != IFSelect_ReturnStatus.IFSelect_RetDone:
        raise StepError(f"OCCT's STEP reader could not parse the file ({status.name}): it is not valid ISO 10303-21")
    messages = _messages(reader.WS().ModelCheckList(False), "load")
    unit = _file_unit_mm(reader)
    # The file's own numbers when polarcad can write its unit back (no rescaling, which rounds); else millimetres.
    reader.SetSystemLengthUnit(LENGTH_UNITS[kept_unit(unit)][1])
    reader.TransferRoots()
    messages += _messages(reader.WS().TransferReader().TransientProcess().CheckList(False), "transfer")
    return reader, unit, messages


def _trim(shapes: list[Any], request: Request) -> CurveData:
    """The piece the request's ``trim`` asks for, as plain data; an error names the edge."""
    number, start, end = request["trim"]
    if not 0 <= number < len(shapes):
        raise InvalidParameterError(
            f"expected an edge number from 0 to {len(shapes) - 1} (the file has {len(shapes)} curve edges), got {number}"
            if shapes
            else f"the file has no curve edge, got edge number {number}"
        )
    try:
        piece = trimmed_piece(shapes[number], start, end, request.get("by", "parameter"), request.get("extrapolate", False))
        return curve_data(piece)
    except PolarcadError as error:  # name the edge; the class crosses to the parent by its name
        raise type(error)(f"edge {number}: {error}") from None


def read_in_child(path: str, request: Request) -> StepRecords:
    """Read ``path`` with OCCT as ``request`` asks: the records the child sends back (see :mod:`~polarcad.occt.step.records`).

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
    ...     records = read_in_child(str(path), {"samples": False, "entities": True})
    >>> len(records["edges"]), records["unit_mm"], records["unit"], records["entities"][0]["degree"]
    (1, 1.0, 'mm', 1)
    """
    with quiet_messenger():
        return _read(path, request)


def _read(path: str, request: Request) -> StepRecords:
    reader, unit, messages = _load(path)
    shapes = compound(reader.Shape(index) for index in range(1, reader.NbShapes() + 1))
    edge_map, vertex_map = compat.shape_map(), compat.shape_map()
    TopExp.MapShapes_s(shapes, TopAbs_EDGE, edge_map)
    TopExp.MapShapes_s(shapes, TopAbs_VERTEX, vertex_map)
    records, curve_edges = [], []
    for index in range(1, edge_map.Extent() + 1 if request.get("edges", True) else 1):
        edge = compat.as_edge(edge_map.FindKey(index))
        record = edge_record(edge, vertex_map, request["samples"])
        if record is not None:
            records.append(record)
            curve_edges.append(edge)
    data: StepRecords = {
        "occt": compat.ocp_version(),
        "roots": reader.NbShapes(),
        "unit_mm": unit,
        "unit": kept_unit(unit),
        "millimetres_per_unit": LENGTH_UNITS[kept_unit(unit)][1],
        "edges": records,
        "skipped": edge_map.Extent() - len(records),
        "messages": messages,
        "entity_count": reader.StepModel().NbEntities(),
        "entities": _entity_records(reader.StepModel()) if request["entities"] else None,
    }
    if "trim" in request:
        data["trim"] = _trim(curve_edges, request)
    factor = None if unit is None else unit / data["millimetres_per_unit"]  # 1.0 when the file's numbers are kept
    data["faces"] = surfaces.face_records(reader, shapes, curve_edges, factor, request["samples"])
    if request["entities"]:
        data["surface_entities"] = surfaces.surface_entity_records(reader.StepModel())
    _verification(shapes, data, request)
    return data


def _verification(shapes: Any, data: StepRecords, request: Request) -> None:
    """The request's ``fingerprint`` of the shapes read and its ``rewrite`` of them (:mod:`polarcad.occt.step.verify`)."""
    if request.get("fingerprint", False):
        from polarcad.occt.step.fingerprint import fingerprint

        data["fingerprint"] = fingerprint(shapes)
    if "rewrite" in request:  # polarcad's writer, the file's numbers in the unit they were read in
        from polarcad.occt.step.write import step_bytes

        Path(request["rewrite"]).write_bytes(step_bytes(shapes, name="rewrite.step", unit=data["unit"]))


def _answer(path: str, request: Request) -> ChildResult:
    """The result of reading ``path`` as asked: the records, or the error as plain data (never an exception)."""
    try:
        return {"status": "ok", "data": read_in_child(path, request)}
    except PolarcadError as error:
        return {"status": "error", "class": type(error).__name__, "message": str(error)}
    except Exception as error:  # whatever OCCT raises becomes a clear StepError in the parent
        return {"status": "error", "class": "StepError", "message": _failure(error)}


def _failure(error: Exception) -> str:
    """The message of an unexpected error in the child: OCCT's (an OCP exception), or polarcad's own code's.

    >>> _failure(AttributeError("'NoneType' object has no attribute 'X'")).split(":")[0]
    "polarcad's STEP reader code failed (a bug in polarcad, please report it with the file)"
    """
    said = f"{type(error).__name__}: {error}"
    if type(error).__module__.startswith("OCP"):
        return f"OCCT's STEP reader failed: {said}"
    return f"polarcad's STEP reader code failed (a bug in polarcad, please report it with the file): {said}"


def child_main(arguments: Sequence[str]) -> int:
    """The child process: the reader's worker without arguments, one file read with three; 0 when done.

    Without arguments (how :mod:`polarcad.occt.step.worker` starts it), it serves
    requests on stdin until stdin ends (:func:`polarcad.occt.step.worker.serve`).
    With three -- the STEP file, the pickled request's file and the result's
    file -- it reads the one file as asked and writes the pickled result (whole
    or not at all).

    >>> import pickle, tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     result = pathlib.Path(folder) / "result.pickle"
    ...     child_main([str(pathlib.Path(folder) / "none.step"), "/no/request", str(result)])
    ...     pickle.loads(result.read_bytes())["status"]
    0
    'error'
    """
    if not arguments:
        return worker.serve(_answer)
    path, request_file, result_file = arguments
    result: ChildResult
    try:
        request: Request = pickle.loads(Path(request_file).read_bytes())
    except Exception as error:  # no request, or not a pickle: an error the parent reads
        result = {"status": "error", "class": "StepError", "message": f"cannot read the request: {type(error).__name__}: {error}"}
    else:
        result = _answer(path, request)
    partial = Path(result_file).with_suffix(".partial")
    partial.write_bytes(pickle.dumps(result))
    os.replace(partial, result_file)
    return 0


if __name__ == "__main__":
    sys.exit(child_main(sys.argv[1:]))
