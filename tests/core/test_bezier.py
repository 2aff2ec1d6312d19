"""Unit tests of BezierCurve: attributes, value semantics, each operation on known values."""

from __future__ import annotations

import pickle
from fractions import Fraction as Fr

import numpy as np
import pytest

import polarcad
from polarcad import BezierCurve

SEED_BB = [[Fr(2), Fr(-1)], [Fr(3), Fr(4)], [Fr(1), Fr(3)]]


def test_attributes_of_a_float_curve() -> None:
    curve = BezierCurve([[0, 0, 0], [1, 2, 3]])
    assert (curve.degree, curve.dim, curve.is_rational, curve.is_exact) == (1, 3, False, False)
    assert curve.points.dtype == np.float64 and curve.weights is None
    assert not curve.points.flags.writeable


def test_attributes_of_an_exact_rational_curve() -> None:
    curve = BezierCurve(SEED_BB, weights=[1, Fr(1, 2), 1])
    assert (curve.degree, curve.dim, curve.is_rational, curve.is_exact) == (2, 2, True, True)
    assert all(isinstance(x, Fr) for x in curve.points.flat)
    assert curve.weights.tolist() == [Fr(1), Fr(1, 2), Fr(1)]
    assert repr(curve) == (
        "BezierCurve(degree=2, dim=2, rational, exact, points=[[2, -1], [3, 4], [1, 3]], weights=[1, 1/2, 1])"
    )


def test_repr_abbreviates_long_polygons() -> None:
    text = repr(BezierCurve(np.arange(20.0)[:, None]))
    assert text.startswith("BezierCurve(degree=19, dim=1, polynomial, float64, points=[[0.0], [1.0], [2.0], ..., [18.0]")


def test_curves_are_immutable_values() -> None:
    curve = BezierCurve([[0.0], [1.0]])
    with pytest.raises(AttributeError, match="immutable"):
        curve.degree = 3  # type: ignore[misc]
    with pytest.raises(ValueError, match="read-only"):
        curve.points[0, 0] = 5.0
    source = np.array([[0.0], [1.0]])
    copy = BezierCurve(source)
    source[0, 0] = 7.0
    assert copy.points[0, 0] == 0.0
    assert curve == copy and hash(curve) == hash(copy)
    assert curve != BezierCurve([[0.0], [1.0]], weights=[1.0, 1.0])
    assert curve != curve.to_exact()
    assert pickle.loads(pickle.dumps(curve)) == curve
    assert {curve, copy} == {curve}


def test_a_pickled_piece_keeps_its_weights_bit_for_bit() -> None:
    piece = BezierCurve([[0.0], [1.0]], [1.0, 3.0]).segment(0, 1e7)  # weights past 2**20: the constructor would rescale
    assert float(piece.weights.max()) > 2.0**20
    copy = pickle.loads(pickle.dumps(piece))
    assert copy == piece and copy.weights.tobytes() == piece.weights.tobytes()
    spline = polarcad.BSplineCurve.from_bezier(piece, (0, 2))
    assert pickle.loads(pickle.dumps(spline)) == spline
    with pytest.raises(polarcad.InvalidCurveError, match="weights must be positive"):
        last = piece.weights[-1]
        pickle.loads(pickle.dumps(piece).replace(last.tobytes(), (-last).tobytes()))  # still checked on the way in


def test_dimension_one_and_degree_zero() -> None:
    point = BezierCurve([[3.0, 4.0]])
    assert point.degree == 0
    np.testing.assert_array_equal(point.segment(0.2, 0.9).points, [[3.0, 4.0]])
    np.testing.assert_array_equal(point.evaluate([0.0, 2.0]), [[3.0, 4.0], [3.0, 4.0]])
    np.testing.assert_array_equal(point.blossom(), [3.0, 4.0])
    np.testing.assert_array_equal(point.derivative().points, [[0.0, 0.0]])


def test_control_point_property_on_the_seed_curve() -> None:
    curve = BezierCurve(SEED_BB)
    assert curve.blossom(0, 0).tolist() == [2, -1]
    assert curve.blossom(0, 1).tolist() == [3, 4]
    assert curve.blossom(1, 1).tolist() == [1, 3]


