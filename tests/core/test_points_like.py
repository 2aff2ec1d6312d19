"""Control points given as CAD frameworks' vectors, read by duck typing (no framework in this environment).

The stand-ins below behave like the real classes in what polarcad reads: CadQuery's
``Vector`` has ``toTuple()`` (and lower-case ``x``, ``y``, ``z``), build123d's has
``X``, ``Y``, ``Z`` and iterates over them. The real classes are tested in
tests/adapters/test_inputs.py.
"""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import polarcad
from polarcad import InvalidCurveError
from polarcad.core import _checks

NAN = float("nan")


class CadQueryVector:
    """Like ``cadquery.Vector``: coordinates by ``toTuple()``, always 3-d, not iterable."""

    def __init__(self, x: Any, y: Any, z: Any = 0.0) -> None:
        self.x, self.y, self.z = x, y, z

    def toTuple(self) -> tuple[Any, Any, Any]:  # CadQuery's name
        return (self.x, self.y, self.z)


class Build123dVector:
    """Like ``build123d.Vector``: ``X``, ``Y``, ``Z`` attributes, 3-d, iterable."""

    def __init__(self, x: Any, y: Any, z: Any = 0.0) -> None:
        self.X, self.Y, self.Z = x, y, z

    def __iter__(self) -> Iterator[Any]:
        return iter((self.X, self.Y, self.Z))


class Row:
    """A plain iterable of numbers that is neither a list, a tuple nor an array."""

    def __init__(self, *values: Any) -> None:
        self.values = values

    def __iter__(self) -> Iterator[Any]:
        return iter(self.values)


coordinate = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False)
rows = st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=1, max_size=8)
vector_classes = st.sampled_from([CadQueryVector, Build123dVector, Row])


@given(rows, st.lists(vector_classes, min_size=8, max_size=8))
def test_vectors_give_the_curve_of_their_coordinates_bitwise(points: list[tuple[float, float, float]], classes: list[type]) -> None:
    reference = polarcad.BezierCurve(points)
    given_as_vectors = [cls(*point) if index % 2 == 0 else point for index, (cls, point) in enumerate(zip(classes, points, strict=False))]
    curve = polarcad.BezierCurve(given_as_vectors)
    assert curve.points.tobytes() == reference.points.tobytes()
    assert curve.points.dtype == np.float64


@given(st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=2, max_size=8), vector_classes)
def test_bsplines_and_blossoms_read_vectors_too(points: list[tuple[float, float, float]], cls: type) -> None:
    vectors = [cls(*point) for point in points]
    degree = len(points) - 1
    knots = [0.0] * len(points) + [1.0] * len(points)
    assert polarcad.BSplineCurve(vectors, knots).points.tobytes() == polarcad.BSplineCurve(points, knots).points.tobytes()
    us = [0.25] * degree
    assert polarcad.blossom(vectors, us).tobytes() == polarcad.blossom(points, us).tobytes()


def test_rational_curves_from_vectors() -> None:
    quarter = [Build123dVector(1, 0), CadQueryVector(1, 1), (0, 1, 0)]
    curve = polarcad.BezierCurve(quarter, weights=[1, 2**-0.5, 1])
    reference = polarcad.BezierCurve([(1, 0, 0), (1, 1, 0), (0, 1, 0)], weights=[1, 2**-0.5, 1])
    assert curve.evaluate(np.linspace(0, 1, 9)).tobytes() == reference.evaluate(np.linspace(0, 1, 9)).tobytes()


def test_fraction_coordinates_of_a_vector_give_an_exact_curve() -> None:
    curve = polarcad.BezierCurve([CadQueryVector(Fraction(0), Fraction(1, 3), Fraction(0)), (Fraction(1), 0, 0)])
    assert curve.is_exact
    assert curve.evaluate([Fraction(1, 2)])[0].tolist() == [Fraction(1, 2), Fraction(1, 6), Fraction(0)]


