"""Degree reduction, knot removal and ``to_max_degree``: exact references, certified bounds, peer cases.

Every bound is checked against the curves themselves in exact arithmetic: both
curves are converted to Fractions and evaluated exactly at dense parameters, and
|C(t) - R(t)|^2 <= bound^2 is an exact comparison. Float results are compared in
units of eps * S, S = :func:`polarcad.core.reduce.point_scale` (max |P_i|).
"""

from __future__ import annotations

import sys
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from polarcad import BezierCurve, BSplineCurve, InvalidParameterError, UnsupportedOperationError
from polarcad.core.kernels import reduction
from polarcad.core.reduce import FLOOR, REMOVAL_ULPS, point_scale

EPS = sys.float_info.epsilon
numbers = st.fractions(min_value=-8, max_value=8, max_denominator=12)
positive = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=8)
floats = st.floats(min_value=-100, max_value=100, allow_nan=False, allow_infinity=False)
SAMPLES = [Fraction(k, 64) for k in range(65)]


def gap_squared(curve, other, ts) -> Fraction:
    """max over ts of |C(t) - R(t)|^2, exactly (both curves converted to Fractions)."""
    exact, approx = curve.to_exact(), other.to_exact()
    difference = exact.evaluate(ts) - approx.evaluate(ts)
    return max(sum((x * x for x in row), Fraction(0)) for row in difference)


def native_samples(curve, count: int = 64) -> list[Fraction]:
    start, end = (Fraction(x) for x in (curve.domain if isinstance(curve, BSplineCurve) else (0, 1)))
    return [start + (end - start) * Fraction(k, count) for k in range(count + 1)]


@st.composite
def bezier_curves(draw, max_degree: int = 6, rational: bool | None = None, exact: bool = True) -> BezierCurve:
    degree = draw(st.integers(1, max_degree))
    dim = draw(st.integers(1, 3))
    points = [[draw(numbers if exact else floats) for _ in range(dim)] for _ in range(degree + 1)]
    if rational is None:
        rational = draw(st.booleans())
    weights = [draw(positive) for _ in range(degree + 1)] if rational else None
    if weights is not None and not exact:
        weights = [float(w) for w in weights]
    return BezierCurve(points, weights)


@st.composite
def splines(draw, max_degree: int = 4, rational: bool | None = None, exact: bool = True) -> BSplineCurve:
    degree = draw(st.integers(1, max_degree))
    inside = st.fractions(min_value=Fraction(1, 16), max_value=Fraction(15, 16), max_denominator=16)
    inner = sorted(draw(st.lists(inside, min_size=1, max_size=4)))
    inner = [k for i, k in enumerate(inner) if inner[:i].count(k) < degree]
    knots = [Fraction(0)] * (degree + 1) + inner + [Fraction(1)] * (degree + 1)
    count = len(knots) - degree - 1
    dim = draw(st.integers(1, 3))
    points = [[draw(numbers if exact else floats) for _ in range(dim)] for _ in range(count)]
    if rational is None:
        rational = draw(st.booleans())
    weights = [draw(positive) for _ in range(count)] if rational else None
    if not exact:
        knots = [float(k) for k in knots]
        weights = None if weights is None else [float(w) for w in weights]
    return BSplineCurve(points, knots, weights)


# ----------------------------------------------------------------------------- kernels
def test_elevation_matrix_is_the_elevation() -> None:
    for low, high in [(1, 2), (2, 5), (3, 4), (4, 9)]:
        matrix = reduction.elevation_matrix(low, high, True)
        assert all(sum(row) == 1 for row in matrix)
        points = reduction.exact_array(np.random.default_rng(low).normal(size=(low + 1, 2)))
        curve = BezierCurve(points)
        assert (matrix.dot(points) == curve.elevate(high - low).points).all()


def test_sqrt_up_is_never_below() -> None:
    for value in [Fraction(2), Fraction(1, 3), Fraction(10**30 + 7), Fraction(1, 10**30)]:
        root = reduction.sqrt_up(value)
        assert Fraction(root) ** 2 >= value
        assert Fraction(np.nextafter(root, 0)) ** 2 < value or Fraction(np.nextafter(np.nextafter(root, 0), 0)) ** 2 < value


