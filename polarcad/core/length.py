"""Arc length with a certified error bound: ``length(a, b)`` and its inverse ``parameter_at_length``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational. The numerical work, and the proof of
the bound, is in :mod:`polarcad.core.kernels.quadrature`: on every Bezier piece
the speed |C'| = |N| / W^2 (N = A' W - A W' for a rational piece, the hodograph
of a polynomial one, both in Bernstein form), adaptive Gauss-Legendre rules of
8 to 128 points certified by the Bernstein-ellipse bound, and the
chord <= length <= polygon bracket near cusps; every rounding is bounded too.

Lengths are not rational numbers: an exact (Fraction) curve is measured in
float64 from its exact speed polynomials (formed exactly, rounded once), and
the result is a float with its bound.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any, Literal, overload

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import as_flag
from polarcad.core.base import CurveBase
from polarcad.core.kernels import arclength, nli
from polarcad.core.kernels import quadrature as quad
from polarcad.core.kernels.rational import homogeneous
from polarcad.core.types import ParametersLike, Real, Scalar
from polarcad.errors import InvalidParameterError

__all__ = ["LengthMixin", "DEFAULT_RTOL"]

DEFAULT_RTOL = 64 * quad.EPS
"""The default target of the discretisation bound, relative to the length (rounding adds its own floor)."""


def _tolerance(tolerance: Any) -> float | None:
    if tolerance is None:
        return None
    if isinstance(tolerance, (bool, np.bool_)) or not isinstance(tolerance, (int, float, np.integer, np.floating, Fraction)):
        raise InvalidParameterError(f"tolerance must be a positive finite number or None, got {tolerance!r}")
    value = float(tolerance)
    if not (np.isfinite(value) and value > 0):
        raise InvalidParameterError(f"tolerance must be a positive finite number or None, got {value!r}")
    return value


def _norm(vectors: np.ndarray) -> np.ndarray:
    """2-norms along the last axis without overflow or underflow (scaled by the largest entry)."""
    largest = np.max(np.abs(vectors), axis=-1, keepdims=True)
    safe = np.where(largest > 0, largest, 1.0)
    return (safe * np.sqrt(np.sum((vectors / safe) ** 2, axis=-1, keepdims=True)))[..., 0]


def _ratio(weights: np.ndarray | None) -> float:
    return 1.0 if weights is None else float(np.max(weights) / np.min(weights))


def _normalised(pieces: np.ndarray, error: np.ndarray, rational: bool, exact: bool) -> tuple[np.ndarray, np.ndarray, float]:
    """The pieces' points scaled by a power of 2 to magnitude about 1 (exact, barring underflow), and that power.

    Lengths scale with the points, so the quadrature runs on O(1) numbers:
    squares of speeds neither overflow nor underflow at any coordinate size.
    """
    coordinates = pieces[:, :, :-1] if rational else pieces
    magnitude = float(np.max(np.abs(np.asarray(coordinates, dtype=np.float64))))
    if not magnitude > 0 or not np.isfinite(magnitude):
        return pieces, error, 1.0
    exponent = int(np.frexp(magnitude)[1])
    factor: Any = Fraction(2) ** -exponent if exact else float(np.ldexp(1.0, -exponent))
    scaled = pieces.copy()
    if rational:
        scaled[:, :, :-1] = coordinates * factor
    else:
        scaled = coordinates * factor
    error = error.copy()
    error[:, 0] *= float(factor)  # the coordinates' bound scales with them, the weights' does not
    return scaled, error, float(np.ldexp(1.0, exponent))


class _Measured:
    """A curve's speed on [start, end] as quadrature intervals, with the native map of each piece."""

    __slots__ = ("intervals", "origins", "scales", "extra", "domain", "size")

    def __init__(self, intervals: quad.Intervals, origins: np.ndarray, scales: np.ndarray, extra: float,
                 domain: tuple[float, float], size: float) -> None:
        self.intervals, self.origins, self.scales, self.extra, self.domain = intervals, origins, scales, extra, domain
        self.size = size  # the power of 2 the quadrature's lengths are in units of


