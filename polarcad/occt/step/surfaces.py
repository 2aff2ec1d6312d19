"""What the STEP reader's child reads of the faces: their B-spline and Bezier surfaces, bit for bit, and boundary probes.

Per face, in OCCT's order (``TopExp::MapShapes`` over the roots, each face
once), :func:`face_records` gives a
:class:`~polarcad.occt.step.records.FaceRecord`: the face's surface type, the
poles, weights and knots as OCCT holds them (``raw``), the same as the data of
a polarcad surface (``surface``) or the reason it is none (``error``), and,
when the validator asks (``samples``), each boundary edge against the
surface (:func:`boundary_records`).

Where the numbers come from (``source``): the face's own Geom surface
(``BRep_Tool::Surface``, its location applied, as a curve edge's), except
where OCCT's reader made it periodic. STEP has no periodic B-spline, but the
reader's face translation makes a B-spline surface periodic when its first
and last rows (or columns) of poles coincide ("Surface forced to be
periodic"): the last row is dropped and the knots re-laid (measured with
OCCT 7.9 and 8.0: unperiodized again, the knots are [-0.5, 0, 0.5, 1, 1.5]
instead of [0, 0.5, 1], rational poles off by an ulp). For such a face the
file's own entity is read instead (``StepToGeom::MakeBSplineSurface`` on the
``ADVANCED_FACE``'s ``face_geometry``, the reader's length factor, the face's
location applied): every row as written. In a file whose length factor is
unknown (several units or none declared: the reader converts to millimetres)
the periodic surface is unperiodized instead (``source`` ``"unperiodized"``:
``SetUNotPeriodic`` / ``SetVNotPeriodic`` on a copy, the same surface, the
knots laid over one period; not the file's numbers bit for bit).

Other kinds (``source`` ``"analytic"``): planes, cylinders, cones, spheres,
tori, surfaces of revolution and of linear extrusion become the exact
rational B-spline surface of :func:`polarcad.occt.surface_kinds.analytic_surface`
over the face's UV bounds (``BRepTools::UVBounds``), native parameters kept
(``raw`` None: OCCT holds no poles); offset surfaces and the rest have none
(``error`` says why).

Boundary probes (:func:`boundary_records`): for every edge of the face with a
3-d curve, the 3-d curve C(t) (``BRepAdaptor_Curve(edge)``) against the
surface on its p-curve S(p(t)) (``BRepAdaptor_Curve(edge, face)``) at
:data:`BOUNDARY_SAMPLES` parameters evenly over the edge's range, ends
included (``gap``); where that exceeds the edge's tolerance, the distance of
each S(p(t)) from the 3-d curve on its range (``GeomAPI_ProjectPointOnCurve``:
``geometric``, the gap that does not depend on how the two are
parametrized; measured on the corpus, p-curves 1e-2 "off" by parameter lie
2e-14 off in space). Degenerated edges (a point in 3-d) are left out.

>>> BOUNDARY_SAMPLES
11
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from polarcad.errors import PolarcadError
from polarcad.occt import compat
from polarcad.occt.helpers import type_name
from polarcad.occt.step.records import BoundaryRecord, FaceRecord, RawSurface, SurfaceData

from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface
from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
from OCP.StepData import StepData_Factors
from OCP.StepGeom import StepGeom_BSplineSurface
from OCP.StepToGeom import StepToGeom
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopLoc import TopLoc_Location

__all__ = ["BOUNDARY_SAMPLES", "raw_surface", "surface_data", "boundary_records", "face_records", "surface_entity_records"]

BOUNDARY_SAMPLES = 11
"""Parameters per boundary edge at which its 3-d curve is compared with the surface on its p-curve (ends included)."""


def _grid(geom: Any, get: Any) -> list[list[Any]]:
    return [[get(i, j) for j in range(1, geom.NbVPoles() + 1)] for i in range(1, geom.NbUPoles() + 1)]


def raw_surface(geom: Any) -> RawSurface | None:
    """Poles, weights and knots of a ``Geom_BezierSurface`` / ``Geom_BSplineSurface`` as OCCT holds them; None for others.

    >>> from polarcad.core.surface import BezierSurface
    >>> from polarcad.occt.step.faces import face_of
    >>> from OCP.BRep import BRep_Tool
    >>> surface = BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]])
    >>> raw = raw_surface(BRep_Tool.Surface_s(face_of(surface)))
    >>> raw["u_degree"], raw["poles"][1][0], raw["weights"], raw["u_knots"]
    (1, [1.0, 0.0, 0.0], None, None)
    """
    if not isinstance(geom, (Geom_BezierSurface, Geom_BSplineSurface)):
        return None
    rational = bool(geom.IsURational() or geom.IsVRational())
    raw: RawSurface = {
        "u_degree": geom.UDegree(),
        "v_degree": geom.VDegree(),
        "poles": _grid(geom, lambda i, j: list(geom.Pole(i, j).Coord())),
        "weights": _grid(geom, geom.Weight) if rational else None,
        "u_knots": None,
        "u_multiplicities": None,
        "v_knots": None,
        "v_multiplicities": None,
        "periodic": [False, False],
    }
    if isinstance(geom, Geom_BSplineSurface):
        raw["u_knots"] = [geom.UKnot(i) for i in range(1, geom.NbUKnots() + 1)]
        raw["u_multiplicities"] = [geom.UMultiplicity(i) for i in range(1, geom.NbUKnots() + 1)]
        raw["v_knots"] = [geom.VKnot(i) for i in range(1, geom.NbVKnots() + 1)]
        raw["v_multiplicities"] = [geom.VMultiplicity(i) for i in range(1, geom.NbVKnots() + 1)]
        raw["periodic"] = [bool(geom.IsUPeriodic()), bool(geom.IsVPeriodic())]
    return raw


def _full(knots: list[float], counts: list[int]) -> list[float]:
    return [knot for knot, count in zip(knots, counts, strict=True) for _ in range(count)]


def surface_data(raw: RawSurface) -> tuple[SurfaceData | None, tuple[str, str] | None]:
    """The polarcad surface data of ``raw`` (the same numbers), or why there is none: (class name, message).

    Refused: NaN or infinite poles, weights or knots, weights that are not positive, a periodic surface
    (the parent builds the surface; these are its checks, made here so the record says why).

    >>> raw = {"u_degree": 1, "v_degree": 1, "poles": [[[0.0] * 3, [1.0] * 3], [[2.0] * 3, [float("nan")] * 3]],
    ...        "weights": None, "u_knots": None, "u_multiplicities": None, "v_knots": None, "v_multiplicities": None,
    ...        "periodic": [False, False]}
    >>> surface_data(raw)
    (None, ('InvalidCurveError', 'expected finite control points, got NaN or infinite coordinates at index (1, 1): (nan, nan, nan)'))
    """
    poles = np.array(raw["poles"], dtype=float)
    bad = np.argwhere(~np.isfinite(poles).all(axis=2))
    if len(bad):
        i, j = (int(k) for k in bad[0])
        coordinates = ", ".join(repr(x) for x in poles[i, j].tolist())
        message = f"expected finite control points, got NaN or infinite coordinates at index ({i}, {j}): ({coordinates})"
        return None, ("InvalidCurveError", message)
    if raw["weights"] is not None:
        weights = np.array(raw["weights"], dtype=float)
        bad = np.argwhere(~(weights > 0) | ~np.isfinite(weights))
        if len(bad):
            i, j = (int(k) for k in bad[0])
            return None, ("InvalidCurveError", f"expected positive finite weights, got {weights[i, j]!r} at index ({i}, {j})")
    if any(raw["periodic"]):
        return None, ("UnsupportedCurveError", "a periodic surface (polarcad's surfaces are not periodic)")
    u_knots = None if raw["u_knots"] is None else _full(raw["u_knots"], raw["u_multiplicities"] or [])
    v_knots = None if raw["v_knots"] is None else _full(raw["v_knots"], raw["v_multiplicities"] or [])
    for name, knots in (("u knots", u_knots), ("v knots", v_knots)):
        if knots is not None and not np.isfinite(knots).all():
            return None, ("InvalidCurveError", f"expected finite {name}, got {knots!r}")
    data: SurfaceData = {
        "kind": "bezier" if u_knots is None else "bspline",
        "points": raw["poles"],
        "weights": raw["weights"],
        "u_knots": u_knots,
        "v_knots": v_knots,
    }
    return data, None


# --------------------------------------------------------------------------------------------- the file's entity


def _face_geometry(face: Any, transfer: Any) -> Any:
    """The ``face_geometry`` entity of the face's ``ADVANCED_FACE`` (None when the reader does not say)."""
    entity = None if transfer is None else transfer.EntityFromShapeResult(face, 1)
    return entity.FaceGeometry() if entity is not None and hasattr(entity, "FaceGeometry") else None


