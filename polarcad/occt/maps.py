"""The map between an edge's native parameter and the parameter of polarcad's exact curve of it (:class:`ParameterMap`).

Split from :mod:`polarcad.occt.positions`, which re-exports :class:`ParameterMap` and :class:`EdgeCurve`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal, NamedTuple

import numpy as np

from polarcad.core._checks import as_parameter, as_parameters
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError
from polarcad.occt import convert, pieces
from polarcad.occt.places import Source

from OCP.Geom import Geom_BSplineCurve, Geom_Circle, Geom_Ellipse, Geom_Hyperbola

__all__ = ["ULPS", "ParameterMap", "EdgeCurve", "forward_map", "on_range"]

Curve = BezierCurve | BSplineCurve

ULPS = convert.DOMAIN_ULPS
"""Round-off allowed at a range's ends, in ulps of the range's magnitude (clamped onto the end): 4, the rule of
:func:`polarcad.occt.convert.clamp_to_domain`."""

def _values(values: Any, what: str) -> tuple[np.ndarray, bool]:
    """Parameters as float64 (one or an array), checked as every parameter is (:func:`polarcad.core._checks.as_parameter`)."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "fiu":
        array = np.asarray(values, dtype=np.float64)
    else:
        try:
            depth = np.ndim(values)
        except ValueError:  # numpy's "inhomogeneous shape"
            depth = -1
        if depth == 0:
            array = np.asarray(float(as_parameter(values, False, what)))
        elif depth > 0:
            array = as_parameters(values, False, what, ndim=depth)
        else:
            raise InvalidParameterError(f"{what} must be finite real numbers, got {type(values).__name__} {values!r:.80}")
    if not np.isfinite(array).all():
        raise InvalidParameterError(f"{what} must be finite real numbers, got {values!r}")
    return array, array.ndim == 0


def on_range(values: np.ndarray, low: float, high: float, extra: float = 0.0) -> np.ndarray:
    """``values`` within ``ULPS`` ulps (plus ``extra``) of [low, high] moved onto it (round-off at its ends)."""
    slack = ULPS * math.ulp(max(abs(low), abs(high))) + extra
    below, above = (values < low) & (values >= low - slack), (values > high) & (values <= high + slack)
    return np.where(below, low, np.where(above, high, values))


