"""Where a point is on or nearest the curve, and the curve's tight box: ``bounding_box``, ``closest_point``, ``locate``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational, over the curve's Bezier spans
(:func:`polarcad.core.pieces.bezier_spans`; a Bezier curve lives on [0, 1], a
B-spline on its :attr:`~polarcad.BSplineCurve.domain`, in native parameters).

How
---
Every span's question is a polynomial equation in Bernstein form, formed
exactly from its control points (:mod:`polarcad.core.kernels.extrema`) and
solved by subdivision with the convex-hull property and Descartes' rule of
signs, then a safeguarded Newton polish (:mod:`polarcad.core.kernels.roots`):
the roots of each coordinate's derivative for the box, the roots of
(C(t) - p) . C'(t) for the closest point. Spans whose control-point box cannot
hold a better answer are skipped.

Arithmetic
----------
The answers are not rational in general (roots of polynomials), so an exact
(Fraction) curve is searched on its float64 image (:meth:`~polarcad.BezierCurve.to_float`)
and the results are float64; the bounds below then also cover the rounding of
its control points (eps / 2 relative each).

Accuracy
--------
S = max_i |P_i| (the control points of the curve, over all spans), d the
degree, eps = 2**-52.

* ``bounding_box``: every face is a computed curve value, within
  ``4 d eps S`` of the exact point at some parameter, and the exact box lies
  inside the returned one widened by ``box_bound = 8 (d + 1) eps S``.
* ``closest_point``: with S_p = S + |p|, the returned distance is within
  ``distance_bound = 16 (d + dim) eps S_p`` of the exact minimum distance; the
  returned parameter's point is at that distance (within the same bound). Ties
  are the parameters whose distance is within ``distance_bound`` of the least.
  The parameter of a point on the curve (distance 0) is within
  ``4 distance_bound / |C'(t0)|`` of its t0 where the curve's speed |C'(t0)| is
  not small (the distance grows like |C'| |t - t0|); near a minimum off the
  curve the distance is flat to second order, so t is known only to about
  the square root of the bound relative to the curvature there.
* ``locate``: the parameters whose points are within ``tolerance``
  (default: ``distance_bound`` with S_p = S + |p|) of the point.
"""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np

from polarcad.core._checks import plain_points
from polarcad.core._numbers import as_flag
from polarcad.core.base import CurveBase
from polarcad.core.kernels import extrema
from polarcad.core.kernels.roots import EPS
from polarcad.errors import InvalidParameterError

__all__ = ["LocateMixin"]


def _targets(point: Any, dim: int, what: str, ndim: int) -> np.ndarray:
    """A checked float64 point ``(dim,)`` (ndim 1) or points ``(N, dim)`` (ndim 2); framework vectors read as tuples."""
    if not isinstance(point, np.ndarray):
        point = plain_points([point])[0][0] if ndim == 1 else plain_points(point)[0]
    try:
        array = np.array(point, dtype=np.float64)
    except (TypeError, ValueError) as problem:
        raise InvalidParameterError(f"{what} must be real numbers, got {point!r} ({problem})") from None
    shape = "(dim,)" if ndim == 1 else "(number of points, dim)"
    if array.ndim != ndim or array.shape[-1] != dim:
        raise InvalidParameterError(f"{what} must have shape {shape} with dim = {dim} (the curve's), got shape {array.shape}")
    if not np.isfinite(array).all():
        raise InvalidParameterError(f"{what} must be finite, got {array.tolist()}")
    return array


