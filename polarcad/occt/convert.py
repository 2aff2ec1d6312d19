"""polarcad curves <-> OCCT geometry (``Geom_BezierCurve``, ``Geom_TrimmedCurve``, edges).

Conventions
-----------
* OCCT curves live in 3D: a polarcad curve of dim 1 or 2 is embedded with the
  missing coordinates 0 (x -> (x, 0, 0), (x, y) -> (x, y, 0)); curves read back
  from OCCT have dim 3.
* OCCT computes in float64: an exact (Fraction) curve is rounded to the nearest
  float64 first (:meth:`polarcad.BezierCurve.to_float`).
* OCCT's limit is degree 25 (``Geom_BezierCurve::MaxDegree``, 26 poles);
  polarcad exports degree 25 and refuses more with :class:`~polarcad.DegreeLimitError`.
* Every value is checked before OCCT sees it (OCCT accepts NaN poles silently,
  and ``Geom_TrimmedCurve(c, NaN, x)`` never returns).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.errors import DegenerateCurveError, DegreeLimitError, InvalidCurveError, InvalidParameterError, UnsupportedCurveError
from polarcad.occt import compat
from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve, Geom_Curve, Geom_TrimmedCurve
from OCP.TopAbs import TopAbs_EDGE
from OCP.TopoDS import TopoDS_Shape

__all__ = ["MAX_DEGREE", "to_occt", "geom_of", "from_occt", "curve_and_range", "exportable", "bspline_from_pieces"]

MAX_DEGREE = 25
"""OCCT's largest Bezier / B-spline degree (``Geom_BezierCurve::MaxDegree()``)."""

SUPPORTED = "a Geom_BezierCurve, a Geom_TrimmedCurve over one, or a TopoDS_Edge whose curve is one"


def _type_name(obj: Any) -> str:
    try:
        return obj.DynamicType().Name()
    except AttributeError:
        return type(obj).__name__


def exportable(curve: Any, what: str = "the curve") -> BezierCurve:
    """``curve`` as a float64 BezierCurve that OCCT can hold, or a clear error."""
    if not isinstance(curve, BezierCurve):
        raise UnsupportedCurveError(f"{what} must be a polarcad.BezierCurve, got {_type_name(curve)}")
    if curve.degree > MAX_DEGREE:
        raise DegreeLimitError(
            f"OCCT takes Bezier curves of degree at most {MAX_DEGREE} ({MAX_DEGREE + 1} control points), "
            f"got degree {curve.degree}; split the data the curve came from into pieces of at most "
            f"{MAX_DEGREE + 1} control points (splitting a curve keeps its degree)"
        )
    if curve.degree == 0:
        raise DegenerateCurveError(
            f"{what} is a single point (degree 0): OCCT needs a curve of degree >= 1 (at least 2 control points)"
        )
    if curve.dim > 3:
        raise InvalidCurveError(f"OCCT curves live in 3D: expected dim 1, 2 or 3, got dim {curve.dim}")
    return curve.to_float()


def _points_3d(curve: BezierCurve) -> np.ndarray:
    if curve.dim == 3:
        return curve.points
    points = np.zeros((curve.degree + 1, 3))
    points[:, : curve.dim] = curve.points
    return points


def geom_of(curve: BezierCurve) -> Geom_BezierCurve:
    """The ``Geom_BezierCurve`` of a curve that :func:`exportable` already returned."""
    poles = compat.point_array(_points_3d(curve))
    if curve.weights is None:
        return Geom_BezierCurve(poles)
    return Geom_BezierCurve(poles, compat.real_array(curve.weights))


def to_occt(curve: BezierCurve) -> Geom_BezierCurve:
    """The ``Geom_BezierCurve`` (rational when weighted) with the curve's poles, bit for bit.

    Parameters
    ----------
    curve : BezierCurve
        Degree 1 .. 25, dim 1 .. 3 (embedded in 3D with zeros); an exact curve
        is rounded to float64.

    Raises
    ------
    DegreeLimitError
        Degree above 25.
    DegenerateCurveError
        Degree 0.
    UnsupportedCurveError
        Not a polarcad curve.

    Examples
    --------
    >>> import polarcad
    >>> geom = polarcad.to_occt(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]))
    >>> geom.Degree(), geom.Pole(2).Y(), geom.IsRational()
    (2, 2.0, False)
    """
    return geom_of(exportable(curve))