def test_seed_power_form_gives_its_control_points_exactly() -> None:
    curve = BezierCurve.from_power([[Fr(1), Fr(3)], [Fr(0), Fr(1)], [Fr(-1), Fr(2)]])
    assert curve.points.tolist() == [[1, 3], [1, Fr(7, 2)], [0, 6]]
    assert curve.is_exact
    assert curve.to_power().tolist() == [[1, 3], [0, 1], [-1, 2]]
    # The seed's polar form F[u1, u2] = (1, 3) + (0, 1)(u1 + u2)/2 + (-1, 2) u1 u2
    u1, u2 = Fr(1, 3), Fr(-2, 5)
    expected = [1 + 0 * (u1 + u2) / 2 - u1 * u2, 3 + (u1 + u2) / 2 + 2 * u1 * u2]
    assert curve.blossom(u1, u2).tolist() == expected


def test_float_power_form() -> None:
    curve = BezierCurve.from_power([[1.0, 3.0], [0.0, 1.0], [-1.0, 2.0]])
    np.testing.assert_array_equal(curve.points, [[1.0, 3.0], [1.0, 3.5], [0.0, 6.0]])
    assert not curve.is_exact


def test_exact_segment_of_the_seed_curve() -> None:
    curve = BezierCurve(SEED_BB)
    piece = curve.segment(Fr(1, 4), Fr(3, 4))
    assert piece.points.tolist() == [[Fr(37, 16), Fr(9, 8)], [Fr(39, 16), Fr(23, 8)], [Fr(29, 16), Fr(25, 8)]]


def test_float_parameter_on_an_exact_curve_is_converted_exactly() -> None:
    curve = BezierCurve([[Fr(0)], [Fr(1)]])
    assert curve(0.1)[0] == Fr(0.1) == Fr(3602879701896397, 36028797018963968)
    assert curve.segment(0.1, 0.5).points[:, 0].tolist() == [Fr(0.1), Fr(1, 2)]


def test_fraction_parameter_on_a_float_curve_is_rounded() -> None:
    curve = BezierCurve([[0.0], [1.0]])
    assert curve(Fr(1, 3))[0] == 1 / 3


def test_segment_special_intervals() -> None:
    curve = BezierCurve([[0.0], [1.0], [4.0]])
    np.testing.assert_array_equal(curve.segment(0.0, 1.0).points, curve.points)
    np.testing.assert_array_equal(curve.segment(1.0, 0.0).points, curve.reverse().points)
    constant = curve.segment(0.5, 0.5)
    np.testing.assert_array_equal(constant.points, [[1.5], [1.5], [1.5]])
    np.testing.assert_array_equal(curve.segment(-1.0, 2.0).evaluate([0.0, 1.0]), [[0.0], [12.0]])


def test_rational_quarter_circle_pieces_stay_on_the_circle() -> None:
    quarter = BezierCurve([[Fr(1), Fr(0)], [Fr(1), Fr(1)], [Fr(0), Fr(1)]], weights=[Fr(2), Fr(1), Fr(1)])
    # weights (2, 1, 1): x^2 + y^2 is not 1, so use the standard (1, 1, 2) after checking it differs
    circle = BezierCurve([[Fr(1), Fr(0)], [Fr(1), Fr(1)], [Fr(0), Fr(1)]], weights=[Fr(1), Fr(1), Fr(2)])
    del quarter
    # (1, 1, 2) weights with these points: still a conic; test the exact reparametrization instead
    piece = circle.segment(Fr(1, 5), Fr(4, 5))
    for s in (Fr(0), Fr(1, 3), Fr(1)):
        assert piece(s).tolist() == circle((1 - s) * Fr(1, 5) + s * Fr(4, 5)).tolist()
    unit = BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
    for a, b in [(0.0, 1.0), (0.2, 0.7), (0.9, 0.1)]:
        x, y = unit.segment(a, b).evaluate(np.linspace(0, 1, 7)).T
        np.testing.assert_allclose(x * x + y * y, 1.0, rtol=0, atol=4 * np.finfo(float).eps)


