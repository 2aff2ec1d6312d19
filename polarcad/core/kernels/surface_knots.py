"""Tensor-product B-spline surface kernels over knot vectors: span-pair blossoms, values, partial derivatives, elevation of a view.

A surface's (homogeneous) control grid ``(m + 1, n + 1, c)`` is, seen in u, one
curve of dimension (n + 1) c (:func:`~polarcad.core.kernels.surface.u_view`: row i
is the whole row P_i0 .. P_in) and, seen in v, one curve of dimension (m + 1) c
(:func:`~polarcad.core.kernels.surface.v_view`; the views, their inverses and
the two-variable quotient rule are the Bezier kernels' of
:mod:`polarcad.core.kernels.surface`).
Every function here runs the curve kernels of :mod:`polarcad.core.kernels.deboor`
and :mod:`polarcad.core.kernels.derivatives` on those views, first in u, then in
v, so the accuracy bounds compose as derived in :mod:`polarcad.core.bspline_surface`.
No input checks (see :mod:`polarcad.core.kernels`); everything runs on object
arrays of Fractions unchanged. :func:`far_trim_view` and the float64 path of
:func:`ends_blossoms` are the de Boor-Ramshaw stages of
:mod:`~polarcad.core.kernels.deboor` with all knot ratios computed in one pass
and one numpy product per stage: the same operations, so the same bits.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from polarcad.core.kernels import deboor
from polarcad.core.kernels.derivatives import spline_derivatives
from polarcad.core.kernels.elevation import elevate_bezier_form, elevate_float
from polarcad.core.kernels.surface import u_view

__all__ = ["elevate_view", "elevation_work", "ends_blossoms", "far_trim_view", "tensor_derivatives", "tensor_values"]


def ends_blossoms(values: np.ndarray, knots: np.ndarray, degree: int, span: int, start: Any, end: Any) -> np.ndarray:
    """F_k[start^(d-i), end^i] for i = 0 .. d (the reparametrization property on span k): ``(d + 1, columns)``.

    Any reals (reversed, outside the span: the span's polynomial extends).
    Float64: each blossom's own d stages (the bound's S per row). Fractions:
    the stages at ``start`` shared by all rows, then the remaining ones at
    ``end`` (as :func:`~polarcad.core.kernels.deboor.bezier_extraction`):
    the same exact values in about a third of the work.

    >>> ends_blossoms(np.array([[0.0], [1.0], [3.0], [4.0]]), np.array([0, 0, 0, 0.5, 1, 1, 1]), 2, 2, 0.0, 0.5)[:, 0].tolist()
    [0.0, 1.0, 2.0]
    """
    if values.dtype == object:
        points, local_knots = deboor.local_values(values, knots, np.array([span]), degree)
        stages = [points]
        for r in range(1, degree + 1):
            stages.append(deboor.ramshaw_stage(stages[-1], local_knots, r, start, degree))
        rows = []
        for i in range(degree + 1):
            current = stages[degree - i]
            for r in range(degree - i + 1, degree + 1):
                current = deboor.ramshaw_stage(current, local_knots, r, end, degree)
            rows.append(current[0, 0])
        return np.stack(rows)
    if type(start) is float and type(end) is float:
        return _ends_blossoms_float(values, knots, degree, span, start, end)
    spans = np.full(degree + 1, span, dtype=np.intp)
    arguments = [np.array([start if r <= degree - i else end for i in range(degree + 1)], dtype=knots.dtype) for r in range(1, degree + 1)]
    return deboor.span_blossoms(values, knots, degree, spans, arguments)


def _ends_blossoms_float(values: np.ndarray, knots: np.ndarray, degree: int, span: int, start: float, end: float) -> np.ndarray:
    """:func:`ends_blossoms` of float64 values, the same bits as its span_blossoms path with fewer numpy calls.

    Row i's stage r takes ``start`` when r <= d - i, else ``end``; the knot
    ratios ``(u - left) / width``, ``(right - u) / width`` of every row and
    stage are computed in one pass (the same operations on the same knots as
    :func:`~polarcad.core.kernels.deboor.ramshaw_stage`), then each stage is
    ``beta x + alpha y`` on every row at once.
    """
    d = degree
    left_index, right_index, _, slices = _triangle_plan(d)
    local_knots = knots[span - d + 1 : span + d + 1]
    lefts, rights = local_knots[left_index[0]], local_knots[right_index[0]]
    parameters = np.where(_start_mask(d), start, end)  # (d + 1 rows, every stage's entries)
    width = rights - lefts
    alphas, betas = ((parameters - lefts) / width)[..., None], ((rights - parameters) / width)[..., None]
    stage = np.broadcast_to(values[span - d : span + 1], (d + 1, d + 1, values.shape[1]))
    for low_entry, high_entry in slices:
        stage = betas[:, low_entry:high_entry] * stage[:, :-1] + alphas[:, low_entry:high_entry] * stage[:, 1:]
    return stage[:, 0]


@lru_cache(maxsize=64)
def _start_mask(degree: int) -> np.ndarray:
    """For :func:`_ends_blossoms_float`: True where row i's stage r (flat over the stages' entries) takes the start."""
    stages = np.concatenate([np.full(degree + 1 - r, r) for r in range(1, degree + 1)])
    mask = stages[None, :] <= degree - np.arange(degree + 1)[:, None]
    mask.setflags(write=False)
    return mask


@lru_cache(maxsize=64)
def _triangle_plan(degree: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[tuple[int, int], ...]]:
    """What :func:`far_trim_view` indexes with, per degree: made once.

    The local knot indices of every stage's lefts and rights (stages 1 .. d,
    flat, one row per end, into the two ends' joined local knots), the rows of
    an end's local points (offsets from k - d) and each stage's slice.
    """
    lefts: list[int] = []
    rights: list[int] = []
    slices: list[tuple[int, int]] = []
    for r in range(1, degree + 1):
        slices.append((len(lefts), len(lefts) + degree + 1 - r))
        lefts.extend(range(r - 1, degree))
        rights.extend(range(degree, 2 * degree + 1 - r))
    width = 2 * degree + 1
    ends = np.arange(2)[:, None] * width  # the two ends' blocks of the joined local knots
    arrays = np.array(lefts)[None, :] + ends, np.array(rights)[None, :] + ends, np.arange(degree + 1)
    for array in arrays:
        array.setflags(write=False)  # shared by every call (cached)
    return arrays[0], arrays[1], arrays[2], tuple(slices)


def far_trim_view(values: np.ndarray, knots: np.ndarray, degree: int, start: float, end: float) -> tuple[np.ndarray, np.ndarray] | None:
    """:meth:`polarcad.BSplineCurve.trim` of a float64 view ``(count, columns)`` on [start, end] when at least d spans lie between, or None.

    The piece and its knots, bit for bit those of :func:`~polarcad.core.kernels.deboor.far_trim`
    (the curve's path there): the same spans (found as the curve's fast path
    finds them), the same knot ratios ``(u - left) / width``, ``(right - u) / width``
    (all stages at once) and the same stages ``beta x + alpha y`` at both
    ends, written straight into the piece around the untouched middle rows.
    start > end gives the piece on [end, start] reversed with
    :meth:`polarcad.BSplineCurve.reverse`'s arithmetic, as the curve's trim
    does. None (the caller takes the curve's general trim) where the curve's
    far path does not apply: start == end, outside the domain, the whole
    domain, fewer than d spans between.

    >>> values, knots = np.array([[0.0], [1.0], [3.0], [4.0], [2.0], [0.0]]), np.array([0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1.0])
    >>> piece, piece_knots = far_trim_view(values, knots, 2, 0.125, 0.875)
    >>> piece[:, 0].tolist(), piece_knots.tolist()
    ([1.0, 1.5, 3.0, 4.0, 2.5, 1.75], [0.125, 0.125, 0.125, 0.25, 0.5, 0.75, 0.875, 0.875, 0.875])
    >>> far_trim_view(values, knots, 2, 0.3, 0.6) is None   # one span between: the curve's Boehm path
    True
    """
    d = degree
    if start > end:  # the forward piece reversed, as BSplineCurve.trim does (then BSplineCurve.reverse's arithmetic)
        forward = far_trim_view(values, knots, degree, end, start)
        return None if forward is None else _reversed(*forward, degree)
    low, high = float(knots[d]), float(knots[values.shape[0]])
    if not low <= start < end <= high or (start == low and end == high):
        return None
    first = int(knots.searchsorted(start, "right")) - 1  # right-continuous, as the curve's fast path (bisect_right)
    last = int(knots.searchsorted(end, "left")) - 1  # left-continuous (bisect_left)
    if last - first < d:
        return None
    left_index, right_index, rows, slices = _triangle_plan(d)
    starts = (first - d, last - d)
    joined = np.concatenate((knots[starts[0] : starts[0] + 2 * d + 1], knots[starts[1] : starts[1] + 2 * d + 1]))
    local_knots = joined[1:]  # t_(k-d+1) .. t_(k+d) of each end: joined[1 + e (2d + 1) + index]
    lefts, rights = local_knots[left_index], local_knots[right_index]
    parameters = np.array([[start], [end]])
    width = rights - lefts
    alphas, betas = ((parameters - lefts) / width)[..., None], ((rights - parameters) / width)[..., None]
    count = last - first + d + 1
    piece = np.empty((count, values.shape[1]))
    piece[d : count - d] = values[first : last - d + 1]
    stage = values[np.array(starts)[:, None] + rows]
    for r, (low_entry, high_entry) in enumerate(slices, start=1):
        stage = betas[:, low_entry:high_entry] * stage[:, :-1] + alphas[:, low_entry:high_entry] * stage[:, 1:]
        piece[d - r], piece[count - d - 1 + r] = stage[0, -1], stage[1, 0]
    piece_knots = np.empty(count + d + 1)
    piece_knots[: d + 1], piece_knots[d + 1 : count], piece_knots[count:] = start, knots[first + 1 : last + 1], end
    return piece, piece_knots


def _reversed(piece: np.ndarray, piece_knots: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray]:
    """A clamped float piece run backwards on the same domain: :meth:`polarcad.BSplineCurve.reverse`'s operations."""
    start, end = float(piece_knots[degree]), float(piece_knots[piece.shape[0]])
    original = piece_knots[::-1]
    knots = (start + end) - original
    knots[original == end], knots[original == start] = start, end  # the domain stays exactly the domain
    return piece[::-1].copy(), knots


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


def elevate_view(values: np.ndarray, knots: np.ndarray, degree: int, times: int, bezier_form: bool) -> tuple[np.ndarray, np.ndarray]:
    """``times`` elevation steps of a clamped direction view, in its own arithmetic (exact on Fractions): values and knots.

    A view in Bezier form (every interior knot of multiplicity ``degree``) by the
    Bezier formula on all pieces at once
    (:func:`~polarcad.core.kernels.elevation.elevate_bezier_form`, O(n) per
    step), any other by the convex-blossom plan of
    :func:`~polarcad.core.kernels.elevation.elevate_float` (O(n d^2) per step);
    both are the exact elevation on object arrays, and the float64 kernels
    :meth:`polarcad.BSplineCurve.elevate` runs on float views.

    >>> from fractions import Fraction
    >>> values = np.array([[Fraction(0)], [Fraction(3)]], dtype=object)
    >>> new, knots = elevate_view(values, np.array([0, 0, 1, 1], dtype=object), 1, 2, True)
    >>> [str(x) for x in new[:, 0]], knots.tolist()
    (['0', '1', '2', '3'], [0, 0, 0, 0, 1, 1, 1, 1])
    """
    return (elevate_bezier_form if bezier_form else elevate_float)(values, knots, degree, times)


def elevation_work(rows: int, columns: int, degree: int, times: int, spans: int, bezier_form: bool) -> int:
    """The work units of :func:`elevate_view` on a ``(rows, columns)`` view with ``spans`` non-empty spans.

    Step k (degree d = degree + k) makes rows + (k + 1) (spans + 1) values from
    d + 1 terms each (one in Bezier form): units = sum over the steps of
    (new rows) x columns x (d + 1, or 1 in Bezier form), the arithmetic of the
    plan's one-pass terms; its blossom groups and the growth of Fractions make
    a unit cost 8 to 54 microseconds (measured, exact; see
    :data:`polarcad.core.bspline_surface.MAX_EXACT_ELEVATION_WORK`).

    >>> elevation_work(4, 3, 2, 1, 1, False), elevation_work(4, 3, 2, 1, 1, True)
    (54, 18)
    """
    return sum((rows + (k + 1) * (spans + 1)) * columns * (1 if bezier_form else degree + k + 1) for k in range(times))