class LengthMixin(CurveBase):
    """The methods of :mod:`polarcad.core.length` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, LengthMixin)
    True
    """

    __slots__ = ()

    # ------------------------------------------------------------------ helpers
    def _length_domain(self) -> tuple[Real, Real]:
        domain = getattr(self, "domain", None)
        if domain is not None:
            return (domain[0], domain[1])
        return (Fraction(0), Fraction(1)) if self._exact else (0.0, 1.0)

    def _length_range(self, a: Scalar | None, b: Scalar | None, extrapolate: bool) -> tuple[Real, Real]:
        """[start, end] in the curve's arithmetic, ordered; outside the domain only with ``extrapolate``."""
        low, high = self._length_domain()
        start = low if a is None else _checks.as_parameter(a, self._exact, "the interval start a")
        end = high if b is None else _checks.as_parameter(b, self._exact, "the interval end b")
        for value, what in ((start, "the interval start a"), (end, "the interval end b")):
            if not extrapolate and not low <= value <= high:
                raise InvalidParameterError(
                    f"{what} must lie in the domain [{_checks.format_number(low)}, {_checks.format_number(high)}], "
                    f"got {_checks.format_number(value)} (pass extrapolate=True to measure the extended polynomial)"
                )
        return (start, end) if start <= end else (end, start)

    def _piece_values(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Every Bezier piece's kernel values ``(P, d + 1, c)``, its native [start, end], and two bounds per piece.

        A float curve other than a polynomial Bezier one is first translated by
        its first control point (so that rounding scales with the curve's size,
        not its distance from the origin); the translated points are within
        u |P_i - P_0| of the exact ones, which moves a piece's length by at most
        2 d or 4 d (w_max / w_min) times that (the last result, in length units;
        the rational bound from C' = sum_(i<j) w_i w_j (P_i - P_j) K_ij / w^2).
        The other bound is the Bezier extraction's (4 d eps of the span's de Boor
        points, convex stages), for the pieces' coefficients.
        """
        knots = getattr(self, "_knots", None)
        d = self.degree
        rational = self._weights is not None
        translate = not self._exact and (rational or knots is not None)
        points = self._points - self._points[0] if translate else self._points
        values = homogeneous(points, self._weights, self._exact) if rational else points
        moved = np.zeros(1)
        if knots is None:
            zero, one = self._length_domain()
            if translate:
                moved = 4 * d * quad.U * np.array([_ratio(self._weights) * float(np.max(_norm(points)))])
            return values[None], np.array([zero], dtype=object), np.array([one], dtype=object), np.zeros((1, 2)), moved
        from polarcad.core.kernels import deboor

        spans = np.asarray(self._span_table()[0], dtype=np.intp)  # type: ignore[attr-defined]
        pieces = deboor.bezier_extraction(values, knots, d, spans)
        error, moved = np.zeros((spans.shape[0], 2)), np.zeros(spans.shape[0])  # the coordinates' and the weights' bounds
        if not self._exact:
            window = spans[:, None] - d + np.arange(d + 1)[None, :]
            local = np.abs(values[window])
            largest = np.max(local, axis=1)
            error[:, 0] = 4 * d * quad.EPS * _norm(largest[:, :-1] if rational else largest)
            if rational:
                error[:, 1] = 4 * d * quad.EPS * largest[:, -1]
            size = np.max(_norm(np.asarray(points, dtype=np.float64)[window]), axis=1)
            if rational:
                weights = np.asarray(self._weights)[window]
                moved = 4 * d * quad.U * size * np.max(weights, axis=1) / np.min(weights, axis=1)
            else:
                moved = 2 * d * quad.U * size
        return pieces, knots[spans].astype(object), knots[spans + 1].astype(object), error, moved

    def _measure(self, start: Real, end: Real) -> _Measured:
        """The speed of the pieces over [start, end] (start < end) as quadrature intervals."""
        pieces, lefts, rights, error, moved = self._piece_values()
        first = int(np.clip(np.searchsorted(rights, np.array([start], dtype=object), side="right")[0], 0, len(rights) - 1))
        last = int(np.clip(np.searchsorted(lefts, np.array([end], dtype=object), side="left")[0] - 1, first, len(rights) - 1))
        pieces, lefts, rights, error = pieces[first:last + 1], lefts[first:last + 1], rights[first:last + 1], error[first:last + 1]
        width = rights - lefts
        local = [(start - lefts[0]) / width[0], (end - lefts[-1]) / width[-1]]
        u_start = np.array([local[0]] + [0] * (len(lefts) - 1), dtype=object)
        u_end = np.array([1] * (len(lefts) - 1) + [local[1]], dtype=object)
        rational = self._weights is not None
        moved = moved[first:last + 1] * np.abs(np.asarray(u_end - u_start, dtype=np.float64))  # the pieces' parts measured
        extra = float(np.sum(moved))
        pieces, error, scale = _normalised(pieces, error, rational, self._exact)
        if self._exact:
            pieces = pieces.copy()
            for k in {0, len(lefts) - 1}:
                if (u_start[k], u_end[k]) != (0, 1):
                    pieces[k] = nli.segment_kernel(pieces[k], u_start[k], u_end[k])
            N, W, eN, eW = quad.speed_polynomials(pieces, rational)
        else:
            N, W, eN, eW = quad.speed_polynomials(np.asarray(pieces, dtype=np.float64), rational)
            d = self.degree
            if rational:  # N = A' W - A W': |dN| <= |dA'| w + |A'| |dw| + |dA| |w'| + |A| |dw'| <= 4 d (|dA| w_max + |dw| |A|_max)
                floats = np.asarray(pieces, dtype=np.float64)
                a_max, w_max = np.max(_norm(floats[:, :, :-1]), axis=1), np.max(floats[:, :, -1], axis=1)
                eN = eN + (4 * d * (error[:, 0] * w_max + error[:, 1] * a_max) * (1 + quad.EPS))[:, None]
                eW = eW + error[:, 1]
            else:
                eN = eN + (2 * d * error[:, 0])[:, None]
            N, W, eN, eW, clipped = self._clip(N, W, eN, eW, u_start.astype(np.float64), u_end.astype(np.float64))
            extra += clipped
        origins = np.array([float(x) for x in lefts + width * u_start])
        scales = np.array([float(x) for x in width * (u_end - u_start)])
        count = len(lefts)
        intervals = quad.Intervals(np.arange(count), np.zeros(count), np.ones(count), N, W, eN, eW, np.zeros(count, dtype=np.intp))
        return _Measured(intervals, origins, scales, extra, (float(start), float(end)), scale)

    def _clip(self, N: np.ndarray, W: np.ndarray, eN: np.ndarray, eW: np.ndarray, u_start: np.ndarray,
              u_end: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, float]:
        """N and W of the first and last piece restricted to [u_start, u_end] (float64), scaled to the sub-piece's parameter.

        Blossoms of N and W (nli.segment_kernel, 4 n eps S); outside [0, 1] the
        errors grow by (|1 - u| + |u|)^n. A B-spline's local ends (a - t_k) /
        (t_(k+1) - t_k) are rounded (3 u relative): ``extra`` bounds what that
        moves the length (the moved parameter times a bound of the speed).
        """
        N, W, eN, eW = N.copy(), W.copy(), eN.copy(), eW.copy()
        n, degree_w = N.shape[1] - 1, W.shape[1] - 1
        extra = 0.0
        for k in sorted({0, N.shape[0] - 1}):
            us, ue = float(u_start[k]), float(u_end[k])
            if (us, ue) == (0.0, 1.0):
                continue
            grow = max(abs(1 - us) + abs(us), abs(1 - ue) + abs(ue))
            nmax = float(np.sqrt(np.sum(np.max(np.abs(N[k]), axis=0) ** 2)))
            wmax = float(np.max(np.abs(W[k])))
            clipped = nli.segment_kernel(N[k], us, ue) * (ue - us)
            e_n = grow**n * (float(np.max(eN[k])) + 4 * n * quad.EPS * nmax) * abs(ue - us) * (1 + quad.EPS)
            N[k] = clipped
            eN[k] = e_n + quad.EPS * np.linalg.norm(clipped, axis=-1)
            if degree_w:
                W[k] = nli.segment_kernel(W[k][:, None], us, ue)[:, 0]
                eW[k] = grow**degree_w * (eW[k] + 4 * degree_w * quad.EPS * wmax)
            low = float(np.min(W[k])) - eW[k]
            if not low > 0:
                raise InvalidParameterError(
                    f"the weight function must stay positive on the interval, got weights down to {low!r} "
                    "on the extrapolated piece (measure inside the domain)"
                )
            if getattr(self, "_knots", None) is not None:
                speed = (grow**n * nmax + float(np.max(eN[k]))) / low**2
                extra += 3.01 * 0.5 * quad.EPS * (abs(us) * (us != 0) + abs(ue) * (ue != 1)) * speed
        return N, W, eN, eW, extra

    def _partition(self, start: Real, end: Real, tolerance: float | None) -> tuple[quad.Partition, _Measured]:
        measured = self._measure(start, end)
        return quad.adaptive_length(measured.intervals, tolerance, DEFAULT_RTOL), measured

    # ------------------------------------------------------------------ public
    @overload
    def length(self, a: Scalar | None = ..., b: Scalar | None = ..., *, tolerance: Scalar | None = ...,
               with_bound: Literal[False] = ..., extrapolate: bool = ...) -> float: ...

    @overload
    def length(self, a: Scalar | None = ..., b: Scalar | None = ..., *, tolerance: Scalar | None = ...,
               with_bound: Literal[True], extrapolate: bool = ...) -> tuple[float, float]: ...

    def length(self, a: Scalar | None = None, b: Scalar | None = None, *, tolerance: Scalar | None = None,
               with_bound: bool = False, extrapolate: bool = False) -> float | tuple[float, float]:
        """The arc length of the curve between parameters a and b, with a certified error bound.

        Parameters
        ----------
        a, b : real, optional
            The parameters of the piece (defaults: the whole curve, [0, 1] for a
            Bezier curve, the domain for a B-spline). a > b measures the same
            piece (a length has no direction); a == b gives 0.
        tolerance : positive real, optional
            Target for the bound (absolute, in the curve's length unit). The
            default aims the discretisation part at ``DEFAULT_RTOL`` (64 eps)
            times the length; rounding adds its own floor, which no tolerance
            goes under: the bound returned says what was reached. Measured
            (tests/core/test_length.py): median bounds of 34 eps L for
            polynomial curves of degree <= 5, 180 eps L rational, about 330
            and 1,300 eps L above degree 5 (far-apart weights cost more).
        with_bound : bool
            Return ``(length, bound)`` instead of the length.
        extrapolate : bool
            Allow a and b outside the domain (the end pieces' polynomials extend).

        Returns
        -------
        float, or (float, float)
            The length L~ and, with ``with_bound``, a bound B with
            ``|L~ - L| <= B`` for the exact length L of the exact curve given
            (float64 input: of the curve its floats define), proven in
            :mod:`polarcad.core.kernels.quadrature`. Exact (Fraction) curves
            are measured in float64 from their exact speed polynomials.

        Raises
        ------
        InvalidParameterError
            For a non-finite or out-of-domain a or b, a bad tolerance, or an
            extrapolated rational piece whose weights do not stay positive.

        Examples
        --------
        >>> import polarcad
        >>> arc = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2 ** -0.5, 1.0])
        >>> length, bound = arc.length(with_bound=True)          # a quarter of the unit circle
        >>> abs(length - np.pi / 2) <= bound <= 400 * quad.EPS * np.pi / 2
        True
        >>> polarcad.BezierCurve([[0.0, 0.0], [3.0, 4.0]]).length(0.5, 0.25)
        1.25
        """
        tolerance_value = _tolerance(tolerance)
        with_bound = as_flag(with_bound, "with_bound")
        start, end = self._length_range(a, b, as_flag(extrapolate, "extrapolate"))
        if start == end:
            return (0.0, 0.0) if with_bound else 0.0
        partition, measured = self._partition(start, end, tolerance_value)
        size = measured.size
        value, bound = partition.total * size, partition.total_bound * size + measured.extra
        return (value, bound) if with_bound else value

    def parameter_at_length(self, s: Scalar | ParametersLike, *, fraction: bool = False, tolerance: Scalar | None = None,
                            with_bound: bool = False) -> Any:
        """The parameter t at which the arc length from the curve's start reaches s (vectorised over many s).

        Parameters
        ----------
        s : real or array_like, shape (N,)
            Lengths from the start (the domain's start), each in [0, L] with L
            ``self.length()``; with ``fraction=True`` fractions of L in [0, 1].
        fraction : bool
            Read s as fractions of the length.
        tolerance : positive real, optional
            As in :meth:`length` (one pass measures the whole curve, every s is
            then found on its interval: no quadrature per s).
        with_bound : bool
            Also return a bound of each parameter's error.

        Returns
        -------
        float or numpy.ndarray, or a pair with the bounds
            t (native parameters: [0, 1] for a Bezier curve, the domain for a
            B-spline), monotone in s; with ``with_bound``, B with |t - t*| <= B,
            t* the exact parameter of the length asked for (of s times the
            exact length, for fractions). B is the length error over a lower
            bound of the speed there, or, where the speed may vanish (cusps),
            the distance to the interval ends whose certified lengths bracket s.

        Raises
        ------
        InvalidParameterError
            For non-finite s, s outside [0, L] (or [0, 1] with ``fraction``),
            a bad tolerance, or a curve of length 0.

        Examples
        --------
        >>> import polarcad
        >>> line = polarcad.BezierCurve([[0.0, 0.0], [3.0, 4.0]])
        >>> line.parameter_at_length([0.0, 2.5, 5.0])
        array([0. , 0.5, 1. ])
        >>> arc = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2 ** -0.5, 1.0])
        >>> t, bound = arc.parameter_at_length(0.5, fraction=True, with_bound=True)   # 45 degrees
        >>> x, y = arc(t)
        >>> bool(abs(x - y) < 1e-15 and bound < 1e-12)
        True
        """
        tolerance_value = _tolerance(tolerance)
        fraction, with_bound = as_flag(fraction, "fraction"), as_flag(with_bound, "with_bound")
        scalar = np.ndim(np.asarray(s, dtype=object)) == 0
        targets = _checks.as_parameters([s] if scalar else s, False, "the lengths s")
        start, end = self._length_range(None, None, False)
        partition, measured = self._partition(start, end, tolerance_value)
        size = measured.size
        total, slack = partition.total * size, measured.extra
        if not total > 0:
            raise InvalidParameterError("parameter_at_length needs a curve of positive length, got a curve of length 0")
        limit, what = (1.0, "fractions of the length") if fraction else (total, "lengths")
        outside = np.flatnonzero((targets < 0) | (targets > limit))
        if outside.size:
            raise InvalidParameterError(
                f"{what} must lie in [0, {limit!r}], got {float(targets[outside[0]])!r} at index {int(outside[0])}"
            )
        if fraction:
            slack += float(np.max(targets, initial=0.0)) * partition.total_bound * size
            targets = np.minimum(targets * partition.total, partition.total)
        else:
            targets = np.minimum(targets / size, partition.total)  # a power of 2: exact
        t, bound = arclength.invert(partition, targets, measured.origins, measured.scales, measured.domain, slack / size)
        t = np.clip(t, measured.domain[0], measured.domain[1])
        if scalar:
            return (float(t[0]), float(bound[0])) if with_bound else float(t[0])
        return (t, bound) if with_bound else t
