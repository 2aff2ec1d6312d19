"""polarcad surfaces <-> OCCT: ``Geom_BezierSurface``, ``Geom_BSplineSurface`` and exact faces (issue 16, part C).

Conventions (as :mod:`polarcad.occt.convert`'s for curves)
----------------------------------------------------------
* OCCT surfaces live in 3D: a polarcad surface of dim 2 is lifted to z = 0 ((x, y) -> (x, y, 0));
  other dims are refused. Surfaces read back from OCCT have dim 3.
* An exact (Fraction) surface is rounded to float64 first; poles, weights and knots reach OCCT
  bit for bit (a pole P_ij is ``Pole(i + 1, j + 1)``: u index first), except that the weights are
  scaled by one power of two when the largest lies outside [2^-64, 2^64] (the same surface).
* Checked before OCCT sees a value, in each direction as for a curve whose "points" are whole rows
  of poles (:func:`polarcad.occt.limits.occt_weights`): degrees 1 to 25 each way
  (``Geom_BSplineSurface::MaxDegree``; :class:`~polarcad.DegreeLimitError` naming the direction),
  pole coordinates at most 1e150, knots farther apart than OCCT's ``Epsilon(|knot|)`` and below
  ``Precision::IsInfinite``, spans long enough for OCCT's derivatives; weights within a ratio
  max / min of 1e12.
* Read from OCCT: a Bezier or B-spline surface gives itself bit for bit (a periodic direction
  unperiodized over the period holding the bounds asked, which may straddle the seam: its knots and
  poles relabelled by OCCT); a face gives its surface over its ``BRepTools::UVBounds``
  (a B-spline's ``trim``, a Bezier surface's ``patch``; bounds within 4 ulps of the domain are the
  domain); analytic surfaces go through :mod:`polarcad.occt.surface_kinds`.

Faces: :func:`to_topods_face` builds the natural-bounds face ``BRepBuilderAPI_MakeFace(surface,
Precision::Confusion())`` builds, with polarcad's own boundary edges: each side's 3D curve is the
exact iso-curve (:func:`polarcad.occt.convert.to_occt` of the boundary row: poles bit for bit the
surface's), its p-curve the straight line of that side in (u, v), the corners shared vertices at the
exact corner poles; a side that collapses to a point (a sphere's pole, a cone's apex) is a
degenerated edge, a side equal bit for bit to its opposite (a whole turn) one seam edge used twice.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.errors import DegenerateCurveError, DegreeLimitError, InvalidCurveError, InvalidParameterError, UnsupportedCurveError
from polarcad.occt import convert, maps, surface_kinds
from polarcad.occt.helpers import CONFUSION, MAX_DEGREE, check_flag, type_name, xyz
from polarcad.occt.limits import occt_weights

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface, Geom_Surface
from OCP.Geom2d import Geom2d_Line
from OCP.GeomAdaptor import GeomAdaptor_Curve, GeomAdaptor_Surface
from OCP.gp import gp_Dir2d, gp_Pnt, gp_Pnt2d
from OCP.TopAbs import TopAbs_FACE, TopAbs_FORWARD, TopAbs_REVERSED
from OCP.TopoDS import TopoDS_Edge, TopoDS_Face, TopoDS_Shape, TopoDS_Vertex, TopoDS_Wire

try:  # OCP 8.0 (polarcad.occt.compat holds the 1-d arrays; these 2-d ones are needed here only)
    from OCP.collections import Array2_double as _RealGrid
    from OCP.collections import Array2_gp_Pnt as _PointGrid
except ImportError:  # OCP 7.9
    from OCP.TColgp import TColgp_Array2OfPnt as _PointGrid
    from OCP.TColStd import TColStd_Array2OfReal as _RealGrid

__all__ = [
    "Surface", "pole_grid", "weight_grid", "exportable_surface", "surface_to_occt", "surface_from_occt",
    "IsoEdges", "iso_edges", "to_topods_face", "is_valid", "is_surface_source"]  # fmt: skip

Surface = BezierSurface | BSplineSurface

_BUILDER = BRep_Builder()


def pole_grid(points: np.ndarray) -> Any:
    """A 1-based OCCT 2-d array of gp_Pnt from ``(k, l, 3)`` float64 points (``Pole(i, j)`` = points[i - 1, j - 1]).

    >>> pole_grid(np.arange(12.0).reshape(2, 2, 3)).Value(2, 1).Z()
    8.0
    """
    rows, columns = points.shape[:2]
    grid = _PointGrid(1, rows, 1, columns)
    point = gp_Pnt()
    for i, row in enumerate(points.tolist(), start=1):
        for j, (x, y, z) in enumerate(row, start=1):
            point.SetCoord(x, y, z)
            grid.SetValue(i, j, point)
    return grid


def weight_grid(weights: np.ndarray) -> Any:
    """A 1-based OCCT 2-d array of reals from a ``(k, l)`` float64 array.

    >>> weight_grid(np.array([[1.0, 2.0], [3.0, 4.0]])).Value(1, 2)
    2.0
    """
    rows, columns = weights.shape
    grid = _RealGrid(1, rows, 1, columns)
    for i, row in enumerate(weights.tolist(), start=1):
        for j, value in enumerate(row, start=1):
            grid.SetValue(i, j, value)
    return grid


def _direction_curve(surface: Surface, direction: str) -> BezierCurve | BSplineCurve:
    """The surface's poles as one polynomial curve in ``direction`` (rows of poles as points), for the curve checks."""
    points = surface.points if direction == "u" else surface.points.transpose(1, 0, 2)
    rows = np.ascontiguousarray(points).reshape(points.shape[0], -1)
    if isinstance(surface, BezierSurface):
        return BezierCurve(rows)
    return BSplineCurve(rows, surface.u_knots if direction == "u" else surface.v_knots)


