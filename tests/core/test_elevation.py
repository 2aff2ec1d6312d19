"""Float64 B-spline degree elevation (issue 17) against the exact Fraction elevation, within its proved bound.

The exact reference is the same blossom algorithm run in Fractions
(:func:`polarcad.core.kernels.elevation.elevate_float` on object arrays: every
identity exact), itself checked bit for bit against the independent exact
kernel :func:`polarcad.core.kernels.deboor.elevate_once`; the curves are also
compared with the original by exact Cox-de Boor evaluation. Bounds, every
coordinate: ``elevation_bound(d, times, S)`` = sum_(k=d)^(d+times-1) (3k + 2)
eps S, S the largest absolute input coordinate (homogeneous for a rational
curve, weights included); rational points: ``rational_point_bound``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import BSplineCurve
from polarcad.core.bezier import MAX_DEGREE_ELEVATED
from polarcad.core.elevation import MAX_ELEVATION_WORK
from polarcad.core.kernels import deboor
from polarcad.core.kernels import elevation as kernel
from polarcad.core.kernels.knots import span_table
from polarcad.errors import InvalidParameterError
from tests import reference

U = Fraction(1, 2**53)
exact_array = np.vectorize(Fraction, otypes=[object])


def random_knots(rng: np.random.Generator, degree: int, spans: int, most: int, grid: int | None = None) -> np.ndarray:
    """A clamped knot vector: ``spans`` non-uniform spans, interior multiplicities 1 .. ``most`` (full 53-bit knots, or k / grid)."""
    if grid is None:
        breaks = np.sort(rng.uniform(-2.0, 3.0, spans + 1))
    else:
        breaks = np.sort(rng.choice(np.arange(-2 * grid, 3 * grid), spans + 1, replace=False)) / grid
    multiplicities = rng.integers(1, most + 1, spans - 1)
    inner = np.repeat(breaks[1:-1], multiplicities)
    return np.concatenate([[breaks[0]] * (degree + 1), inner, [breaks[-1]] * (degree + 1)])


def exact_elevation(values: np.ndarray, knots: np.ndarray, degree: int, times: int) -> tuple[np.ndarray, np.ndarray]:
    """The exact elevation of float64 values and knots (the kernel in Fractions)."""
    return kernel.elevate_float(exact_array(values), exact_array(knots), degree, times)


def worst_ratio(computed: np.ndarray, exact: np.ndarray, bound: float) -> float:
    """max |computed - exact| / bound, exactly (Fractions), over every coordinate."""
    errors = [abs(Fraction(float(x)) - y) for x, y in zip(computed.ravel().tolist(), exact.ravel().tolist(), strict=True)]
    if bound == 0:  # all-zero input: exact zeros expected
        assert max(errors) == 0
        return 0.0
    return float(max(errors) / Fraction(bound))


def assert_stages_convex(knots: np.ndarray, degree: int, times: int) -> None:
    """Every de Boor stage of every step has left knots <= its argument <= right knots, left < right."""
    for step in range(times):
        n = knots.shape[0] - (degree + step) - 2
        for lefts, rights, extras in kernel._stages(knots, degree + step, n):
            assert (lefts.max(axis=1) <= extras.min(axis=1)).all()
            assert (extras.max(axis=1) <= rights.min(axis=1)).all()
            assert (lefts.max(axis=1) < rights.min(axis=1)).all()
        knots = kernel.raised_knots(knots)


def check_kernel(values: np.ndarray, knots: np.ndarray, degree: int, times: int) -> float:
    """The float kernel against the exact one: same knots, every coordinate within the bound; returns error / bound."""
    computed, computed_knots = kernel.elevate_float(values, knots, degree, times)
    exact, exact_knots = exact_elevation(values, knots, degree, times)
    assert np.array_equal(computed_knots, exact_knots.astype(np.float64))
    assert np.array_equal(computed_knots, kernel.raised_knots(knots, times))
    assert computed[0].tobytes() == values[0].tobytes() and computed[-1].tobytes() == values[-1].tobytes()
    ratio = worst_ratio(computed, exact, kernel.elevation_bound(degree, times, float(np.abs(values).max())))
    assert ratio <= 1.0, ratio
    return ratio


# ---------------------------------------------------------------- the kernel, a seeded sweep and Hypothesis
SWEEP = [  # (degree, times, spans, most multiplicity, rational); degrees 1..8 and 20..25, times 1..12
    *[(d, t, s, d, d % 2 == 0) for d in range(1, 9) for t, s in ((1, 7), (3, 4), (12, 2))],
    (3, 2, 60, 3, True),
    (2, 12, 1, 1, False),
    *[(d, 1, 2 + d % 2, d, d % 2 == 1) for d in range(20, 26)],
    (21, 2, 2, 5, False),
    (20, 12, 1, 1, True),
    (22, 12, 2, 22, False),
]


def test_seeded_sweep_within_the_bound_and_its_measured_ratio() -> None:
    """Every sweep case within elevation_bound; the worst ratio is the module's MEASURED_WORST_RATIO (the documented figure)."""
    rng = np.random.default_rng(17)
    worst = 0.0
    for degree, times, spans, most, rational in SWEEP:
        for grid in (None, 64):
            knots = random_knots(rng, degree, spans, most, grid)
            count = knots.shape[0] - degree - 1
            values = rng.uniform(-10, 10, (count, 3))
            if rational:
                weights = rng.uniform(0.25, 4.0, count)
                values = np.column_stack([values * weights[:, None], weights])
            assert_stages_convex(knots, degree, times)
            worst = max(worst, check_kernel(values, knots, degree, times))
    print(f"worst error / elevation_bound over the sweep: {worst:.4f}")
    assert 0.5 * kernel.MEASURED_WORST_RATIO < worst <= kernel.MEASURED_WORST_RATIO, worst


