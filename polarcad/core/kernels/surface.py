"""Tensor-product kernels: a surface grid run through the curve kernels one direction at a time.

A grid is a ``(r, s, c)`` array of (homogeneous) control points, the u index
first. Seen as one curve in u it is the ``(r, s * c)`` array whose "points"
are whole rows (:func:`u_view`); in v the ``(s, r * c)`` array of the columns
(:func:`v_view`). Every operation here is a curve kernel of
:mod:`polarcad.core.kernels.nli`, :mod:`~polarcad.core.kernels.batch` or
:mod:`~polarcad.core.kernels.derivatives` on one view, then on the other: the
same nested linear interpolation, so exact on Fractions (object arrays) and,
in float64, every term of the exact expansion carries the relative error of
an NLI of m + n stages. No input checks (see :mod:`polarcad.core.kernels`).

Accuracy (float64, eps = 2**-52)
--------------------------------
A blossom F[u_1 .. u_m ; v_1 .. v_n] (and so a point, a patch control point,
an iso-curve control point) is m stages of NLI in u on the rows, then n in v:
each stage rounds every term of the exact expansion three times relative, so
``|computed - exact| <= 4 (m + n) eps S`` with S the same double NLI run on
|P| with weights |1 - u_k|, |u_k|, |1 - v_l|, |v_l| (:func:`absolute_blossom`,
:func:`patch_error_scale`); S = sum_ij |B_i(u)| |B_j(v)| |P_ij| for a point.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from math import comb
from typing import Any

import numpy as np

from polarcad.core.kernels import batch, nli
from polarcad.core.kernels.derivatives import bezier_error_scales, hodograph_points

__all__ = [
    "absolute_blossom",
    "blossom",
    "derivative_table",
    "derivative_error_scales",
    "evaluate",
    "evaluate_error_scale",
    "own_indices",
    "patch",
    "patch_error_scale",
    "patches",
    "project_mixed",
    "projected_mixed_scales",
    "u_view",
    "v_view",
    "from_u_view",
    "from_v_view",
]


def u_view(grid: np.ndarray) -> np.ndarray:
    """The grid as one curve in u: ``(r, s, c)`` -> ``(r, s * c)`` (row i: the points P_i0 .. P_i(s-1)).

    >>> u_view(np.arange(8.0).reshape(2, 2, 2)).tolist()
    [[0.0, 1.0, 2.0, 3.0], [4.0, 5.0, 6.0, 7.0]]
    """
    return grid.reshape(grid.shape[0], -1)


def v_view(grid: np.ndarray) -> np.ndarray:
    """The grid as one curve in v: ``(r, s, c)`` -> ``(s, r * c)`` (row j: the points P_0j .. P_(r-1)j).

    >>> v_view(np.arange(8.0).reshape(2, 2, 2)).tolist()
    [[0.0, 1.0, 4.0, 5.0], [2.0, 3.0, 6.0, 7.0]]
    """
    return np.ascontiguousarray(grid.transpose(1, 0, 2)).reshape(grid.shape[1], -1)


def from_u_view(values: np.ndarray, columns: int) -> np.ndarray:
    """The inverse of :func:`u_view`: ``(k, columns * c)`` -> ``(k, columns, c)``.

    >>> from_u_view(np.arange(4.0).reshape(1, 4), 2).shape
    (1, 2, 2)
    """
    return values.reshape(values.shape[0], columns, -1)


def from_v_view(values: np.ndarray, rows: int) -> np.ndarray:
    """The inverse of :func:`v_view`: ``(l, rows * c)`` -> ``(rows, l, c)``.

    >>> grid = np.arange(12.0).reshape(2, 3, 2)
    >>> bool(np.array_equal(from_v_view(v_view(grid), 2), grid))
    True
    """
    return np.ascontiguousarray(values.reshape(values.shape[0], rows, -1).transpose(1, 0, 2))


def blossom(grid: np.ndarray, us: Sequence[Any], vs: Sequence[Any]) -> np.ndarray:
    """F[us ; vs] ``(c,)``: the u-curve's blossom at ``us`` (a row of points), then that row's blossom at ``vs``.

    >>> blossom(np.array([[[0.0], [1.0]], [[2.0], [4.0]]]), [0.5], [0.5])
    array([1.75])
    """
    row = nli.blossom_kernel(u_view(grid), us).reshape(grid.shape[1], -1)
    return nli.blossom_kernel(row, vs)


def absolute_blossom(grid: np.ndarray, us: Sequence[Any], vs: Sequence[Any]) -> np.ndarray:
    """The error scale S of :func:`blossom`: the same NLI on |P| with weights |1 - u|, |u| (float64, ``(c,)``).

    >>> absolute_blossom(np.array([[[1.0], [-1.0]]]), [], [2.0])
    array([3.])
    """
    current = np.abs(np.asarray(u_view(grid), dtype=np.float64))
    for u in us:
        current = abs(1 - float(u)) * current[:-1] + abs(float(u)) * current[1:]
    current = current[0].reshape(grid.shape[1], -1)
    for v in vs:
        current = abs(1 - float(v)) * current[:-1] + abs(float(v)) * current[1:]
    return np.asarray(current[0])


def own_indices(a: Any, b: Any, degree: int) -> list[tuple[int, int]]:
    """The pairs (patch index i, own index k) where F[a^(d-i) b^i] is exactly the control point P_k.

    That is where the multiset {a^(d-i), b^i} is {0^(d-k), 1^k}: every i when
    a and b are both 0 or 1, else only an end whose parameter is 0 or 1.

    >>> own_indices(1, 0, 2), own_indices(0, 0.5, 2), own_indices(0.25, 0.5, 2)
    ([(0, 2), (1, 1), (2, 0)], [(0, 0)], [])
    """
    if degree == 0:
        return [(0, 0)]
    a_end, b_end = a in (0, 1), b in (0, 1)
    if a_end and b_end:
        return [(i, (degree - i) * int(a == 1) + i * int(b == 1)) for i in range(degree + 1)]
    if a_end:
        return [(0, degree * int(a == 1))]
    if b_end:
        return [(degree, degree * int(b == 1))]
    return []


def _keep_own(stage: np.ndarray, source: np.ndarray, a: Any, b: Any) -> np.ndarray:
    """``stage`` (a segment of the curve ``source`` on [a, b], axis 0) with its rows that are rows of ``source`` copied, in place."""
    own = own_indices(a, b, source.shape[0] - 1)
    if own:
        targets, sources = zip(*own, strict=True)
        stage[list(targets)] = source[list(sources)]
    return stage


_WAVEFRONT_SIZE = 1 << 20
"""The most floats one step of :func:`_segments_float` holds (the batch of intervals is cut into chunks below it)."""


def _float_path(grid: np.ndarray, *parameters: Any) -> bool:
    """True when :func:`_segments_float` gives :func:`nli.segment_kernel`'s bits: float64 values, Python float parameters."""
    return grid.dtype == np.float64 and grid.shape[0] > 1 and all(type(t) is float for t in parameters)


