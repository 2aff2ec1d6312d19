"""What every polarcad surface shares: value semantics, exact/float conversion, and the surface seen as one curve.

A tensor-product surface is its control grid ``points`` ``(m + 1, n + 1, dim)``
(u index first, v index second), its weights ``(m + 1, n + 1)`` (or None),
its arithmetic (float64 or exact Fractions) and the arrays a subclass names in
``_extra_fields`` (a B-spline surface's ``u_knots`` and ``v_knots``).

:class:`SurfaceBase` is a :class:`~polarcad.core.base.CurveBase` whose point
array has one more axis: immutability, the read-only attributes, ``to_exact``,
``==``, pickling and the ``_trusted`` constructor are the curves' own code;
what depends on the grid (``dim``, the homogeneous points, ``to_float``'s
weight scaling, ``hash``, ``repr``) is written here over the flattened grid.

The u-curve view
----------------
Every tensor-product operation in one direction is the curve operation on the
surface seen as ONE curve in that direction: :meth:`SurfaceBase._u_curve_values`
is the ``(m + 1, (n + 1) * c)`` array whose row i is the whole row
``P_i0 .. P_in`` of (homogeneous, when rational: c = dim + 1, else c = dim)
control points; :meth:`SurfaceBase._v_curve_values` the ``(n + 1, (m + 1) * c)``
array of the columns. A u-direction segment, split, elevation, reversal or
knot insertion runs the curve kernels (:mod:`polarcad.core.kernels`) unchanged
on it, so it is exact with Fractions and backward stable in float64 with the
curve's bound, coordinate by coordinate. :meth:`SurfaceBase._from_u_curve_values`
and :meth:`SurfaceBase._from_v_curve_values` turn the results back into a
surface (projected; a piece whose weights all came out negative is negated,
mixed signs are an error).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Self, TypeAlias

import numpy as np

from polarcad.core import _checks
from polarcad.core.base import CurveBase, _listing
from polarcad.core.kernels.rational import homogeneous
from polarcad.core.kernels.surface import from_u_view, from_v_view, u_view, v_view
from polarcad.core.types import PointsLike, WeightsLike
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = ["GridLike", "GridWeightsLike", "SurfaceBase", "surface_arrays"]

GridLike: TypeAlias = np.ndarray | Sequence[PointsLike]
"""A control grid ``(m + 1, n + 1, dim)`` as the surface constructors accept it: rows of points (u index first)."""

GridWeightsLike: TypeAlias = np.ndarray | Sequence[WeightsLike]
"""The weights of a control grid, ``(m + 1, n + 1)``: one row of weights per row of points."""

_SURFACE_SHAPE = "a 3-d array of shape (m + 1, n + 1, dim): rows of control points, the u index first"


def _plain_grid(values: Any) -> Any:
    """A grid given as rows of framework vectors (build123d / CadQuery ``Vector``) with every vector made a tuple."""
    if isinstance(values, (list, tuple)) and all(isinstance(row, (list, tuple)) for row in values):
        return [_checks.plain_points(row)[0] for row in values]
    return values


def _index(flat: int, shape: tuple[int, ...]) -> tuple[int, ...]:
    return tuple(int(i) for i in np.unravel_index(flat, shape))


def surface_arrays(
    points: Any, weights: Any, what: str = "a surface", **extras: Any
) -> tuple[np.ndarray, np.ndarray | None, bool, tuple[np.ndarray, ...]]:
    """Checked control grid, weights and extra 1-d arrays in one arithmetic: ``(points, weights, exact, extras)``.

    The check of every surface constructor (:func:`polarcad.core._checks.curve_arrays`
    for a grid): points ``(m + 1, n + 1, dim)``, real and finite (an error names
    the index ``(i, j, k)``); each extra array (a B-spline surface's knot
    vectors, given by keyword, named by it) 1-d and finite; weights (optional)
    ``(m + 1, n + 1)``, finite and positive (an error names ``(i, j)``), float
    weights scaled by a power of two as a curve's are
    (:func:`polarcad.core._checks.normalized_weights`); Fractions and floats not
    mixed. ``what`` names the surface in the weight-shape message.

    Examples
    --------
    >>> points, weights, exact, () = surface_arrays([[[0, 0], [1, 0]], [[0, 1], [1, 1]]], [[1, 2], [1, 1]])
    >>> points.shape, weights.tolist(), exact
    ((2, 2, 2), [[1.0, 2.0], [1.0, 1.0]], False)
    >>> surface_arrays([[[0.0], [1.0]]], [[1.0, -1.0]])
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: weights must be positive, got -1.0 at index (0, 1)
    """
    if isinstance(points, np.ndarray) and points.dtype.kind in "fiu" and points.ndim != 3:
        raise InvalidCurveError(f"control points must be {_SURFACE_SHAPE}, got an array of shape {points.shape}")
    try:
        array, kind = _checks.as_array(_plain_grid(points), "control points", 3)
    except InvalidCurveError as problem:
        raise InvalidCurveError(str(problem).replace("a 3-d array,", f"{_SURFACE_SHAPE},")) from None
    kinds = [kind]
    extra_arrays = []
    for name, values in extras.items():
        extra_array, extra_kind = _checks.as_array(values, name, 1)
        extra_arrays.append(extra_array)
        kinds.append(extra_kind)
    weight_array = None
    if weights is not None:
        try:
            weight_array, weight_kind = _checks.as_array(weights, "weights", 2)
        except InvalidCurveError as problem:
            raise InvalidCurveError(str(problem).replace("(number of points, dim)", "(m + 1, n + 1), one per control point")) from None
        kinds.append(weight_kind)
        if weight_array.shape != array.shape[:2]:
            raise InvalidCurveError(
                f"{what} with a {array.shape[0]} x {array.shape[1]} grid of control points needs weights of shape "
                f"{array.shape[:2]}, got {weight_array.shape}"
            )
    exact = _checks.combine_kinds(*kinds) == "exact"
    converted = _checks.convert(array, exact, "control points")
    _checks.check_finite(converted, "control points")
    converted_extras = []
    for name, extra_array in zip(extras, extra_arrays, strict=True):
        converted_extras.append(_checks.convert(extra_array, exact, name))
        _checks.check_finite(converted_extras[-1], name)
    converted_weights = None if weight_array is None else _positive_grid_weights(weight_array, exact)
    return converted, converted_weights, exact, tuple(converted_extras)


def _positive_grid_weights(array: np.ndarray, exact: bool) -> np.ndarray:
    """``(m + 1, n + 1)`` weights checked finite and positive (errors name ``(i, j)``), normalized as a curve's."""
    weights = _checks.convert(array, exact, "weights")
    _checks.check_finite(weights, "weights")
    positive = (weights > 0).astype(bool)
    if not positive.all():
        i, j = _index(int(np.flatnonzero(~positive)[0]), weights.shape)
        raise InvalidCurveError(f"weights must be positive, got {_checks.format_number(weights[i, j])} at index ({i}, {j})")
    return _checks.positive_weights(weights.ravel(), exact).reshape(weights.shape)


