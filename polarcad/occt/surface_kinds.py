"""OCCT's surface kinds read as polarcad surfaces: Bezier and B-spline surfaces bit for bit, analytic ones exact (issue 16, part C).

:func:`read_surface` reads a ``Geom_BezierSurface`` or ``Geom_BSplineSurface`` bit for bit (a periodic
direction unperiodized). The rest of this module is about the analytic kinds.

A plane, cylinder, cone, sphere, torus, surface of revolution or surface of linear extrusion
over a rectangle [u0, u1] x [v0, v1] of its native parameters becomes a
:class:`~polarcad.BSplineSurface` whose knots are native parameters: at the surface
parameters (s, t) = (map_u(u), map_v(v)) it is the OCCT surface's ``Value(u, v)``, exactly
in exact arithmetic and within round-off of the poles in float64 (measured bounds in
:func:`analytic_surface`). The maps (:func:`surface_maps` gives them as
:class:`~polarcad.occt.positions.ParameterMap`):

=================================  =====================  ==================================================
kind                               u                      v
=================================  =====================  ==================================================
``Geom_Plane``                     linear                 linear
``Geom_CylindricalSurface``        circular               linear
``Geom_ConicalSurface``            circular               linear
``Geom_SphericalSurface``          circular               circular (v within [-pi/2, pi/2])
``Geom_ToroidalSurface``           circular               circular
``Geom_SurfaceOfRevolution``       circular               the basis curve's (below)
``Geom_SurfaceOfLinearExtrusion``  the basis curve's      linear
=================================  =====================  ==================================================

* linear: degree 1 with knots (u0, u0, u1, u1): s = u.
* circular (angles): the rational quadratic pieces of :func:`polarcad.occt.pieces.conic_piece`, the
  range cut into n = ceil(|u1 - u0| / (pi/2)) equal angles, knots at those angles, middle weights
  cos h (h the half-width): s = u at every knot and at every piece's middle m; between,
  tan((u - m) / 2) = tan(h / 2) (2 r - 1) with r = (s - left) / (right - left) (the stereographic
  parametrization, ``ParameterMap`` kind ``"circular"``).
* a basis curve's: :func:`polarcad.occt.convert.piece` of the curve on the range, its parameter kept
  native: B-splines (periodic ones unrolled), Bezier curves, lines and parabolas s = v (a Bezier piece's
  knots are the range's ends), circles and ellipses circular, hyperbolas the same with tanh.

How the poles are made. A surface swept by a rotation about an axis (A, Z), the frame's X turning
towards its Y (for a left-handed ``gp_Ax3`` Y = -(Z x X): OCCT's u always runs from ``XDirection``
to ``YDirection``), is S(u, v) = A + h(v) + cos u p(v) + sin u J p(v), with h the axial part and p the
radial part of its meridian, J the quarter turn X -> Y, Y -> -X. With the meridian a rational curve
(poles A + h_j + p_j, weights w'_j) and (cos u, sin u) the unit arc's rational quadratic (poles
(x_i, y_i), weights w_i), the tensor product has poles P_ij = A + h_j + x_i p_j + y_i J p_j and weights
w_i w'_j: S is linear in (1, cos u, sin u), and 1 = sum N_i w_i / sum N_i w_i. A cone's apex and a
sphere's poles are rows of (nearly) equal poles: a sphere's v = +-pi/2 row is OCCT's own
R cos(pi/2) = 6e-17 R from the axis, as its ``Value`` is. An extrusion is C(u) + v D: poles
Q_i + v_k D, weights w_i; a plane's four poles are its ``Value`` at the corners.

``Geom_RectangularTrimmedSurface`` gives its basis surface over its bounds (or the bounds asked);
``Geom_OffsetSurface`` is neither polynomial nor rational: refused.
"""

from __future__ import annotations

import math
from typing import Any, Literal, NamedTuple

import numpy as np

from polarcad.core._checks import as_parameter
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.errors import InvalidCurveError, InvalidParameterError, UnsupportedCurveError
from polarcad.occt import convert, helpers, pieces
from polarcad.occt.helpers import type_name, xyz
from polarcad.occt.maps import ParameterMap