def bspline_from_pieces(breaks: tuple[float, ...], pieces: tuple[BezierCurve, ...]) -> Geom_BSplineCurve:
    """A ``Geom_BSplineCurve`` on [breaks[0], breaks[-1]] made of Bezier pieces with shared joins.

    Knots are the breaks, interior multiplicity d (C0 in the representation;
    the geometry is as smooth as the pieces), end multiplicity d + 1. The joins
    must be bitwise equal (as :meth:`BezierCurve.segment_pieces` gives them).
    """
    pieces = tuple(exportable(piece, f"piece {k + 1}") for k, piece in enumerate(pieces))
    degree = pieces[0].degree
    poles = [_points_3d(pieces[0])]
    weights = [pieces[0].weights]
    for piece in pieces[1:]:
        poles.append(_points_3d(piece)[1:])
        weights.append(piece.weights[1:])
    multiplicities = [degree + 1] + [degree] * (len(pieces) - 1) + [degree + 1]
    points = compat.point_array(np.concatenate(poles))
    knots = compat.real_array(float(b) for b in breaks)
    counts = compat.integer_array(multiplicities)
    if pieces[0].weights is None:
        return Geom_BSplineCurve(points, knots, counts, degree)
    return Geom_BSplineCurve(points, compat.real_array(np.concatenate(weights)), knots, counts, degree)


def _read_bezier(geom: Geom_BezierCurve) -> BezierCurve:
    count = geom.NbPoles()
    points = [(p.X(), p.Y(), p.Z()) for p in (geom.Pole(i) for i in range(1, count + 1))]
    weights = [geom.Weight(i) for i in range(1, count + 1)] if geom.IsRational() else None
    try:
        return BezierCurve(points, weights)
    except InvalidCurveError as error:
        raise InvalidCurveError(f"the Geom_BezierCurve does not make a curve: {error}") from None


def _check_range(first: float, last: float, what: str) -> None:
    if not (math.isfinite(first) and math.isfinite(last)):
        raise InvalidParameterError(f"{what} must have a finite parameter range, got [{first}, {last}]")


def curve_and_range(obj: Any) -> tuple[BezierCurve, float, float]:
    """The full (untrimmed) curve under ``obj`` and the parameter range ``obj`` uses of it.

    ``obj``: a ``Geom_BezierCurve`` (range [0, 1]), a ``Geom_TrimmedCurve``
    (its trim), a ``TopoDS_Edge`` (its range, location applied), or a
    build123d / CadQuery object wrapping one of those.
    """
    obj = getattr(obj, "wrapped", obj)
    if isinstance(obj, TopoDS_Shape):
        if obj.IsNull():
            raise UnsupportedCurveError(f"expected {SUPPORTED}, got a null shape")
        if obj.ShapeType() != TopAbs_EDGE:
            raise UnsupportedCurveError(f"expected {SUPPORTED}, got a shape of type {obj.ShapeType().name}")
        edge = compat.as_edge(obj)
        if BRep_Tool.Degenerated_s(edge):
            raise DegenerateCurveError("the edge is degenerated (a point in 3D): it has no curve to convert")
        geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)
        if geom is None:
            raise UnsupportedCurveError("the edge has no 3D curve (only curves on surfaces)")
        first, last = BRep_Tool.Range_s(edge)
        _check_range(first, last, "the edge")
        basis, _, _ = curve_and_range(geom)
        return basis, first, last
    if isinstance(obj, Geom_TrimmedCurve):
        first, last = obj.FirstParameter(), obj.LastParameter()
        _check_range(first, last, "the Geom_TrimmedCurve")
        basis, _, _ = curve_and_range(obj.BasisCurve())
        return basis, first, last
    if isinstance(obj, Geom_BezierCurve):
        return _read_bezier(obj), 0.0, 1.0
    if isinstance(obj, Geom_Curve):
        raise UnsupportedCurveError(
            f"expected {SUPPORTED}, got {_type_name(obj)} (other curve kinds are not supported yet)"
        )
    raise UnsupportedCurveError(f"expected {SUPPORTED}, got {_type_name(obj)}")


def from_occt(obj: Any) -> BezierCurve:
    """The polarcad curve of an OCCT curve or edge, restricted exactly to its range.

    An edge (or trimmed curve) on [f, l] of a Bezier curve gives
    ``curve.segment(f, l)``: the piece's own control polygon, reparametrized
    to [0, 1], not the full curve. The edge's orientation is not applied (the
    curve runs as its geometry does); its location is.

    Raises
    ------
    UnsupportedCurveError
        Other kinds of objects or curves (the message names the type).
    InvalidCurveError
        NaN or infinite poles or weights, non-positive weights.

    Examples
    --------
    >>> import polarcad
    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    >>> geom = polarcad.to_occt(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]))
    >>> polarcad.from_occt(BRepBuilderAPI_MakeEdge(geom, 0.5, 1.0).Edge()).points
    array([[1. , 1. , 0. ],
           [1.5, 1. , 0. ],
           [2. , 0. , 0. ]])
    """
    basis, first, last = curve_and_range(obj)
    return basis.segment(first, last)
