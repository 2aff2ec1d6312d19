"""The inverse of the certified arc length: the parameters at given lengths, with their bounds.

One pass of :func:`polarcad.core.kernels.quadrature.adaptive_length` measures the
curve; every length asked for is then found on its interval (correctly rounded
prefix sums locate it, a safeguarded Newton iteration on the interval's
Gauss-Legendre rule over [0, v] solves it), with no quadrature of the whole
curve per length. The bounds are derived in :func:`invert`.
"""

from __future__ import annotations

from math import comb

import numpy as np

from polarcad.core.kernels.quadrature import (
    EPS,
    Intervals,
    Partition,
    gauss_legendre,
    take,
)

__all__ = ["invert"]


def _prefix_sums(values: np.ndarray) -> np.ndarray:
    """Correctly rounded prefix sums ``(I + 1,)`` of non-negative floats (exact integer arithmetic, then one rounding).

    A Python loop over the intervals (not the lengths asked for): numpy has no
    exact prefix sum, and np.cumsum's bound grows with the count.
    """
    mantissas, exponents = np.frexp(values)
    lowest = int(exponents.min()) - 53 if values.size else 0
    integers = [int(x) << (int(e) - 53 - lowest) for x, e in zip(np.ldexp(mantissas, 53).tolist(), exponents.tolist(), strict=True)]
    total, sums = 0, [0.0]
    scale = 1 << -lowest if lowest < 0 else 1
    for number in integers:
        total += number
        sums.append(total / scale if lowest < 0 else float(total << lowest))
    return np.array(sums)


def _bernstein_sum(x: np.ndarray, coefficients: np.ndarray) -> np.ndarray:
    """``(S, J, c)``: sum_k C(n, k) x^k (1 - x)^(n - k) coefficients[s, k] at every x[s, j] (a loop over k, not over s)."""
    n = coefficients.shape[1] - 1
    y = 1 - x
    powers_y = [np.ones_like(x)]
    for _ in range(n):
        powers_y.append(powers_y[-1] * y)
    total = np.zeros(x.shape + (coefficients.shape[2],))
    power_x = np.ones_like(x)
    for k in range(n + 1):
        total += (comb(n, k) * power_x * powers_y[n - k])[:, :, None] * coefficients[:, None, k, :]
        power_x = power_x * x
    return total


