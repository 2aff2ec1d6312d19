"""The shared surface base: checked grids, value semantics, exact/float conversion and the u-/v-curve views."""

from __future__ import annotations

import pickle
from fractions import Fraction

import numpy as np
import pytest

from polarcad.core.surface import BezierSurface
from polarcad.core.surface_base import surface_arrays
from polarcad.errors import InvalidCurveError, InvalidParameterError, NumericalOverflowError, PolarcadError

RNG = np.random.default_rng(16)


def _surface(m: int = 2, n: int = 3, dim: int = 3, rational: bool = True) -> BezierSurface:
    points = RNG.uniform(-2.0, 2.0, (m + 1, n + 1, dim))
    weights = RNG.uniform(0.5, 2.0, (m + 1, n + 1)) if rational else None
    return BezierSurface(points, weights)


def test_the_arrays_are_checked_and_read_only() -> None:
    surface = _surface()
    assert surface.points.shape == (3, 4, 3) and surface.weights is not None and surface.weights.shape == (3, 4)
    assert surface.degrees == (2, 3) and surface.degree_u == 2 and surface.degree_v == 3 and surface.dim == 3
    assert surface.is_rational and not surface.is_exact
    for array in (surface.points, surface.weights):
        with pytest.raises(ValueError, match="WRITEABLE"):
            array.setflags(write=True)
    with pytest.raises(AttributeError, match="immutable"):
        surface._points = np.zeros((1, 1, 1))  # type: ignore[misc]  # the point: immutability is enforced at run time
    with pytest.raises(AttributeError, match="use degree_u, degree_v or degrees"):
        _ = surface.degree


def test_the_constructor_copies_its_input() -> None:
    points = np.zeros((2, 2, 1))
    surface = BezierSurface(points)
    points[0, 0, 0] = 5.0
    assert surface.points[0, 0, 0] == 0.0


@pytest.mark.parametrize(
    ("points", "weights", "message"),
    [
        ([[0.0, 1.0], [2.0, 3.0]], None, r"must be a 3-d array of shape \(m \+ 1, n \+ 1, dim\).*got an array of shape \(2, 2\)"),
        (np.zeros((2, 2)), None, r"must be a 3-d array of shape \(m \+ 1, n \+ 1, dim\).*got an array of shape \(2, 2\)"),
        ([[[0.0], [1.0]], [[2.0]]], None, "must be a rectangular array, got a ragged sequence"),
        (np.zeros((0, 2, 3)), None, r"must not be empty, got an array of shape \(0, 2, 3\)"),
        ([[[0.0], [float("nan")]]], None, r"control points must be finite, got nan at index \(0, 1, 0\)"),
        ([[[0.0], [True]]], None, r"got the boolean True at index \(0, 1, 0\)"),
        ([[[0.0], [1j]]], None, r"got 1j \(complex\) at index \(0, 1, 0\)"),
        ([[[Fraction(1)], [0.5]]], None, "mix Fractions and floats"),
        ([[[Fraction(1)], [Fraction(2)]]], [[1.0, 1.0]], "mix Fractions and floats"),
        (np.zeros((2, 3, 1)), np.ones((3, 2)), r"a 2 x 3 grid of control points needs weights of shape \(2, 3\), got \(3, 2\)"),
        (
            np.zeros((2, 3, 1)),
            np.ones(6),
            r"weights must be a 2-d array of shape \(m \+ 1, n \+ 1\), one per control point, got an array of shape \(6,\)",
        ),
        (np.zeros((2, 2, 1)), [[1.0, 1.0], [0.0, 1.0]], r"weights must be positive, got 0.0 at index \(1, 0\)"),
        (np.zeros((2, 2, 1)), [[1.0, 1.0], [1.0, -2.0]], r"weights must be positive, got -2.0 at index \(1, 1\)"),
        (np.zeros((2, 2, 1)), [[1.0, float("inf")], [1.0, 1.0]], r"weights must be finite, got inf at index \(0, 1\)"),
        ([[[Fraction(0)], [Fraction(1)]]], [[Fraction(1), Fraction(-1, 3)]], r"weights must be positive, got -1/3 at index \(0, 1\)"),
    ],
)
def test_bad_grids_are_refused_saying_what_was_expected(points: object, weights: object, message: str) -> None:
    with pytest.raises(InvalidCurveError, match=message):
        BezierSurface(points, weights)  # type: ignore[arg-type]  # the point: bad input refused at run time