# ----------------------------------------------------------------------------- degree reduction: exact references
@settings(max_examples=40)
@given(bezier_curves(), st.integers(1, 3))
def test_elevated_exact_bezier_reduces_back_exactly(curve: BezierCurve, times: int) -> None:
    reduced, bound = curve.elevate(times).reduce_degree(times)
    assert reduced == curve
    assert bound == 0.0


@settings(max_examples=40)
@given(bezier_curves(exact=False), st.integers(1, 3))
def test_elevated_float_bezier_reduces_back_within_eps(curve: BezierCurve, times: int) -> None:
    elevated = curve.elevate(times)
    reduced, bound = elevated.reduce_degree(times)
    spread = 1.0 if curve.weights is None else float(curve.weights.max() / curve.weights.min())
    scale = 8 * elevated.degree * EPS * point_scale(elevated) * spread
    assert bound <= scale + FLOOR
    assert reduced.degree == curve.degree
    assert np.abs(reduced.points - curve.points).max() <= scale
    assert gap_squared(elevated, reduced, SAMPLES) <= Fraction(bound) ** 2


@settings(max_examples=40)
@given(bezier_curves(max_degree=7), st.integers(1, 2))
def test_reduced_bezier_is_within_its_bound(curve: BezierCurve, times: int) -> None:
    assume(curve.degree - times >= 1)
    try:
        reduced, bound = curve.reduce_degree(times)
    except UnsupportedOperationError:  # a rational reduction whose weights are not all positive: refused, by name
        assume(False)
        return
    assert reduced.degree == curve.degree - times
    assert gap_squared(curve, reduced, SAMPLES) <= Fraction(bound) ** 2
    assert (reduced.points[0] == curve.points[0]).all() and (reduced.points[-1] == curve.points[-1]).all()


@settings(max_examples=40)
@given(bezier_curves(max_degree=9, rational=False, exact=False))
def test_float_reduction_is_within_its_bound_checked_exactly(curve: BezierCurve) -> None:
    assume(curve.degree >= 2)
    reduced, bound = curve.reduce_degree()
    assert gap_squared(curve, reduced, SAMPLES) <= Fraction(bound) ** 2


def test_the_bound_is_not_absurdly_loose() -> None:
    # measured: bound / true max (2001 samples) between 1.02 and 1.34, median 1.14, degree 3..11 random curves
    # (the control polygon alone: 3.5 to 400, median 33)
    rng = np.random.default_rng(0)
    ratios = []
    ts = np.linspace(0.0, 1.0, 2001)
    for _ in range(40):
        curve = BezierCurve(rng.normal(size=(int(rng.integers(3, 12)), 3)))
        reduced, bound = curve.reduce_degree()
        true = np.sqrt(((curve.evaluate(ts) - reduced.evaluate(ts)) ** 2).sum(axis=1)).max()
        ratios.append(bound / true)
    assert min(ratios) >= 1 - 1e-12
    assert np.median(ratios) <= 1.3
    assert max(ratios) <= 2


def test_quarter_circle_reduction_bound() -> None:
    # a rational quadratic elevated to a cubic, reduced back: the weight-quotient bound, exact
    root = Fraction(1, 2)
    quarter = BezierCurve([[Fraction(1), Fraction(0)], [Fraction(1), Fraction(1)], [Fraction(0), Fraction(1)]], weights=[1, root, 1])
    reduced, bound = quarter.elevate().reduce_degree()
    assert reduced == quarter and bound == 0.0
    line, bound = quarter.reduce_degree()
    assert line.degree == 1 and gap_squared(quarter, line, SAMPLES) <= Fraction(bound) ** 2


@settings(max_examples=40)
@given(splines(), st.integers(1, 2))
def test_elevated_exact_spline_reduces_back_exactly(spline: BSplineCurve, times: int) -> None:
    reduced, bound = spline.elevate(times).reduce_degree(times)
    assert bound == 0.0 and reduced.degree == spline.degree
    # pieces reduced exactly, then every knot removed as often as the curve allows: the original's knots
    # (fewer when the original itself had a removable knot), the same curve
    assert gap_squared(spline, reduced, native_samples(spline)) == 0
    remaining = list(spline.knots)
    for knot in reduced.knots:
        remaining.remove(knot)
    if len(reduced.knots) == len(spline.knots):
        assert reduced == spline


