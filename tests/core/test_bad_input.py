"""Bad input at the core's public edge (issue 14): one test per root cause of the adversarial run, each able to fail.

Each test's docstring names its root cause (R..). Hypothesis draws the values: a few derandomized examples in
``make test``, ``$POLARCAD_FUZZ_EXAMPLES`` random ones in ``make fuzz`` (:func:`tests.hypothesis_settings.fuzz_settings`).
"""

from __future__ import annotations

import math
import time
from decimal import Decimal
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import polarcad
from polarcad.core import _numbers
from polarcad.core._checks import MAX_WEIGHT_RATIO
from polarcad.core.bezier import MAX_DEGREE_ELEVATED
from polarcad.errors import InvalidCurveError, InvalidParameterError, NumericalOverflowError, PolarcadError
from tests.hypothesis_settings import fuzz_settings

EPS = 2.0**-52
POINTS = [[0.3, 1.0], [1.0, 2.0], [2.0, 0.5]]
KNOTS = [0, 0, 0, 0.5, 1, 1, 1]
SPLINE_POINTS = [[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]


def _exact_curve() -> polarcad.BezierCurve:
    return polarcad.BezierCurve([[Fraction(x) for x in point] for point in POINTS])


# ---------------------------------------------------------------- R01: weights of any magnitude
def _weight(mantissa: float, exponent: int) -> float:
    return math.ldexp(mantissa, exponent)


weights_strategy = st.lists(
    # exponents from -1073: 0.5 * 2**-1073 is the smallest subnormal (2**-1074 would round half of it to 0.0)
    st.builds(_weight, st.floats(0.5, 1.0, exclude_max=True), st.integers(-1073, 1023)), min_size=2, max_size=5
)
coordinate = st.one_of(st.just(0.0), st.builds(_weight, st.floats(-1.0, 1.0).filter(lambda x: abs(x) >= 0.5), st.integers(-400, 400)))


def _exact_rational(points: list[list[float]], weights: list[float], t: Fraction) -> tuple[list[Fraction], list[Fraction]]:
    """The exact point at t and the documented error bound per coordinate (4 (d + 1) eps (S + |Q| S^w) / w)."""
    d = len(weights) - 1
    basis = [math.comb(d, i) * (1 - t) ** (d - i) * t**i for i in range(d + 1)]
    w = sum(Fraction(wi) * b for wi, b in zip(weights, basis, strict=True))
    values, bounds = [], []
    for j in range(len(points[0])):
        numerator = sum(Fraction(wi) * Fraction(p[j]) * b for wi, p, b in zip(weights, points, basis, strict=True))
        scale = sum(abs(Fraction(wi) * Fraction(p[j])) * b for wi, p, b in zip(weights, points, basis, strict=True))
        value = numerator / w
        values.append(value)
        bounds.append(4 * (d + 1) * Fraction(EPS) * (scale + abs(value) * w) / w)
    return values, bounds


@fuzz_settings(default=40)
@given(weights=weights_strategy, data=st.data(), t=st.sampled_from([0.0, 0.25, 0.5, 1.0]))
def test_weights_of_any_magnitude_keep_the_bound_or_are_refused(weights: list[float], data: Any, t: float) -> None:
    """R01: subnormal, tiny and huge weights: the point is within the documented bound, or a ratio beyond MAX_WEIGHT_RATIO is refused."""
    points = data.draw(st.lists(st.lists(coordinate, min_size=2, max_size=2), min_size=len(weights), max_size=len(weights)))
    if max(weights) / min(weights) > MAX_WEIGHT_RATIO:
        with pytest.raises(InvalidCurveError, match=r"at most 2\*\*512 .*MAX_WEIGHT_RATIO"):
            polarcad.BezierCurve(points, weights)
        return
    curve = polarcad.BezierCurve(points, weights)
    assert 2.0**-533 <= float(curve.weights.min()) and float(curve.weights.max()) < 2.0**21
    got = curve.evaluate([t])[0]
    exact, bounds = _exact_rational(points, weights, Fraction(t))
    for j in range(2):
        assert abs(Fraction(float(got[j])) - exact[j]) <= bounds[j], (j, float(got[j]), float(exact[j]), float(bounds[j]))


def test_subnormal_weights_of_the_findings() -> None:
    """R01: the findings' examples: all weights subnormal evaluates exactly; one subnormal weight is refused naming the limit."""
    assert polarcad.BezierCurve(POINTS, [5e-324] * 3)(0.0).tolist() == [0.3, 1.0]
    assert polarcad.BezierCurve([[2e-200], [2e-200]], [1e-200, 3e-200])(0.5).tolist() == [2e-200]
    with pytest.raises(InvalidCurveError, match="MAX_WEIGHT_RATIO"):
        polarcad.BezierCurve(POINTS, [1.0, 5e-324, 1.0])
    exact = polarcad.BezierCurve([[Fraction(3, 10)], [Fraction(1)]], [Fraction(1, 10**320), Fraction(3, 10**320)])
    assert exact.to_float()(0.0).tolist() == [0.3]


# ---------------------------------------------------------------- R05: beyond float64
huge = st.one_of(
    st.integers(2**1024, 2**1100),
    st.builds(Fraction, st.integers(2**1030, 2**1100), st.integers(1, 2**5)),
)


@fuzz_settings(default=20)
@given(value=huge, sign=st.sampled_from([1, -1]))
def test_numbers_beyond_float64(value: Any, sign: int) -> None:
    """R05: Python ints and Fractions beyond float64 -> NumericalOverflowError naming the limit (exact curves stay exact)."""
    value = sign * value
    limit = r"beyond float64's largest finite value 1.7976931348623157e\+308"
    if isinstance(value, int):
        with pytest.raises(NumericalOverflowError, match=limit):
            polarcad.BezierCurve([[value], [1]])
        with pytest.raises(NumericalOverflowError, match=limit):
            polarcad.BSplineCurve([[0.0], [1.0]], [0, 0, 1, abs(value)])
    exact = polarcad.BezierCurve([[Fraction(value)], [Fraction(1)]])
    assert exact.segment(0, Fraction(1, 2)).points[0, 0] == Fraction(value)
    assert exact.to_power()[0, 0] == Fraction(value)
    with pytest.raises(NumericalOverflowError, match=limit):
        exact.to_float()
    with pytest.raises(NumericalOverflowError, match=limit):
        polarcad.BezierCurve(POINTS).segment(Fraction(value), 1)
    with pytest.raises(NumericalOverflowError, match=limit):
        polarcad.BSplineCurve([[Fraction(0)], [Fraction(1)]], [0, 0, 1, Fraction(abs(value)) + 2]).to_float()


# ---------------------------------------------------------------- R06: numpy float widths on exact curves
numpy_float = st.sampled_from([np.float16, np.float32, np.float64, np.longdouble]).flatmap(
    lambda kind: st.floats(-1000, 1000, width=16 if kind is np.float16 else 32 if kind is np.float32 else 64).map(kind)
)


@fuzz_settings(default=30)
@given(value=numpy_float, integer=st.sampled_from([np.int8, np.uint16, np.int64, np.uint64]))
def test_numpy_scalars_on_exact_curves(value: Any, integer: Any) -> None:
    """R06: numpy float16/32/64/longdouble and numpy ints on an exact curve convert exactly, no TypeError."""
    curve = _exact_curve()
    expected = Fraction(*value.as_integer_ratio()) if isinstance(value, np.longdouble) else Fraction(float(value))
    assert curve.blossom(value, integer(1)).tolist() == curve.blossom(expected, Fraction(1)).tolist()
    assert curve.segment(value, 1) == curve.segment(expected, 1)
    assert polarcad.BezierCurve([[Fraction(1)], [integer(2)]]).points[1, 0] == Fraction(2)


# ---------------------------------------------------------------- R07, R08: values that are not real numbers
not_real = st.one_of(
    st.builds(np.datetime64, st.sampled_from(["2020-01-01", "1970-01-01T00:00:01"])),
    st.builds(np.timedelta64, st.integers(-5, 5), st.sampled_from(["s", "D"])),
    st.complex_numbers(allow_nan=False, allow_infinity=False),
    st.builds(np.complex128, st.complex_numbers(allow_nan=False, allow_infinity=False)),
    st.sampled_from([Decimal("sNaN"), Decimal("NaN"), Decimal("Infinity"), Decimal("-Infinity"), None, "0.5", b"1"]),
)


@fuzz_settings(default=40)
@given(value=not_real)
def test_values_that_are_not_real_numbers(value: Any) -> None:
    """R07, R08: datetime64/timedelta64, complex, Decimal NaN/sNaN/inf refused everywhere with a PolarcadError naming the type."""
    float_curve, exact_curve = polarcad.BezierCurve(POINTS), _exact_curve()
    for curve in (float_curve, exact_curve):
        with pytest.raises(InvalidParameterError, match="must be a finite real number"):
            curve.segment(value, 1)
        with pytest.raises(InvalidParameterError, match="must be a finite real number"):
            curve.evaluate([0.5, value])
    with pytest.raises(InvalidCurveError, match="must be real numbers"):
        polarcad.BezierCurve([[value, 0.0], [1.0, 2.0]])
    with pytest.raises(InvalidCurveError, match="must be real numbers"):
        polarcad.BezierCurve(POINTS, [1.0, value, 1.0])
    with pytest.raises(InvalidCurveError, match="must be real numbers"):
        polarcad.BSplineCurve(SPLINE_POINTS, [0, 0, 0, value, 1, 1, 1])


@fuzz_settings(default=20)
@given(value=st.decimals(allow_nan=False, allow_infinity=False, min_value=-10, max_value=10, places=6))
def test_finite_decimals_convert_exactly(value: Decimal) -> None:
    """R08: a finite Decimal is a real number: exact on an exact curve, rounded to nearest on a float curve."""
    assert _exact_curve().segment(value, 1) == _exact_curve().segment(Fraction(value), 1)
    assert polarcad.BezierCurve(POINTS).segment(value, 1) == polarcad.BezierCurve(POINTS).segment(float(value), 1)


def test_array_dtypes_that_are_not_real() -> None:
    """R07: arrays of dates, durations or complex numbers are refused by dtype."""
    dates = np.array(["2020-01-01", "2020-01-02"], dtype="datetime64[D]")
    for values in (dates, dates - dates[0], np.array([0.5 + 1j, 1.0])):
        with pytest.raises(InvalidParameterError, match="dtype"):
            polarcad.BezierCurve(POINTS).evaluate(values)
        with pytest.raises(InvalidCurveError, match="dtype"):
            polarcad.BezierCurve(POINTS, values[:1].repeat(3))


# ---------------------------------------------------------------- R09: deep nesting
def _nested(value: Any, depth: int) -> Any:
    for _ in range(depth):
        value = [value]
    return value


@fuzz_settings(default=15)
@given(depth=st.integers(5, 200))
def test_deep_nesting(depth: int) -> None:
    """R09: nesting far deeper than the expected shape is refused before numpy (which stops at 32 or 64 dimensions)."""
    with pytest.raises(InvalidCurveError, match="2-d array"):
        polarcad.BezierCurve(_nested(0.5, depth))
    with pytest.raises(InvalidCurveError, match="1-d array"):
        polarcad.BezierCurve(POINTS, _nested(1.0, depth))
    with pytest.raises(InvalidCurveError, match="1-d array"):
        polarcad.BSplineCurve(SPLINE_POINTS, _nested(0.0, depth))
    with pytest.raises(InvalidParameterError, match="1-d array"):
        polarcad.BezierCurve(POINTS).evaluate(_nested(0.5, depth))
    with pytest.raises(InvalidParameterError, match="2-d array"):
        polarcad.BezierCurve(POINTS).segments(_nested(0.5, depth))


# ---------------------------------------------------------------- R10: plain arguments
bad_argument = st.sampled_from([None, "x", 1.5, [1], object(), b"2", -1, np.float64(2.0), 1j])
bad_flag = st.sampled_from([None, "yes", 1, 0.0, [True], np.int64(1)])


@fuzz_settings(default=20)
@given(bad=bad_argument, flag=bad_flag)
def test_plain_arguments_are_checked(bad: Any, flag: Any) -> None:
    """R10: counts, flags, argument lists and break lists of the public API: a PolarcadError, never TypeError."""
    bezier = polarcad.BezierCurve(POINTS, [1.0, 0.5, 1.0])
    spline = polarcad.BSplineCurve(SPLINE_POINTS, KNOTS)
    left, right = polarcad.BezierCurve(POINTS).split(0.5)
    calls = [
        lambda: polarcad.blossom(POINTS, bad),
        lambda: polarcad.BSplineCurve.from_bezier_pieces([left, right], bad),
        lambda: polarcad.BSplineCurve.from_bezier(left, bad),
        lambda: bezier.segment_pieces(0, 1, max_depth=bad),
        lambda: bezier.elevate(bad),
        lambda: spline.elevate(bad),
        lambda: spline.insert_knot(0.25, bad),
        lambda: polarcad.join(bad),
        lambda: spline.trim(0.1, 0.2, extrapolate=flag),
        lambda: spline.evaluate([0.5], extrapolate=flag),
        lambda: spline(0.5, extrapolate=flag),
        lambda: spline.derivatives([0.5], 1, extrapolate=flag),
        lambda: spline.length(extrapolate=flag),
        lambda: spline.length(with_bound=flag),
        lambda: spline.parameter_at_length(0.5, fraction=flag),
        lambda: spline.closest_point([1.0, 1.0], every=flag),
    ]
    for call in calls:
        with pytest.raises(PolarcadError):
            call()


# ---------------------------------------------------------------- R11: 0-d arrays among the values
@fuzz_settings(default=20)
@given(wrap=st.lists(st.booleans(), min_size=7, max_size=7))
def test_zero_dimensional_arrays_are_numbers(wrap: list[bool]) -> None:
    """R11: 0-d numpy arrays (any dtype) among points, weights, knots and parameters read as their numbers, never 'ragged'."""
    def maybe(values: list[Any]) -> list[Any]:
        return [np.array(v) if w else v for v, w in zip(values, wrap, strict=False)]

    spline = polarcad.BSplineCurve([maybe(p) for p in SPLINE_POINTS], maybe(KNOTS), maybe([1.0, 2.0, 2.0, 1.0]))
    assert spline == polarcad.BSplineCurve(SPLINE_POINTS, KNOTS, [1.0, 2.0, 2.0, 1.0])
    assert spline.evaluate(maybe([0.25, 0.5, 0.75])).tolist() == spline.evaluate([0.25, 0.5, 0.75]).tolist()
    exact = _exact_curve()
    assert exact.segment(np.array(Fraction(1, 3), dtype=object), np.array(1)) == exact.segment(Fraction(1, 3), 1)


# ---------------------------------------------------------------- R15: elevate's bound
@fuzz_settings(default=20)
@given(times=st.one_of(st.integers(MAX_DEGREE_ELEVATED, 10**400), st.builds(np.uint64, st.integers(2**40, 2**64 - 1))))
def test_elevate_is_bounded(times: Any) -> None:
    """R15: elevate(times) past MAX_DEGREE_ELEVATED (or an exact B-spline's MAX_ELEVATION_WORK) is refused at once, naming the limit."""
    start = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="MAX_DEGREE_ELEVATED"):
        polarcad.BezierCurve(POINTS).elevate(times)
    with pytest.raises(InvalidParameterError, match="MAX_DEGREE_ELEVATED"):
        polarcad.BSplineCurve(SPLINE_POINTS, KNOTS).elevate(times)
    with pytest.raises(InvalidParameterError, match="MAX_ELEVATION_WORK"):  # issue 17: the limit is the exact curves' only
        polarcad.BSplineCurve(SPLINE_POINTS, KNOTS).to_exact().elevate(30)
    assert time.perf_counter() - start < 1.0
    assert polarcad.BSplineCurve(SPLINE_POINTS, KNOTS).elevate(30).degree == 2 + 30  # float64: no work limit
    assert polarcad.BezierCurve(POINTS).elevate(MAX_DEGREE_ELEVATED - 2).degree == MAX_DEGREE_ELEVATED


