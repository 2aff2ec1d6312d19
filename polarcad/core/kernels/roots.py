"""Real roots in [0, 1] of polynomials in Bernstein form, and exact Bernstein products.

A polynomial of degree n is given by its Bernstein coefficients c_0 .. c_n on
[0, 1]: p(t) = sum_i c_i C(n, i) (1 - t)^(n-i) t^i. Two facts drive the search:

* convex hull: p([a, b]) lies in [min c, max c] of the coefficients on [a, b],
  so an interval whose coefficients all have one sign holds no root;
* Descartes' rule of signs for the Bernstein basis: the number of roots in the
  open interval is at most the number of sign changes V of the coefficients
  (zeros skipped), and has V's parity; V = 1 with opposite signs at the ends
  isolates exactly one simple root.

Intervals are halved by de Casteljau's algorithm (exact for Fractions) until
each is excluded, isolated (then polished by a safeguarded Newton iteration
with bisection on the ORIGINAL coefficients, so the polish does not inherit
the subdivision's round-off) or small enough to be reported as a cluster.

Stable interface
----------------
:func:`bernstein_roots`, :func:`bernstein_roots_batch`, :func:`bernstein_product`
and :func:`quotient_derivative_numerator` keep their signatures and result
fields (callers in :mod:`polarcad.core.locate` and the intersection code use
them); new keyword arguments may be added with defaults.

Accuracy (float64)
------------------
``noise`` is the caller's absolute bound on the error of the coefficients
(0: take them as exact). A coefficient or value within the noise band
(``noise`` plus the round-off of the subdivision, (k + 1) n eps max |c| at depth
k, or of an evaluation, 2 n eps max |c|) has no sign. Every root comes with an
enclosure [lower, upper]:

* a simple root (``multiple`` False): p has definite, opposite signs at lower
  and upper (beyond the band), so a root of p lies in [lower, upper]; the
  polish (Newton while it stays in the bracket and |p| halves, else bisection)
  stops when the bracket is 2 ulps of max(|t|, 2^-1022) wide, where p(t) enters
  the band, or at a Newton step of at most 2 ulps; in the last two cases the
  enclosure is x +- delta with delta = 2 band / |p'(x)| confirmed by the signs
  at both ends (doubled up to 8 times, else the bracket is kept);
* a multiple root or cluster (``multiple`` True): an interval where the sign
  could not be decided (a double/tangential root, several close roots, or p
  within the band there); roots of p in it have no parity information;
* a root at an end (p(0) or p(1) in the band) is reported at the end itself.

Every root of p that is not in the band of another one lies in a reported
enclosure, up to the round-off that ``noise`` must cover. Work is bounded:
at most ``max_depth`` halvings, at most ``max_intervals`` live intervals (past
that every live interval becomes a cluster) and 100 polish steps.

Exact (Fraction) input runs the same subdivision exactly: zero means zero,
Descartes' rule is exact, roots at the dyadic split points and at the ends are
found exactly, and the polish is bisection to width 2^-max_depth (lower and
upper are Fractions, ``ts`` their midpoints unless the root is exact).
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache
from math import comb
from typing import Any, NamedTuple

import numpy as np

from polarcad.core.kernels import roots_small

__all__ = ["BatchRoots", "Roots", "bernstein_product", "bernstein_roots", "bernstein_roots_batch", "quotient_derivative_numerator"]

EPS = float(np.finfo(np.float64).eps)
SMALL = 64
"""Up to this many float64 coefficients in all the search runs in Python floats (:mod:`polarcad.core.kernels.roots_small`)."""


class Roots(NamedTuple):
    """The roots of one polynomial: sorted estimates, enclosures, flags."""

    ts: np.ndarray
    """Root estimates in [0, 1], sorted (float64, or Fractions for exact input)."""
    lower: np.ndarray
    """Each root lies in [lower, upper]."""
    upper: np.ndarray
    multiple: np.ndarray
    """True where the root is multiple (tangential) or a cluster whose sign could not be decided."""
    identically_zero: bool
    """True when every coefficient is zero (within the noise): every t is a root; ``ts`` is then empty."""


class BatchRoots(NamedTuple):
    """The roots of M polynomials: one row per root, ``owner`` says whose; sorted by owner, then t."""

    owner: np.ndarray
    ts: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    multiple: np.ndarray
    identically_zero: np.ndarray
    """(M,) bool."""


@cache
def _weights(m: int, n: int, exact: bool) -> np.ndarray:
    """W[i, j] = C(m, i) C(n, j) / C(m + n, i + j) (Fractions when exact), read-only and cached."""
    table = np.empty((m + 1, n + 1), dtype=object if exact else np.float64)
    for i in range(m + 1):
        for j in range(n + 1):
            value = Fraction(comb(m, i) * comb(n, j), comb(m + n, i + j))
            table[i, j] = value if exact else float(value)
    table.setflags(write=False)
    return table


def bernstein_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Bernstein coefficients of the product of two polynomials given in Bernstein form.

    (sum a_i B_i^m)(sum b_j B_j^n) = sum_k B_k^(m+n) sum_(i+j=k) a_i b_j C(m, i) C(n, j) / C(m + n, k).
    The first axis is the coefficient index; further axes broadcast. Exact for
    Fractions; in float64 each result is within (m + n + 4) eps of the same
    sum over |a_i| |b_j| (every term has three roundings, the sum m + 1 more).

    >>> bernstein_product(np.array([0.0, 1.0]), np.array([0.0, 1.0]))   # t * t = t^2
    array([0., 0., 1.])
    """
    m, n = a.shape[0] - 1, b.shape[0] - 1
    exact = a.dtype == object or b.dtype == object
    table = _weights(m, n, exact)
    trailing = np.broadcast_shapes(a.shape[1:], b.shape[1:])
    out = np.zeros((m + n + 1, *trailing), dtype=object if exact else np.float64)
    if exact:
        out[...] = 0
    expand = (slice(None),) + (None,) * len(trailing)
    for i in range(m + 1):
        out[i : i + n + 1] += table[i][expand] * (a[i] * b)
    return out


