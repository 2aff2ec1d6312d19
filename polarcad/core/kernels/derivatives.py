"""Derivative kernels: values and derivatives up to any order, through the polar form.

For a degree-d polynomial with polar form F, the m-th derivative is the polar
form with m arguments replaced by the direction delta = 1 (a vector, not a
point)::

    C^(m)(t) = d! / (d - m)! F[t^(d-m), delta^m].

A blossom stage with the vector argument delta is the derivative of the
affine stage with respect to its argument: ``(y - x) / width`` instead of
``beta x + alpha y`` (width = 1 for a Bezier curve, the knot difference for a
B-spline). So every order is a stage of the NLI (de Casteljau, or de
Boor-Ramshaw) at t followed by m difference stages.

* :func:`bezier_derivatives`: Bezier values ``(d + 1, k)``, parameters ``(N,)``
  -> ``(N, order + 1, k)``. The hodograph control points
  D^m_i = d! / (d - m)! Delta^m P_i (forward differences) are evaluated by
  :func:`polarcad.core.kernels.batch.evaluate` (O(d) per parameter).
* :func:`spline_derivatives`: the same for a B-spline's span polynomials, vectorised
  over the parameters (the span of each given).
* :func:`project_derivatives`: the quotient rule from the homogeneous derivatives
  (A^(m), w^(m)) of a rational curve to the derivatives of C = A / w.
* :func:`bezier_error_scales`, :func:`spline_error_scales`,
  :func:`projected_error_scales`: the scales S of the accuracy bounds below;
* derivative curves: :func:`hodograph_points` (Bezier), :func:`spline_hodograph`
  (the derivative B-spline), :func:`rational_derivative` (N_m / w^(m+1) through
  :func:`polarcad.core.kernels.roots.bernstein_product`, the one Bernstein product).

All run unchanged on object arrays of Fractions (exact). No input checks (see
:mod:`polarcad.core.kernels`).

Accuracy (float64, eps = 2**-52, u = eps / 2)
---------------------------------------------
Bezier, order m of a degree-d curve: ``|computed - exact| <= 4 d eps S_m``
componentwise, with::

    S_m(t) = d! / (d - m)! sum_i |B^(d-m)_i(t)| sum_j C(m, j) |P_(i+j)|,
    |B^n_i(t)| = C(n, i) |1 - t|^(n-i) |t|^i.

Derivation: Delta^m P_i = sum_j (-1)^(m-j) C(m, j) P_(i+j) is formed by m
levels of subtraction, so each term meets m roundings; the factor d!/(d-m)!
(an integer, exact in float64 below 2**53, else rounded once) adds one:
|fl(D^m_i) - D^m_i| <= gamma_(m+1) d!/(d-m)! M_i with
M_i = sum_j C(m, j) |P_(i+j)|. The evaluation of the degree d - m hodograph
is within ``4 (d - m) eps sum_i |B_i| |fl(D_i)|`` of the exact value of the
computed coefficients (the bound of :func:`~polarcad.core.kernels.batch.evaluate`;
exact for d - m = 0), and those differ from the exact value of the exact
coefficients by at most gamma_(m+1) S_m. In all:
(4 (d - m) + (m + 1) / 2) eps S_m (1 + O(d eps)), at most 4 d eps S_m for every
d >= 1 and 0 <= m <= d (for m = 0 it is evaluate's own bound; for m >= 1,
4 d - 3.5 m + 0.5 <= 4 d). Orders above d are exactly 0.

B-spline, order m: ``|computed - exact| <= 4 d eps S_m``, S_m the same stages run
on |P| with |alpha|, |beta| for the affine stages and ``(|x| + |y|) / |width|``
for the difference stages, times d!/(d-m)!. Derivation: alpha = (t - t_j) /
width and beta = (t_r - t) / width carry 3 roundings each (two differences,
one division), the stage adds one product and one sum: 5 per affine stage;
a difference stage rounds the difference, the width and the quotient: 3;
the factor 1. At most 5 d + 1 roundings on every term: gamma_(5d+1), about
(2.5 d + 0.5) eps S_m, below 4 d eps S_m for d >= 1.

Rational curves: the homogeneous derivatives (A^(m), w^(m)) obey the bounds
above (scales S^A_m, S^w_m). The quotient rule
C^(m) = (A^(m) - sum_(i=1..m) C(m, i) w^(i) C^(m-i)) / w then gives
``|computed - exact| <= 4 (d + m + 1) eps R_m`` to first order in eps, with
the running scale::

    R_m = (S^A_m + sum_(i=1..m) C(m, i) (S^w_i |C^(m-i)| + |w^(i)| R_(m-i))) / |w|
          + |C^(m)|,

(:func:`projected_error_scales`): the propagated input errors, plus the m + 1
roundings of the sum and the division, each relative to a term bounded by R_m
(a first-order bound: the products of two eps-sized errors are dropped).
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np

from polarcad.core.kernels import batch
from polarcad.core.kernels.roots import bernstein_product

__all__ = [
    "bezier_derivatives",
    "bezier_error_scales",
    "falling_factorial",
    "hodograph_points",
    "project_derivatives",
    "projected_error_scales",
    "rational_derivative",
    "spline_derivatives",
    "spline_error_scales",
    "spline_hodograph",
]


def falling_factorial(degree: int, order: int) -> int:
    """The falling factorial d! / (d - m)! = d (d - 1) .. (d - m + 1), as a Python int.

    >>> falling_factorial(5, 2)
    20
    """
    result = 1
    for k in range(order):
        result *= degree - k
    return result


def _factor(degree: int, order: int, exact: bool) -> Any:
    value = falling_factorial(degree, order)
    if exact:
        from fractions import Fraction

        return Fraction(value)
    return float(value)


def _zero(values: np.ndarray) -> Any:
    if values.dtype == object:
        from fractions import Fraction

        return Fraction(0)
    return 0.0


def hodograph_points(values: np.ndarray, order: int) -> np.ndarray:
    """The control points d!/(d-m)! Delta^m P_i of the m-th derivative, ``(d - m + 1, k)`` (m <= d).

    >>> hodograph_points(np.array([[0.0], [1.0], [4.0]]), 1)[:, 0]
    array([2., 6.])
    """
    degree = values.shape[0] - 1
    differences = values
    for _ in range(order):
        differences = differences[1:] - differences[:-1]
    return differences * _factor(degree, order, values.dtype == object)


def bezier_derivatives(values: np.ndarray, parameters: np.ndarray, order: int) -> np.ndarray:
    """C^(m)(t) for m = 0 .. order at every parameter: ``(d + 1, k)``, ``(N,)`` -> ``(N, order + 1, k)``.

    Orders above the degree are 0. Accuracy: ``4 d eps S_m`` (module docstring).

    >>> bezier_derivatives(np.array([[0.0], [1.0], [4.0]]), np.array([0.5, 2.0]), 3)[:, :, 0]
    array([[ 1.5,  4. ,  4. ,  0. ],
           [12. , 10. ,  4. ,  0. ]])
    """
    degree = values.shape[0] - 1
    exact = values.dtype == object or parameters.dtype == object
    out = np.empty((parameters.shape[0], order + 1, values.shape[1]), dtype=object if exact else np.float64)
    for m in range(order + 1):
        if m > degree:
            out[:, m] = _zero(out)
        else:
            out[:, m] = batch.evaluate(hodograph_points(values, m), parameters)
    return out


def bezier_error_scales(values: np.ndarray, parameters: np.ndarray, order: int) -> np.ndarray:
    """S_m(t) of the Bezier bound, ``(N, order + 1, k)`` float64 (0 above the degree).

    >>> bezier_error_scales(np.array([[0.0], [1.0], [-4.0]]), np.array([0.5]), 1)[0, :, 0]
    array([1.5, 6. ])
    """
    magnitudes = np.abs(np.asarray(values, dtype=np.float64))
    t = np.asarray(parameters, dtype=np.float64)
    degree = magnitudes.shape[0] - 1
    out = np.zeros((t.shape[0], order + 1, magnitudes.shape[1]))
    sums = magnitudes
    for m in range(min(order, degree) + 1):
        if m:
            sums = sums[1:] + sums[:-1]
        n = degree - m
        basis = np.stack([comb(n, i) * np.abs(1 - t) ** (n - i) * np.abs(t) ** i for i in range(n + 1)])
        out[:, m] = float(falling_factorial(degree, m)) * (basis.T @ sums)
    return out


def _local(values: np.ndarray, knots: np.ndarray, spans: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray]:
    rows = spans[:, None] + np.arange(-degree, 1)[None, :]
    knot_rows = spans[:, None] + np.arange(-degree + 1, degree + 1)[None, :]
    return values[rows], knots[knot_rows]


def _stage(points: np.ndarray, local: np.ndarray, r: int, u: np.ndarray, degree: int, absolute: bool) -> np.ndarray:
    """Stage r of de Boor-Ramshaw at u (``(m,)``): ``beta x + alpha y`` (with |alpha|, |beta| if ``absolute``)."""
    lefts = local[:, r - 1 : degree]
    rights = local[:, degree : 2 * degree + 1 - r]
    width = rights - lefts
    alpha = (u[:, None] - lefts) / width
    beta = (rights - u[:, None]) / width
    if absolute:
        alpha, beta = np.abs(alpha), np.abs(beta)
    return beta[..., None] * points[:, :-1] + alpha[..., None] * points[:, 1:]


def _difference(points: np.ndarray, local: np.ndarray, r: int, degree: int, absolute: bool) -> np.ndarray:
    """Stage r with the direction delta: ``(y - x) / width`` (``(|x| + |y|) / |width|`` if ``absolute``)."""
    width = local[:, degree : 2 * degree + 1 - r] - local[:, r - 1 : degree]
    if absolute:
        return (points[:, 1:] + points[:, :-1]) / np.abs(width)[..., None]
    return (points[:, 1:] - points[:, :-1]) / width[..., None]


def _spline_stages(
    values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray, parameters: np.ndarray, order: int, absolute: bool
) -> np.ndarray:
    points, local = _local(values, knots, spans, degree)
    exact = points.dtype == object or parameters.dtype == object
    out = np.empty((parameters.shape[0], order + 1, values.shape[1]), dtype=object if exact else np.float64)
    stages = [points]
    for r in range(1, degree + 1):
        stages.append(_stage(stages[-1], local, r, parameters, degree, absolute))
    out[:, 0] = stages[degree][:, 0]
    for m in range(1, order + 1):
        if m > degree:
            out[:, m] = _zero(out)
            continue
        current = stages[degree - m]
        for r in range(degree - m + 1, degree + 1):
            current = _difference(current, local, r, degree, absolute)
        out[:, m] = current[:, 0] * _factor(degree, m, exact)
    return out


def spline_derivatives(
    values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray, parameters: np.ndarray, order: int
) -> np.ndarray:
    """C^(m)(t) of span ``spans[n]``'s polynomial at ``parameters[n]``, m = 0 .. order: ``(N, order + 1, k)``.

    Accuracy: ``4 d eps S_m`` with S_m from :func:`spline_error_scales` (module docstring).
    float64 runs in chunks of 4096 parameters (the stages stay in cache); each
    row is computed alone, so chunking does not change a bit.

    >>> knots = np.array([0, 0, 0, 0.5, 1, 1, 1])
    >>> spline_derivatives(np.array([[0.0], [1.0], [3.0], [0.0]]), knots, 2, np.array([2, 3]), np.array([0.25, 0.5]), 2)[:, :, 0]
    array([[  1.,   4.,   0.],
           [  2.,   4., -32.]])
    """
    count, chunk = parameters.shape[0], 4096
    if parameters.dtype == object or values.dtype == object or count <= chunk:
        return _spline_stages(values, knots, degree, spans, parameters, order, absolute=False)
    out = np.empty((count, order + 1, values.shape[1]))
    for start in range(0, count, chunk):
        stop = min(start + chunk, count)
        out[start:stop] = _spline_stages(values, knots, degree, spans[start:stop], parameters[start:stop], order, absolute=False)
    return out


def spline_error_scales(
    values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray, parameters: np.ndarray, order: int
) -> np.ndarray:
    """S_m of the B-spline bound: the same stages on |P| with |alpha|, |beta| and |width| (float64).

    >>> knots = np.array([0, 0, 0, 0.5, 1, 1, 1])
    >>> spline_error_scales(np.array([[0.0], [1.0], [3.0], [0.0]]), knots, 2, np.array([2]), np.array([0.25]), 1)[0, :, 0]
    array([1., 8.])
    """
    magnitudes = np.abs(np.asarray(values, dtype=np.float64))
    return _spline_stages(
        magnitudes, np.asarray(knots, dtype=np.float64), degree, spans, np.asarray(parameters, dtype=np.float64), order, True
    )


def project_derivatives(homogeneous: np.ndarray) -> np.ndarray:
    """The derivatives of C = A / w from those of (A, w): ``(N, order + 1, k + 1)`` -> ``(N, order + 1, k)``.

    C^(m) = (A^(m) - sum_(i=1..m) C(m, i) w^(i) C^(m-i)) / w, in the arrays' arithmetic
    (exact for Fractions). A zero w gives inf/nan in float64 (the caller checks).

    >>> project_derivatives(np.array([[[1.0, 1.0], [1.0, 1.0]]]))[0, :, 0]   # C = (1 + t) / (1 + t) at t = 0
    array([1., 0.])
    """
    numerators, weights = homogeneous[..., :-1], homogeneous[..., -1]
    out = np.empty(numerators.shape, dtype=homogeneous.dtype)
    for m in range(homogeneous.shape[1]):
        accumulated = numerators[:, m]
        for i in range(1, m + 1):
            accumulated = accumulated - comb(m, i) * weights[:, i, None] * out[:, m - i]
        out[:, m] = accumulated / weights[:, 0, None]
    return out


def projected_error_scales(homogeneous: np.ndarray, scales: np.ndarray, projected: np.ndarray) -> np.ndarray:
    """R_m of the rational bound from the homogeneous derivatives, their scales and the projected derivatives.

    >>> homogeneous = np.array([[[1.0, 1.0], [1.0, 1.0]]])
    >>> projected_error_scales(homogeneous, np.abs(homogeneous), project_derivatives(homogeneous))[0, :, 0]
    array([2., 4.])
    """
    weights = np.abs(np.asarray(homogeneous[..., -1], dtype=np.float64))
    scale_a, scale_w = scales[..., :-1], scales[..., -1]
    magnitudes = np.abs(np.asarray(projected, dtype=np.float64))
    out = np.empty(magnitudes.shape)
    for m in range(magnitudes.shape[1]):
        accumulated = scale_a[:, m].copy()
        for i in range(1, m + 1):
            accumulated += comb(m, i) * (scale_w[:, i, None] * magnitudes[:, m - i] + weights[:, i, None] * out[:, m - i])
        out[:, m] = accumulated / weights[:, 0, None] + magnitudes[:, m]
    return out


# --------------------------------------------------------------------------- derivative curves
def _product(first: np.ndarray, second: np.ndarray, absolute: bool) -> np.ndarray:
    """The product f g in Bernstein form (:func:`polarcad.core.kernels.roots.bernstein_product`); ``absolute``: |f| |g|, the error scale."""
    return bernstein_product(np.abs(first), np.abs(second)) if absolute else bernstein_product(first, second)


def _hodograph(values: np.ndarray, absolute: bool) -> np.ndarray:
    degree = values.shape[0] - 1
    difference = values[1:] + values[:-1] if absolute else values[1:] - values[:-1]
    return difference * _factor(degree, 1, values.dtype == object)


def rational_derivative(homogeneous: np.ndarray, order: int, absolute: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """The m-th derivative of C = A / w as a rational Bezier curve N_m / w^(m+1) of degree (m + 1) d.

    ``homogeneous`` is ``(d + 1, k + 1)``, (w P, w), d >= 1, m >= 1. Returns the
    homogeneous control points of N_m (elevated to degree (m + 1) d, ``k``
    columns) and the Bernstein coefficients of w^(m+1). N_0 = A and
    N_m = N_(m-1)' w - m w' N_(m-1) (from C^(m-1) = N_(m-1) / w^m), each product
    by :func:`bernstein_product`: exact for Fractions. ``absolute`` runs the
    same operations on absolute values with every difference a sum (the
    scale of the float64 rounding errors).

    >>> numerator, weights = rational_derivative(np.array([[0.0, 1.0], [1.0, 1.0]]), 1)
    >>> numerator[:, 0].tolist(), weights.tolist()   # C = t: C' = 1 = (1, 1, 1) / (1, 1, 1)
    ([1.0, 1.0, 1.0], [1.0, 1.0, 1.0])
    """
    from polarcad.core.kernels.nli import elevate_kernel

    numerator, weight = homogeneous[:, :-1], homogeneous[:, -1:]
    weight_derivative = _hodograph(weight, absolute)
    power = weight
    for m in range(1, order + 1):
        left = _product(_hodograph(numerator, absolute), weight, absolute)
        right = _product(weight_derivative, numerator, absolute) * _factor(m, 1, numerator.dtype == object)
        numerator = left + right if absolute else left - right
        power = _product(power, weight, absolute)
    exact = homogeneous.dtype == object
    numerator = elevate_kernel(numerator, power.shape[0] - numerator.shape[0], exact)
    return numerator, power[:, 0]


def spline_hodograph(values: np.ndarray, knots: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray]:
    """The derivative B-spline: Q_i = d (P_(i+1) - P_i) / (t_(i+d+1) - t_(i+1)) on the knots t_1 .. t_(n+d).

    Native parameters are kept (the end knots dropped). Interior knots of
    multiplicity d come back with multiplicity d, one more than the new degree
    allows: the caller decides (the derivative may jump there).

    >>> points, knots = spline_hodograph(np.array([[0.0], [1.0], [3.0], [4.0]]), np.array([0, 0, 0, 0.5, 1, 1, 1]), 2)
    >>> points[:, 0].tolist(), knots.tolist()
    ([4.0, 4.0, 4.0], [0.0, 0.0, 0.5, 1.0, 1.0])
    """
    count = values.shape[0]
    widths = knots[degree + 1 : degree + count] - knots[1:count]
    factor = _factor(degree, 1, values.dtype == object or knots.dtype == object)
    return (values[1:] - values[:-1]) * factor / widths[:, None], knots[1:-1]