def test_any_iterable_of_points_is_read() -> None:
    generator = (Build123dVector(x, x * x) for x in range(3))
    assert polarcad.BezierCurve(generator).points.tolist() == [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 4.0, 0.0]]
    objects = np.empty(2, dtype=object)
    objects[:] = [CadQueryVector(0, 0), CadQueryVector(1, 2)]
    assert polarcad.BezierCurve(objects).points.tolist() == [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0]]
    assert polarcad.BezierCurve((Row(0, 1), Row(2, 3))).points.tolist() == [[0.0, 1.0], [2.0, 3.0]]


@pytest.mark.parametrize(
    ("points", "message"),
    [
        # a vector is 3-d: mixed with 2-d tuples the rows disagree, and the message says why
        ([(0, 0), Build123dVector(1, 2)], r"ragged sequence \(a build123d or CadQuery Vector is 3-d: give every point 3 coordinates\)"),
        ([CadQueryVector(0, 0), (1, 2)], r"ragged sequence \(a build123d or CadQuery Vector is 3-d"),
        ([Build123dVector(0, NAN), (1, 2, 3)], r"control points must be finite, got nan at index \(0, 1\)"),
        ([CadQueryVector(0, "1"), (1, 2, 3)],
         r"must be real numbers \(float, int, Fraction or Decimal\), got '1' \(str\) at index \(0, 1\)"),
        ([CadQueryVector(True, 0), (1, 2, 3)], r"got the boolean True at index \(0, 0\)"),
        ([CadQueryVector(Fraction(1), 0.5), (1, 2, 3)], r"mix Fractions and floats"),
        ([(0, 0), {1, 2}], r"control point 1 must be an ordered sequence of numbers, got \{1, 2\} \(set\)"),
        ([(0, 0), {1: 2, 3: 4}], r"control point 1 must be an ordered sequence of numbers"),
        ([Row(0, 1), Row(2)], r"ragged sequence$"),
        ([(0, 0), 5], r"must be a rectangular array, got a ragged sequence"),
        ("abc", r"must be a 2-d array"),
        ({(0, 0), (1, 1)}, r"must be a 2-d array"),
    ],
)
def test_bad_vectors_get_the_clear_errors(points: Any, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        polarcad.BezierCurve(points)


def test_numeric_arrays_skip_the_per_point_reading(monkeypatch: pytest.MonkeyPatch) -> None:
    def fail(values: Any) -> Any:
        raise AssertionError("plain_points was called for a numeric array")

    monkeypatch.setattr(_checks, "plain_points", fail)
    points = np.arange(12.0).reshape(4, 3)
    assert polarcad.BezierCurve(points).points.tobytes() == points.tobytes()
    assert polarcad.BezierCurve(points.astype(np.int64)).points.tobytes() == points.tobytes()
    with pytest.raises(AssertionError, match="plain_points was called"):
        polarcad.BezierCurve(points.tolist())  # the test can fail: lists do go through it


def test_lists_of_rows_come_back_unread() -> None:
    rows = [[0, 1], (2, 3), np.array([4, 5])]
    assert _checks.plain_points(rows) == (rows, False)
    assert _checks.plain_points(rows)[0] is rows


def test_stack_points_are_3d_floats_from_any_vector_like() -> None:
    points = _checks.stack_points([(0, 0), [1, 2, 3], Build123dVector(4, 5), CadQueryVector(Fraction(1, 2), 0, 1), np.array([7.0, 8.0])])
    assert points == [(0.0, 0.0, 0.0), (1.0, 2.0, 3.0), (4.0, 5.0, 0.0), (0.5, 0.0, 1.0), (7.0, 8.0, 0.0)]


@pytest.mark.parametrize(
    ("points", "message"),
    [
        ([(0, 0)], r"at least 2 control points \(degree 1 or more\), got 1"),
        ([(0, 0), (1,)], r"control point 1 must be a point: a Vector, a Vertex or 2 or 3 real numbers, got \(1,\) \(tuple\)"),
        ([(0, 0), (1, 2, 3, 4)], r"control point 1 must be a point"),
        ([(0, 0), 1.5], r"control point 1 must be a point"),
        ([(0, 0), (False, 1)], r"control point 1 must be a point"),
        ([(0, 0), CadQueryVector(NAN, 0)], r"control point 1 must be finite, got \(nan, 0.0, 0.0\)"),
        ([(0, 0), (Fraction(10**400), 0)], r"control point 1 must fit in float64"),
        ("ab", r"the control points must be a sequence of points, got 'ab' \(str\)"),
        ({(0, 0), (1, 1)}, r"must be a sequence of points, got .* \(set\)"),
    ],
)
def test_stack_points_say_what_was_wrong(points: Any, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        _checks.stack_points(points)


def test_flat_points_flatten_sequences_of_points_and_refuse_bare_numbers() -> None:
    vector = Build123dVector(1, 2)
    assert _checks.flat_points([[(0, 0), [vector]], iter([(3, 4)])], "{number}") == [(0, 0), vector, (3, 4)]
    assert _checks.flat_points([[(0, 0), (True, 1)]], "{number}") == [(0, 0), (True, 1)]  # a bad point, for stack_points
    with pytest.raises(polarcad.InvalidParameterError, match=r"^number 0.25 here$"):
        _checks.flat_points([[(0, 0), (1, 1)], 0.25, 0.75], "number {number} here")


@pytest.mark.parametrize(
    ("start", "end", "extrapolate", "message"),
    [
        (-0.5, 1.0, False, r"start -0.5 lies outside the Bezier curve's parameter range \[0, 1\]; pass extrapolate=True"),
        (0.0, 1.0 + 2.0**-52, False, r"end 1.0000000000000002 lies outside"),
        (NAN, 1.0, True, r"start must be a finite real number, got nan"),
        (0.0, "1", False, r"end must be a finite real number, got '1' \(str\)"),
        (0.0, 1.0, 1, r"extrapolate must be True or False, got 1 \(int\)"),
    ],
)
def test_unit_piece_refuses_what_is_off_the_curve(start: Any, end: Any, extrapolate: Any, message: str) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=message):
        _checks.unit_piece(start, end, extrapolate)


def test_unit_piece_extrapolates_only_when_asked() -> None:
    assert _checks.unit_piece(0, 1) == (0.0, 1.0)
    assert _checks.unit_piece(Fraction(3, 4), 0.25) == (0.75, 0.25)
    assert _checks.unit_piece(-0.5, 3, extrapolate=True) == (-0.5, 3.0)


def test_closest_point_and_locate_take_framework_vectors() -> None:
    """The query points of closest_point, closest_points and locate are read like control points (issue 12)."""

    class Vector:  # build123d's Vector as polarcad sees it: X, Y, Z
        def __init__(self, x: float, y: float, z: float) -> None:
            self.X, self.Y, self.Z = x, y, z

    class TupleVector:  # CadQuery's: toTuple()
        def __init__(self, *xyz: float) -> None:
            self.xyz = xyz

        def toTuple(self) -> tuple[float, ...]:  # CadQuery spells it so
            return self.xyz

    curve = polarcad.BezierCurve([(0.0, 0.0, 0.0), (1.0, 2.0, 0.0), (2.0, 0.0, 0.0)])
    expected = curve.closest_point((1.0, 1.0, 0.0))
    assert curve.closest_point(Vector(1.0, 1.0, 0.0)) == expected
    assert curve.closest_point(TupleVector(1.0, 1.0, 0.0)) == expected
    ts, _ = curve.closest_points([Vector(1.0, 1.0, 0.0), (2.0, 0.0, 0.0)])
    assert ts.tolist() == [expected[0], 1.0]