def test_weights_beyond_the_ratio_limit_are_refused() -> None:
    with pytest.raises(InvalidCurveError, match=r"ratio largest / smallest of at most 2\*\*512"):
        BezierSurface(np.zeros((1, 2, 1)), [[1.0, 5e-324]])


def test_float_weights_are_scaled_by_a_power_of_two() -> None:
    surface = BezierSurface(np.zeros((1, 2, 1)), [[2.0**-1000, 2.0**-999]])
    assert surface.weights is not None and surface.weights.tolist() == [[0.5, 1.0]]


def test_surface_arrays_checks_extra_arrays() -> None:
    points, weights, exact, (knots,) = surface_arrays(np.zeros((2, 2, 1)), None, u_knots=[0, 0, 1, 1])
    assert weights is None and not exact and knots.tolist() == [0.0, 0.0, 1.0, 1.0] and points.dtype == np.float64
    with pytest.raises(InvalidCurveError, match=r"u_knots must be finite, got nan at index 1"):
        surface_arrays(np.zeros((2, 2, 1)), None, u_knots=[0.0, float("nan")])
    _, _, exact, (knots,) = surface_arrays([[[Fraction(1)]]], None, u_knots=[0, 1])
    assert exact and knots.tolist() == [Fraction(0), Fraction(1)]


def test_framework_vectors_are_read_row_by_row() -> None:
    class Vector:  # a stand-in for build123d's Vector
        def __init__(self, x: float, y: float, z: float) -> None:
            self.X, self.Y, self.Z = x, y, z

    surface = BezierSurface([[Vector(0, 0, 0), Vector(0, 1, 0)], [Vector(1, 0, 0), Vector(1, 1, 2)]])
    assert surface.points.tolist() == [[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 2.0]]]


def test_exact_and_float_conversions_round_trip() -> None:
    surface = _surface()
    exact = surface.to_exact()
    assert exact.is_exact and exact.points.dtype == object and exact.weights is not None
    assert all(isinstance(x, Fraction) for x in exact.points.ravel())
    assert exact.to_float() == surface and exact.to_exact() is exact and surface.to_float() is surface
    assert np.array_equal(exact.to_float().points, surface.points)
    tiny = BezierSurface([[[Fraction(1, 3)], [Fraction(1)]]], [[Fraction(1, 2**1400), Fraction(3, 2**1401)]])
    assert tiny.to_float().weights is not None and tiny.to_float().weights.tolist() == [[1.0, 1.5]]
    with pytest.raises(NumericalOverflowError, match=r"the float64 points\[0, 0, 0\] is about 1e\+400"):
        BezierSurface([[[Fraction(10**400)]]]).to_float()


def test_equality_hash_pickle_and_repr() -> None:
    surface = _surface(1, 2, 2)
    same = BezierSurface(surface.points.copy(), None if surface.weights is None else surface.weights.copy())
    assert surface == same and hash(surface) == hash(same)
    assert surface != surface.to_exact() and surface != BezierSurface(surface.points)
    assert surface != surface.transpose() and surface.transpose().transpose() == surface
    assert pickle.loads(pickle.dumps(surface)) == surface
    assert pickle.loads(pickle.dumps(surface.to_exact())) == surface.to_exact()
    assert hash(surface.to_exact()) == hash(surface.to_exact())
    assert repr(BezierSurface([[[Fraction(1, 3)], [Fraction(1)]]], [[1, 2]])) == (
        "BezierSurface(degrees=(0, 1), dim=1, rational, exact, points=[[[1/3], [1]]], weights=[[1, 2]])"
    )
    big = repr(BezierSurface(np.zeros((7, 7, 1))))
    assert big.startswith("BezierSurface(degrees=(6, 6), dim=1, polynomial, float64, points=[[[0.0], [0.0], [0.0], ..., [0.0], [0.0]], ")


def test_a_pickled_patch_keeps_its_weights_bit_for_bit() -> None:
    """An extrapolated rational patch's weights reach 2e7, past the constructor's [2**-20, 2**20] (which would rescale them)."""
    patch = BezierSurface([[[0.0], [1.0]], [[2.0], [3.0]]], weights=[[1.0, 3.0], [1.0, 1.0]]).patch(0, 1, 0, 1e7)
    assert patch.weights is not None and patch.weights.max() > 2.0**20
    copy = pickle.loads(pickle.dumps(patch))
    assert copy == patch and hash(copy) == hash(patch)
    assert copy.weights is not None and copy.weights.tobytes() == patch.weights.tobytes()
    with pytest.raises(InvalidCurveError, match="weights must be positive, got -1.0 at index"):
        pickle.loads(pickle.dumps(patch).replace(np.float64(1.0).tobytes(), np.float64(-1.0).tobytes(), 1))