def _entity_surface(geometry: Any, factor: float | None, location: Any) -> Any:
    """A ``B_SPLINE_SURFACE`` entity as OCCT's Geom surface (the reader's unit, the face's location applied), or None."""
    if factor is None or not isinstance(geometry, StepGeom_BSplineSurface):
        return None
    factors = StepData_Factors()
    factors.InitializeFactors(factor, 1.0, 1.0)
    geom = StepToGeom.MakeBSplineSurface_s(geometry, factors)
    if geom is None:
        return None
    return geom if location.IsIdentity() else geom.Transformed(location.Transformation())


# --------------------------------------------------------------------------------------------- boundary probes


def _gap(curve: Any, on_surface: Any) -> tuple[float, float]:
    """The largest |C(t) - S(p(t))| at the samples and its parameter (NaN when OCCT cannot evaluate)."""
    first, last = curve.FirstParameter(), curve.LastParameter()
    start, end = on_surface.FirstParameter(), on_surface.LastParameter()
    worst, at = 0.0, first
    for k in range(BOUNDARY_SAMPLES):
        s = k / (BOUNDARY_SAMPLES - 1)
        t = (1.0 - s) * first + s * last
        try:
            distance = curve.Value(t).Distance(on_surface.Value((1.0 - s) * start + s * end))
        except Exception:  # OCCT raises Standard_Failure subclasses on bad data: a NaN probe, the validator reports it
            return math.nan, t
        if not distance <= worst:
            worst, at = distance, t
    return worst, at


