"""B-spline kernels through blossoms: de Boor-Ramshaw stages, span blossoms, Boehm insertion, trims, elevation, Bezier extraction.

A degree-d B-spline with knots t_0 <= .. <= t_(n+d+1) and control (de Boor)
points P_0 .. P_n is, on each non-empty span [t_k, t_(k+1)] (d <= k <= n), a
polynomial curve with polar form F_k; its de Boor points are blossom values::

    P_j = F_k[t_(j+1), .., t_(j+d)]        for k - d <= j <= k.

So knot insertion, Bezier extraction, trimming across knots and degree
elevation are all blossom evaluations: the new control points of ANY knot
vector that refines the curve are F_k at d consecutive new knots, with k the
span that holds them. F_k is evaluated by the de Boor-Ramshaw recurrence (NLI
whose interpolation weights are knot ratios)::

    P_j^r = ((t_(j+d+1-r) - u_r) P_(j-1)^(r-1) + (u_r - t_j) P_j^(r-1)) / (t_(j+d+1-r) - t_j).

Everything is vectorised over spans and parameters (no Python loop over the
spans of a long curve), and runs unchanged in exact Fraction arithmetic.
``values`` are the control points, or the homogeneous points (w P, w) of a
rational curve; ``knots`` the full knot vector in the same arithmetic (an
object array of Fractions for an exact curve). No input checks (see
:mod:`polarcad.core.kernels`).

Accuracy (float64): each stage is a combination ``beta x + alpha y`` with
alpha, beta computed from knot differences to within 2 eps relative, so a
computed value is the exact blossom of control points perturbed by O(d eps)
relative, as for the Bezier kernels (with S the same recurrence on |P| with
|alpha|, |beta|); at original knots alpha and beta are exactly 0 and 1, so
unaffected control points come back bit for bit. Boehm insertion and the
trims inside the domain combine convexly (alpha in [0, 1]); the cross-span
blossoms of :func:`elevate_once` extrapolate span polynomials across
neighbouring spans, which is not backward stable in float64: it serves exact
curves; float64 curves are elevated by :mod:`polarcad.core.kernels.elevation`
(convex stages only, bound proved there).
"""

from __future__ import annotations

import functools
import operator
from collections.abc import Callable, Sequence
from fractions import Fraction
from typing import Any

import numpy as np

from polarcad.core.kernels.knots import knot_runs, span_index

__all__ = [
    "bezier_extraction",
    "boehm_insert",
    "boehm_insert_at",
    "boehm_trim",
    "elevate_once",
    "far_trim",
    "far_trim_ends",
    "far_trim_kernel",
    "local_values",
    "ramshaw_stage",
    "refine",
    "refinement_spans",
    "span_blossoms",
]

SpanTable = tuple[tuple[int, ...], np.ndarray]
"""The non-empty spans' knot indices and left knots (:func:`polarcad.core.kernels.knots.span_table`)."""


