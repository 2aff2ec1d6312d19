"""Differential geometry from derivative tables: unit tangent, principal normal, binormal, curvature, torsion.

Input is the ``(N, order + 1, dim)`` table of :func:`polarcad.core.kernels.derivatives.bezier_derivatives`
(row m = C^(m)); float64 or Fractions. Exact tables give exact Gram minors and
triple products, so curvature^2 and torsion are formed exactly and rounded once
(curvature then takes one float64 square root); the unit vectors are the exact
vectors rounded, then normalised in float64. No input checks (see
:mod:`polarcad.core.kernels`).

Formulas (any dimension unless named)::

    curvature = sqrt(sum_(i<j) (a_i b_j - a_j b_i)^2) / |a|^3           a = C', b = C''
    normal    = (b - (a.b / a.a) a) / |b - (a.b / a.a) a|                (the principal normal)
    binormal  = a x b / |a x b|                                          (3D)
    torsion   = (a x b) . c / |a x b|^2                                  (3D, c = C''')

The Gram minors a_i b_j - a_j b_i are Lagrange's identity for
|a|^2 |b|^2 - (a.b)^2 without its cancellation: each minor is one difference
of two products.
"""

from __future__ import annotations

from math import sqrt

import numpy as np

__all__ = ["curvatures", "first_nonzero", "minors_squared", "normals", "torsions", "unit"]


def _float(array: np.ndarray) -> np.ndarray:
    return np.asarray(array, dtype=np.float64) if array.dtype == object else array


def unit(vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows divided by their length (float64), and the rows whose length is 0 (indices).

    Scaled by the largest component first, so no square overflows or underflows.

    >>> unit(np.array([[3.0, 4.0], [0.0, 0.0]]))[0][0], unit(np.array([[3.0, 4.0], [0.0, 0.0]]))[1]
    (array([0.6, 0.8]), array([1]))
    """
    if vectors.dtype == object:
        largest = np.array([max((abs(x) for x in row), default=0) for row in vectors], dtype=object)
        zero = np.flatnonzero(largest == 0)
        largest[zero] = 1
        vectors = np.asarray(vectors / largest[:, None], dtype=np.float64)
    else:
        largest = np.abs(vectors).max(axis=1)
        zero = np.flatnonzero(largest == 0)
        largest = np.where(largest == 0, 1.0, largest)
        vectors = vectors / largest[:, None]
    lengths = np.sqrt(np.einsum("nc,nc->n", vectors, vectors))
    lengths[zero] = 1.0
    return vectors / lengths[:, None], zero


def first_nonzero(table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per row, the first derivative C^(m), m >= 1, that is not the zero vector, and the rows where none is.

    >>> first_nonzero(np.array([[[0.0], [0.0], [2.0]], [[0.0], [0.0], [0.0]]]))[0][:, 0].tolist()
    [2.0, 0.0]
    """
    nonzero = np.asarray((table[:, 1:] != 0).any(axis=2), dtype=bool)
    order = np.argmax(nonzero, axis=1)
    rows = np.arange(table.shape[0])
    return table[rows, 1 + order], np.flatnonzero(~nonzero.any(axis=1))


def minors_squared(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """sum_(i<j) (a_i b_j - a_j b_i)^2 per row (= |a|^2 |b|^2 - (a.b)^2 without cancellation); exact for Fractions.

    >>> minors_squared(np.array([[1.0, 0.0]]), np.array([[0.0, 2.0]])).tolist()
    [4.0]
    """
    if a.shape[1] == 3 and a.dtype != object:  # the three minors are the cross product
        cross = _cross(a, b)
        return np.einsum("nc,nc->n", cross, cross)
    total = a[:, 0] * 0
    for i in range(a.shape[1]):
        for j in range(i + 1, a.shape[1]):
            minor = a[:, i] * b[:, j] - a[:, j] * b[:, i]
            total = total + minor * minor
    return total


def curvatures(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """sqrt(minors) / |a|^3 per row (float64); rows with a = 0 come back nan (the caller names them).

    >>> curvatures(np.array([[2.0, 0.0]]), np.array([[0.0, 2.0]])).tolist()   # circle of radius 2 at speed 2
    [0.5]
    """
    if a.dtype == object:
        speed = np.einsum("nc,nc->n", a, a) if a.shape[1] else np.zeros(a.shape[0], dtype=object)
        squares = minors_squared(a, b)
        return np.array([sqrt(float(m / s**3)) if s != 0 else float("nan") for m, s in zip(squares, speed, strict=True)])
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore", under="ignore"):
        squares = np.einsum("nc,nc->n", a, a)
        result = np.sqrt(minors_squared(a, b)) / (squares * np.sqrt(squares))
        # rows where a square could overflow or underflow: again with a and b scaled by a power of 2 near max |a_i|
        redo = np.flatnonzero(~np.isfinite(result) | (squares < 2.0**-300) | (squares > 2.0**300))
        if redo.size:
            largest = np.abs(a[redo]).max(axis=1)
            scale = np.exp2(np.floor(np.log2(np.where(largest == 0, 1.0, largest))))
            a_scaled, b_scaled = a[redo] / scale[:, None], b[redo] / scale[:, None]
            speed = np.einsum("nc,nc->n", a_scaled, a_scaled)
            result[redo] = np.sqrt(minors_squared(a_scaled, b_scaled)) / (speed * np.sqrt(speed) * scale)
            result[redo[largest == 0]] = np.nan
    return result


def normals(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The principal normal per row, and the rows where it is undefined (b parallel to a, or a = 0).

    >>> normals(np.array([[1.0, 0.0]]), np.array([[3.0, -2.0]]))[0].tolist()
    [[0.0, -1.0]]
    """
    if a.dtype == object:
        dots, squares = np.einsum("nc,nc->n", a, b), np.einsum("nc,nc->n", a, a)
        safe = np.where(squares == 0, 1, squares)
        vectors, zero = unit(b - (dots / safe)[:, None] * a)
        undefined = np.union1d(zero, np.flatnonzero(np.asarray(squares == 0, dtype=bool)))
        return vectors, undefined
    tangent, stopped = unit(a)
    component = b - np.einsum("nc,nc->n", b, tangent)[:, None] * tangent
    vectors, zero = unit(component)
    flat = np.flatnonzero(minors_squared(a, b) == 0)
    return vectors, np.union1d(np.union1d(zero, stopped), flat)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The cross product a x b per row (3D): one difference of two products per component, any arithmetic."""
    return np.stack(
        [a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2], a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1
    )


def torsions(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """((a x b) . c) / |a x b|^2 per row, 3D (float64); nan where a x b = 0.

    >>> torsions(np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 1.0, 0.0]]), np.array([[0.0, 0.0, 3.0]])).tolist()
    [3.0]
    """
    cross = _cross(a, b)
    triple = np.einsum("nc,nc->n", cross, c)
    squares = np.einsum("nc,nc->n", cross, cross)
    if a.dtype == object:
        return np.array([float(t / s) if s != 0 else float("nan") for t, s in zip(triple, squares, strict=True)])
    with np.errstate(invalid="ignore", divide="ignore"):
        result = triple / squares
    result[squares == 0] = np.nan
    return result


def binormals(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(a x b) / |a x b| per row (3D), and the rows where a x b = 0.

    >>> binormals(np.array([[1.0, 0.0, 0.0]]), np.array([[0.0, 5.0, 0.0]]))[0].tolist()
    [[0.0, 0.0, 1.0]]
    """
    vectors, zero = unit(_cross(a, b))
    return vectors + 0.0, zero  # no negative zeros


__all__ += ["binormals"]