from OCP.BRep import BRep_Tool
from OCP.BRepTools import BRepTools
from OCP.Geom import (
    Geom_BezierSurface,
    Geom_BSplineSurface,
    Geom_Circle,
    Geom_ConicalSurface,
    Geom_CylindricalSurface,
    Geom_Ellipse,
    Geom_Hyperbola,
    Geom_OffsetSurface,
    Geom_Plane,
    Geom_RectangularTrimmedSurface,
    Geom_SphericalSurface,
    Geom_Surface,
    Geom_SurfaceOfLinearExtrusion,
    Geom_SurfaceOfRevolution,
    Geom_ToroidalSurface,
)
from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
from OCP.TopAbs import TopAbs_FACE
from OCP.TopoDS import TopoDS_Shape

__all__ = ["SUPPORTED", "ANALYTIC", "Rectangle", "native_surface", "read_surface", "rectangle", "analytic_surface", "surface_maps"]

ANALYTIC = (
    Geom_Plane,
    Geom_CylindricalSurface,
    Geom_ConicalSurface,
    Geom_SphericalSurface,
    Geom_ToroidalSurface,
    Geom_SurfaceOfRevolution,
    Geom_SurfaceOfLinearExtrusion,
)
"""The analytic kinds :func:`analytic_surface` converts."""

SUPPORTED = (
    "a Geom_BezierSurface, Geom_BSplineSurface, Geom_Plane, Geom_CylindricalSurface, Geom_ConicalSurface, "
    "Geom_SphericalSurface, Geom_ToroidalSurface, Geom_SurfaceOfRevolution or Geom_SurfaceOfLinearExtrusion, "
    "a Geom_RectangularTrimmedSurface over one, or a TopoDS_Face whose surface is one"
)

_UNIT_CIRCLE = Geom_Circle(gp_Ax2(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0), gp_Dir(1.0, 0.0, 0.0)), 1.0)
"""(cos u, sin u, 0): OCCT's circle value with unit axes is exactly (cos u, sin u, 0)."""

_TURN = 2 * math.pi
_QUARTER_ULPS = 4
"""How far past +-pi/2 (in ulps of pi/2) a sphere's v may reach: round-off."""


class Rectangle(NamedTuple):
    """A rectangle [u0, u1] x [v0, v1] of native parameters, u0 < u1 and v0 < v1."""

    u0: float
    u1: float
    v0: float
    v1: float


def native_surface(obj: Any) -> tuple[Any, Rectangle | None]:
    """The untrimmed OCCT surface under ``obj`` and the rectangle ``obj`` uses of it (None: the surface's own).

    A ``TopoDS_Face`` gives its surface (its location applied, ``BRep_Tool::Surface``) and its
    ``BRepTools::UVBounds``; a ``Geom_RectangularTrimmedSurface`` its basis surface and its bounds.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    >>> from OCP.TopExp import TopExp_Explorer
    >>> face = TopExp_Explorer(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), TopAbs_FACE).Current()
    >>> geom, bounds = native_surface(face)
    >>> type_name(geom), [round(value, 6) for value in bounds]
    ('Geom_CylindricalSurface', [0.0, 6.283185, 0.0, 2.0])
    """
    if isinstance(obj, TopoDS_Shape):
        if obj.IsNull() or obj.ShapeType() != TopAbs_FACE:
            got = "a null shape" if obj.IsNull() else f"a shape of type {obj.ShapeType().name}"
            raise UnsupportedCurveError(f"expected {SUPPORTED}, got {got}")
        from polarcad.occt import compat

        face = compat.as_face(obj)
        geom = BRep_Tool.Surface_s(face)
        if geom is None:
            raise UnsupportedCurveError("the face has no surface")
        basis, _ = native_surface(geom)
        return basis, _checked(Rectangle(*BRepTools.UVBounds_s(face)), "the face's UV bounds")
    if isinstance(obj, Geom_RectangularTrimmedSurface):
        basis, _ = native_surface(obj.BasisSurface())
        return basis, _checked(Rectangle(*obj.Bounds()), "the Geom_RectangularTrimmedSurface's bounds")
    if isinstance(obj, Geom_OffsetSurface):
        raise UnsupportedCurveError(
            "a Geom_OffsetSurface is neither polynomial nor rational (its points lie at a distance along the normal "
            f"of its basis {type_name(obj.BasisSurface())}): polarcad converts {SUPPORTED}"
        )
    if isinstance(obj, (Geom_BezierSurface, Geom_BSplineSurface, *ANALYTIC)):
        return obj, None
    if isinstance(obj, Geom_Surface):
        raise UnsupportedCurveError(f"{type_name(obj)} is not a surface kind polarcad converts: expected {SUPPORTED}")
    raise UnsupportedCurveError(f"expected {SUPPORTED}, got {type_name(obj)}")


