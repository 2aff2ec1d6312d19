"""The OCCT work behind the adapters' ``patch``: a face's rectangle in a framework's convention, and its exact patch.

Imported at the first call of a stack's ``patch`` (the face table names it, as the
edge table names its :mod:`polarcad.occt` functions); importing it needs OCP.

Conventions (:data:`~polarcad.adapters.faces.FACE_BY`): ``"normalized"`` (build123d's
``Face.position_at`` / ``normal_at`` / ``location_at``) maps u in [0, 1] to the native
``u_min + u (u_max - u_min)`` over the face's ``BRepTools::UVBounds``, the same
formula build123d evaluates, so the patch's corners are build123d's own points;
``"parameter"`` (CadQuery's ``positionAt`` / ``normalAt`` / ``Face.trim``) takes the
native parameters of the face's surface.
"""

from __future__ import annotations

import math
from typing import Any

from polarcad.core._checks import as_parameter
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.errors import InvalidParameterError, OcctError, UnsupportedCurveError
from polarcad.occt import surface_kinds, surfaces
from polarcad.occt.compat import as_face
from polarcad.occt.helpers import CONFUSION, check_flag, type_name

from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopoDS import TopoDS_Face, TopoDS_Shape

__all__ = ["face_of", "patch_face", "rectangle"]

_SLACK_ULPS = 4
"""Round-off a native value may carry past the face's UV bounds and still count as on them (put on the bound)."""


def face_of(shape: Any) -> TopoDS_Face:
    """``shape`` as a ``TopoDS_Face``, or :class:`~polarcad.UnsupportedCurveError` for anything else.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> face_of(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape())
    Traceback (most recent call last):
    ...
    polarcad.errors.UnsupportedCurveError: expected a face (TopoDS_Face), got a TopoDS_Solid
    """
    if not isinstance(shape, TopoDS_Shape) or shape.IsNull() or shape.ShapeType() != TopAbs_FACE:
        what = type_name(shape) if not isinstance(shape, TopoDS_Shape) or shape.IsNull() else f"TopoDS_{shape.ShapeType().name[7:].title()}"
        raise UnsupportedCurveError(f"expected a face (TopoDS_Face), got a {what}")
    return as_face(shape)


def _native(value: Any, name: str, low: float, high: float, by: str, extrapolate: bool) -> float:
    """One of u0, u1, v0, v1 as a native parameter of the face's surface, checked against its UV bounds."""
    number = float(as_parameter(value, False, f"patch's {name}"))
    native = low + number * (high - low) if by == "normalized" else number
    if not math.isfinite(native):
        raise InvalidParameterError(f"patch's {name} {number!r} (by={by!r}) is beyond float64's range as a native parameter")
    if extrapolate:
        return native
    slack = _SLACK_ULPS * math.ulp(max(abs(low), abs(high), 1.0))
    span = (0.0, 1.0) if by == "normalized" else (low, high)
    if not (span[0] <= number <= span[1]) and not (by == "parameter" and low - slack <= native <= high + slack):
        raise InvalidParameterError(
            f"{name} {number!r} lies outside the face's {name[0]} range [{span[0]!r}, {span[1]!r}] (by={by!r}); "
            "pass extrapolate=True to extend its surface"
        )
    return min(max(native, low), high)


def rectangle(
    bounds: tuple[float, float, float, float], u0: Any, u1: Any, v0: Any, v1: Any, by: str, extrapolate: bool
) -> tuple[float, float, float, float]:
    """The native rectangle (a, b, c, d) at u0, u1, v0, v1 in the convention ``by``, of a face with UV ``bounds``.

    >>> rectangle((0.0, 4.0, -1.0, 1.0), 0.25, 0.5, 1.0, 0.0, "normalized", False)
    (1.0, 2.0, 1.0, -1.0)
    >>> rectangle((0.0, 4.0, -1.0, 1.0), 1.0, 1.0, 0.0, 1.0, "parameter", False)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: patch needs a non-empty u interval (u0 != u1), got u0 = u1 = 1.0
    """
    u_min, u_max, v_min, v_max = bounds
    a, b = (_native(value, name, u_min, u_max, by, extrapolate) for name, value in (("u0", u0), ("u1", u1)))
    c, d = (_native(value, name, v_min, v_max, by, extrapolate) for name, value in (("v0", v0), ("v1", v1)))
    for direction, first, last in (("u", a, b), ("v", c, d)):
        if first == last:
            raise InvalidParameterError(
                f"patch needs a non-empty {direction} interval ({direction}0 != {direction}1), got {direction}0 = {direction}1 = {first!r}"
            )
    return a, b, c, d


def _exact_piece(geom: Any, a: float, b: float, c: float, d: float, extrapolate: bool) -> BezierSurface | BSplineSurface:
    """The exact patch of ``geom`` over the native [a, b] x [c, d] (a > b, c > d: running backwards).

    :func:`polarcad.occt.surfaces.surface_from_occt` over the increasing rectangle (a Bezier
    surface's ``patch``, a B-spline's ``trim``, an analytic surface's exact rational form), then
    ``reverse_u`` / ``reverse_v`` (exact: the same poles in the other order) where the run is backwards.
    """
    box = (min(a, b), max(a, b), min(c, d), max(c, d))
    exact = surfaces.surface_from_occt(geom, box, extrapolate=extrapolate)
    exact = exact.reverse_u() if a > b else exact
    return exact.reverse_v() if c > d else exact