def _local_length(intervals: Intervals, v: np.ndarray, m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Width * integral_0^v speed (the m-point rule on [0, v]), the speed at v, and a bound of the basis' rounding."""
    n, degree_w = intervals.N.shape[1] - 1, intervals.W.shape[1] - 1
    nodes, weights = gauss_legendre(m)
    x = np.concatenate([v[:, None] * nodes[None, :], v[:, None]], axis=1)  # (S, m + 1)
    values = _bernstein_sum(x, intervals.N)
    weight = _bernstein_sum(x, intervals.W[:, :, None])[:, :, 0]
    speed = np.sqrt(np.sum(values * values, axis=-1)) / (weight * weight)
    if n == 0 and degree_w == 0:  # a constant speed (a line): no rounded sum, as in the forward rule
        length = intervals.width * v * speed[:, m]
    else:
        length = intervals.width * v * (speed[:, :m] @ weights)
    return length, speed[:, m], (3 * n + 12) * EPS * intervals.width * v * np.max(speed, axis=1)


def _solve(intervals: Intervals, residual: np.ndarray, value: np.ndarray, m: int) -> tuple[np.ndarray, np.ndarray]:
    """V in [0, 1] with width * integral_0^v speed = residual (safeguarded Newton), and |length(v) - residual| + rounding."""
    v = np.clip(np.where(value > 0, residual / np.where(value > 0, value, 1.0), 0.0), 0.0, 1.0)
    low, high = np.zeros_like(v), np.ones_like(v)
    active = np.arange(v.shape[0])
    for _ in range(60):  # each pass on the lengths not yet converged only
        part = take(intervals, active)
        length, speed, _ = _local_length(part, v[active], m)
        over = length > residual[active]
        high[active] = np.where(over, v[active], high[active])
        low[active] = np.where(over, low[active], v[active])
        with np.errstate(divide="ignore", invalid="ignore"):
            candidate = v[active] - (length - residual[active]) / (part.width * speed)
        inside = np.isfinite(candidate) & (candidate >= low[active]) & (candidate <= high[active])
        new = np.where(inside, candidate, 0.5 * (low[active] + high[active]))
        moved = np.abs(new - v[active])
        v[active] = new
        active = active[(moved > 2 * EPS) & (high[active] - low[active] > 2 * EPS)]
        if not active.size:
            break
    length, _, rounding = _local_length(intervals, v, m)
    return v, np.abs(length - residual) + rounding


def invert(partition: Partition, targets: np.ndarray, origins: np.ndarray, scales: np.ndarray,
           domain: tuple[float, float], slack: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """For lengths s in [0, total]: the native parameters t with length(domain start .. t) = s, and their bounds.

    Piece p's local parameter u maps to t = origins[p] + scales[p] u. On its
    interval, t solves the interval's rule on [0, v] (safeguarded Newton); its
    bound is certified two ways and the smaller is given: the length error
    eps_L (the bounds of the intervals up to it, the prefix sum's rounding, the
    residual and the basis' rounding) over the interval's lower speed bound,
    when that radius stays inside the interval; and the distance to the
    interval ends whose certified lengths bracket s (L is monotone). The
    native map's rounding (2 eps (|origin| + |scale|)) is added. ``slack``
    is how far the lengths asked for may be from the ones meant (a fraction
    of a length known within its bound).

    >>> from polarcad.core.kernels.quadrature import adaptive_length, speed_polynomials
    >>> N, W, eN, eW = speed_polynomials(np.array([[[0.0, 0.0], [2.0, 0.0]]]), False)
    >>> start = Intervals(np.array([0]), np.array([0.0]), np.array([1.0]), N, W, eN, eW, np.array([0]))
    >>> t, bound = invert(adaptive_length(start, None, 64 * EPS), np.array([0.5, 1.0]), np.zeros(1), np.ones(1), (0.0, 1.0))
    >>> t.tolist(), bool(np.all(bound < 1e-14))
    ([0.25, 0.5], True)
    """
    sums = _prefix_sums(partition.value)
    ends, bounds = sums[1:], np.cumsum(partition.bound) * (1 + partition.bound.shape[0] * EPS)
    index = np.minimum(np.searchsorted(ends, targets, side="left"), ends.shape[0] - 1)
    chosen, value = take(partition.intervals, index), partition.value[index]
    residual = targets - sums[index]
    gauss = partition.rule[index] > 0
    v = np.clip(residual / np.where(value > 0, value, 1.0), 0.0, 1.0)  # a bracket interval: linear, its bound below
    inner = np.zeros_like(v)
    for m in np.unique(partition.rule[index][gauss]).tolist():  # each interval's own rule (its bound covers [0, v])
        group = np.flatnonzero(partition.rule[index] == m)
        v[group], inner[group] = _solve(take(chosen, group), residual[group], value[group], int(m))
    u = chosen.start + chosen.width * v
    error = bounds[index] + inner + EPS * (np.abs(targets) + sums[index]) + slack
    origin, scale = origins[chosen.piece], scales[chosen.piece]
    t = origin + scale * u
    every = partition.intervals
    starts = origins[every.piece] + scales[every.piece] * every.start
    end_parameters = origins[every.piece] + scales[every.piece] * (every.start + every.width)
    t, radius = t, _speed_radius(partition, scales, index, error, starts, end_parameters, t, domain)
    upper = np.minimum.accumulate((ends + bounds)[::-1])[::-1]
    lower = np.maximum.accumulate(ends - bounds)
    below = np.searchsorted(upper, targets - slack, side="right") - 1
    above = np.searchsorted(lower, targets + slack, side="left")
    t_below = np.where(below >= 0, end_parameters[np.maximum(below, 0)], domain[0])
    t_above = np.where(above < ends.shape[0], end_parameters[np.minimum(above, ends.shape[0] - 1)], domain[1])
    bracket = np.maximum(t - t_below, t_above - t)
    speed_bound = radius
    rounding = 2 * EPS * (np.abs(origin) + np.abs(scale)) + 2 * EPS * np.abs(t)
    return t, np.minimum(speed_bound, bracket) + rounding


@np.errstate(divide="ignore", invalid="ignore")
def _speed_radius(partition: Partition, scales: np.ndarray, index: np.ndarray, error: np.ndarray, starts: np.ndarray,
                  ends: np.ndarray, t: np.ndarray, domain: tuple[float, float]) -> np.ndarray:
    """eps_L / (least speed dL/dt on the interval and its two neighbours), inf where that radius leaves them.

    Beyond a domain end the radius needs no speed: the parameter sought lies inside the domain.
    """
    count = partition.value.shape[0]
    slow = np.where(partition.rule > 0, partition.slow, 0.0) / np.abs(scales[partition.intervals.piece])
    before, after = np.maximum(index - 1, 0), np.minimum(index + 1, count - 1)
    least = np.minimum(np.minimum(slow[before], slow[index]), slow[after])
    radius = np.where(least > 0, error / least, np.inf)
    low = np.where(index > 0, starts[before], -np.inf)
    high = np.where(index < count - 1, ends[after], np.inf)
    low, high = np.where(low <= domain[0], -np.inf, low), np.where(high >= domain[1], np.inf, high)
    return np.where((t - radius >= low) & (t + radius <= high), radius, np.inf)