def _example(exact: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The doctests' curve: degree 2, points 0, 1, 3, 4 on knots 0, 0, 0, 0.5, 1, 1, 1 (Fractions if ``exact``)."""
    points = np.array([[0], [1], [3], [4]], dtype=np.float64)
    knots = np.array([0, 0, 0, 0.5, 1, 1, 1], dtype=np.float64)
    if exact:
        fraction = np.vectorize(Fraction, otypes=[object])
        return fraction(points), fraction(knots)
    return points, knots


def ramshaw_stage(points: np.ndarray, local_knots: np.ndarray, r: int, u: Any, degree: int) -> np.ndarray:
    """Stage r of de Boor-Ramshaw for a batch of spans.

    ``points``: (m, d + 2 - r, c), stage r - 1 values for j = k-d+r-1 .. k;
    ``local_knots``: (m, 2d) = t_(k-d+1) .. t_(k+d); ``u``: scalar or (m,).

    >>> values, knots = _example()
    >>> points, local = local_values(values, knots, np.array([2]), 2)
    >>> ramshaw_stage(points, local, 1, 0.25, 2)[0, :, 0]
    array([0.5, 1.5])
    """
    lefts = local_knots[:, r - 1 : degree]
    rights = local_knots[:, degree : 2 * degree + 1 - r]
    u = np.asarray(u, dtype=local_knots.dtype)
    if u.ndim:
        u = u[:, None]
    width = rights - lefts
    alpha = (u - lefts) / width
    beta = (rights - u) / width
    return beta[..., None] * points[:, :-1] + alpha[..., None] * points[:, 1:]


def local_values(values: np.ndarray, knots: np.ndarray, spans: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray]:
    """Control points (m, d + 1, c) and knots (m, 2d) that define each span's polynomial.

    >>> values, knots = _example()
    >>> points, local = local_values(values, knots, np.array([3]), 2)
    >>> points[0, :, 0].tolist(), local.tolist()
    ([1.0, 3.0, 4.0], [[0.0, 0.5, 1.0, 1.0]])
    """
    rows = spans[:, None] + np.arange(-degree, 1)[None, :]
    knot_rows = spans[:, None] + np.arange(-degree + 1, degree + 1)[None, :]
    return values[rows], knots[knot_rows]


def span_blossoms(values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray, arguments: Sequence[Any]) -> np.ndarray:
    """F_k[arguments] for each span k; ``arguments``: d scalars or (m,) arrays. Returns (m, c).

    >>> values, knots = _example()
    >>> span_blossoms(values, knots, 2, np.array([2, 3]), [0.5, 0.5])[:, 0]   # both spans' polynomials at the join
    array([2., 2.])
    """
    points, local_knots = local_values(values, knots, spans, degree)
    for r, u in enumerate(arguments, start=1):
        points = ramshaw_stage(points, local_knots, r, u, degree)
    return points[:, 0]


def refinement_spans(table: SpanTable, knots: np.ndarray, degree: int) -> np.ndarray:
    """For each control point j of a refined knot vector of this degree: the span of the original curve to blossom.

    Point j of the new vector is the polar form at knots[j+1 .. j+degree] of
    the polynomial on any non-empty new span m with j <= m <= j + degree
    inside the new domain; each new span lies in one span k of the original
    curve (the refinement keeps every knot inside), and k is returned.

    >>> refinement_spans(((2, 3), np.array([0.0, 0.5])), np.array([0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0]), 2)
    array([2, 2, 2, 2, 3])
    """
    count = knots.shape[0] - degree - 1
    spans = np.empty(count, dtype=np.intp)
    for j in range(count):
        low, high = max(j, degree), min(j + degree, count - 1)
        m = next((m for m in range(low, high + 1) if knots[m] < knots[m + 1]), low)
        spans[j] = span_index(*table, knots[m])
    return spans


def refine(values: np.ndarray, knots: np.ndarray, degree: int, table: SpanTable, new_knots: np.ndarray) -> np.ndarray:
    """The control points of the same curve over ``new_knots`` (a refinement, or a piece's clamped vector).

    >>> values, knots = _example()
    >>> refine(values, knots, 2, ((2, 3), knots[[2, 3]]), np.array([0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0]))[:, 0]
    array([0. , 0.5, 1.5, 3. , 4. ])
    """
    count = new_knots.shape[0] - degree - 1
    spans = refinement_spans(table, new_knots, degree)
    rows = np.arange(count)[:, None] + np.arange(1, degree + 1)[None, :]
    arguments = new_knots[rows]
    return span_blossoms(values, knots, degree, spans, [arguments[:, r] for r in range(degree)])


def boehm_insert(values: np.ndarray, knots: list[Any], u: Any, degree: int) -> tuple[np.ndarray, list[Any]]:
    """Boehm's insertion of u once: every new point a convex combination of two old ones.

    With k the span holding u (the last span at the domain's end) and s the
    multiplicity of u among t_(k-d+1) .. t_k, the new points j = k-d+1 .. k-s
    are (1 - alpha) P_(j-1) + alpha P_j with alpha = (u - t_j) / (t_(j+d) - t_j)
    in [0, 1] -- the blossom identity F_k[t_(j+1) .. u .. t_(j+d-1)] --, the
    others are the old points, bit for bit.

    >>> values, knots = _example()
    >>> new_values, new_knots = boehm_insert(values, knots.tolist(), 0.25, 2)
    >>> new_values[:, 0].tolist(), new_knots
    ([0.0, 0.5, 1.5, 3.0, 4.0], [0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0])
    """
    d = degree
    count = values.shape[0]
    spans = [k for k in range(d, count) if knots[k] < knots[k + 1]]
    k = spans[-1] if u >= knots[spans[-1]] else max(k for k in spans if knots[k] <= u)
    s = sum(1 for index in range(k - d + 1, k + 1) if knots[index] == u)
    changed = np.arange(k - d + 1, k - s + 1)
    lefts = np.array([knots[j] for j in changed], dtype=values.dtype)
    rights = np.array([knots[j + d] for j in changed], dtype=values.dtype)
    width = rights - lefts
    alpha = ((u - lefts) / width)[:, None]
    beta = ((rights - u) / width)[:, None]
    middle = beta * values[changed - 1] + alpha * values[changed]
    new_values = np.concatenate([values[: k - d + 1], middle, values[k - s :]])
    return new_values, knots[: k + 1] + [u] + knots[k + 1 :]


def boehm_insert_at(values: np.ndarray, knots: np.ndarray, span: int, u: Any, times: int, degree: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`boehm_insert` of u ``times`` times, on span k = ``span`` (:func:`span_index` of u): O(d^2 times) work and one copy.

    The same insertions in the same operations (so the same bits) as
    ``times`` calls of :func:`boehm_insert`, but only on the local curve
    P_(k-d) .. P_k over t_(k-d+1) .. t_(k+d): insertion r (0-based) works on
    span k + r (the new span [u, t_(k+1)]), or on k again when u = t_(k+1) is
    the domain's end; the rows and knots outside the window are copied once.
    ``knots`` is the knot array (float64 or Fractions), u in the domain.

    >>> values, knots = _example()
    >>> new_values, new_knots = boehm_insert_at(values, knots, 2, 0.25, 2, 2)
    >>> new_values[:, 0].tolist(), new_knots.tolist()
    ([0.0, 0.5, 1.0, 1.5, 3.0, 4.0], [0.0, 0.0, 0.0, 0.25, 0.25, 0.5, 1.0, 1.0, 1.0])
    """
    d, k = degree, span
    window, local = values[k - d : k + 1], knots[k - d + 1 : k + d + 1]  # rows k-d+i and knots k-d+1+i at index i
    at_end = bool(u == knots[k + 1])
    inserted = np.array([u], dtype=knots.dtype)
    for step in range(times):
        o = 0 if at_end else step  # this insertion's span, k + o, at local index d + o - 1 of the knots
        s = int(np.count_nonzero(np.asarray(local[o : o + d] == u, dtype=bool)))
        lefts, rights = local[o : o + d - s], local[o + d : o + 2 * d - s]
        width = rights - lefts
        alpha = ((u - lefts) / width)[:, None]
        beta = ((rights - u) / width)[:, None]
        middle = beta * window[o : o + d - s] + alpha * window[o + 1 : o + 1 + d - s]
        window = np.concatenate([window[: o + 1], middle, window[o + d - s :]])
        local = np.concatenate([local[: o + d], inserted, local[o + d :]])
    new_values = np.concatenate([values[: k - d], window, values[k + 1 :]])
    return new_values, np.concatenate([knots[: k - d + 1], local, knots[k + d + 1 :]])


def boehm_trim(values: np.ndarray, knots: list[Any], degree: int, start: Any, end: Any) -> tuple[np.ndarray, list[Any]]:
    """The piece over [start, end] (start < end, both in the domain) by Boehm insertions: convex combinations only.

    ``values`` and ``knots`` are best the local curve over the spans that
    hold start and end (the class passes that window). Returns the piece's
    values and its clamped knots: start^(d+1), the knots strictly inside, end^(d+1).

    >>> values, knots = _example()
    >>> piece, piece_knots = boehm_trim(values, knots.tolist(), 2, 0.25, 0.75)
    >>> piece[:, 0].tolist(), piece_knots
    ([1.0, 1.5, 2.5, 3.0], [0.25, 0.25, 0.25, 0.5, 0.75, 0.75, 0.75])
    """
    d = degree
    for u in (start, end):
        for _ in range(max(0, d - knots.count(u))):
            values, knots = boehm_insert(values, knots, u, d)
    last_start = max(index for index, k in enumerate(knots) if k == start)
    first_end = min(index for index, k in enumerate(knots) if k == end)
    piece_knots = [start] * (d + 1) + knots[last_start + 1 : first_end] + [end] * (d + 1)
    return np.array(values[last_start - d : first_end]), piece_knots


def far_trim(
    values: np.ndarray, knots: np.ndarray, degree: int, start: Any, end: Any, spans: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    """The piece over [start, end] when at least d spans lie between: the de Boor triangles at start and at end.

    ``spans`` are k(start) (right-continuous) and k(end) (left-continuous).
    Stage r of de Boor-Ramshaw at a on span k(a) holds F[a^r, t_(j+1) .. t_(j+d-r)];
    its last entry (j = k(a)) is the piece's control point d - r, so the r
    stages give the first d points; at b on span k(b) each stage's first
    entry gives the last d; the points between are the curve's own, bit for
    bit. a and b lie in their spans, so every step is a convex combination:
    O(d^2) work plus a copy, however many spans lie between.

    >>> values, knots = _example()
    >>> piece, piece_knots = far_trim(values, knots, 2, 0.0, 1.0, (2, 3))
    >>> piece[:, 0].tolist(), piece_knots.tolist()
    ([0.0, 1.0, 3.0, 4.0], [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
    """
    d = degree
    first_span, last_span = spans
    stage, local_knots = local_values(values, knots, np.array(spans, dtype=np.intp), d)
    parameters = np.array([start, end], dtype=knots.dtype)
    heads, tails = [], []
    for r in range(1, d + 1):  # both triangles at once: row 0 at a on k(a), row 1 at b on k(b)
        stage = ramshaw_stage(stage, local_knots, r, parameters, d)
        heads.append(stage[0, -1])
        tails.append(stage[1, 0])
    piece = np.concatenate([np.stack(heads[::-1]), values[first_span : last_span - d + 1], np.stack(tails)])
    inner = knots[first_span + 1 : last_span + 1]
    piece_knots = np.concatenate([np.array([start] * (d + 1), dtype=knots.dtype), inner, np.array([end] * (d + 1), dtype=knots.dtype)])
    return piece, piece_knots


@functools.lru_cache(maxsize=64)
def _triangle_plan(degree: int, dim: int) -> tuple[tuple[Any, ...], ...]:
    """For :func:`far_trim_ends`: per stage, getters of the knots, the entry count per end, and getters of the inputs.

    Stage r holds, flat, end 0's entries i = 0 .. d - r (each ``dim`` floats)
    then end 1's; entry i combines entries i and i + 1 of stage r - 1 with the
    knots t_j (local index r - 1 + i) and t_(j+d+1-r) (local index d + i), as
    :func:`ramshaw_stage` does. ``expand`` repeats each entry's ratio for its coordinates.
    """
    stages = []
    for r in range(1, degree + 1):
        before, count = degree + 2 - r, degree + 1 - r
        lefts, rights, expand, ps, qs = [], [], [], [], []
        for end in range(2):
            for i in range(count):
                lefts.append(end * 2 * degree + r - 1 + i)
                rights.append(end * 2 * degree + degree + i)
                for j in range(dim):
                    expand.append(end * count + i)
                    ps.append((end * before + i) * dim + j)
                    qs.append((end * before + i + 1) * dim + j)
        getters = (operator.itemgetter(*indices) for indices in (lefts, rights, expand, ps, qs))
        left, right, spread, first, second = getters
        stages.append((left, right, count, spread, first, second))
    return tuple(stages)


def _cubic_ends_3d(
    p: Sequence[float], q: Sequence[float], k: Sequence[float], m: Sequence[float], start: float, end: float
) -> tuple[float, ...]:
    """:func:`far_trim_ends` for degree 3 in 3-d, every coordinate unrolled (the same operations in the same order).

    ``p``, ``q``: the 12 coordinates of P_(k(a)-3) .. P_(k(a)) and of
    P_(k(b)-3) .. P_(k(b)); ``k``, ``m``: the 6 knots around k(a) and k(b).
    Entry i of stage r at each end is ``b_ri * x + a_ri * y`` with the ratios of
    :func:`ramshaw_stage` (``b_ri = (right - u) / width``, ``a_ri = (u - left) / width``).
    """
    k0, k1, k2, k3, k4, k5 = k
    u = start
    width = k3 - k0
    b10, a10 = (k3 - u) / width, (u - k0) / width
    width = k4 - k1
    b11, a11 = (k4 - u) / width, (u - k1) / width
    width = k5 - k2
    b12, a12 = (k5 - u) / width, (u - k2) / width
    width = k3 - k1
    b20, a20 = (k3 - u) / width, (u - k1) / width
    width = k4 - k2
    b21, a21 = (k4 - u) / width, (u - k2) / width
    width = k3 - k2
    b30, a30 = (k3 - u) / width, (u - k2) / width
    x0, y0, z0, x1, y1, z1, x2, y2, z2, x3, y3, z3 = p
    x11, y11, z11 = b11 * x1 + a11 * x2, b11 * y1 + a11 * y2, b11 * z1 + a11 * z2
    x12, y12, z12 = b12 * x2 + a12 * x3, b12 * y2 + a12 * y3, b12 * z2 + a12 * z3
    x20 = b20 * (b10 * x0 + a10 * x1) + a20 * x11
    y20 = b20 * (b10 * y0 + a10 * y1) + a20 * y11
    z20 = b20 * (b10 * z0 + a10 * z1) + a20 * z11
    x21, y21, z21 = b21 * x11 + a21 * x12, b21 * y11 + a21 * y12, b21 * z11 + a21 * z12
    head = (b30 * x20 + a30 * x21, b30 * y20 + a30 * y21, b30 * z20 + a30 * z21, x21, y21, z21, x12, y12, z12)
    k0, k1, k2, k3, k4, k5 = m
    u = end
    width = k3 - k0
    b10, a10 = (k3 - u) / width, (u - k0) / width
    width = k4 - k1
    b11, a11 = (k4 - u) / width, (u - k1) / width
    width = k5 - k2
    b12, a12 = (k5 - u) / width, (u - k2) / width
    width = k3 - k1
    b20, a20 = (k3 - u) / width, (u - k1) / width
    width = k4 - k2
    b21, a21 = (k4 - u) / width, (u - k2) / width
    width = k3 - k2
    b30, a30 = (k3 - u) / width, (u - k2) / width
    x0, y0, z0, x1, y1, z1, x2, y2, z2, x3, y3, z3 = q
    x10, y10, z10 = b10 * x0 + a10 * x1, b10 * y0 + a10 * y1, b10 * z0 + a10 * z1
    x11, y11, z11 = b11 * x1 + a11 * x2, b11 * y1 + a11 * y2, b11 * z1 + a11 * z2
    x20, y20, z20 = b20 * x10 + a20 * x11, b20 * y10 + a20 * y11, b20 * z10 + a20 * z11
    x21 = b21 * x11 + a21 * (b12 * x2 + a12 * x3)
    y21 = b21 * y11 + a21 * (b12 * y2 + a12 * y3)
    z21 = b21 * z11 + a21 * (b12 * z2 + a12 * z3)
    return head + (x10, y10, z10, x20, y20, z20, b30 * x20 + a30 * x21, b30 * y20 + a30 * y21, b30 * z20 + a30 * z21)


def far_trim_ends(points: Sequence[float], knots: Sequence[float], start: float, end: float, degree: int, dim: int) -> list[float]:
    """The 2d new control points of :func:`far_trim` in plain float64 arithmetic: the d first, then the d last, flat.

    ``points`` are, flat, P_(k(a)-d) .. P_(k(a)) then P_(k(b)-d) .. P_(k(b));
    ``knots`` the 2d knots t_(k(a)-d+1) .. t_(k(a)+d) then those around k(b).
    Each entry is computed with the operations of :func:`ramshaw_stage`, in
    its order (``width = right - left``, ``beta = (right - u) / width``,
    ``alpha = (u - left) / width``, ``beta * p + alpha * q``) on Python
    floats, which are IEEE float64 with the same rounding: the results are bit
    for bit those of :func:`far_trim`, without a numpy call (one list
    comprehension per stage for both ends and every coordinate; degree 3 in
    3-d is unrolled in :func:`far_trim_kernel`). Overflow gives inf silently (Python floats do not warn); the
    caller checks the result.

    >>> far_trim_ends([0.0, 1.0, 3.0, 1.0, 3.0, 4.0], [0.0, 0.0, 0.5, 1.0, 0.0, 0.5, 1.0, 1.0], 0.25, 0.75, 2, 1)
    [1.0, 1.5, 2.5, 3.0]
    """
    stage: Sequence[float] = points
    stages = []
    for lefts, rights, half, spread, ps, qs in _triangle_plan(degree, dim):
        us = (start,) * half + (end,) * half
        betas, alphas = [], []
        for left, right, u in zip(lefts(knots), rights(knots), us, strict=True):
            width = right - left
            betas.append((right - u) / width)
            alphas.append((u - left) / width)
        stage = [beta * p + alpha * q for beta, alpha, p, q in zip(spread(betas), spread(alphas), ps(stage), qs(stage), strict=True)]
        stages.append(stage)
    head: list[float] = []
    tail: list[float] = []
    for q in range(degree):  # piece point q: stage d - q's last entry at a; point d + q from the end: stage q + 1's first at b
        at_start, at_end = stages[degree - q - 1], stages[q]
        edge = (q + 1) * dim  # end 0's part of stage d - q has q + 1 entries
        head.extend(at_start[edge - dim : edge])
        middle = len(at_end) // 2
        tail.extend(at_end[middle : middle + dim])
    return head + tail


FarTrimKernel = Callable[[Sequence[float], Sequence[float], Sequence[float], Sequence[float], float, float], Sequence[float]]
"""``kernel(p, q, k, m, start, end)``: :func:`far_trim_ends` with the points and knots of each end given apart."""


@functools.lru_cache(maxsize=64)
def far_trim_kernel(degree: int, dim: int) -> FarTrimKernel:
    """The fastest plain-float form of :func:`far_trim_ends` for a degree and dimension (the same bits in every form).

    Degree 3 in 3-d is unrolled coordinate by coordinate; any other takes
    :func:`far_trim_ends` on the two ends' values joined.

    >>> kernel = far_trim_kernel(2, 1)
    >>> list(kernel([0.0, 1.0, 3.0], [1.0, 3.0, 4.0], [0.0, 0.0, 0.5, 1.0], [0.0, 0.5, 1.0, 1.0], 0.25, 0.75))
    [1.0, 1.5, 2.5, 3.0]
    """
    if degree == 3 and dim == 3:
        return _cubic_ends_3d

    def kernel(p: Sequence[float], q: Sequence[float], k: Sequence[float], m: Sequence[float], start: float, end: float) -> Sequence[float]:
        return far_trim_ends(tuple(p) + tuple(q), tuple(k) + tuple(m), start, end, degree, dim)

    return kernel


def elevate_once(values: np.ndarray, knots: np.ndarray, degree: int, table: SpanTable) -> tuple[np.ndarray, np.ndarray]:
    """The values and knots of the same clamped curve with degree d + 1.

    The elevated blossom is G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_q F[u without u_q];
    the new control points are G at consecutive knots of the vector in which
    every distinct knot's multiplicity grows by one. Meant for exact
    arithmetic (the blossoms extrapolate across spans; see the module docstring).

    >>> values, knots = _example(exact=True)
    >>> new_values, new_knots = elevate_once(values, knots, 2, ((2, 3), knots[[2, 3]]))
    >>> [str(x) for x in new_values[:, 0]]
    ['0', '2/3', '4/3', '8/3', '10/3', '4']
    >>> [str(k) for k in new_knots]
    ['0', '0', '0', '0', '1/2', '1/2', '1', '1', '1', '1']
    """
    d = degree
    starts, lengths = knot_runs(knots)
    new_knots = np.repeat(knots[starts], lengths + 1)
    count = new_knots.shape[0] - (d + 1) - 1
    spans = refinement_spans(table, new_knots, d + 1)
    rows = np.arange(count)[:, None] + np.arange(1, d + 2)[None, :]
    arguments = new_knots[rows]  # (count, d + 1)
    total = span_blossoms(values, knots, d, spans, [arguments[:, r] for r in range(1, d + 1)])
    for q in range(1, d + 1):
        kept = [arguments[:, r] for r in range(d + 1) if r != q]
        total = total + span_blossoms(values, knots, d, spans, kept)
    return total / (Fraction(d + 1) if knots.dtype == object else float(d + 1)), new_knots


def bezier_extraction(values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray) -> np.ndarray:
    """The Bezier control points (m, d + 1, c) of every given span: F_k[t_k^(d-i), t_(k+1)^i].

    Vectorised over the spans: the de Boor-Ramshaw stages at every span's
    left knot, then the remaining stages at its right knot (the
    reparametrization property on the span). Joins are computed on both sides
    here; the class uses each once.

    >>> values, knots = _example()
    >>> bezier_extraction(values, knots, 2, np.array([2, 3]))[:, :, 0]
    array([[0., 1., 2.],
           [2., 3., 4.]])
    """
    d = degree
    points, local_knots = local_values(values, knots, spans, d)
    starts, ends = knots[spans], knots[spans + 1]
    stages = [points]
    for r in range(1, d + 1):
        stages.append(ramshaw_stage(stages[-1], local_knots, r, starts, d))
    rows = []
    for i in range(d + 1):
        current = stages[d - i]
        for r in range(d - i + 1, d + 1):
            current = ramshaw_stage(current, local_knots, r, ends, d)
        rows.append(current[:, 0])
    return np.stack(rows, axis=1)
