"""Vectorised kernels: one curve, many parameters or many intervals at once.

Two public functions, with fixed layouts:

* :func:`segments` ``(d + 1, k)`` values, ``(N,)`` starts and ends ->
  ``(N, d + 1, k)``, the control points Q_i = F[a^(d-i), b^i] of every piece;
* :func:`evaluate` ``(d + 1, k)`` values, ``(N,)`` parameters -> ``(N, k)``.

Results are C-contiguous. ``k`` is the dimension, or dimension + 1 for the
homogeneous points of a rational curve.

Exact (``dtype=object``, :class:`fractions.Fraction`) arrays run the nested
linear interpolation of :mod:`polarcad.core.kernels.nli` unchanged: every row is
the exact answer (no input checks: see :mod:`polarcad.core.kernels`). float64 arrays run the fast kernels below, which process
the N intervals or parameters in chunks of a few hundred to a few thousand
(so the temporaries stay in cache), with the chunk axis contiguous and no
Python loop over intervals (the loops are over the degree and the chunks).

Accuracy promise (float64), kept by the fast kernels
----------------------------------------------------
For every control point of every piece, ``|Q_i - exact Q_i| <= 4 d eps S_i``
(eps = 2**-52), S_i the running-error scale of
:func:`polarcad.core.kernels.nli.error_scale` (the NLI on |P| with weights
|1 - u|, |u|), for any real a, b (inside [0, 1], reversed, extrapolated,
tiny); and for every value, ``|C(t) - exact| <= 4 d eps S`` with
S = sum_i C(d, i) |1 - t|^(d-i) |t|^i |P_i|. The derivations are in the
docstrings of :func:`_segments_chunk` and :func:`_evaluate_chunk`; both count
roundings on every term of the exact expansion of the result, so the bound
scales with the same S as the NLI's own bound. No step goes through the power
basis. The analysis assumes no underflow or overflow in the Bernstein basis
values the kernels form; parameters where that could happen (|u| or |1 - u|
nonzero but below 2**(-1000 / d)) and rows whose result is not finite are
recomputed by the NLI, so the fast kernels never turn a representable result
into 0, inf or nan where the NLI would not.

Constant coordinates, bit for bit
---------------------------------
A coordinate in which every control point has the same value c (a constant
curve, a planar curve in z = c, the weight column of equal weights) comes back
as c exactly in every row, as the NLI gives it: the basis values sum to 1 only
to within rounding (partition of unity is not exact in float64), so the fast
kernels would otherwise return 0.9999999999999999 for c = 1. Such columns are
found once per call (one comparison of the ``(d + 1, k)`` values) and filled
with c; the exact value there is c, so the bounds above hold trivially.

Compiled kernels (optional)
---------------------------
Where numba is installed (the extra ``polarcad[fast]``), float64 batches of
degree 1 .. :data:`MAX_COMPILED_DEGREE` (segments) or 1 ..
:data:`MAX_COMPILED_EVALUATE_DEGREE` (evaluate) can run the compiled kernels
of :mod:`polarcad.core.kernels.compiled`: the same arithmetic one row at a
time, the same bounds by the same proof, the same fallback rows (recomputed
by the NLI) and the same constant columns. Segments are bit-identical to the
numpy kernels; values are within the same bound but may differ from numpy's
in the last bits (numpy's matrix product sums in its own order).

Which kernels run is :func:`use_kernels`' choice, initially the environment
variable ``POLARCAD_KERNELS`` (read at import; ``auto`` when unset):

* ``auto``: the compiled kernels for batches of at least
  :data:`COMPILED_MIN_ROWS` rows where numba imports, numpy otherwise. The
  first compiled batch of a process costs 1.2-1.4 s once (importing numba
  and decorating the kernels about 0.7 s, then the first call loading the
  machine code numba cached on the machine's first run, about 0.6 s; that
  first run compiles instead, 0.4-1.6 s per kernel; measured on a shared
  2-core machine), so smaller batches stay on numpy and never import numba:
  a process that only makes small batches pays nothing for the extra;
* ``numpy``: always the numpy kernels; numba is never imported;
* ``compiled``: the compiled kernels for every batch of their degrees, however
  small (numba required: :class:`~polarcad.errors.MissingDependencyError`
  without it), for a process that makes many small batches.

Any other value of ``POLARCAD_KERNELS`` raises
:class:`~polarcad.errors.InvalidParameterError` at the first float64 batch
(not at import).

Longer than 500 lines because the numpy kernels, their chunking and the choice of
the compiled kernels (which take the same chunks, rows and fallbacks) are one unit: the
dispatch must see the numpy path's risky-row rule to stay bit for bit.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from functools import cache
from math import comb
from types import ModuleType

import numpy as np
from numpy.lib.stride_tricks import as_strided

from polarcad.core.kernels import nli as _nli
from polarcad.errors import InvalidParameterError

__all__ = [
    "evaluate",
    "segments",
    "use_kernels",
    "COMPILED_MIN_ROWS",
    "MAX_COMPILED_DEGREE",
    "MAX_COMPILED_EVALUATE_DEGREE",
    "MAX_FAST_DEGREE",
]

MAX_FAST_DEGREE = 128
"""Above this degree the float64 kernels fall back to the (O(d^3)) NLI, chunked."""

_CACHE_BYTES = 1 << 21
"""Working-set budget of one chunk: about the per-core L2 of a current x86 core.