def _geometric(edge: Any, on_surface: Any) -> float:
    """The largest distance of S(p(t)) at the samples from the edge's 3-d curve on its range (projections, or its ends)."""
    first, last = BRep_Tool.Range_s(edge)
    curve = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    start, end = on_surface.FirstParameter(), on_surface.LastParameter()
    ends = (curve.Value(first), curve.Value(last))
    worst = 0.0
    for k in range(BOUNDARY_SAMPLES):
        s = k / (BOUNDARY_SAMPLES - 1)
        point = on_surface.Value((1.0 - s) * start + s * end)
        projection = GeomAPI_ProjectPointOnCurve(point, curve, first, last)  # interior feet only: the ends as well
        distance = min([point.Distance(ends[0]), point.Distance(ends[1])] + ([projection.LowerDistance()] if projection.NbPoints() else []))
        if not distance <= worst:
            worst = distance
    return worst


def boundary_records(face: Any, edge_numbers: Any) -> list[BoundaryRecord]:
    """Each boundary edge of ``face`` with a 3-d curve against the surface (see the module docstring).

    ``edge_numbers`` is the indexed map of the file's curve edges (their 1-based index; 0 for another edge).

    >>> from polarcad.core.surface import BezierSurface
    >>> from polarcad.occt.step.faces import face_of
    >>> face = face_of(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
    >>> records = boundary_records(face, compat.shape_map())
    >>> len(records), records[0]["edge"], records[0]["samples"], max(record["gap"] for record in records) < 1e-15
    (4, None, 11, True)
    """
    found: list[BoundaryRecord] = []
    explorer = TopExp_Explorer(face, TopAbs_EDGE)
    while explorer.More():
        edge = compat.as_edge(explorer.Current())
        explorer.Next()
        if BRep_Tool.Degenerated_s(edge) or BRep_Tool.Curve_s(edge, 0.0, 0.0) is None:
            continue
        tolerance = BRep_Tool.Tolerance_s(edge)
        try:
            on_surface = BRepAdaptor_Curve(edge, face)
            gap, at = _gap(BRepAdaptor_Curve(edge), on_surface)
            geometric = gap if gap <= tolerance else _geometric(edge, on_surface)
        except Exception:  # no p-curve on this face (OCCT raises): a NaN probe, the validator reports it
            gap, at, geometric = math.nan, math.nan, math.nan
        number = edge_numbers.FindIndex(edge)
        found.append(
            {"edge": number - 1 if number > 0 else None, "gap": gap, "at": at, "geometric": geometric,
             "samples": BOUNDARY_SAMPLES, "tolerance": tolerance}
        )  # fmt: skip
    return found


# --------------------------------------------------------------------------------------------- the faces


def _unperiodized(geom: Any) -> Any:
    """A copy of a periodic B-spline surface made non-periodic (``SetUNotPeriodic`` / ``SetVNotPeriodic``)."""
    copy = geom.Copy()
    if copy.IsUPeriodic():
        copy.SetUNotPeriodic()
    if copy.IsVPeriodic():
        copy.SetVNotPeriodic()
    return copy