def test_bezier_form_and_one_span() -> None:
    rng = np.random.default_rng(3)
    for degree in (1, 3, 7):
        breaks = np.sort(rng.uniform(0, 1, 5))
        knots = np.concatenate([[breaks[0]] * (degree + 1), np.repeat(breaks[1:-1], degree), [breaks[-1]] * (degree + 1)])
        values = rng.uniform(-1, 1, (knots.shape[0] - degree - 1, 2))
        assert_stages_convex(knots, degree, 3)
        check_kernel(values, knots, degree, 3)
        one = np.array([0.0] * (degree + 1) + [1.0] * (degree + 1))
        check_kernel(rng.uniform(-1, 1, (degree + 1, 2)), one, degree, 5)


@st.composite
def elevations(draw) -> tuple[np.ndarray, np.ndarray, int, int]:
    degree = draw(st.integers(1, 8))
    times = draw(st.integers(1, 4))
    breaks = sorted(set(draw(st.lists(st.floats(-4.0, 4.0, allow_subnormal=False), min_size=2, max_size=6))))
    if len(breaks) < 2:
        breaks = [0.0, 1.0]
    inner = [k for k in breaks[1:-1] for _ in range(draw(st.integers(1, degree)))]
    knots = np.array([breaks[0]] * (degree + 1) + inner + [breaks[-1]] * (degree + 1))
    count = knots.shape[0] - degree - 1
    coordinates = st.floats(-1e3, 1e3, allow_subnormal=False)
    values = np.array(draw(st.lists(st.lists(coordinates, min_size=2, max_size=2), min_size=count, max_size=count)))
    return values, knots, degree, times


@settings(max_examples=60, deadline=None)
@given(elevations())
def test_kernel_within_its_bound(case: tuple[np.ndarray, np.ndarray, int, int]) -> None:
    values, knots, degree, times = case
    assert_stages_convex(knots, degree, times)
    check_kernel(values, knots, degree, times)


def test_exact_kernel_is_the_independent_exact_elevation() -> None:
    """In Fractions the kernel gives deboor.elevate_once's exact values bit for bit (an independent exact algorithm)."""
    rng = np.random.default_rng(5)
    for degree, spans, times in ((1, 5, 3), (2, 4, 2), (3, 6, 2), (4, 3, 1), (6, 2, 1), (8, 3, 1)):
        knots = exact_array(random_knots(rng, degree, spans, degree, 32))
        values = exact_array(rng.uniform(-1, 1, (knots.shape[0] - degree - 1, 2)))
        ours, our_knots = kernel.elevate_float(values, knots, degree, times)
        theirs, their_knots = values, knots
        for step in range(times):
            d = degree + step
            theirs, their_knots = deboor.elevate_once(theirs, their_knots, d, span_table(their_knots, d, theirs.shape[0]))
        assert ours.tolist() == theirs.tolist() and our_knots.tolist() == their_knots.tolist()