Chunks trade the numpy call overhead (a few microseconds per call, a few
dozen calls per chunk) against cache misses; the clamps below keep a chunk
between a few hundred and a few thousand items.
"""


@cache
def _binomials(degree: int) -> np.ndarray:
    """C(i, j) for 0 <= j <= i <= degree as float64, ``(degree + 1, degree + 1, 1)``.

    Exact for degree <= 56 (every C(i, j) < 2**53); above, each is the nearest
    float64 (one more rounding, counted in the bounds below).
    """
    table = np.zeros((degree + 1, degree + 1, 1))
    for i in range(degree + 1):
        for j in range(i + 1):
            table[i, j, 0] = float(comb(i, j))
    table.setflags(write=False)
    return table


def _chunk_size(bytes_per_item: int, lowest: int, highest: int) -> int:
    size = _CACHE_BYTES // max(bytes_per_item, 1)
    return int(min(highest, max(lowest, 1 << max(size.bit_length() - 1, 0))))


def _risky(u: np.ndarray, one_minus_u: np.ndarray, degree: int) -> np.ndarray:
    """Parameters whose Bernstein basis values could underflow: 0 < min(|u|, |1 - u|) < 2**(-1000 / d).

    When |u| and |1 - u| are each 0 or at least that threshold (one of them is
    at least 1/2), every product |1 - u|^p |u|^q with p + q <= d is 0 or at
    least 2**-1000: the basis values are normal floats and every rounding is
    relative (the standard model). u == 0 and u == 1 are exact and safe.
    """
    smaller = np.minimum(np.abs(u), np.abs(one_minus_u))
    return (smaller < 2.0 ** (-1000.0 / degree)) & (smaller > 0)


def _bad_rows(block: np.ndarray, risky: np.ndarray) -> np.ndarray:
    """Indices of the rows of ``block`` (chunk first) that are risky or not finite."""
    if np.isfinite(np.add.reduce(block, axis=None)):  # one cheap sum: finite unless a row is not
        return np.flatnonzero(risky)
    finite = np.isfinite(block.reshape(block.shape[0], -1)).all(axis=1)
    return np.flatnonzero(risky | ~finite)


def _powers(x: np.ndarray, out: np.ndarray) -> np.ndarray:
    """out[j] = x^j for j = 0 .. len(out) - 1, by doubling: out[p + r] = x^p x^r.

    Two numpy calls per doubling instead of one per power. Any product tree of
    j factors has j - 1 multiplications, so x^j carries at most j - 1
    roundings, exactly as with repeated multiplication.
    """
    count = out.shape[0]
    out[0] = 1.0
    if count > 1:
        out[1] = x
    size = 2
    while size < count:
        half = size // 2
        np.multiply(out[half], out[half], out=out[size])  # x^size
        stop = min(2 * size, count)
        if stop > size + 1:
            np.multiply(out[1 : stop - size], out[size], out=out[size + 1 : stop])
        size *= 2
    return out


def _keep_constant_columns(values: np.ndarray, out: np.ndarray) -> np.ndarray:
    """Fill the columns (last axis) of ``out`` where every control point has one value with that value.

    The exact result there is that value (partition of unity); the float64
    basis sums to 1 only to within rounding. ``values`` is ``(d + 1, k)``.
    """
    constant = (values == values[0]).all(axis=0)
    if constant.any():
        out[..., constant] = values[0, constant]
    return out


MAX_COMPILED_DEGREE = 32
"""Highest degree the compiled segments kernel takes (measured faster than numpy up to there; above, numpy)."""

MAX_COMPILED_EVALUATE_DEGREE = 3
"""Highest degree the compiled evaluate kernel takes (the unrolled ones; above, numpy's BLAS product is as fast)."""

COMPILED_MIN_ROWS = 50_000
"""Fewest intervals or parameters for which ``auto`` sends a batch to the compiled kernels.

Warm, the compiled kernels beat numpy from 8 rows on (degree 3: segments
5-10x, evaluate 3-3.5x); the threshold is there for the one-off cost of the
first compiled call in a process (1.2-1.4 s, module docstring): below it a
batch takes numpy at most a few milliseconds (degree 3: segments about 5 ms,
evaluate about 1 ms at 50,000 rows), so a process of small batches never
imports numba. ``use_kernels("compiled")`` ignores it.
"""

_KERNEL_CHOICES = ("auto", "numpy", "compiled")
_kernels = os.environ.get("POLARCAD_KERNELS", "auto").strip().lower() or "auto"


def use_kernels(choice: str) -> str:
    """Choose the float64 batch kernels: ``"auto"`` (default), ``"numpy"`` or ``"compiled"``; returns the previous choice.

    ``"auto"`` runs the compiled kernels where numba imports and the batch is
    large enough (module docstring), numpy otherwise; ``"numpy"`` never
    imports numba; ``"compiled"`` requires numba (a missing numba raises
    :class:`~polarcad.errors.MissingDependencyError`). The environment
    variable ``POLARCAD_KERNELS`` sets the initial choice.

    >>> previous = use_kernels("numpy")
    >>> use_kernels(previous)
    'numpy'
    """
    global _kernels
    name = str(choice).strip().lower()
    if name not in _KERNEL_CHOICES:
        raise InvalidParameterError(f"use_kernels: expected one of {', '.join(_KERNEL_CHOICES)}, got {choice!r}")
    if name == "compiled":
        _load_compiled(required=True)
    previous, _kernels = _kernels, name
    return previous


def _load_compiled(required: bool = False) -> ModuleType | None:
    """polarcad.core.kernels.compiled if numba imports, else None (or MissingDependencyError when ``required``)."""
    from polarcad.core.kernels import compiled

    if compiled.AVAILABLE:
        return compiled
    if required:
        from polarcad.errors import MissingDependencyError

        raise MissingDependencyError("compiled kernels: expected numba (pip install polarcad[fast]), got no module named numba")
    return None


def _compiled_kernels(degree: int, count: int, highest: int) -> ModuleType | None:
    """The compiled module when this batch should use it, else None (the numpy kernels)."""
    if _kernels not in _KERNEL_CHOICES:
        raise InvalidParameterError(f"POLARCAD_KERNELS: expected one of {', '.join(_KERNEL_CHOICES)}, got {_kernels!r}")
    if _kernels == "numpy" or degree > highest or (_kernels == "auto" and count < COMPILED_MIN_ROWS):
        return None
    return _load_compiled(required=_kernels == "compiled")


def _kernel_array(array: np.ndarray) -> np.ndarray:
    """``array`` as a writable C-contiguous float64 array (a copy only if it is not one already).

    numba compiles one machine-code version per argument type, and a read-only
    array (a curve's frozen control points, a user's frozen parameters) is
    another type: without this, each kernel would be compiled (and cached)
    twice.
    """
    array = np.ascontiguousarray(array, dtype=np.float64)
    return array if array.flags.writeable else array.copy()


@cache
def _binomial_matrix(degree: int) -> np.ndarray:
    """:func:`_binomials` as a C-contiguous ``(degree + 1, degree + 1)`` array, for the compiled kernels."""
    return np.ascontiguousarray(_binomials(degree)[:, :, 0])


# --------------------------------------------------------------------------- NLI (reference) paths
def _nli_segments(values: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Q_i = F[a^(d-i), b^i] by the NLI of :func:`polarcad.core.kernels.nli.segment_kernel`: ``(N, d + 1, k)``."""
    count = starts.shape[0]
    result = _nli.segment_kernel(values[:, :, None], starts, ends)
    result = np.broadcast_to(result, (values.shape[0], values.shape[1], count))
    return np.ascontiguousarray(np.moveaxis(result, -1, 0))


def _nli_evaluate(values: np.ndarray, parameters: np.ndarray) -> np.ndarray:
    """De Casteljau's algorithm at every parameter: ``(N, k)``."""
    result = _nli.evaluate_kernel(values[:, :, None], parameters)
    return np.ascontiguousarray(np.moveaxis(np.broadcast_to(result, (values.shape[1], parameters.shape[0])), -1, 0))


def _nli_chunked(kernel: Callable[..., np.ndarray], values: np.ndarray, *parameters: np.ndarray, out: np.ndarray, chunk: int) -> np.ndarray:
    for start in range(0, out.shape[0], chunk):
        stop = min(start + chunk, out.shape[0])
        out[start:stop] = kernel(values, *(p[start:stop] for p in parameters))
    return out


# --------------------------------------------------------------------------- segments
def _segments_chunk(points: np.ndarray, a: np.ndarray, b: np.ndarray, work: _SegmentWork, out: np.ndarray) -> None:
    """The control points of ``n`` pieces in ``out`` ``(n, d + 1, k)``, in O(d^2 k) per piece.

    The algorithm
    -------------
    Write V^m_j = F[a^m, 0^(d-m-j), 1^j] (j = 0 .. d - m) for stage m of the
    NLI at ``a``, and B^i_j(b) = C(i, j) (1 - b)^(i-j) b^j. Since F is
    multi-affine, giving the i remaining arguments the value b expands them in
    the Bernstein basis of degree i::

        Q_i = F[a^(d-i), b^i] = sum_(j=0..i) B^i_j(b) V^(d-i)_j.

    The stages at ``a`` are the NLI of :mod:`polarcad.core.kernels.nli` (the same
    ``fl(fl((1 - a) x) + fl(a y))`` per point, (d + 1) d / 2 of them; one
    einsum per stage over the pairs of consecutive points), one stage per step
    of the loop, so only the current stage is kept; Q_(d-m) is formed as soon
    as stage m exists. The basis values are the powers of 1 - b and b
    (:func:`_powers`) times the binomials. The NLI's second half (i stages at
    b for every i, O(d^3) lerps) is replaced by d + 1 sums of products (one
    einsum each): O(d^2) work per piece instead of O(d^3). Q_0 = F[a^d] is the
    last NLI stage itself; a row with b == 1 (b == 0) is the last (first)
    point of each stage: the same bits as the NLI in both cases.

    Why ``|Q_i - exact Q_i| <= 4 d eps S_i`` holds
    -----------------------------------------------
    Expand Q_i exactly as a sum of terms, each a product of d factors, each
    factor one of 1 - a, a, 1 - b, b (d - i of them a's, i of them b's),
    times one P_j; S_i is the same sum with every factor and P_j replaced by its
    absolute value (exactly :func:`~polarcad.core.kernels.nli.error_scale`, the NLI
    on |P| with weights |1 - u|, |u|). Let u = eps / 2 be the unit roundoff.
    Every operation below rounds once, relatively, by at most u (the standard
    model: the basis is kept away from underflow, see :func:`_risky`; rows
    that overflow are recomputed by the NLI; products with the points are
    assumed not to underflow, as in the NLI's own bound), so each computed
    term carries a factor prod (1 + delta_r) over the roundings r met on its
    path:

    * V^(d-i)_j: d - i NLI stages, each ``fl(fl(fl(1 - a) x) + fl(a y))``, at
      most 3 roundings per stage: 3 (d - i);
    * B^i_j(b): fl(1 - b) enters i - j times, the powers cost at most
      (i - j - 1) + (j - 1) products, then one product of the two powers and
      one by the binomial: at most 2 i + 1 (one more above degree 56, where
      the binomial itself is rounded);
    * the product B V: 1; the sum of i + 1 products: i additions (any order).

    Every path meets at most 3 (d - i) + (2 i + 1) + 1 + i = 3 d + 2 roundings
    (3 d + 3 above degree 56), so |computed - exact| <= gamma_(3d+3) S_i with
    gamma_n = n u / (1 - n u), i.e. at most about (1.5 d + 1.5) eps S_i, below
    4 d eps S_i for every d >= 1 (at d = 1: 3 eps against 4 eps). The margin
    is left for the rational projection that the caller makes. All
    factors enter with their own signs, so the bound needs no assumption on a
    or b (reversed, extrapolated and tiny intervals alike); in particular
    nothing here is a power-basis coefficient (whose cancellation grows like
    2**d).
    """
    degree = points.shape[0] - 1
    n = a.shape[0]
    binomials = _binomials(degree)
    weights = work.weights[:, :n]  # (1 - a, a): the two weights of every NLI step at a
    np.subtract(1.0, a, out=weights[0])
    weights[1] = a
    s_powers = _powers(1.0 - b, work.s_powers[:, :n])
    b_powers = _powers(b, work.b_powers[:, :n])
    basis = work.basis[:, :n]
    rows = work.rows[:, :, :n]
    stages = (work.stages[0][:, :, :n], work.stages[1][:, :, :n])
    pairs = (work.pairs[0][..., :n], work.pairs[1][..., :n])
    current, current_pairs = work.polygon[..., :n], work.polygon_pairs[..., :n]
    for m in range(degree):
        i = degree - m  # stage m of the NLI at a has i + 1 points: V^m_0 .. V^m_i
        # Q_i = sum_j B^i_j(b) V^m_j, B^i_j(b) = C(i, j) (1 - b)^(i-j) b^j
        np.multiply(s_powers[i::-1], b_powers[: i + 1], out=basis[: i + 1])
        np.multiply(basis[: i + 1], binomials[i, : i + 1], out=basis[: i + 1])
        np.einsum("jn,jcn->cn", basis[: i + 1], current[: i + 1], out=rows[i])
        # stage m + 1: V^(m+1)_j = (1 - a) V^m_j + a V^m_(j+1), both windows in one einsum
        np.einsum("qn,jqcn->jcn", weights, current_pairs[:i], out=stages[m % 2][:i])
        current, current_pairs = stages[m % 2], pairs[m % 2]
    rows[0] = current[0]  # stage d is F[a^d], and B^0_0 = 1: Q_0 has the NLI's own bits
    out[...] = rows.transpose(2, 0, 1)


class _SegmentWork:
    """The buffers of :func:`_segments_chunk` for chunks of up to ``chunk`` pieces, allocated once per call.

    ``pairs[s][j, q]`` is a view of ``stages[s][j + q]`` (q = 0, 1): the two
    points of every NLI step, so one einsum makes a whole stage.
    """

    def __init__(self, points: np.ndarray, chunk: int) -> None:
        degree, k = points.shape[0] - 1, points.shape[1]
        shape = (degree + 1, k, chunk)
        self.s_powers = np.empty((degree + 1, chunk))
        self.b_powers = np.empty((degree + 1, chunk))
        self.basis = np.empty((degree + 1, chunk))
        self.weights = np.empty((2, chunk))
        self.rows = np.empty(shape)
        self.stages = (np.empty(shape), np.empty(shape))
        self.pairs = tuple(_pairs(stage) for stage in self.stages)
        self.polygon = np.broadcast_to(points[:, :, None], shape)
        self.polygon_pairs = _pairs(self.polygon)


def _pairs(stage: np.ndarray) -> np.ndarray:
    """The read-only view ``(len - 1, 2, ...)`` of consecutive rows (j, j + 1) of ``stage``."""
    return as_strided(stage, (stage.shape[0] - 1, 2, *stage.shape[1:]), (stage.strides[0], *stage.strides), writeable=False)


def segments(values: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Q_i = F[a^(d-i), b^i] per interval: ``(d + 1, k)``, ``(N,)``, ``(N,)`` -> ``(N, d + 1, k)``.

    Object (Fraction) arrays: the NLI, exact. float64: :func:`_segments_chunk`
    chunk by chunk, within ``4 d eps S_i`` of the exact control points (see
    the module docstring); rows the fast kernel cannot vouch for (the basis
    at b could underflow, or the result is not finite) are recomputed by the
    NLI, so overflow is reported exactly where the NLI overflows. A
    coordinate that is constant over the control points is that constant in
    every control point of every piece, bit for bit.

    >>> segments(np.array([[0.0], [1.0], [4.0]]), np.array([0.0, 2.0]), np.array([0.5, 1.0]))[:, :, 0]
    array([[ 0. ,  0.5,  1.5],
           [12. ,  7. ,  4. ]])
    """
    degree = values.shape[0] - 1
    count = starts.shape[0]
    if values.dtype == object or starts.dtype == object or ends.dtype == object:
        return _nli_segments(values, starts, ends)
    values = np.ascontiguousarray(values, dtype=np.float64)
    k = values.shape[1]
    out = np.empty((count, degree + 1, k))
    if count == 0:
        return out
    if degree == 0:
        out[...] = values[None]  # a constant curve: every piece is the point P_0
        return out
    if degree > MAX_FAST_DEGREE:
        chunk = _chunk_size(8 * (degree + 1) * (degree + 2) * k, 16, 4096)
        return _keep_constant_columns(values, _nli_chunked(_nli_segments, values, starts, ends, out=out, chunk=chunk))
    compiled = _compiled_kernels(degree, count, MAX_COMPILED_DEGREE)
    if compiled is not None:
        a, b = _kernel_array(starts), _kernel_array(ends)
        bad = np.empty(count, dtype=np.intp)
        with np.errstate(over="ignore", invalid="ignore", under="ignore"):
            threshold = 2.0 ** (-1000.0 / degree)
            rows = bad[: compiled.segments(_kernel_array(values), _binomial_matrix(degree), a, b, threshold, out, bad)]
            if rows.size:
                out[rows] = _nli_segments(values, a[rows], b[rows])
        return _keep_constant_columns(values, out)
    chunk = _chunk_size(8 * (degree + 1) * (3 * k + 3), 512, 4096)
    work = _SegmentWork(values, min(chunk, count))
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        for start in range(0, count, chunk):
            stop = min(start + chunk, count)
            a = np.ascontiguousarray(starts[start:stop], dtype=np.float64)
            b = np.ascontiguousarray(ends[start:stop], dtype=np.float64)
            block = out[start:stop]
            _segments_chunk(values, a, b, work, block)
            rows = _bad_rows(block, _risky(b, 1.0 - b, degree))
            if rows.size:
                block[rows] = _nli_segments(values, a[rows], b[rows])
    return _keep_constant_columns(values, out)


# --------------------------------------------------------------------------- evaluate
def _evaluate_chunk(scaled: np.ndarray, t: np.ndarray, work: dict[str, np.ndarray], out: np.ndarray) -> None:
    """C(t) for ``n`` parameters in ``out`` ``(n, k)``: the Bernstein basis, then one matrix product.

    ``scaled`` holds C(d, i) P_i (the binomials folded into the control points
    once per call). The kernel forms (1 - t)^(d-i) t^i from the powers of
    1 - t and t (:func:`_powers`), then ``out = basis^T @ scaled`` (np.matmul,
    one BLAS call per chunk): O(d) work per parameter for the basis and O(d k)
    for the product, against the O(d^2 k) of de Casteljau's algorithm.

    Why ``|C(t) - exact| <= 4 d eps S`` holds, S = sum_i C(d, i) |1 - t|^(d-i)
    |t|^i |P_i|: with u = eps / 2 the unit roundoff, the term of P_i meets
    fl(1 - t) d - i times, (d - i - 1) + (i - 1) products for the two powers,
    one product of the powers and one for C(d, i) P_i (the binomial itself is
    exact up to degree 56, else one more): at most 2 d + 2 roundings, every
    one relative because each term is a single product (no sum, so no
    cancellation, whatever the signs of t and 1 - t; underflow is excluded by
    :func:`_risky`). The matrix product adds the d + 1 terms with error at most
    gamma_(d+1) times the sum of their magnitudes, in any summation order, with
    or without FMA. Together: gamma_(3d+3) S, at most about (1.5 d + 1.5) eps S,
    below 4 d eps S for every d >= 1.
    """
    n = t.shape[0]
    s_powers = _powers(1.0 - t, work["s"][:, :n])
    t_powers = _powers(t, work["t"][:, :n])
    basis = work["basis"][:, :n]
    np.multiply(s_powers[::-1], t_powers, out=basis)
    np.matmul(basis.T, scaled, out=out)


def evaluate(values: np.ndarray, parameters: np.ndarray) -> np.ndarray:
    """The curve at every parameter: ``(d + 1, k)`` values, ``(N,)`` -> ``(N, k)``.

    Object (Fraction) arrays: de Casteljau's algorithm, exact. float64:
    :func:`_evaluate_chunk` chunk by chunk, within ``4 d eps S`` of the exact
    value (module docstring); parameters where the basis could underflow, and
    results that are not finite, are recomputed by de Casteljau's algorithm.
    A coordinate that is constant over the control points is that constant in
    every row, bit for bit (a constant curve evaluates to its point).

    >>> evaluate(np.array([[0.0], [1.0], [4.0]]), np.array([0.0, 0.5, 2.0]))[:, 0]
    array([ 0. ,  1.5, 12. ])
    """
    degree = values.shape[0] - 1
    count = parameters.shape[0]
    if values.dtype == object or parameters.dtype == object:
        return _nli_evaluate(values, parameters)
    values = np.ascontiguousarray(values, dtype=np.float64)
    k = values.shape[1]
    out = np.empty((count, k))
    if count == 0:
        return out
    if degree == 0:
        out[...] = values[0]  # a constant curve (keeping the sign of a zero)
        return out
    if degree > MAX_FAST_DEGREE:
        chunk = _chunk_size(8 * (degree + 1) * k, 64, 8192)
        return _keep_constant_columns(values, _nli_chunked(_nli_evaluate, values, parameters, out=out, chunk=chunk))
    compiled = _compiled_kernels(degree, count, MAX_COMPILED_EVALUATE_DEGREE)
    if compiled is not None:
        t = _kernel_array(parameters)
        bad = np.empty(count, dtype=np.intp)
        with np.errstate(over="ignore", invalid="ignore", under="ignore"):
            scaled = np.ascontiguousarray(_binomials(degree)[degree] * values)
            rows = bad[: compiled.evaluate(scaled, t, 2.0 ** (-1000.0 / degree), out, bad)]
            if rows.size:
                out[rows] = _nli_evaluate(values, t[rows])
        return _keep_constant_columns(values, out)
    chunk = _chunk_size(8 * (3 * (degree + 1) + k), 4096, 8192)
    size = min(chunk, count)
    work = {name: np.empty((degree + 1, size)) for name in ("s", "t", "basis")}
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        scaled = _binomials(degree)[degree] * values
        for start in range(0, count, chunk):
            stop = min(start + chunk, count)
            t = np.ascontiguousarray(parameters[start:stop], dtype=np.float64)
            block = out[start:stop]
            _evaluate_chunk(scaled, t, work, block)
            rows = _bad_rows(block, _risky(t, 1.0 - t, degree))
            if rows.size:
                block[rows] = _nli_evaluate(values, t[rows])
    return _keep_constant_columns(values, out)
