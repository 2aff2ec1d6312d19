"""Kernels of lean representations: degree reduction, Tiller's knot removal, certified deviation bounds.

Degree reduction
----------------
A degree-d Bezier curve written with degree m = d - r has control points R with
E R = P, where E is the ``(d + 1, m + 1)`` elevation matrix
E_ij = C(m, j) C(r, i - j) / C(d, i) (:func:`elevation_matrix`; the elevated polar
form G[u_1 .. u_d] averages F over the m-subsets of its arguments). When P is not
an elevated curve there is no such R; :func:`reduce_values` takes the R with
R_0 = P_0, R_m = P_d (the ends kept, so reduced pieces still join) that
minimises sum_i |P_i - (E R)_i|^2 over the interior points -- a least-squares
problem solved exactly with Fractions (exact mode: an elevated curve gives its
own points back, bit for bit) or with ``numpy.linalg.lstsq`` (float64).

Certified bounds
----------------
Both curves written in one basis (R elevated back exactly, or a knot re-inserted
exactly), the control-point differences D_i = P_i - E(R)_i bound the curves'
difference everywhere on the parameter range: the basis functions are
non-negative and sum to 1, so |C(t) - R(t)| = |sum B_i(t) D_i| <= max_i |D_i|.
:func:`deviation_bound` computes max_i |D_i| in exact arithmetic from the two
curves' exact values (a float curve's values are converted exactly) and rounds
the square root up: the bound is a float that is never below the true maximum.

For rational curves the kernels run on homogeneous values (w P, w). With
A = (a, w) the original's and B = (b, v) the other's, C = a / w and
R = b / v, and C - R = ((a - b) + C (v - w)) / v, so::

    |C(t) - R(t)| <= (max |a_i - b_i| + max |P_i| max |w_i - v_i|) / min v_i,

when every v_i > 0 (convex hull: |C(t)| <= max |P_i|, v(t) >= min v_i). The
bound is computed exactly and rounded up like the polynomial one.

Knot removal
------------
:func:`remove_once` is Tiller's algorithm (The NURBS Book, A5.8) for one removal:
the new points are solved from both ends of the p - s + 1 equations
P_k = alpha_k Q_k + (1 - alpha_k) Q_(k-1) (knot insertion read backwards; each sweep
divides by the larger of alpha_k and 1 - alpha_k), and the two sweeps meet in the
middle (an overlapping point is their average). In float64 the same equations
are also solved by least squares, and the smaller residual wins: the sweeps
amplify round-off.

No input checks (see :mod:`polarcad.core.kernels`).
"""

from __future__ import annotations

import functools
import math
import sys
from fractions import Fraction
from math import comb
from typing import Any

import numpy as np

__all__ = [
    "deviation_bound",
    "elevation_matrix",
    "exact_array",
    "float_bound",
    "float_elevation_bound",
    "float_reinsertion_bound",
    "float_up",
    "removal_alphas",
    "reduce_values",
    "reinsert_values",
    "remove_once",
    "row_norms",
    "sqrt_up",
    "subdivide",
    "tight_bound",
]

_to_fraction = np.vectorize(Fraction, otypes=[object])


def exact_array(values: np.ndarray) -> np.ndarray:
    """``values`` as an object array of Fractions (floats converted exactly).

    >>> exact_array(np.array([0.5, 0.25])).tolist()
    [Fraction(1, 2), Fraction(1, 4)]
    """
    if values.dtype == object:
        return values
    return _to_fraction(values) if values.size else values.astype(object)


def float_up(value: Fraction) -> float:
    """The smallest float64 not below ``value`` (an upward rounding).

    >>> float_up(Fraction(1, 3)) > 1 / 3, float_up(Fraction(1, 2))
    (True, 0.5)
    """
    result = float(value)
    if Fraction(result) < value:
        result = math.nextafter(result, math.inf)
    return result


