"""Kernels of the tight box and the closest point: the polynomial equations of each Bezier span, and their candidates.

A span is one Bezier piece on [0, 1] given by its values: the control points
``(d + 1, dim)``, or for a rational piece the homogeneous points
``(d + 1, dim + 1)`` (w_i P_i, w_i), weights positive. Many spans of one degree
stack into ``(S, d + 1, k)``. float64 only (exact curves are searched in float64
by the callers, see :mod:`polarcad.core.locate`); no input checks.

Equations, all in Bernstein form and formed exactly from the control points
(:mod:`polarcad.core.kernels.roots`):

* extremes of coordinate c: polynomial, the hodograph's coordinate
  d (P_(i+1) - P_i) (degree d - 1); rational, the numerator A_c' w - A_c w' of
  (A_c / w)' (degree 2d - 2);
* the closest point to p: (C(t) - p) . C'(t) = 0; polynomial, degree 2d - 1;
  rational, times w^3 > 0: sum_c (A_c - p_c w) (A_c' w - A_c w'), degree 3d - 2.
  Both are A - B p with A (n + 1,) and B (n + 1, dim) fixed per span.

Accuracy: each equation coefficient is a sum of products of control values,
within (n + 2 dim + 8) eps of the same sum over magnitudes (the ``*_abs``
arrays), which the callers pass to the root finder as its noise.
"""

from __future__ import annotations

import numpy as np

from polarcad.core.kernels.roots import EPS, BatchRoots, bernstein_product, bernstein_roots_batch, quotient_derivative_numerator

__all__ = [
    "box", "closest_candidates", "derivative_numerators", "distance_equations", "evaluate_spans", "project", "refine", "span_derivatives",
]


def project(values: np.ndarray, rational: bool) -> np.ndarray:
    """Points from span values (the last axis): the values, or (w P) / w."""
    return values[..., :-1] / values[..., -1:] if rational else values


def evaluate_spans(values: np.ndarray, spans: np.ndarray, u: np.ndarray, rational: bool) -> np.ndarray:
    """C(u_m) on span ``spans[m]`` for every m, by de Casteljau's algorithm (vectorised over m): ``(M, dim)``.

    Within 4 d eps max_i |P_i| of the exact point for u in [0, 1] (the NLI bound
    of :mod:`polarcad.core.kernels.nli`; for a rational span, of the homogeneous
    point, then one division).

    >>> evaluate_spans(np.array([[[0.0], [1.0], [4.0]]]), np.array([0, 0]), np.array([0.5, 1.0]), False)
    array([[1.5],
           [4. ]])
    """
    current = values[spans]
    s, t = (1 - u)[:, None, None], u[:, None, None]
    for _ in range(values.shape[1] - 1):
        current = s * current[:, :-1] + t * current[:, 1:]
    return project(current[:, 0], rational)