# ---------------------------------------------------------------- R16: masked arrays
@fuzz_settings(default=20)
@given(mask=st.lists(st.booleans(), min_size=6, max_size=6))
def test_masked_arrays(mask: list[bool]) -> None:
    """R16: a masked array with a masked entry is refused (missing data); one with none is its data."""
    points = np.ma.array(POINTS, mask=np.reshape(mask, (3, 2)))
    weights = np.ma.array([1.0, 0.5, 1.0], mask=mask[:3])
    parameters = np.ma.array([0.0, 0.5, 1.0], mask=mask[3:])
    if any(mask):
        with pytest.raises(PolarcadError, match="mask"):
            polarcad.BezierCurve(points, weights if any(mask[:3]) else None)
            polarcad.BezierCurve(POINTS).evaluate(parameters)
        with pytest.raises(InvalidCurveError, match="mask"):
            polarcad.BezierCurve([points[0], points[1], points[2]], weights if any(mask[:3]) else None)
        return
    assert polarcad.BezierCurve(points, weights) == polarcad.BezierCurve(POINTS, [1.0, 0.5, 1.0])


def test_masked_values_inside_lists() -> None:
    """R16: np.ma.masked among plain values is missing data too."""
    with pytest.raises(InvalidCurveError, match="masked"):
        polarcad.BezierCurve([[np.ma.masked, 1.0], [2.0, 3.0]])
    with pytest.raises(InvalidParameterError, match="masked"):
        polarcad.BezierCurve(POINTS).evaluate([0.5, np.ma.masked])


