"""polarcad curves <-> OCCT geometry (``Geom_BezierCurve``, ``Geom_TrimmedCurve``, edges).

Conventions
-----------
* OCCT curves live in 3D: a polarcad curve of dim 1 or 2 is embedded with the
  missing coordinates 0 (x -> (x, 0, 0), (x, y) -> (x, y, 0)); curves read back
  from OCCT have dim 3.
* OCCT computes in float64: an exact (Fraction) curve is rounded to the nearest
  float64 first (:meth:`polarcad.BezierCurve.to_float`).
* OCCT's limit is degree 25 (``Geom_BezierCurve::MaxDegree``, 26 poles);
  polarcad exports degree 25 and refuses more with :class:`~polarcad.DegreeLimitError`
  (``degree_tolerance=`` of ``polarcad.to_occt``: degree-25 pieces, bound returned).
* Every value is checked before OCCT sees it (OCCT accepts NaN poles silently,
  and ``Geom_TrimmedCurve(c, NaN, x)`` never returns), against OCCT's own rules and the
  limits beyond which OCCT's evaluation overflows (:func:`exportable`, issue 14): pole
  coordinates at most :data:`~polarcad.occt.helpers.MAX_COORDINATE` (1e150) in magnitude,
  weights within a ratio of :data:`~polarcad.occt.helpers.MAX_OCCT_WEIGHT_RATIO` (1e12), distinct
  knots farther apart than OCCT's ``Epsilon(|knot|)``
  (:func:`~polarcad.occt.helpers.knot_spacing_problem`).
* Weights are exported as the curve's, unless the largest lies outside [2^-64, 2^64]: then
  all are scaled by the one power of two that puts the largest in [1, 2) (exact: the same
  curve), so that OCCT never sees a weight at or below ``gp::Resolution()`` (DBL_MIN) nor
  products w P near float64's limits.

Curve kinds read from OCCT, and how their native parameter maps
---------------------------------------------------------------
=====================  ==========================================================
``Geom_BezierCurve``   itself; parameter [0, 1]
``Geom_BSplineCurve``  itself, same knots (a periodic curve is unperiodized exactly)
``Geom_Line``          a degree-1 Bezier curve; the native parameter u maps
                       affinely: the piece on [a, b] is (1 - s) a + s b
``Geom_Parabola``      a degree-2 Bezier curve; u maps affinely, as for lines
``Geom_Circle``,       a rational quadratic B-spline: the arc [a, b] cut into
``Geom_Ellipse``       n = ceil(|b - a| / (pi/2)) equal angles, knots at those
                       angles. The B-spline's parameter equals the native angle
                       at every knot and at the middle of every piece; between,
                       tan((u - m) / 2) = tan(h / 2) (2 s - 1) exactly
                       (:class:`polarcad.occt.positions.ParameterMap`)
``Geom_Hyperbola``     as circles, with pieces of at most 1 in the native u
=====================  ==========================================================

End points of a piece are OCCT's own ``Value`` at a and b, bit for bit.
Offset curves and other kinds are not polynomial or rational: a clear error.

A range a few ulps past a non-periodic B-spline's domain (OCCT's STEP reader
makes them) is clamped to the domain: see :func:`clamp_to_domain`.

Longer than 500 lines because the plain path of the edges (``_plain_bezier_poles``)
repeats :func:`exportable`'s checks in one pass and must sit beside them: a change to
one that is not made to the other would let a curve OCCT cannot hold through.
"""

from __future__ import annotations

import math
import threading
from typing import Any, Literal, NamedTuple

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import (
    DegenerateCurveError,
    DegreeLimitError,
    InvalidCurveError,
    InvalidParameterError,
    UnsupportedCurveError,
)
from polarcad.occt import compat, helpers, pieces
from polarcad.occt.helpers import MAX_DEGREE, type_name, xyz
from polarcad.occt.limits import occt_weights

from OCP.BRep import BRep_Tool
from OCP.Geom import (
    Geom_BezierCurve,
    Geom_BSplineCurve,
    Geom_Circle,
    Geom_Curve,
    Geom_Ellipse,
    Geom_Hyperbola,
    Geom_Line,
    Geom_Parabola,
    Geom_TrimmedCurve,
)
from OCP.gp import gp_Pnt
from OCP.TopAbs import TopAbs_EDGE, TopAbs_REVERSED
from OCP.TopoDS import TopoDS_Shape

