"""The OCCT work behind the adapters' ``patch``: a face's rectangle in a framework's convention, and its exact patch.

Imported at the first call of a stack's ``patch`` (the face table names it, as the
edge table names its :mod:`polarcad.occt` functions); it imports no OCP itself (only
:mod:`polarcad.occt` does) but works through :mod:`polarcad.occt`, so it needs OCP.

Conventions (:data:`~polarcad.adapters.faces.FACE_BY`): ``"normalized"`` (build123d's
``Face.position_at`` / ``normal_at`` / ``location_at``) maps u in [0, 1] to the native
``u_min + u (u_max - u_min)`` over the face's ``BRepTools::UVBounds``, the same
formula build123d evaluates, so the patch's corners are build123d's own points;
``"parameter"`` (CadQuery's ``positionAt`` / ``normalAt`` / ``Face.trim``) takes the
native parameters of the face's surface.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from polarcad.core._checks import as_parameter
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.errors import InvalidParameterError
from polarcad.occt import convert, surface_kinds, surfaces
from polarcad.occt.compat import as_face
from polarcad.occt.helpers import check_flag, type_name

if TYPE_CHECKING:
    from OCP.TopoDS import TopoDS_Face

__all__ = ["patch_face", "rectangle"]

_SLACK_ULPS = 4
"""Round-off a native value may carry past the face's UV bounds and still count as on them (put on the bound)."""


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


def patch_face(shape: Any, u0: Any, u1: Any, v0: Any, v1: Any, *, by: str = "parameter", extrapolate: bool = False) -> TopoDS_Face:
    """ONE exact face: the patch of ``shape``'s surface over [u0, u1] x [v0, v1] in the convention ``by``.

    The face's surface (its Location applied, a rectangular trim unwrapped:
    :func:`polarcad.occt.surface_kinds.native_surface`) is cut to the native rectangle
    (:func:`rectangle`) by :func:`polarcad.occt.surfaces.surface_from_occt` over the
    increasing rectangle: a Bezier surface's ``patch`` (on [0, 1]^2), a B-spline's
    ``trim`` (native parameters kept), both exact through the polar form, an analytic
    surface's (plane, cylinder, cone, sphere, torus, revolution, extrusion) exact rational
    B-spline form over it; then ``reverse_u`` / ``reverse_v`` where u0 > u1 / v0 > v1 (the
    same poles in the other order), and :func:`polarcad.occt.surfaces.to_topods_face`.
    So the patch's parameters are an affine image of the face's in both directions for
    Bezier and B-spline faces (its point at normalized (s, t) is the face's at
    (u0 + s (u1 - u0), v0 + t (v1 - v0))); for an analytic face they are the images of the
    native ones under :func:`polarcad.occt.surface_kinds.surface_maps` (lines: the identity;
    angles: the stereographic map, equal at the knots and the pieces' middles).

    Orientation: running one direction backwards flips S_u x S_v; the patch
    is REVERSED exactly when an odd number of (the face REVERSED, u0 > u1,
    v0 > v1) hold, so that its normal as a face (``BRepGProp_Face``,
    what the frameworks' ``normal_at`` / ``normalAt`` give) is the face's own.

    Accuracy: the patch's control points are within the polar-form patch bound of
    :meth:`polarcad.BezierSurface.patch` / :meth:`polarcad.BSplineSurface.trim`
    (4 (m + n) eps S_ij), an analytic face's within :func:`polarcad.occt.surface_kinds.analytic_surface`'s.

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
    >>> patch_face("a face", 0.0, 1.0, 0.0, 1.0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.UnsupportedCurveError: expected ..., got str
    """
    check_flag(extrapolate, "extrapolate")
    if by not in ("normalized", "parameter"):
        raise InvalidParameterError(f"by is 'normalized' or 'parameter', got {by!r}")
    geom, bounds = surface_kinds.native_surface(shape)  # a face's surface, Location applied; anything else refused
    if bounds is None:
        raise InvalidParameterError(f"patch_face cuts a face (TopoDS_Face), got a bare surface {type_name(geom)}")
    a, b, c, d = rectangle(bounds, u0, u1, v0, v1, by, extrapolate)
    made = surfaces.to_topods_face(_exact_piece(geom, a, b, c, d, extrapolate))
    flipped = convert.is_reversed(shape) ^ (a > b) ^ (c > d)
    return as_face(made.Reversed()) if flipped else made