@dataclass(frozen=True)
class ParameterMap:
    """The map between the native parameter u of an edge's OCCT curve and the parameter t of polarcad's curve of it.

    ``kind``: ``"identity"`` (B-splines), ``"affine"`` (Bezier curves, lines,
    parabolas), ``"circular"`` (circles, ellipses), ``"hyperbolic"``
    (hyperbolas). The curve is the one :func:`~polarcad.occt.positions.edge_curve` gives with the same
    ``oriented``; ``reversed`` says that it runs against its OCCT curve.

    The formulas (f, l the native range, c0, c1 the curve's domain):

    * affine: t = (u - f) / (l - f), u = f + t (l - f) (the curve on [0, 1]);
    * identity: t = u (a periodic B-spline's piece keeps its native parameters);
    * circular: on the rational piece [left, right] (knots at the same native
      values, middle m, half-width h = :func:`~polarcad.occt.pieces.conic_breaks`'),
      s = (t - left) / (right - left) and tan((u - m) / 2) = tan(h / 2) (2 s - 1):
      the quadratic with weights 1, cos h, 1 is the stereographic
      parametrization of its arc, linear in the tangent of the half angle;
    * hyperbolic: the same with tanh;
    * reversed: t -> c0 + c1 - t after the forward map (``BSplineCurve.reverse``'s
      knots; 1 - t for a Bezier curve).

    Values within 4 ulps of a range's end are put on it (both directions), and
    the ends and knots map exactly onto each other. On a periodic curve a native
    parameter outside the range is first moved by whole periods to the one
    nearest the range's middle. Outside the range the end pieces' formulas
    extend.

    Measured float64 accuracy (600 random line, circle, ellipse, parabola and
    hyperbola arcs, radii 0.01 to 1000, ranges up to a whole turn and across 0,
    200 Bezier and B-spline edges, forward and reversed, moved and rotated;
    tests/occt/test_positions.py holds the bounds on 13 kinds):

    * round trip u -> t -> u within 2 ulp of max(|f|, |l|, pi) on conics, of
      max(|f|, |l|) on the affine kinds, 1 ulp on B-splines (the reversal);
    * t -> u -> t within 2 ulp of max(|c0|, |c1|, pi) on conics; on the affine
      kinds within what u holds, a few ulp(max(|f|, |l|)) / (l - f);
    * ``curve.evaluate(to_curve(u))`` against ``Geom_Curve::Value(u)`` within
      20 ulp of the part size (the largest coordinate of the curve's control
      points and centre): ellipses 20, circles 14, Bezier curves 11,
      B-splines 9, hyperbolas 8, lines and parabolas 4.

    >>> import math
    >>> quarter = ParameterMap("circular", (0.0, math.pi / 2), (0.0, math.pi / 2), (0.0, math.pi / 2), False,
    ...                        half=math.pi / 4, period=2 * math.pi)
    >>> quarter.to_curve(math.pi / 4) == math.pi / 4, round(quarter.to_native(0.5), 12)
    (True, 0.486607061668)
    """

    kind: Literal["identity", "affine", "circular", "hyperbolic"]
    native_range: tuple[float, float]
    """The edge's native range (first, last), first < last."""
    curve_range: tuple[float, float]
    """The domain of polarcad's curve of the edge ([0, 1] for a Bezier curve)."""
    breaks: tuple[float, ...]
    """Native parameters of the rational pieces' ends (conics), increasing; (first, last) otherwise."""
    reversed: bool
    half: float = 0.0
    """The conic pieces' native half-width h (their middle weight is cos h, cosh h); 0 for other kinds."""
    period: float | None = None
    """The native curve's period (circles, ellipses, periodic B-splines), None otherwise."""

    def _mirror(self, t: np.ndarray) -> np.ndarray:
        low, high = self.curve_range
        return np.where(t == low, high, np.where(t == high, low, (low + high) - t))

    def _pieces(self, values: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        breaks = np.asarray(self.breaks)
        index = np.clip(np.searchsorted(breaks, values, side="right") - 1, 0, len(breaks) - 2)
        left, right = breaks[index], breaks[index + 1]
        return left, right, np.where(values == left, left, np.where(values == right, right, np.nan))

    def _within_period(self, u: np.ndarray) -> np.ndarray:
        if self.period is None:
            return u
        first, last = self.native_range
        middle = (first + last) / 2
        moved = u - self.period * np.round((u - middle) / self.period)
        return np.where((u < first) | (u > last), moved, u)

    def _forward_to_curve(self, u: np.ndarray) -> np.ndarray:
        first, last = self.native_range
        if self.kind == "identity":
            return u
        if self.kind == "affine":
            return np.where(u == last, 1.0, (u - first) / (last - first))
        left, right, exact = self._pieces(u)
        tangent = np.tanh if self.kind == "hyperbolic" else np.tan
        s = (tangent((u - (left + right) / 2) / 2) / tangent(self.half / 2) + 1) / 2
        return np.where(np.isnan(exact), left + s * (right - left), exact)

    def _forward_to_native(self, t: np.ndarray) -> np.ndarray:
        first, last = self.native_range
        if self.kind == "identity":
            return t
        if self.kind == "affine":
            return np.where(t == 1.0, last, first + t * (last - first))
        left, right, exact = self._pieces(t)
        tangent, inverse = (np.tanh, np.arctanh) if self.kind == "hyperbolic" else (np.tan, np.arctan)
        s = (t - left) / (right - left)
        u = (left + right) / 2 + 2 * inverse(tangent(self.half / 2) * (2 * s - 1))
        return np.where(np.isnan(exact), u, exact)

    def to_curve(self, u: Any) -> Any:
        """The curve parameter t of native parameter(s) u (float or array, same shape).

        >>> ParameterMap("affine", (2.0, 6.0), (0.0, 1.0), (2.0, 6.0), True).to_curve([2.0, 3.0])
        array([1.  , 0.75])
        """
        values, scalar = _values(u, "native parameters u")
        values = self._within_period(on_range(values, *self.native_range))
        t = self._forward_to_curve(values)
        t = on_range(self._mirror(t) if self.reversed else t, *self.curve_range)
        return float(t) if scalar else t

    def to_native(self, t: Any) -> Any:
        """The native parameter u of curve parameter(s) t (float or array, same shape).

        >>> ParameterMap("affine", (2.0, 6.0), (0.0, 1.0), (2.0, 6.0), False).to_native(0.25)
        3.0
        """
        values, scalar = _values(t, "curve parameters t")
        values = on_range(values, *self.curve_range)
        u = on_range(self._forward_to_native(self._mirror(values) if self.reversed else values), *self.native_range)
        return float(u) if scalar else u


class EdgeCurve(NamedTuple):
    """Polarcad's curve of an edge and the map of its parameter to the edge's native one."""

    curve: Curve
    map: ParameterMap

    def at_native(self, u: Any) -> np.ndarray:
        """The curve's points at native parameter(s) u: ``curve.evaluate(map.to_curve(u))``.

        >>> import polarcad
        >>> from polarcad.occt.positions import edge_curve
        >>> line = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [4.0]]))
        >>> edge_curve(line).at_native(0.25).tolist()
        [1.0, 0.0, 0.0]
        """
        t = self.map.to_curve(u)
        return np.asarray(self.curve.evaluate(np.atleast_1d(t)))[0 if np.ndim(t) == 0 else slice(None)]


def forward_map(source: Source, curve: Curve) -> ParameterMap:
    """The :class:`ParameterMap` of ``curve``, the forward curve :func:`~polarcad.occt.convert.from_occt` gives of ``source``.

    >>> import polarcad
    >>> from polarcad.occt.places import source_of
    >>> edge = polarcad.to_topods_edge(polarcad.BSplineCurve([[0.0], [1.0], [3.0]], [0, 0, 0, 2, 2, 2]))
    >>> forward_map(source_of(edge), polarcad.from_occt(edge)).kind
    'identity'
    """
    geom, first, last = source.geom, source.first, source.last
    native = (first, last)
    period = geom.Period() if geom.IsPeriodic() else None
    if isinstance(geom, Geom_BSplineCurve):
        assert isinstance(curve, BSplineCurve)
        low, high = curve.domain
        return ParameterMap("identity", native, (float(low), float(high)), native, False, period=period)
    if isinstance(geom, (Geom_Circle, Geom_Ellipse, Geom_Hyperbola)):
        hyperbolic = isinstance(geom, Geom_Hyperbola)
        breaks, half = pieces.conic_breaks(first, last, hyperbolic)
        kind: Literal["circular", "hyperbolic"] = "hyperbolic" if hyperbolic else "circular"
        return ParameterMap(kind, native, native, tuple(breaks), False, half=half, period=period)
    return ParameterMap("affine", native, (0.0, 1.0), native, False)