def _segments_float(values: np.ndarray, starts: Sequence[float], ends: Sequence[float]) -> np.ndarray:
    """:func:`nli.segment_kernel` of ``values[k]`` on [starts[k], ends[k]] for every k: ``(K, d + 1, w)`` float64 -> the same shape.

    Every Q_i = F[a^(d-i) b^i] takes d stages of ``_lerp``, d - i at a and then
    i at b, so all d + 1 of them (of every k) advance together, one stage per
    step: after t steps the state holds the a-stages T_t (one per curve) and
    the t b-chains started from T_0 .. T_(t-1), each with d + 1 - t rows
    (chain-major: entry c K + k is chain c of curve k); a step lerps T_t at a
    and at b (starting a chain) and every chain at b. Each entry is computed
    by exactly the operations of the segment kernel (``(1 - u) x + u y``, or x
    where x and y have the same bits), so the result is its result bit for
    bit, in d numpy passes instead of d (d + 3) / 2 calls of ``_lerp`` per curve.
    (One difference, NaN only: two NaNs with the same bits keep x where
    ``_lerp``'s comparison computes the formula; either way the entry is NaN
    and the classes refuse it as an overflow.)
    """
    count, d = values.shape[0], values.shape[1] - 1
    us = np.empty((d + 1, count))
    us[0], us[1:] = starts, ends
    us = us.reshape(-1, 1, 1)
    complements = 1 - us
    state = values
    for t in range(1, d + 1):
        entries = np.concatenate((state[:count], state))
        x = entries[:, :-1]
        mixed = complements[: (t + 1) * count] * x
        mixed += us[: (t + 1) * count] * entries[:, 1:]
        bits = entries.view(np.int64)
        np.copyto(mixed, x, where=bits[:, :-1] == bits[:, 1:])
        state = mixed
    return state[:, 0].reshape(d + 1, count, -1).transpose(1, 0, 2)


