"""Compiled (numba) versions of the float64 batch kernels of :mod:`polarcad.core.kernels.batch`: optional.

Installed with the extra ``polarcad[fast]`` (numba). :mod:`~polarcad.core.kernels.batch`
imports this module only when a float64 batch is large enough to pay for
the call (so ``import polarcad`` never imports numba) and uses it when
:data:`AVAILABLE`; without numba the functions below are plain Python (the
same code, slow: they serve the tests and the doctests) and the batch
kernels stay on numpy. ``POLARCAD_KERNELS=numpy`` in the environment, or
:func:`polarcad.core.kernels.batch.use_kernels`, forces numpy.

The functions are compiled once per machine (``cache=True``): numba writes
the machine code to ``__pycache__`` beside this file, or, where that folder
is not writable (a read-only installation), to its user-wide cache folder
(``~/.cache/numba`` on Linux); ``NUMBA_CACHE_DIR`` overrides both. Where no
cache folder is writable at all, the functions are compiled without a cache
(numba would refuse ``cache=True`` there): they work, but every process
compiles them again at its first call (0.4-1.6 s per kernel). A process
pays 1.2-1.4 s for its first compiled call even with the cache (importing
numba and decorating these functions, then loading the cached code): see
:data:`~polarcad.core.kernels.batch.COMPILED_MIN_ROWS`.

What each kernel computes
-------------------------
:func:`segments_rows` and :func:`evaluate_rows` do, one interval (one
parameter) at a time, exactly the arithmetic of the numpy kernels
:func:`~polarcad.core.kernels.batch._segments_chunk` and
:func:`~polarcad.core.kernels.batch._evaluate_chunk`: the same NLI stages
``fl(fl((1 - a) x) + fl(a y))`` at ``a``, the same powers of ``1 - b`` and ``b``
by doubling (:func:`powers`), the same basis products and binomial factors.
Only the order of the final sums of products may differ (numpy's einsum and
the BLAS matrix product choose theirs; here it is j = 0, 1, .., i). No fused
multiply-add is formed (numba compiles without ``fastmath``, so LLVM keeps
every product and sum rounded separately).

Accuracy: the same promise, by the same proof
---------------------------------------------
The proofs in the numpy kernels' docstrings count, for every term of the
exact expansion of a result, the roundings on its path: at most 3 d + 3,
whatever the order of the sums ("i additions (any order)"; "in any
summation order"). Every rounding here is one of those roundings, in the
standard model (relative, at most u = eps / 2), so the bounds hold unchanged::

    |Q_i - exact Q_i| <= gamma_(3d+3) S_i <= 4 d eps S_i,
    |C(t) - exact|   <= gamma_(3d+3) S   <= 4 d eps S.

The assumptions are the same too and are checked the same way: each kernel
writes to ``bad`` the index of every row whose basis could underflow
(0 < min(|u|, |1 - u|) < ``threshold`` = 2**(-1000 / d), as
:func:`~polarcad.core.kernels.batch._risky`) or whose result is not finite
(``x * 0.0`` is 0 for finite x and nan otherwise, so one sum per row tells
exactly), and returns their number; the caller recomputes those rows by the
NLI. Constant coordinates are filled by the caller as on the numpy path.

>>> import numpy as np
>>> values = np.array([[0.0], [1.0], [4.0]])
>>> binomials = np.array([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 2.0, 1.0]])
>>> out, bad = np.empty((2, 3, 1)), np.empty(2, dtype=np.intp)
>>> segments_rows(values, binomials, np.array([0.0, 2.0]), np.array([0.5, 1.0]), 2.0**-500, out, bad)
0
>>> out[:, :, 0]
array([[ 0. ,  0.5,  1.5],
       [12. ,  7. ,  4. ]])

Longer than 500 lines because each compiled kernel mirrors its numpy twin operation
by operation (the unrolled degrees 1 to 3 and the blocked general degree), and the mirror
is what keeps the results bit for bit: one file to read side by side with ``batch``.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from types import ModuleType
from typing import Any, TypeVar, cast

import numpy as np

__all__ = [
    "AVAILABLE",
    "SEGMENT_BLOCK",
    "evaluate",
    "evaluate_cubic",
    "evaluate_linear",
    "evaluate_quadratic",
    "evaluate_rows",
    "powers",
    "segments",
    "segments_cubic",
    "segments_linear",
    "segments_quadratic",
    "segments_rows",
]

_Function = TypeVar("_Function", bound=Callable[..., Any])


def _import_numba() -> ModuleType | None:
    """numba, or None where the extra is not installed (plain Python here; the batch kernels stay on numpy)."""
    try:
        return importlib.import_module("numba")
    except ImportError:
        return None


numba = _import_numba()

AVAILABLE = numba is not None
"""Whether numba imported, i.e. whether the functions below are compiled."""


def _compiled(function: _Function) -> _Function:
    """``numba.njit(cache=True)`` when numba is installed (without the cache where no folder is writable), else the function."""
    if numba is None:
        return function
    try:
        return cast(_Function, numba.njit(cache=True, nogil=True)(function))
    except RuntimeError:  # numba: "cannot cache function ...: no locator available" (no writable cache folder)
        return cast(_Function, numba.njit(nogil=True)(function))


@_compiled
def powers(x: float, out: np.ndarray) -> None:
    """out[j] = x^j for j = 0 .. len(out) - 1, by doubling: the product tree of :func:`batch._powers`.

    out[s] = x^(s/2) x^(s/2) for s = 2, 4, 8, .., then out[s + q] = x^q x^s:
    the same products in the same order as the numpy version (so the same
    bits), at most j - 1 roundings for x^j.

    >>> out = np.empty(6)
    >>> powers(3.0, out)
    >>> out.tolist()
    [1.0, 3.0, 9.0, 27.0, 81.0, 243.0]
    """
    count = out.shape[0]
    out[0] = 1.0
    if count > 1:
        out[1] = x
    size = 2
    while size < count:
        half = size // 2
        out[size] = out[half] * out[half]
        stop = min(2 * size, count)
        for j in range(size + 1, stop):
            out[j] = out[j - size] * out[size]
        size *= 2


SEGMENT_BLOCK = 64
"""Intervals that :func:`segments_rows` processes together (its inner loops run across them)."""


@_compiled
def segments_rows(
    values: np.ndarray, binomials: np.ndarray, a: np.ndarray, b: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray
) -> int:
    """Q_i = F[a^(d-i), b^i] of every interval into ``out`` ``(N, d + 1, k)``; returns how many rows went to ``bad``.

    ``values`` ``(d + 1, k)``, ``binomials`` ``(d + 1, d + 1)`` with C(i, j) at
    [i, j], ``a`` and ``b`` ``(N,)``, all float64 and C-contiguous; ``bad``
    ``(N,)`` integers receives the rows the caller must recompute (module
    docstring). Per interval: stage m of the NLI at a (d - m + 1 points, kept
    in one buffer and updated in place), Q_(d-m) = sum_j B^(d-m)_j(b) V^m_j as
    soon as stage m exists, Q_0 = the last stage. Within 4 d eps S_i of the
    exact control points (module docstring).

    The intervals go in blocks of :data:`SEGMENT_BLOCK`, the block the
    innermost axis of every buffer and loop (as the numpy kernel's chunk
    axis), so the compiler can use vector instructions across intervals;
    every interval still meets the same operations in the same order (the
    powers of 1 - b and b by the product tree of :func:`powers`, then the
    stages and sums above), so the same bits.

    Longer than 60 lines because it is one compiled loop nest (block, stage,
    coordinate), written as the numpy kernel's stages in one place.

    >>> out, bad = np.empty((1, 2, 1)), np.empty(1, dtype=np.intp)
    >>> segments_rows(np.array([[1.0], [3.0]]), np.ones((2, 2)), np.array([0.25]), np.array([0.75]), 2.0**-1000, out, bad)
    0
    >>> out[0, :, 0].tolist()
    [1.5, 2.5]
    """
    degree = values.shape[0] - 1
    k = values.shape[1]
    block = SEGMENT_BLOCK
    stage = np.empty((degree + 1, k, block))
    s_powers = np.empty((degree + 1, block))
    b_powers = np.empty((degree + 1, block))
    basis = np.empty((degree + 1, block))
    total = np.empty(block)
    one_minus_a = np.empty(block)
    check = np.empty(block)  # stays 0 unless a result is inf or nan (x * 0.0 is nan for those)
    count = 0
    for first in range(0, a.shape[0], block):
        rows = min(block, a.shape[0] - first)
        for r in range(rows):
            one_minus_a[r] = 1.0 - a[first + r]
            s_powers[0, r], b_powers[0, r] = 1.0, 1.0
            s_powers[1, r], b_powers[1, r] = 1.0 - b[first + r], b[first + r]
            check[r] = 0.0
        size = 2  # the product tree of powers(): x^size = x^(size/2) x^(size/2), then x^(size+q) = x^q x^size
        while size <= degree:
            half = size // 2
            for r in range(rows):
                s_powers[size, r] = s_powers[half, r] * s_powers[half, r]
                b_powers[size, r] = b_powers[half, r] * b_powers[half, r]
            for j in range(size + 1, min(2 * size, degree + 1)):
                for r in range(rows):
                    s_powers[j, r] = s_powers[j - size, r] * s_powers[size, r]
                    b_powers[j, r] = b_powers[j - size, r] * b_powers[size, r]
            size *= 2
        for j in range(degree + 1):
            for c in range(k):
                for r in range(rows):
                    stage[j, c, r] = values[j, c]
        for m in range(degree):
            i = degree - m
            for j in range(i + 1):
                binomial = binomials[i, j]
                for r in range(rows):
                    basis[j, r] = (s_powers[i - j, r] * b_powers[j, r]) * binomial
            for c in range(k):
                for r in range(rows):
                    total[r] = basis[0, r] * stage[0, c, r]
                for j in range(1, i + 1):
                    for r in range(rows):
                        total[r] += basis[j, r] * stage[j, c, r]
                for r in range(rows):
                    out[first + r, i, c] = total[r]
                    check[r] += total[r] * 0.0
            for j in range(i):
                for c in range(k):
                    for r in range(rows):
                        stage[j, c, r] = one_minus_a[r] * stage[j, c, r] + a[first + r] * stage[j + 1, c, r]
        for r in range(rows):
            for c in range(k):
                out[first + r, 0, c] = stage[0, c, r]
                check[r] += stage[0, c, r] * 0.0
            bt = b[first + r]
            smaller = min(abs(bt), abs(1.0 - bt))
            if check[r] != 0.0 or (0.0 < smaller < threshold):
                bad[count] = first + r
                count += 1
    return count


@_compiled
def evaluate_rows(scaled: np.ndarray, t: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """C(t) at every parameter into ``out`` ``(N, k)``; returns how many rows went to ``bad``.

    ``scaled`` ``(d + 1, k)`` holds C(d, i) P_i, as on the numpy path; per
    parameter the basis (1 - t)^(d-i) t^i from the two power tables, then the
    sum over i of basis_i C(d, i) P_i, i = 0 .. d. Within 4 d eps S of the
    exact value (module docstring).

    >>> out, bad = np.empty((2, 1)), np.empty(2, dtype=np.intp)
    >>> evaluate_rows(np.array([[0.0], [2.0], [4.0]]), np.array([0.5, 2.0]), 2.0**-500, out, bad)
    0
    >>> out[:, 0].tolist()
    [1.5, 12.0]
    """
    degree = scaled.shape[0] - 1
    k = scaled.shape[1]
    s_powers = np.empty(degree + 1)
    t_powers = np.empty(degree + 1)
    basis = np.empty(degree + 1)
    count = 0
    for row in range(t.shape[0]):
        tt = t[row]
        one_minus_t = 1.0 - tt
        powers(one_minus_t, s_powers)
        powers(tt, t_powers)
        for i in range(degree + 1):
            basis[i] = s_powers[degree - i] * t_powers[i]
        check = 0.0
        for c in range(k):
            total = basis[0] * scaled[0, c]
            for i in range(1, degree + 1):
                total += basis[i] * scaled[i, c]
            out[row, c] = total
            check += total * 0.0
        smaller = min(abs(tt), abs(one_minus_t))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def segments_cubic(values: np.ndarray, a: np.ndarray, b: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`segments_rows` at degree 3, unrolled: the same products and sums in the same order (the same bits).

    Products by 1 (the binomials C(3, 0) = C(3, 3) = 1, the powers x^0 = 1)
    are exact and left out; everything else is term for term the general
    kernel's arithmetic, so the bound 4 d eps S_i holds as proved there.

    >>> out, bad = np.empty((1, 4, 1)), np.empty(1, dtype=np.intp)
    >>> segments_cubic(np.array([[0.0], [0.0], [0.0], [1.0]]), np.array([0.0]), np.array([0.5]), 2.0**-333, out, bad)
    0
    >>> out[0, :, 0].tolist()
    [0.0, 0.0, 0.0, 0.125]
    """
    k = values.shape[1]
    count = 0
    for row in range(a.shape[0]):
        at, bt = a[row], b[row]
        ma, s = 1.0 - at, 1.0 - bt
        s2, b2 = s * s, bt * bt
        s3, b3 = s * s2, bt * b2
        c31, c32 = (s2 * bt) * 3.0, (s * b2) * 3.0
        c21 = (s * bt) * 2.0
        check = 0.0
        for c in range(k):
            p0, p1, p2, p3 = values[0, c], values[1, c], values[2, c], values[3, c]
            q3 = s3 * p0 + c31 * p1 + c32 * p2 + b3 * p3
            v0, v1, v2 = ma * p0 + at * p1, ma * p1 + at * p2, ma * p2 + at * p3
            q2 = s2 * v0 + c21 * v1 + b2 * v2
            w0, w1 = ma * v0 + at * v1, ma * v1 + at * v2
            q1 = s * w0 + bt * w1
            q0 = ma * w0 + at * w1
            out[row, 0, c] = q0
            out[row, 1, c] = q1
            out[row, 2, c] = q2
            out[row, 3, c] = q3
            check += q0 * 0.0 + q1 * 0.0 + q2 * 0.0 + q3 * 0.0
        smaller = min(abs(bt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def evaluate_cubic(scaled: np.ndarray, t: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`evaluate_rows` at degree 3, unrolled (products by 1 left out: exact); the same bound.

    >>> out, bad = np.empty((1, 1)), np.empty(1, dtype=np.intp)
    >>> evaluate_cubic(np.array([[0.0], [0.0], [0.0], [1.0]]), np.array([0.5]), 2.0**-333, out, bad)
    0
    >>> out[0, 0]
    np.float64(0.125)
    """
    k = scaled.shape[1]
    count = 0
    for row in range(t.shape[0]):
        tt = t[row]
        s = 1.0 - tt
        s2, t2 = s * s, tt * tt
        b0, b1, b2, b3 = s * s2, s2 * tt, s * t2, tt * t2
        check = 0.0
        for c in range(k):
            value = b0 * scaled[0, c] + b1 * scaled[1, c] + b2 * scaled[2, c] + b3 * scaled[3, c]
            out[row, c] = value
            check += value * 0.0
        smaller = min(abs(tt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def segments_linear(values: np.ndarray, a: np.ndarray, b: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`segments_rows` at degree 1, unrolled (the same bits; see :func:`segments_cubic`).

    >>> out, bad = np.empty((1, 2, 1)), np.empty(1, dtype=np.intp)
    >>> segments_linear(np.array([[1.0], [3.0]]), np.array([0.25]), np.array([0.75]), 2.0**-1000, out, bad)
    0
    >>> out[0, :, 0].tolist()
    [1.5, 2.5]
    """
    k = values.shape[1]
    count = 0
    for row in range(a.shape[0]):
        at, bt = a[row], b[row]
        ma, s = 1.0 - at, 1.0 - bt
        check = 0.0
        for c in range(k):
            p0, p1 = values[0, c], values[1, c]
            q1 = s * p0 + bt * p1
            q0 = ma * p0 + at * p1
            out[row, 0, c] = q0
            out[row, 1, c] = q1
            check += q0 * 0.0 + q1 * 0.0
        smaller = min(abs(bt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def segments_quadratic(values: np.ndarray, a: np.ndarray, b: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`segments_rows` at degree 2, unrolled (the same bits; see :func:`segments_cubic`).

    >>> out, bad = np.empty((1, 3, 1)), np.empty(1, dtype=np.intp)
    >>> segments_quadratic(np.array([[0.0], [1.0], [4.0]]), np.array([2.0]), np.array([1.0]), 2.0**-500, out, bad)
    0
    >>> out[0, :, 0].tolist()
    [12.0, 7.0, 4.0]
    """
    k = values.shape[1]
    count = 0
    for row in range(a.shape[0]):
        at, bt = a[row], b[row]
        ma, s = 1.0 - at, 1.0 - bt
        s2, b2 = s * s, bt * bt
        c21 = (s * bt) * 2.0
        check = 0.0
        for c in range(k):
            p0, p1, p2 = values[0, c], values[1, c], values[2, c]
            q2 = s2 * p0 + c21 * p1 + b2 * p2
            v0, v1 = ma * p0 + at * p1, ma * p1 + at * p2
            q1 = s * v0 + bt * v1
            q0 = ma * v0 + at * v1
            out[row, 0, c] = q0
            out[row, 1, c] = q1
            out[row, 2, c] = q2
            check += q0 * 0.0 + q1 * 0.0 + q2 * 0.0
        smaller = min(abs(bt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def evaluate_linear(scaled: np.ndarray, t: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`evaluate_rows` at degree 1, unrolled; the same bound.

    >>> out, bad = np.empty((1, 1)), np.empty(1, dtype=np.intp)
    >>> evaluate_linear(np.array([[1.0], [3.0]]), np.array([0.25]), 2.0**-1000, out, bad)
    0
    >>> out[0, 0]
    np.float64(1.5)
    """
    k = scaled.shape[1]
    count = 0
    for row in range(t.shape[0]):
        tt = t[row]
        s = 1.0 - tt
        check = 0.0
        for c in range(k):
            value = s * scaled[0, c] + tt * scaled[1, c]
            out[row, c] = value
            check += value * 0.0
        smaller = min(abs(tt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


@_compiled
def evaluate_quadratic(scaled: np.ndarray, t: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """:func:`evaluate_rows` at degree 2, unrolled; the same bound.

    >>> out, bad = np.empty((1, 1)), np.empty(1, dtype=np.intp)
    >>> evaluate_quadratic(np.array([[0.0], [2.0], [4.0]]), np.array([2.0]), 2.0**-500, out, bad)
    0
    >>> out[0, 0]
    np.float64(12.0)
    """
    k = scaled.shape[1]
    count = 0
    for row in range(t.shape[0]):
        tt = t[row]
        s = 1.0 - tt
        b0, b1, b2 = s * s, s * tt, tt * tt
        check = 0.0
        for c in range(k):
            value = b0 * scaled[0, c] + b1 * scaled[1, c] + b2 * scaled[2, c]
            out[row, c] = value
            check += value * 0.0
        smaller = min(abs(tt), abs(s))
        if check != 0.0 or (0.0 < smaller < threshold):
            bad[count] = row
            count += 1
    return count


_SEGMENTS_UNROLLED = {1: segments_linear, 2: segments_quadratic, 3: segments_cubic}
_EVALUATE_UNROLLED = {1: evaluate_linear, 2: evaluate_quadratic, 3: evaluate_cubic}


def segments(
    values: np.ndarray, binomials: np.ndarray, a: np.ndarray, b: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray
) -> int:
    """The compiled segments of every interval: the unrolled kernel at degree 1 .. 3, else :func:`segments_rows`.

    Arguments and result as :func:`segments_rows`.

    >>> out, bad = np.empty((1, 2, 1)), np.empty(1, dtype=np.intp)
    >>> segments(np.array([[1.0], [3.0]]), np.ones((2, 2)), np.array([0.0]), np.array([0.5]), 2.0**-1000, out, bad)
    0
    >>> out[0, :, 0].tolist()
    [1.0, 2.0]
    """
    degree = values.shape[0] - 1
    if degree in _SEGMENTS_UNROLLED:
        return int(_SEGMENTS_UNROLLED[degree](values, a, b, threshold, out, bad))
    return int(segments_rows(values, binomials, a, b, threshold, out, bad))


def evaluate(scaled: np.ndarray, t: np.ndarray, threshold: float, out: np.ndarray, bad: np.ndarray) -> int:
    """The compiled values at every parameter: the unrolled kernel at degree 1 .. 3, else :func:`evaluate_rows`.

    Arguments and result as :func:`evaluate_rows`.

    >>> out, bad = np.empty((1, 1)), np.empty(1, dtype=np.intp)
    >>> evaluate(np.array([[1.0], [3.0]]), np.array([0.5]), 2.0**-1000, out, bad)
    0
    >>> out[0, 0]
    np.float64(2.0)
    """
    degree = scaled.shape[0] - 1
    if degree in _EVALUATE_UNROLLED:
        return int(_EVALUATE_UNROLLED[degree](scaled, t, threshold, out, bad))
    return int(evaluate_rows(scaled, t, threshold, out, bad))