__all__ = [
    "MAX_DEGREE", "DOMAIN_ULPS", "Clamp", "to_occt", "geom_of", "from_occt", "read_bezier", "native_curve",
    "clamp_to_domain", "piece", "exportable", "occt_weights", "is_reversed",
]  # fmt: skip

Curve = BezierCurve | BSplineCurve


SUPPORTED = (
    "a Geom_BezierCurve, Geom_BSplineCurve, Geom_Line, Geom_Circle, Geom_Ellipse, Geom_Parabola or "
    "Geom_Hyperbola, a Geom_TrimmedCurve over one, or a TopoDS_Edge whose curve is one"
)


def exportable(curve: Any, what: str = "the curve") -> Curve:
    """``curve`` as a float64 curve that OCCT can hold and evaluate, or a clear error.

    Degree 1 to 25, dim 1 to 3, and the limits of :func:`occt_weights` (pole coordinates at most
    1e150 in magnitude, weights within a ratio of 1e12, knots farther apart than OCCT's resolution).

    >>> from fractions import Fraction
    >>> import polarcad
    >>> exportable(polarcad.BezierCurve([[Fraction(1, 3)], [1]])).points.tolist()
    [[0.3333333333333333], [1.0]]
    >>> exportable(polarcad.BezierCurve([[0.0], [1e200]]))
    Traceback (most recent call last):
    ...
    polarcad.errors.NumericalOverflowError: the curve's control point 1 has a coordinate of magnitude 1e+200: expected at most
    1e+150 (polarcad.occt.helpers.MAX_COORDINATE), beyond which OCCT's evaluation overflows (its distances square the coordinates)
    """
    if not isinstance(curve, (BezierCurve, BSplineCurve)):
        raise UnsupportedCurveError(f"{what} must be a polarcad.BezierCurve or BSplineCurve, got {type_name(curve)}")
    kind = "Bezier" if isinstance(curve, BezierCurve) else "B-spline"
    if curve.degree > MAX_DEGREE:
        raise DegreeLimitError(
            f"OCCT takes {kind} curves of degree at most {MAX_DEGREE} ({MAX_DEGREE + 1} control points per span), "
            f"got degree {curve.degree}; split the data the curve came from into pieces of at most "
            f"{MAX_DEGREE + 1} control points (splitting a curve keeps its degree), or pass degree_tolerance=<distance> "
            "(polarcad.to_occt, to_topods_edge, the adapters' to_edge) to export it as degree-25 pieces within that "
            "distance, with the certified bound returned"
        )
    if curve.degree == 0:
        raise DegenerateCurveError(
            f"{what} is a single point (degree 0): OCCT needs a curve of degree >= 1 (at least 2 control points)"
        )
    if curve.dim > 3:
        raise InvalidCurveError(f"OCCT curves live in 3D: expected dim 1, 2 or 3, got dim {curve.dim}")
    result = curve.to_float()
    occt_weights(result, what)
    return result


def _points_3d(curve: Curve) -> np.ndarray:
    if curve.dim == 3:
        return curve.points
    points = np.zeros((curve.points.shape[0], 3))
    points[:, : curve.dim] = curve.points
    return points


_SCRATCH = threading.local()
"""Per thread: one ``gp_Pnt`` and one pole array per number of poles, refilled by :func:`_plain_bezier_poles`.

``Geom_BezierCurve`` copies its poles and ``BRep_Builder::MakeVertex`` its point (held by
tests/occt/test_convert.py): the scratch objects are free again once the curve or vertex is made. They spare an
edge of a cubic piece two of its dozen OCCT objects (issue 17).
"""