def simple_knots(rng: np.random.Generator, degree: int, spans: int, grid: bool) -> np.ndarray:
    """A clamped knot vector with ``spans`` spans, every interior knot simple (random 53-bit or k / 64 breaks)."""
    return random_knots(rng, degree, spans, 1, 64 if grid else None)


def window_order(array: np.ndarray, head: int, periods: int) -> np.ndarray:
    """A simple plan's array with window i in column i (it holds the head, the even-offset, odd-offset windows, the tail)."""
    middle = np.stack([array[:, head : head + periods], array[:, head + periods : head + 2 * periods]], axis=-1)
    return np.concatenate([array[:, :head], middle.reshape(array.shape[0], 2 * periods), array[:, head + 2 * periods :]], axis=1)


def test_simple_plan_is_the_general_plan() -> None:
    """The closed-form plan of simple-knot curves (d <= 3, >= d + 4 spans) equals _Plan's where it is used; None elsewhere."""
    rng = np.random.default_rng(23)
    for degree in range(1, 9):
        for spans in (1, 2, degree + 3, degree + 4, degree + 5, degree + 6, 17, 40, 101):
            knots = simple_knots(rng, degree, spans, spans % 2 == 0)
            n = knots.shape[0] - degree - 2
            fast = kernel._simple_plan(knots, degree, n)
            if degree > 3 or spans < degree + 4:
                assert fast is None
                continue
            assert fast is not None
            new_knots, groups, (head, periods) = fast[0], fast[6], fast[7]
            a, other, low, u, high = (window_order(x, head, periods) for x in fast[1:6])
            single = ~other
            general = kernel._Plan(knots, degree, n)
            g_low, g_u, g_high = general.single()
            assert np.array_equal(new_knots, general.new_knots) and np.array_equal(new_knots, kernel.raised_knots(knots))
            assert np.array_equal(a, general.a) and np.array_equal(single, general.extras == 1) and groups == []
            assert (general.extras <= 1).all()
            assert np.array_equal(low, g_low) and np.array_equal(high, g_high)
            assert np.array_equal(u[single], g_u[single])  # u is read only where e = 1
    multiple = random_knots(rng, 3, 30, 2)
    assert (np.diff(multiple[4:-4]) == 0).any()  # a double knot: the general plan
    assert kernel._simple_plan(multiple, 3, multiple.shape[0] - 5) is None


@pytest.mark.parametrize("dim", [1, 3, 4])
def test_simple_path_is_the_general_path_bit_for_bit(dim: int) -> None:
    """elevate_step's closed-form plan gives the general plan's values byte for byte (the same operations)."""
    rng = np.random.default_rng(29 + dim)
    for trial in range(60):
        degree = 1 + trial % 3
        knots = simple_knots(rng, degree, int(rng.integers(degree + 4, 300)), trial % 2 == 0)
        n = knots.shape[0] - degree - 2
        values = rng.uniform(-10, 10, (n + 1, dim)) * 10.0 ** rng.integers(-3, 4)
        fast = kernel._simple_plan(knots, degree, n)
        assert fast is not None
        computed, computed_knots = kernel.elevate_step(values, knots, degree)
        general, general_knots = kernel._step(values, degree, kernel._general_plan(knots, degree, n))
        assert computed.tobytes() == general.tobytes() and computed_knots.tobytes() == fast[0].tobytes()
        assert general_knots.tobytes() == computed_knots.tobytes()


def test_simple_path_within_the_bound() -> None:
    """A 200-span cubic (the fast path) against the exact elevation, one and two steps."""
    rng = np.random.default_rng(31)
    for grid in (False, True):
        knots = simple_knots(rng, 3, 200, grid)
        values = rng.normal(size=(knots.shape[0] - 4, 3))
        assert kernel._simple_plan(knots, 3, values.shape[0] - 1) is not None
        check_kernel(values, knots, 3, 2)


