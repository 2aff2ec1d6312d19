"""NLI kernels of the Bezier polar form: blossoms, segments, values, error scales, power-basis matrices.

A degree-d polynomial curve with control points P_0 .. P_d has a unique polar
form F[u_1, .., u_d]: symmetric, affine in each argument, F[t, .., t] = curve(t),
and P_i = F[0^(d-i), 1^i]. F is evaluated from the control points by d stages of
linear interpolation, stage k with parameter u_k::

    P_i^k = (1 - u_k) P_i^(k-1) + u_k P_(i+1)^(k-1),      F[u_1 .. u_d] = P_0^d.

The kernels here work on arrays whose FIRST axis is the control point index;
any further axes (coordinates, then a batch axis) broadcast with the
parameters. They run unchanged on float64 arrays and on object arrays of
:class:`fractions.Fraction` (exact arithmetic). No input checks (see
:mod:`polarcad.core.kernels`).

Accuracy (float64)
------------------
Each stage is the formula ``(1 - u) * x + u * y``: three roundings of at most
eps/2 relative (eps = 2**-52) on every path through the triangle, whatever u is
(inside [0, 1], outside, reversed). After d stages every term of the exact
expansion carries a relative error below 1.5 d eps (plus O(eps**2)), so::

    |computed F - exact F| <= 4 d eps S,

where S is the same NLI run on |P_i| with weights |1 - u_k| and |u_k|
(:func:`error_scale`). When every u_k is in [0, 1], S <= max |P_i|. No step goes
through the power basis (whose conditioning grows like 2**d; OCCT's
``Geom_BezierCurve::Segment`` does, and loses up to 10 digits at degree 25).
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from math import comb
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "bezier_to_power_matrix",
    "blossom_kernel",
    "elevate_kernel",
    "error_scale",
    "evaluate_kernel",
    "nli_stages",
    "power_to_bezier_matrix",
    "segment_kernel",
    "split_kernel",
]


def _lerp(x: np.ndarray, y: np.ndarray, u: Any) -> np.ndarray:
    """(1 - u) x + u y; where x and y are the same number (sign of zero included), exactly that number.

    (1 - u) x + u x rounds (e.g. x = -2/3 at u = 0.3 gives -0.6666666666666665),
    so without the rule a constant curve would not evaluate to its point. The
    exact value there is x, so the bound of every kernel below holds as before.
    Exact (Fraction) arrays need no rule.
    """
    mixed = (1 - u) * x + u * y
    if x.dtype == object:
        return mixed
    same = (x == y) & (np.signbit(x) == np.signbit(y))
    return np.where(same, x, mixed) if same.any() else mixed


def nli_stages(points: np.ndarray, us: Sequence[Any]) -> list[np.ndarray]:
    """Every stage of the NLI triangle: ``stages[k]`` has ``d + 1 - k`` rows.

    ``us`` may hold fewer than d arguments: the last stage is then the control
    polygon of the remaining polar form (the arguments not yet given).

    >>> [stage[:, 0].tolist() for stage in nli_stages(np.array([[0.0], [1.0], [4.0]]), [0.5, 0.5])]
    [[0.0, 1.0, 4.0], [0.5, 2.5], [1.5]]
    """
    stages = [points]
    current = points
    for u in us:
        current = _lerp(current[:-1], current[1:], u)
        stages.append(current)
    return stages


def blossom_kernel(points: np.ndarray, us: Sequence[Any]) -> np.ndarray:
    """F[us] for control points on axis 0; ``len(us)`` must be the degree.

    >>> blossom_kernel(np.array([[0.0], [1.0], [4.0]]), [0.0, 1.0])   # F[0, 1] = P_1
    array([1.])
    """
    current = points
    for u in us:
        current = _lerp(current[:-1], current[1:], u)
    return current[0]


def evaluate_kernel(points: np.ndarray, t: Any) -> np.ndarray:
    """The curve at t, F[t^d], by de Casteljau's algorithm (t broadcasts).

    >>> evaluate_kernel(np.array([[0.0], [1.0], [4.0]]), np.array([0.5, 2.0]))
    array([ 1.5, 12. ])
    """
    current = points
    for _ in range(points.shape[0] - 1):
        current = _lerp(current[:-1], current[1:], t)
    if points.shape[0] == 1:  # a constant curve, broadcast over the parameters (keeping -0.0)
        return current[0] * np.ones(np.shape(t), dtype=points.dtype)
    return current[0]


def segment_kernel(points: np.ndarray, a: Any, b: Any) -> np.ndarray:
    """The control points Q_i = F[a^(d-i), b^i] of the curve on [a, b].

    Stage j of the NLI at ``a`` holds F[a^j, 0^(d-j-k), 1^k]; Q_i continues
    stage d - i with i stages at ``b``. Every Q_i is computed by exactly the
    NLI of the module docstring, so the bound ``4 d eps S_i`` holds for it.

    >>> segment_kernel(np.array([[0.0], [1.0], [4.0]]), 2.0, 1.0)[:, 0]
    array([12.,  7.,  4.])
    """
    degree = points.shape[0] - 1
    stages = nli_stages(points, [a] * degree)
    rows = []
    for i in range(degree + 1):
        current = stages[degree - i]
        for _ in range(i):
            current = _lerp(current[:-1], current[1:], b)
        rows.append(current[0])
    return np.stack(np.broadcast_arrays(*rows))


def split_kernel(values: np.ndarray, breaks: Sequence[Any]) -> list[np.ndarray]:
    """The control points of the consecutive pieces [s_0, s_1], .., [s_(k-1), s_k], each reparametrized to [0, 1].

    ``breaks`` s_0 < .. < s_k; every join value is computed once (one
    de Casteljau evaluation) and used as the last point of one piece and the
    first of the next, so joins are bitwise equal. At s_0 == 0 (s_k == 1) the
    first (last) point is the polygon's own.

    >>> [piece[:, 0].tolist() for piece in split_kernel(np.array([[0.0], [2.0]]), [0.0, 0.25, 1.0])]
    [[0.0, 0.5], [0.5, 2.0]]
    """
    ends = [
        values[0] if breaks[0] == 0 else evaluate_kernel(values, breaks[0]),
        *(evaluate_kernel(values, s) for s in breaks[1:-1]),
        values[-1] if breaks[-1] == 1 else evaluate_kernel(values, breaks[-1]),
    ]
    pieces = []
    for k in range(len(breaks) - 1):
        piece = np.array(segment_kernel(values, breaks[k], breaks[k + 1]))
        piece[0], piece[-1] = ends[k], ends[k + 1]
        pieces.append(piece)
    return pieces


def error_scale(points: ArrayLike, a: float, b: float) -> np.ndarray:
    """The running-error scale S_i of ``segment(a, b)``, one row per control point.

    S_i is the NLI of :func:`segment_kernel` run on |P| with weights |1 - u|
    and |u|; the float64 result Q_i satisfies ``|Q_i - exact| <= 4 d eps S_i``.

    >>> error_scale([[0.0], [1.0], [-2.0]], 0.0, 1.0)
    array([[0.],
           [1.],
           [2.]])
    """
    magnitudes = np.abs(np.asarray(points, dtype=np.float64))
    degree = magnitudes.shape[0] - 1
    stages = [magnitudes]
    current = magnitudes
    for _ in range(degree):
        current = abs(1 - a) * current[:-1] + abs(a) * current[1:]
        stages.append(current)
    rows = []
    for i in range(degree + 1):
        current = stages[degree - i]
        for _ in range(i):
            current = abs(1 - b) * current[:-1] + abs(b) * current[1:]
        rows.append(current[0])
    return np.stack(rows)


def elevate_kernel(values: np.ndarray, times: int, exact: bool) -> np.ndarray:
    """The control points of the same curve written with degree d + times.

    Through the polar form: G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_k F[u without u_k],
    so R_i = G[0^(d+1-i), 1^i] = (i P_(i-1) + (d + 1 - i) P_i) / (d + 1).

    >>> elevate_kernel(np.array([[0.0], [3.0]]), 2, False)[:, 0]
    array([0., 1., 2., 3.])
    """
    for _ in range(int(times)):
        d = values.shape[0] - 1
        one = Fraction(1) if exact else 1.0
        i = np.arange(1, d + 1)
        if exact:
            left = np.array([Fraction(int(k), d + 1) for k in i], dtype=object)[:, None]
        else:
            left = (i / (d + 1))[:, None]
        middle = left * values[:-1] + (one - left) * values[1:]
        values = np.concatenate([values[:1], middle, values[-1:]])
    return values


def power_to_bezier_matrix(degree: int, exact: bool) -> np.ndarray:
    """M with P = M @ a for curve(t) = sum a_k t^k: M_ik = C(i, k) / C(d, k).

    It is the polar form F[u] = sum_k a_k e_k(u) / C(d, k) at (0^(d-i), 1^i),
    where the elementary symmetric polynomial e_k(0^(d-i), 1^i) = C(i, k).

    >>> power_to_bezier_matrix(2, False)
    array([[1. , 0. , 0. ],
           [1. , 0.5, 0. ],
           [1. , 1. , 1. ]])
    """
    matrix = [[Fraction(comb(i, k), comb(degree, k)) for k in range(degree + 1)] for i in range(degree + 1)]
    return np.array(matrix, dtype=object) if exact else np.array(matrix, dtype=np.float64)


def bezier_to_power_matrix(degree: int, exact: bool) -> np.ndarray:
    """The inverse of :func:`power_to_bezier_matrix`: a_k = C(d, k) sum_i (-1)^(k-i) C(k, i) P_i.

    >>> bezier_to_power_matrix(2, False)
    array([[ 1.,  0.,  0.],
           [-2.,  2.,  0.],
           [ 1., -2.,  1.]])
    """
    matrix = [
        [comb(degree, k) * comb(k, i) * (-1) ** (k - i) if i <= k else 0 for i in range(degree + 1)]
        for k in range(degree + 1)
    ]
    if exact:
        return np.array([[Fraction(value) for value in row] for row in matrix], dtype=object)
    return np.array(matrix, dtype=np.float64)