def _plain_bezier_poles(curve: Any) -> tuple[Any, list[float], list[float], gp_Pnt] | None:
    """A plain curve's poles in this thread's scratch array, its 3D end points, the scratch point (at the last pole); None: not plain.

    Plain: :func:`exportable` returns the curve itself and :func:`occt_weights` passes it with None.
    The case: a float64 polynomial :class:`BezierCurve` of degree 1 to 25 and dim 1 to 3 whose
    coordinates are all at most :data:`~polarcad.occt.helpers.MAX_COORDINATE` (1e150) in magnitude
    (NaN fails the comparison). For such a curve the other checks of :func:`occt_weights` always
    hold: its knots [0, 1] lie below ``Precision::IsInfinite`` and its derivative scale
    max|P| (2 d / 1)^d is at most 1e150 * 50^25 = 8.9e192 <= ``MAX_DERIVATIVE_SCALE`` (1e300; held
    by tests/occt/test_convert.py). Checked and copied in one pass over the points' ``tolist`` rows,
    without the numpy calls of the general checks, which cost an edge of a cubic piece more than
    OCCT's own work (issue 17); the poles are :func:`geom_of`'s bit for bit (dims 1 and 2 embedded
    with zeros). The array and point are only good until this thread's next call: make the curve
    (``Geom_BezierCurve(poles)`` copies them) before anything else.

    >>> poles, start, end, point = _plain_bezier_poles(BezierCurve([[0.0, 1.0], [2.0, 3.0]]))
    >>> poles.Value(2).Y(), start, end, point.X()
    (3.0, [0.0, 1.0, 0.0], [2.0, 3.0, 0.0], 2.0)
    >>> _plain_bezier_poles(BezierCurve([[0.0], [1e200]])) is None  # exportable's error comes from the general path
    True
    """
    if type(curve) is not BezierCurve or curve.is_exact or curve.weights is not None:
        return None
    points = curve.points
    count, dim = points.shape
    if not 2 <= count <= MAX_DEGREE + 1 or points.dtype != np.float64 or not 1 <= dim <= 3:
        return None
    try:
        point, arrays = _SCRATCH.point, _SCRATCH.arrays
    except AttributeError:
        point, arrays = _SCRATCH.point, _SCRATCH.arrays = gp_Pnt(), {}
    poles = arrays.get(count)
    if poles is None:
        poles = arrays[count] = compat._PointArray(1, count)
    move, put = point.SetCoord, poles.SetValue
    limit, index = helpers.MAX_COORDINATE, 1
    rows: list[list[float]] = points.tolist()
    if dim == 3:
        for x, y, z in rows:
            if not (-limit <= x <= limit and -limit <= y <= limit and -limit <= z <= limit):
                return None
            move(x, y, z)
            put(index, point)
            index += 1
        return poles, rows[0], rows[-1], point
    if dim == 2:
        for x, y in rows:
            if not (-limit <= x <= limit and -limit <= y <= limit):
                return None
            move(x, y, 0.0)
            put(index, point)
            index += 1
        return poles, [*rows[0], 0.0], [*rows[-1], 0.0], point
    for (x,) in rows:
        if not -limit <= x <= limit:
            return None
        move(x, 0.0, 0.0)
        put(index, point)
        index += 1
    return poles, [rows[0][0], 0.0, 0.0], [rows[-1][0], 0.0, 0.0], point


def geom_of(curve: Curve) -> Geom_BezierCurve | Geom_BSplineCurve:
    """The OCCT curve of a curve that :func:`exportable` already returned (embedded in 3D).

    >>> import polarcad
    >>> geom_of(polarcad.BezierCurve([[0.0, 1.0], [2.0, 3.0]])).Pole(2).Y()
    3.0
    """
    weights = occt_weights(curve)
    points = compat.point_array(_points_3d(curve))
    if isinstance(curve, BezierCurve):
        if weights is None:
            return Geom_BezierCurve(points)
        return Geom_BezierCurve(points, compat.real_array(weights))
    values, counts = np.unique(curve.knots, return_counts=True)
    knots, multiplicities = compat.real_array(values), compat.integer_array(counts)
    if weights is None:
        return Geom_BSplineCurve(points, knots, multiplicities, curve.degree)
    return Geom_BSplineCurve(points, compat.real_array(weights), knots, multiplicities, curve.degree)


def to_occt(curve: Curve) -> Geom_BezierCurve | Geom_BSplineCurve:
    """The OCCT curve with the curve's poles, weights and knots, bit for bit.

    A :class:`BezierCurve` gives a ``Geom_BezierCurve`` (rational when
    weighted), a :class:`BSplineCurve` a ``Geom_BSplineCurve`` (distinct knots
    and multiplicities).

    Parameters
    ----------
    curve : BezierCurve or BSplineCurve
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
    >>> spline = polarcad.to_occt(polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1]))
    >>> spline.NbKnots(), spline.Multiplicity(2)
    (3, 1)
    """
    return geom_of(exportable(curve))