def test_homogeneous_points() -> None:
    surface = BezierSurface([[[1.0, 2.0], [3.0, 4.0]]], [[2.0, 0.5]])
    assert surface.homogeneous_points.tolist() == [[[2.0, 4.0, 2.0], [1.5, 2.0, 0.5]]]
    assert BezierSurface([[[1.0, 2.0]]]).homogeneous_points.tolist() == [[[1.0, 2.0, 1.0]]]
    exact = BezierSurface([[[Fraction(1, 3)]]], [[Fraction(3)]]).homogeneous_points
    assert exact.tolist() == [[[Fraction(1), Fraction(3)]]]


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("exact", [False, True])
def test_the_curve_views_and_their_inverses_are_bit_for_bit(rational: bool, exact: bool) -> None:
    surface = _surface(2, 3, 3, rational)
    surface = surface.to_exact() if exact else surface
    c = 4 if rational else 3
    u_view, v_view = surface._u_curve_values(), surface._v_curve_values()
    assert u_view.shape == (3, 4 * c) and v_view.shape == (4, 3 * c)
    homogeneous = surface.homogeneous_points if rational else surface.points
    assert np.array_equal(u_view[1, c : 2 * c], homogeneous[1, 1]) and np.array_equal(v_view[1, c : 2 * c], homogeneous[1, 1])
    back = surface._from_u_curve_values(u_view, "the surface")
    if exact or not rational:
        assert back == surface
    else:  # (w P) / w: two roundings of eps / 2 relative each
        assert np.all(np.abs(back.points - surface.points) <= np.finfo(float).eps * np.abs(surface.points))
    kept_u = surface._from_u_curve_values(u_view, "the surface", keep=(0, 2))
    kept_v = surface._from_v_curve_values(v_view, "the surface", keep=(0, 3))
    assert np.array_equal(kept_u.points[[0, 2]], surface.points[[0, 2]]) and np.array_equal(
        kept_v.points[:, [0, 3]], surface.points[:, [0, 3]]
    )
    if exact or not rational:
        assert kept_u == surface and kept_v == surface
        assert surface._from_v_curve_values(v_view[::-1], "the reversal") == surface.reverse_v()
        assert surface._from_u_curve_values(u_view[::-1], "the reversal", keep=(2, 0)) == surface.reverse_u()
    thin = BezierSurface(surface.points[[0, -1]][:, [0, -1]], None if surface.weights is None else surface.weights[[0, -1]][:, [0, -1]])
    assert thin._from_u_curve_values(thin._u_curve_values()[::-1], "the reversal", keep=(1, 0)) == thin.reverse_u()
    assert thin._from_v_curve_values(thin._v_curve_values()[::-1], "the reversal", keep=(1, 0)) == thin.reverse_v()


def test_a_polynomial_round_trip_through_the_views_is_the_surface() -> None:
    surface = _surface(3, 2, 2, rational=False)
    assert surface._from_u_curve_values(surface._u_curve_values(), "the surface") == surface
    assert surface._from_v_curve_values(surface._v_curve_values(), "the surface") == surface


def test_all_negative_weights_are_negated_and_mixed_signs_refused() -> None:
    surface = BezierSurface([[[1.0], [2.0]], [[3.0], [4.0]]], [[1.0, 2.0], [0.5, 1.0]])
    negated = surface._from_u_curve_values(-surface._u_curve_values(), "the piece")
    assert negated.weights is not None and negated.weights.tolist() == [[1.0, 2.0], [0.5, 1.0]]
    assert negated.points.tolist() == surface.points.tolist()
    mixed = surface._u_curve_values().copy()
    mixed[1, 3] = -mixed[1, 3]  # the weight of P_11
    with pytest.raises(
        InvalidCurveError, match=r"the piece needs positive weights: .* -1.0 at index \(1, 1\)"
    ):
        surface._from_u_curve_values(mixed, "the piece")
    mixed[0, 1] = 0.0
    with pytest.raises(InvalidCurveError, match=r"weight 0.0 at index \(0, 0\)"):
        surface._from_u_curve_values(mixed, "the piece")


def test_a_zero_weight_projection_is_an_error() -> None:
    surface = BezierSurface([[[1.0], [2.0]]], [[1.0, 1.0]])
    with pytest.raises(InvalidParameterError, match="the rational surface has no point there"):
        surface._project(np.array([[1.0, 0.0]]))
    assert issubclass(InvalidParameterError, PolarcadError)
