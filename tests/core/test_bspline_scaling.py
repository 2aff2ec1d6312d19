"""Issue 17: B-spline construction and operations linear in what they touch, results bit for bit those of before.

The references below are copies of ``BSplineCurve.trim`` and ``BSplineCurve.insert_knot``
(and their kernels) as they were before the fast paths: every result of the new code
must equal theirs byte for byte (float64, rational, exact, extrapolated, reversed).
Scaling is checked without timing anything: the Python-level calls made by a
construction (``sys.setprofile``) must not grow with the number of knots.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import BSplineCurve
from polarcad.core.kernels import deboor
from polarcad.core.kernels import knots as knot_kernels

# ---------------------------------------------------------------- the code of before (the reference)


def old_boehm_insert(values: np.ndarray, knots: list[Any], u: Any, degree: int) -> tuple[np.ndarray, list[Any]]:
    d = degree
    count = values.shape[0]
    spans = [k for k in range(d, count) if knots[k] < knots[k + 1]]
    k = spans[-1] if u >= knots[spans[-1]] else max(k for k in spans if knots[k] <= u)
    s = sum(1 for index in range(k - d + 1, k + 1) if knots[index] == u)
    changed = np.arange(k - d + 1, k - s + 1)
    lefts = np.array([knots[j] for j in changed], dtype=values.dtype)
    rights = np.array([knots[j + d] for j in changed], dtype=values.dtype)
    width = rights - lefts
    alpha = ((u - lefts) / width)[:, None]
    beta = ((rights - u) / width)[:, None]
    middle = beta * values[changed - 1] + alpha * values[changed]
    new_values = np.concatenate([values[: k - d + 1], middle, values[k - s :]])
    return new_values, knots[: k + 1] + [u] + knots[k + 1 :]


def old_boehm_trim(values: np.ndarray, knots: list[Any], degree: int, start: Any, end: Any) -> tuple[np.ndarray, list[Any]]:
    d = degree
    for u in (start, end):
        for _ in range(max(0, d - knots.count(u))):
            values, knots = old_boehm_insert(values, knots, u, d)
    last_start = max(index for index, k in enumerate(knots) if k == start)
    first_end = min(index for index, k in enumerate(knots) if k == end)
    piece_knots = [start] * (d + 1) + knots[last_start + 1 : first_end] + [end] * (d + 1)
    return np.array(values[last_start - d : first_end]), piece_knots


def old_far_trim(
    values: np.ndarray, knots: np.ndarray, degree: int, start: Any, end: Any, spans: tuple[int, int]
) -> tuple[np.ndarray, np.ndarray]:
    d = degree
    first_span, last_span = spans
    stage, local_knots = deboor.local_values(values, knots, np.array(spans, dtype=np.intp), d)
    parameters = np.array([start, end], dtype=knots.dtype)
    heads, tails = [], []
    for r in range(1, d + 1):
        stage = deboor.ramshaw_stage(stage, local_knots, r, parameters, d)
        heads.append(stage[0, -1])
        tails.append(stage[1, 0])
    piece = np.concatenate([np.stack(heads[::-1]), values[first_span : last_span - d + 1], np.stack(tails)])
    inner = knots[first_span + 1 : last_span + 1]
    piece_knots = np.concatenate([np.array([start] * (d + 1), dtype=knots.dtype), inner, np.array([end] * (d + 1), dtype=knots.dtype)])
    return piece, piece_knots


def _parts(curve: BSplineCurve, values: np.ndarray, knots: Any) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """What ``_from_values`` made of kernel results: (points, weights, knots), before the curve was built."""
    knots = np.array(knots, dtype=object if curve.is_exact else np.float64)
    with np.errstate(all="ignore"):
        if curve.weights is None:
            return np.array(values), None, knots
        from polarcad.core.kernels import rational

        values = values * rational.weight_sign(values[:, -1], "the segment")
        weights = np.array(values[:, -1])
        return values[:, :-1] / weights[:, None], weights, knots


def old_trim(curve: BSplineCurve, start: Any, end: Any) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """The piece on [start, end] as the trim of before computed it (start < end, converted parameters)."""
    d = curve.degree
    low, high = curve.domain
    values = curve._values()
    table = curve._span_table()
    with np.errstate(all="ignore"):
        if not (low <= start and end <= high):
            inside = [k for k in curve.knots if max(start, low) < k < min(end, high)]
            new_knots = np.array([start] * (d + 1) + inside + [end] * (d + 1), dtype=curve.knots.dtype)
            return _parts(curve, deboor.refine(values, curve.knots, d, table, new_knots), new_knots)
        first_span = knot_kernels.span_index(*table, start)
        last_span = knot_kernels.span_index(*table, end, "left")
        if last_span - first_span >= d:
            piece, piece_knots = old_far_trim(values, curve.knots, d, start, end, (first_span, last_span))
            return _parts(curve, piece, piece_knots)
        window = slice(first_span - d, last_span + 1)
        local_knots = list(curve.knots[first_span - d : last_span + d + 2])
        piece, piece_knot_list = old_boehm_trim(values[window], local_knots, d, start, end)
        return _parts(curve, piece, piece_knot_list)


def old_insert_knot(curve: BSplineCurve, u: Any, times: int) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    d = curve.degree
    knots = list(curve.knots)
    values = curve._values()
    with np.errstate(all="ignore"):
        for _ in range(times):
            values, knots = old_boehm_insert(values, knots, u, d)
    return _parts(curve, values, knots)


def same_bits(curve: BSplineCurve, parts: tuple[np.ndarray, np.ndarray | None, np.ndarray]) -> bool:
    """``curve``'s points, weights and knots are byte for byte (value for value when exact) the reference's."""
    points, weights, knots = parts
    if (curve.weights is None) != (weights is None):
        return False
    pairs = [(curve.points, points), (curve.knots, knots)] + ([] if weights is None else [(curve.weights, weights)])
    for mine, theirs in pairs:
        if mine.shape != theirs.shape or mine.dtype != theirs.dtype:
            return False
        if mine.dtype == object:
            if mine.tolist() != theirs.tolist() or any(type(x) is not type(y) for x, y in zip(mine.ravel(), theirs.ravel(), strict=True)):
                return False
        elif np.ascontiguousarray(mine).tobytes() != np.ascontiguousarray(theirs).tobytes():
            return False
    return True


# ---------------------------------------------------------------- curves


def make_curve(seed: int, degree: int, spans: int, rational: bool, clamped: bool, repeats: bool, dim: int = 3) -> BSplineCurve:
    rng = np.random.default_rng(seed)
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    if repeats and spans > 3:  # some interior knots repeated (up to the degree)
        picked = interior[rng.choice(spans - 1, size=min(3, spans - 1), replace=False)]
        extra = [np.full(int(rng.integers(1, degree + 1)) - 1, value) for value in picked]
        interior = np.sort(np.concatenate([interior, *extra]))
    if clamped:
        knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    else:
        knots = np.concatenate([-0.1 * np.arange(degree, -1, -1), interior, 1.0 + 0.1 * np.arange(degree + 1)])
    count = knots.shape[0] - degree - 1
    points = rng.normal(size=(count, dim)) * 10 ** rng.uniform(-3, 3)
    weights = rng.uniform(0.25, 4.0, count) if rational else None
    return BSplineCurve(points, knots, weights)


curves = st.builds(
    make_curve,
    seed=st.integers(0, 10**6),
    degree=st.integers(1, 7),
    spans=st.integers(1, 40),
    rational=st.booleans(),
    clamped=st.booleans(),
    repeats=st.booleans(),
    dim=st.sampled_from([3, 3, 1, 2, 4]),  # 3-d (the unrolled fast paths) most often
)


def parameter_in(curve: BSplineCurve, data: st.DataObject, label: str, beyond: float = 0.0) -> float:
    low, high = curve.domain
    choice = data.draw(st.sampled_from(["knot", "uniform", "end"]), label=f"{label} kind")
    if choice == "knot":
        inside = [float(k) for k in curve.knots if low <= k <= high]
        return data.draw(st.sampled_from(inside), label=label)
    if choice == "end":
        return data.draw(st.sampled_from([low, high]), label=label)
    return data.draw(st.floats(low - beyond, high + beyond, allow_nan=False), label=label)


@settings(max_examples=400, deadline=None)
@given(curves, st.data(), st.booleans())
def test_trim_is_bit_for_bit_the_trim_of_before(curve: BSplineCurve, data: st.DataObject, exact: bool) -> None:
    """Inside the domain, extrapolated, reversed, at knots, float64 and exact, rational or not: the same bytes."""
    extrapolate = data.draw(st.booleans(), label="extrapolate")
    a = parameter_in(curve, data, "a", 0.3 if extrapolate else 0.0)
    b = parameter_in(curve, data, "b", 0.3 if extrapolate else 0.0)
    if exact:
        curve = curve.to_exact()
        a, b = Fraction(a), Fraction(b)  # type: ignore[assignment]
    if a == b:
        with pytest.raises(polarcad.InvalidParameterError, match="a != b"):
            curve.trim(a, b, extrapolate)
        return
    low, high = min(a, b), max(a, b)
    try:
        reference = old_trim(curve, low, high)
    except polarcad.InvalidCurveError:  # an extrapolated rational piece whose weights change sign
        with pytest.raises(polarcad.InvalidCurveError, match="positive weights"):
            curve.trim(a, b, extrapolate)
        return
    piece = curve.trim(a, b, extrapolate)
    if (low, high) == curve.domain and curve.is_clamped:
        assert piece is curve if a < b else piece == curve.reverse()
        return
    if a > b:
        forward = curve.trim(low, high, extrapolate)
        assert same_bits(forward, reference)
        assert piece == forward.reverse()
    else:
        assert same_bits(piece, reference)


@settings(max_examples=300, deadline=None)
@given(curves, st.data(), st.booleans(), st.integers(1, 3))
def test_insert_knot_is_bit_for_bit_the_insertion_of_before(curve: BSplineCurve, data: st.DataObject, exact: bool, times: int) -> None:
    u = parameter_in(curve, data, "u")
    if exact:
        curve = curve.to_exact()
        u = Fraction(u)  # type: ignore[assignment]
    try:
        refined = curve.insert_knot(u, times)
    except polarcad.InvalidParameterError as error:
        multiplicity = sum(1 for k in curve.knots if k == u) + times
        assert f"makes its multiplicity {multiplicity}" in str(error)
        return
    assert same_bits(refined, old_insert_knot(curve, u, times))


def test_far_trim_of_the_benchmark_curve_keeps_the_middle_bit_for_bit() -> None:
    """The 1000-span cubic of the benchmark: the untouched control points are the curve's own bytes, the ends the old ones."""
    rng = np.random.default_rng(1000)
    knots = np.concatenate([[0.0] * 4, np.sort(rng.uniform(0.0, 1.0, 999)), [1.0] * 4])
    curve = BSplineCurve(rng.normal(size=(len(knots) - 4, 3)), knots)
    a, b = 0.123456, 0.876543
    piece = curve.trim(a, b)
    assert same_bits(piece, old_trim(curve, a, b))
    first = int(np.searchsorted(curve.knots, a, side="right")) - 1
    last = int(np.searchsorted(curve.knots, b, side="left")) - 1
    assert piece.points[3:-3].tobytes() == curve.points[first : last - 2].tobytes()
    assert piece.points.shape == (last - first + 4, 3)