def _occt_surface_weights(surface: Surface, what: str) -> np.ndarray | None:
    """:func:`occt_weights`' ratio check and power-of-two scaling, on the weights as one curve's (points 0: no other limit)."""
    if surface.weights is None:
        return None
    flat = np.asarray(surface.weights, dtype=float).ravel()
    scaled = occt_weights(BezierCurve(np.zeros((flat.size, 1)), flat), what)
    assert scaled is not None  # a rational curve's weights
    return scaled.reshape(surface.weights.shape)


def exportable_surface(surface: Any, what: str = "the surface") -> tuple[Surface, np.ndarray | None]:
    """``surface`` as a float64 3-d surface OCCT can hold, and the weights OCCT gets (None: polynomial), or a clear error.

    >>> from fractions import Fraction
    >>> lifted, weights = exportable_surface(BezierSurface([[[0, 0], [0, 1]], [[1, 0], [1, Fraction(1, 3)]]]))
    >>> lifted.points[1, 1].tolist(), weights is None
    ([1.0, 0.3333333333333333, 0.0], True)
    >>> exportable_surface(BezierSurface(np.zeros((27, 2, 3))))
    Traceback (most recent call last):
    ...
    polarcad.errors.DegreeLimitError: OCCT takes Bezier surfaces of degree at most 25 in each direction (26 poles per span), got
    degree 26 in u; split the surface in u (split_u keeps the degree) into patches of at most 26 rows of poles
    """
    if not isinstance(surface, (BezierSurface, BSplineSurface)):
        raise UnsupportedCurveError(f"{what} must be a polarcad.BezierSurface or BSplineSurface, got {type_name(surface)}")
    kind = "Bezier" if isinstance(surface, BezierSurface) else "B-spline"
    for direction, degree in zip("uv", surface.degrees, strict=True):
        if degree > MAX_DEGREE:
            raise DegreeLimitError(
                f"OCCT takes {kind} surfaces of degree at most {MAX_DEGREE} in each direction ({MAX_DEGREE + 1} poles per "
                f"span), got degree {degree} in {direction}; split the surface in {direction} (split_{direction} keeps the "
                f"degree) into patches of at most {MAX_DEGREE + 1} rows of poles"
            )
        if degree == 0:
            raise DegenerateCurveError(
                f"{what} has degree 0 in {direction} (a single row of poles: a curve, not a surface): OCCT needs degree >= 1 "
                "in each direction"
            )
    if surface.dim not in (2, 3):
        raise InvalidCurveError(f"OCCT surfaces live in 3D: expected dim 2 (lifted to z = 0) or 3, got dim {surface.dim}")
    result = surface.to_float()
    if result.dim == 2:
        points = np.zeros((*result.points.shape[:2], 3))
        points[:, :, :2] = result.points
        result = type(result)._trusted(points, result.weights, False, *result._extras())
    for direction in "uv":
        occt_weights(_direction_curve(result, direction), f"{what} in {direction} (its rows of poles as one curve)")
    return result, _occt_surface_weights(result, what)


