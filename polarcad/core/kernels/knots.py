"""Knot-vector kernels: the validity check, the span table and span lookup.

A degree-d B-spline with n + 1 control points has n + d + 2 knots
t_0 <= .. <= t_(n+d+1); its domain is [t_d, t_(n+1)] and its non-empty spans
are the [t_k, t_(k+1)] with t_k < t_(k+1), d <= k <= n.

:func:`check_knots` is the one function here that raises: it is the knot check
of :class:`polarcad.BSplineCurve`, vectorised (one pass of numpy comparisons,
O(n) for float64 and for Fraction object arrays alike, where a
``list.count`` per distinct knot was quadratic). The rest are kernels without
input checks (see :mod:`polarcad.core.kernels`).
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from polarcad.core._checks import format_number
from polarcad.errors import InvalidCurveError

__all__ = ["check_knots", "knot_runs", "multiplicity", "span_index", "span_indices", "span_table"]


def knot_runs(knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first index and the length of every run of equal knots of a non-decreasing vector.

    >>> knot_runs(np.array([0.0, 0.0, 0.5, 1.0, 1.0, 1.0]))
    (array([0, 2, 3]), array([2, 1, 3]))
    """
    changes = np.flatnonzero(np.asarray(knots[1:] != knots[:-1], dtype=bool)) + 1
    starts = np.concatenate([np.zeros(1, dtype=np.intp), changes])
    lengths = np.diff(np.concatenate([starts, np.array([knots.shape[0]], dtype=np.intp)]))
    return starts, lengths


def check_knots(knots: np.ndarray, count: int) -> None:
    """Raise InvalidCurveError unless ``knots`` (finite, checked) is a valid knot vector for ``count`` points.

    Valid: degree = len(knots) - count - 1 >= 1, non-decreasing, interior
    multiplicities <= d, end multiplicities <= d + 1, non-empty domain. The
    first violation (in that order, the lowest index first) is named.

    >>> check_knots(np.array([0.0, 0.0, 1.0, 1.0]), 2)
    >>> check_knots(np.array([0.0, 1.0, 0.5, 1.0]), 2)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: knots must be non-decreasing, got 0.5 after 1.0 at index 2
    """
    degree = knots.shape[0] - count - 1
    if degree < 1:
        raise InvalidCurveError(
            f"a B-spline with {count} control points needs at least {count + 2} knots (degree >= 1), got {knots.shape[0]}"
        )
    decreasing = np.flatnonzero(np.asarray(knots[1:] < knots[:-1], dtype=bool))
    if decreasing.size:
        index = int(decreasing[0]) + 1
        raise InvalidCurveError(
            f"knots must be non-decreasing, got {format_number(knots[index])} after {format_number(knots[index - 1])} at index {index}"
        )
    starts, lengths = knot_runs(knots)
    limits = np.full(starts.shape[0], degree, dtype=np.intp)
    limits[0] = limits[-1] = degree + 1
    bad = np.flatnonzero(lengths > limits)
    if bad.size:
        run = int(bad[0])
        value, multiplicity = knots[starts[run]], int(lengths[run])
        if run in (0, starts.shape[0] - 1):
            which = "first" if run == 0 else "last"
            raise InvalidCurveError(
                f"the {which} knot {format_number(value)} has multiplicity {multiplicity}, more than degree + 1 = {degree + 1}"
            )
        raise InvalidCurveError(
            f"interior knot {format_number(value)} has multiplicity {multiplicity}, more than the degree {degree}"
        )
    if not knots[degree] < knots[count]:
        raise InvalidCurveError(
            f"the domain [t_{degree}, t_{count}] = [{format_number(knots[degree])}, {format_number(knots[count])}] is empty"
        )


def span_table(knots: np.ndarray, degree: int, count: int) -> tuple[tuple[int, ...], np.ndarray]:
    """The knot indices k of the non-empty spans inside the domain, and their left knots t_k.

    >>> span_table(np.array([0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]), 2, 4)
    ((2, 3), array([0. , 0.5]))
    """
    nonempty = np.asarray(knots[degree:count] < knots[degree + 1 : count + 1], dtype=bool)
    spans = np.flatnonzero(nonempty) + degree
    return tuple(spans.tolist()), knots[spans]


def multiplicity(knots: np.ndarray, value: Any) -> int:
    """How many knots of a non-decreasing vector equal ``value``: two binary searches (the equal knots are one run).

    >>> multiplicity(np.array([0.0, 0.0, 0.5, 1.0, 1.0, 1.0]), 1.0), multiplicity(np.array([0.0, 1.0]), 0.5)
    (3, 0)
    """
    return int(np.searchsorted(knots, value, side="right")) - int(np.searchsorted(knots, value, side="left"))


def span_index(spans: tuple[int, ...], lefts: np.ndarray, parameter: Any, side: Literal["left", "right"] = "right") -> int:
    """The span k holding ``parameter``: right-continuous (``side="right"``) or left-continuous; ends extend.

    Right-continuous: t_k <= parameter < t_(k+1); left-continuous:
    t_k < parameter <= t_(k+1). Below the first span gives the first, above
    the last the last.

    >>> spans, lefts = (2, 3), np.array([0.0, 0.5])
    >>> span_index(spans, lefts, 0.5), span_index(spans, lefts, 0.5, "left")
    (3, 2)
    """
    index = int(np.searchsorted(lefts, parameter, side=side)) - 1
    return spans[min(max(index, 0), len(spans) - 1)]


def span_indices(spans: tuple[int, ...], lefts: np.ndarray, parameters: np.ndarray) -> np.ndarray:
    """:func:`span_index` (right-continuous) for every parameter, as an ``intp`` array.

    >>> span_indices((2, 3), np.array([0.0, 0.5]), np.array([-1.0, 0.25, 0.5, 2.0]))
    array([2, 2, 3, 3])
    """
    index = np.clip(np.searchsorted(lefts, parameters, side="right") - 1, 0, len(spans) - 1)
    return np.asarray(spans, dtype=np.intp)[index]