# ---------------------------------------------------------------- linear construction, counted


def python_calls(function: Callable[[], object]) -> int:
    """How many Python-level calls (Python functions and C functions called from Python) ``function()`` makes."""
    count = 0

    def hook(frame: Any, event: str, arg: Any) -> None:
        nonlocal count
        if event in ("call", "c_call"):
            count += 1

    sys.setprofile(hook)
    try:
        function()
    finally:
        sys.setprofile(None)
    return count


def long_curve(count: int, rational: bool = False, exact: bool = False) -> tuple[Any, Any, Any]:
    degree = 3
    knots = np.concatenate([np.zeros(degree), np.linspace(0.0, 1.0, count - degree + 1), np.ones(degree)])
    points = np.cos(np.arange(count * 3, dtype=np.float64)).reshape(count, 3)
    weights = 1.5 + np.sin(np.arange(count, dtype=np.float64)) if rational else None
    if exact:
        to_fraction = np.vectorize(Fraction, otypes=[object])
        return to_fraction(points), to_fraction(knots), None if weights is None else to_fraction(weights)
    return points, knots, weights


@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
def test_construction_makes_the_same_python_calls_for_2000_and_8000_points(rational: bool) -> None:
    """No per-knot or per-point Python work when building a float64 curve from numpy arrays, nor in a far trim."""
    small, large = long_curve(2000, rational), long_curve(8000, rational)
    assert python_calls(lambda: BSplineCurve(*large)) == python_calls(lambda: BSplineCurve(*small))
    curves = BSplineCurve(*small), BSplineCurve(*large)
    for curve in curves:
        curve.trim(0.25, 0.75)  # caches built once
    calls = [python_calls(lambda curve=curve: curve.trim(0.1, 0.9)) for curve in curves]
    assert calls[0] == calls[1]
    calls = [python_calls(lambda curve=curve: curve.insert_knot(0.3001)) for curve in curves]
    assert calls[0] == calls[1]