class SurfaceBase(CurveBase):
    """Base of the surface classes: immutable values over ``_points`` ``(m + 1, n + 1, dim)``, ``_weights``, ``_exact``.

    A subclass sets ``__slots__``, ``_extra_fields``, ``_caches`` as a curve
    class does, and defines ``degree_u`` and ``degree_v``. A surface has no
    single ``degree`` (asking for it is an ``AttributeError`` pointing to
    ``degrees``).

    Examples
    --------
    >>> from polarcad.core.surface import BezierSurface
    >>> surface = BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]])
    >>> surface.degrees, surface.dim, surface.to_exact().to_float() == surface
    ((1, 1), 3, True)
    """

    __slots__ = ()
    _repr_limit = 4
    _no_point_hint = " (expected a parameter pair where the weight function of the surface is not 0)"

    # ------------------------------------------------------------------ attributes
    @property
    def degree(self) -> int:
        """Not defined for a surface: see :attr:`degrees` (an ``AttributeError``)."""
        raise AttributeError(f"a {type(self).__name__} has two degrees: use degree_u, degree_v or degrees, not degree")

    @property
    def degree_u(self) -> int:
        """m, the degree in u (each subclass says how it follows from its arrays)."""
        raise NotImplementedError

    @property
    def degree_v(self) -> int:
        """n, the degree in v (each subclass says how it follows from its arrays)."""
        raise NotImplementedError

    @property
    def degrees(self) -> tuple[int, int]:
        """``(degree_u, degree_v)``.

        >>> from polarcad.core.surface import BezierSurface
        >>> BezierSurface([[[0.0], [1.0], [2.0]]]).degrees
        (0, 2)
        """
        return self.degree_u, self.degree_v

    @property
    def dim(self) -> int:
        """The dimension of the space the surface lives in."""
        return self._points.shape[2]

    @property
    def points(self) -> np.ndarray:
        """The control points, a read-only ``(number in u, number in v, dim)`` array (u index first)."""
        return self._points

    @property
    def weights(self) -> np.ndarray | None:
        """The weights, a read-only ``(number in u, number in v)`` array, or None for a polynomial surface."""
        return self._weights

    @property
    def homogeneous_points(self) -> np.ndarray:
        """(w_ij P_ij, w_ij) as a ``(m + 1, n + 1, dim + 1)`` array; (P_ij, 1) for a polynomial surface.

        >>> from polarcad.core.surface import BezierSurface
        >>> BezierSurface([[[1.0], [3.0]]], weights=[[2.0, 1.0]]).homogeneous_points.tolist()
        [[[2.0, 2.0], [3.0, 1.0]]]
        """
        rows, columns, dim = self._points.shape
        weights = None if self._weights is None else self._weights.ravel()
        flat = homogeneous(self._points.reshape(rows * columns, dim), weights, self._exact)
        return _checks.frozen(flat.reshape(rows, columns, dim + 1))

    def _project(self, values: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Split kernel results (..., dim or dim + 1) into points and weights; a zero weight is an error."""
        if self._weights is None:
            return values, None
        weights = values[..., -1]
        if not bool(np.all(weights != 0)):
            raise InvalidParameterError(
                f"the rational surface has no point there: its weight function is 0 at the given parameters{self._no_point_hint}"
            )
        return values[..., :-1] / weights[..., None], weights

    # ------------------------------------------------------------------ the surface as one curve
    def _u_curve_values(self) -> np.ndarray:
        """The surface as one curve in u: ``(m + 1, (n + 1) * c)``, row i the (homogeneous) row P_i0 .. P_in.

        >>> from polarcad.core.surface import BezierSurface
        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]])._u_curve_values().tolist()
        [[0.0, 1.0], [2.0, 3.0]]
        """
        return u_view(self._values())

    def _v_curve_values(self) -> np.ndarray:
        """The surface as one curve in v: ``(n + 1, (m + 1) * c)``, row j the (homogeneous) column P_0j .. P_mj.

        >>> from polarcad.core.surface import BezierSurface
        >>> BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]])._v_curve_values().tolist()
        [[0.0, 2.0], [1.0, 3.0]]
        """
        return v_view(self._values())

    def _grid(self, values: np.ndarray, what: str) -> tuple[np.ndarray, np.ndarray | None]:
        """Kernel results ``(k, l, c)`` as checked ``(points, weights)``: projected, all-negative weights negated.

        Mixed signs or a zero among the weights is an :class:`InvalidCurveError`
        naming ``what`` and the first offending index (the weight function
        vanishes on or near the piece).
        """
        if self._weights is None:
            return np.array(_checks.check_result(values, what)), None
        weights = values[..., -1]
        if not bool((weights > 0).all()):
            if not bool((weights < 0).all()):
                signs = (weights > 0).astype(int) - (weights < 0).astype(int)
                bad = int(np.flatnonzero((signs != signs.ravel()[0]) | (signs == 0))[0])
                i, j = _index(bad, weights.shape)
                raise InvalidCurveError(
                    f"{what} needs positive weights: its weights have mixed signs "
                    f"or a zero (weight {_checks.format_number(weights[0, 0])} at index (0, 0), "
                    f"{_checks.format_number(weights[i, j])} at index ({i}, {j})): the weight function vanishes on or "
                    "near the patch; split it into patches whose weights stay positive"
                )
            values = -values
        weights = np.array(_checks.check_result(values[..., -1], what))
        points = np.array(_checks.check_result(values[..., :-1] / weights[..., None], what))
        return points, weights

    def _keep(self, points: np.ndarray, weights: np.ndarray | None, keep: tuple[int | None, int | None], axis: int) -> None:
        """Copy the surface's own rows (``axis`` 0) or columns (1) ``keep`` into a piece's first and last, in place."""
        for target, source in zip((0, -1), keep, strict=True):
            if source is None:
                continue
            points[(slice(None),) * axis + (target,)] = self._points[(slice(None),) * axis + (source,)]
            if weights is not None and self._weights is not None:
                weights[(slice(None),) * axis + (target,)] = self._weights[(slice(None),) * axis + (source,)]

    def _from_u_curve_values(
        self, values: np.ndarray, what: str, *extras: np.ndarray, keep: tuple[int | None, int | None] = (None, None)
    ) -> Self:
        """The inverse of :meth:`_u_curve_values`: a surface of this class from u-curve results ``(k, (n + 1) * c)``.

        ``extras`` are the new surface's extra arrays (knot vectors); ``keep``
        names the surface's own u-rows to copy bit for bit into the first and
        last rows (a piece that starts or ends on the surface's boundary:
        ``(0, None)``, ``(None, m)``); ``what`` names the piece in errors.

        >>> from polarcad.core.surface import BezierSurface
        >>> surface = BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]])
        >>> surface._from_u_curve_values(surface._u_curve_values()[::-1], "the reversal") == surface.reverse_u()
        True
        """
        points, weights = self._grid(from_u_view(values, self._points.shape[1]), what)
        self._keep(points, weights, keep, 0)
        return self._trusted(points, weights, self._exact, *extras)

    def _from_v_curve_values(
        self, values: np.ndarray, what: str, *extras: np.ndarray, keep: tuple[int | None, int | None] = (None, None)
    ) -> Self:
        """The inverse of :meth:`_v_curve_values`: a surface from v-curve results ``(l, (m + 1) * c)``.

        ``keep`` names the surface's own v-columns to copy bit for bit into the
        first and last columns.

        >>> from polarcad.core.surface import BezierSurface
        >>> surface = BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]])
        >>> surface._from_v_curve_values(surface._v_curve_values()[::-1], "the reversal") == surface.reverse_v()
        True
        """
        points, weights = self._grid(from_v_view(values, self._points.shape[0]), what)
        self._keep(points, weights, keep, 1)
        return self._trusted(points, weights, self._exact, *extras)

    # ------------------------------------------------------------------ conversions
    def _flat(self, points: bool = True) -> Self:
        """The grid flattened to a ``(size, dim)`` point list, weights raveled: the curve code's view, internal only.

        With ``points`` False the point list is empty (the weights and extra
        arrays alone, for :meth:`to_float`'s weight scaling).
        """
        weights = None if self._weights is None else self._weights.ravel()
        flat = self._points.reshape(-1, self.dim)
        return self._trusted(flat if points else flat[:0], weights, self._exact, *self._extras())

    def to_float(self) -> Self:
        """The same surface in float64 (each Fraction rounded to nearest).

        The weights are first scaled exactly by a power of two as a float
        surface's are (:meth:`polarcad.core.base.CurveBase.to_float`), so tiny
        or huge Fraction weights keep their precision; a value beyond float64's
        range is a :class:`~polarcad.NumericalOverflowError` naming it.

        >>> from fractions import Fraction
        >>> from polarcad.core.surface import BezierSurface
        >>> surface = BezierSurface([[[Fraction(1, 3)], [Fraction(1)]]], [[Fraction(1, 2**1400)] * 2])
        >>> surface.to_float().weights
        array([[1., 1.]])
        """
        if not self._exact:
            return self
        points = _checks.float_array(self._points, "the float64 points")  # an overflow names (i, j, k)
        flat = CurveBase.to_float(self._flat(points=False))
        weights = None if flat._weights is None else flat._weights.reshape(self._points.shape[:2])
        return self._trusted(points, weights, False, *flat._extras())

    # ------------------------------------------------------------------ value semantics
    def __hash__(self) -> int:
        return hash((self._points.shape, CurveBase.__hash__(self._flat())))

    def __repr__(self) -> str:
        kind = "rational" if self._weights is not None else "polynomial"
        arithmetic = "exact" if self._exact else "float64"
        limit = self._repr_limit

        def row(values: np.ndarray) -> str:
            if values.ndim == 1:
                return _listing([_checks.format_number(x) for x in values], limit)
            return _listing([row(value) for value in values], limit)

        fields = [f"points={row(self._points)}"]
        for name, array in zip(self._extra_fields, self._extras(), strict=True):
            fields.append(f"{name}={row(array)}")
        if self._weights is not None:
            fields.append(f"weights={row(self._weights)}")
        return f"{type(self).__name__}(degrees={self.degrees}, dim={self.dim}, {kind}, {arithmetic}, {', '.join(fields)})"