# ---------------------------------------------------------------- BSplineCurve.elevate
def random_curve(rng: np.random.Generator, degree: int, spans: int, rational: bool) -> BSplineCurve:
    knots = random_knots(rng, degree, spans, degree)
    count = knots.shape[0] - degree - 1
    weights = rng.uniform(0.5, 2.0, count) if rational else None
    return BSplineCurve(rng.uniform(-5, 5, (count, 3)), knots, weights)


def exact_value(curve: BSplineCurve, t: Fraction) -> tuple[list[Fraction], Fraction]:
    """The curve's homogeneous numerator and its weight at t, exactly (Cox-de Boor on its stored floats)."""
    knots = [Fraction(k) for k in curve.knots]
    basis = reference.bspline_basis(knots, curve.degree, t)
    points = reference.exact(curve.points)
    weights = [Fraction(1)] * len(points) if curve.weights is None else [Fraction(w) for w in curve.weights]
    w = sum((b * wi for b, wi in zip(basis, weights, strict=True)), Fraction(0))
    return [sum((b * wi * p[k] for b, wi, p in zip(basis, weights, points, strict=True)), Fraction(0)) for k in range(curve.dim)], w


@pytest.mark.parametrize("degree", [1, 3, 5, 8, 21])
@pytest.mark.parametrize("rational", [False, True])
def test_curve_elevate_is_the_exact_elevation_within_the_bound(degree: int, rational: bool) -> None:
    """Points (polynomial), weights and points (rational) within the documented bounds; the exact path's knots; curve unchanged."""
    rng = np.random.default_rng(degree + 100 * rational)
    curve = random_curve(rng, degree, 4, rational)
    times = 2 if degree < 20 else 1
    elevated = curve.elevate(times)
    exact = curve.to_exact()
    reference_values, reference_knots = kernel.elevate_float(exact._values(), exact._knots, degree, times)
    assert elevated.degree == degree + times and elevated.domain == curve.domain and elevated.is_clamped
    assert np.array_equal(elevated.knots, reference_knots.astype(np.float64))
    if degree < 20:
        assert np.array_equal(elevated.knots, exact.elevate(times).knots.astype(np.float64))  # the exact path's own knots
    scale = float(np.abs(curve._values()).max())
    bound = kernel.elevation_bound(degree, times, scale)
    if not rational:
        assert worst_ratio(elevated.points, reference_values, bound) <= 1.0
        homogeneous_bound = Fraction(bound)
    else:
        kernel_bound = bound + float(U) * scale * (1 + 2.0**-50)  # plus the rounding of w P in the input
        weights = reference_values[:, -1]
        assert worst_ratio(elevated.weights, weights, kernel_bound) <= 1.0
        per_point = kernel.rational_point_bound(kernel_bound, elevated.points, elevated.weights)
        points = reference_values[:, :-1] / weights[:, None]
        for computed, expected, limit in zip(elevated.points, points, per_point, strict=True):
            assert worst_ratio(computed, expected, float(limit)) <= 1.0
        homogeneous_bound = Fraction(bound) + Fraction(101, 100) * 2 * U * Fraction(scale)  # stored w P: one more rounding
    start, end = (Fraction(x) for x in curve.domain)
    for s in (Fraction(0), Fraction(1, 7), Fraction(1, 2), Fraction(5, 6), Fraction(1)):
        t = start + (end - start) * s
        numerator, weight = exact_value(curve, t)
        new_numerator, new_weight = exact_value(elevated, t)
        # B-spline bases are a partition of unity: the functions differ by at most the control points' bound
        assert abs(new_weight - weight) <= homogeneous_bound
        assert max(abs(x - y) for x, y in zip(new_numerator, numerator, strict=True)) <= homogeneous_bound