def test_exact_construction_is_linear_in_python_calls() -> None:
    """Fractions need per-value work, but only a bounded amount per value: 4x the points, at most about 4x the calls."""
    small = python_calls(lambda: BSplineCurve(*long_curve(500, exact=True)))
    large = python_calls(lambda: BSplineCurve(*long_curve(2000, exact=True)))
    assert large <= 4 * small + 100


def test_bad_knots_of_a_long_curve_say_what_they_said() -> None:
    points, knots, _ = long_curve(32_000)
    bad = knots.copy()
    bad[20_000:20_004] = bad[20_000]
    with pytest.raises(polarcad.InvalidCurveError, match=r"^interior knot 0\.62\d* has multiplicity 4, more than the degree 3$"):
        BSplineCurve(points, bad)
    bad = knots.copy()
    bad[10_000] = 2.0
    with pytest.raises(polarcad.InvalidCurveError, match=r"^knots must be non-decreasing, got 0\.31\d* after 2\.0 at index 10001$"):
        BSplineCurve(points, bad)


@settings(max_examples=300, deadline=None)
@given(st.integers(1, 7), st.integers(1, 4), st.integers(0, 10**6), st.data())
def test_far_trim_kernels_are_bit_for_bit_the_numpy_triangles(degree: int, dim: int, seed: int, data: st.DataObject) -> None:
    """Each plain-float kernel (the unrolled 3-d cubic among them) gives the bytes of deboor.far_trim's numpy stages."""
    rng = np.random.default_rng(seed)
    d = degree
    spans = 2 * d + 2
    knots = np.concatenate([[0.0] * (d + 1), np.sort(rng.uniform(0.0, 1.0, spans - 1)), [1.0] * (d + 1)])
    values = rng.normal(size=(knots.shape[0] - d - 1, dim)) * 10 ** rng.uniform(-3, 3, size=dim)
    values[rng.uniform(size=values.shape) < 0.1] = data.draw(st.sampled_from([0.0, -0.0]), label="zero")
    first, last = d, d + spans - 1
    start = float(data.draw(st.floats(knots[first], knots[first + 1], exclude_max=True), label="start"))
    end = float(data.draw(st.floats(knots[last], knots[last + 1], exclude_min=True), label="end"))
    piece, _ = deboor.far_trim(values, knots, d, start, end, (first, last))
    expected = np.concatenate([piece[:d], piece[-d:]]).tobytes()
    rows = values.tolist()
    p = [x for row in rows[first - d : first + 1] for x in row]
    q = [x for row in rows[last - d : last + 1] for x in row]
    k, m = knots[first - d + 1 : first + d + 1].tolist(), knots[last - d + 1 : last + d + 1].tolist()
    kernel = deboor.far_trim_kernel(d, dim)
    assert np.array(kernel(p, q, k, m, start, end), dtype=np.float64).tobytes() == expected
    assert np.array(deboor.far_trim_ends(p + q, k + m, start, end, d, dim), dtype=np.float64).tobytes() == expected