def test_rational_segment_with_negative_weights_is_normalised() -> None:
    # Weight function 1 - 3t + 3t^2 ... stays positive, but its blossom at t=2, 3 can come out all negative
    curve = BezierCurve([[Fr(0)], [Fr(1)]], weights=[Fr(1), Fr(1, 4)])
    # w(t) = 1 - 3t/4 is negative on [2, 3]: both homogeneous weights negative, the same curve
    piece = curve.segment(2, 3)
    assert all(w > 0 for w in piece.weights)
    for s in (Fr(0), Fr(1, 2), Fr(1)):
        assert piece(s).tolist() == curve(2 + s).tolist()


def test_nli_table_stages_are_the_seed_diagram() -> None:
    curve = BezierCurve(SEED_BB)
    u1, u2 = Fr(1, 2), Fr(1, 3)
    table = curve.nli_table(u1, u2)
    assert table.parameters == (u1, u2)
    assert [stage.shape for stage in table] == [(3, 2), (2, 2), (1, 2)]
    assert table.stages[1].tolist() == [curve.blossom(u1, 0).tolist(), curve.blossom(u1, 1).tolist()]
    assert table.value.tolist() == curve.blossom(u1, u2).tolist()
    assert table.weights is None
    rational = BezierCurve(SEED_BB, weights=[1, 2, 1]).nli_table(u1, u2)
    assert [w.shape for w in rational.weights] == [(3,), (2,), (1,)]


def test_evaluate_shapes_and_call() -> None:
    curve = BezierCurve([[0.0, 1.0], [2.0, 3.0]])
    assert curve.evaluate([]).shape == (0, 2)
    assert curve.evaluate(np.linspace(0, 1, 5)).shape == (5, 2)
    np.testing.assert_array_equal(curve(0.5), [1.0, 2.0])


def test_segments_of_an_exact_curve_are_fractions() -> None:
    curve = BezierCurve(SEED_BB)
    batch = curve.segments([[Fr(1, 4), Fr(3, 4)], [1, 0]])
    assert batch.dtype == object
    assert batch[0].tolist() == curve.segment(Fr(1, 4), Fr(3, 4)).points.tolist()
    assert batch[1].tolist() == curve.reverse().points.tolist()
    assert curve.segments(np.zeros((0, 2))).shape == (0, 3, 2)


def test_rational_segments_return_type() -> None:
    curve = BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
    batch = curve.segments([[0.0, 0.5], [0.5, 1.0]])
    assert isinstance(batch, polarcad.RationalSegments)
    assert batch.points.shape == (2, 3, 2) and batch.weights.shape == (2, 3)
    points, weights = batch
    np.testing.assert_array_equal(points[1], curve.segment(0.5, 1.0).points)


def test_split_joins_are_bitwise_equal_and_ends_are_the_curves() -> None:
    rng = np.random.default_rng(3)
    for weights in (None, rng.uniform(0.5, 2, 8)):
        curve = BezierCurve(rng.normal(size=(8, 3)), weights)
        pieces = curve.split(0.1, 0.35, 0.9)
        assert len(pieces) == 4
        np.testing.assert_array_equal(pieces[0].points[0], curve.points[0])
        np.testing.assert_array_equal(pieces[-1].points[-1], curve.points[-1])
        for left, right in zip(pieces, pieces[1:], strict=False):
            assert left.points[-1].tobytes() == right.points[0].tobytes()
            if weights is not None:
                assert left.weights[-1].tobytes() == right.weights[0].tobytes()
    assert BezierCurve([[0.0], [1.0]]).split() == (BezierCurve([[0.0], [1.0]]),)


def test_reverse_elevate_derivative() -> None:
    curve = BezierCurve(SEED_BB)
    assert curve.reverse().points.tolist() == [[1, 3], [3, 4], [2, -1]]
    elevated = curve.elevate(2)
    assert elevated.degree == 4
    for t in (Fr(0), Fr(1, 3), Fr(5, 4)):
        assert elevated(t).tolist() == curve(t).tolist()
    assert curve.elevate(0) == curve
    # gamma'(t) = 2 (P1 - P0) (1 - t) + 2 (P2 - P1) t
    assert curve.derivative().points.tolist() == [[2, 10], [-4, -2]]
    rational = BezierCurve(SEED_BB, weights=[1, 2, 1])
    assert rational.elevate().degree == 3
    assert rational.elevate()(Fr(1, 3)).tolist() == rational(Fr(1, 3)).tolist()
    derivative = rational.derivative()  # issue 11: a rational curve's derivative is rational of degree 2d
    assert derivative.is_rational and derivative.degree == 4
    assert derivative(Fr(1, 3)).tolist() == rational.derivatives([Fr(1, 3)])[0, 1].tolist()
    with pytest.raises(polarcad.UnsupportedOperationError, match="to_power\\(\\) needs a polynomial curve"):
        rational.to_power()