def test_unclamped_bezier_form_and_long_curves() -> None:
    rng = np.random.default_rng(11)
    unclamped = BSplineCurve(rng.uniform(-1, 1, (7, 2)), [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10])
    clamped = unclamped.trim(*unclamped.domain)
    assert unclamped.elevate(2) == clamped.elevate(2)  # clamped first, then the same arithmetic
    assert unclamped.elevate(0) == clamped
    line, arc = polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]), polarcad.BezierCurve([[1.0, 0.0], [2.0, 1.0], [3.0, 0.0]])
    joined = polarcad.join([line.elevate(), arc])  # Bezier form: interior knot of multiplicity d
    raised = joined.elevate(3)
    exact, _ = exact_elevation(joined.points, joined.knots, 2, 3)
    assert worst_ratio(raised.points, exact, kernel.elevation_bound(2, 3, float(np.abs(joined.points).max()))) <= 1.0
    assert np.array_equal(raised.knots, joined.to_exact().elevate(3).knots.astype(np.float64))
    long = random_curve(rng, 3, 300, False)
    assert np.array_equal(long.elevate(1).knots, kernel.raised_knots(long.knots))
    assert long.elevate(30).degree == 33  # float64: no MAX_ELEVATION_WORK


def test_bezier_form_test_is_the_run_definition() -> None:
    """_in_bezier_form (groups of d) agrees with 'every interior run has length d' on random clamped and unclamped curves."""
    from polarcad.core.elevation import _in_bezier_form
    from polarcad.core.kernels.knots import knot_runs

    rng = np.random.default_rng(37)
    seen = {True: 0, False: 0}
    for trial in range(300):
        degree = 1 + trial % 5
        spans = int(rng.integers(1, 8))
        if trial % 3 == 0:
            breaks = np.sort(rng.uniform(0, 1, spans + 1))
            knots = np.concatenate([[breaks[0]] * (degree + 1), np.repeat(breaks[1:-1], degree), [breaks[-1]] * (degree + 1)])
        else:
            knots = random_knots(rng, degree, spans, degree, 8 if trial % 2 else None)
        curve = BSplineCurve(rng.uniform(-1, 1, (knots.shape[0] - degree - 1, 2)), knots)
        for case in (curve, curve.to_exact()):
            _, lengths = knot_runs(case._knots)
            expected = case.is_clamped and bool((lengths[1:-1] == degree).all())
            assert _in_bezier_form(case) == expected
            seen[expected] += 1
    unclamped = BSplineCurve(rng.uniform(-1, 1, (4, 1)), [0, 1, 2, 3, 4, 5, 6])
    assert not _in_bezier_form(unclamped)
    assert seen[True] > 50 and seen[False] > 50


def test_exact_elevation_stays_exact() -> None:
    rng = np.random.default_rng(13)
    for rational in (False, True):
        curve = random_curve(rng, 3, 3, rational).to_exact()
        elevated = curve.elevate(2)
        assert elevated.is_exact and all(isinstance(x, Fraction) for x in elevated.points.ravel())
        values, knots = kernel.elevate_float(curve._values(), curve._knots, 3, 2)
        expected = BSplineCurve(values[:, :-1] / values[:, -1:], knots, values[:, -1]) if rational else BSplineCurve(values, knots)
        assert elevated == expected
        start, end = curve.domain
        for t in (start, (2 * start + end) / 3, end):
            assert elevated(t).tolist() == curve(t).tolist()


def test_limits() -> None:
    curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.raises(InvalidParameterError, match=f"MAX_DEGREE_ELEVATED {MAX_DEGREE_ELEVATED} - degree 2"):
        curve.elevate(MAX_DEGREE_ELEVATED - 1)
    with pytest.raises(InvalidParameterError, match="times"):
        curve.elevate(-1)
    with pytest.raises(
        InvalidParameterError, match=f"exact degree 2 B-spline with 4 control points .* MAX_ELEVATION_WORK {MAX_ELEVATION_WORK}"
    ):
        curve.to_exact().elevate(9)
    assert curve.to_exact().elevate(8).degree == 10  # 4 * 8**4 = 16384 units: within the limit
    single = BSplineCurve([[0.0], [1.0]], [0, 0, 1, 1])
    assert single.elevate(MAX_DEGREE_ELEVATED - 1).degree == MAX_DEGREE_ELEVATED