def _casteljau(values: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Rows ``(M, m + 1, k)`` at one parameter each: ``(M, k)``."""
    current = values
    s, t = (1 - u)[:, None, None], u[:, None, None]
    for _ in range(values.shape[1] - 1):
        current = s * current[:, :-1] + t * current[:, 1:]
    return current[:, 0]


def span_derivatives(values: np.ndarray, spans: np.ndarray, u: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """C, C' and C'' at ``u`` on the given spans ``(M, dim)`` each (quotient rule on the homogeneous curve when rational).

    >>> c, c1, c2 = span_derivatives(np.array([[[0.0], [0.0], [1.0]]]), np.array([0]), np.array([0.5]), False)
    >>> c.tolist(), c1.tolist(), c2.tolist()
    ([[0.25]], [[1.0]], [[2.0]])
    """
    rows = values[spans]
    d = rows.shape[1] - 1
    first = d * (rows[:, 1:] - rows[:, :-1])
    second = (d - 1) * (first[:, 1:] - first[:, :-1]) if d > 1 else np.zeros_like(first)
    h, h1, h2 = _casteljau(rows, u), _casteljau(first, u), _casteljau(second, u)
    if not rational:
        return h, h1, h2
    w, w1, w2 = h[:, -1:], h1[:, -1:], h2[:, -1:]
    c = h[:, :-1] / w
    c1 = (h1[:, :-1] - c * w1) / w
    return c, c1, (h2[:, :-1] - 2 * c1 * w1 - c * w2) / w


def refine(values: np.ndarray, spans: np.ndarray, u: np.ndarray, rational: bool, targets: np.ndarray, steps: int = 3) -> np.ndarray:
    """Newton on g(u) = (C(u) - p) . C'(u) from the curve itself (not the equation's coefficients), u kept in [0, 1].

    A step is kept only where it brings the point closer; this removes the
    amplification of forming the equation (its coefficients carry |p| |C'|
    sized round-off), so a point on the curve is found to the evaluation bound.
    """
    active = np.ones(u.shape, dtype=bool)
    for _ in range(steps):
        c, c1, c2 = span_derivatives(values, spans, u, rational)
        offset = c - targets
        slope = (c1 * c1).sum(axis=1) + (offset * c2).sum(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(slope > 0, (offset * c1).sum(axis=1) / slope, 0.0)
        trial = np.clip(u - step, 0.0, 1.0)
        # a row whose step is at most 2 ulps has converged and stops (row by row: a result never depends on the batch)
        active &= ~(np.abs(trial - u) <= 2 * np.spacing(np.maximum(np.abs(u), 2.0**-1022)))
        if not active.any():
            break
        before = (offset**2).sum(axis=1)
        after = ((evaluate_spans(values, spans, trial, rational) - targets) ** 2).sum(axis=1)
        u = np.where(active & np.isfinite(trial) & (after <= before), trial, u)
    return u


def derivative_numerators(values: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray]:
    """Per coordinate, the Bernstein coefficients whose roots are the critical points, and their magnitudes.

    ``(m + 1, dim)`` each: the hodograph (m = d - 1) or A' w - A w' (m = 2d - 2).

    >>> derivative_numerators(np.array([[0.0], [1.0], [0.0]]), False)[0][:, 0]
    array([ 2., -2.])
    """
    d = values.shape[0] - 1
    if not rational:
        return d * (values[1:] - values[:-1]), d * (np.abs(values[1:]) + np.abs(values[:-1]))
    points, weights = values[..., :-1], values[..., -1:]
    return quotient_derivative_numerator(points, weights), quotient_derivative_numerator(points, weights, absolute=True)


def distance_equations(values: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, A_abs, B_abs) of spans: (C - p) . C' (times w^3 when rational) = A - B p.

    ``values`` is ``(d + 1, ..., k)`` (the coefficient axis first, spans may
    follow); A is ``(n + 1, ...)``, B ``(n + 1, ..., dim)``. Exact for Fractions.

    >>> a, b, _, _ = distance_equations(np.array([[0.0], [1.0]]), False)   # (t - p) * 1
    >>> a.tolist(), b[:, 0].tolist()
    ([0.0, 1.0], [1.0, 1.0])
    """
    d = values.shape[0] - 1
    magnitudes = np.abs(values)
    if not rational:
        hodograph = d * (values[1:] - values[:-1])
        hodograph_abs = d * (magnitudes[1:] + magnitudes[:-1])
        ones = np.ones((d + 1,) + (1,) * (values.ndim - 1), dtype=values.dtype)  # Fractions stay exact (object ones are int 1)
        a = bernstein_product(values, hodograph).sum(axis=-1)
        a_abs = bernstein_product(magnitudes, hodograph_abs).sum(axis=-1)
        return a, bernstein_product(ones, hodograph), a_abs, bernstein_product(ones, hodograph_abs)
    points, weights = values[..., :-1], values[..., -1:]
    numerator = quotient_derivative_numerator(points, weights)
    numerator_abs = quotient_derivative_numerator(points, weights, absolute=True)
    a = bernstein_product(points, numerator).sum(axis=-1)
    a_abs = bernstein_product(np.abs(points), numerator_abs).sum(axis=-1)
    return a, bernstein_product(weights, numerator), a_abs, bernstein_product(np.abs(weights), numerator_abs)


def _root_parameters(roots: BatchRoots) -> tuple[np.ndarray, np.ndarray]:
    """(owner, u) of every root estimate, plus both enclosure ends of multiple roots (a cluster's extreme may be anywhere in it)."""
    many = roots.multiple
    owner = np.concatenate([roots.owner, roots.owner[many], roots.owner[many]])
    return owner, np.concatenate([roots.ts, roots.lower[many], roots.upper[many]]).astype(np.float64)


def _noise(degree: int, dim: int, magnitudes: np.ndarray) -> np.ndarray:
    """The noise bound of equation rows from their magnitude sums: (n + 2 dim + 8) eps max."""
    return (degree + 2 * dim + 8) * EPS * magnitudes.max(axis=1)


