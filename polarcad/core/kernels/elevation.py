"""Float64 degree elevation of clamped B-splines by convex blossoms only, with a proved bound (issue 17).

One step raises the degree d of a clamped curve (knots t, values P: control
points, or homogeneous points (w P, w) of a rational curve) to d + 1. The
elevated blossom is::

    G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_q F[u_1 .. u_(d+1) without u_q],

and the new control points are Q_i = G[s_(i+1) .. s_(i+d+1)] over the vector s
in which every distinct knot's multiplicity grows by one (the knots of the
result: :func:`raised_knots`). Each d-tuple U = (s_(i+1) .. s_(i+d+1) without
s_(i+1+q)) is a run of consecutive knots of a REFINEMENT of t (a value
strictly inside U's range keeps all its s-copies but one, so at least its
t-multiplicity), so F[U] is a control point of a refined curve, and it is
computed here without extrapolation:

* split U into *matched* knots, a run t_(a+1) .. t_(a+c) of t (every copy of
  each interior value, the last copies of U's smallest value, the first of its
  largest), and e = d - c *extra* values x_1 .. x_e: one copy of each value
  whose every s-copy is in U (a run of s wholly in the window and not the
  dropped knot's). Each extra value is a matched value too, so
  t_a <= x_r <= t_(a+c+1); and t_a < t_(a+c+1) when e > 0 (otherwise U would
  hold d copies of one value of t-multiplicity >= c + 2, which leaves no extra);
* the points P_(a-e) .. P_a all hold the matched knots among their d knots
  (P_j = F[t_(j+1) .. t_(j+d)]), so they are the control points of a one-span
  degree-e spline with local knots t_(a-e+1) .. t_a (left) and
  t_(a+c+1) .. t_(a+c+e) (right), and F[U] is its blossom at x_1 .. x_e. Its
  de Boor-Ramshaw stage r combines two points with a left knot <= t_a <= x_r
  <= t_(a+c+1) <= a right knot: ``beta y + alpha z`` with alpha, beta in
  [0, 1] and alpha + beta = 1, a convex combination (:func:`_stages` gives
  these knots; tests/core/test_elevation.py checks them).

If e = 0, F[U] = P_a. The tuples with e <= 1 (all of a cubic with simple
knots) are computed in one pass over all (window, q) pairs (duplicate tuples
included: dropping either of two equal knots gives the same U), the rest in
one group per e; O(d^2) numpy operations per step whatever the number of
spans, O(n d^2) arithmetic. A curve whose interior knots are all simple
(d <= 3 and at least d + 4 spans: every tuple has e <= 1) takes the same plan
in closed form, slices of a per-degree template (:func:`_simple_plan`)
instead of searches: the same plan, so the same operations and the same bits
(tested byte for byte), and the bound below holds unchanged. The terms are
summed one row q at a time, every coordinate at once, in the order
((T_0 + T_1) + T_2) + ... of the proof.

Bound (proof). Let u = eps / 2 = 2^-53, gamma_k = k u / (1 - k u), and S the
largest absolute coordinate of the input values (homogeneous for a rational
curve), barring underflow and overflow (no subnormal or infinite
intermediate: knot differences, products and sums in float64's normal
range). With alpha = (x - L) / (R - L), beta = (R - x) / (R - L) from exact
float knots, fl(alpha) = alpha (1 + theta_3) and fl(beta) likewise, so one
stage fl(fl(beta) y + fl(alpha) z) is within gamma_5 (beta |y| + alpha |z|)
of beta y + alpha z. Exact intermediate values are convex combinations of
the inputs, so |y|, |z| <= S plus the error so far, and after e <= d stages
|F_float - F| <= ((1 + gamma_5)^e - 1) S <= gamma_(5e) S (earlier errors pass
through convex combinations unamplified). The weight 1 / (d + 1) is applied
to each term before the d additions (so no sum can overflow): to alpha and
beta in the one-stage pass (two more roundings per term), to the finished
blossom in the groups (two more). Each term of Q_i thus carries at most
5e + 2 + d roundings, e <= d, and one step keeps::

    |Q_float - Q_exact| <= gamma_(6d+2) S <= (3d + 2) eps S          (every coordinate).

The exact elevation map is itself a convex combination of its inputs (every
step above is), so an error already in the input is not amplified; the next
step's S is at most S plus that error, and summing the roundings of
``times`` steps (m_k = 6k + 2 of them at degree k) gives gamma_M S with
M = sum m_k, which for the degrees allowed (at most 1024: M u < 1e-9) is at
most::

    |Q_float - Q_exact| <= sum_(k=d)^(d+times-1) (3k + 2) eps S
                         = times (3d + 2 + 3 (times - 1) / 2) eps S    (:func:`elevation_bound`).

The two end points are copied (G[t_0^(d+1)] = P_0 exactly) and the knots are
exact (repeated floats). Rational curves: the bound holds for the
homogeneous values (w P, w) handed to the kernel, S their largest absolute
coordinate (weights included); each point is then one division away, see
:func:`rational_point_bound`. A curve in Bezier form can also take
:func:`elevate_bezier_form` (the Bezier formula, within the same bound).

Measured (tests/core/test_elevation.py, against the exact Fraction elevation):
the seeded sweep (degrees 1..8 and 20..25, times 1..12, random non-uniform
knots with multiplicities up to d, full 53-bit and k / 64 knots, rational
weights, one span and 60 spans) has a worst error / bound ratio of 0.0804,
:data:`MEASURED_WORST_RATIO` (asserted there); the Hypothesis examples stay
within the bound (asserted), and a wider one-step run of 400 random cases
during development saw at most 0.125.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import numpy as np
from numpy.lib.stride_tricks import as_strided

from polarcad.core.kernels.knots import knot_runs

__all__ = [
    "MEASURED_WORST_RATIO",
    "elevate_bezier_form",
    "elevate_float",
    "elevate_step",
    "elevation_bound",
    "raised_knots",
    "rational_point_bound",
]

MEASURED_WORST_RATIO = 0.081
"""The largest |Q_float - Q_exact| / :func:`elevation_bound` of the seeded sweep of tests/core/test_elevation.py (0.0804)."""

EPS = float(np.finfo(np.float64).eps)


def elevation_bound(degree: int, times: int, scale: float) -> float:
    """The bound ``sum_(k=d)^(d+times-1) (3k + 2) eps S`` on every coordinate's error of :func:`elevate_float`.

    ``scale`` is S, the largest absolute coordinate of the input values
    (homogeneous for a rational curve). The bound is rounded up by one part
    in 2^50, so that its own rounding cannot make it smaller than the proof's.

    >>> elevation_bound(3, 1, 1.0) == 11 * 2.0 ** -52 * (1 + 2.0 ** -50)
    True
    """
    units = sum(3 * k + 2 for k in range(degree, degree + times))
    return float(units * EPS * scale) * (1 + 2.0**-50)


def rational_point_bound(bound: float, points: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Per point, the bound on each coordinate's error once the elevated homogeneous values are divided by their weights.

    ``bound`` is B, the error of every homogeneous coordinate (weights
    included), ``points`` and ``weights`` the computed result P' = fl(X' / W')
    (float64), where X' and W' are within B of the exact X = W P and W. Since
    X' / W' - P = ((X' / W') (W - W') + (X' - X)) / W, and W >= W' - B > 0::

        |P' - P| <= B (1 + |P'| / (1 - u)) / (W' - B) + u |P'| / (1 - u)

    for every coordinate, |P'| the point's largest absolute coordinate (rounded
    up by one part in 2^50 like :func:`elevation_bound`). Infinite where
    W' <= B (the weight is not known to be positive).

    >>> bound = rational_point_bound(1e-16, np.array([[2.0, 0.0]]), np.array([1.0]))
    >>> bool(3e-16 + 2 * 2.0**-53 < bound[0] < 3e-16 + 2 * 2.0**-53 + 1e-30)
    True
    """
    u = EPS / 2
    largest = np.abs(points).max(axis=1) / (1 - u)
    margin = weights - bound
    with np.errstate(divide="ignore"):
        result = bound * (1 + largest) / np.where(margin > 0, margin, 0.0) + u * largest
    return np.where(margin > 0, result * (1 + 2.0**-50), np.inf)


