"""Subdivision kernels of curve intersection: boxes of control polygons, halving, flatness, chords, monotone pieces.

A Bezier piece (polynomial, or rational with positive weights) lies in the
convex hull of its (projected) control points, so inside their axis-aligned box.
Two pieces whose boxes are disjoint by more than the round-off of their
control points cannot meet; every other pair is halved (de Casteljau at 1/2)
until both pieces are flat (every control point within ``flat`` of the chord),
and a flat pair gives one candidate: the closest points of the two chords.
The candidates are then polished on the curves themselves (Newton on (s, t),
:mod:`polarcad.core.intersect`).

The kernels work on batches: ``values`` arrays ``(P, d + 1, D)``, one piece per
row, D = dim (polynomial) or dim + 1 (homogeneous points (w P, w) of a rational
piece). float64 only; no input checks (see :mod:`polarcad.core.kernels`).

Round-off (float64)
-------------------
Halving computes ``0.5 * x + 0.5 * y`` (the products are exact), one rounding of
eps/2 relative per stage, d stages per level: after L levels every control
point is within ``L d eps S`` of its exact value (S the largest |P_i| of the
piece's first ancestor), and a projected rational point within
``L (d + 1) eps S w_max / w_min``. The box test widens every box by that (plus
the caller's tolerance), so no pair that meets within the tolerance is ever
discarded.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = [
    "Candidates",
    "boxes_overlap",
    "candidates",
    "chord_parameters",
    "components",
    "deviation",
    "halve",
    "monotone",
    "monotone_pieces",
    "project",
    "separated",
    "sines",
    "solve_step",
]

EPS = float(np.finfo(np.float64).eps)


class Candidates(NamedTuple):
    """Initial guesses of a subdivision: piece indices and parameters on the pieces ([0, 1] each)."""

    index_a: np.ndarray
    u: np.ndarray
    index_b: np.ndarray
    v: np.ndarray
    exhausted: bool


def project(values: np.ndarray, rational: bool) -> np.ndarray:
    """The control points of pieces ``(P, d + 1, D)``: the values, or (w P) / w for homogeneous rows.

    >>> project(np.array([[[2.0, 4.0, 2.0], [3.0, 3.0, 1.0]]]), True).tolist()
    [[[1.0, 2.0], [3.0, 3.0]]]
    """
    if not rational:
        return values
    return values[..., :-1] / values[..., -1:]


def halve(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Both halves of every piece (de Casteljau at 1/2): ``(P, d + 1, D)`` -> two arrays of that shape.

    >>> left, right = halve(np.array([[[0.0], [2.0], [4.0]]]))
    >>> left[0, :, 0].tolist(), right[0, :, 0].tolist()
    ([0.0, 1.0, 2.0], [2.0, 3.0, 4.0])
    """
    degree = values.shape[1] - 1
    left = np.empty_like(values)
    right = np.empty_like(values)
    stage = values
    left[:, 0] = stage[:, 0]
    right[:, degree] = stage[:, degree]
    for k in range(1, degree + 1):
        stage = 0.5 * stage[:, :-1] + 0.5 * stage[:, 1:]
        left[:, k] = stage[:, 0]
        right[:, degree - k] = stage[:, -1]
    return left, right


