"""Bezier surfaces, polynomial and rational, as immutable values (issue 16).

A tensor-product Bezier surface of degrees (m, n) has a polar form
F[u_1 .. u_m ; v_1 .. v_n], symmetric and multi-affine in the u's and in the
v's separately, with S(u, v) = F[u^m ; v^n] and P_ij = F[0^(m-i) 1^i ; 0^(n-j) 1^j].
Every operation is the curve operation on the surface seen as one curve in u,
then in v (:mod:`polarcad.core.surface_base`, :mod:`polarcad.core.kernels.surface`):
the curve kernels run unchanged, exact with Fractions, backward stable in float64.

Orientation: the normal is S_u x S_v. :meth:`BezierSurface.reverse_u`,
:meth:`~BezierSurface.reverse_v`, :meth:`~BezierSurface.transpose` and a
:meth:`~BezierSurface.patch` with exactly one reversed interval (a > b or
c > d) flip it; two reversed intervals keep it.

Accuracy (float64, eps = 2**-52): each bound is stated next to its method, in
units of eps times a scale S computed like the result but on absolute values
(:mod:`polarcad.core.kernels.surface`). For a rational surface the bounds hold
for the homogeneous values (w P, w) (scales S for w P, S^w for w); a projected
point P = (w P) / w is then within ``B (S + |P| S^w) / |w| + eps |P|`` when the
homogeneous bound is ``B S`` (first order).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import as_count, check_batch
from polarcad.core.bezier import MAX_DEGREE_ELEVATED, BezierCurve
from polarcad.core.differential import MAX_ORDER
from polarcad.core.kernels import frames, nli, rational
from polarcad.core.kernels import surface as kernel
from polarcad.core.surface_base import GridLike, GridWeightsLike, SurfaceBase, surface_arrays
from polarcad.core.types import ParametersLike, Real, Scalar
from polarcad.errors import InvalidParameterError, UnsupportedOperationError

__all__ = ["BezierSurface"]


class BezierSurface(SurfaceBase):
    """A tensor-product Bezier surface of degrees (m, n) in any dimension, polynomial or rational.

    S(u, v) = sum_ij B_i(u) B_j(v) w_ij P_ij / sum_ij B_i(u) B_j(v) w_ij on [0, 1] x [0, 1]
    (w_ij = 1 without weights); every method also takes parameters outside
    the square (the polynomials extend).

    Parameters
    ----------
    points : array_like, shape (m + 1, n + 1, dim)
        The control points P_ij, the u index i first. Fractions (with ints) give
        an exact surface; floats or ints a float64 one.
    weights : array_like, shape (m + 1, n + 1), optional
        Positive finite weights; given, the surface is rational.

    Raises
    ------
    InvalidCurveError
        Points that are not a non-empty 3-d grid of finite reals, Fractions mixed
        with floats, weights of another shape or not positive (naming (i, j)).

    Examples
    --------
    >>> BezierSurface([[[0.0], [1.0]], [[1.0], [3.0]]], weights=[[1, 2], [1, 1]])
    BezierSurface(degrees=(1, 1), dim=1, rational, float64, points=[[[0.0], [1.0]], [[1.0], [3.0]]], weights=[[1.0, 2.0], [1.0, 1.0]])
    """

    __slots__ = ("_points", "_weights", "_exact")

    def __init__(self, points: GridLike, weights: GridWeightsLike | None = None) -> None:
        self._assign(*surface_arrays(points, weights, "a Bezier surface")[:3])

    @property
    def degree_u(self) -> int:
        """m: one less than the number of control points in u."""
        return self._points.shape[0] - 1

    @property
    def degree_v(self) -> int:
        """n: one less than the number of control points in v."""
        return self._points.shape[1] - 1

    def _parameter(self, value: Scalar, what: str) -> Real:
        if type(value) is float and not self._exact and value - value == 0.0:  # a finite Python float: as_parameter's result
            return value
        return _checks.as_parameter(value, self._exact, what)

    def _arguments(self, values: Sequence[Scalar], count: int, direction: str) -> list[Real]:
        sequence = isinstance(values, (Sequence, np.ndarray)) and not isinstance(values, (str, bytes))
        if not sequence or (isinstance(values, np.ndarray) and values.ndim != 1):
            raise InvalidParameterError(
                f"the {direction}-arguments of a blossom must be a sequence of {count} real numbers, got {_checks.describe(values)}"
            )
        if len(values) != count:
            raise InvalidParameterError(
                f"a degree {self.degrees} surface's polar form takes exactly {count} {direction}-arguments, got {len(values)}"
            )
        return [self._parameter(value, f"blossom {direction}-argument {k + 1}") for k, value in enumerate(values)]

    def _result(self, values: np.ndarray, what: str) -> np.ndarray:
        points, _ = self._project(values)
        return _checks.frozen(_checks.check_result(np.array(points), what))

    # ------------------------------------------------------------------ polar form and values
    @_checks.quiet
    def blossom(self, us: Sequence[Scalar], vs: Sequence[Scalar]) -> np.ndarray:
        """The polar form F[u_1 .. u_m ; v_1 .. v_n], ``(dim,)``.

        Accuracy: ``|F - exact| <= 4 (m + n) eps S`` (homogeneous for a rational
        surface), S the same NLI on |P| with weights |1 - u_k|, |u_k|, |1 - v_l|, |v_l|
        (:func:`polarcad.core.kernels.surface.absolute_blossom`).

        Examples
        --------
        >>> from fractions import Fraction as Fr
        >>> surface = BezierSurface([[[Fr(0)], [Fr(1)]], [[Fr(2)], [Fr(4)]]])
        >>> surface.blossom([Fr(1, 3)], [1])
        array([Fraction(2, 1)], dtype=object)
        """
        arguments_u = self._arguments(us, self.degree_u, "u")
        arguments_v = self._arguments(vs, self.degree_v, "v")
        return self._result(kernel.blossom(self._values(), arguments_u, arguments_v), "the blossom")

    @_checks.quiet
    def evaluate(self, us: ParametersLike, vs: ParametersLike) -> np.ndarray:
        """The points S(u_k, v_k) of N paired parameters, ``(N, dim)``, vectorised (no loop over the points).

        Accuracy: ``4 (m + n) eps S_k``, S_k = sum_ij |B_i(u_k)| |B_j(v_k)| |P_ij|
        (:func:`polarcad.core.kernels.surface.evaluate`, homogeneous for a
        rational surface). A coordinate constant over the grid is that constant.

        Examples
        --------
        >>> surface = BezierSurface([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
        >>> surface.evaluate([0.25, 1.0], [0.5, 2.0])
        array([[0.25, 0.5 ],
               [1.  , 2.  ]])
        """
        rows = _checks.batch_rows(us)
        check_batch(rows, 8 * (3 * (self.degree_v + 1) * (self.dim + 1) + self.degree_u + 8), "evaluate")
        u = _checks.as_parameters(us, self._exact, "the u parameters")
        v = _checks.as_parameters(vs, self._exact, "the v parameters")
        if u.shape != v.shape:
            raise InvalidParameterError(
                f"evaluate pairs the u and v parameters: expected two arrays of the same length, got {u.shape[0]} and {v.shape[0]}"
            )
        return self._result(kernel.evaluate(self._values(), u, v), "the surface's values")

    @_checks.quiet
    def __call__(self, u: Scalar, v: Scalar) -> np.ndarray:
        """The point S(u, v) = F[u^m ; v^n], ``(dim,)``, by de Casteljau in u, then in v (the bound of :meth:`blossom`).

        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]])(0.5, 0.5)
        array([1.75])
        """
        parameter_u, parameter_v = self._parameter(u, "u"), self._parameter(v, "v")
        row = nli.evaluate_kernel(self._u_curve_values(), parameter_u).reshape(self.degree_v + 1, -1)
        return self._result(nli.evaluate_kernel(row, parameter_v), "the surface's value")

    # ------------------------------------------------------------------ patches
    def _patch_surface(self, grid: np.ndarray, ends: tuple[Real, Real, Real, Real], what: str) -> BezierSurface:
        """A patch from its fresh homogeneous kernel grid: projected, weights made positive, own control points kept bit for bit."""
        if self._weights is None:  # the grid is the points (no copy: the kernels return new arrays, frozen into bytes below)
            points, weights = _checks.check_result(grid, what), None
        else:
            points, weights = self._grid(grid, what)
        a, b, c, d = ends
        own_u, own_v = kernel.own_indices(a, b, self.degree_u), kernel.own_indices(c, d, self.degree_v)
        if own_u and own_v:  # whole rows / columns / corners of the patch that are this surface's own points
            (rows, source_rows), (columns, source_columns) = zip(*own_u, strict=True), zip(*own_v, strict=True)
            target, source = np.ix_(rows, columns), np.ix_(source_rows, source_columns)
            points[target] = self._points[source]
            if weights is not None and self._weights is not None:
                weights[target] = self._weights[source]
        return BezierSurface._trusted(points, weights, self._exact)

    @_checks.quiet
    def patch(self, a: Scalar, b: Scalar, c: Scalar, d: Scalar) -> BezierSurface:
        """The surface on [a, b] x [c, d], reparametrized to [0, 1]^2: Q_ij = F[a^(m-i) b^i ; c^(n-j) d^j].

        Any reals: a > b or c > d reverse that direction (one reversal flips the
        normal), values outside [0, 1] extrapolate, a == b gives a surface
        constant in u. A control point whose polar arguments are a control
        point's own (corners on the surface's corners, boundary rows of a patch
        spanning a whole side) is that point, bit for bit.

        Accuracy: ``|Q_ij - exact| <= 4 (m + n) eps S_ij`` (homogeneous for a
        rational surface), S_ij the same double NLI on |P| with weights |1 - a|,
        |a|, |1 - b|, |b|, |1 - c|, |c|, |1 - d|, |d|
        (:func:`polarcad.core.kernels.surface.patch_error_scale`).

        Raises
        ------
        InvalidCurveError
            A rational patch whose weights come out with mixed signs (the weight
            function vanishes on or near it): split the rectangle.

        Examples
        --------
        >>> surface = BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]])
        >>> surface.patch(0, 0.5, 1, 0).points[:, :, 0].tolist()
        [[1.0, 0.0], [2.5, 1.0]]
        """
        ends = (
            self._parameter(a, "the u interval start a"),
            self._parameter(b, "the u interval end b"),
            self._parameter(c, "the v interval start c"),
            self._parameter(d, "the v interval end d"),
        )
        if ends == (0, 1, 0, 1):
            return self
        grid = kernel.patch(self._values(), *ends)
        return self._patch_surface(grid, ends, f"the patch on [{a}, {b}] x [{c}, {d}]")

    def _breaks(self, values: Sequence[Scalar], what: str) -> list[Real]:
        if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)) or len(values) < 2:
            raise InvalidParameterError(f"{what} must be a sequence of at least 2 increasing reals, got {_checks.describe(values)}")
        breaks = [self._parameter(value, f"{what}[{k}]") for k, value in enumerate(values)]
        for k in range(1, len(breaks)):
            if not breaks[k - 1] < breaks[k]:
                raise InvalidParameterError(f"{what} must be strictly increasing, got {breaks[k - 1]} then {breaks[k]} at index {k}")
        return breaks

    @_checks.quiet
    def patches(self, u_breaks: Sequence[Scalar], v_breaks: Sequence[Scalar]) -> tuple[tuple[BezierSurface, ...], ...]:
        """The grid of patches [u_i, u_(i+1)] x [v_j, v_(j+1)] as ``[i][j]``, neighbours' shared edges bitwise equal.

        Breaks are strictly increasing reals (any: outside [0, 1] extrapolates).
        Each join is computed once (:func:`polarcad.core.kernels.surface.patches`);
        patch [i][j] is bit for bit ``patch(u_i, u_(i+1), v_j, v_(j+1))``, with its bound.

        Examples
        --------
        >>> grid = BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]]).patches([0, 0.5, 1], [0, 1])
        >>> [[cell.points[:, :, 0].tolist() for cell in row] for row in grid]
        [[[[0.0, 1.0], [1.0, 2.5]]], [[[1.0, 2.5], [2.0, 4.0]]]]
        """
        breaks_u, breaks_v = self._breaks(u_breaks, "u_breaks"), self._breaks(v_breaks, "v_breaks")
        cells = kernel.patches(self._values(), breaks_u, breaks_v)
        return tuple(
            tuple(
                self._patch_surface(cell, (breaks_u[i], breaks_u[i + 1], breaks_v[j], breaks_v[j + 1]), f"patch [{i}][{j}]")
                for j, cell in enumerate(row)
            )
            for i, row in enumerate(cells)
        )

    def _split_breaks(self, values: tuple[Scalar, ...], direction: str) -> list[Real]:
        parameters = [self._parameter(t, f"split parameter {k + 1}") for k, t in enumerate(values)]
        for k, t in enumerate(parameters):
            if not 0 < t < 1:
                raise InvalidParameterError(f"{direction} split parameters must lie strictly inside (0, 1), got {t} (parameter {k + 1})")
            if k and not parameters[k - 1] < t:
                raise InvalidParameterError(f"{direction} split parameters must be strictly increasing, got {parameters[k - 1]} then {t}")
        return [0, *parameters, 1]

    def split_u(self, *us: Scalar) -> tuple[BezierSurface, ...]:
        """Consecutive patches [0, u_1] x [0, 1], .., [u_k, 1] x [0, 1]: :meth:`patches` with the whole v range.

        >>> left, right = BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]]).split_u(0.5)
        >>> bool(np.array_equal(left.points[-1], right.points[0]))
        True
        """
        return tuple(row[0] for row in self.patches(self._split_breaks(us, "u"), [0, 1]))

    def split_v(self, *vs: Scalar) -> tuple[BezierSurface, ...]:
        """Consecutive patches [0, 1] x [0, v_1], .., [0, 1] x [v_k, 1].

        >>> low, high = BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]]).split_v(0.25, 0.5)[:2]
        >>> bool(np.array_equal(low.points[:, -1], high.points[:, 0]))
        True
        """
        return self.patches([0, 1], self._split_breaks(vs, "v"))[0]

    # ------------------------------------------------------------------ iso-curves
    def _iso(self, values: np.ndarray, parameter: Real, own: np.ndarray, own_weights: np.ndarray | None, what: str) -> BezierCurve:
        if parameter in (0, 1):  # the surface's own boundary row, bit for bit
            return BezierCurve._trusted(np.array(own), None if own_weights is None else np.array(own_weights), self._exact)
        if self._weights is None:
            return BezierCurve._trusted(np.array(_checks.check_result(values, what)), None, self._exact)
        values = values * rational.weight_sign(values[:, -1], what)
        weights = np.array(_checks.check_result(values[:, -1], what))
        return BezierCurve._trusted(np.array(_checks.check_result(values[:, :-1] / weights[:, None], what)), weights, self._exact)

    @_checks.quiet
    def iso_u(self, u0: Scalar) -> BezierCurve:
        """The curve v -> S(u0, v), a Bezier curve of degree n: control points F[u0^m ; 0^(n-j) 1^j].

        Any real u0; at 0 or 1 the surface's own first or last row, bit for bit.
        Accuracy: ``4 m eps S_j`` per control point, S_j = sum_i |B_i(u0)| |P_ij|
        (homogeneous for a rational surface).

        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]]).iso_u(0.5).points[:, 0].tolist()
        [1.0, 2.5]
        """
        u = self._parameter(u0, "u0")
        values = nli.evaluate_kernel(self._u_curve_values(), u).reshape(self.degree_v + 1, -1)
        row = 0 if u == 0 else -1
        own_weights = None if self._weights is None else self._weights[row]
        return self._iso(values, u, self._points[row], own_weights, f"the iso-curve at u = {u0}")

    @_checks.quiet
    def iso_v(self, v0: Scalar) -> BezierCurve:
        """The curve u -> S(u, v0), a Bezier curve of degree m (the bound of :meth:`iso_u` with n).

        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]]).iso_v(1).points[:, 0].tolist()
        [1.0, 4.0]
        """
        v = self._parameter(v0, "v0")
        values = nli.evaluate_kernel(self._v_curve_values(), v).reshape(self.degree_u + 1, -1)
        column = 0 if v == 0 else -1
        own_weights = None if self._weights is None else self._weights[:, column]
        return self._iso(values, v, self._points[:, column], own_weights, f"the iso-curve at v = {v0}")

    # ------------------------------------------------------------------ derivatives
    def _derivatives(self, u: Scalar, v: Scalar, du: int, dv: int) -> np.ndarray:
        """The table of partial derivatives S^(i,j)(u, v), i <= du, j <= dv (projected for a rational surface)."""
        table = kernel.derivative_table(self._values(), self._parameter(u, "u"), self._parameter(v, "v"), du, dv)
        if self._weights is None:
            return _checks.check_result(table, "the derivatives")
        if table[0, 0, -1] == 0:
            raise InvalidParameterError(f"the rational surface has no point at (u, v) = ({u}, {v}): its weight function is 0 there")
        return _checks.check_result(kernel.project_mixed(table), "the derivatives")

    @_checks.quiet
    def derivative(self, u: Scalar, v: Scalar, du: int = 1, dv: int = 0) -> np.ndarray:
        """The partial derivative d^(du + dv) S / du^du dv^dv at (u, v), ``(dim,)``.

        Orders above a degree give 0 for a polynomial surface; each order is at
        most :data:`polarcad.core.differential.MAX_ORDER` (64). Accuracy:
        polynomial (and the homogeneous derivatives of a rational surface)
        ``4 (m + n) eps S``, S = m!/(m-du)! n!/(n-dv)! sum_kl |B_k(u)| |B_l(v)|
        sum_pq C(du, p) C(dv, q) |P_(k+p, l+q)|
        (:func:`polarcad.core.kernels.surface.derivative_error_scales`);
        rational, by Leibniz's rule in two variables,
        ``4 (m + n + (du + 1)(dv + 1)) eps R`` to first order
        (:func:`polarcad.core.kernels.surface.projected_mixed_scales`).

        >>> surface = BezierSurface([[[0.0], [1.0]], [[2.0], [4.0]]])
        >>> surface.derivative(0.5, 0.5), surface.derivative(0.5, 0.5, 1, 1)
        (array([2.5]), array([1.]))
        """
        order_u = as_count(du, "du", 0, MAX_ORDER, "MAX_ORDER")
        order_v = as_count(dv, "dv", 0, MAX_ORDER, "MAX_ORDER")
        return _checks.frozen(np.array(self._derivatives(u, v, order_u, order_v)[order_u, order_v]))

    @_checks.quiet
    def normal(self, u: Scalar, v: Scalar) -> np.ndarray:
        """The unit normal S_u x S_v / |S_u x S_v| at (u, v), ``(3,)`` float64 (3-d surfaces only).

        Exact surfaces: the exact cross product rounded, then normalised.
        Accuracy, to first order: within ``(E_u |S_v| + |S_u| E_v + 2 eps |S_u| |S_v|) / |S_u x S_v| + 3 eps``
        (Euclidean), E_u, E_v the Euclidean norms of the bounds of :meth:`derivative`.

        Raises
        ------
        InvalidParameterError
            Where S_u x S_v = 0 exactly (a collapsed edge, or parallel partial
            derivatives), naming the point.

        >>> BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]]).normal(0.5, 0.5)
        array([0., 0., 1.])
        """
        if self.dim != 3:
            raise UnsupportedOperationError(f"normal needs a 3-d surface, got dim = {self.dim}")
        table = self._derivatives(u, v, 1, 1)
        a, b = table[1, 0], table[0, 1]
        cross = np.array([[a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]], dtype=table.dtype)
        vectors, zero = frames.unit(cross)
        if zero.size:
            raise InvalidParameterError(
                f"the normal is undefined at (u, v) = ({u}, {v}): S_u x S_v = 0 there (a collapsed edge or parallel "
                "partial derivatives); expected a point where the partial derivatives are independent"
            )
        return _checks.frozen(vectors[0])

    # ------------------------------------------------------------------ degree and orientation
    @_checks.quiet
    def elevate(self, times_u: int = 0, times_v: int = 0) -> BezierSurface:
        """The same surface written with degrees (m + times_u, n + times_v): the curve elevation in u, then in v.

        Exact with Fractions. Accuracy: every homogeneous coordinate within
        ``2 (times_u + times_v) eps M`` (first order), M the largest absolute
        value of that coordinate over the grid: each step is a convex
        combination with coefficients i / (d + 1), 1 - i / (d + 1), at most 4
        roundings of eps / 2 relative to M. The corners are kept bit for bit.

        >>> BezierSurface([[[0.0], [3.0]]]).elevate(0, 2).points[0, :, 0].tolist()
        [0.0, 1.0, 2.0, 3.0]
        """
        count_u = as_count(times_u, "times_u", 0, MAX_DEGREE_ELEVATED - self.degree_u, "MAX_DEGREE_ELEVATED")
        count_v = as_count(times_v, "times_v", 0, MAX_DEGREE_ELEVATED - self.degree_v, "MAX_DEGREE_ELEVATED")
        in_u = kernel.from_u_view(nli.elevate_kernel(self._u_curve_values(), count_u, self._exact), self.degree_v + 1)
        grid = kernel.from_v_view(nli.elevate_kernel(kernel.v_view(in_u), count_v, self._exact), in_u.shape[0])
        points, weights = self._grid(grid, "the elevated surface")
        for corner in ((0, 0), (0, -1), (-1, 0), (-1, -1)):
            points[corner] = self._points[corner]
            if weights is not None and self._weights is not None:
                weights[corner] = self._weights[corner]
        return BezierSurface._trusted(points, weights, self._exact)

    def reverse_u(self) -> BezierSurface:
        """The same surface with u running backwards: S'(u, v) = S(1 - u, v) (flips the normal).

        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]]).reverse_u().points[:, :, 0].tolist()
        [[2.0, 3.0], [0.0, 1.0]]
        """
        weights = None if self._weights is None else self._weights[::-1]
        return self._trusted(self._points[::-1], weights, self._exact)

    def reverse_v(self) -> BezierSurface:
        """The same surface with v running backwards: S'(u, v) = S(u, 1 - v) (flips the normal).

        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]]).reverse_v().points[:, :, 0].tolist()
        [[1.0, 0.0], [3.0, 2.0]]
        """
        weights = None if self._weights is None else self._weights[:, ::-1]
        return self._trusted(self._points[:, ::-1], weights, self._exact)

    def transpose(self) -> BezierSurface:
        """The same surface with u and v swapped: S'(u, v) = S(v, u), points.transpose(1, 0, 2) (flips the normal).

        >>> BezierSurface([[[0.0], [1.0], [2.0]]]).transpose().degrees
        (2, 0)
        """
        weights = None if self._weights is None else self._weights.T
        return self._trusted(self._points.transpose(1, 0, 2), weights, self._exact)
