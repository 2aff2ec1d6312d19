"""Rational-curve kernels: homogeneous points and the signs of a piece's weights.

A rational curve with weights w_i is the projection of the polynomial curve
with homogeneous control points (w_i P_i, w_i). A piece of it computed by
blossoms may come out with all weights negative (the same curve: negate) or
with mixed signs (its weight function vanishes on or near the piece): the
functions here decide which, and bisect where a caller needs pieces of one
sign. No input checks (see :mod:`polarcad.core.kernels`); the errors they
raise describe the curve, not the arguments.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np

from polarcad.core._checks import format_number
from polarcad.core.kernels.nli import evaluate_kernel, segment_kernel
from polarcad.errors import InvalidCurveError

__all__ = ["batch_weight_signs", "homogeneous", "one_sign", "sign_breaks", "weight_sign"]


def homogeneous(points: np.ndarray, weights: np.ndarray | None, exact: bool) -> np.ndarray:
    """(w_i P_i, w_i) as a ``(n + 1, dim + 1)`` array; (P_i, 1) when ``weights`` is None.

    >>> homogeneous(np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([2.0, 1.0]), False)
    array([[2., 4., 2.],
           [3., 4., 1.]])
    """
    if weights is None:
        weights = np.full(points.shape[0], Fraction(1) if exact else 1.0, dtype=object if exact else np.float64)
    elif exact:
        weights = weights.astype(object)
    return np.concatenate([points * weights[:, None], weights[:, None]], axis=1)


def one_sign(weights: np.ndarray) -> bool:
    """True when every weight is positive or every weight is negative.

    >>> one_sign(np.array([-1.0, -2.0])), one_sign(np.array([1.0, 0.0]))
    (True, False)
    """
    return bool((weights > 0).all() or (weights < 0).all())


def sign_breaks(weights: np.ndarray, zero: Any, one: Any, half: Any, max_depth: int, what: str) -> list[Any]:
    """Dyadic breakpoints of [0, 1] where the Bernstein coefficients of w have one sign on each piece.

    ``weights`` is ``(d + 1, 1)``, the weight column of a piece's homogeneous
    points; ``zero``, ``one``, ``half`` are 0, 1, 1/2 in the curve's arithmetic.
    Bisects (depth first, left to right) until every piece's coefficients have
    one sign; a zero coefficient at a break, more than ``max_depth`` bisections,
    or different signs on different pieces is an :class:`InvalidCurveError`
    naming ``what`` (the weight function vanishes: the curve passes through
    infinity).

    >>> sign_breaks(np.array([[1.0], [-0.25], [1.0]]), 0.0, 1.0, 0.5, 40, "the piece")
    [0.0, 0.5, 1.0]
    """
    breaks = [zero]
    pending = [(zero, one, 0)]
    while pending:
        s0, s1, depth = pending.pop()
        coefficients = segment_kernel(weights, s0, s1)[:, 0]
        if coefficients[0] == 0 or coefficients[-1] == 0 or depth > max_depth:
            where = f"at s = {s0 if coefficients[0] == 0 else s1}"
            if coefficients[0] != 0 and coefficients[-1] != 0:
                where = f"between s = {float(s0)!r} and s = {float(s1)!r}"
            raise InvalidCurveError(
                f"{what} has no finite control polygon: its weight function is 0 {where} (s in [0, 1] "
                "along the interval); expected a weight function of one sign on the interval, but the curve "
                "passes through infinity there"
            )
        if one_sign(coefficients):
            breaks.append(s1)
            continue
        middle = s0 + (s1 - s0) * half
        pending.append((middle, s1, depth + 1))
        pending.append((s0, middle, depth + 1))
    signs = {bool(evaluate_kernel(weights, s)[0] > 0) for s in breaks}
    if len(signs) > 1:
        raise InvalidCurveError(
            f"{what} has no finite control polygon: its weight function changes sign on the interval "
            "(expected a weight function of one sign; the curve passes through infinity there)"
        )
    return breaks


def weight_sign(weights: np.ndarray, what: str) -> int:
    """+1 if a piece's weights are all positive, -1 if all negative, else an error naming ``what``.

    >>> weight_sign(np.array([-1.0, -0.5]), "the piece")
    -1
    """
    if bool((weights > 0).all()):
        return 1
    if bool((weights < 0).all()):
        return -1
    raise InvalidCurveError(
        f"{what} is not a rational Bezier curve with positive weights: its weights are "
        f"[{', '.join(format_number(w) for w in weights)}] (mixed signs or a zero mean the weight function "
        "vanishes on or near the interval); split the interval into pieces whose weights stay positive"
    )


def batch_weight_signs(weights: np.ndarray) -> np.ndarray:
    """+1 or -1 per row of ``(N, d + 1)`` weights, or an error naming the first bad row.

    >>> batch_weight_signs(np.array([[1.0, 2.0], [-1.0, -3.0]]))
    array([ 1, -1])
    """
    positive = (weights > 0).all(axis=1)
    negative = (weights < 0).all(axis=1)
    bad = np.flatnonzero(~(positive | negative))
    if bad.size:
        row = int(bad[0])
        weight_sign(weights[row], f"the segment in row {row} of the intervals")
    return np.where(positive, 1, -1)