def _geom_of(surface: Surface, weights: np.ndarray | None) -> Geom_BezierSurface | Geom_BSplineSurface:
    poles = pole_grid(np.asarray(surface.points))
    if isinstance(surface, BezierSurface):
        return Geom_BezierSurface(poles) if weights is None else Geom_BezierSurface(poles, weight_grid(weights))
    from polarcad.occt import compat

    arrays = []
    for knots in (surface.u_knots, surface.v_knots):
        values, counts = np.unique(np.asarray(knots, dtype=float), return_counts=True)
        arrays.append((compat.real_array(values), compat.integer_array(counts)))
    (u_values, u_counts), (v_values, v_counts) = arrays
    degrees = surface.degrees
    if weights is None:
        return Geom_BSplineSurface(poles, u_values, v_values, u_counts, v_counts, *degrees)
    return Geom_BSplineSurface(poles, weight_grid(weights), u_values, v_values, u_counts, v_counts, *degrees)


def surface_to_occt(surface: Surface) -> Geom_BezierSurface | Geom_BSplineSurface:
    """The OCCT surface with the surface's poles, weights and knots, bit for bit.

    A :class:`~polarcad.BezierSurface` gives a ``Geom_BezierSurface``, a :class:`~polarcad.BSplineSurface`
    a ``Geom_BSplineSurface`` (distinct knots and multiplicities per direction). Degrees 1 to 25 each
    way, dim 2 (lifted to z = 0) or 3; the checks of :func:`exportable_surface`.

    Float64 agreement of OCCT's ``Value`` with polarcad's ``evaluate`` (tests/occt/test_surfaces.py,
    Bezier and B-spline, degrees 1..25 each way, rational or not, 11 x 11 grids, both stacks): within
    2 (m + n) eps S(u, v), S the evaluation of the absolute homogeneous poles (the running-error scale)
    plus |value| times that of the weights, divided by the weight; measured worst 0.90 (m + n) eps S.

    Raises
    ------
    DegreeLimitError
        A degree above 25 (the message names the direction).
    DegenerateCurveError
        Degree 0 in a direction.
    UnsupportedCurveError
        Not a polarcad surface.

    Examples
    --------
    >>> geom = surface_to_occt(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
    >>> geom.NbUPoles(), geom.NbVPoles(), geom.Pole(2, 2).Z()
    (2, 2, 1.0)
    """
    return _geom_of(*exportable_surface(surface))


def _on_domain(surface: Surface, box: surface_kinds.Rectangle) -> surface_kinds.Rectangle:
    """Bounds within 4 ulps of the domain moved onto it (as :func:`convert.clamp_to_domain`); a Bezier's past it refused."""
    domains = ((0.0, 1.0), (0.0, 1.0)) if isinstance(surface, BezierSurface) else (surface.u_domain, surface.v_domain)
    (u_low, u_high), (v_low, v_high) = ((float(low), float(high)) for low, high in domains)
    u0, u1 = maps.on_range(np.array([box.u0, box.u1]), u_low, u_high).tolist()
    v0, v1 = maps.on_range(np.array([box.v0, box.v1]), v_low, v_high).tolist()
    if isinstance(surface, BezierSurface) and not (0.0 <= u0 and u1 <= 1.0 and 0.0 <= v0 and v1 <= 1.0):
        raise InvalidParameterError(f"bounds must lie in a Bezier surface's domain [0, 1] x [0, 1], got ({u0!r}, {u1!r}, "
                                    f"{v0!r}, {v1!r}); pass extrapolate=True to extend the surface")
    return surface_kinds.Rectangle(u0, u1, v0, v1)