def quotient_derivative_numerator(a: np.ndarray, w: np.ndarray, absolute: bool = False) -> np.ndarray:
    """The Bernstein coefficients (degree 2d - 2) of a' w - a w' for a, w of degree d >= 1.

    The numerator of (a / w)' = (a' w - a w') / w^2, formed exactly: from
    B_i' B_j - B_i B_j' = (i - j) C(d, i) C(d, j) t^(i+j-1) (1 - t)^(2d-1-i-j),
    c_k = sum_(i+j=k+1) (i - j) C(d, i) C(d, j) / C(2d - 2, k) a_i w_j (the
    degree 2d - 1 term cancels). ``a`` may have trailing axes (coordinates).
    Float64: each c_k within (2d + 3) eps of the same sum over |a_i| |w_j| |i - j|,
    which ``absolute=True`` returns (the error scale).

    >>> quotient_derivative_numerator(np.array([0.0, 1.0]), np.array([1.0, 1.0]))   # (t / 1)' = 1
    array([1.])
    """
    d, trailing = a.shape[0] - 1, a.shape[1:]
    exact = a.dtype == object or w.dtype == object
    out = np.zeros((2 * d - 1, *trailing), dtype=object if exact else np.float64)
    if exact:
        out[...] = 0
    for i in range(d + 1):
        for j in range(d + 1):
            k = i + j - 1
            if i == j or not 0 <= k <= 2 * d - 2:
                continue
            factor = Fraction((abs(i - j) if absolute else i - j) * comb(d, i) * comb(d, j), comb(2 * d - 2, k))
            term = a[i] * w[j]
            out[k] += (factor if exact else float(factor)) * (abs(term) if absolute else term)
    return out


# --------------------------------------------------------------------------- subdivision
def _signs(c: np.ndarray, band: np.ndarray) -> np.ndarray:
    """+1 / -1 where a coefficient is beyond the band (rows), 0 inside it."""
    positive = (c > band[:, None]).astype(bool)
    negative = (c < -band[:, None]).astype(bool)
    return positive.astype(np.int8) - negative.astype(np.int8)


def _changes(signs: np.ndarray) -> np.ndarray:
    """Sign changes per row, zeros skipped."""
    count = np.zeros(signs.shape[0], dtype=np.intp)
    last = np.zeros(signs.shape[0], dtype=np.int8)
    for column in signs.T:
        count += (column * last < 0).astype(np.intp)
        last = np.where(column != 0, column, last)
    return count