def box(values: np.ndarray, points: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray]:
    """The tight box of S spans ``(S, d + 1, k)`` (``points`` their control points ``(S, d + 1, dim)``).

    From the span ends and the roots of each coordinate's derivative numerator;
    a coordinate of a span whose control points cannot pass the box of the ends
    (convex hull) is not searched. Each face is a computed curve value.

    >>> box(np.array([[[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]]), np.array([[[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]]), False)
    (array([0., 0.]), array([2., 1.]))
    """
    dim = points.shape[2]
    ends = points[:, [0, -1]].reshape(-1, dim)
    lower, upper = ends.min(axis=0), ends.max(axis=0)
    if points.shape[1] < 3:
        return lower, upper
    search = (points.min(axis=1) < lower) | (points.max(axis=1) > upper)
    spans, coordinates = np.nonzero(search)
    if spans.size:
        numerators, magnitudes = derivative_numerators(np.moveaxis(values, 0, 1), rational)
        rows = numerators[:, spans, coordinates].T
        noise = _noise(rows.shape[1] - 1, dim, magnitudes[:, spans, coordinates].T)
        owner, u = _root_parameters(bernstein_roots_batch(rows, noise))
        found = evaluate_spans(values, spans[owner], u, rational)
        if found.shape[0]:
            lower, upper = np.minimum(lower, found.min(axis=0)), np.maximum(upper, found.max(axis=0))
    return lower, upper


def _pairs(points: np.ndarray, inner: np.ndarray, targets: np.ndarray, margin: np.ndarray) -> tuple[np.ndarray, ...]:
    """The (target, span) pairs worth solving, and the span ends near enough to be candidates, for a chunk of targets.

    ``inner`` holds curve points inside the spans (their midpoints): with the
    ends they bound the least distance from above, so a span whose control-point
    box is farther than that (plus ``margin``) cannot hold the answer.
    """
    count = targets.shape[0]
    ends = points[:, [0, -1]]
    end_distance = np.sqrt(((targets[:, None, None, :] - ends[None]) ** 2).sum(axis=-1))
    inner_distance = np.sqrt(((targets[:, None, :] - inner[None]) ** 2).sum(axis=-1)).min(axis=1)
    reach = np.minimum(end_distance.reshape(count, -1).min(axis=1), inner_distance) + margin
    gaps = np.maximum(points.min(axis=1)[None] - targets[:, None], 0) + np.maximum(targets[:, None] - points.max(axis=1)[None], 0)
    target, span = np.nonzero((gaps**2).sum(axis=-1) <= (reach**2)[:, None])
    near_index, near_span, near_end = np.nonzero(end_distance <= reach[:, None, None])
    return target, span, near_index, near_span, near_end, end_distance[near_index, near_span, near_end]


def closest_candidates(
    values: np.ndarray, points: np.ndarray, rational: bool, targets: np.ndarray, margin: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every candidate for the closest point of each target ``(N, dim)``: rows (target, span, u, distance).

    Candidates are the span ends and the roots of (C - p) . C' on every span whose
    control-point box is not farther from p than the nearest span end plus
    ``margin`` (N,) (a span farther away cannot hold the closest point). The
    targets are screened in chunks (the screening arrays are N x S x dim).
    """
    dim = points.shape[2]
    a, b, a_abs, b_abs = distance_equations(np.moveaxis(values, 0, 1), rational)
    chunk = max(1, 2**20 // max(1, points.shape[0] * dim))
    spans = points.shape[0]
    inner = evaluate_spans(values, np.arange(spans), np.full(spans, 0.5), rational)
    parts = [_pairs(points, inner, targets[k : k + chunk], margin[k : k + chunk]) for k in range(0, targets.shape[0], chunk)]
    offsets = range(0, targets.shape[0], chunk)
    target = np.concatenate([part[0] + offset for part, offset in zip(parts, offsets, strict=True)])
    span = np.concatenate([part[1] for part in parts])
    near_index = np.concatenate([part[2] + offset for part, offset in zip(parts, offsets, strict=True)])
    near_span, near_end, near_distance = (np.concatenate([part[k] for part in parts]) for k in (3, 4, 5))
    rows = a[:, span].T - np.einsum("nmd,md->mn", b[:, span], targets[target])
    magnitudes = a_abs[:, span].T + np.einsum("nmd,md->mn", b_abs[:, span], np.abs(targets[target]))
    owner, u = _root_parameters(bernstein_roots_batch(rows, _noise(rows.shape[1] - 1, dim, magnitudes)))
    u = refine(values, span[owner], u, rational, targets[target[owner]])
    found = evaluate_spans(values, span[owner], u, rational)
    distance = np.sqrt(((found - targets[target[owner]]) ** 2).sum(axis=-1))
    return (
        np.concatenate([target[owner], near_index]),
        np.concatenate([span[owner], near_span]),
        np.concatenate([u, near_end.astype(np.float64)]),
        np.concatenate([distance, near_distance]),
    )