def read_bezier(geom: Geom_BezierCurve) -> BezierCurve:
    """The polarcad Bezier curve with a ``Geom_BezierCurve``'s poles and weights, bit for bit (checked).

    >>> import polarcad
    >>> read_bezier(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))).points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    try:
        return BezierCurve(helpers.poles(geom), helpers.weights(geom))
    except InvalidCurveError as error:
        raise InvalidCurveError(f"the Geom_BezierCurve does not make a curve: {error}") from None


def _read_bspline(geom: Geom_BSplineCurve) -> BSplineCurve:
    if geom.IsPeriodic():  # unperiodize a copy: the same poles, knots laid out over one period
        geom = geom.Copy()
        geom.SetNotPeriodic()
    try:
        return BSplineCurve(helpers.poles(geom), helpers.knot_vector(geom), helpers.weights(geom))
    except InvalidCurveError as error:
        raise InvalidCurveError(f"the Geom_BSplineCurve does not make a curve: {error}") from None


def _check_range(first: float, last: float, what: str) -> None:
    if not (math.isfinite(first) and math.isfinite(last)):
        raise InvalidParameterError(f"{what} must have a finite parameter range, got [{first}, {last}]")


def native_curve(obj: Any) -> tuple[Any, float | None, float | None]:
    """The untrimmed OCCT curve under ``obj`` and the range ``obj`` uses of it (None: the curve's own).

    ``obj``: a Geom curve, a ``Geom_TrimmedCurve`` (its trim) or a
    ``TopoDS_Edge`` (its range, location applied); a build123d or CadQuery
    edge is unwrapped first by :mod:`polarcad.interop` (this layer knows no framework).

    >>> import polarcad
    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    >>> geom = polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))
    >>> native_curve(geom)[1:], native_curve(BRepBuilderAPI_MakeEdge(geom, 0.25, 0.5).Edge())[1:]
    ((None, None), (0.25, 0.5))
    """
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
        basis, _, _ = native_curve(geom)
        return basis, first, last
    if isinstance(obj, Geom_TrimmedCurve):
        first, last = obj.FirstParameter(), obj.LastParameter()
        _check_range(first, last, "the Geom_TrimmedCurve")
        basis, _, _ = native_curve(obj.BasisCurve())
        return basis, first, last
    if isinstance(obj, (Geom_BezierCurve, Geom_BSplineCurve, Geom_Line, Geom_Circle, Geom_Ellipse, Geom_Parabola, Geom_Hyperbola)):
        return obj, None, None
    if isinstance(obj, Geom_Curve):
        raise UnsupportedCurveError(
            f"{type_name(obj)} is not a polynomial or rational curve: polarcad converts {SUPPORTED}"
        )
    raise UnsupportedCurveError(f"expected {SUPPORTED}, got {type_name(obj)}")


DOMAIN_ULPS = 4
"""How far past a non-periodic B-spline's domain a parameter is clamped to it: in ulps of the domain's magnitude."""


class Clamp(NamedTuple):
    """One parameter moved onto its B-spline's domain by :func:`clamp_to_domain`."""

    end: Literal["first", "last"]
    """Which parameter of the range: ``first`` (a) or ``last`` (b)."""
    value: float
    """The parameter as given."""
    ulps: float
    """Its distance from the domain, in ulps of the domain's magnitude max(|start|, |end|)."""


def _outside(value: float, start: float, end: float, scale: float) -> tuple[float, float]:
    """The domain end nearest ``value`` and the distance to it in ulps of ``scale`` (0 inside)."""
    nearest = min(max(value, start), end)
    return nearest, abs(value - nearest) / math.ulp(scale)