def deviation(points: np.ndarray) -> np.ndarray:
    """The largest distance of a piece's control points from its chord P_0 P_d, ``(P, d + 1, dim)`` -> ``(P,)``.

    >>> deviation(np.array([[[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]])).tolist()
    [1.0]
    """
    start = points[:, :1]
    chord = points[:, -1:] - start
    offsets = points - start
    length2 = np.sum(chord * chord, axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        along = np.where(length2 > 0, np.sum(offsets * chord, axis=-1) / np.where(length2 > 0, length2, 1.0), 0.0)
    along = np.clip(along, 0.0, 1.0)
    away = offsets - along[..., None] * chord
    return np.sqrt(np.max(np.sum(away * away, axis=-1), axis=1))


def boxes_overlap(points_a: np.ndarray, points_b: np.ndarray, margin: float) -> np.ndarray:
    """True where the boxes of two pieces' control points come within ``margin`` of each other (row by row).

    >>> a = np.array([[[0.0, 0.0], [1.0, 1.0]]])
    >>> boxes_overlap(a, a + 1.5, 0.0).tolist(), boxes_overlap(a, a + 1.5, 0.5).tolist()
    ([False], [True])
    """
    low_a, high_a = points_a.min(axis=1), points_a.max(axis=1)
    low_b, high_b = points_b.min(axis=1), points_b.max(axis=1)
    return np.all((low_a <= high_b + margin) & (low_b <= high_a + margin), axis=1)


def chord_parameters(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (alpha, beta) in [0, 1] of the closest points of segments a0 a1 and b0 b1 (row by row, any dim).

    The segment-segment closest-point construction (clamp one parameter, solve
    the other, clamp again); a degenerate segment (a point) gets 0.

    >>> alpha, beta = chord_parameters(np.array([[0.0, 0.0]]), np.array([[2.0, 2.0]]),
    ...                                np.array([[0.0, 2.0]]), np.array([[2.0, 0.0]]))
    >>> alpha.tolist(), beta.tolist()
    ([0.5], [0.5])
    """
    d1, d2, r = a1 - a0, b1 - b0, a0 - b0
    a = np.sum(d1 * d1, axis=-1)
    e = np.sum(d2 * d2, axis=-1)
    f = np.sum(d2 * r, axis=-1)
    c = np.sum(d1 * r, axis=-1)
    b = np.sum(d1 * d2, axis=-1)
    denominator = a * e - b * b
    safe_a = np.where(a > 0, a, 1.0)
    safe_e = np.where(e > 0, e, 1.0)
    general = np.where(denominator > 0, (b * f - c * e) / np.where(denominator > 0, denominator, 1.0), 0.0)
    alpha = np.where(a > 0, np.clip(general, 0.0, 1.0), 0.0)
    beta = np.where(e > 0, (b * alpha + f) / safe_e, 0.0)
    low, high = beta < 0, beta > 1
    beta = np.clip(beta, 0.0, 1.0)
    redo = (low | high) & (a > 0)
    alpha = np.where(redo, np.clip((beta * b - c) / safe_a, 0.0, 1.0), alpha)
    return alpha, beta


def _diameter(points: np.ndarray) -> np.ndarray:
    return np.sqrt(np.sum((points.max(axis=1) - points.min(axis=1)) ** 2, axis=-1))


def _cone(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit chord and the largest angle of a control polygon edge to it (pi where the chord is 0)."""
    chord = points[:, -1] - points[:, 0]
    length = np.sqrt(np.sum(chord * chord, axis=-1))
    unit = chord / np.where(length > 0, length, 1.0)[:, None]
    edges = np.diff(points, axis=1)
    along = np.einsum("pkd,pd->pk", edges, unit)
    across = np.sqrt(np.maximum(np.sum(edges * edges, axis=-1) - along * along, 0.0))
    angles = np.where(np.sum(edges * edges, axis=-1) > 0, np.arctan2(across, along), 0.0)
    return unit, np.where(length > 0, angles.max(axis=1), np.pi)


def separated(points_a: np.ndarray, points_b: np.ndarray) -> np.ndarray:
    """True for piece pairs that meet at most once: their tangent lines lie in disjoint double cones.

    Every tangent of a piece (polynomial, or rational with positive weights) is
    a positive combination of its control polygon's edges, so lies within the
    largest edge angle alpha of its chord. Two meeting points p, q of both
    pieces would give q - p in both double cones (q - p is an integral of
    tangents); if the chords' lines are more than alpha_a + alpha_b apart, no
    such direction exists.

    >>> a = np.array([[[0.0, 0.0], [1.0, 0.1], [2.0, 0.0]]])
    >>> separated(a, np.array([[[1.0, -1.0], [1.1, 0.0], [1.0, 1.0]]])).tolist(), separated(a, a + 0.01).tolist()
    ([True], [False])
    """
    unit_a, alpha_a = _cone(points_a)
    unit_b, alpha_b = _cone(points_b)
    cosine = np.abs(np.sum(unit_a * unit_b, axis=-1))
    across = np.sqrt(np.maximum(1.0 - cosine * cosine, 0.0))
    between = np.arctan2(across, cosine)  # the angle of the two chord lines, in [0, pi / 2]
    return between > alpha_a + alpha_b


class _Pairs(NamedTuple):
    a: np.ndarray  # (P, d_a + 1, D_a) sub-piece values
    b: np.ndarray
    index_a: np.ndarray  # which input piece
    index_b: np.ndarray
    low_a: np.ndarray  # the sub-piece's interval on its piece
    high_a: np.ndarray
    low_b: np.ndarray
    high_b: np.ndarray


def _take(pairs: _Pairs, rows: np.ndarray) -> _Pairs:
    return _Pairs(*(array[rows] for array in pairs))


def _halve_side(pairs: _Pairs, mask: np.ndarray, side: str) -> _Pairs:
    """Rows not in ``mask`` as they are, then the rows in ``mask`` with their ``side`` piece's left and right halves."""
    keep, cut = _take(pairs, ~mask), _take(pairs, mask)
    left, right = halve(cut.a if side == "a" else cut.b)
    if side == "a":
        middle = 0.5 * cut.low_a + 0.5 * cut.high_a
        first, second = cut._replace(a=left, high_a=middle), cut._replace(a=right, low_a=middle)
    else:
        middle = 0.5 * cut.low_b + 0.5 * cut.high_b
        first, second = cut._replace(b=left, high_b=middle), cut._replace(b=right, low_b=middle)
    return _Pairs(*(np.concatenate(parts) for parts in zip(keep, first, second, strict=True)))


def _split(pairs: _Pairs, split_a: np.ndarray, split_b: np.ndarray) -> _Pairs:
    """Halve the A piece of the rows in ``split_a`` and the B piece of those in ``split_b`` (1, 2 or 4 children)."""
    pairs = _halve_side(pairs, split_a, "a")
    split_b = np.concatenate([split_b[~split_a], split_b[split_a], split_b[split_a]])
    return _halve_side(pairs, split_b, "b")


def candidates(
    values_a: np.ndarray,
    values_b: np.ndarray,
    start: tuple[np.ndarray, np.ndarray],
    rational: tuple[bool, bool],
    margin: float,
    growth: float,
    flat: float,
    resolution: float = 0.0,
    max_depth: int = 48,
    max_pairs: int = 1 << 16,
) -> Candidates:
    """Subdivide the piece pairs ``start = (indices into values_a, indices into values_b)`` to candidates.

    Each level discards the pairs whose boxes are farther apart than
    ``margin + level * growth``, turns the pairs whose pieces are both within
    ``flat`` of their chords and either meet at most once (:func:`separated`)
    or are both within ``resolution`` across into candidates (the chords'
    closest points), and halves the other pieces. Work is bounded: at ``max_depth`` levels, or when
    more than ``max_pairs`` pairs survive a level, every surviving pair becomes a
    candidate and ``exhausted`` is True.

    >>> line = np.array([[[0.0, 0.0], [1.0, 1.0]]])
    >>> other = np.array([[[0.0, 1.0], [1.0, 0.0]]])
    >>> found = candidates(line, other, (np.array([0]), np.array([0])), (False, False), 0.0, 0.0, 1e-9)
    >>> found.u.tolist(), found.v.tolist(), found.exhausted
    ([0.5], [0.5], False)
    """
    index_a, index_b = start
    zeros, ones = np.zeros(len(index_a)), np.ones(len(index_a))
    pairs = _Pairs(values_a[index_a], values_b[index_b], index_a, index_b, zeros, ones, zeros.copy(), ones.copy())
    found: list[tuple[np.ndarray, ...]] = []
    exhausted = False
    for level in range(max_depth + 1):
        points_a, points_b = project(pairs.a, rational[0]), project(pairs.b, rational[1])
        near = boxes_overlap(points_a, points_b, margin + level * growth)
        pairs, points_a, points_b = _take(pairs, near), points_a[near], points_b[near]
        if not len(pairs.index_a):
            break
        flat_a, flat_b = deviation(points_a) <= flat, deviation(points_b) <= flat
        last = level == max_depth or len(pairs.index_a) > max_pairs
        leaf = flat_a & flat_b
        if np.any(leaf):
            small = (_diameter(points_a[leaf]) <= resolution) & (_diameter(points_b[leaf]) <= resolution)
            leaf[leaf] = small | separated(points_a[leaf], points_b[leaf])
        leaf |= last
        if np.any(leaf):
            alpha, beta = chord_parameters(points_a[leaf, 0], points_a[leaf, -1], points_b[leaf, 0], points_b[leaf, -1])
            done = _take(pairs, leaf)
            u = done.low_a + alpha * (done.high_a - done.low_a)
            v = done.low_b + beta * (done.high_b - done.low_b)
            found.append((done.index_a, u, done.index_b, v))
        if last:
            exhausted = True
            break
        rest = ~leaf  # flat pieces of pairs that may meet twice are halved too, down to the resolution
        split_a = ~flat_a[rest] | (_diameter(points_a[rest]) > resolution)
        split_b = ~flat_b[rest] | (_diameter(points_b[rest]) > resolution)
        pairs = _split(_take(pairs, rest), split_a, split_b)
    if not found:
        empty_int, empty = np.zeros(0, dtype=np.intp), np.zeros(0)
        return Candidates(empty_int, empty, empty_int.copy(), empty.copy(), exhausted)
    ia, u, ib, v = (np.concatenate(parts) for parts in zip(*found, strict=True))
    return Candidates(ia, u, ib, v, exhausted)


def monotone(points: np.ndarray) -> np.ndarray:
    """True for pieces that cannot cross themselves: some direction has every control polygon edge ahead of it.

    If every edge e_i has e_i . v >= 0 (not all 0) for one direction v, each
    hyperplane perpendicular to v meets the control polygon at most once, so
    (variation diminishing, polynomial or rational with positive weights) it
    meets the curve at most once: v . C(u) is strictly monotone and C is
    injective. The directions tried are the chord and the sum of the unit
    edges.

    >>> wave = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]]
    >>> loop = [[2.25, -1.875], [-0.75, 3.875], [-0.75, -3.875], [2.25, 1.875]]   # crosses itself
    >>> monotone(np.array([wave, loop])).tolist()
    [True, False]
    """
    edges = np.diff(points, axis=1)
    lengths = np.sqrt(np.sum(edges * edges, axis=-1, keepdims=True))
    units = np.where(lengths > 0, edges / np.where(lengths > 0, lengths, 1.0), 0.0)
    result = np.zeros(points.shape[0], dtype=bool)
    for direction in (points[:, -1] - points[:, 0], units.sum(axis=1)):
        dots = np.einsum("pkd,pd->pk", edges, direction)
        result |= np.all(dots >= 0, axis=1) & np.any(dots > 0, axis=1)
    return result


def monotone_pieces(
    values: np.ndarray, rational: bool, small: float = 0.0, max_depth: int = 24, max_pieces: int = 1 << 12
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Split every piece into sub-pieces that cannot cross themselves (:func:`monotone`), in curve order.

    Returns ``(values, index, low, high)``: the sub-pieces, the piece each comes
    from and its interval there, sorted by (index, low). Pieces within
    ``small`` of a point (box diagonal), and those still not monotone after
    ``max_depth`` halvings or once more than ``max_pieces`` are pending (around
    a cusp, where the tangent turns by pi at a point), are kept as they are.

    >>> loop = np.array([[[2.25, -1.875], [-0.75, 3.875], [-0.75, -3.875], [2.25, 1.875]]])
    >>> _, index, low, high = monotone_pieces(loop, False)
    >>> low.tolist(), high.tolist()
    ([0.0, 0.5], [0.5, 1.0])
    """
    count = values.shape[0]
    pending = (values, np.arange(count), np.zeros(count), np.ones(count))
    done: list[tuple[np.ndarray, ...]] = []
    for level in range(max_depth + 1):
        pieces, index, low, high = pending
        points = project(pieces, rational)
        tiny = np.sqrt(np.sum((points.max(axis=1) - points.min(axis=1)) ** 2, axis=1)) <= small
        ok = monotone(points) | tiny | (level == max_depth) | (len(index) > max_pieces)
        done.append((pieces[ok], index[ok], low[ok], high[ok]))
        if np.all(ok):
            break
        cut = ~ok
        left, right = halve(pieces[cut])
        middle = 0.5 * low[cut] + 0.5 * high[cut]
        pending = (
            np.concatenate([left, right]),
            np.concatenate([index[cut], index[cut]]),
            np.concatenate([low[cut], middle]),
            np.concatenate([middle, high[cut]]),
        )
    pieces, index, low, high = (np.concatenate(parts) for parts in zip(*done, strict=True))
    order = np.lexsort((low, index))
    return pieces[order], index[order], low[order], high[order]


def solve_step(g: np.ndarray, h: np.ndarray, damping: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The damped Gauss-Newton step -(H + lambda max(H_00, H_11) I)^-1 g of 2x2 systems; ok False where singular.

    The shift is the same on both diagonal entries, so a parameter whose curve
    has speed 0 there (H_00 = 0) is damped too.

    >>> step, ok = solve_step(np.array([[2.0, 4.0]]), np.array([[[2.0, 0.0], [0.0, 4.0]]]), np.array([0.0]))
    >>> step.tolist(), ok.tolist()
    ([[-1.0, -1.0]], [True])
    """
    shift = damping * np.maximum(h[:, 0, 0], h[:, 1, 1]) + 1e-300
    h00 = h[:, 0, 0] + shift
    h11 = h[:, 1, 1] + shift
    h01 = h[:, 0, 1]
    det = h00 * h11 - h01 * h01
    ok = np.isfinite(det) & (det > 0)
    safe = np.where(ok, det, 1.0)
    step = np.stack([-(h11 * g[:, 0] - h01 * g[:, 1]) / safe, -(h00 * g[:, 1] - h01 * g[:, 0]) / safe], axis=1)
    return np.where(ok[:, None], step, 0.0), ok


def sines(da: np.ndarray, db: np.ndarray) -> np.ndarray:
    """The sine of the angle between the tangents (0 where either is 0): |da - (da . e) e| / |da|, e = db / |db|.

    Accurate for small angles (no 1 - cos^2 cancellation).

    >>> sines(np.array([[1.0, 1.0], [2.0, 0.0]]), np.array([[0.0, 3.0], [0.0, 0.0]])).round(12).tolist()
    [0.707106781187, 0.0]
    """
    norm_a = np.sqrt(np.sum(da * da, axis=1))
    norm_b = np.sqrt(np.sum(db * db, axis=1))
    ok = (norm_a > 0) & (norm_b > 0)
    unit_b = db / np.where(norm_b > 0, norm_b, 1.0)[:, None]
    away = da - np.sum(da * unit_b, axis=1)[:, None] * unit_b
    return np.where(ok, np.sqrt(np.sum(away * away, axis=1)) / np.where(ok, norm_a, 1.0), 0.0)


def components(count: int, first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """Connected components of the graph with ``count`` nodes and edges (first[k], second[k]): a label per node.

    >>> components(5, np.array([0, 3]), np.array([2, 4])).tolist()
    [0, 1, 0, 3, 3]
    """
    labels = np.arange(count)
    while True:
        low = np.minimum(labels[first], labels[second])
        new = labels.copy()
        np.minimum.at(new, first, low)
        np.minimum.at(new, second, low)
        new = new[new]
        if np.array_equal(new, labels):
            return labels
        labels = new