def test_elevated_spline_gets_its_knot_vector_back() -> None:
    spline = BSplineCurve([[Fraction(x)] for x in (0, 3, -1, 2, 5, 1)], [0, 0, 0, Fraction(1, 4), Fraction(1, 2), Fraction(1, 2), 1, 1, 1])
    for times in (1, 2, 3):
        elevated = spline.elevate(times)
        assert len(elevated.knots) > len(spline.knots)
        assert elevated.reduce_degree(times) == (spline, 0.0)


@settings(max_examples=40)
@given(splines(exact=False, rational=False), st.integers(1, 2))
def test_elevated_float_spline_reduces_back_within_eps(spline: BSplineCurve, times: int) -> None:
    elevated = spline.elevate(times)
    reduced, bound = elevated.reduce_degree(times)
    assert reduced.degree == spline.degree
    assert bound <= (8 + 2 * REMOVAL_ULPS * len(spline.knots)) * elevated.degree * EPS * point_scale(elevated) + len(spline.knots) * FLOOR
    assert gap_squared(elevated, reduced, native_samples(spline)) <= Fraction(bound) ** 2


@settings(max_examples=40)
@given(splines(max_degree=5))
def test_reduced_spline_is_within_its_bound(spline: BSplineCurve) -> None:
    assume(spline.degree >= 2)
    try:
        reduced, bound = spline.reduce_degree()
    except UnsupportedOperationError:
        assume(False)
        return
    assert reduced.degree == spline.degree - 1 and reduced.domain == spline.domain
    assert gap_squared(spline, reduced, native_samples(spline)) <= Fraction(bound) ** 2


def test_reduce_degree_tolerance_names_the_bound() -> None:
    arch = BezierCurve([[0.0], [1.0], [0.0]])  # the chord is 2 t (1 - t) away: 0.5 at most
    with pytest.raises(InvalidParameterError, match=r"tolerance 0\.25, got a certified bound of 0\.5000"):
        arch.reduce_degree(tolerance=0.25)
    assert 0.5 <= arch.reduce_degree(tolerance=0.51)[1] <= 0.5 + 1e-14


def test_spline_reduce_degree_tolerance_names_the_bound() -> None:
    spline = BSplineCurve([[0.0], [1.0], [0.0], [1.0], [0.0]], [0, 0, 0, 0.25, 0.5, 1, 1, 1])
    reduced, bound = spline.reduce_degree()
    assert reduced.degree == 1 and bound > 0.1
    with pytest.raises(InvalidParameterError, match=r"reduce_degree\(1\) of a degree 2 B-spline: expected .* tolerance 0\.01"):
        spline.reduce_degree(tolerance=0.01)
    assert spline.reduce_degree(tolerance=bound) == (reduced, bound)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: BezierCurve([[0.0], [1.0]]).reduce_degree(), "degree - times >= 1"),
        (lambda: BezierCurve([[0.0], [1.0], [2.0]]).reduce_degree(0), "times must be an integer >= 1, got 0"),
        (lambda: BezierCurve([[0.0], [1.0], [2.0]]).reduce_degree(True), "times must be an integer"),
        (lambda: BezierCurve([[0.0], [1.0], [2.0]]).reduce_degree(tolerance=float("nan")), "finite real >= 0, got nan"),
        (lambda: BezierCurve([[0.0], [1.0], [2.0]]).reduce_degree(tolerance=-1.0), "finite real >= 0, got -1.0"),
        (lambda: BezierCurve([[0.0], [1.0], [2.0]]).to_max_degree(1, "x"), "finite real >= 0, got 'x'"),
    ],
)
def test_reduce_degree_refuses(call, message: str) -> None:
    with pytest.raises(InvalidParameterError, match=message):
        call()


