"""Bad input gets a clear PolarcadError that says what was expected and what came."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import polarcad
from polarcad import InvalidCurveError, InvalidParameterError, NumericalOverflowError, PolarcadError

NAN = float("nan")
INF = float("inf")
LINE = [[0.0, 0.0], [1.0, 1.0]]
QUADRATIC = [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]


@pytest.mark.parametrize(
    ("points", "message"),
    [
        ([[0.0, 0.0], [NAN, 1.0]], r"control points must be finite, got nan at index \(1, 0\)"),
        ([[0.0, INF]], r"control points must be finite, got inf at index \(0, 1\)"),
        ([], r"must be a 2-d array of shape \(number of points, dim\), got an array of shape \(0,\)"),
        (np.zeros((0, 2)), r"must not be empty, got an array of shape \(0, 2\)"),
        (np.zeros((2, 0)), r"must not be empty, got an array of shape \(2, 0\)"),
        ([[0.0, 0.0], [1.0]], r"must be a rectangular array, got a ragged sequence"),
        ([0.0, 1.0, 2.0], r"must be a 2-d array .* got an array of shape \(3,\)"),
        ([[["a"]]], r"must be a 2-d array"),
        ([["a", 0.0]], r"must be real numbers \(float, int, Fraction or Decimal\), got 'a' \(str\) at index \(0, 0\)"),
        ([[None, 0.0]], r"got None \(NoneType\)"),
        ([[True, 0.0]], r"got the boolean True"),
        ([[1j, 0.0]], r"got 1j \(complex\)"),
        (np.array([[1 + 1j]]), r"got an array of dtype complex128"),
        ([[Fraction(1), 0.5]], r"mix Fractions and floats"),
    ],
)
def test_bad_points(points, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        polarcad.BezierCurve(points)


@pytest.mark.parametrize(
    ("weights", "message"),
    [
        ([1.0], r"a curve with 2 control points needs 2 weights, got 1"),
        ([1.0, 1.0, 1.0], r"needs 2 weights, got 3"),
        ([1.0, 0.0], r"weights must be positive, got 0.0 at index 1"),
        ([-1.0, 1.0], r"weights must be positive, got -1.0 at index 0"),
        ([1.0, NAN], r"weights must be finite, got nan at index 1"),
        ([INF, 1.0], r"weights must be finite, got inf at index 0"),
        ([[1.0, 1.0]], r"weights must be a 1-d array, got an array of shape \(1, 2\)"),
        ([Fraction(1), 0.5], r"mix Fractions and floats"),
    ],
)
def test_bad_weights(weights, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        polarcad.BezierCurve(LINE, weights)


def test_exact_points_with_float_weights_are_refused() -> None:
    with pytest.raises(InvalidCurveError, match="points and weights mix Fractions and floats"):
        polarcad.BezierCurve([[Fraction(0)], [Fraction(1)]], [1.0, 2.0])


@pytest.mark.parametrize(
    ("coefficients", "message"),
    [
        ([[1.0, NAN]], r"power-form coefficients must be finite, got nan at index \(0, 1\)"),
        ([[1.0], [INF]], r"power-form coefficients must be finite, got inf at index \(1, 0\)"),
        ([], r"power-form coefficients must be a 2-d array"),
        ([["x"]], r"power-form coefficients must be real numbers"),
    ],
)
def test_bad_power_coefficients(coefficients, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        polarcad.BezierCurve.from_power(coefficients)


@pytest.mark.parametrize("bad", [NAN, INF, -INF, "0.5", None, True, 1j])
def test_bad_parameters(bad) -> None:
    curve = polarcad.BezierCurve(QUADRATIC)
    calls = [
        lambda: curve(bad),
        lambda: curve.segment(bad, 1.0),
        lambda: curve.segment(0.0, bad),
        lambda: curve.blossom(0.5, bad),
        lambda: curve.evaluate([0.5, bad]),
        lambda: curve.segments([[0.0, bad]]),
        lambda: curve.split(bad),
        lambda: curve.nli_table(bad, 0.5),
    ]
    for call in calls:
        with pytest.raises(InvalidParameterError, match="must be a finite real number, got"):
            call()


def test_non_finite_parameters_in_a_numpy_array() -> None:
    curve = polarcad.BezierCurve(QUADRATIC)
    with pytest.raises(InvalidParameterError, match=r"parameters must be finite, got nan at index 1"):
        curve.evaluate(np.array([0.0, NAN]))
    with pytest.raises(InvalidParameterError, match=r"intervals must be finite, got inf at index \(0, 1\)"):
        curve.segments(np.array([[0.0, INF]]))


def test_exact_curve_refuses_non_finite_parameters() -> None:
    curve = polarcad.BezierCurve([[Fraction(0)], [Fraction(1)]])
    with pytest.raises(InvalidParameterError, match="got nan"):
        curve.segment(NAN, 1)
    with pytest.raises(InvalidParameterError, match="got inf"):
        curve.evaluate([Fraction(1, 2), INF])


@pytest.mark.parametrize("count", [0, 1, 3])
def test_blossom_needs_degree_arguments(count: int) -> None:
    curve = polarcad.BezierCurve(QUADRATIC)
    message = rf"a degree 2 curve's polar form takes exactly 2 arguments, got {count}"
    with pytest.raises(InvalidParameterError, match=message):
        curve.blossom(*[0.5] * count)
    with pytest.raises(InvalidParameterError, match=message):
        curve.nli_table(*[0.5] * count)
    with pytest.raises(InvalidParameterError, match=message):
        polarcad.blossom(QUADRATIC, [0.5] * count)


@pytest.mark.parametrize(
    ("intervals", "message"),
    [
        ([0.0, 1.0], r"intervals must be a 2-d array, got an array of shape \(2,\)"),
        ([[0.0, 0.5, 1.0]], r"intervals must have shape \(N, 2\), got an array of shape \(1, 3\)"),
        (np.zeros((4, 1)), r"intervals must have shape \(N, 2\), got an array of shape \(4, 1\)"),
        ([[0.0, 1.0], [0.5]], r"intervals must be a rectangular array"),
    ],
)
def test_bad_batch_intervals(intervals, message: str) -> None:
    with pytest.raises(InvalidParameterError, match=message):
        polarcad.BezierCurve(QUADRATIC).segments(intervals)


def test_bad_split_parameters() -> None:
    curve = polarcad.BezierCurve(QUADRATIC)
    with pytest.raises(InvalidParameterError, match=r"strictly inside \(0, 1\), got 1.0"):
        curve.split(1.0)
    with pytest.raises(InvalidParameterError, match=r"strictly inside \(0, 1\), got 0.0"):
        curve.split(0.0)
    with pytest.raises(InvalidParameterError, match="strictly increasing, got 0.6 then 0.4"):
        curve.split(0.6, 0.4)
    with pytest.raises(InvalidParameterError, match="strictly increasing, got 0.5 then 0.5"):
        curve.split(0.5, 0.5)


@pytest.mark.parametrize("times", [-1, 1.5, "2", True])
def test_bad_elevation(times) -> None:
    with pytest.raises(InvalidParameterError, match="times must be a non-negative integer, got"):
        polarcad.BezierCurve(LINE).elevate(times)


def test_results_that_overflow() -> None:
    huge = polarcad.BezierCurve([[1e308], [-1e308], [1e308]])
    message = "overflowed: expected finite float64 values, got inf or nan"
    with pytest.raises(NumericalOverflowError, match=message):
        huge.segment(-10.0, 10.0)
    with pytest.raises(NumericalOverflowError, match=message):
        huge.evaluate([5.0])
    with pytest.raises(NumericalOverflowError, match=message):
        huge(-3.0)
    with pytest.raises(NumericalOverflowError, match=message):
        huge.segments([[0.0, 1.0], [-10.0, 10.0]])
    with pytest.raises(NumericalOverflowError, match=message):
        huge.derivative()
    with pytest.raises(NumericalOverflowError, match=message):
        polarcad.BezierCurve.from_power([[1e308], [1e308]])
    with pytest.raises(NumericalOverflowError, match=message):
        polarcad.BezierCurve([[0.0], [1.0]]).segment(0.0, 1e308).elevate().segment(-1e308, 1.0)


def test_rational_piece_whose_weights_change_sign() -> None:
    curve = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 0.1, 1.0])
    with pytest.raises(InvalidCurveError, match=r"segment on \[-3.0, 4.0\] is not a rational Bezier curve with positive"):
        curve.segment(-3.0, 4.0)
    with pytest.raises(InvalidCurveError, match=r"row 1 of the intervals"):
        curve.segments([[0.0, 1.0], [-3.0, 4.0]])


def test_every_error_is_a_polarcad_error_and_a_builtin() -> None:
    assert issubclass(InvalidCurveError, (PolarcadError, ValueError))
    assert issubclass(InvalidParameterError, ValueError)
    assert issubclass(NumericalOverflowError, OverflowError)
    assert issubclass(polarcad.UnsupportedOperationError, NotImplementedError)
    assert issubclass(polarcad.MissingDependencyError, ImportError)
    for error in (InvalidCurveError, InvalidParameterError, NumericalOverflowError):
        assert issubclass(error, PolarcadError)


def test_rational_curve_where_its_weight_function_vanishes() -> None:
    curve = polarcad.BezierCurve([[Fraction(0)], [Fraction(1)]], weights=[Fraction(5, 4), Fraction(1)])
    message = "the rational curve has no point there: its weight function is 0"
    with pytest.raises(InvalidParameterError, match=message):
        curve(5)
    with pytest.raises(InvalidParameterError, match=message):
        curve.evaluate([0, 5])
    with pytest.raises(InvalidParameterError, match=message):
        curve.to_float().evaluate([0.0, 5.0])
    with pytest.raises(InvalidParameterError, match=message):
        curve.blossom(5)
