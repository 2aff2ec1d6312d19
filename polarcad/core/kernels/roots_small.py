"""The float64 root search of :mod:`polarcad.core.kernels.roots` for a few polynomials, in plain Python floats.

numpy's cost per call (a few microseconds) dominates the vectorised search when
it runs on one to a few polynomials (a single closest point, one curve's box):
this module runs the same rules with the same formulas, in the same order of
operations, on Python floats (IEEE float64 like numpy's), so it returns the same
records bit for bit (tests/core/test_roots.py compares both). No input checks.
"""

from __future__ import annotations

import math

__all__ = ["search"]

EPS = 2.0**-52
TINY = 2.0**-1022

Record = tuple[int, float, float, float, bool]


def _signs(c: list[float], band: float) -> list[int]:
    return [1 if v > band else (-1 if v < -band else 0) for v in c]


def _changes(signs: list[int]) -> int:
    count, last = 0, 0
    for s in signs:
        if s * last < 0:
            count += 1
        if s != 0:
            last = s
    return count


def _halves(c: list[float]) -> tuple[list[float], list[float]]:
    n = len(c) - 1
    left, right = [0.0] * (n + 1), [0.0] * (n + 1)
    left[0], right[n] = c[0], c[n]
    current = c
    for k in range(1, n + 1):
        current = [(current[i] + current[i + 1]) / 2 for i in range(len(current) - 1)]
        left[k], right[n - k] = current[0], current[-1]
    return left, right


def _evaluate(c: list[float], t: float) -> tuple[float, float]:
    n = len(c) - 1
    if n == 0:
        return c[0], 0.0
    s, u = 1 - t, t
    current = c
    for _ in range(n - 1):
        current = [s * current[i] + u * current[i + 1] for i in range(len(current) - 1)]
    q0, q1 = current
    return s * q0 + u * q1, n * (q1 - q0)


class _Row:
    """One polynomial: its coefficients and its bands (as :class:`polarcad.core.kernels.roots._Work` forms them)."""

    def __init__(self, coefficients: list[float], noise: float) -> None:
        self.c = coefficients
        self.n = max(len(coefficients) - 1, 1)
        self.noise = noise
        self.scale = max(abs(v) for v in coefficients)

    def band(self, depth: int) -> float:
        return self.noise + (depth + 1) * self.n * EPS * self.scale

    def eval_band(self) -> float:
        return self.noise + 2 * self.n * EPS * self.scale


def _point_root(row: _Row, owner: int, t: float, lo: float, hi: float, band: float, out: list[Record]) -> None:
    _, slope = _evaluate(row.c, t)
    band = band + row.eval_band()
    delta = 2 * band / abs(slope) if abs(slope) > band else math.inf
    if math.isfinite(delta):
        out.append((owner, t, max(t - delta, 0.0), min(t + delta, 1.0), False))
    else:
        out.append((owner, t, lo, hi, True))


def _polish(row: _Row, owner: int, a: float, b: float, sign_a: int, out: list[Record]) -> None:
    """Safeguarded Newton on one bracket, step for step as roots._polish, then roots._confirm's enclosure."""
    band = row.eval_band()
    x = (a + b) / 2
    in_band, slope, previous = False, 1.0, math.inf
    for step in range(100):
        value, derivative = _evaluate(row.c, x)
        sx = 1 if value > band else (-1 if value < -band else 0)
        if sx == 0:
            in_band, slope = True, derivative
            break
        if sx == sign_a:
            a = x
        else:
            b = x
        if b - a <= 2 * math.ulp(max(abs(a), abs(b), TINY)):
            break
        newton = x - value / derivative if derivative != 0 else math.nan
        use = a <= newton <= b and (abs(value) <= previous / 2 or step == 0)
        previous = abs(value)
        if use and abs(newton - x) <= 2 * math.ulp(max(abs(x), TINY)):
            in_band, slope, x = True, derivative, newton
            break
        x = newton if use else (a + b) / 2
    lower, upper = a, b
    delta = 2 * band / abs(slope) if abs(slope) > 0 else math.inf
    if in_band and math.isfinite(delta):
        for _ in range(8):
            left, right = max(x - delta, a), min(x + delta, b)
            if sign_a * _evaluate(row.c, left)[0] > band and -sign_a * _evaluate(row.c, right)[0] > band:
                lower, upper = left, right
                break
            delta = delta * 2
    out.append((owner, min(max(x, lower), upper), lower, upper, False))


def _classify(row: _Row, owner: int, lo: float, hi: float, c: list[float], depth: int, out: list[Record]) -> tuple[str, int]:
    """One live interval's outcome ('isolated', 'done' or 'keep') and its first sign; point and cluster roots recorded."""
    band = row.band(depth)
    signs = _signs(c, band)
    changes = _changes(signs)
    first, last = signs[0], signs[-1]
    none = all(s == 0 for s in signs)
    if changes == 1 and first * last == -1:
        return "isolated", first
    interior_zero = any(s == 0 for s in signs[1:-1]) if len(signs) > 2 else False
    touching = changes == 0 and not none and not interior_zero
    if touching:
        for end, flag in ((lo, first), (hi, last)):
            if flag == 0:
                _point_root(row, owner, end, lo, hi, band, out)
    if none:
        out.append((owner, (lo + hi) / 2, lo, hi, True))
    if touching or none or (changes == 0 and not interior_zero):
        return "done", first
    return "keep", first


def search(rows: list[list[float]], noise: list[float], max_depth: int, max_intervals: int) -> list[Record]:
    """The root records (owner, t, lower, upper, multiple) of a few float polynomials, before merging.

    >>> search([[-1.0, 1.0]], [0.0], 52, 1024)   # 2t - 1: the root 1/2, enclosed to +- 2 band / |p'|
    [(0, 0.5, 0.49999999999999956, 0.5000000000000004, False)]
    """
    work = [_Row(c, e) for c, e in zip(rows, noise, strict=True)]
    out: list[Record] = []
    live = [(k, 0.0, 1.0, c) for k, c in enumerate(rows) if not all(s == 0 for s in _signs(c, work[k].band(0)))]
    isolated: list[tuple[int, float, float, int]] = []
    for depth in range(max_depth + 1):
        if not live:
            break
        kept = []
        for owner, lo, hi, c in live:
            outcome, first = _classify(work[owner], owner, lo, hi, c, depth, out)
            if outcome == "isolated":
                isolated.append((owner, lo, hi, first))
            elif outcome == "keep":
                kept.append((owner, lo, hi, c))
        if depth == max_depth or 2 * len(kept) > max_intervals:
            out.extend((owner, (lo + hi) / 2, lo, hi, True) for owner, lo, hi, _ in kept)
            break
        live = []
        for owner, lo, hi, c in kept:
            middle = (lo + hi) / 2
            left, right = _halves(c)
            live.extend(((owner, lo, middle, left), (owner, middle, hi, right)))
    for owner, a, b, sign_a in isolated:
        _polish(work[owner], owner, a, b, sign_a, out)
    return out
