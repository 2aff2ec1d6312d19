"""Tensor-product B-spline surface kernels over knot vectors: direction views, span-pair blossoms, values, partial derivatives.

A surface's (homogeneous) control grid ``(m + 1, n + 1, c)`` is, seen in u, one
curve of dimension (n + 1) c (:func:`u_view`: row i is the whole row
P_i0 .. P_in) and, seen in v, one curve of dimension (m + 1) c (:func:`v_view`).
Every function here runs the curve kernels of :mod:`polarcad.core.kernels.deboor`
and :mod:`polarcad.core.kernels.derivatives` on those views, first in u, then in
v, so the accuracy bounds compose as derived in :mod:`polarcad.core.bspline_surface`.
No input checks (see :mod:`polarcad.core.kernels`); everything runs on object
arrays of Fractions unchanged.
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np

from polarcad.core.kernels import deboor
from polarcad.core.kernels.derivatives import spline_derivatives

__all__ = ["ends_blossoms", "from_u_view", "from_v_view", "quotient_rule", "tensor_derivatives", "tensor_values", "u_view", "v_view"]


def u_view(grid: np.ndarray) -> np.ndarray:
    """The grid ``(m + 1, n + 1, c)`` as one curve in u: ``(m + 1, (n + 1) c)``.

    >>> u_view(np.arange(4.0).reshape(2, 2, 1)).tolist()
    [[0.0, 1.0], [2.0, 3.0]]
    """
    return grid.reshape(grid.shape[0], -1)


def v_view(grid: np.ndarray) -> np.ndarray:
    """The grid ``(m + 1, n + 1, c)`` as one curve in v: ``(n + 1, (m + 1) c)``.

    >>> v_view(np.arange(4.0).reshape(2, 2, 1)).tolist()
    [[0.0, 2.0], [1.0, 3.0]]
    """
    return np.ascontiguousarray(grid.transpose(1, 0, 2)).reshape(grid.shape[1], -1)


def from_u_view(values: np.ndarray, columns: int) -> np.ndarray:
    """The inverse of :func:`u_view`: ``(k, columns c)`` -> ``(k, columns, c)``.

    >>> from_u_view(np.array([[0.0, 1.0], [2.0, 3.0]]), 2)[:, :, 0].tolist()
    [[0.0, 1.0], [2.0, 3.0]]
    """
    return np.asarray(values).reshape(values.shape[0], columns, -1)


def from_v_view(values: np.ndarray, rows: int) -> np.ndarray:
    """The inverse of :func:`v_view`: ``(l, rows c)`` -> ``(rows, l, c)``.

    >>> from_v_view(np.array([[0.0, 2.0], [1.0, 3.0]]), 2)[:, :, 0].tolist()
    [[0.0, 1.0], [2.0, 3.0]]
    """
    return np.ascontiguousarray(np.asarray(values).reshape(values.shape[0], rows, -1).transpose(1, 0, 2))


def ends_blossoms(values: np.ndarray, knots: np.ndarray, degree: int, span: int, start: Any, end: Any) -> np.ndarray:
    """F_k[start^(d-i), end^i] for i = 0 .. d (the reparametrization property on span k): ``(d + 1, columns)``.

    Any reals (reversed, outside the span: the span's polynomial extends).

    >>> ends_blossoms(np.array([[0.0], [1.0], [3.0], [4.0]]), np.array([0, 0, 0, 0.5, 1, 1, 1]), 2, 2, 0.0, 0.5)[:, 0].tolist()
    [0.0, 1.0, 2.0]
    """
    spans = np.full(degree + 1, span, dtype=np.intp)
    arguments = [np.array([start if r <= degree - i else end for i in range(degree + 1)], dtype=knots.dtype) for r in range(1, degree + 1)]
    return deboor.span_blossoms(values, knots, degree, spans, arguments)


def tensor_values(
    grid: np.ndarray,
    knots: tuple[np.ndarray, np.ndarray],
    degrees: tuple[int, int],
    spans: tuple[np.ndarray, np.ndarray],
    us: np.ndarray,
    vs: np.ndarray,
) -> np.ndarray:
    """The (homogeneous) surface at the paired parameters: de Boor in u on the u-view, then in v point by point: ``(N, c)``.

    ``spans`` are each parameter's u and v spans (:func:`polarcad.core.kernels.knots.span_indices`).

    >>> grid, knots = np.array([[[0.0], [1.0]], [[2.0], [3.0]]]), np.array([0.0, 0.0, 1.0, 1.0])
    >>> spans = np.array([1, 1]), np.array([1, 1])
    >>> tensor_values(grid, (knots, knots), (1, 1), spans, np.array([0.5, 1.0]), np.array([0.5, 0.0]))[:, 0].tolist()
    [1.5, 2.0]
    """
    (u_knots, v_knots), (p, q), (u_spans, v_spans) = knots, degrees, spans
    count = us.shape[0]
    rows = deboor.span_blossoms(u_view(grid), u_knots, p, u_spans, [us] * p).reshape(count, grid.shape[1], -1)
    local = rows[np.arange(count)[:, None], v_spans[:, None] + np.arange(-q, 1)[None, :]]  # (N, q + 1, c)
    local_knots = v_knots[v_spans[:, None] + np.arange(-q + 1, q + 1)[None, :]]
    for r in range(1, q + 1):
        local = deboor.ramshaw_stage(local, local_knots, r, vs, q)
    return np.asarray(local[:, 0])


def tensor_derivatives(
    grid: np.ndarray,
    knots: tuple[np.ndarray, np.ndarray],
    degrees: tuple[int, int],
    spans: tuple[int, int],
    point: tuple[Any, Any],
    orders: tuple[int, int],
) -> np.ndarray:
    """All partial derivatives H^(i,j), i <= orders[0], j <= orders[1], of the (homogeneous) surface at one point: ``(ou + 1, ov + 1, c)``.

    The curve derivative kernel in u on the u-view (orders 0 .. ou), then in v
    on every order's row at once (their v-views side by side).

    >>> grid, knots = np.array([[[0.0], [1.0]], [[2.0], [5.0]]]), np.array([0.0, 0.0, 1.0, 1.0])
    >>> tensor_derivatives(grid, (knots, knots), (1, 1), (1, 1), (0.5, 0.5), (1, 1))[:, :, 0].tolist()
    [[2.0, 2.0], [3.0, 2.0]]
    """
    (u_knots, v_knots), (p, q), (order_u, order_v) = knots, degrees, orders
    columns, c = grid.shape[1:]
    us, vs = (np.array([x], dtype=k.dtype) for x, k in zip(point, knots, strict=True))
    in_u = spline_derivatives(u_view(grid), u_knots, p, np.array([spans[0]], dtype=np.intp), us, order_u)[0]
    stacked = in_u.reshape(order_u + 1, columns, c).transpose(1, 0, 2).reshape(columns, -1)
    table = spline_derivatives(stacked, v_knots, q, np.array([spans[1]], dtype=np.intp), vs, order_v)[0]
    return np.asarray(table.reshape(order_v + 1, order_u + 1, c).transpose(1, 0, 2))


def quotient_rule(table: np.ndarray) -> np.ndarray:
    """Partial derivatives of S = A / w from those of (A, w): ``(ku + 1, kv + 1, c)`` -> ``(ku + 1, kv + 1, c - 1)``.

    S^(k,l) = (A^(k,l) - sum_((i,j) != (0,0), i <= k, j <= l) C(k,i) C(l,j) w^(i,j) S^(k-i,l-j)) / w.
    A zero w gives inf / nan in float64 (the caller checks).

    >>> quotient_rule(np.array([[[1.0, 1.0], [0.0, 0.0]], [[1.0, 1.0], [0.0, 0.0]]]))[:, :, 0].tolist()   # (1 + u) / (1 + u) = 1
    [[1.0, 0.0], [0.0, 0.0]]
    """
    numerators, weights = table[..., :-1], table[..., -1]
    out = np.empty(numerators.shape, dtype=table.dtype)
    for k in range(table.shape[0]):
        for l in range(table.shape[1]):  # noqa: E741 - the v order, as in the formula
            total = numerators[k, l]
            for i in range(k + 1):
                for j in range(l + 1):
                    if i or j:
                        total = total - comb(k, i) * comb(l, j) * weights[i, j] * out[k - i, l - j]
            out[k, l] = total / weights[0, 0]
    return out