# ----------------------------------------------------------------------------- peer cases: dhermes/bezier
# dhermes/bezier tests/unit/test__py_curve_helpers.py (Test_reduce_pseudo_inverse, Test_maybe_reduce,
# Test_full_reduce): nodes are (dim, n) there, rows here; the peer compares with exact float equality.
BEZIER_ELEVATED = [
    ([[0.0, 0.0], [1.0, 2.0], [2.0, 4.0]], 1, [[0.0, 0.0], [2.0, 4.0]]),  # test_to_linear
    (  # test_to_quadratic
        [[0.0, 0.5, 0.75], [2.0, 0.5, 2.25], [4.0, 0.5, 2.75], [6.0, 0.5, 2.25]],
        1,
        [[0.0, 0.5, 0.75], [3.0, 0.5, 3.0], [6.0, 0.5, 2.25]],
    ),
    ([[0.0], [0.75], [2.0], [2.75], [2.0]], 1, [[0.0], [1.0], [3.0], [2.0]]),  # test_to_cubic
    ([[3.0, 0.0], [2.0, 2.0], [1.0, 2.0], [0.0, 0.0]], 1, [[3.0, 0.0], [1.5, 3.0], [0.0, 0.0]]),  # maybe_reduce to_quadratic
    (  # maybe_reduce to_cubic
        [[0.0, 0.0], [0.75, 1.5], [2.0, 2.5], [3.5, 3.0], [5.0, 3.0]],
        1,
        [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [5.0, 3.0]],
    ),
    ([[0.0, 0.0], [2.0, 4.0], [4.0, 6.0], [6.0, 6.0]], 1, [[0.0, 0.0], [3.0, 6.0], [6.0, 6.0]]),  # full_reduce single
    ([[0.0, 4.0], [1.0, 4.5], [2.0, 5.0], [3.0, 5.5]], 2, [[0.0, 4.0], [3.0, 5.5]]),  # full_reduce multiple
]


@pytest.mark.parametrize(("nodes", "times", "expected"), BEZIER_ELEVATED)
def test_dhermes_bezier_reduce_cases(nodes, times, expected) -> None:
    exact, bound = BezierCurve([[Fraction(x) for x in row] for row in nodes]).reduce_degree(times)
    assert exact.points.tolist() == [[Fraction(x) for x in row] for row in expected] and bound == 0.0
    curve = BezierCurve(nodes)
    reduced, bound = curve.reduce_degree(times)
    scale = 8 * curve.degree * EPS * point_scale(curve)
    assert np.abs(reduced.points - np.array(expected)).max() <= scale and bound <= scale


def test_dhermes_bezier_not_elevated_cases() -> None:
    # test_from_cubic_not_elevated (maybe_reduce: not reduced): a positive bound, refused with a zero tolerance
    cubic = BezierCurve([[0.0, 2.0], [-1.0, 0.0], [1.0, 1.0], [-0.75, 1.625]])
    assert cubic.reduce_degree()[1] > 0.1
    with pytest.raises(InvalidParameterError, match="certified bound"):
        cubic.reduce_degree(tolerance=0.0)
    # test_from_quadratic_not_elevated: the peer's pseudo-inverse moves the ends ([[0, .5], [2, .5]]); polarcad keeps
    # them (reduced pieces still join) -- a convention difference; both bounds certified here, the peer's is smaller
    quadratic = BezierCurve([[0.0, 0.0], [1.0, 1.5], [2.0, 0.0]])
    reduced, bound = quadratic.reduce_degree()
    assert reduced.points.tolist() == [[0.0, 0.0], [2.0, 0.0]] and 0.75 <= bound <= 0.75 + 1e-14  # max |3 t (1 - t)|
    peer = reduction.exact_array(np.array([[0.0, 0.5], [2.0, 0.5]]))
    elevated_peer = reduction.elevation_matrix(1, 2, True).dot(peer)
    assert reduction.deviation_bound(reduction.exact_array(quadratic.points), elevated_peer, False) == 1.0  # its polygon
    assert 0.5 <= reduction.deviation_bound(reduction.exact_array(quadratic.points), elevated_peer, False, bezier=True) < 0.5 + 1e-14


# ----------------------------------------------------------------------------- knot removal
@settings(max_examples=40)
@given(splines(), st.data())
def test_insert_then_remove_is_the_curve(spline: BSplineCurve, data: st.DataObject) -> None:
    u = data.draw(st.fractions(min_value=Fraction(1, 32), max_value=Fraction(31, 32), max_denominator=32))
    present = int(sum(1 for k in spline.knots if k == u))
    assume(present < spline.degree)
    times = data.draw(st.integers(1, spline.degree - present))
    back, deviation = spline.insert_knot(u, times).remove_knot(u, times)
    assert deviation == 0.0
    assert back == spline