def sqrt_up(value: Fraction) -> float:
    """A float64 not below sqrt(value), within 2 ulps of it (``value`` >= 0).

    >>> sqrt_up(Fraction(4)), sqrt_up(Fraction(2)) >= 2 ** 0.5, sqrt_up(Fraction(1, 2**2000))
    (2.0, True, 9.332636185032189e-302)
    """
    if value == 0:
        return 0.0
    product = value.numerator * value.denominator  # sqrt(n / d) = sqrt(n d) / d, scaled by 4^k to 120+ bits
    shift = max(0, (241 - product.bit_length()) // 2)
    scaled = product << (2 * shift)
    integer = math.isqrt(scaled)
    root = Fraction(integer + (integer * integer < scaled), value.denominator << shift)
    result = float_up(root)
    while Fraction(result) ** 2 < value:
        result = math.nextafter(result, math.inf)
    return result


def subdivide(values: np.ndarray, u: Any) -> tuple[np.ndarray, np.ndarray]:
    """The control values of the pieces [0, u] and [u, 1] of a Bezier curve: one de Casteljau triangle.

    Runs on float64 or on Fractions (exact); the join is computed once.

    >>> left, right = subdivide(np.array([[0.0], [1.0], [4.0]]), 0.5)
    >>> left[:, 0].tolist(), right[:, 0].tolist()
    ([0.0, 0.5, 1.5], [1.5, 2.5, 4.0])
    """
    lefts, rights = [values[0]], [values[-1]]
    current = values
    for _ in range(values.shape[0] - 1):
        current = (1 - u) * current[:-1] + u * current[1:]
        lefts.append(current[0])
        rights.append(current[-1])
    return np.stack(lefts), np.stack(rights[::-1])


@functools.lru_cache(maxsize=256)
def elevation_matrix(low: int, high: int, exact: bool) -> np.ndarray:
    """E with (E R) the control points of the degree-``low`` curve R written with degree ``high``.

    E_ij = C(low, j) C(high - low, i - j) / C(high, i) (zero outside 0 <= i - j <= high - low);
    every row sums to 1.

    >>> elevation_matrix(1, 2, False)
    array([[1. , 0. ],
           [0.5, 0.5],
           [0. , 1. ]])
    """
    r = high - low
    rows = []
    for i in range(high + 1):
        row = [Fraction(comb(low, j) * comb(r, i - j), comb(high, i)) if 0 <= i - j <= r else Fraction(0) for j in range(low + 1)]
        rows.append(row)
    matrix = np.array(rows, dtype=object)
    matrix = matrix if exact else matrix.astype(np.float64)
    matrix.setflags(write=False)  # cached: shared by every call
    return matrix


def _solve_exact(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """The solution X of the normal equations (M^T M) X = M^T rhs, in Fractions (Gauss-Jordan; M has full column rank)."""
    normal = matrix.T.dot(matrix)
    right = matrix.T.dot(rhs)
    n = normal.shape[0]
    system = np.concatenate([normal, right], axis=1)
    for col in range(n):
        pivot = next(row for row in range(col, n) if system[row, col] != 0)
        if pivot != col:
            system[[col, pivot]] = system[[pivot, col]]
        system[col] = system[col] / system[col, col]
        for row in range(n):
            if row != col and system[row, col] != 0:
                system[row] = system[row] - system[row, col] * system[col]
    return system[:, n:]


def reduce_values(values: np.ndarray, times: int, exact: bool) -> np.ndarray:
    """Control values of degree d - times approximating the degree-d ``values`` ``(d + 1, c)``; ends kept.

    The interior values minimise the sum of squared control-point differences
    after elevating back (module docstring). ``d - times >= 1``.

    >>> reduce_values(np.array([[0.0], [1.0], [2.0], [3.0]]), 2, False)[:, 0].tolist()
    [0.0, 3.0]
    >>> reduce_values(np.array([[0.0], [1.0], [0.0]]), 1, False)[:, 0].tolist()
    [0.0, 0.0]
    """
    d = values.shape[0] - 1
    m = d - times
    matrix = elevation_matrix(m, d, exact)
    if exact:
        values = exact_array(values)
    rhs = values - np.outer(matrix[:, 0], values[0]) - np.outer(matrix[:, m], values[-1])
    result = np.empty((m + 1, values.shape[1]), dtype=values.dtype)
    result[0], result[m] = values[0], values[-1]
    if m >= 2:
        inner = matrix[:, 1:m]
        if exact:
            result[1:m] = _solve_exact(inner, rhs)
        else:
            result[1:m] = np.linalg.lstsq(inner, rhs, rcond=None)[0]
    return result


def _max_norm_squared(rows: np.ndarray) -> Fraction:
    """max_i |row_i|^2 of an exact ``(k, c)`` array (0 for no rows)."""
    if rows.shape[0] == 0:
        return Fraction(0)
    return max(sum((x * x for x in row), Fraction(0)) for row in rows)


def deviation_bound(original: np.ndarray, other: np.ndarray, rational: bool, bezier: bool = False) -> float:
    """A float64 upper bound on max_t |C(t) - R(t)| from the two curves' values in ONE basis (exact object arrays).

    ``original`` and ``other`` are ``(k, c)`` (homogeneous values when
    ``rational``: the last column the weights). Polynomial: max_i |D_i|,
    rounded up, or (``bezier``: the rows are a Bezier curve's) the tighter
    :func:`tight_bound` of the difference curve when smaller; rational: the
    quotient bound of the module docstring (needs
    every weight of ``other`` positive; otherwise infinity is returned, which
    no tolerance accepts).

    >>> a = exact_array(np.array([[0.0, 0.0], [1.0, 1.0]]))
    >>> deviation_bound(a, exact_array(np.array([[0.0, 0.0], [1.0, 1.5]])), False)
    0.5
    """
    difference = original - other
    if not rational:
        polygon = sqrt_up(_max_norm_squared(difference))
        if not bezier or polygon == 0:
            return polygon
        rounded = difference.astype(np.float64)  # each Fraction to the nearest float64: within eps |d_i| + 2**-1075
        return min(polygon, tight_bound(rounded, sys.float_info.epsilon * np.abs(rounded) + _TINY))
    weights = other[:, -1]
    if not all(w > 0 for w in weights):
        return math.inf
    points = original[:, :-1] / original[:, -1:]
    numerator = Fraction(sqrt_up(_max_norm_squared(difference[:, :-1])))
    numerator += Fraction(sqrt_up(_max_norm_squared(points))) * max(abs(x) for x in difference[:, -1])
    return float_up(numerator / min(weights))


_TINY = 2.0**-1040  # covers the absolute rounding (at most 2**-1075 per operation) of subnormal intermediate results


def row_norms(rows: np.ndarray) -> np.ndarray:
    """|row_i| computed without underflow or overflow: scaled by a power of 2 (exact), the norms scaled back.

    >>> row_norms(np.array([[3e-200, 4e-200], [0.0, 1e-300]])).tolist()
    [5e-200, 1e-300]
    """
    largest = float(np.abs(rows).max()) if rows.size else 0.0
    if largest == 0 or not math.isfinite(largest):
        return np.sqrt((rows * rows).sum(axis=1))
    scale = math.ldexp(1.0, -min(max(math.frexp(largest)[1], -1000), 1000))
    scaled = rows * scale
    result: np.ndarray = np.sqrt((scaled * scaled).sum(axis=1)) / scale
    return result


def float_bound(computed: np.ndarray, error: np.ndarray) -> float:
    """A float64 upper bound on max_i |D_i| from computed rows d_i with |D_i - d_i| <= error_i (componentwise).

    max_i (|d_i| + |error_i|), each norm and the sum inflated by their own
    rounding ((c + 3) eps relative, c the number of components), rounded up.

    >>> float_bound(np.array([[3.0, 4.0]]), np.zeros((1, 2)))
    5.000000000000006
    """
    if computed.shape[0] == 0:
        return 0.0
    inflate = 1 + (computed.shape[1] + 3) * sys.float_info.epsilon
    norms = row_norms(computed) + row_norms(error + _TINY)
    return math.nextafter(float(norms.max()) * inflate, math.inf)


@functools.lru_cache(maxsize=64)
def _pieces_matrix(degree: int, levels: int) -> np.ndarray:
    """M with (M @ D) the control points of D's 2**levels equal pieces, stacked ((2**levels) (d + 1), d + 1).

    Built exactly (de Casteljau halvings of the identity in Fractions), rounded once: every row is a
    convex combination (entries >= 0, sum 1) and each entry is within eps / 2 relative of the exact one.
    """
    pieces = [np.array([[Fraction(int(i == j)) for j in range(degree + 1)] for i in range(degree + 1)], dtype=object)]
    for _ in range(levels):
        pieces = [half for piece in pieces for half in subdivide(piece, Fraction(1, 2))]
    matrix = np.concatenate(pieces).astype(np.float64)
    matrix.setflags(write=False)
    return matrix


def tight_bound(computed: np.ndarray, error: np.ndarray, levels: int = 3) -> float:
    """A float64 upper bound on max_t |D(t)| for the BEZIER curve D with control points D_i, |D_i - d_i| <= error_i.

    The control polygon bounds a Bezier curve loosely (max_i |D_i| can be orders of
    magnitude above max_t |D(t)|); the pieces of D on 2**levels equal intervals bound
    it tightly (the gap shrinks like the square of the piece length). The pieces are
    one product with :func:`_pieces_matrix` (rows convex combinations, entries
    rounded once), so each computed component is within (d + 3) eps M of the exact
    one, M = max |d_i| componentwise; the input's error passes through the convex
    combinations unchanged. 0.0 exactly when everything is 0. Subnormal
    intermediate results are covered by an absolute 2**-1040 per component.

    >>> line = np.array([[0.0], [1.0], [0.0]])             # 2 t (1 - t): max 0.5, control polygon says 1
    >>> bool(0.5 <= tight_bound(line, np.zeros((3, 1))) < 0.52)
    True
    """
    if not (computed.any() or error.any()):
        return 0.0
    degree, components = computed.shape[0] - 1, computed.shape[1]
    pieces = _pieces_matrix(degree, levels) @ computed
    eps = sys.float_info.epsilon
    top = float(row_norms(pieces).max())
    extra = (degree + 3) * eps * float(np.abs(computed).max()) * math.sqrt(components)
    extra += float(row_norms(error + _TINY).max()) + (degree + 3) * _TINY
    return math.nextafter((top + extra) * (1 + (components + 3) * eps), math.inf)


def float_elevation_bound(original: np.ndarray, reduced: np.ndarray, times: int) -> float:
    """The certified bound of :func:`deviation_bound` for float64 POLYNOMIAL values, without Fractions.

    D_i = P_i - (E R)_i is computed in float64 with E's entries rounded; by the
    standard error analysis (Higham, Accuracy and Stability, 3.1) each component
    of the computed d_i is within (m + 5) eps (|E| |R|)_i + eps |P_i| of D_i
    (m the reduced degree; generous by a factor of 2), plus (m + 5) 2**-1040 for
    subnormal intermediate results; the smaller of
    :func:`float_bound` (the control polygon) and :func:`tight_bound` (the pieces of
    the difference curve) is returned. Rigorous for finite inputs without underflow.

    >>> bound = float_elevation_bound(np.array([[0.0], [1.0], [0.0]]), np.array([[0.0], [0.0]]), 1)
    >>> bool(0.5 <= bound < 0.5 + 1e-14)                   # max |2 t (1 - t)| = 0.5
    True
    """
    m = reduced.shape[0] - 1
    matrix = elevation_matrix(m, m + times, False)
    elevated = matrix @ reduced
    computed = original - elevated
    eps = sys.float_info.epsilon
    error = (m + 5) * eps * (np.abs(matrix) @ np.abs(reduced)) + eps * np.abs(original) + (m + 5) * _TINY
    return min(float_bound(computed, error), tight_bound(computed, error))


def float_reinsertion_bound(original: np.ndarray, new_values: np.ndarray, knots: list[Any], degree: int, r: int, s: int) -> float:
    """max_k |P_k - (alpha_k Q_k + (1 - alpha_k) Q_(k-1))| over the rows a removal changed, certified in float64.

    The arguments are those of :func:`reinsert_values` (float64, polynomial),
    ``original`` the old values. With alpha_k in [0, 1] (t_k <= u < t_(k+p+1)),
    each computed component is within 4 eps (|P_k| + 2 |Q_k| + 2 |Q_(k-1)|) of
    the exact one (alpha's three roundings, 1 - alpha's, the two products, the
    sums: 7 u to first order, u = eps / 2); :func:`float_bound` adds the norms'.

    >>> values = np.array([[0.0], [0.5], [1.5], [3.0], [4.0]])
    >>> knots = [0.0, 0, 0, 0.25, 0.5, 1, 1, 1]
    >>> new, _ = remove_once(values, knots, 2, 3, 1)
    >>> float_reinsertion_bound(values, new, knots, 2, 3, 1) < 1e-14
    True
    """
    first, last = r - degree, r - s
    alphas = np.array(removal_alphas(knots, degree, first, last), dtype=np.float64)[:, None]
    right, left = new_values[first : last + 1], new_values[first - 1 : last]
    points = original[first : last + 1]
    computed = points - (alphas * right + (1 - alphas) * left)
    error = 4 * sys.float_info.epsilon * (np.abs(points) + 2 * np.abs(right) + 2 * np.abs(left)) + 8 * _TINY
    return float_bound(computed, error)


def removal_alphas(knots: list[Any], degree: int, first: int, last: int) -> list[Any]:
    """alpha_k = (u - t_k) / (t_(k+p+1) - t_k), k = first .. last, for u = t_(last + s) (the knot removed, old vector)."""
    u = knots[last + (degree - (last - first))]
    return [(u - knots[k]) / (knots[k + degree + 1] - knots[k]) for k in range(first, last + 1)]


def _least_squares_removal(window: np.ndarray, alphas: np.ndarray) -> np.ndarray:
    """Q_first .. Q_(last-1) minimising sum_k |P_k - alpha_k Q_k - (1 - alpha_k) Q_(k-1)|^2 (float64).

    ``window`` holds P_(first-1) .. P_(last+1).
    """
    count = alphas.shape[0] - 1
    if count == 0:
        return window[1:1]
    matrix = np.zeros((count + 1, count))
    rows = np.arange(count)
    matrix[rows, rows] = alphas[:-1]
    matrix[rows + 1, rows] = 1 - alphas[1:]
    rhs = np.array(window[1:-1])
    rhs[0] -= (1 - alphas[0]) * window[0]
    rhs[-1] -= alphas[-1] * window[-1]
    result: np.ndarray = np.linalg.lstsq(matrix, rhs, rcond=None)[0]
    return result


def remove_once(values: np.ndarray, knots: list[Any], degree: int, r: int, s: int) -> tuple[np.ndarray, list[Any]]:
    """Tiller's removal (A5.8, one time) of the knot t_r (its last index r, multiplicity s) from ``values``.

    Exact (object) arrays run Tiller's two sweeps; float64 arrays also solve the
    same equations by least squares (``numpy.linalg.lstsq``, backward stable) and
    keep whichever has the smaller residual, because the sweeps amplify round-off
    by the product of the 1 / alpha they divide by (measured: 1e6 eps at degree 9
    on a knot ``insert_knot`` had put in; at most 2.2 d eps S with the choice).

    Returns the new values (one fewer) and the knot vector without t_r. The
    result is the curve itself when the knot is removable; otherwise it is
    Tiller's approximation (its deviation is measured by
    :func:`reinsert_values`). Needs r - p - 1 >= 0 and r - s + 1 <= n.

    >>> values = np.array([[0.0], [0.5], [1.5], [3.0], [4.0]])
    >>> new, knots = remove_once(values, [0.0, 0, 0, 0.25, 0.5, 1, 1, 1], 2, 3, 1)
    >>> new[:, 0].tolist(), knots
    ([0.0, 1.0, 3.0, 4.0], [0.0, 0, 0, 0.5, 1, 1, 1])
    """
    p = degree
    first, last = r - p, r - s
    alphas = removal_alphas(knots, p, first, last)
    count = last - first  # unknowns Q_first .. Q_(last-1)
    solved = np.empty((count + 2, values.shape[1]), dtype=values.dtype)  # Q_(first-1) .. Q_last
    solved[0], solved[-1] = values[first - 1], values[last + 1]
    i, j = 1, count  # solved index of the next forward and backward unknowns
    while i <= j:
        alpha = alphas[i - 1]  # equation k = first + i - 1: P_k = alpha Q_k + (1 - alpha) Q_(k-1)
        solved[i] = (values[first + i - 1] - (1 - alpha) * solved[i - 1]) / alpha
        if i == j:
            break
        beta = alphas[j]  # equation k = first + j: P_k = beta Q_k + (1 - beta) Q_(k-1), solved for Q_(k-1)
        solved[j] = (values[first + j] - beta * solved[j + 1]) / (1 - beta)
        i, j = i + 1, j - 1
    if count % 2 == 1 and count > 0:  # odd: the middle unknown had both sweeps' equations; average with the backward one
        middle = (count + 1) // 2
        beta = alphas[middle]
        backward = (values[first + middle] - beta * solved[middle + 1]) / (1 - beta)
        solved[middle] = (solved[middle] + backward) / 2
    if values.dtype != object and count > 0:  # float64: the least-squares solution when its residual is smaller
        window, weights = values[first - 1 : last + 2], np.array(alphas, dtype=np.float64)[:, None]

        def residual(q: np.ndarray) -> float:
            return float(np.abs(window[1:-1] - weights * q[1:] - (1 - weights) * q[:-1]).max())

        sweeps = residual(solved)
        if sweeps > 4 * (p + 1) * sys.float_info.epsilon * float(np.abs(window).max()):  # not at round-off level
            candidate = np.array(solved)
            candidate[1:-1] = _least_squares_removal(window, weights[:, 0])
            if residual(candidate) < sweeps:
                solved = candidate
    new_values = np.concatenate([values[:first], solved[1:-1], values[last + 1 :]])
    return new_values, knots[:r] + knots[r + 1 :]


def reinsert_values(new_values: np.ndarray, knots: list[Any], degree: int, r: int, s: int) -> np.ndarray:
    """alpha_k Q_k + (1 - alpha_k) Q_(k-1), k = r - p .. r - s: the points the removal changed, rebuilt by inserting t_r again.

    Every other control point of the re-inserted curve is the new curve's own
    (``knots`` the old vector; exact object arrays in, exact values out).

    >>> knots = [Fraction(k) for k in (0, 0, 0, 0.25, 0.5, 1, 1, 1)]
    >>> values = exact_array(np.array([[0.0], [0.5], [1.5], [3.0], [4.0]]))
    >>> new, _ = remove_once(values, knots, 2, 3, 1)
    >>> [str(x) for x in reinsert_values(new, knots, 2, 3, 1)[:, 0]]
    ['1/2', '3/2']
    """
    first, last = r - degree, r - s
    alphas = np.array(removal_alphas(knots, degree, first, last), dtype=object)[:, None]
    new_values = np.asarray(new_values)
    result: np.ndarray = alphas * new_values[first : last + 1] + (1 - alphas) * new_values[first - 1 : last]
    return result