def _read_grid(geom: Any) -> tuple[list[list[list[float]]], list[list[float]] | None]:
    rows, columns = range(1, geom.NbUPoles() + 1), range(1, geom.NbVPoles() + 1)
    points = [[xyz(geom.Pole(i, j)) for j in columns] for i in rows]
    rational = geom.IsURational() or geom.IsVRational()
    return points, [[geom.Weight(i, j) for j in columns] for i in rows] if rational else None


def _knot_vector(geom: Any, direction: str) -> list[float]:
    count, knot, multiplicity = ((geom.NbUKnots, geom.UKnot, geom.UMultiplicity) if direction == "u"
                                 else (geom.NbVKnots, geom.VKnot, geom.VMultiplicity))
    return [knot(i) for i in range(1, count() + 1) for _ in range(multiplicity(i))]


def _rolled(geom: Any, box: Rectangle | None) -> tuple[Any, list[float]]:
    """A periodic B-spline's copy whose one-period domain holds ``box`` each periodic way, and each way's shift.

    A face on a periodic surface may use any period, or straddle the seam ([5, 5 + pi] on a
    surface over [0, 2 pi]): the period's start r (u0 moved by a whole number s of periods) is
    made a knot of multiplicity p and the origin (``SetUOrigin``: the same poles, relabelled), so
    the unperiodized copy is clamped over [r, r + period]; its knots are then moved by s periods.
    """
    shifts = [0.0, 0.0]
    if box is None or not isinstance(geom, Geom_BSplineSurface):
        return geom, shifts
    original = geom
    for k, (low, high) in enumerate(((box.u0, box.u1), (box.v0, box.v1))):
        u = k == 0
        periodic, period = (original.IsUPeriodic(), original.UPeriod) if u else (original.IsVPeriodic(), original.VPeriod)
        knot, count = (geom.UKnot, geom.NbUKnots) if u else (geom.VKnot, geom.NbVKnots)
        first, last = knot(1), knot(count())
        slack = 4 * math.ulp(max(abs(first), abs(last), abs(low), abs(high), 1.0))
        if not periodic or (first - slack <= low and high <= last + slack) or high - low > period() + slack:
            continue  # not periodic, inside the first period, or more than one turn (refused by the trim)
        turns = math.floor((low - first) / period())
        start = min(max(low - turns * period(), first), last)
        geom = original.Copy() if geom is original else geom
        knot, count = (geom.UKnot, geom.NbUKnots) if u else (geom.VKnot, geom.NbVKnots)  # the copy's
        near = min(range(1, count() + 1), key=lambda i: abs(knot(i) - start))
        start = knot(near) if abs(knot(near) - start) <= slack else start
        degree = geom.UDegree() if u else geom.VDegree()  # multiplicity p at the origin: the unperiodized copy is clamped
        (geom.InsertUKnot if u else geom.InsertVKnot)(start, degree, 0.0, False)
        index = min(range(1, count()), key=lambda i: abs(knot(i) - start))
        if index > 1:
            (geom.SetUOrigin if u else geom.SetVOrigin)(index)
        shifts[k] = turns * period()
    return geom, shifts