def _face_record(face: Any, reader: Any, factor: float | None, edge_numbers: Any, samples: bool) -> FaceRecord:
    geometry = _face_geometry(face, None if reader is None else reader.WS().TransferReader())
    location = TopLoc_Location()
    geom = BRep_Tool.Surface_s(face, location)
    geom = geom if location.IsIdentity() else BRep_Tool.Surface_s(face)
    source: Any = "face" if isinstance(geom, (Geom_BezierSurface, Geom_BSplineSurface)) else "none"
    raw = raw_surface(geom)
    if raw is not None and any(raw["periodic"]):
        entity = _entity_surface(geometry, factor, location)
        source, raw = ("entity", raw_surface(entity)) if entity is not None else ("unperiodized", raw_surface(_unperiodized(geom)))
    data, error = (None, None) if raw is None else surface_data(raw)
    if raw is None:
        source, data, error = _analytic(face)
    return {
        "type": type_name(geom),
        "source": source,
        "raw": raw,
        "surface": data,
        "error": error,
        "boundary": boundary_records(face, edge_numbers) if samples else [],
    }


def _analytic(face: Any) -> tuple[Any, SurfaceData | None, tuple[str, str] | None]:
    """An analytic face's exact rational B-spline surface over its UV bounds (``surface_kinds``), or why there is none."""
    from polarcad.occt import surface_kinds  # here: a file of curves only is read without the surface modules

    try:
        geom, bounds = surface_kinds.native_surface(face)
        surface = surface_kinds.analytic_surface(geom, bounds)
    except PolarcadError as error:
        return "none", None, (type(error).__name__, str(error))
    data: SurfaceData = {
        "kind": "bspline",
        "points": np.asarray(surface.points, dtype=float).tolist(),
        "weights": None if surface.weights is None else np.asarray(surface.weights, dtype=float).tolist(),
        "u_knots": np.asarray(surface.u_knots, dtype=float).tolist(),
        "v_knots": np.asarray(surface.v_knots, dtype=float).tolist(),
    }
    return "analytic", data, None


def face_records(reader: Any, shapes: Any, curve_edges: list[Any], factor: float | None, samples: bool) -> list[FaceRecord]:
    """One record per face of ``shapes``, in OCCT's order (see the module docstring).

    ``reader`` is the ``STEPControl_Reader`` that made ``shapes`` (for the file's entities; None: none read),
    ``curve_edges`` the edges the curve records list (their numbers name the boundary edges), ``factor`` the
    reader's length factor from the file's unit (1.0 when its numbers are kept; None when unknown),
    ``samples`` whether to probe the boundaries.

    >>> from polarcad.core.surface import BezierSurface
    >>> from polarcad.occt.step.faces import face_of
    >>> face = face_of(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
    >>> [(record["type"], record["source"], record["surface"]["kind"]) for record in face_records(None, face, [], 1.0, False)]
    [('Geom_BezierSurface', 'face', 'bezier')]
    """
    faces, numbers = compat.shape_map(), compat.shape_map()
    TopExp.MapShapes_s(shapes, TopAbs_FACE, faces)
    for edge in curve_edges:
        numbers.Add(edge)
    return [
        _face_record(compat.as_face(faces.FindKey(index)), reader, factor, numbers, samples) for index in range(1, faces.Extent() + 1)
    ]


def surface_entity_records(model: Any) -> list[dict[str, Any]]:
    """Every B-spline surface entity of the file as parsed (before any transfer): degrees, control grid, weights.

    Each is ``{"number", "type", "degrees", "points", "weights"}``: ``points`` rows of control points (None
    for a point the file does not name), ``weights`` rows or None.

    >>> surface_entity_records(None)
    []
    """
    found: list[dict[str, Any]] = []
    for number in range(1, 0 if model is None else model.NbEntities() + 1):
        entity = model.Value(number)
        if not isinstance(entity, StepGeom_BSplineSurface):
            continue
        rows = entity.ControlPointsList()
        points = [] if rows is None else [
            [_coordinates(rows.Value(i, j)) for j in range(rows.LowerCol(), rows.UpperCol() + 1)]
            for i in range(rows.LowerRow(), rows.UpperRow() + 1)
        ]  # fmt: skip
        rational = _rational(entity)
        weights = None
        if rational is not None and rational.WeightsData() is not None:
            grid = rational.WeightsData()
            columns = range(grid.LowerCol(), grid.UpperCol() + 1)
            weights = [[grid.Value(i, j) for j in columns] for i in range(grid.LowerRow(), grid.UpperRow() + 1)]
        degrees = [entity.UDegree(), entity.VDegree()]
        found.append({"number": number, "type": type_name(entity), "degrees": degrees, "points": points, "weights": weights})
    return found


def _coordinates(point: Any) -> list[float] | None:
    return None if point is None else [point.CoordinatesValue(k) for k in range(1, point.NbCoordinates() + 1)]


def _rational(entity: Any) -> Any:
    """The entity's ``RATIONAL_B_SPLINE_SURFACE`` part: itself, or the complex entity's, or None."""
    if hasattr(entity, "RationalBSplineSurface"):
        return entity.RationalBSplineSurface()
    return entity if hasattr(entity, "WeightsData") else None