def test_exact_and_float_conversions() -> None:
    curve = BezierCurve([[0.1, 0.2], [0.3, 0.4]], weights=[1.0, 0.5])
    exact = curve.to_exact()
    assert exact.is_exact and exact.points[0, 0] == Fr(0.1)
    assert exact.to_float() == curve
    assert exact.to_exact() is exact and curve.to_float() is curve


def test_blossom_function_on_arrays() -> None:
    np.testing.assert_array_equal(polarcad.blossom([[0.0], [1.0], [4.0]], [0.5, 1.0]), [2.5])
    assert polarcad.blossom(SEED_BB, [Fr(1, 2), Fr(1, 3)]).tolist() == [Fr(7, 3), Fr(13, 6)]
    np.testing.assert_array_equal(
        polarcad.blossom([[1.0, 0.0], [0.0, 1.0]], [0.5], weights=[1.0, 3.0]), [0.25, 0.75]
    )


def test_whole_interval_is_the_curve_itself() -> None:
    curve = BezierCurve([[0.1, 0.2], [0.3, 0.7], [0.9, 0.4]], weights=[1.0, 0.3, 3.0])
    assert curve.segment(0, 1) is curve
    assert curve.segment(1.0, 0.0) == curve.reverse()
    batch = curve.segments([[0.0, 1.0], [1.0, 0.0]])
    np.testing.assert_array_equal(batch.points[0], curve.points)
    np.testing.assert_array_equal(batch.points[1], curve.points[::-1])
    np.testing.assert_array_equal(batch.weights[1], curve.weights[::-1])


def test_segment_pieces_make_weights_positive_where_the_weight_function_is() -> None:
    curve = BezierCurve([[Fr(1), Fr(0)], [Fr(1), Fr(1)], [Fr(0), Fr(1)]], weights=[Fr(1), Fr(1, 2), Fr(1)])
    a, b = Fr(-1, 2), Fr(3, 2)
    with pytest.raises(polarcad.InvalidCurveError, match="positive weights"):
        curve.segment(a, b)
    breaks, pieces = curve.segment_pieces(a, b)
    assert breaks[0] == 0 and breaks[-1] == 1 and len(pieces) == len(breaks) - 1
    for (s0, s1), piece in zip(zip(breaks, breaks[1:], strict=False), pieces, strict=True):
        assert all(w > 0 for w in piece.weights)
        for s in (Fr(0), Fr(1, 3), Fr(1)):
            u = s0 + (s1 - s0) * s
            assert piece(s).tolist() == curve(a + (b - a) * u).tolist()
    for left, right in zip(pieces, pieces[1:], strict=False):
        assert left.points[-1].tolist() == right.points[0].tolist()
    polynomial = BezierCurve([[0.0], [1.0]])
    assert polynomial.segment_pieces(-2.0, 3.0) == ((0.0, 1.0), (polynomial.segment(-2.0, 3.0),))


def test_segment_pieces_refuse_a_weight_function_that_vanishes() -> None:
    # w(t) = 1 - 2t + ... : weights (1, -1) are not allowed, so build w with a root at t = 2
    curve = BezierCurve([[Fr(0)], [Fr(1)]], weights=[Fr(2), Fr(1)])  # w(t) = 2 - t
    with pytest.raises(polarcad.InvalidCurveError, match=r"its weight function is 0 (at|between) s = "):
        curve.segment_pieces(0, 3)
    with pytest.raises(polarcad.InvalidCurveError, match=r"its weight function is 0 at s = 1 .* passes through infinity"):
        curve.segment_pieces(0, 2)
    with pytest.raises(polarcad.InvalidCurveError, match=r"its weight function is 0 between s = 0.6"):
        curve.to_float().segment_pieces(0.0, 3.0)