def surface_from_occt(obj: Any, bounds: Any = None, extrapolate: bool = False) -> Surface:
    """The polarcad surface of an OCCT surface or face, over its native parameters.

    ``obj``: a ``Geom_BezierSurface`` or ``Geom_BSplineSurface`` (itself, bit for bit, unless
    ``bounds`` are given), an analytic surface (:mod:`polarcad.occt.surface_kinds`: an exact rational
    B-spline surface), a ``Geom_RectangularTrimmedSurface`` over one (its bounds) or a ``TopoDS_Face``
    (its surface, location applied, over its ``BRepTools::UVBounds``). ``bounds`` (u0, u1, v0, v1),
    increasing, replace those rectangles: a Bezier surface then gives its ``patch``, a B-spline its
    ``trim`` (``extrapolate``: past its domain; bounds within 4 ulps of the domain are the domain).
    The face's orientation is not applied: the surface runs as its geometry does.

    Raises
    ------
    UnsupportedCurveError
        Another kind of object or surface (an offset surface, ...).
    InvalidParameterError
        Bounds that are not finite and increasing, or outside what the surface has.
    InvalidCurveError
        NaN or infinite poles, knots or weights, non-positive weights.

    Examples
    --------
    >>> geom = surface_to_occt(BezierSurface([[[0.0, 0.0], [1.0, 0.0]], [[2.0, 0.0], [3.0, 1.0]]]))
    >>> surface_from_occt(geom).points[:, :, 0].tolist(), surface_from_occt(geom, (0.0, 0.5, 0.0, 1.0)).points[1, 0].tolist()
    ([[0.0, 1.0], [2.0, 3.0]], [1.0, 0.0, 0.0])
    """
    check_flag(extrapolate, "extrapolate")
    geom, face_bounds = surface_kinds.native_surface(obj)
    asked = face_bounds if bounds is None else surface_kinds.rectangle(geom, bounds)
    if not isinstance(geom, (Geom_BezierSurface, Geom_BSplineSurface)):
        return surface_kinds.analytic_surface(geom, asked)
    surface = surface_kinds.read_surface(geom, asked)  # a periodic surface over the period holding ``asked``
    if asked is None:
        return surface
    box = asked if extrapolate else _on_domain(surface, asked)
    if isinstance(surface, BezierSurface):
        return surface if box == (0.0, 1.0, 0.0, 1.0) else surface.patch(*box)
    if (box.u0, box.u1) == surface.u_domain and (box.v0, box.v1) == surface.v_domain:
        return surface
    return surface.trim(*box, extrapolate=extrapolate)


# ---------------------------------------------------------------------------------------------- faces


class IsoEdges(NamedTuple):
    """The four boundary iso-curve edges of a surface (None where the side collapses to a point)."""

    u0: TopoDS_Edge | None
    """S(u0, v), v running over the v domain."""
    u1: TopoDS_Edge | None
    v0: TopoDS_Edge | None
    """S(u, v0), u running over the u domain."""
    v1: TopoDS_Edge | None


class _Side(NamedTuple):
    curve: BezierCurve | BSplineCurve
    fixed: str  # "u" or "v": the parameter held at the side
    value: float
    first: float
    last: float
    degenerate: bool


def _boundary(surface: Surface, fixed: str, at_end: bool) -> BezierCurve | BSplineCurve:
    """The exact iso-curve on a side: the boundary row of poles (clamped) or the iso at the domain end."""
    if isinstance(surface, BSplineSurface) and not surface.is_clamped:
        domain = surface.u_domain if fixed == "u" else surface.v_domain
        return surface.iso_u(domain[at_end]) if fixed == "u" else surface.iso_v(domain[at_end])
    index = -1 if at_end else 0
    points = surface.points[index] if fixed == "u" else surface.points[:, index]
    weights = None if surface.weights is None else (surface.weights[index] if fixed == "u" else surface.weights[:, index])
    if isinstance(surface, BezierSurface):
        return BezierCurve(points, weights)
    return BSplineCurve(points, surface.v_knots if fixed == "u" else surface.u_knots, weights)