def read_surface(geom: Geom_BezierSurface | Geom_BSplineSurface, box: Rectangle | None = None) -> BezierSurface | BSplineSurface:
    """The polarcad surface with an OCCT Bezier or B-spline surface's poles, weights and knots, bit for bit (checked).

    A periodic direction is unperiodized (a copy: the same poles, knots laid out over one period);
    given the ``box`` a face uses, over the period that holds it (:func:`_rolled`: a face may lie in
    any period or straddle the seam), else over the surface's own first period.

    >>> from polarcad.core.surface import BezierSurface
    >>> from polarcad.occt.surfaces import surface_to_occt
    >>> read_surface(surface_to_occt(BezierSurface([[[0.0, 0.0], [1.0, 0.0]], [[2.0, 0.0], [3.0, 1.0]]]))).points[1, 1].tolist()
    [3.0, 1.0, 0.0]
    """
    try:
        if isinstance(geom, Geom_BezierSurface):
            return BezierSurface(*_read_grid(geom))
        geom, (u_shift, v_shift) = _rolled(geom, box)
        if geom.IsUPeriodic() or geom.IsVPeriodic():
            geom = geom.Copy()
            if geom.IsUPeriodic():
                geom.SetUNotPeriodic()
            if geom.IsVPeriodic():
                geom.SetVNotPeriodic()
        points, weights = _read_grid(geom)
        u_knots = [value + u_shift for value in _knot_vector(geom, "u")] if u_shift else _knot_vector(geom, "u")
        v_knots = [value + v_shift for value in _knot_vector(geom, "v")] if v_shift else _knot_vector(geom, "v")
        return BSplineSurface(points, u_knots, v_knots, weights)
    except InvalidCurveError as error:
        raise InvalidCurveError(f"the {type_name(geom)} does not make a surface: {error}") from None


def _checked(bounds: Rectangle, what: str) -> Rectangle:
    """Finite real bounds below ``Precision::IsInfinite``, each interval non-empty and increasing."""
    values = [float(as_parameter(value, False, f"{what}: {name}")) for name, value in zip(Rectangle._fields, bounds, strict=True)]
    for low, high, direction in ((values[0], values[1], "u"), (values[2], values[3], "v")):
        if not max(abs(low), abs(high)) < helpers.INFINITE:
            raise InvalidParameterError(
                f"{what} in {direction} [{low!r}, {high!r}] reach Precision::IsInfinite ({helpers.INFINITE:.6g}): the "
                "surface is infinite that way; expected a finite range (pass bounds=(u0, u1, v0, v1), or give a face)"
            )
        if not low < high:
            raise InvalidParameterError(
                f"{what} in {direction} must be an increasing interval (low < high), got [{low!r}, {high!r}]"
            )
    return Rectangle(*values)


def rectangle(geom: Any, bounds: Any = None) -> Rectangle:
    """The rectangle of native parameters to convert: ``bounds`` (u0, u1, v0, v1), checked, else the surface's own.

    Checked: four finite reals, u0 < u1, v0 < v1, each below ``Precision::IsInfinite`` (1e100: an
    infinite direction needs bounds); a sphere's v within [-pi/2, pi/2] (4 ulps of slack).

    >>> from OCP.gp import gp_Ax3
    >>> rectangle(Geom_SphericalSurface(gp_Ax3(), 2.0))[2:] == (-math.pi / 2, math.pi / 2)
    True
    >>> rectangle(Geom_Plane(gp_Ax3()))
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: the Geom_Plane's bounds in u [-2e+100, 2e+100] reach Precision::IsInfinite (1e+100): the
    surface is infinite that way; expected a finite range (pass bounds=(u0, u1, v0, v1), or give a face)
    """
    if bounds is None:
        result = _checked(Rectangle(*geom.Bounds()), f"the {type_name(geom)}'s bounds")
    else:
        values = bounds.tolist() if isinstance(bounds, np.ndarray) and bounds.ndim == 1 else bounds
        if not isinstance(values, (list, tuple)) or len(values) != 4:
            raise InvalidParameterError(f"bounds must be four numbers (u0, u1, v0, v1), got {bounds!r:.80}")
        result = _checked(Rectangle(*values), "bounds")
    if isinstance(geom, Geom_SphericalSurface):
        slack = math.pi / 2 + _QUARTER_ULPS * math.ulp(math.pi / 2)
        if not (-slack <= result.v0 and result.v1 <= slack):
            raise InvalidParameterError(
                f"a sphere's v (latitude) lies in [-pi/2, pi/2], got [{result.v0!r}, {result.v1!r}]"
            )
    return result