@settings(max_examples=40)
@given(splines(exact=False, max_degree=6), st.floats(min_value=0.01, max_value=0.99))
def test_float_insert_then_remove_within_eps(spline: BSplineCurve, u: float) -> None:
    assume(not any(k == u for k in spline.knots))
    inserted = spline.insert_knot(u)
    back, deviation = inserted.remove_knot(u)  # tolerance None: REMOVAL_ULPS * d * eps * S * W + FLOOR
    spread = 1.0 if spline.weights is None else float(spline.weights.max() / spline.weights.min())
    assert deviation <= REMOVAL_ULPS * spline.degree * EPS * point_scale(inserted) * spread + FLOOR
    assert back.knots.tolist() == spline.knots.tolist()
    assert gap_squared(inserted, back, native_samples(spline)) <= Fraction(deviation) ** 2


@settings(max_examples=40)
@given(splines(max_degree=5), st.data())
def test_removal_with_tolerance_is_within_its_deviation(spline: BSplineCurve, data: st.DataObject) -> None:
    start, end = spline.domain
    inner = sorted({k for k in spline.knots if start < k < end})
    knot = data.draw(st.sampled_from(inner))
    try:
        removed, deviation = spline.remove_knot(knot, tolerance=1e6)
    except InvalidParameterError as error:  # a rational removal whose weights are not all positive: refused, by name
        assert "no certified bound" in str(error)
        return
    assert len(removed.points) == len(spline.points) - 1
    assert gap_squared(spline, removed, native_samples(spline)) <= Fraction(deviation) ** 2