def clamp_to_domain(geom: Any, a: float, b: float, what: str = "the range") -> tuple[float, float, list[Clamp]]:
    """[a, b] on a non-periodic B-spline's domain: ends a few ulps outside it clamped, farther ones refused.

    The rule: a parameter outside the domain [start, end] of a non-periodic
    ``Geom_BSplineCurve`` by at most ``DOMAIN_ULPS`` = 4 ulp of M =
    max(|start|, |end|) is replaced by the domain end it passed, and the
    :class:`Clamp` is returned; a parameter farther out is an error. Other
    curves are not affected: periodic B-splines wrap, Bezier curves, lines and
    conics extend; [a, b] comes back unchanged with no clamp.

    Why 4 ulp of M: OCCT's STEP reader carries edge ranges through affine
    parameter conversions f + (l - f) t (between a curve, its trimmed or
    reparametrized copies and the pcurves that ``ShapeFix`` and SameParameter
    adjust), and OCCT compares parameters against ``Precision::PConfusion()``
    (1e-9), so it keeps a range a few ulps out instead of snapping it to the
    knot. The measured case -- 0.10396838183534701 on a domain ending at
    0.103968381835347, 1 ulp past -- is exactly fl(f + fl(l - f)) for the
    domain [0.0343473898569683, 0.103968381835347]. Such a map rounds at most
    three times (the difference, the product, the sum), each by at most half
    an ulp of a value of magnitude <= 2M, that is <= ulp(M); a t rounded next
    to 1 adds half an ulp more: within 3.5 ulp(M) of the end, rounded up to 4.
    The scale is the domain's magnitude, not the knot at that end: at a first
    knot 0 the conversion still errs by ulps of the last knot. Beyond 4 ulp
    the range really reaches past the curve: only extrapolation (the first or
    last span's polynomial extended) gives it a piece.

    ``geom`` is the untrimmed OCCT curve, [a, b] the range (a > b: reversed), ``what`` names it in the error.
    Returns the range on the domain and what was clamped.

    Raises
    ------
    InvalidParameterError
        An end farther than 4 ulp outside a non-periodic B-spline's domain: the
        message names ``what``, the range, the domain, the distance in ulps and
        the ways to extrapolate.

    Examples
    --------
    >>> import polarcad
    >>> geom = polarcad.to_occt(polarcad.BSplineCurve([[0.0], [1.0], [3.0]], [0.0, 0.0, 0.5, 1.0, 1.0]))
    >>> clamp_to_domain(geom, 0.25, 1.0000000000000002)
    (0.25, 1.0, [Clamp(end='last', value=1.0000000000000002, ulps=1.0)])
    >>> try:
    ...     clamp_to_domain(geom, 0.25, 1.5, "edge 3's range")
    ... except polarcad.InvalidParameterError as error:
    ...     print(str(error)[:96])
    edge 3's range [0.25, 1.5] reaches past its B-spline's domain [0.0, 1.0]: its last parameter 1.5
    """
    _check_range(a, b, what)
    if not isinstance(geom, Geom_BSplineCurve) or geom.IsPeriodic():
        return a, b, []
    start, end = geom.FirstParameter(), geom.LastParameter()
    scale = max(abs(start), abs(end))
    clamps: list[Clamp] = []
    result = []
    ends: tuple[tuple[Literal["first", "last"], float], ...] = (("first", a), ("last", b))
    for name, value in ends:
        nearest, ulps = _outside(value, start, end, scale)
        if ulps > DOMAIN_ULPS:
            side = "below the domain's start" if nearest == start else "above the domain's end"
            span = "first" if nearest == start else "last"
            raise InvalidParameterError(
                f"{what} [{a!r}, {b!r}] reaches past its B-spline's domain [{start!r}, {end!r}]: its {name} parameter "
                f"{value!r} lies {ulps:.6g} ulp {side} (ulps of the domain's magnitude {scale!r}); expected at most "
                f"{DOMAIN_ULPS} ulp, the round-off polarcad clamps. To extend the {span} span's polynomial instead, pass "
                "extrapolate=True (polarcad.from_occt, polarcad.occt.trim_edge, the adapters' trim, "
                "polarcad.occt.step.read_trimmed_piece, polarcad.tools.workflows.trim_step; "
                "`polarcad trim --extrapolate` on the command line)"
            )
        if ulps:
            clamps.append(Clamp(name, value, ulps))
        result.append(nearest)
    return result[0], result[1], clamps