def _segment_chunks(values: np.ndarray, starts: Sequence[float], ends: Sequence[float]) -> np.ndarray:
    """:func:`_segments_float` over chunks of the batch whose wavefront stays below :data:`_WAVEFRONT_SIZE` floats."""
    step = max(1, _WAVEFRONT_SIZE // max(values[0].size * values.shape[1], 1))
    if values.shape[0] <= step:
        return _segments_float(values, starts, ends)
    parts = [_segments_float(values[k : k + step], starts[k : k + step], ends[k : k + step]) for k in range(0, values.shape[0], step)]
    return np.concatenate(parts)


def patch(grid: np.ndarray, a: Any, b: Any, c: Any, d: Any) -> np.ndarray:
    """The control grid Q_ij = F[a^(m-i) b^i ; c^(n-j) d^j] of the patch on [a, b] x [c, d], ``(r, s, c)``.

    The segment kernel in u on the rows, then in v on the columns of the
    result. Where a row of the u stage, or a column of the v stage, has exactly
    the polar arguments of a row (column) of its input (:func:`own_indices`),
    it is that row, bit for bit (the NLI at 0 or 1 can lose the sign of a zero).
    Float64 grids with float parameters run every stage of a direction in one
    numpy pass per stage (:func:`_segments_float`, the same bits).

    >>> patch(np.array([[[0.0], [1.0]], [[2.0], [4.0]]]), 0.0, 0.5, 1.0, 0.0)[:, :, 0].tolist()
    [[1.0, 0.0], [2.5, 1.0]]
    """
    rows, columns = grid.shape[:2]
    if _float_path(grid, a, b, c, d) and columns > 1:
        source = u_view(grid)
        u_grid = _keep_own(_segments_float(source[None], [a], [b])[0], source, a, b)
        across = v_view(from_u_view(u_grid, columns))
        return from_v_view(_keep_own(_segments_float(across[None], [c], [d])[0], across, c, d), rows)
    u_grid = from_u_view(_keep_own(nli.segment_kernel(u_view(grid), a, b), u_view(grid), a, b), columns)
    return from_v_view(_keep_own(nli.segment_kernel(v_view(u_grid), c, d), v_view(u_grid), c, d), rows)


def patches(grid: np.ndarray, u_breaks: Sequence[Any], v_breaks: Sequence[Any]) -> list[list[np.ndarray]]:
    """The grids of the patches [u_i, u_(i+1)] x [v_j, v_(j+1)], ``[i][j]``: joins computed once, bitwise equal.

    :func:`~polarcad.core.kernels.nli.split_kernel` in u, then in v on every
    u piece; each cell is bit for bit :func:`patch` of its rectangle (the
    split kernel's pieces are the segment kernel's, with the same rows kept).

    >>> cells = patches(np.array([[[0.0], [1.0]], [[2.0], [4.0]]]), [0.0, 0.5, 1.0], [0.0, 1.0])
    >>> [cell[0][:, :, 0].tolist() for cell in cells]
    [[[0.0, 1.0], [1.0, 2.5]], [[1.0, 2.5], [2.0, 4.0]]]
    """
    rows, columns = grid.shape[:2]
    if _float_path(grid, *u_breaks, *v_breaks) and columns > 1:
        return _patches_float(grid, u_breaks, v_breaks)
    out = []
    for i, piece in enumerate(nli.split_kernel(u_view(grid), u_breaks)):
        u_grid = from_u_view(_keep_own(piece, u_view(grid), u_breaks[i], u_breaks[i + 1]), columns)
        cells = nli.split_kernel(v_view(u_grid), v_breaks)
        out.append([from_v_view(_keep_own(cell, v_view(u_grid), v_breaks[j], v_breaks[j + 1]), rows) for j, cell in enumerate(cells)])
    return out


def _patches_float(grid: np.ndarray, u_breaks: Sequence[float], v_breaks: Sequence[float]) -> list[list[np.ndarray]]:
    """:func:`patches` of a float64 grid: every u piece in one :func:`_segments_float` run, then every cell in one.

    The split kernel's pieces are the segment kernel's with the ends replaced
    by de Casteljau values at the breaks, which are the same operations as the
    segment's own first and last rows (the a-chain, and the b-chain from the
    polygon), so the same bits; the rows at 0 or 1 are the polygon's own
    (:func:`_keep_own`), as there.
    """
    rows, columns = grid.shape[:2]
    source, count_u, count_v = u_view(grid), len(u_breaks) - 1, len(v_breaks) - 1
    pieces = _segment_chunks(np.broadcast_to(source, (count_u, *source.shape)), u_breaks[:-1], u_breaks[1:])
    across = np.stack([v_view(from_u_view(_keep_own(pieces[i], source, u_breaks[i], u_breaks[i + 1]), columns)) for i in range(count_u)])
    cells = _segment_chunks(np.repeat(across, count_v, axis=0), list(v_breaks[:-1]) * count_u, list(v_breaks[1:]) * count_u)
    return [
        [from_v_view(_keep_own(cells[i * count_v + j], across[i], v_breaks[j], v_breaks[j + 1]), rows) for j in range(count_v)]
        for i in range(count_u)
    ]


def patch_error_scale(grid: np.ndarray, a: float, b: float, c: float, d: float) -> np.ndarray:
    """S_ij of the patch bound ``|Q_ij - exact| <= 4 (m + n) eps S_ij``: :func:`~polarcad.core.kernels.nli.error_scale` in u, then in v.

    >>> patch_error_scale(np.array([[[1.0], [-1.0]], [[1.0], [1.0]]]), 0.0, 1.0, 2.0, 0.0)[:, :, 0].tolist()
    [[3.0, 1.0], [3.0, 1.0]]
    """
    rows, columns = grid.shape[:2]
    u_stage = nli.error_scale(np.abs(np.asarray(u_view(grid), dtype=np.float64)), float(a), float(b))
    v_stage = nli.error_scale(v_view(from_u_view(u_stage, columns)), float(c), float(d))
    return from_v_view(v_stage, rows)


def _constant_columns(grid: np.ndarray, out: np.ndarray) -> np.ndarray:
    """``out`` ``(N, c)`` with every coordinate that is constant over the grid set to that constant, bit for bit."""
    flat = grid.reshape(-1, grid.shape[2])
    same = (flat == flat[0]).all(axis=0) & (np.signbit(flat) == np.signbit(flat[0])).all(axis=0)
    if same.any():
        out[:, same] = flat[0, same]
    return out


def evaluate(grid: np.ndarray, us: np.ndarray, vs: np.ndarray) -> np.ndarray:
    """S(u_k, v_k) for paired parameters ``(N,)``, ``(N,)`` -> ``(N, c)``, vectorised.

    The u stage is :func:`polarcad.core.kernels.batch.evaluate` of the u-curve
    at every u_k (one matrix product: row k holds the v-curve at u_k); the v
    stage weights each row's points by the Bernstein basis at v_k (the batch
    evaluation of the identity, so the same basis arithmetic) and sums. Bound
    ``|computed - exact| <= 4 (m + n) eps S``, S = sum_ij |B_i(u)| |B_j(v)| |P_ij|
    (:func:`evaluate_error_scale`): batch's analysis gives gamma_(3m+3) for the
    u stage (exact when m = 0), the basis 2n + 2 roundings per term, the product
    and the sum n + 1 more (exact when n = 0): at most (1.5 (m + n) + 3) eps S
    for m, n >= 1, and 4 (m + n) eps S for every m + n >= 1. A coordinate
    constant over the grid comes back as that constant, bit for bit.

    >>> evaluate(np.array([[[0.0], [1.0]], [[2.0], [4.0]]]), np.array([0.5, 1.0]), np.array([0.5, 0.0]))[:, 0]
    array([1.75, 2.  ])
    """
    rows, columns, width = grid.shape
    exact = grid.dtype == object or us.dtype == object
    lines = batch.evaluate(u_view(grid), us).reshape(us.shape[0], columns, width)
    identity = np.eye(columns)
    if exact:
        identity = np.vectorize(Fraction, otypes=[object])(np.eye(columns, dtype=int))
    basis = batch.evaluate(identity, vs)
    if exact:
        return np.asarray((basis[:, :, None] * lines).sum(axis=1))
    with np.errstate(over="ignore", invalid="ignore"):
        out = np.einsum("nj,njc->nc", basis, lines)
    return _constant_columns(grid, out)


def evaluate_error_scale(grid: np.ndarray, us: np.ndarray, vs: np.ndarray) -> np.ndarray:
    """S = sum_ij |B_i(u_k)| |B_j(v_k)| |P_ij| per pair, ``(N, c)`` float64: the scale of :func:`evaluate`'s bound.

    >>> evaluate_error_scale(np.array([[[1.0], [-1.0]]]), np.array([0.0]), np.array([2.0]))[:, 0]
    array([3.])
    """
    magnitudes = np.abs(np.asarray(grid, dtype=np.float64))
    u, v = np.asarray(us, dtype=np.float64), np.asarray(vs, dtype=np.float64)
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    basis_u = np.stack([comb(m, i) * np.abs(1 - u) ** (m - i) * np.abs(u) ** i for i in range(m + 1)], axis=1)
    basis_v = np.stack([comb(n, j) * np.abs(1 - v) ** (n - j) * np.abs(v) ** j for j in range(n + 1)], axis=1)
    return np.einsum("ni,nj,ijc->nc", basis_u, basis_v, magnitudes)


def derivative_table(grid: np.ndarray, u: Any, v: Any, du: int, dv: int) -> np.ndarray:
    """H^(i,j)(u, v) = d^(i+j) H / du^i dv^j for i <= du, j <= dv: ``(du + 1, dv + 1, c)``.

    Each is the u hodograph of order i (:func:`~polarcad.core.kernels.derivatives.hodograph_points`
    on the u-curve) evaluated at u by de Casteljau, then the v hodograph of
    order j of that row evaluated at v; orders above a degree are 0. Bound
    ``4 (m + n) eps S_ij`` (:func:`derivative_error_scales`): the differences
    and factor of each direction round i + 1 (j + 1) times, the evaluations
    1.5 (m - i) (1.5 (n - j)) eps relative per term.

    >>> derivative_table(np.array([[[0.0], [1.0]], [[2.0], [4.0]]]), 0.5, 0.5, 1, 1)[:, :, 0].tolist()
    [[1.75, 1.5], [2.5, 1.0]]
    """
    rows, columns, width = grid.shape
    zero = grid.flat[0] * 0
    out = np.full((du + 1, dv + 1, width), zero, dtype=grid.dtype)
    for i in range(min(du, rows - 1) + 1):
        line = nli.evaluate_kernel(hodograph_points(u_view(grid), i), u).reshape(columns, width)
        for j in range(min(dv, columns - 1) + 1):
            out[i, j] = nli.evaluate_kernel(hodograph_points(line, j), v)
    return out


def derivative_error_scales(grid: np.ndarray, u: float, v: float, du: int, dv: int) -> np.ndarray:
    """S_ij of :func:`derivative_table`'s bound, ``(du + 1, dv + 1, c)`` float64.

    S_ij = m!/(m-i)! n!/(n-j)! sum_kl |B^(m-i)_k(u)| |B^(n-j)_l(v)| sum_pq C(i, p) C(j, q) |P_(k+p, l+q)|:
    :func:`~polarcad.core.kernels.derivatives.bezier_error_scales` in u, then in v.

    >>> derivative_error_scales(np.array([[[0.0], [1.0]], [[2.0], [-4.0]]]), 0.5, 0.5, 1, 1)[:, :, 0].tolist()
    [[1.75, 3.5], [3.5, 7.0]]
    """
    columns, width = grid.shape[1], grid.shape[2]
    in_u = bezier_error_scales(u_view(grid), np.array([float(u)]), du)[0]
    out = np.empty((du + 1, dv + 1, width))
    for i in range(du + 1):
        out[i] = bezier_error_scales(in_u[i].reshape(columns, width), np.array([float(v)]), dv)[0]
    return out


def project_mixed(table: np.ndarray) -> np.ndarray:
    """The partial derivatives of S = A / w from those of (A, w): ``(K, L, c + 1)`` -> ``(K, L, c)``.

    Leibniz in two variables: S^(k,l) = (A^(k,l) - sum_((i,j) != (0,0)) C(k,i) C(l,j) w^(i,j) S^(k-i,l-j)) / w,
    in the table's arithmetic (exact for Fractions).

    >>> project_mixed(np.array([[[2.0, 2.0], [1.0, 1.0]]]))[0, :, 0].tolist()   # S = (2 + v) / (2 + v)
    [1.0, 0.0]
    """
    numerators, weights = table[..., :-1], table[..., -1]
    out = np.empty(numerators.shape, dtype=table.dtype)
    for k in range(table.shape[0]):
        for ll in range(table.shape[1]):
            accumulated = numerators[k, ll]
            for i in range(k + 1):
                for j in range(ll + 1):
                    if i or j:
                        accumulated = accumulated - comb(k, i) * comb(ll, j) * weights[i, j] * out[k - i, ll - j]
            out[k, ll] = accumulated / weights[0, 0]
    return out


def projected_mixed_scales(table: np.ndarray, scales: np.ndarray, projected: np.ndarray) -> np.ndarray:
    """R_kl of the rational bound ``4 (m + n + (k + 1)(l + 1)) eps R_kl`` (first order), ``(K, L, c)`` float64.

    R_kl = (S^A_kl + sum_((i,j) != 0) C(k,i) C(l,j) (S^w_ij |S^(k-i,l-j)| + |w^(i,j)| R_(k-i,l-j))) / |w| + |S^(k,l)|:
    the homogeneous errors carried through :func:`project_mixed`, plus its
    roundings (three per term and the division, each below the term's share of R).

    >>> table = np.array([[[1.0, 1.0]]])
    >>> projected_mixed_scales(table, np.abs(table), project_mixed(table))[0, 0].tolist()
    [2.0]
    """
    weights = np.abs(np.asarray(table[..., -1], dtype=np.float64))
    scale_a, scale_w = scales[..., :-1], scales[..., -1]
    magnitudes = np.abs(np.asarray(projected, dtype=np.float64))
    out = np.empty(magnitudes.shape)
    for k in range(magnitudes.shape[0]):
        for ll in range(magnitudes.shape[1]):
            accumulated = scale_a[k, ll].copy()
            for i in range(k + 1):
                for j in range(ll + 1):
                    if i or j:
                        factor = comb(k, i) * comb(ll, j)
                        accumulated += factor * (scale_w[i, j] * magnitudes[k - i, ll - j] + weights[i, j] * out[k - i, ll - j])
            out[k, ll] = accumulated / weights[0, 0] + magnitudes[k, ll]
    return out