def _unit_arc(a: float, b: float) -> BSplineCurve:
    """(cos u, sin u) on [a, b] as a rational quadratic B-spline with knots at native angles (conic_piece's)."""
    arc = pieces.conic_piece(_UNIT_CIRCLE, a, b, hyperbolic=False)
    return BSplineCurve(arc.points[:, :2], arc.knots, arc.weights)


def _linear(low: float, high: float, first: list[float], last: list[float]) -> BSplineCurve:
    """The degree-1 B-spline from ``first`` to ``last`` with knots (low, low, high, high): its parameter is native."""
    return BSplineCurve([first, last], [low, low, high, high])


def _revolve(origin: np.ndarray, x_axis: np.ndarray, y_axis: np.ndarray, z_axis: np.ndarray,
             profile: BSplineCurve, u0: float, u1: float) -> BSplineSurface:
    """The swept surface of a profile given in the frame's (radial along X, axial along Z) coordinates."""
    radial, axial = profile.points[:, 0], profile.points[:, 1]
    bases = origin + axial[:, None] * z_axis
    return _swept(bases, radial[:, None] * x_axis, radial[:, None] * y_axis, profile, u0, u1)


def _swept(bases: np.ndarray, radial: np.ndarray, turned: np.ndarray, profile: BSplineCurve,
           u0: float, u1: float) -> BSplineSurface:
    """P_ij = base_j + x_i p_j + y_i J p_j, weights w_i w'_j (the module docstring)."""
    arc = _unit_arc(u0, u1)
    x, y = arc.points[:, 0], arc.points[:, 1]
    points = bases[None, :, :] + x[:, None, None] * radial[None, :, :] + y[:, None, None] * turned[None, :, :]
    assert arc.weights is not None  # a circle's pieces are rational
    profile_weights = np.ones(len(bases)) if profile.weights is None else np.asarray(profile.weights, dtype=float)
    weights = np.asarray(arc.weights, dtype=float)[:, None] * profile_weights[None, :]
    return BSplineSurface(points, arc.knots, profile.knots, weights)


def _basis_piece(geom: Any, a: float, b: float, what: str) -> BSplineCurve:
    """A revolution's or extrusion's basis curve on native [a, b], as a B-spline whose parameter is native or conic."""
    basis, _, _ = convert.native_curve(geom)
    curve = convert.piece(basis, a, b, what=what)
    if isinstance(curve, BezierCurve):  # relabel [0, 1] to the range: s = v
        degree = curve.degree
        return BSplineCurve(curve.points, [a] * (degree + 1) + [b] * (degree + 1), curve.weights)
    return curve