def raised_knots(knots: np.ndarray, times: int = 1) -> np.ndarray:
    """The knot vector with every distinct knot's multiplicity grown by ``times``.

    >>> raised_knots(np.array([0.0, 0.0, 0.5, 1.0, 1.0])).tolist()
    [0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0]
    """
    starts, lengths = knot_runs(knots)
    return np.repeat(knots[starts], lengths + times)


class _Plan:
    """Which points and knots every tuple U_(i,q) of one step uses (arrays (d + 1, count): row q, column i)."""

    def __init__(self, knots: np.ndarray, degree: int, n: int) -> None:
        d, take = degree, np.take
        starts, lengths = knot_runs(knots)
        run_values = take(knots, starts)
        s_lengths = lengths + 1
        self.new_knots = np.repeat(run_values, s_lengths)
        s_ends = np.cumsum(s_lengths)  # run r of s is s[s_ends[r] - s_lengths[r] : s_ends[r]]
        count = self.new_knots.shape[0] - d - 2
        run_of = np.repeat(np.arange(starts.shape[0]), s_lengths)  # per position of s
        step = run_of.strides[0]
        rq = as_strided(run_of[1:], (d + 1, count), (step, step), writeable=False)  # the run of s_(i+1+q): the dropped knot's
        r0, r1 = rq[0], rq[d]  # the window's first and last runs
        base = np.arange(1, count + 1)  # the window's first position in s
        r0_end = take(s_ends, r0)
        head = (r0_end - take(s_lengths, r0)) < base  # the window holds only the last copies of its first run
        tail = take(s_ends, r1) > base + (d + 1)  # ... only the first copies of its last run
        whole_runs = np.maximum(r1 - r0 + 1 - head - tail, 0)  # runs of s wholly in the window
        at_r0 = rq == r0
        self.whole = ~(at_r0 & head) & ~((rq == r1) & tail)  # the dropped knot's run is wholly in the window
        self.extras = whole_runs - self.whole  # e: one extra per whole run but the dropped one's
        # U's smallest value is run r0's (or r0 + 1's when q = 0 drops r0's only copy): matched by its last copies
        first_copies = np.minimum(r0_end, base + (d + 1)) - base
        r0_lengths = take(lengths, r0)
        a = (take(starts, r0) + r0_lengths - 1) - np.minimum(first_copies - at_r0, r0_lengths)
        following = np.minimum(r0 + 1, starts.shape[0] - 1)
        copies = np.minimum(take(s_ends, following), base + (d + 1)) - (base + 1)
        length = take(lengths, following)
        a[0] = np.where(first_copies == 1, take(starts, following) + length - np.minimum(copies, length) - 1, a[0])
        np.minimum(a, n, out=a)  # U = (last value)^d: F[t_(n+1) .. t_(n+d)] = P_n
        self.a = a
        self.first_whole = r0 + head
        self.rq = rq
        self.run_values = run_values
        self.knots = knots
        self.degree = d

    def single(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For the tuples with e = 1: the extra value x, and the stage's knots t_a <= x <= t_(a+d)."""
        take = np.take
        u = take(self.run_values, self.first_whole + (self.rq == self.first_whole), mode="clip")  # the other whole run
        return take(self.knots, self.a), u, take(self.knots[self.degree :], self.a)

    def groups(self) -> list[tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
        """For each e >= 2 present: (e, flat tuple indices, a, left knots (g, e), right knots (g, e), extras (g, e))."""
        take, d = np.take, self.degree
        result = []
        flat_extras = self.extras.ravel()
        for e in range(2, int(flat_extras.max(initial=0)) + 1):
            rows = np.flatnonzero(flat_extras == e)
            if not rows.shape[0]:
                continue
            at = self.a.ravel()[rows]
            lefts = take(self.knots, at[:, None] + np.arange(-e + 1, 1)[None, :])  # t_(a-e+1) .. t_a
            rights = take(self.knots, (at + (d - e + 1))[:, None] + np.arange(e)[None, :])  # t_(a+c+1) .. t_(a+c+e)
            runs = take(self.first_whole, rows % self.a.shape[1])[:, None] + np.arange(e)[None, :]
            runs += self.whole.ravel()[rows][:, None] & (runs >= self.rq.ravel()[rows][:, None])  # skip the dropped run
            result.append((e, rows, at, lefts, rights, take(self.run_values, runs)))
        return result


def _stages(knots: np.ndarray, degree: int, n: int) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Every local spline the step evaluates: (left knots (g, e), right knots (g, e), extras (g, e)), e >= 1.

    The convexity of every stage is lefts.max(1) <= extras.min(1),
    extras.max(1) <= rights.min(1) and lefts.max(1) < rights.min(1).

    >>> lefts, rights, extras = _stages(np.array([0, 0, 0, 0.5, 1, 1, 1.0]), 2, 3)[0]
    >>> np.hstack([lefts, extras, rights]).tolist()  # two tuples (0, 0.5, 0.5) and (0.5, 0.5, 1): x = 0.5 in [0, 1]
    [[0.0, 0.5, 1.0], [0.0, 0.5, 1.0]]
    """
    plan = _Plan(knots, degree, n)
    one = plan.extras.ravel() == 1
    low, u, high = (x.ravel()[one][:, None] for x in plan.single())
    rest = [(lefts, rights, extras) for _, _, _, lefts, rights, extras in plan.groups()]
    return [(low, high, u), *rest] if one.any() else rest


_Arrays = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, list, tuple[int, int] | None]
"""One step's index plan: new knots; a, the mask e != 1, low, u, high ((d + 1, count) each, fresh: the step reuses them); the e >= 2
groups; the column order: None (window i in column i) or (h, p): the first h windows, then the p even-offset windows
h, h + 2, .., then the p odd-offset ones h + 1, h + 3, .., then the rest (:func:`_simple_plan`)."""

_PROXY_EXTRA_SPANS = 4
"""The simple-knot template is read off the general plan of a proxy curve with d + 4 spans (a head, two periods, a tail)."""


@lru_cache(maxsize=64)
def _simple_template(degree: int) -> tuple[np.ndarray, ...] | None:
    """The index plan of a clamped degree-d curve with simple interior knots, as a head, one period and a tail.

    Read off :class:`_Plan` on a proxy curve (knots 0^(d+1), 1 .. m - 1, m^(d+1),
    m = d + 4 spans): the tuples of window i depend only on the positions of
    the knots, not on their values, and away from the ends window i + 2 is
    window i shifted by one knot and one control point. Returns the
    indices (2, d + 1, columns: a, the knot of u) and the masks (2, d + 1, columns: e != 1, e == 1), each for
    the first h = d + 2 columns, the period (columns h, h + 1) and the last
    h + d % 2 columns; None when some tuple has e >= 2 (d >= 4: the general
    path). tests/core/test_elevation.py checks the plan it builds against
    :class:`_Plan` on many curves.
    """
    d = degree
    m = d + _PROXY_EXTRA_SPANS
    proxy = np.concatenate([np.zeros(d + 1), np.arange(1.0, m), np.full(d + 1, float(m))])
    plan = _Plan(proxy, d, m + d - 1)
    if int(plan.extras.max()) > 1:
        return None
    runs = np.clip(plan.first_whole + (plan.rq == plan.first_whole), 0, m)  # as single()'s take(mode="clip")
    indices = np.stack([plan.a, runs + d])  # run r of a simple-knot vector is knot d + r
    masks = np.stack([plan.extras != 1, plan.extras == 1])
    head, tail = d + 2, d + 2 + d % 2  # the interior between them has an even number of columns
    count = plan.a.shape[1]
    parts = []
    for array in (indices, masks):
        parts += [array[..., :head].copy(), array[..., head : head + 2].copy(), array[..., count - tail :].copy()]
    return tuple(parts)


def _simple_plan(knots: np.ndarray, degree: int, n: int) -> _Arrays | None:
    """The plan of :class:`_Plan` in closed form (slices, no search) when every interior knot is simple; else None."""
    d = degree
    spans = n - d + 1
    if spans < d + _PROXY_EXTRA_SPANS or not bool((knots[d + 1 : n + 2] > knots[d : n + 1]).all()):
        return None
    template = _simple_template(d)
    if template is None:
        return None
    i_head, i_period, i_tail, m_head, m_period, m_tail = template
    shift = spans - (d + _PROXY_EXTRA_SPANS)
    count = 2 * spans + d
    head, tail = i_head.shape[-1], i_tail.shape[-1]
    periods = (count - head - tail) // 2
    steps = np.arange(periods)

    def extend(head_part: np.ndarray, period: np.ndarray, tail_part: np.ndarray, moves: bool) -> np.ndarray:
        out = np.empty((*head_part.shape[:-1], count), dtype=head_part.dtype)
        out[..., :head] = head_part
        out[..., count - tail :] = tail_part + shift if moves else tail_part
        for p in (0, 1):  # window head + 2j + p (column head + p periods + j): period column p, moved by j
            middle = out[..., head + p * periods : head + (p + 1) * periods]
            if moves:
                np.add(period[..., p : p + 1], steps, out=middle)
            else:
                middle[...] = period[..., p : p + 1]
        return out

    indices = extend(i_head, i_period, i_tail, True)
    a = indices[0]
    other = extend(m_head, m_period, m_tail, False)[0]
    new_knots = np.empty(knots.shape[0] + spans + 1, dtype=knots.dtype)
    new_knots[: d + 2] = knots[0]
    new_knots[-(d + 2) :] = knots[-1]
    new_knots[d + 2 : -(d + 2)].reshape(spans - 1, 2)[:] = knots[d + 1 : n + 1, None]
    return new_knots, a, other, np.take(knots, a), np.take(knots, indices[1]), np.take(knots[d:], a), [], (head, periods)


def _general_plan(knots: np.ndarray, degree: int, n: int) -> _Arrays:
    """The plan of :class:`_Plan`, any clamped knot vector."""
    plan = _Plan(knots, degree, n)
    low, u, high = plan.single()
    return plan.new_knots, plan.a, plan.extras != 1, low, u, high, plan.groups(), None


def _step(values: np.ndarray, degree: int, plan: _Arrays) -> tuple[np.ndarray, np.ndarray]:
    """The new values and knots of one step from its plan: every coordinate at once, one row q of terms at a time.

    Q_i = ((T_0i + T_1i) + T_2i) + ..., T_qi = beta P_(a-1) + alpha P_a (e <= 1)
    or the weighted blossom of a group (e >= 2), in this order whatever the
    layout. alpha = (u - low) / width and beta = (high - u) / width are formed
    in the plan's own arrays, and the row-at-a-time loop keeps every other
    temporary (c, count): fewer and smaller allocations (a heap that glibc
    trims after every call costs page faults, measured at about 40%).
    """
    d, take = degree, np.take
    new_knots, a, other, low, u, high, groups, order = plan
    del plan
    width = high - low
    np.copyto(width, 1, where=other)  # unused there (e = 0: the point itself; e >= 2: the groups below)
    weight = Fraction(1, d + 1) if values.dtype == object else 1.0 / (d + 1)
    beta = np.subtract(high, u, out=high)
    alpha = np.subtract(u, low, out=u)
    del low, u, high
    alpha /= width
    alpha *= weight
    beta /= width
    beta *= weight
    del width
    np.copyto(alpha, np.array(weight, dtype=alpha.dtype), where=other)  # e = 0: F[U] = P_a
    np.copyto(beta, 0, where=other)
    columns = np.ascontiguousarray(values.T)  # (c, n + 1): every ufunc below runs along the count axis
    count = a.shape[1]
    blossoms = []
    for e, rows, at, lefts, rights, extras in groups:
        points = take(columns, at[:, None] + np.arange(-e, 1)[None, :], axis=1)  # P_(a-e) .. P_a: (c, g, e + 1)
        for r in range(1, e + 1):  # de Boor-Ramshaw stage r of the local degree-e spline: convex
            x = extras[:, r - 1 : r]
            left, right = lefts[:, r - 1 :], rights[:, : e + 1 - r]
            span = right - left
            points = ((right - x) / span) * points[:, :, :-1] + ((x - left) / span) * points[:, :, 1:]
        blossoms.append((rows // count, rows % count, points[:, :, 0] * weight))
    result = np.empty(0)
    for q in range(d + 1):
        before = a[q] - 1
        np.maximum(before, 0, out=before)
        term = take(columns, before, axis=1)  # (c, count): term q of every window, weighted
        term *= beta[q]
        at_a = take(columns, a[q], axis=1)
        at_a *= alpha[q]
        term += at_a
        for row, window, blossom in blossoms:
            here = row == q
            term[:, window[here]] = blossom[:, here]
        if q == 0:
            result = term
        else:
            result += term
    new_values = np.empty((count, values.shape[1]), dtype=values.dtype)
    if order is None:
        new_values[...] = result.T
    else:  # back to window order (a permutation: the same bits)
        head, periods = order
        middle = new_values[head : head + 2 * periods].reshape(periods, 2, values.shape[1])
        new_values[:head] = result[:, :head].T
        middle[:, 0] = result[:, head : head + periods].T
        middle[:, 1] = result[:, head + periods : head + 2 * periods].T
        new_values[head + 2 * periods :] = result[:, head + 2 * periods :].T
    new_values[0], new_values[-1] = values[0], values[-1]
    return new_values, new_knots


def elevate_step(values: np.ndarray, knots: np.ndarray, degree: int) -> tuple[np.ndarray, np.ndarray]:
    """One float64 elevation step of a clamped curve: its values and knots at degree d + 1 (convex blossoms only).

    ``values`` (n + 1, c) float64, ``knots`` the clamped float64 knot vector
    (n + d + 2). Error bound: (3d + 2) eps S per coordinate (module docstring).
    Curves whose interior knots are all simple (d <= 3, at least d + 4 spans)
    take their index plan in closed form (:func:`_simple_plan`): the same plan,
    so the same operations and the same bits as the general one.

    >>> values = np.array([[0.0], [1.0], [3.0], [4.0]])
    >>> new_values, new_knots = elevate_step(values, np.array([0, 0, 0, 0.5, 1, 1, 1.0]), 2)
    >>> exact = np.array([0, 2 / 3, 4 / 3, 8 / 3, 10 / 3, 4])  # 0, 2/3, 4/3, 8/3, 10/3, 4 to nearest
    >>> bool(np.abs(new_values[:, 0] - exact).max() <= elevation_bound(2, 1, 4.0))
    True
    >>> new_knots.tolist()
    [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0]
    """
    n = values.shape[0] - 1
    return _step(values, degree, _simple_plan(knots, degree, n) or _general_plan(knots, degree, n))


def elevate_bezier_form(values: np.ndarray, knots: np.ndarray, degree: int, times: int) -> tuple[np.ndarray, np.ndarray]:
    """``times`` steps of a curve in Bezier form (clamped, every interior knot of multiplicity d): all pieces at once.

    Piece k is P_(kd) .. P_(kd+d) (the joins shared); each step is the Bezier
    formula R_i = (i / (d + 1)) P_(i-1) + (1 - i / (d + 1)) P_i on every piece, the
    same arithmetic as :func:`polarcad.core.kernels.nli.elevate_kernel`; the
    joins and ends are copied (R_0 = P_0, R_(d+1) = P_d), and the knots stay in
    Bezier form (:func:`raised_knots`). O(n) per step. A convex combination
    whose coefficients are rounded: alpha' = fl(i / (d + 1)) within u alpha,
    beta' = fl(1 - alpha') within u alpha + u beta of beta, two products and a
    sum: at most 4 u S + O(u^2) S per step, below the (3d + 2) eps S of
    :func:`elevate_step`, so :func:`elevation_bound` holds (with room). On
    object arrays of Fractions the coefficients are Fractions: the exact
    elevation, O(n) per step (float64 runs unchanged).

    >>> values, knots = elevate_bezier_form(np.array([[0.0], [3.0], [6.0]]), np.array([0, 0, 1, 2, 2.0]), 1, 1)
    >>> values[:, 0].tolist(), knots.tolist()
    ([0.0, 1.5, 3.0, 4.5, 6.0], [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 2.0])
    """
    pieces = (values.shape[0] - 1) // degree
    for step in range(times):
        d = degree + step
        rows = np.arange(pieces)[:, None] * d + np.arange(d + 1)[None, :]
        points = values[rows]  # (pieces, d + 1, c)
        if values.dtype == object:  # Fractions: the exact Bezier formula
            left = np.array([Fraction(i, d + 1) for i in range(1, d + 1)], dtype=object)[None, :, None]
            middle = left * points[:, :-1] + (1 - left) * points[:, 1:]
        else:
            left = (np.arange(1, d + 1) / (d + 1))[None, :, None]
            middle = left * points[:, :-1] + (1.0 - left) * points[:, 1:]
        elevated = np.concatenate([points[:, :1], middle], axis=1).reshape(pieces * (d + 1), values.shape[1])
        values = np.concatenate([elevated, values[-1:]])
    return values, raised_knots(knots, times)


def elevate_float(values: np.ndarray, knots: np.ndarray, degree: int, times: int) -> tuple[np.ndarray, np.ndarray]:
    """``times`` steps of :func:`elevate_step`; every coordinate within :func:`elevation_bound` of the exact result.

    >>> values, knots = elevate_float(np.array([[0.0], [3.0]]), np.array([0.0, 0.0, 1.0, 1.0]), 1, 2)
    >>> values[:, 0].tolist(), knots.tolist()
    ([0.0, 1.0, 2.0, 3.0], [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0])
    """
    for step in range(times):
        values, knots = elevate_step(values, knots, degree + step)
    return values, knots