def _sides(surface: Surface) -> list[_Side]:
    """The sides in the wire's order: v = v0 (u rising), u = u1 (v rising), v = v1, u = u0 (both run back)."""
    (u0, u1), (v0, v1) = ((0.0, 1.0), (0.0, 1.0)) if isinstance(surface, BezierSurface) else (
        tuple(float(value) for value in surface.u_domain), tuple(float(value) for value in surface.v_domain))
    sides = []
    for fixed, value, at_end, (first, last) in (("v", v0, False, (u0, u1)), ("u", u1, True, (v0, v1)),
                                                ("v", v1, True, (u0, u1)), ("u", u0, False, (v0, v1))):
        curve = _boundary(surface, fixed, at_end)
        points = np.asarray(curve.points)
        degenerate = float(np.sqrt(((points - points[0]) ** 2).sum(axis=1)).max()) <= CONFUSION
        sides.append(_Side(curve, fixed, value, first, last, degenerate))
    if all(side.degenerate for side in sides):
        raise DegenerateCurveError("the surface is a single point (every side lies within Precision::Confusion): no face")
    for axis, name in ((0, "u"), (1, "v")):  # e.g. a patch with a == b: BRepCheck passes its zero-area face
        if all(bool((a == np.take(a, [0], axis=axis)).all()) for a in (surface.points, surface.weights) if a is not None):
            raise DegenerateCurveError(f"the surface does not depend on {name} (the same poles and weights along {name}): a curve, no face")
    return sides


def _corners(surface: Surface, sides: list[_Side]) -> list[np.ndarray]:
    """The corner points (u0, v0), (u1, v0), (u1, v1), (u0, v1): the corner poles, or the ends of unclamped isos."""
    def ends(curve: BezierCurve | BSplineCurve) -> tuple[np.ndarray, np.ndarray]:
        if isinstance(curve, BSplineCurve) and not curve.is_clamped:
            start, end = curve.evaluate(np.array(curve.domain, dtype=float))
            return start, end
        return curve.points[0], curve.points[-1]

    bottom, top = ends(sides[0].curve), ends(sides[2].curve)
    return [np.asarray(point, dtype=float) for point in (bottom[0], bottom[1], top[1], top[0])]


def _distance(p: Any, q: np.ndarray) -> float:
    return float(np.sqrt(((np.asarray(xyz(p)) - q) ** 2).sum()))