# ---------------------------------------------------------------- R17: immutable curves
@pytest.mark.parametrize("exact", [False, True], ids=["float", "exact"])
@pytest.mark.parametrize("kind", ["bezier", "bspline"])
def test_curve_arrays_cannot_be_made_writable(kind: str, exact: bool) -> None:
    """R17: points, weights and knots of both curve classes, float and exact: setflags(write=True) raises, nothing changes."""
    if kind == "bezier":
        curve: Any = polarcad.BezierCurve(POINTS, [1.0, 2.0, 1.0])
    else:
        curve = polarcad.BSplineCurve(SPLINE_POINTS, KNOTS, [1.0, 2.0, 2.0, 1.0])
    curve = curve.to_exact() if exact else curve
    for derived in (curve, curve.reverse(), curve.elevate(1)):
        for name in ("points", "weights", "knots")[: 3 if kind == "bspline" else 2]:
            array = getattr(derived, name)
            before = array.tolist()
            with pytest.raises(ValueError, match="WRITEABLE"):
                array.setflags(write=True)
            with pytest.raises(ValueError, match="read-only"):
                array[0] = array[-1]
            assert getattr(derived, name).tolist() == before


# ---------------------------------------------------------------- R33: batch rows against memory
@fuzz_settings(default=10)
@given(rows=st.integers(10**9, 10**12))
def test_huge_batches_are_refused_up_front(rows: int) -> None:
    """R33: segments / evaluate of a zero-copy view with 1e9+ rows: refused before any allocation, naming size and limit."""
    curve = polarcad.BezierCurve(POINTS, [1.0, 0.5, 1.0])
    spline = polarcad.BSplineCurve(SPLINE_POINTS, KNOTS)
    intervals = np.broadcast_to(np.array([0.0, 1.0]), (rows, 2))
    parameters = np.broadcast_to(np.array(0.5), (rows,))
    start = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="would need about .* bytes, more than the .* bytes of memory available"):
        curve.segments(intervals)
    with pytest.raises(InvalidParameterError, match="memory available"):
        curve.evaluate(parameters)
    with pytest.raises(InvalidParameterError, match="memory available"):
        spline.evaluate(parameters)
    assert time.perf_counter() - start < 1.0


def test_batch_limit_is_the_available_memory(monkeypatch: pytest.MonkeyPatch) -> None:
    """R33: the limit is what available_bytes() says (the machine's available memory): a small limit refuses small batches."""
    curve = polarcad.BezierCurve(POINTS)
    assert curve.evaluate(np.linspace(0, 1, 1000)).shape == (1000, 2)
    monkeypatch.setattr(_numbers, "available_bytes", lambda: 10_000)
    assert curve.evaluate(np.linspace(0, 1, 10_000)).shape == (10_000, 2)  # below SMALL_BATCH_BYTES: not asked
    monkeypatch.setattr(_numbers, "SMALL_BATCH_BYTES", 0)
    with pytest.raises(InvalidParameterError, match="10000 rows would need"):
        curve.evaluate(np.linspace(0, 1, 10_000))