def _native_face(geom: Any, a: float, b: float, c: float, d: float) -> TopoDS_Face:
    """A face on a copy of the analytic ``geom`` over the native [a, b] x [c, d], a > b on its U-reversed copy (c > d: V)."""
    copy = geom.Copy()
    if a > b:
        a, b = copy.UReversedParameter(a), copy.UReversedParameter(b)
        copy = copy.UReversed()
    if c > d:
        c, d = copy.VReversedParameter(c), copy.VReversedParameter(d)
        copy = copy.VReversed()
    for direction, low, high, periodic in (("u", a, b, copy.IsUPeriodic()), ("v", c, d, copy.IsVPeriodic())):
        period = (copy.UPeriod() if direction == "u" else copy.VPeriod()) if periodic else math.inf
        if high - low > period * (1 + 4 * 2.0**-52):
            raise InvalidParameterError(
                f"patch's {direction} interval [{low!r}, {high!r}] of the {type_name(geom)} is longer than its period {period!r}: "
                "expected at most one turn"
            )
    first_u, last_u, first_v, last_v = copy.Bounds()
    if not (first_v <= c and d <= last_v) or not (copy.IsUPeriodic() or (first_u <= a and b <= last_u)):
        raise InvalidParameterError(
            f"patch's rectangle [{a!r}, {b!r}] x [{c!r}, {d!r}] leaves the {type_name(geom)}'s own parameter bounds "
            f"[{first_u!r}, {last_u!r}] x [{first_v!r}, {last_v!r}]"
        )
    maker = BRepBuilderAPI_MakeFace(copy, a, b, c, d, CONFUSION)
    if not maker.IsDone():
        raise OcctError(f"BRepBuilderAPI_MakeFace could not make the face of the {type_name(geom)} on [{a!r}, {b!r}] x [{c!r}, {d!r}]")
    return maker.Face()


def patch_face(
    shape: Any, u0: Any, u1: Any, v0: Any, v1: Any, *, by: str = "parameter", extrapolate: bool = False, keep_kind: bool = True
) -> TopoDS_Face:
    """ONE exact face: the patch of ``shape``'s surface over [u0, u1] x [v0, v1] in the convention ``by``.

    The face's surface (its Location applied) is cut to the native rectangle
    (:func:`rectangle`): a Bezier surface by ``BezierSurface.patch`` (on
    [0, 1]^2), a B-spline by ``BSplineSurface.trim`` (native parameters kept,
    reversed where a > b), both exact through the polar form, and handed to
    :func:`polarcad.occt.surfaces.to_topods_face`; an analytic surface
    (plane, cylinder, cone, sphere, torus, revolution, extrusion) with
    ``keep_kind`` gives the face on its own copy over the rectangle (a > b on
    the ``UReversed`` copy: the patch still runs from u0 to u1), without it
    the exact rational patch of :mod:`polarcad.occt.surface_kinds`. So the
    patch's parameters are an affine image of the face's in both directions:
    its point at normalized (s, t) is the face's at (u0 + s (u1 - u0),
    v0 + t (v1 - v0)).

    Orientation: running one direction backwards flips S_u x S_v; the patch
    is REVERSED exactly when an odd number of (the face REVERSED, u0 > u1,
    v0 > v1) hold, so that its normal as a face (``BRepGProp_Face``,
    what the frameworks' ``normal_at`` / ``normalAt`` give) is the face's own.

    Accuracy: the Bezier / B-spline patch's control points are within the
    polar-form patch bound of :meth:`polarcad.BezierSurface.patch` (4 (m + n)
    eps S_ij); an analytic patch is the same surface (no new rounding).

    Examples
    --------
    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    >>> from OCP.BRepTools import BRepTools
    >>> from OCP.gp import gp_Pln
    >>> plane = BRepBuilderAPI_MakeFace(gp_Pln(), 0.0, 4.0, -1.0, 1.0).Face()
    >>> piece = patch_face(plane, 0.25, 0.5, 0.0, 1.0, by="normalized")
    >>> BRepTools.UVBounds_s(piece), piece.Orientation().name
    ((1.0, 2.0, -1.0, 1.0), 'TopAbs_FORWARD')
    >>> patch_face(plane, 1.0, 0.5, 0.0, 1.0, by="normalized").Orientation().name  # u runs backwards
    'TopAbs_REVERSED'
    """
    face = face_of(shape)
    check_flag(extrapolate, "extrapolate")
    check_flag(keep_kind, "keep_kind")
    if by not in ("normalized", "parameter"):
        raise InvalidParameterError(f"by is 'normalized' or 'parameter', got {by!r}")
    geom, bounds = surface_kinds.native_surface(face)  # Location applied; a rectangular trim unwrapped, an offset refused
    assert bounds is not None  # a face always has its UV bounds
    a, b, c, d = rectangle(bounds, u0, u1, v0, v1, by, extrapolate)
    if keep_kind and not isinstance(geom, (Geom_BezierSurface, Geom_BSplineSurface)):
        made = _native_face(geom, a, b, c, d)
    else:
        made = surfaces.to_topods_face(_exact_piece(geom, a, b, c, d, extrapolate))
    flipped = (face.Orientation() == TopAbs_REVERSED) ^ (a > b) ^ (c > d)
    return as_face(made.Reversed()) if flipped else made