def _vertices(sides: list[_Side], corners: list[np.ndarray], geom: Any) -> list[TopoDS_Vertex]:
    """One vertex per corner, shared across a degenerate side and between corners within ``Precision::Confusion``."""
    group = list(range(4))
    for k, side in enumerate(sides):
        following = (k + 1) % 4
        if side.degenerate or float(np.sqrt(((corners[k] - corners[following]) ** 2).sum())) <= CONFUSION:
            old, new = max(group[k], group[following]), min(group[k], group[following])
            group = [new if g == old else g for g in group]
    adaptor = GeomAdaptor_Surface(geom)
    (u0, u1), (v0, v1) = (sides[0].first, sides[0].last), (sides[1].first, sides[1].last)
    parameters = [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    vertices: dict[int, TopoDS_Vertex] = {}
    for root in sorted(set(group)):
        point = corners[root]
        members = [k for k in range(4) if group[k] == root]
        gap = max(max(_distance(adaptor.Value(*parameters[k]), point), float(np.sqrt(((corners[k] - point) ** 2).sum())))
                  for k in members)
        for k in members:  # a collapsed side's poles all lie within its vertex's tolerance
            for side in (sides[k], sides[k - 1]):
                if side.degenerate:
                    gap = max(gap, float(np.sqrt(((np.asarray(side.curve.points) - point) ** 2).sum(axis=1)).max()))
        vertex = TopoDS_Vertex()
        _BUILDER.MakeVertex(vertex, gp_Pnt(*point.tolist()), max(CONFUSION, 2.0 * gap))
        vertices[root] = vertex
    return [vertices[group[k]] for k in range(4)]


def _pcurve(side: _Side) -> Geom2d_Line:
    """The side's straight line in (u, v), its parameter the edge's (u or v itself)."""
    if side.fixed == "v":
        return Geom2d_Line(gp_Pnt2d(0.0, side.value), gp_Dir2d(1.0, 0.0))
    return Geom2d_Line(gp_Pnt2d(side.value, 0.0), gp_Dir2d(0.0, 1.0))


_CONTROL = 23
"""How many parameters ``BRepCheck_Edge`` compares the curve and the surface at (``BRepLib_ValidateEdge``: 22 steps)."""


def _deviation(curve: Any, geom: Any, side: _Side) -> float:
    """The largest |C(t) - S(pcurve(t))| at BRepCheck's 23 parameters ((22 - i) first + i last) / 22, both through adaptors."""
    value, at = GeomAdaptor_Curve(curve).Value, GeomAdaptor_Surface(geom).Value
    first, last, fixed, count = side.first, side.last, side.value, _CONTROL - 1
    worst = 0.0
    for i in range(_CONTROL):
        t = ((count - i) * first + i * last) / count
        worst = max(worst, value(t).Distance(at(t, fixed) if side.fixed == "v" else at(fixed, t)))
    return worst


def _edge(side: _Side, twin: _Side | None, face: TopoDS_Face, geom: Any, start: TopoDS_Vertex, end: TopoDS_Vertex) -> TopoDS_Edge:
    """The side's edge on ``face``: its exact iso-curve (or none: degenerated), its p-curve(s), the corner vertices."""
    edge = TopoDS_Edge()
    tolerance = CONFUSION
    if side.degenerate:
        _BUILDER.MakeEdge(edge)
        _BUILDER.Degenerated(edge, True)
    else:
        curve = convert.to_occt(side.curve)
        tolerance = max(CONFUSION, 2.0 * _deviation(curve, geom, side))
        _BUILDER.MakeEdge(edge, curve, tolerance)
        ends = GeomAdaptor_Curve(curve)
        for vertex, t in ((start, side.first), (end, side.last)):  # the vertex covers OCCT's end of the curve too
            _BUILDER.UpdateVertex(vertex, max(CONFUSION, 2.0 * ends.Value(t).Distance(BRep_Tool.Pnt_s(vertex))))
    if twin is None:
        _BUILDER.UpdateEdge(edge, _pcurve(side), face, tolerance)
    else:  # a seam: the first p-curve for the edge FORWARD in the face (this side), the second REVERSED (its twin)
        _BUILDER.UpdateEdge(edge, _pcurve(side), _pcurve(twin), face, tolerance)
    _BUILDER.Add(edge, start.Oriented(TopAbs_FORWARD))
    _BUILDER.Add(edge, end.Oriented(TopAbs_REVERSED))
    _BUILDER.Range(edge, side.first, side.last)
    return edge


def to_topods_face(surface: Surface) -> TopoDS_Face:
    """An untrimmed ``TopoDS_Face`` on the whole surface whose boundary edges carry its exact iso-curves.

    The face of ``BRepBuilderAPI_MakeFace(surface_to_occt(surface), Precision::Confusion())``
    (natural restriction, the whole domain, normal S_u x S_v), its four sides built by polarcad
    (module docstring): each edge's curve has the boundary row's poles bit for bit, its vertices the
    exact corner poles, its p-curve the side's line in (u, v); a side within ``Precision::Confusion``
    of a point is a degenerated edge (one vertex), a side equal to its opposite a seam. Edge
    tolerances: max(``Precision::Confusion``, twice the deviation OCCT's adaptors measure between the
    curve and the surface at the 23 parameters ``BRepCheck_Edge`` checks); vertex tolerances likewise cover the corner. Valid for
    ``BRepCheck_Analyzer`` in both stacks (tests/occt/test_surfaces.py: 70 of 70 faces, random Bezier
    and B-spline surfaces (clamped or not) of degrees 1..25, rational or not, spheres, tori, cones with
    their apex, collapsed rows; OCCT's own ``BRepBuilderAPI_MakeFace`` on the same surfaces: 50 of 70).

    Raises
    ------
    DegenerateCurveError
        Degree 0 in a direction, a surface that is a single point, or one that does not depend on u (or v).
    DegreeLimitError, InvalidCurveError, NumericalOverflowError, UnsupportedCurveError
        As :func:`surface_to_occt`.

    Examples
    --------
    >>> face = to_topods_face(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
    >>> is_valid(face)
    True
    """
    return _face(surface)[0]


def _face(surface: Any) -> tuple[TopoDS_Face, list[TopoDS_Edge | None]]:
    """:func:`to_topods_face`'s face and each side's edge (None: degenerated), in :func:`_sides`' order, as its curve runs."""
    exported, weights = exportable_surface(surface)
    geom = _geom_of(exported, weights)
    sides = _sides(exported)
    vertices = _vertices(sides, _corners(exported, sides), geom)
    face = TopoDS_Face()
    _BUILDER.MakeFace(face, geom, CONFUSION)
    seams = {}  # the side that reuses an edge -> the side that made it (its FORWARD use)
    if not sides[1].degenerate and sides[1].curve == sides[3].curve:
        seams[3] = 1
    if not sides[0].degenerate and sides[0].curve == sides[2].curve:
        seams[2] = 0
    wire = TopoDS_Wire()
    _BUILDER.MakeWire(wire)
    made: dict[int, TopoDS_Edge] = {}
    for k, side in enumerate(sides):
        if k in seams:
            edge = made[seams[k]]
        else:
            twin = next((sides[t] for t, owner in seams.items() if owner == k), None)
            start, end = (vertices[k], vertices[k + 1]) if k < 2 else (vertices[(k + 1) % 4], vertices[k])
            edge = made[k] = _edge(side, twin, face, geom, start, end)
        _BUILDER.Add(wire, edge.Oriented(TopAbs_FORWARD if k < 2 else TopAbs_REVERSED))
    wire.Closed(True)
    _BUILDER.Add(face, wire)
    _BUILDER.NaturalRestriction(face, True)
    return face, [None if side.degenerate else made[seams.get(k, k)] for k, side in enumerate(sides)]


def iso_edges(obj: Any) -> IsoEdges:
    """The exact edges of a surface's (or face's) four boundary iso-curves: the edges of its :func:`to_topods_face`.

    ``obj``: a polarcad surface, or what :func:`surface_from_occt` takes (a face: its surface over its
    UV bounds). Each edge runs as its iso-curve does (u or v rising), its curve the boundary row of
    poles bit for bit, its vertices the corner poles shared with its neighbours; a side whose ends lie
    within ``Precision::Confusion`` is a closed edge (one vertex), a seam one edge for both sides, a
    side that collapses to a point None.

    >>> sides = iso_edges(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
    >>> [edge is not None for edge in sides]
    [True, True, True, True]
    """
    surface = obj if isinstance(obj, (BezierSurface, BSplineSurface)) else surface_from_occt(obj)
    v0, u1, v1, u0 = _face(surface)[1]
    return IsoEdges(u0, u1, v0, v1)


def is_valid(shape: Any) -> bool:
    """``BRepCheck_Analyzer(shape).IsValid()``.

    >>> is_valid(to_topods_face(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]])))
    True
    """
    return bool(BRepCheck_Analyzer(shape).IsValid())


def is_surface_source(obj: Any) -> bool:
    """Whether ``obj`` is what :func:`surface_from_occt` reads: a ``Geom_Surface`` or a (non-null) face.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> is_surface_source(surface_to_occt(BezierSurface(np.zeros((2, 2, 3))))), is_surface_source(BRepPrimAPI_MakeBox(1, 1, 1).Shape())
    (True, False)
    """
    if isinstance(obj, Geom_Surface):
        return True
    return isinstance(obj, TopoDS_Shape) and not obj.IsNull() and obj.ShapeType() == TopAbs_FACE