class LocateMixin(CurveBase):
    """The methods of :mod:`polarcad.core.locate` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, LocateMixin)
    True
    """

    __slots__ = ()

    # ------------------------------------------------------------------ the spans in float64
    def _span_arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, bool]:
        """(values (S, d+1, k), points (S, d+1, dim), starts (S,), ends (S,), rational) of the float64 curve."""
        from polarcad.core.pieces import bezier_spans

        spans = bezier_spans(self.to_float())
        rational = self._weights is not None
        values = np.stack([span.piece._values() for span in spans]).astype(np.float64)
        points = np.stack([span.piece.points for span in spans]).astype(np.float64)
        starts = np.array([float(span.start) for span in spans])
        ends = np.array([float(span.end) for span in spans])
        return values, points, starts, ends, rational

    def _scale(self) -> float:
        """S = max |P_i| of the float64 control points."""
        return float(np.abs(self.to_float().points).max())

    @staticmethod
    def _native(u: np.ndarray, span: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
        """Native parameters start + (end - start) u; the span ends exactly at u = 0 and 1."""
        a, b = starts[span], ends[span]
        return np.where(u == 0, a, np.where(u == 1, b, a + (b - a) * u))

    # ------------------------------------------------------------------ the box
    def box_bound(self) -> float:
        """The bound of :meth:`bounding_box`: 8 (d + 1) eps max |P_i|.

        >>> import polarcad
        >>> polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).box_bound() == 24 * 2.0 ** -52 * 2.0
        True
        """
        return 8 * (self.degree + 1) * EPS * self._scale()

    def bounding_box(self) -> tuple[np.ndarray, np.ndarray]:
        """The tight axis-aligned box of the curve: ``(lower, upper)``, each of shape ``(dim,)``.

        Over [0, 1] for a Bezier curve, over the domain for a B-spline; from the
        ends and the roots of each coordinate's derivative (the hodograph's
        coordinates; for a rational curve the numerators A_i' w - A_i w' of
        degree 2d - 2), span by span. Not the control-polygon box, which holds it.

        Accuracy: each face is a computed curve value (within 4 d eps S of the
        exact point at some parameter) and the exact box lies inside the
        returned one widened by :meth:`box_bound` = 8 (d + 1) eps S, S = max |P_i|.
        Exact curves are searched in float64 (module docstring).

        Examples
        --------
        The unit circle's upper half as a rational quadratic pair, and a parabola:

        >>> import polarcad
        >>> arc = polarcad.BSplineCurve([[1, 0], [1, 1], [-1, 1], [-1, 0]], [0, 0, 0, 0.5, 1, 1, 1],
        ...                            weights=[1, 0.5, 0.5, 1])
        >>> lower, upper = arc.bounding_box()
        >>> lower.tolist(), [round(float(x), 15) for x in upper]
        ([-1.0, 0.0], [1.0, 1.0])
        >>> polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).bounding_box()
        (array([0., 0.]), array([2., 1.]))
        """
        values, points, _, _, rational = self._span_arrays()
        lower, upper = extrema.box(values, points, rational)
        lower.setflags(write=False)
        upper.setflags(write=False)
        return lower, upper

    # ------------------------------------------------------------------ closest points
    def distance_bound(self, point: Any) -> float:
        """The accuracy of :meth:`closest_point` at ``point``: 16 (d + dim) eps (max |P_i| + |p|).

        >>> import polarcad
        >>> polarcad.BezierCurve([[0.0, 0.0], [4.0, 0.0]]).distance_bound([0.0, 3.0]) == 48 * 2.0 ** -52 * 7.0
        True
        """
        target = _targets(point, self.dim, "point", 1)
        return 16 * (self.degree + self.dim) * EPS * (self._scale() + float(np.sqrt((target**2).sum())))

    def _candidates(self, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(target, native t, distance) of every candidate, and the tie tolerance per target."""
        values, points, starts, ends, rational = self._span_arrays()
        scale = float(np.abs(points).max())
        ties = 16 * (self.degree + self.dim) * EPS * (scale + np.sqrt((targets**2).sum(axis=1)))
        if self.degree == 0:  # a point: every parameter is as close as any other
            distance = np.sqrt(((targets - points[0, 0]) ** 2).sum(axis=1))
            index = np.arange(targets.shape[0])
            return index, np.full(index.shape, starts[0]), distance, ties
        index, span, u, distance = extrema.closest_candidates(values, points, rational, targets, 2 * ties)
        return index, self._native(u, span, starts, ends), distance, ties

    def closest_points(self, points: Any) -> tuple[np.ndarray, np.ndarray]:
        """For many points ``(N, dim)`` at once: the closest parameters ``(N,)`` and distances ``(N,)``.

        Vectorised over the points (the spans' equations are formed once; the
        root finder runs on all candidate (point, span) pairs together). Each
        parameter is the smallest among ties (see :meth:`closest_point`).

        Examples
        --------
        >>> import polarcad
        >>> line = polarcad.BezierCurve([[0.0, 0.0], [4.0, 0.0]])
        >>> ts, distances = line.closest_points([[1.0, 1.0], [8.0, 3.0]])
        >>> ts.tolist(), distances.tolist()
        ([0.25, 1.0], [1.0, 5.0])
        """
        targets = _targets(points, self.dim, "points", 2)
        if targets.shape[0] == 0:
            return np.zeros(0), np.zeros(0)
        index, ts, distance, ties = self._candidates(targets)
        order = np.lexsort((ts, distance, index))
        index, ts, distance = index[order], ts[order], distance[order]
        first = np.flatnonzero(np.r_[True, index[1:] != index[:-1]])
        best_t, best_distance = np.empty(targets.shape[0]), np.empty(targets.shape[0])
        best_t[index[first]], best_distance[index[first]] = ts[first], distance[first]
        # among ties, the smallest parameter
        tied = distance <= best_distance[index] + ties[index]
        smallest = np.full(targets.shape[0], np.inf)
        np.minimum.at(smallest, index[tied], ts[tied])
        return smallest, best_distance

    def closest_point(self, point: Any, every: bool = False) -> tuple[Any, float]:
        """The parameter where the curve is closest to ``point``, and the distance: ``(t, distance)``.

        The global minimum of |C(t) - p| over [0, 1] (Bezier) or the domain
        (B-spline), ends included: the candidates are the span ends and the
        roots of (C(t) - p) . C'(t) (degree 2d - 1; rational, its numerator times
        w^3, degree 3d - 2), found by subdivision and polished by Newton. Robust
        for points off the curve, far away, on it, near ends and cusps (C' = 0
        is a root of the equation, so a cusp is a candidate), in any dimension.

        Parameters
        ----------
        point : array_like, shape (dim,)
        every : bool
            False: the smallest parameter among the closest ones. True: all of
            them, a sorted array: every parameter whose distance is within
            :meth:`distance_bound` of the least (a closed curve's both ends,
            the two feet of a symmetric curve), one per connected set of ties
            (where the curve stays that close between two of them, as on a
            circle around its center, they are one contact, reported once).

        Returns
        -------
        (float, float) or (numpy.ndarray, float)

        Accuracy: the distance is within :meth:`distance_bound` =
        16 (d + dim) eps (max |P_i| + |p|) of the exact least distance, and the
        point at the returned parameter is that far from ``point`` (within the
        same bound). Ties are parameters within that bound of the least distance.

        Examples
        --------
        >>> import polarcad
        >>> parabola = polarcad.BezierCurve([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])   # y = x^2
        >>> parabola.closest_point([0.0, -1.0])
        (0.5, 1.0)
        >>> closed = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [-1.0, 1.0], [0.0, 0.0]])
        >>> closed.closest_point([0.0, -1.0], every=True)
        (array([0., 1.]), 1.0)
        """
        target = _targets(point, self.dim, "point", 1)[None, :]
        index, ts, distance, ties = self._candidates(target)
        least = float(distance.min())
        limit = least + float(ties[0])
        if not as_flag(every, "every"):
            return float(ts[distance <= limit].min()), least
        return self._merge(ts[distance <= limit], distance[distance <= limit], target[0], limit), least

    def _merge(self, ts: np.ndarray, distance: np.ndarray, target: np.ndarray, limit: float) -> np.ndarray:
        """Sorted parameters within ``limit``, neighbours merged where the curve between them stays within it (one contact)."""
        order = np.lexsort((distance, ts))
        ts, distance = ts[order], distance[order]
        if ts.size > 1:
            curve: Any = self.to_float()
            middle = curve.evaluate((ts[:-1] + ts[1:]) / 2)
            apart = np.sqrt(((middle - target) ** 2).sum(axis=1)) > limit
            groups = np.cumsum(np.r_[0, apart])
            keep = [int(np.flatnonzero(groups == g)[np.argmin(distance[groups == g])]) for g in range(int(groups[-1]) + 1)]
            ts = ts[keep]
        result = np.array(ts, dtype=np.float64)
        result.setflags(write=False)
        return result

    def locate(self, point: Any, tolerance: float | None = None) -> np.ndarray:
        """Every parameter at which ``point`` lies on the curve within ``tolerance``: a sorted array (empty when none).

        The local minima of |C(t) - p| (the closest-point candidates) whose
        distance is at most ``tolerance``; a self-intersection point gives one
        parameter per branch. Unlike dhermes/bezier's ``Curve.locate`` (None when
        off the curve, an error for several), this always returns an array.

        Parameters
        ----------
        point : array_like, shape (dim,)
        tolerance : float, optional
            A distance in the curve's units; default :meth:`distance_bound`
            (16 (d + dim) eps (max |P_i| + |p|): a point computed on the curve
            in float64 is found).

        Examples
        --------
        >>> import polarcad
        >>> curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, -1.0], [5.0, 1.0]])
        >>> curve.locate(curve(0.75)).tolist()
        [0.75]
        >>> curve.locate([0.0, 1.0]).tolist()
        []
        """
        target = _targets(point, self.dim, "point", 1)
        if tolerance is None:
            limit = self.distance_bound(target)
        else:
            number = isinstance(tolerance, numbers.Real) and not isinstance(tolerance, (bool, np.bool_))
            if not number or not np.isfinite(float(tolerance)) or tolerance < 0:
                raise InvalidParameterError(f"tolerance must be a finite non-negative distance, got {tolerance!r}")
            limit = float(tolerance)
        _, ts, distance, _ = self._candidates(target[None, :])
        return self._merge(ts[distance <= limit], distance[distance <= limit], target, limit)