def test_remove_knot_refuses_what_it_cannot_meet() -> None:
    spline = BSplineCurve([[0.0], [1.0], [3.0], [2.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.raises(InvalidParameterError, match=r"removing the knot 0\.5 1 time\(s\) gives a deviation of 0\.5.*tolerance 1e-06"):
        spline.remove_knot(0.5, tolerance=1e-6)
    with pytest.raises(InvalidParameterError, match=r"knot 1/2 1 time\(s\) gives a deviation of 0\.5, more than the tolerance 0\.0"):
        spline.to_exact().remove_knot(0.5)
    removed, deviation = spline.remove_knot(0.5, tolerance=0.6)
    # 0.5 plus float64 certification's a-priori rounding term, 4 eps (|P_k| + 2 |Q_k| + 2 |Q_(k-1)|) at most
    assert 0.5 <= deviation <= 0.5 + 20 * EPS * point_scale(spline) and removed.degree == 2 and len(removed.points) == 3
    assert gap_squared(spline, removed, native_samples(spline)) <= Fraction(deviation) ** 2


@pytest.mark.parametrize(
    ("knot", "times", "message"),
    [
        (0.25, 1, "must be one of the curve's knots, got 0.25, which is not in the knot vector"),
        (0.0, 1, r"only interior knots can be removed: .*domain \[0\.0, 1\.0\], got 0\.0"),
        (1.0, 1, "only interior knots"),
        (0.5, 2, "the knot 0.5 has multiplicity 1: it cannot be removed 2 times"),
        (0.5, 0, "times must be an integer >= 1, got 0"),
        (float("nan"), 1, "the knot must be a finite real number, got nan"),
    ],
)
def test_remove_knot_input_errors(knot: float, times: int, message: str) -> None:
    spline = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.raises(InvalidParameterError, match=message):
        spline.remove_knot(knot, times)


def test_bezier_has_no_knots_to_remove() -> None:
    with pytest.raises(UnsupportedOperationError, match="a Bezier curve has no interior knots"):
        BezierCurve([[0.0], [1.0]]).remove_knot(0.5)


# geomdl tests/test_BSpline_Curve2D.py (fixture spline_curve; GEOMDL_DELTA = 0.001): remove 0.33 / 0.66 once
# lowers the control point count and the multiplicity by one; geomdl removes without a tolerance, polarcad
# needs one (the knots are not removable) and returns the certified deviation.
GEOMDL_POINTS = [[5.0, 5.0], [10.0, 10.0], [20.0, 15.0], [35.0, 15.0], [45.0, 10.0], [50.0, 5.0]]
GEOMDL_KNOTS = [0.0, 0.0, 0.0, 0.0, 0.33, 0.66, 1.0, 1.0, 1.0, 1.0]


@pytest.mark.parametrize("knot", [0.33, 0.66])
def test_geomdl_remove_knot_cases(knot: float) -> None:
    spline = BSplineCurve(GEOMDL_POINTS, GEOMDL_KNOTS)
    removed, deviation = spline.remove_knot(knot, tolerance=50.0)
    assert len(removed.points) == len(spline.points) - 1
    assert knot not in removed.knots.tolist()
    assert gap_squared(spline, removed, native_samples(spline, 200)) <= Fraction(deviation) ** 2
    with pytest.raises(InvalidParameterError, match=f"removing the knot {knot}"):
        spline.remove_knot(knot)


def test_geomdl_insert_knot_cases_remove_back() -> None:
    # geomdl test_bspline_curve2d_insert_knot: (0.3, 1), (0.6, 1), (0.6, 2), evaluated there at (18.617, 13.377) etc.
    spline = BSplineCurve(GEOMDL_POINTS, GEOMDL_KNOTS)
    for u, times, value in [(0.3, 1, (18.617, 13.377)), (0.6, 1, (32.143, 14.328)), (0.6, 2, (32.143, 14.328))]:
        inserted = spline.insert_knot(u, times)
        assert np.abs(inserted(u) - value).max() < 0.001  # the peer's GEOMDL_DELTA
        back, deviation = inserted.remove_knot(u, times)
        assert back.knots.tolist() == GEOMDL_KNOTS
        assert deviation <= REMOVAL_ULPS * 3 * EPS * point_scale(inserted)


def test_geomdl_degree_reduce_case() -> None:
    # geomdl test_bspline_curve2d_degree_reduce_degree: degree 3 -> 2. (geomdl also gets 5 control points by
    # removing knots beyond exactness; polarcad keeps the C0 pieces unless a knot goes at no cost: 7 here)
    reduced, bound = BSplineCurve(GEOMDL_POINTS, GEOMDL_KNOTS).reduce_degree()
    assert reduced.degree == 2 and len(reduced.points) == 7
    assert gap_squared(BSplineCurve(GEOMDL_POINTS, GEOMDL_KNOTS), reduced, native_samples(reduced, 200)) <= Fraction(bound) ** 2


# ----------------------------------------------------------------------------- to_max_degree
@pytest.mark.parametrize("rational", [False, True])
def test_degree_30_to_25_within_tolerance(rational: bool) -> None:
    rng = np.random.default_rng(30)
    weights = rng.uniform(0.5, 2.0, 31) if rational else None
    curve = BezierCurve(rng.normal(size=(31, 3)), weights)
    spline, bound = curve.to_max_degree(25, 1e-9)
    assert spline.degree == 25 and bound <= 1e-9 and spline.domain == (0.0, 1.0)
    assert gap_squared(curve, spline, SAMPLES) <= Fraction(bound) ** 2
    assert (spline.points[0] == curve.points[0]).all() and (spline.points[-1] == curve.points[-1]).all()


def test_to_max_degree_of_a_spline_keeps_native_parameters() -> None:
    rng = np.random.default_rng(27)
    knots = [2.0] * 28 + [2.5] + [3.0] * 28
    spline = BSplineCurve(rng.normal(size=(29, 2)), knots)
    lean, bound = spline.to_max_degree(25, 1e-6)
    assert lean.degree == 25 and lean.domain == (2.0, 3.0) and bound <= 1e-6
    assert gap_squared(spline, lean, native_samples(spline)) <= Fraction(bound) ** 2


def test_to_max_degree_of_a_low_degree_curve_is_the_curve() -> None:
    curve = BezierCurve([[0.0], [1.0], [3.0]])
    spline, bound = curve.to_max_degree(25, 0.0)
    assert bound == 0.0 and spline.points.tolist() == curve.points.tolist()
    assert BSplineCurve.from_bezier(curve).to_max_degree(2, 0.0)[0] == BSplineCurve.from_bezier(curve)


def test_to_max_degree_gives_up_by_name() -> None:
    curve = BezierCurve(np.random.default_rng(4).normal(size=(8, 2)))
    with pytest.raises(InvalidParameterError, match="could not reach degree 1 .* after 30 halvings"):
        curve.to_max_degree(1, 0.0)
