"""Bezier surfaces, polynomial and rational, as immutable values (issue 16).

A tensor-product Bezier surface of degrees (m, n) has a polar form
F[u_1 .. u_m ; v_1 .. v_n], symmetric and multi-affine in the u's and in the
v's separately, with S(u, v) = F[u^m ; v^n] and P_ij = F[0^(m-i) 1^i ; 0^(n-j) 1^j].
Every operation here is the curve operation on the surface seen as one curve
in u or in v (:mod:`polarcad.core.surface_base`).
"""

from __future__ import annotations

from polarcad.core.surface_base import GridLike, GridWeightsLike, SurfaceBase, surface_arrays

__all__ = ["BezierSurface"]


class BezierSurface(SurfaceBase):
    """A tensor-product Bezier surface of degrees (m, n) in any dimension, polynomial or rational.

    Parameters
    ----------
    points : array_like, shape (m + 1, n + 1, dim)
        The control points P_ij, the u index i first. Fractions (with ints) give
        an exact surface; floats or ints a float64 one.
    weights : array_like, shape (m + 1, n + 1), optional
        Positive finite weights; given, the surface is rational.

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
        """The same surface with u and v swapped: S'(u, v) = S(v, u) (flips the normal).

        >>> BezierSurface([[[0.0], [1.0], [2.0]]]).transpose().degrees
        (2, 0)
        """
        weights = None if self._weights is None else self._weights.T
        return self._trusted(self._points.transpose(1, 0, 2), weights, self._exact)