def _frame(geom: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    position = geom.Position()
    return (np.array(xyz(position.Location())), np.array(xyz(position.XDirection())),
            np.array(xyz(position.YDirection())), np.array(xyz(position.Direction())))


def _revolution(geom: Geom_SurfaceOfRevolution, box: Rectangle) -> BSplineSurface:
    axis = geom.Axis()
    origin, direction = np.array(xyz(axis.Location())), np.array(xyz(axis.Direction()))
    profile = _basis_piece(geom.BasisCurve(), box.v0, box.v1, "the surface of revolution's v range")
    offsets = np.asarray(profile.points, dtype=float) - origin
    heights = (offsets @ direction)[:, None] * direction
    radial = offsets - heights
    return _swept(origin + heights, radial, np.cross(direction, radial), profile, box.u0, box.u1)


def _extrusion(geom: Geom_SurfaceOfLinearExtrusion, box: Rectangle) -> BSplineSurface:
    curve = _basis_piece(geom.BasisCurve(), box.u0, box.u1, "the surface of extrusion's u range")
    direction = np.array(xyz(geom.Direction()))
    poles = np.asarray(curve.points, dtype=float)
    points = np.stack([poles + direction * box.v0, poles + direction * box.v1], axis=1)
    weights = None if curve.weights is None else np.repeat(np.asarray(curve.weights, dtype=float)[:, None], 2, axis=1)
    return BSplineSurface(points, curve.knots, [box.v0, box.v0, box.v1, box.v1], weights)


def _located(obj: Any, bounds: Any) -> tuple[Any, Rectangle]:
    """The analytic surface under ``obj`` (a face or trimmed surface unwrapped) and the rectangle to convert."""
    geom, own = native_surface(obj)
    return geom, rectangle(geom, own if bounds is None else bounds)


def analytic_surface(geom: Any, bounds: Any = None) -> BSplineSurface:
    """The exact rational B-spline surface of an analytic OCCT surface over native [u0, u1] x [v0, v1].

    ``geom``: the surface, a ``Geom_RectangularTrimmedSurface`` over one or a face (:func:`native_surface`);
    ``bounds``: (u0, u1, v0, v1), increasing (None: the face's UV bounds, the trimmed surface's bounds or
    the surface's own, which an infinite direction does not have). The parameter maps and how the poles are made are in the module
    docstring; :func:`surface_maps` gives the maps.

    Float64 accuracy (measured by tests/occt/test_surface_kinds.py against ``Geom_*Surface::Value``,
    never an adaptor, on 9 x 9 sample grids inside, full turns and partial ranges, moved and
    turned frames, both stacks): |S(map(u, v)) - Value(u, v)| <= 8 eps S, with S the largest
    magnitude of the surface's poles and of its frame's origin (measured worst: 4.8 eps S, surfaces of revolution;
    tori 3.4, cones 2.2, spheres 2.1, cylinders 2.0, extrusions 1.7, planes 1.0).

    Raises
    ------
    UnsupportedCurveError
        Not one of the analytic kinds (an offset surface, ...).
    InvalidParameterError
        Bounds not finite, not increasing, infinite, more than one turn in an angular direction, a
        sphere's v beyond +-pi/2, or outside a basis curve's domain.

    Examples
    --------
    >>> from OCP.gp import gp_Ax3
    >>> cylinder = analytic_surface(Geom_CylindricalSurface(gp_Ax3(), 2.0), (0.0, math.pi, 0.0, 3.0))
    >>> cylinder.degrees, cylinder.u_knots.round(4).tolist(), cylinder.v_knots.tolist()
    ((2, 1), [0.0, 0.0, 0.0, 1.5708, 1.5708, 3.1416, 3.1416, 3.1416], [0.0, 0.0, 3.0, 3.0])
    >>> cylinder(math.pi / 2, 1.5).round(12).tolist()
    [0.0, 2.0, 1.5]
    """
    geom, box = _located(geom, bounds)
    if isinstance(geom, Geom_Plane):
        corners = [[xyz(geom.Value(u, v)) for v in (box.v0, box.v1)] for u in (box.u0, box.u1)]
        return BSplineSurface(corners, [box.u0, box.u0, box.u1, box.u1], [box.v0, box.v0, box.v1, box.v1])
    if isinstance(geom, Geom_SurfaceOfRevolution):
        return _revolution(geom, box)
    if isinstance(geom, Geom_SurfaceOfLinearExtrusion):
        return _extrusion(geom, box)
    if not isinstance(geom, ANALYTIC):
        raise UnsupportedCurveError(f"expected one of the analytic surfaces of {SUPPORTED}, got {type_name(geom)}")
    frame = _frame(geom)
    return _revolve(*frame, _profile(geom, box), box.u0, box.u1)


def _profile(geom: Any, box: Rectangle) -> BSplineCurve:
    """An elementary surface of revolution's meridian in (radial, axial) frame coordinates, over native v."""
    v0, v1 = box.v0, box.v1
    if isinstance(geom, Geom_CylindricalSurface):
        radius = geom.Radius()
        return _linear(v0, v1, [radius, v0], [radius, v1])
    if isinstance(geom, Geom_ConicalSurface):
        radius, angle = geom.RefRadius(), geom.SemiAngle()
        sine, cosine = math.sin(angle), math.cos(angle)
        return _linear(v0, v1, [radius + v0 * sine, v0 * cosine], [radius + v1 * sine, v1 * cosine])
    arc = _unit_arc(v0, v1)  # (cos v, sin v) as (radial, axial)
    points = np.asarray(arc.points, dtype=float)
    if isinstance(geom, Geom_SphericalSurface):
        radius = geom.Radius()
        return BSplineCurve(radius * points, arc.knots, arc.weights)
    major, minor = geom.MajorRadius(), geom.MinorRadius()
    return BSplineCurve(np.column_stack([major + minor * points[:, 0], minor * points[:, 1]]), arc.knots, arc.weights)


def _angular_map(low: float, high: float, period: float | None) -> ParameterMap:
    breaks, half = pieces.conic_breaks(low, high, hyperbolic=False)
    return ParameterMap("circular", (low, high), (low, high), tuple(breaks), False, half=half, period=period)


def _identity_map(low: float, high: float, period: float | None = None) -> ParameterMap:
    return ParameterMap("identity", (low, high), (low, high), (low, high), False, period=period)


def _curve_map(geom: Any, low: float, high: float) -> ParameterMap:
    """The map of a basis curve's piece made by :func:`_basis_piece`."""
    basis, _, _ = convert.native_curve(geom)
    period = basis.Period() if basis.IsPeriodic() else None
    if isinstance(basis, (Geom_Circle, Geom_Ellipse, Geom_Hyperbola)):
        hyperbolic = isinstance(basis, Geom_Hyperbola)
        breaks, half = pieces.conic_breaks(low, high, hyperbolic)
        kind: Literal["circular", "hyperbolic"] = "hyperbolic" if hyperbolic else "circular"
        return ParameterMap(kind, (low, high), (low, high), tuple(breaks), False, half=half, period=period)
    return _identity_map(low, high, period)


def surface_maps(geom: Any, bounds: Any = None) -> tuple[ParameterMap, ParameterMap]:
    """The maps between native (u, v) and the parameters of :func:`analytic_surface`'s surface, one per direction.

    ``map.to_curve(u)`` gives the surface parameter of native u, ``map.to_native(s)`` the inverse
    (:class:`~polarcad.occt.positions.ParameterMap`; kinds in the module docstring).

    >>> from OCP.gp import gp_Ax3
    >>> u_map, v_map = surface_maps(Geom_CylindricalSurface(gp_Ax3(), 2.0), (0.0, math.pi, 0.0, 3.0))
    >>> u_map.kind, v_map.kind, u_map.to_curve(math.pi / 4) == math.pi / 4
    ('circular', 'identity', True)
    """
    geom, box = _located(geom, bounds)
    if isinstance(geom, Geom_Plane):
        return _identity_map(box.u0, box.u1), _identity_map(box.v0, box.v1)
    if isinstance(geom, Geom_SurfaceOfLinearExtrusion):
        return _curve_map(geom.BasisCurve(), box.u0, box.u1), _identity_map(box.v0, box.v1)
    if not isinstance(geom, ANALYTIC):
        raise UnsupportedCurveError(f"expected one of the analytic surfaces of {SUPPORTED}, got {type_name(geom)}")
    u_map = _angular_map(box.u0, box.u1, _TURN)
    if isinstance(geom, Geom_SurfaceOfRevolution):
        return u_map, _curve_map(geom.BasisCurve(), box.v0, box.v1)
    if isinstance(geom, Geom_SphericalSurface):
        return u_map, _angular_map(box.v0, box.v1, None)
    if isinstance(geom, Geom_ToroidalSurface):
        return u_map, _angular_map(box.v0, box.v1, _TURN)
    return u_map, _identity_map(box.v0, box.v1)
