"""Tensor-product B-spline surfaces (polynomial and rational, clamped or not): the curve operations, one direction at a time.

A B-spline surface with control grid P_ij ``(m + 1, n + 1, dim)``, u knots
s_0 .. s_(m+p+1) and v knots t_0 .. t_(n+q+1) (degrees p, q) is, on each
non-empty span pair [s_k, s_(k+1)] x [t_l, t_(l+1)], a tensor-product
polynomial with a polar form F_kl[u_1..u_p ; v_1..v_q], symmetric and affine
in each argument of each group; P_ij = F_kl[s_(i+1)..s_(i+p) ; t_(j+1)..t_(j+q)].

Every operation in one direction is the :class:`~polarcad.BSplineCurve`
operation on the surface seen as ONE curve in that direction (the u-curve
view :meth:`~polarcad.core.surface_base.SurfaceBase._u_curve_values`: row i is
the whole (homogeneous) row P_i0 .. P_in, a curve of dimension (n + 1) c), and a
two-direction operation is the u-operation, then the v-operation on the v-view
of its result; a rational surface runs both on its homogeneous points and is
projected once, at the end. So everything is exact with Fractions, and the
curve's fast paths, joins and clamped-end rules carry over.

Longer than 500 lines because the class is the public edge of every B-spline
surface operation (each method's direction-naming checks and runnable
examples), as :mod:`polarcad.core.bspline` is for the curves; the array work is
in :mod:`polarcad.core.kernels.surface_knots` (the direction views in
:mod:`polarcad.core.kernels.surface`).

Accuracy (float64, eps = 2**-52)
--------------------------------
A curve de Boor-Ramshaw stage computes ``beta x + alpha y`` with
alpha = (t - t_j) / width and beta = (t_r - t) / width (3 roundings each), one
product and one sum: every term of a value that went through r stages carries
at most 5 r roundings of u = eps / 2, so ``|computed - exact| <= gamma_(5r) S``
with S the same stages run on |P| with |alpha|, |beta| (for convex stages,
everything inside the domain, simply the same operation on |P|).

Two directions: the u-operation gives rows R~ = R + E with
|E| <= gamma_(5 r_u) |L| |P| (L the u-operation's stage product), the v-operation
on R~ gives M R~ with its own error gamma_(5 r_v) |M| |R~|; its input error
propagates as |M E| <= |M| |E|, and |R~| <= (1 + gamma_(5 r_u)) |L| |P|. In all
``|Q - exact| <= gamma_(5 (r_u + r_v)) S <= 3 (r_u + r_v) eps S``, S = |M| |L| |P|:
the double recurrence run on |P| with absolute weights (the tensor product
of the two absolute operators). Per result, with p, q the degrees:

=======================  =========================  ==================================
result                   stages r_u + r_v           bound on every coordinate
=======================  =========================  ==================================
evaluate, __call__       p + q                      3 (p + q) eps S
patch, bezier_patches    p + q                      3 (p + q) eps S
trim (split_u, split_v)  at most 2 p + 2 q          6 (p + q) eps S
insert_knot_u            times                      3 times eps S (untouched rows: bit for bit)
iso_u / iso_v            p / q                      3 p eps S / 3 q eps S
derivative (du, dv)      p + q (+ difference)       4 (p + q) eps S (polynomial; rational: below)
elevate                  convex                     elevation_bound(p, times_u, S) + elevation_bound(q, times_v, S)
=======================  =========================  ==================================

(S for elevate: the largest absolute coordinate, as for the curves: the
v-elevation is a convex map, so the u-elevation's error passes through it
undiminished but not amplified; an unclamped direction is clamped first, which
adds trim's bound.) A rational surface: the homogeneous points
(w P, w) obey the bound with S of the homogeneous points, plus eps S for the
rounding of w P on input and of the stored projection; its points are within
(3 r + 1) eps R, R = (S_wP + |P| S_w) / |w| (tests/core/test_bspline_surface.py
measures every row of the table against exact Fractions). A rational
surface's partial derivative S^(k,l) is the two-variable quotient rule
(:func:`~polarcad.core.kernels.surface.project_mixed`) on the homogeneous
partials H^(i,j) = (A, w)^(i,j), each within c0 eps S^(i,j), c0 = 4 (p + q) + 1
(the polynomial bound plus the rounding of w P). To first order in eps, as the
curve's R_m (:mod:`polarcad.core.kernels.derivatives`):
``|computed - exact| <= (c0 + (k + l + 1) ((k + 1) (l + 1) + 2) / 2) eps R_kl``
with the running scale::

    R_kl = (S^A_kl + S^w_00 |S^(k,l)| + sum_((i,j) != 0) C(k,i) C(l,j) (S^w_ij |S^(k-i,l-j)| + |w_ij| R_(k-i,l-j))) / |w|.

Derivation: the (k + 1)(l + 1) - 1 terms meet at most T + 3 roundings
(T = (k + 1)(l + 1) - 1 subtractions, two products, the division), each
relative to a term bounded by R_kl; the input errors propagate through the
same sum as S^A, S^w and the earlier R's; the induction over the at most
k + l + 1 nested orders adds the roundings of each level.

Orientation: the normal is S_u x S_v. :meth:`BSplineSurface.reverse_u`,
:meth:`~BSplineSurface.reverse_v`, :meth:`~BSplineSurface.transpose` and a
:meth:`~BSplineSurface.trim` or :meth:`~BSplineSurface.patch` with exactly one
reversed interval (a > b or c > d) flip it; two reversed intervals keep it.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import as_count, as_flag, check_batch
from polarcad.core.bezier import MAX_DEGREE_ELEVATED
from polarcad.core.bspline import BSplineCurve
from polarcad.core.elevation import _in_bezier_form
from polarcad.core.kernels import deboor
from polarcad.core.kernels import knots as knot_kernels
from polarcad.core.kernels.surface import from_u_view, from_v_view, project_mixed, u_view, v_view
from polarcad.core.kernels.surface_knots import (
    elevate_view,
    elevation_work,
    ends_blossoms,
    far_trim_view,
    tensor_derivatives,
    tensor_values,
)
from polarcad.core.surface import BezierSurface
from polarcad.core.surface_base import GridLike, GridWeightsLike, SurfaceBase, surface_arrays
from polarcad.core.types import KnotsLike, ParametersLike, Real, Scalar
from polarcad.errors import InvalidCurveError, InvalidParameterError, UnsupportedOperationError

__all__ = ["MAX_EXACT_ELEVATION_WORK", "BSplineSurface"]

MAX_EXACT_ELEVATION_WORK = 200_000
"""The most work one :meth:`BSplineSurface.elevate` of an EXACT (Fraction) surface may take, in units of
:func:`~polarcad.core.kernels.surface_knots.elevation_work` (new rows x columns of the direction view
x terms per value, both directions summed: the view's column count (n + 1) c is counted).

A unit costs 8 to 54 microseconds (measured on rational 3-d views, degrees
1 to 25, 1 to 30 spans, times 1 to 10), so one call stays within about 10 s; an exact (25, 25) rational surface in 1-d of two spans each way
elevated (1, 1) is 88 920 units (measured 1.0 s), in one span (Bezier form)
2 968 units (0.03 s). Float64 surfaces are not counted
(O(n d^2) per step); :data:`~polarcad.core.bezier.MAX_DEGREE_ELEVATED` bounds
every degree."""

_format = _checks.format_number
CurveStep = Callable[[BSplineCurve], BSplineCurve]


def _curve(values: np.ndarray, knots: np.ndarray, exact: bool) -> BSplineCurve:
    """A direction view ``(count, columns)`` as a polynomial B-spline curve over ``knots`` (no checks)."""
    return BSplineCurve._trusted(np.ascontiguousarray(values), None, exact, knots)


def _elevated_exactly(curve: BSplineCurve, times: int, bezier_form: bool) -> BSplineCurve:
    """An exact direction view elevated ``times`` times (clamped first): :func:`~polarcad.core.kernels.surface_knots.elevate_view`."""
    clamped = curve if curve.is_clamped else curve.trim(*curve.domain)
    values, knots = elevate_view(clamped._values(), clamped._knots, clamped.degree, times, bezier_form)
    return _curve(values, knots, True)


def _in_direction(direction: str, step: CurveStep, curve: BSplineCurve) -> BSplineCurve:
    """``step(curve)`` with a parameter error's message naming the direction."""
    try:
        return step(curve)
    except InvalidParameterError as error:
        raise InvalidParameterError(f"in the {direction} direction: {error}") from None


class BSplineSurface(SurfaceBase):
    """A tensor-product B-spline surface of degrees (p, q) >= 1, polynomial or rational, in any dimension.

    Parameters
    ----------
    points : array_like, shape (m + 1, n + 1, dim)
        The control grid, u index first.
    u_knots, v_knots : array_like, shapes (m + p + 2,) and (n + q + 2,)
        Full knot vectors with the :class:`~polarcad.BSplineCurve` conventions:
        p = len(u_knots) - m - 2, q = len(v_knots) - n - 2; non-decreasing,
        finite, interior multiplicity <= the degree, ends <= degree + 1;
        clamped or not.
    weights : array_like, shape (m + 1, n + 1), optional
        Positive finite weights (rational surface).

    Raises
    ------
    InvalidCurveError
        For every violation above, naming the direction, the value and where it is.

    Examples
    --------
    >>> grid = [[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 2.0, 0.0]], [[1.0, 0.0, 1.0], [1.0, 1.0, 1.0], [1.0, 2.0, 1.0]]]
    >>> surface = BSplineSurface(grid, [0, 0, 1, 1], [0, 0, 0, 1, 1, 1])
    >>> surface.degrees, surface.u_domain, surface(0.5, 0.5).tolist()
    ((1, 2), (0.0, 1.0), [0.5, 1.0, 0.5])
    """

    __slots__ = ("_points", "_weights", "_exact", "_u_knots", "_v_knots")
    _extra_fields = ("u_knots", "v_knots")

    _u_knots: np.ndarray
    _v_knots: np.ndarray

    def __init__(self, points: GridLike, u_knots: KnotsLike, v_knots: KnotsLike, weights: GridWeightsLike | None = None) -> None:
        grid, grid_weights, exact, (us, vs) = surface_arrays(points, weights, "a B-spline surface", u_knots=u_knots, v_knots=v_knots)
        for direction, knots, count in (("u", us, grid.shape[0]), ("v", vs, grid.shape[1])):
            try:
                knot_kernels.check_knots(knots, count)
            except InvalidCurveError as error:
                raise InvalidCurveError(f"the {direction} knots ({count} control points in {direction}): {error}") from None
        self._assign(grid, grid_weights, exact, us, vs)

    # ------------------------------------------------------------------ attributes
    @property
    def degree_u(self) -> int:
        """The u degree p = len(u_knots) - (number of rows) - 1.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]], [[4.0], [5.0]]], [0, 0, 0.5, 1, 1], [0, 0, 1, 1]).degree_u
        1
        """
        return self._u_knots.shape[0] - self._points.shape[0] - 1

    @property
    def degree_v(self) -> int:
        """The v degree q = len(v_knots) - (number of columns) - 1.

        >>> BSplineSurface([[[0.0], [1.0], [2.0]], [[2.0], [3.0], [4.0]]], [0, 0, 1, 1], [0, 0, 0, 1, 1, 1]).degree_v
        2
        """
        return self._v_knots.shape[0] - self._points.shape[1] - 1

    @property
    def u_knots(self) -> np.ndarray:
        """The full u knot vector, read-only ``(m + p + 2,)``.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [0, 0, 1, 1]).u_knots.tolist()
        [0.0, 0.0, 2.0, 2.0]
        """
        return self._u_knots

    @property
    def v_knots(self) -> np.ndarray:
        """The full v knot vector, read-only ``(n + q + 2,)``.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [-1, -1, 1, 1]).v_knots.tolist()
        [-1.0, -1.0, 1.0, 1.0]
        """
        return self._v_knots

    def _knots(self, direction: str) -> np.ndarray:
        return self._u_knots if direction == "u" else self._v_knots

    def _domain(self, direction: str) -> tuple[Real, Real]:
        knots, degree = (self._u_knots, self.degree_u) if direction == "u" else (self._v_knots, self.degree_v)
        start, end = knots[degree], knots[knots.shape[0] - degree - 1]
        return (start, end) if self._exact else (float(start), float(end))

    @property
    def u_domain(self) -> tuple[Real, Real]:
        """(s_p, s_(m+1)): the u range without extrapolation.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [0, 0, 1, 1]).u_domain
        (0.0, 2.0)
        """
        return self._domain("u")

    @property
    def v_domain(self) -> tuple[Real, Real]:
        """(t_q, t_(n+1)): the v range without extrapolation.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [0, 0, 1, 1]).v_domain
        (0.0, 1.0)
        """
        return self._domain("v")

    @property
    def is_clamped(self) -> bool:
        """True when both knot vectors are clamped (the corners are corner control points).

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [0, 0, 1, 1]).is_clamped
        True
        """
        return self._u_curve().is_clamped and self._v_curve().is_clamped

    def _u_curve(self) -> BSplineCurve:
        return _curve(u_view(self._values()), self._u_knots, self._exact)

    def _v_curve(self) -> BSplineCurve:
        return _curve(v_view(self._values()), self._v_knots, self._exact)

    def _span_table(self, direction: str) -> deboor.SpanTable:
        knots, degree = (self._u_knots, self.degree_u) if direction == "u" else (self._v_knots, self.degree_v)
        return knot_kernels.span_table(knots, degree, knots.shape[0] - degree - 1)

    def _parameter(self, value: Scalar, direction: str, what: str, extrapolate: bool) -> Real:
        if type(value) is float and not self._exact and value - value == 0.0:  # a finite Python float: as_parameter's result
            parameter: Real = value
        else:
            parameter = _checks.as_parameter(value, self._exact, what)
        start, end = self._domain(direction)
        if not extrapolate and not start <= parameter <= end:
            raise InvalidParameterError(
                f"{what} must lie in the {direction} domain [{_format(start)}, {_format(end)}], got {parameter} "
                "(pass extrapolate=True to extend the first or last span's polynomial)"
            )
        return parameter

    def _parameters(self, values: ParametersLike, direction: str, extrapolate: bool) -> np.ndarray:
        parameters = _checks.as_parameters(values, self._exact, f"the {direction} parameters")
        start, end = self._domain(direction)
        outside = np.flatnonzero(~np.asarray((parameters >= start) & (parameters <= end), dtype=bool))
        if not extrapolate and outside.size:
            index = int(outside[0])
            raise InvalidParameterError(
                f"the {direction} parameters must lie in the {direction} domain [{_format(start)}, {_format(end)}], "
                f"got {parameters[index]} at index {index} (pass extrapolate=True to extend the first or last span's polynomial)"
            )
        return parameters

    # ------------------------------------------------------------------ conversions
    @classmethod
    def from_bezier(
        cls, surface: BezierSurface, u_domain: tuple[Scalar, Scalar] = (0, 1), v_domain: tuple[Scalar, Scalar] = (0, 1)
    ) -> BSplineSurface:
        """The Bezier surface as a clamped B-spline surface on ``u_domain`` x ``v_domain`` (one span pair).

        >>> patch = BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]])
        >>> BSplineSurface.from_bezier(patch, (0, 2)).u_knots.tolist()
        [0.0, 0.0, 2.0, 2.0]
        """
        if not isinstance(surface, BezierSurface):
            raise InvalidCurveError(f"from_bezier needs a polarcad.BezierSurface, got {type(surface).__name__}")
        knots = []
        for direction, degree, domain in (("u", surface.degree_u, u_domain), ("v", surface.degree_v, v_domain)):
            if degree < 1:
                raise InvalidCurveError(
                    f"a B-spline surface needs degree >= 1 in {direction}, got a degree 0 Bezier surface in {direction}"
                )
            if not isinstance(domain, (tuple, list, np.ndarray)) or len(domain) != 2:
                raise InvalidParameterError(f"the {direction} domain must be a pair (a, b), got {_checks.describe(domain)}")
            start, end = (_checks.as_parameter(x, surface.is_exact, f"the {direction} domain") for x in domain)
            if not start < end:
                raise InvalidParameterError(f"the {direction} domain must be an interval [a, b] with a < b, got [{start}, {end}]")
            knots.append(np.array([start] * (degree + 1) + [end] * (degree + 1), dtype=object if surface.is_exact else np.float64))
        weights = None if surface.weights is None else np.array(surface.weights)
        return cls._trusted(np.array(surface.points), weights, surface.is_exact, *knots)

    def to_bezier(self) -> BezierSurface:
        """The surface as one Bezier surface (reparametrized to [0, 1]^2), when it has one span in each direction.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 2, 2], [0, 0, 1, 1]).to_bezier().points[:, :, 0].tolist()
        [[0.0, 1.0], [2.0, 3.0]]
        """
        counts = len(self._span_table("u")[0]), len(self._span_table("v")[0])
        if counts != (1, 1):
            raise InvalidParameterError(
                f"to_bezier needs one span in each direction, got {counts[0]} x {counts[1]} spans; use bezier_patches()"
            )
        return self.bezier_patches()[0][0]

    # ------------------------------------------------------------------ values
    def _spans(self, direction: str, parameters: np.ndarray) -> np.ndarray:
        return knot_kernels.span_indices(*self._span_table(direction), parameters)

    @_checks.quiet
    def evaluate(self, us: ParametersLike, vs: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The surface at the paired parameters (us[k], vs[k]): ``(N, dim)``, vectorised (de Boor in u, then in v).

        Accuracy: every coordinate within 3 (p + q) eps S (module docstring).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.evaluate([0.0, 0.5], [1.0, 0.5]).tolist()
        [[1.0], [1.5]]
        """
        extrapolate = as_flag(extrapolate, "extrapolate")
        c = self.dim + (self._weights is not None)
        check_batch(_checks.batch_rows(us), 8 * (self.degree_u + 2) * self._points.shape[1] * c + 64 * c, "evaluate")
        u_parameters = self._parameters(us, "u", extrapolate)
        v_parameters = self._parameters(vs, "v", extrapolate)
        if u_parameters.shape != v_parameters.shape:
            raise InvalidParameterError(
                f"us and vs are paired: expected as many v parameters as u parameters ({u_parameters.shape[0]}), "
                f"got {v_parameters.shape[0]}"
            )
        if u_parameters.shape[0] == 0:
            return _checks.frozen(np.zeros((0, self.dim), dtype=object if self._exact else np.float64))
        spans = self._spans("u", u_parameters), self._spans("v", v_parameters)
        values = tensor_values(self._values(), (self._u_knots, self._v_knots), self.degrees, spans, u_parameters, v_parameters)
        points, _ = self._project(values)
        return _checks.frozen(_checks.check_result(np.array(points), "the surface's values"))

    def __call__(self, u: Scalar, v: Scalar, extrapolate: bool = False) -> np.ndarray:
        """The point at (u, v).

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])(0.25, 0.5).tolist()
        [1.0]
        """
        extrapolate = as_flag(extrapolate, "extrapolate")
        dtype = object if self._exact else np.float64
        us = np.array([self._parameter(u, "u", "the parameter u", extrapolate)], dtype=dtype)
        vs = np.array([self._parameter(v, "v", "the parameter v", extrapolate)], dtype=dtype)
        return self.evaluate(us, vs, extrapolate=True)[0]

    @_checks.quiet
    def derivative(self, u: Scalar, v: Scalar, du: int = 1, dv: int = 0, extrapolate: bool = False) -> np.ndarray:
        """The partial derivative d^(du+dv) S / du^du dv^dv at (u, v), polynomial and rational: ``(dim,)``.

        The curve derivative kernels in u on the u-view (orders 0 .. du), then
        in v on each order's row; a rational surface by the two-variable
        quotient rule. Accuracy: 4 (p + q) eps S, S the stages on |P|; rational: the
        quotient rule's first-order bound of the module docstring.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [5.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.derivative(0.5, 0.5).tolist(), surface.derivative(0.5, 0.5, 1, 1).tolist()
        ([3.0], [2.0])
        """
        order_u, order_v = as_count(du, "du", 0, 64, "MAX_ORDER"), as_count(dv, "dv", 0, 64, "MAX_ORDER")
        table = self._derivative_table(u, v, order_u, order_v, extrapolate)
        return _checks.frozen(_checks.check_result(np.array(table[order_u, order_v]), "the derivative"))

    def _derivative_table(self, u: Scalar, v: Scalar, order_u: int, order_v: int, extrapolate: bool) -> np.ndarray:
        """Every partial derivative of orders (0 .. order_u, 0 .. order_v) at (u, v), projected when rational."""
        extrapolate = as_flag(extrapolate, "extrapolate")
        point = self._parameter(u, "u", "the parameter u", extrapolate), self._parameter(v, "v", "the parameter v", extrapolate)
        dtype = object if self._exact else np.float64
        spans = tuple(int(self._spans(x, np.array([t], dtype=dtype))[0]) for x, t in zip("uv", point, strict=True))
        knots = self._u_knots, self._v_knots
        table = tensor_derivatives(self._values(), knots, self.degrees, (spans[0], spans[1]), point, (order_u, order_v))
        if self._weights is not None:
            if table[0, 0, -1] == 0:
                raise InvalidParameterError(f"the rational surface has no point at ({u}, {v}): its weight function is 0 there")
            table = project_mixed(table)
        return table

    def normal(self, u: Scalar, v: Scalar, extrapolate: bool = False) -> np.ndarray:
        """The unit normal S_u x S_v / |S_u x S_v| at (u, v) of a surface in 3-d (float64 also for an exact surface).

        Exact surfaces: the exact cross product rounded, then normalised (within
        3 eps of the exact unit normal). Float64 surfaces, to first order (as :meth:`polarcad.BezierSurface.normal`): within
        ``(E_u |S_v| + |S_u| E_v + 2 eps |S_u| |S_v|) / |S_u x S_v| + 3 eps``
        (Euclidean), E_u, E_v the Euclidean norms of :meth:`derivative`'s
        bounds on S_u and S_v.

        Raises
        ------
        UnsupportedOperationError
            For a surface not in 3-d.
        InvalidParameterError
            Where S_u x S_v = 0 (a collapsed edge, parallel partials), naming the point.

        >>> surface = BSplineSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.normal(0.5, 0.5).tolist()
        [0.0, 0.0, 1.0]
        """
        if self.dim != 3:
            raise UnsupportedOperationError(f"the normal needs a surface in 3-d, got dimension {self.dim}")
        table = self._derivative_table(u, v, 1, 1, extrapolate)  # S_u and S_v from one table
        s_u = _checks.check_result(np.array(table[1, 0]), "the derivative")
        s_v = _checks.check_result(np.array(table[0, 1]), "the derivative")
        cross = np.cross(s_u, s_v)
        vector = _checks.float_array(np.asarray(cross, dtype=object), "the normal") if self._exact else np.asarray(cross)
        length = float(np.linalg.norm(vector))
        if length == 0:
            raise InvalidParameterError(f"the normal vanishes at (u, v) = ({u}, {v}): S_u x S_v = 0 there (a singular point)")
        return _checks.frozen(vector / length)

    # ------------------------------------------------------------------ the two-direction pipeline
    def _through(self, u_step: CurveStep | None, v_step: CurveStep | None, what: str) -> BSplineSurface:
        """The u-step on the u-view, the v-step on the v-view of its result, projected once (None: no step)."""
        grid, u_knots, v_knots = self._values(), self._u_knots, self._v_knots
        if u_step is not None:
            curve = _in_direction("u", u_step, _curve(u_view(grid), u_knots, self._exact))
            grid, u_knots = from_u_view(curve.points, grid.shape[1]), curve.knots
        if v_step is not None:
            curve = _in_direction("v", v_step, _curve(v_view(grid), v_knots, self._exact))
            grid, v_knots = from_v_view(curve.points, grid.shape[0]), curve.knots
        return self._assembled(grid, u_knots, v_knots, what)

    def _assembled(self, grid: np.ndarray, u_knots: np.ndarray, v_knots: np.ndarray, what: str) -> BSplineSurface:
        """A surface from a two-direction result's homogeneous grid and knots: projected, own rational rows kept."""
        grid = np.ascontiguousarray(grid)
        points, weights = self._grid(grid, what)
        if weights is not None and not self._exact:
            self._keep_own(grid, points, weights)
        return BSplineSurface._trusted(points, weights, self._exact, np.array(u_knots), np.array(v_knots))

    def _keep_own(self, grid: np.ndarray, points: np.ndarray, weights: np.ndarray) -> None:
        """Rows, columns and corners of a rational float result equal to this surface's homogeneous ones: its own, bit for bit.

        A curve step copies what it does not touch (insert_knot's far rows,
        a trim or split's clamped ends, elevation's ends); their projection
        (w P) / w could round, so the surface's own points and weights are put
        back, in place: whole rows (u), whole columns (v), and the four corners
        (a trim in both directions from a clamped corner of the domain).
        """
        own = self._values()
        for view, direction in ((u_view, "u"), (v_view, "v")):
            rows = {row.tobytes(): index for index, row in enumerate(view(own))}
            for index, row in enumerate(view(grid)):
                source = rows.get(row.tobytes())
                if source is not None and direction == "u":
                    points[index], weights[index] = self._points[source], self._weights[source]  # type: ignore[index]
                elif source is not None:
                    points[:, index], weights[:, index] = self._points[:, source], self._weights[:, source]  # type: ignore[index]
        corners = {own[i, j].tobytes(): (i, j) for i in (0, -1) for j in (0, -1)}
        for i in (0, -1):
            for j in (0, -1):
                corner = corners.get(grid[i, j].tobytes())
                if corner is not None:
                    points[i, j], weights[i, j] = self._points[corner], self._weights[corner]  # type: ignore[index]

    def trim(self, a: Scalar, b: Scalar, c: Scalar, d: Scalar, extrapolate: bool = False) -> BSplineSurface:
        """The surface exactly on [a, b] x [c, d] over its native parameters, clamped, keeping the knots inside.

        :meth:`polarcad.BSplineCurve.trim` on the u-view, then on the v-view:
        result(u, v) = surface(u, v) there. a > b (or c > d) gives the reversed
        piece on [b, a]: result(u, v) = surface(a + b - u, v), which flips the
        normal (both reversed keep it). Outside the domain only with
        ``extrapolate=True``. Accuracy: 6 (p + q) eps S (module docstring).
        A float64 direction with at least p (q) spans between the ends runs
        :func:`~polarcad.core.kernels.surface_knots.far_trim_view` on the view
        (the curve's far-trim stages without its curve objects: the same bits).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> piece = surface.trim(0.5, 1, 0, 0.5)
        >>> piece.u_knots.tolist(), piece.points[:, :, 0].tolist()
        ([0.5, 0.5, 1.0, 1.0], [[1.0, 1.5], [2.0, 2.5]])
        """
        extrapolate = as_flag(extrapolate, "extrapolate")
        bounds = []
        for direction, pair in (("u", (a, b)), ("v", (c, d))):
            low, high = (
                self._parameter(x, direction, f"the {direction} interval {end}", extrapolate)
                for x, end in zip(pair, ("start", "end"), strict=True)
            )
            if low == high:
                raise InvalidParameterError(
                    f"BSplineSurface.trim needs a non-empty {direction} interval, got {direction} from {low} to {high}"
                )
            bounds.append((low, high))
        (u0, u1), (v0, v1) = bounds
        if (u0, u1) == self._domain("u") and (v0, v1) == self._domain("v") and self.is_clamped:
            return self  # the surface itself, bit for bit (no (w P) / w)
        grid = self._values()
        rows, u_knots = self._trimmed_view("u", u_view(grid), self._u_knots, u0, u1)
        grid = from_u_view(rows, grid.shape[1])
        columns, v_knots = self._trimmed_view("v", v_view(grid), self._v_knots, v0, v1)
        return self._assembled(from_v_view(columns, grid.shape[0]), u_knots, v_knots, "the trimmed surface")

    def _trimmed_view(self, direction: str, values: np.ndarray, knots: np.ndarray, start: Real, end: Real) -> tuple[np.ndarray, np.ndarray]:
        """``BSplineCurve.trim(start, end, True)`` of a direction view: (values, knots); the far float64 case by :func:`far_trim_view`."""
        if not self._exact and type(start) is float and type(end) is float:
            fast = far_trim_view(values, knots, knots.shape[0] - values.shape[0] - 1, start, end)
            if fast is not None:  # the same bits as the curve's trim, without its curve objects
                return fast
        curve = _in_direction(direction, lambda view: view.trim(start, end, True), _curve(values, knots, self._exact))
        return curve.points, curve.knots

    def _one_span(self, direction: str, start: Real, end: Real) -> int:
        """The span k whose polynomial holds [start, end] (the first / last span extends), or an error pointing to trim."""
        spans, lefts = self._span_table(direction)
        low, high = min(start, end), max(start, end)
        k = knot_kernels.span_index(spans, lefts, low)
        knots = self._knots(direction)
        if k != spans[-1] and high > knots[k + 1]:
            raise InvalidParameterError(
                f"BSplineSurface.patch needs an interval inside one span in each direction: the {direction} interval "
                f"[{_format(start)}, {_format(end)}] crosses the knot {_format(knots[k + 1])}; use trim() for a B-spline piece "
                "or bezier_patches() for the Bezier patches"
            )
        return k

    @_checks.quiet
    def patch(self, a: Scalar, b: Scalar, c: Scalar, d: Scalar, extrapolate: bool = False) -> BezierSurface:
        """The Bezier surface on [a, b] x [c, d] reparametrized to [0, 1]^2: control points F_kl[a^(p-i) b^i ; c^(q-j) d^j].

        The rectangle must lie in one span pair (the first / last span extends
        with ``extrapolate=True``); a > b or c > d reverses that direction
        (flipping the normal), a == b is a degenerate patch. Accuracy:
        3 (p + q) eps S, S the blossom stages on |P| with |alpha|, |beta|.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.patch(1, 0.5, 0, 1).points[:, :, 0].tolist()
        [[2.0, 3.0], [1.0, 2.0]]
        """
        extrapolate = as_flag(extrapolate, "extrapolate")
        u0, u1 = (self._parameter(x, "u", f"the u interval {e}", extrapolate) for x, e in ((a, "start"), (b, "end")))
        v0, v1 = (self._parameter(x, "v", f"the v interval {e}", extrapolate) for x, e in ((c, "start"), (d, "end")))
        k, l = self._one_span("u", u0, u1), self._one_span("v", v0, v1)  # noqa: E741 - the v span, as in F_kl
        grid = self._values()
        rows = from_u_view(ends_blossoms(u_view(grid), self._u_knots, self.degree_u, k, u0, u1), grid.shape[1])
        patch = from_v_view(ends_blossoms(v_view(rows), self._v_knots, self.degree_v, l, v0, v1), rows.shape[0])
        points, weights = self._grid(patch, "the patch")
        return BezierSurface._trusted(points, weights, self._exact)

    def split_u(self, *us: Scalar) -> tuple[BSplineSurface, ...]:
        """Consecutive pieces of the u domain at ``us`` (strictly increasing, inside), joins bitwise equal, native parameters.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> [piece.u_domain for piece in surface.split_u(0.25)]
        [(0.0, 0.25), (0.25, 1.0)]
        """
        return self._split("u", us)

    def split_v(self, *vs: Scalar) -> tuple[BSplineSurface, ...]:
        """Consecutive pieces of the v domain at ``vs``, joins bitwise equal (see :meth:`split_u`).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> [piece.v_domain for piece in surface.split_v(0.5)]
        [(0.0, 0.5), (0.5, 1.0)]
        """
        return self._split("v", vs)

    def _split(self, direction: str, parameters: tuple[Scalar, ...]) -> tuple[BSplineSurface, ...]:
        view = self._u_curve() if direction == "u" else self._v_curve()
        try:
            curves = view.split(*parameters)
        except InvalidParameterError as error:
            raise InvalidParameterError(f"in the {direction} direction: {error}") from None
        grid = self._values()
        result = []
        for curve in curves:
            if direction == "u":
                values, knots = from_u_view(curve.points, grid.shape[1]), (curve.knots, self._v_knots)
            else:
                values, knots = from_v_view(curve.points, grid.shape[0]), (self._u_knots, curve.knots)
            values = np.ascontiguousarray(values)
            points, weights = self._grid(values, "the piece")
            if weights is not None and not self._exact:
                self._keep_own(values, points, weights)
            result.append(BSplineSurface._trusted(points, weights, self._exact, np.array(knots[0]), np.array(knots[1])))
        return tuple(result)

    def insert_knot_u(self, u: Scalar, times: int = 1) -> BSplineSurface:
        """The same surface with the u knot ``u`` inserted ``times`` times (Boehm on the u-view).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.insert_knot_u(0.5).points[:, :, 0].tolist()
        [[0.0, 1.0], [1.0, 2.0], [2.0, 3.0]]
        """
        parameter = self._parameter(u, "u", "the knot u", False)
        return self._through(lambda curve: curve.insert_knot(parameter, times), None, "the refined surface")

    def insert_knot_v(self, v: Scalar, times: int = 1) -> BSplineSurface:
        """The same surface with the v knot ``v`` inserted ``times`` times (Boehm on the v-view).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.insert_knot_v(0.5).v_knots.tolist()
        [0.0, 0.0, 0.5, 1.0, 1.0]
        """
        parameter = self._parameter(v, "v", "the knot v", False)
        return self._through(None, lambda curve: curve.insert_knot(parameter, times), "the refined surface")

    @_checks.quiet
    def bezier_patches(self) -> tuple[tuple[BezierSurface, ...], ...]:
        """One Bezier surface per non-empty span pair, [i][j] for u span i and v span j; joins bitwise equal.

        The curve's :meth:`~polarcad.BSplineCurve.bezier_pieces` on the u-view,
        then on the v-view of all u-pieces at once; a clamped surface's corner
        patches have its corner control points bit for bit. Accuracy: 3 (p + q) eps S.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]], [[4.0], [5.0]]], [0, 0, 0.5, 1, 1], [0, 0, 1, 1])
        >>> [[patch.points[:, :, 0].tolist() for patch in row] for row in surface.bezier_patches()]
        [[[[0.0, 1.0], [2.0, 3.0]]], [[[2.0, 3.0], [4.0, 5.0]]]]
        """
        grid = self._values()
        p, columns = self.degree_u, grid.shape[1]
        u_pieces = _curve(u_view(grid), self._u_knots, self._exact).bezier_pieces()
        stacked = np.concatenate([from_u_view(piece.points, columns) for piece in u_pieces])  # (pieces (p + 1), n + 1, c)
        v_pieces = _curve(v_view(stacked), self._v_knots, self._exact).bezier_pieces()
        grids = [from_v_view(piece.points, stacked.shape[0]) for piece in v_pieces]  # each (pieces (p + 1), q + 1, c)
        blocks = [[np.ascontiguousarray(g[i * (p + 1) : (i + 1) * (p + 1)]) for g in grids] for i in range(len(u_pieces))]
        patches = [[self._grid(block, "a Bezier patch") for block in row] for row in blocks]
        if self._weights is not None and self.is_clamped:  # the surface's own corners, bit for bit ((w P) / w could round)
            for i, j in ((0, 0), (0, -1), (-1, 0), (-1, -1)):
                patches[i][j][0][i, j] = self._points[i, j]
        rows = [tuple(BezierSurface._trusted(points, weights, self._exact) for points, weights in row) for row in patches]
        return tuple(rows)

    # ------------------------------------------------------------------ iso curves
    def _iso(self, direction: str, value: Scalar, extrapolate: bool) -> BSplineCurve:
        extrapolate = as_flag(extrapolate, "extrapolate")
        parameter = self._parameter(value, direction, f"the iso parameter {direction}0", extrapolate)
        view, other = (self._u_curve(), self._v_knots) if direction == "u" else (self._v_curve(), self._u_knots)
        values = view.evaluate(np.array([parameter], dtype=object if self._exact else np.float64), extrapolate=True)[0]
        grid = values.reshape(1, -1, self.dim + (self._weights is not None))
        points, weights = self._grid(np.ascontiguousarray(grid), f"the iso curve at {direction} = {parameter}")
        knots, degree = self._knots(direction), view.degree
        for end, index in ((0, 0), (-1, -1)):  # a clamped boundary: the surface's own row / column, bit for bit
            if parameter == knots[end] and knots[end] == knots[degree if end == 0 else -1 - degree]:
                own = self._points[index] if direction == "u" else self._points[:, index]
                own_weights = None if self._weights is None else (self._weights[index] if direction == "u" else self._weights[:, index])
                points, weights = np.array(own)[None], None if own_weights is None else np.array(own_weights)[None]
        return BSplineCurve._trusted(points[0], None if weights is None else weights[0], self._exact, np.array(other))

    def iso_u(self, u0: Scalar, extrapolate: bool = False) -> BSplineCurve:
        """The curve v -> S(u0, v): a B-spline of degree q over the v knots (exact with Fractions; 3 p eps S in float64).

        At an end of a clamped u knot vector it is the surface's own first or
        last row of control points (and weights), bit for bit: the boundary
        curve of a face.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.iso_u(0.5).points[:, 0].tolist()
        [1.0, 2.0]
        """
        return self._iso("u", u0, extrapolate)

    def iso_v(self, v0: Scalar, extrapolate: bool = False) -> BSplineCurve:
        """The curve u -> S(u, v0): a B-spline of degree p over the u knots.

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.iso_v(0.5).points[:, 0].tolist()
        [0.5, 2.5]
        """
        return self._iso("v", v0, extrapolate)

    # ------------------------------------------------------------------ elevation and symmetries
    def elevate(self, times_u: int = 0, times_v: int = 0) -> BSplineSurface:
        """The same surface with degrees (p + times_u, q + times_v), clamped in each elevated direction.

        :meth:`polarcad.BSplineCurve.elevate` on the u-view, then on the
        v-view: within elevation_bound(p, times_u, S) + elevation_bound(q, times_v, S)
        (+ trim's 6 (p + q) eps S when a direction is clamped first), S the
        largest absolute (homogeneous) coordinate. An exact surface is elevated
        exactly, a direction in Bezier form by the Bezier formula (O(n) per
        step), any other by the curve kernel's convex-blossom plan (O(n d^2)),
        within :data:`MAX_EXACT_ELEVATION_WORK`; every new degree at most
        ``MAX_DEGREE_ELEVATED`` (1024).

        >>> surface = BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1])
        >>> surface.elevate(1, 0).points[:, :, 0].tolist()
        [[0.0, 1.0], [1.0, 2.0], [2.0, 3.0]]
        """
        counts = [
            as_count(t, f"times_{x}", 0, MAX_DEGREE_ELEVATED - d, f"MAX_DEGREE_ELEVATED {MAX_DEGREE_ELEVATED} - degree_{x} {d}")
            for t, x, d in ((times_u, "u", self.degree_u), (times_v, "v", self.degree_v))
        ]
        if not self._exact:
            steps = [None if n == 0 else (lambda curve, n=n: curve.elevate(n)) for n in counts]
            return self._through(steps[0], steps[1], "the elevated surface")
        forms = [_in_bezier_form(self._u_curve()), _in_bezier_form(self._v_curve())]
        self._check_elevation_work(counts, forms)
        exact_steps: list[CurveStep | None] = [
            None if n == 0 else partial(_elevated_exactly, times=n, bezier_form=f) for n, f in zip(counts, forms, strict=True)
        ]
        return self._through(exact_steps[0], exact_steps[1], "the elevated surface")

    def _check_elevation_work(self, counts: list[int], forms: list[bool]) -> None:
        """Refuse an exact elevation past :data:`MAX_EXACT_ELEVATION_WORK` before any arithmetic."""
        (m, n, c), (times_u, times_v) = self._values().shape, counts
        spans = [len(self._span_table(x)[0]) for x in "uv"]
        rows_u = m if times_u == 0 else m + times_u * (spans[0] + 1)
        work = elevation_work(m, n * c, self.degree_u, times_u, spans[0], forms[0])
        work += elevation_work(n, rows_u * c, self.degree_v, times_v, spans[1], forms[1])
        if work > MAX_EXACT_ELEVATION_WORK:
            raise UnsupportedOperationError(
                f"elevate({times_u}, {times_v}) of an exact degree {self.degrees} B-spline surface with a {m} x {n} grid "
                f"(dimension {c} with weights) is about {work} units of exact work, more than MAX_EXACT_ELEVATION_WORK "
                f"{MAX_EXACT_ELEVATION_WORK} (seconds of Fraction arithmetic); elevate fewer times per call, one direction "
                "at a time, or the float64 surface (surface.to_float())"
            )

    def _reversed_knots(self, direction: str) -> np.ndarray:
        knots = self._knots(direction)
        zeros = np.zeros((knots.shape[0] - (self.degree_u if direction == "u" else self.degree_v) - 1, 1), dtype=knots.dtype)
        return np.array(BSplineCurve._trusted(zeros, None, self._exact, knots).reverse().knots)

    def reverse_u(self) -> BSplineSurface:
        """S(s_p + s_(m+1) - u, v) on the same domain (the rows reversed): the normal flips.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1]).reverse_u().points[:, :, 0].tolist()
        [[2.0, 3.0], [0.0, 1.0]]
        """
        weights = None if self._weights is None else self._weights[::-1].copy()
        return BSplineSurface._trusted(self._points[::-1].copy(), weights, self._exact, self._reversed_knots("u"), np.array(self._v_knots))

    def reverse_v(self) -> BSplineSurface:
        """S(u, t_q + t_(n+1) - v) on the same domain (the columns reversed): the normal flips.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1]).reverse_v().points[:, :, 0].tolist()
        [[1.0, 0.0], [3.0, 2.0]]
        """
        weights = None if self._weights is None else self._weights[:, ::-1].copy()
        return BSplineSurface._trusted(
            self._points[:, ::-1].copy(), weights, self._exact, np.array(self._u_knots), self._reversed_knots("v")
        )

    def transpose(self) -> BSplineSurface:
        """The surface with u and v swapped: T(v, u) = S(u, v); the normal flips.

        >>> BSplineSurface([[[0.0], [1.0]], [[2.0], [3.0]]], [0, 0, 1, 1], [0, 0, 1, 1]).transpose().points[:, :, 0].tolist()
        [[0.0, 2.0], [1.0, 3.0]]
        """
        weights = None if self._weights is None else self._weights.T.copy()
        points = np.ascontiguousarray(self._points.transpose(1, 0, 2))
        return BSplineSurface._trusted(points, weights, self._exact, np.array(self._v_knots), np.array(self._u_knots))
