"""Property tests (Hypothesis) of the polar-form identities, in exact arithmetic.

Exact curves make every identity an equality, not a tolerance.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, example, given
from hypothesis import strategies as st

from polarcad import BezierCurve, InvalidParameterError

numbers = st.fractions(min_value=-8, max_value=8, max_denominator=12)
unit = st.fractions(min_value=0, max_value=1, max_denominator=12)
positive = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=8)


@st.composite
def curves(draw, max_degree: int = 5, rational: bool | None = None) -> BezierCurve:
    degree = draw(st.integers(0, max_degree))
    dim = draw(st.integers(1, 3))
    points = [[draw(numbers) for _ in range(dim)] for _ in range(degree + 1)]
    if rational is None:
        rational = draw(st.booleans())
    weights = [draw(positive) for _ in range(degree + 1)] if rational else None
    return BezierCurve(points, weights)


def rows(array: np.ndarray) -> list:
    return np.asarray(array).tolist()


@given(curves(), st.data())
def test_symmetry(curve: BezierCurve, data: st.DataObject) -> None:
    arguments = unit if curve.is_rational else numbers  # where a rational blossom's weight stays positive
    us = data.draw(st.lists(arguments, min_size=curve.degree, max_size=curve.degree))
    shuffled = data.draw(st.permutations(us))
    assert rows(curve.blossom(*us)) == rows(curve.blossom(*shuffled))


@given(curves(rational=False), st.data(), numbers, numbers, numbers)
def test_multi_affine_in_each_argument(curve: BezierCurve, data: st.DataObject, x, y, s) -> None:
    assume(curve.degree >= 1)
    us = data.draw(st.lists(numbers, min_size=curve.degree, max_size=curve.degree))
    k = data.draw(st.integers(0, curve.degree - 1))
    mixed = us[:k] + [(1 - s) * x + s * y] + us[k + 1 :]
    at_x = curve.blossom(*(us[:k] + [x] + us[k + 1 :]))
    at_y = curve.blossom(*(us[:k] + [y] + us[k + 1 :]))
    assert rows(curve.blossom(*mixed)) == rows((1 - s) * at_x + s * at_y)


@given(curves(), numbers)
def test_diagonal_is_the_curve(curve: BezierCurve, t) -> None:
    if curve.is_rational:
        assume(BezierCurve([[w] for w in curve.weights])(t)[0] != 0)  # the weight function at t
    assert rows(curve.blossom(*[t] * curve.degree)) == rows(curve(t)) == rows(curve.evaluate([t])[0])


@given(curves())
def test_control_point_property(curve: BezierCurve) -> None:
    d = curve.degree
    for i in range(d + 1):
        assert rows(curve.blossom(*([0] * (d - i) + [1] * i))) == rows(curve.points[i])


@given(curves(rational=False), numbers, numbers, numbers)
def test_reparametrization_property(curve: BezierCurve, a, b, s) -> None:
    piece = curve.segment(a, b)
    d = curve.degree
    for i in range(d + 1):
        assert rows(piece.points[i]) == rows(curve.blossom(*([a] * (d - i) + [b] * i)))
    assert rows(piece(s)) == rows(curve((1 - s) * a + s * b))


@given(curves(rational=True), unit, unit, numbers)
@example(BezierCurve([[Fraction(0)], [Fraction(0)]], [Fraction(18, 7), Fraction(4)]), Fraction(3, 5), Fraction(0), Fraction(4))
def test_reparametrization_of_rational_curves(curve: BezierCurve, a, b, s) -> None:
    t = (1 - s) * a + s * b
    try:
        expected = rows(curve(t))
    except InvalidParameterError:  # the weight function is 0 at t (s extrapolates): the piece has no point there either
        with pytest.raises(InvalidParameterError, match="no point there"):
            curve.segment(a, b)(s)
        return
    assert rows(curve.segment(a, b)(s)) == expected


@given(curves(rational=False), numbers, numbers, numbers, numbers)
def test_segment_of_a_segment_is_one_segment(curve: BezierCurve, a, b, c, e) -> None:
    inner = curve.segment(a, b).segment(c, e)
    assert inner == curve.segment(a + c * (b - a), a + e * (b - a))


@given(curves(rational=True), unit, unit, unit, unit)
def test_segment_of_a_segment_rational(curve: BezierCurve, a, b, c, e) -> None:
    inner = curve.segment(a, b).segment(c, e)
    outer = curve.segment(a + c * (b - a), a + e * (b - a))
    assert rows(inner.points) == rows(outer.points)
    # weights agree up to the homogeneous scale: compare the ratios
    assert rows(inner.weights * outer.weights[0]) == rows(outer.weights * inner.weights[0])


@given(
    st.integers(0, 12).flatmap(
        lambda degree: st.tuples(
            st.lists(st.lists(st.floats(-1e6, 1e6), min_size=2, max_size=2), min_size=degree + 1, max_size=degree + 1),
            st.one_of(st.none(), st.lists(st.floats(0.1, 10), min_size=degree + 1, max_size=degree + 1)),
        )
    ),
    st.lists(st.floats(0, 1, exclude_min=True, exclude_max=True), min_size=1, max_size=5, unique=True),
)
def test_split_joins_bitwise_equal(polygon, ts) -> None:
    points, weights = polygon
    curve = BezierCurve(points, weights)
    pieces = curve.split(*sorted(ts))
    assert len(pieces) == len(ts) + 1
    assert pieces[0].points[0].tobytes() == curve.points[0].tobytes()
    assert pieces[-1].points[-1].tobytes() == curve.points[-1].tobytes()
    for left, right in zip(pieces, pieces[1:], strict=False):
        assert left.points[-1].tobytes() == right.points[0].tobytes()
        if weights is not None:
            assert left.weights[-1].tobytes() == right.weights[0].tobytes()


@given(curves(rational=False))
def test_power_form_round_trip(curve: BezierCurve) -> None:
    assert BezierCurve.from_power(curve.to_power()) == curve


@given(st.integers(0, 6).flatmap(lambda d: st.lists(st.lists(numbers, min_size=2, max_size=2), min_size=d + 1, max_size=d + 1)), numbers)
def test_from_power_evaluates_the_polynomial(coefficients, t) -> None:
    curve = BezierCurve.from_power(coefficients)
    expected = [sum(a[k] * t**j for j, a in enumerate(coefficients)) for k in range(2)]
    assert rows(curve(t)) == expected


@given(curves(), numbers, st.integers(0, 3))
def test_elevation_keeps_the_curve(curve: BezierCurve, t, times: int) -> None:
    if curve.is_rational:
        assume(BezierCurve([[w] for w in curve.weights])(t)[0] != 0)  # the weight function at t
    elevated = curve.elevate(times)
    assert elevated.degree == curve.degree + times
    assert rows(elevated(t)) == rows(curve(t))


@given(curves(), numbers)
def test_reverse(curve: BezierCurve, t) -> None:
    assert rows(curve.reverse()(t)) == rows(curve(1 - t))
    assert curve.reverse().reverse() == curve


@given(curves(rational=False), numbers)
def test_derivative_is_the_hodograph(curve: BezierCurve, t) -> None:
    assume(curve.degree >= 1)
    d = curve.degree
    hodograph = d * (curve.blossom(*([t] * (d - 1) + [1])) - curve.blossom(*([t] * (d - 1) + [0])))
    assert rows(curve.derivative()(t)) == rows(hodograph)
    power = curve.to_power()
    expected = [sum(j * a[k] * t ** (j - 1) for j, a in enumerate(power) if j) for k in range(curve.dim)]
    assert rows(curve.derivative()(t)) == expected