def piece(geom: Any, a: float, b: float, extrapolate: bool = False, what: str = "the piece") -> Curve:
    """The exact piece of an untrimmed OCCT curve over its native parameters [a, b] (a > b: reversed).

    Bezier curves, lines and parabolas give a :class:`BezierCurve` on [0, 1];
    B-splines, circles, ellipses and hyperbolas a :class:`BSplineCurve` (see
    the module docstring for the parameter maps). ``extrapolate`` lets a
    non-periodic B-spline's first or last span extend past its domain; without
    it, an end at most 4 ulps outside its domain is clamped to it and a farther
    one refused, naming ``what`` (:func:`clamp_to_domain`). A periodic B-spline
    goes on round: any [a, b] at most one period long, across its seam too.

    >>> import polarcad
    >>> piece(polarcad.to_occt(polarcad.BezierCurve([[0.0], [4.0]])), 0.25, 0.5).points[:, 0].tolist()
    [1.0, 2.0]
    """
    _check_range(a, b, "the piece")
    if isinstance(geom, Geom_BezierCurve):
        return read_bezier(geom).segment(a, b)
    if isinstance(geom, Geom_BSplineCurve):
        curve = _read_bspline(geom)
        if geom.IsPeriodic():  # the curve goes on round: extrapolating past the edge is going further round
            return pieces.periodic_piece(curve, geom.Period(), a, b)
        if not extrapolate:
            a, b, _ = clamp_to_domain(geom, a, b, what)
        return curve.trim(a, b, extrapolate=extrapolate)
    if isinstance(geom, Geom_Line):
        return BezierCurve([xyz(geom.Value(a)), xyz(geom.Value(b))])
    if isinstance(geom, Geom_Parabola):
        frame = geom.Position()
        x_axis, y_axis = np.array(xyz(frame.XDirection())), np.array(xyz(frame.YDirection()))
        shoulder = np.array(xyz(frame.Location())) + (a * b / (4 * geom.Focal())) * x_axis + ((a + b) / 2) * y_axis
        return BezierCurve([xyz(geom.Value(a)), shoulder.tolist(), xyz(geom.Value(b))])
    if isinstance(geom, (Geom_Circle, Geom_Ellipse)):
        return pieces.conic_piece(geom, a, b, hyperbolic=False)
    if isinstance(geom, Geom_Hyperbola):
        return pieces.conic_piece(geom, a, b, hyperbolic=True)
    raise UnsupportedCurveError(f"expected {SUPPORTED}, got {type_name(geom)}")


def from_occt(obj: Any, extrapolate: bool = False, oriented: bool = False) -> Curve:
    """The polarcad curve of an OCCT curve or edge, restricted exactly to its range.

    An edge (or trimmed curve) on [f, l] gives the exact piece over the native
    parameters [f, l]: a Bezier curve's ``segment(f, l)``, a B-spline's
    ``trim(f, l)``, a conic's rational B-spline (see the module docstring).
    A range at most 4 ulps past a non-periodic B-spline's domain (OCCT's STEP
    reader makes them) is clamped to the domain, so the piece is the
    B-spline's ``trim`` over its domain bit for bit; a range farther out is
    refused unless ``extrapolate`` (the first or last span's polynomial
    extends): see :func:`clamp_to_domain`.
    A bare Bezier or B-spline curve gives itself (a B-spline clamped on its
    domain); a bare circle or ellipse its full period; bare lines, parabolas
    and hyperbolas are infinite: give a trimmed curve or an edge. The edge's
    location is applied; its orientation only with ``oriented=True`` (a
    ``TopAbs_REVERSED`` edge then gives the curve reversed, running from the
    edge's start as the frameworks show it; otherwise the curve runs as its
    geometry does, what STEP import and the validator need).

    Raises
    ------
    UnsupportedCurveError
        Other kinds of objects or curves (the message names the type).
    InvalidCurveError
        NaN or infinite poles, weights or knots, non-positive weights.
    InvalidParameterError
        A range more than 4 ulps past a non-periodic B-spline's domain, without ``extrapolate``.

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
    helpers.check_flag(extrapolate, "extrapolate")
    helpers.check_flag(oriented, "oriented")
    geom, first, last = native_curve(obj)
    if first is None or last is None:
        if isinstance(geom, (Geom_Line, Geom_Parabola, Geom_Hyperbola)):
            raise UnsupportedCurveError(
                f"a bare {type_name(geom)} is infinite: give a Geom_TrimmedCurve or an edge with a finite range"
            )
        if isinstance(geom, Geom_BezierCurve):
            return read_bezier(geom)
        first, last = geom.FirstParameter(), geom.LastParameter()
    what = "the edge's range" if isinstance(obj, TopoDS_Shape) else f"the {type_name(obj)}'s range"
    curve = piece(geom, first, last, extrapolate=extrapolate, what=what)
    return curve.reverse() if oriented and is_reversed(obj) else curve


def is_reversed(obj: Any) -> bool:
    """Whether ``obj`` is an edge oriented ``TopAbs_REVERSED`` (it runs from its curve's last parameter to its first).

    >>> import polarcad
    >>> edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]]))
    >>> is_reversed(edge), is_reversed(edge.Reversed())
    (False, True)
    """
    return isinstance(obj, TopoDS_Shape) and obj.Orientation() == TopAbs_REVERSED