def _halves(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """De Casteljau at 1/2 for every row: the coefficients on both halves."""
    n = c.shape[1] - 1
    left = np.empty_like(c)
    right = np.empty_like(c)
    current = c
    left[:, 0], right[:, n] = c[:, 0], c[:, n]
    for k in range(1, n + 1):
        current = (current[:, :-1] + current[:, 1:]) / 2
        left[:, k] = current[:, 0]
        right[:, n - k] = current[:, -1]
    return left, right


def _evaluate(c: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p(t) and p'(t) per row by de Casteljau's algorithm (rows of coefficients, one t per row)."""
    n = c.shape[1] - 1
    if n == 0:
        return c[:, 0].copy(), np.zeros_like(c[:, 0])
    s, u = (1 - t)[:, None], t[:, None]
    current = c
    for _ in range(n - 1):
        current = s * current[:, :-1] + u * current[:, 1:]
    q0, q1 = current[:, 0], current[:, 1]
    return s[:, 0] * q0 + u[:, 0] * q1, n * (q1 - q0)


class _Work:
    """The state of one batch search: the original rows, their bands, and the roots found so far."""

    def __init__(self, rows: np.ndarray, noise: np.ndarray | float | None) -> None:
        self.rows = rows
        self.exact = rows.dtype == object
        self.degree = rows.shape[1] - 1
        count = rows.shape[0]
        if self.exact:
            self.scale = np.zeros(count, dtype=object)
            self.noise = np.zeros(count, dtype=object)
        else:
            self.scale = np.abs(rows).max(axis=1)
            self.noise = np.zeros(count) if noise is None else np.broadcast_to(np.asarray(noise, dtype=np.float64), (count,))
        self.records: list[tuple[np.ndarray, ...]] = []

    def band(self, depth: int, owner: np.ndarray) -> np.ndarray:
        """The noise band of the coefficients at a subdivision depth, per live interval."""
        if self.exact:
            return self.noise[owner]
        return self.noise[owner] + (depth + 1) * max(self.degree, 1) * EPS * self.scale[owner]

    def eval_band(self, owner: np.ndarray) -> np.ndarray:
        """The noise band of a value computed from the original coefficients."""
        if self.exact:
            return self.noise[owner]
        return self.noise[owner] + 2 * max(self.degree, 1) * EPS * self.scale[owner]

    def add(self, owner: Any, t: Any, lower: Any, upper: Any, multiple: Any) -> None:
        """Record roots: arrays (or scalars) of owners, estimates, enclosures and flags."""
        columns = (np.atleast_1d(owner).astype(np.intp), *(np.atleast_1d(np.asarray(x, dtype=self.rows.dtype)) for x in (t, lower, upper)))
        flags = np.broadcast_to(np.asarray(multiple, dtype=bool), columns[0].shape)
        if columns[0].size:
            self.records.append((*columns, flags))


def _point_roots(work: _Work, owner: np.ndarray, ts: np.ndarray, lo: np.ndarray, hi: np.ndarray, band: np.ndarray) -> None:
    """Record roots at points where p is within its band (interval ends): enclosure t +- 2 band / |p'(t)|."""
    if owner.size == 0:
        return
    if work.exact:
        for k in range(owner.size):
            work.add(owner[k], ts[k], ts[k], ts[k], False)
        return
    _, slope = _evaluate(work.rows[owner], ts)
    band = band + work.eval_band(owner)
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(np.abs(slope) > band, 2 * band / np.abs(slope), np.inf)
    sure = np.isfinite(delta)
    work.add(owner[sure], ts[sure], np.maximum(ts[sure] - delta[sure], 0.0), np.minimum(ts[sure] + delta[sure], 1.0), False)
    work.add(owner[~sure], ts[~sure], lo[~sure], hi[~sure], True)


def _subdivide(work: _Work, max_depth: int, max_intervals: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Halve live intervals until each is excluded, isolated or a cluster; return the isolated ones.

    Longer than 60 lines because each level sorts its live intervals into the five
    outcomes of the convex-hull and sign-change tests in one vectorised pass.
    """
    rows = work.rows
    zero = (_signs(rows, work.band(0, np.arange(rows.shape[0]))) == 0).all(axis=1)
    owner = np.flatnonzero(~zero)
    coefficients = rows[owner]
    one = rows.dtype.type(1) if not work.exact else 1
    lo = np.zeros(owner.size, dtype=rows.dtype)
    hi = np.full(owner.size, one, dtype=rows.dtype)
    if work.exact:
        lo[:], hi[:] = Fraction(0), Fraction(1)
    found: list[tuple[np.ndarray, ...]] = []
    for depth in range(max_depth + 1):
        if owner.size == 0:
            break
        band = work.band(depth, owner)
        signs = _signs(coefficients, band)
        changes = _changes(signs)
        first, last = signs[:, 0], signs[:, -1]
        none = (signs == 0).all(axis=1)
        isolated = (changes == 1) & (first * last == -1)
        interior_zero = (signs[:, 1:-1] == 0).any(axis=1) if signs.shape[1] > 2 else np.zeros(owner.size, dtype=bool)
        touching = (changes == 0) & ~none & ~interior_zero
        found.append((owner[isolated], lo[isolated], hi[isolated], first[isolated]))
        for end, flag in ((lo, first), (hi, last)):
            at = (touching | work.exact) & (flag == 0) & ~none
            _point_roots(work, owner[at], end[at], lo[at], hi[at], band[at])
        work.add(owner[none], (lo[none] + hi[none]) / 2, lo[none], hi[none], True)
        excluded = (changes == 0) & ~interior_zero
        keep = ~(isolated | touching | none | excluded)
        if depth == max_depth or 2 * int(keep.sum()) > max_intervals:
            work.add(owner[keep], (lo[keep] + hi[keep]) / 2, lo[keep], hi[keep], True)
            break
        owner, lo, hi, coefficients = owner[keep], lo[keep], hi[keep], coefficients[keep]
        middle = (lo + hi) / 2
        left, right = _halves(coefficients)
        owner = np.concatenate([owner, owner])
        lo, hi = np.concatenate([lo, middle]), np.concatenate([middle, hi])
        coefficients = np.concatenate([left, right])
    if not found:
        empty = np.zeros(0, dtype=np.intp)
        return empty, np.zeros(0, dtype=rows.dtype), np.zeros(0, dtype=rows.dtype), np.zeros(0, dtype=np.int8)
    return tuple(np.concatenate(parts) for parts in zip(*found, strict=True))  # type: ignore[return-value]


def _polish(work: _Work, owner: np.ndarray, a: np.ndarray, b: np.ndarray, sign_a: np.ndarray, max_depth: int) -> None:
    """Shrink each isolating bracket [a, b] (p's sign at a is ``sign_a``): safeguarded Newton, or bisection when exact."""
    if owner.size == 0:
        return
    rows = work.rows[owner]
    if work.exact:
        for _ in range(max_depth):
            x = (a + b) / 2
            value, _ = _evaluate(rows, x)
            sx = np.array([(v > 0) - (v < 0) for v in value], dtype=np.int8)
            hit = sx == 0
            a = np.where(sx == sign_a, x, a)
            b = np.where((sx != sign_a) & ~hit, x, b)
            a, b = np.where(hit, x, a), np.where(hit, x, b)
        work.add(owner, np.where(a == b, a, (a + b) / 2), a, b, False)
        return
    band = work.eval_band(owner)
    x = (a + b) / 2
    done = np.zeros(owner.size, dtype=bool)
    in_band = np.zeros(owner.size, dtype=bool)
    slope = np.ones(owner.size)
    previous = np.full(owner.size, np.inf)
    for step in range(100):
        value, derivative = _evaluate(rows, x)
        sx = np.where(value > band, 1, np.where(value < -band, -1, 0))
        now = ~done & (sx == 0)
        in_band |= now
        slope = np.where(now, derivative, slope)
        done |= now
        a = np.where(~done & (sx == sign_a), x, a)
        b = np.where(~done & (sx == -sign_a), x, b)
        done |= (b - a) <= 2 * np.spacing(np.maximum(np.maximum(np.abs(a), np.abs(b)), 2.0**-1022))
        if done.all():
            break
        with np.errstate(divide="ignore", invalid="ignore"):
            newton = x - value / derivative
        # Newton while it stays in the bracket and |p| at least halves; bisection otherwise (rtsafe's safeguard)
        use = (newton >= a) & (newton <= b) & ((np.abs(value) <= previous / 2) | (step == 0))
        previous = np.abs(value)
        # a Newton step of at most 2 ulps: converged (the enclosure then comes from the band, see _confirm)
        settled = ~done & use & (np.abs(newton - x) <= 2 * np.spacing(np.maximum(np.abs(x), 2.0**-1022)))
        in_band |= settled
        slope = np.where(settled, derivative, slope)
        done |= settled
        x = np.where(done, np.where(settled, newton, x), np.where(use, newton, (a + b) / 2))
    _confirm(work, owner, x, a, b, sign_a, in_band, slope, band)


def _confirm(
    work: _Work, owner: np.ndarray, x: np.ndarray, a: np.ndarray, b: np.ndarray, sign_a: np.ndarray,
    in_band: np.ndarray, slope: np.ndarray, band: np.ndarray,
) -> None:
    """Enclosures of polished roots: [a, b], or x +- delta where p reached its band and the end signs confirm it."""
    lower, upper = a.copy(), b.copy()
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(np.abs(slope) > 0, 2 * band / np.abs(slope), np.inf)
    pending = in_band & np.isfinite(delta)
    for _ in range(8):
        if not pending.any():
            break
        left = np.maximum(x - delta, a)
        right = np.minimum(x + delta, b)
        value_left, _ = _evaluate(work.rows[owner], left)
        value_right, _ = _evaluate(work.rows[owner], right)
        ok = pending & (sign_a * value_left > band) & (-sign_a * value_right > band)
        lower, upper = np.where(ok, left, lower), np.where(ok, right, upper)
        pending &= ~ok
        delta = delta * 2
    x = np.clip(x, lower, upper)
    work.add(owner, x, lower, upper, False)


def _groups(owner: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Group ids of records sorted by (owner, lower): a record joins the group before it when it overlaps or touches it.

    The running maximum of the upper ends is taken per owner on integer ranks
    (owner * K + rank), so it is exact and never crosses from one owner to the next.
    """
    values = np.unique(np.concatenate([lower, upper]))
    size = values.size + 1
    lower_key = owner.astype(np.int64) * size + np.searchsorted(values, lower)
    upper_key = owner.astype(np.int64) * size + np.searchsorted(values, upper)
    running = np.maximum.accumulate(upper_key)
    start = np.ones(owner.size, dtype=bool)
    start[1:] = (owner[1:] != owner[:-1]) | (lower_key[1:] > running[:-1])
    return np.cumsum(start) - 1


def _merged(work: _Work, count: int) -> BatchRoots:
    """The records sorted by owner and lower end, overlapping enclosures merged into one root.

    A merged root keeps the estimate of its narrowest member and is multiple when any member is.
    """
    dtype = work.rows.dtype
    zero = (_signs(work.rows, work.band(0, np.arange(count))) == 0).all(axis=1)
    if not work.records:
        empty = np.zeros(0, dtype=dtype)
        return BatchRoots(np.zeros(0, dtype=np.intp), empty, empty.copy(), empty.copy(), np.zeros(0, dtype=bool), zero)
    owner, t, lower, upper, multiple = (np.concatenate(column) for column in zip(*work.records, strict=True))
    small = work.exact or owner.size <= 64  # object arrays, or too few rows for numpy's per-call cost: Python values
    if small:
        order = np.array(sorted(range(owner.size), key=lambda k: (owner[k], lower[k], upper[k])), dtype=np.intp)
    else:
        order = np.lexsort((upper, lower, owner))
    owner, t, lower, upper, multiple = owner[order], t[order], lower[order], upper[order], multiple[order]
    if small:
        group = np.zeros(owner.size, dtype=np.intp)
        reach = upper[0]
        for k in range(1, owner.size):
            same = owner[k] == owner[k - 1] and lower[k] <= reach
            group[k] = group[k - 1] + (0 if same else 1)
            reach = max(reach, upper[k]) if same else upper[k]
    else:
        group = _groups(owner, lower, upper)
    firsts = np.flatnonzero(np.r_[True, group[1:] != group[:-1]])
    widths = upper - lower
    if small:
        narrowest = np.array(sorted(range(owner.size), key=lambda k: (group[k], widths[k])), dtype=np.intp)
        highest = np.array([max(upper[a:b]) for a, b in zip(firsts, [*firsts[1:], owner.size], strict=True)], dtype=dtype)
    else:
        narrowest, highest = np.lexsort((widths, group)), np.maximum.reduceat(upper, firsts)
    best = narrowest[np.flatnonzero(np.r_[True, group[narrowest][1:] != group[narrowest][:-1]])]
    return BatchRoots(owner[firsts], t[best], lower[firsts], highest, np.logical_or.reduceat(multiple, firsts), zero)


def bernstein_roots_batch(
    coefficients: np.ndarray, noise: np.ndarray | float | None = None, max_depth: int = 52, max_intervals: int | None = None
) -> BatchRoots:
    """All real roots in [0, 1] of M polynomials at once: ``(M, n + 1)`` Bernstein coefficients.

    Parameters
    ----------
    coefficients : numpy.ndarray, shape (M, n + 1)
        float64 (finite: the caller checks) or Fractions (exact search).
    noise : float or (M,) array, optional
        Absolute error bound of the coefficients (float64 only; default 0).
    max_depth : int
        Most halvings of [0, 1] (enclosures of clusters are at least 2^-max_depth wide).
    max_intervals : int, optional
        Most live intervals (default 1024 + 64 M); past it the live ones are reported as clusters.

    Returns
    -------
    BatchRoots
        One row per root (owner, ts, lower, upper, multiple), sorted by owner then
        t, and ``identically_zero`` per polynomial (see the module docstring).

    Examples
    --------
    >>> roots = bernstein_roots_batch(np.array([[-1.0, 1.0], [1.0, 1.0], [1.0, -1.0]]))
    >>> roots.owner.tolist(), roots.ts.tolist()
    ([0, 2], [0.5, 0.5])
    """
    rows = np.asarray(coefficients)
    if rows.dtype != object:
        rows = rows.astype(np.float64)
    work = _Work(rows, noise)
    limit = 1024 + 64 * rows.shape[0] if max_intervals is None else max_intervals
    if not work.exact and rows.size <= SMALL:  # the same search in Python floats, bit for bit (roots_small)
        records = roots_small.search(rows.tolist(), work.noise.tolist(), max_depth, limit)
        if records:
            owners, ts, lowers, uppers, flags = zip(*records, strict=True)
            work.add(np.array(owners), np.array(ts), np.array(lowers), np.array(uppers), np.array(flags))
        return _merged(work, rows.shape[0])
    owner, a, b, sign_a = _subdivide(work, max_depth, limit)
    _polish(work, owner, a, b, sign_a, max_depth)
    return _merged(work, rows.shape[0])


def bernstein_roots(coefficients: np.ndarray, noise: float | None = None, max_depth: int = 52) -> Roots:
    """All real roots in [0, 1] of one polynomial given by its Bernstein coefficients ``(n + 1,)``.

    See the module docstring for the enclosures and flags (and :func:`bernstein_roots_batch`).

    Examples
    --------
    (2t - 1)(4t - 1) on [0, 1], and the double root of (t - 1/3)^2 in exact arithmetic:

    >>> from fractions import Fraction as Fr
    >>> bernstein_roots(np.array([1.0, -2.0, 3.0])).ts
    array([0.25, 0.5 ])
    >>> square = bernstein_product(np.array([Fr(-1, 3), Fr(2, 3)]), np.array([Fr(-1, 3), Fr(2, 3)]))
    >>> roots = bernstein_roots(square)
    >>> roots.multiple.tolist(), round(float(roots.ts[0]), 12), bool(roots.lower[0] <= Fr(1, 3) <= roots.upper[0])
    ([True], 0.333333333333, True)
    """
    batch = bernstein_roots_batch(np.asarray(coefficients)[None, :], noise, max_depth)
    return Roots(batch.ts, batch.lower, batch.upper, batch.multiple, bool(batch.identically_zero[0]))
