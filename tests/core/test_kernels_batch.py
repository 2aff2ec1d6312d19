"""The fast batch kernels (polarcad.core.kernels.batch) against the reference paths.

* float64 rows: within the documented bound |computed - exact| <= 4 d eps S
  of the exact Fraction reference (tests/reference.py, independent of
  polarcad), on random curves of degree 1..25, 2D and 3D, polynomial and
  rational (the homogeneous points the kernels run on), on intervals inside
  [0, 1], reversed, extrapolated and tiny, and on parameters inside [0, 1],
  outside and next to 0 and 1;
* bitwise where the algorithm is the same: exact (Fraction) input, the rows
  the fast kernel shares with the NLI (Q_0 = F[a^d], b == 0, b == 1), the rows
  it hands back to the NLI (basis that could underflow or overflow), degrees
  above ``MAX_FAST_DEGREE``, and a row against the same row computed alone;
* the edges: N = 0, N = 1, degree 0, degree 1, layouts and dtypes.

No timing here: the speed is measured by ``python -m benchmarks.run``.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings

import polarcad
from polarcad.core.kernels import batch
from polarcad.core.kernels.nli import evaluate_kernel, segment_kernel
from tests import reference
from tests.core.test_accuracy import ANY_INTERVAL, INTERVAL_KINDS, _interval, _random_curve

EPS = 2.0**-52


def _values(curve: polarcad.BezierCurve) -> np.ndarray:
    """What BezierCurve hands to the kernels: the points, or the homogeneous points."""
    return np.array(curve.homogeneous_points if curve.is_rational else curve.points, dtype=np.float64)


def _matrices(degree: int, a: float, b: float) -> tuple[list, list]:
    """The exact M(a, b) with Q = M P, and its |.| version with S = |M| |P| (tests/reference.py)."""
    a, b = Fraction(a), Fraction(b)
    return reference.segment_matrix(degree, a, b), reference.segment_matrix(degree, a, b, absolute=True)


def _worst_segment(values: np.ndarray, a: float, b: float, computed: np.ndarray, matrices: tuple | None = None) -> Fraction:
    """max over the control points and coordinates of |computed - exact| / (eps S_i)."""
    matrix, absolute = matrices or _matrices(values.shape[0] - 1, a, b)
    points = reference.exact(values)
    exact = reference.apply(matrix, points)
    scale = reference.apply(absolute, points, absolute=True)
    return max(
        reference.ulps_of_scale(computed[i, c], exact[i][c], scale[i][c])
        for i in range(values.shape[0])
        for c in range(values.shape[1])
    )


def _worst_value(values: np.ndarray, t: float, computed: np.ndarray) -> Fraction:
    exact, scale = reference.value_and_scale(reference.exact(values), Fraction(t))
    return max(reference.ulps_of_scale(computed[c], exact[c], scale[c]) for c in range(values.shape[1]))


def _assert_segments_within_bound(
    values: np.ndarray, intervals: np.ndarray, result: np.ndarray, matrices: list | None = None
) -> None:
    degree = values.shape[0] - 1
    for row, (a, b) in enumerate(intervals):
        worst = _worst_segment(values, a, b, result[row], matrices[row] if matrices else None)
        assert worst <= 4 * degree, f"degree {degree}, row {row} [{a!r}, {b!r}]: {float(worst):.3g} eps S > {4 * degree}"


def _assert_values_within_bound(values: np.ndarray, ts: np.ndarray, result: np.ndarray) -> None:
    degree = values.shape[0] - 1
    for row, t in enumerate(ts):
        worst = _worst_value(values, t, result[row])
        assert worst <= 4 * degree, f"degree {degree}, t = {t!r}: {float(worst):.3g} eps S > {4 * degree}"


def _nli_rows(values: np.ndarray, intervals: np.ndarray) -> np.ndarray:
    return np.stack([segment_kernel(values, a, b) for a, b in intervals])


# --------------------------------------------------------------------------- segments: the bound
@pytest.mark.parametrize("degree", range(1, 26))
def test_fast_segments_within_the_bound(degree: int) -> None:
    """2D and 3D, polynomial and rational, one interval of each kind (the exact matrices shared)."""
    rng = np.random.default_rng(7000 + degree)
    intervals = np.array([_interval(rng, kind) for kind in INTERVAL_KINDS])
    matrices = [_matrices(degree, a, b) for a, b in intervals]
    for dim in (2, 3):
        for rational in (False, True):
            values = _values(_random_curve(rng, degree, dim, rational))
            result = batch.segments(values, intervals[:, 0], intervals[:, 1])
            assert result.shape == (len(intervals), degree + 1, values.shape[1])
            _assert_segments_within_bound(values, intervals, result, matrices)


@settings(max_examples=25, deadline=None)
@given(**ANY_INTERVAL)
def test_fast_segments_bound_on_any_interval(degree: int, seed: int, a: float, b: float, rational: bool) -> None:
    values = _values(_random_curve(np.random.default_rng(seed), degree, 3, rational))
    intervals = np.array([[a, b]])
    _assert_segments_within_bound(values, intervals, batch.segments(values, intervals[:, 0], intervals[:, 1]))


def test_the_bound_check_can_fail() -> None:
    """The checker above rejects a result that is off by a few times the bound."""
    rng = np.random.default_rng(5)
    values = _values(_random_curve(rng, 9, 3, False))
    a, b = 0.2, 0.7
    result = batch.segments(values, np.array([a]), np.array([b]))[0]
    scale = np.array([[float(x) for x in row] for row in reference.scale(reference.exact(values), Fraction(a), Fraction(b))])
    assert _worst_segment(values, a, b, result) <= 4 * 9
    assert _worst_segment(values, a, b, result + 3 * 4 * 9 * EPS * scale) > 4 * 9


def test_segments_across_chunks_are_the_rows_computed_alone() -> None:
    """Many chunks (a partial one last), non-contiguous inputs: each row as if computed alone."""
    rng = np.random.default_rng(11)
    for degree in (3, 25):
        values = rng.normal(size=(degree + 1, 3))
        intervals = rng.uniform(-0.5, 1.5, (9001, 2))
        result = batch.segments(values, intervals[:, 0], intervals[:, 1])
        assert result.shape == (9001, degree + 1, 3)
        assert result.flags.c_contiguous and result.dtype == np.float64
        for row in (0, 1, 4095, 4096, 5000, 8999, 9000):
            alone = batch.segments(values, intervals[row : row + 1, 0], intervals[row : row + 1, 1])[0]
            np.testing.assert_array_equal(result[row], alone)
        _assert_segments_within_bound(values, intervals[[0, 4096, 9000]], result[[0, 4096, 9000]])


# --------------------------------------------------------------------------- segments: same bits as the NLI
def test_exact_segments_are_the_nli() -> None:
    rng = np.random.default_rng(2)
    curve = _random_curve(rng, 6, 2, True).to_exact()
    values = np.array(curve.homogeneous_points)
    intervals = np.array([[Fraction(1, 3), Fraction(5, 7)], [Fraction(2), Fraction(-1, 2)], [Fraction(1), Fraction(0)]])
    result = batch.segments(values, intervals[:, 0], intervals[:, 1])
    assert result.dtype == object and result.shape == (3, 7, 3)
    assert result.tolist() == _nli_rows(values, intervals).tolist()
    exact = [reference.segment(reference.exact(values), a, b) for a, b in intervals]
    assert result.tolist() == exact
    assert batch.segments(values, intervals[:0, 0], intervals[:0, 1]).shape == (0, 7, 3)


@pytest.mark.parametrize("degree", [1, 2, 5, 13, 25])
def test_rows_shared_with_the_nli_have_its_bits(degree: int) -> None:
    """Q_0 = F[a^d] is the NLI's last stage; b == 0 and b == 1 pick the first and last point of each stage."""
    rng = np.random.default_rng(degree + 100)
    values = rng.normal(size=(degree + 1, 3)) * 10.0 ** rng.integers(-3, 4)
    a = rng.uniform(-1, 2, 12)
    b = np.concatenate([rng.uniform(-1, 2, 4), np.zeros(4), np.ones(4)])
    intervals = np.stack([a, b], axis=1)
    result = batch.segments(values, a, b)
    nli = _nli_rows(values, intervals)
    np.testing.assert_array_equal(result[:, 0], nli[:, 0])
    np.testing.assert_array_equal(result[4:], nli[4:])
    whole = batch.segments(values, np.array([0.0, 1.0]), np.array([1.0, 0.0]))
    np.testing.assert_array_equal(whole[0], values)
    np.testing.assert_array_equal(whole[1], values[::-1])


def test_rows_where_the_basis_could_underflow_go_to_the_nli() -> None:
    """b = 1e-20 at degree 25: b^25 underflows to 0, but the terms b^i P_j need not."""
    degree = 25
    values = np.zeros((degree + 1, 2))
    values[-1] = [1e300, -3e299]
    values[-2] = [1.0, 2.0]
    intervals = np.array([[0.5, 1e-20], [1e-20, 1e-21], [0.3, 1.0 - 2.0**-53], [-0.5, -1e-15], [0.25, 0.75]])
    result = batch.segments(values, intervals[:, 0], intervals[:, 1])
    _assert_segments_within_bound(values, intervals, result)
    np.testing.assert_array_equal(result[:4], _nli_rows(values, intervals[:4]))
    assert result[0, -1, 0] != 0  # F[b^25] = 1e-200, not flushed to 0


def test_rows_where_the_basis_overflows_go_to_the_nli() -> None:
    """b = 1e15 at degree 25: b^25 overflows, the piece of a tiny curve does not."""
    degree = 25
    rng = np.random.default_rng(4)
    values = rng.uniform(-1, 1, (degree + 1, 3)) * 1e-200
    intervals = np.array([[0.5, 1e15], [-2e14, 0.0], [0.1, 0.9]])
    result = batch.segments(values, intervals[:, 0], intervals[:, 1])
    assert np.isfinite(result).all()
    np.testing.assert_array_equal(result[0], _nli_rows(values, intervals[:1])[0])
    _assert_segments_within_bound(values, intervals, result)


def test_overflow_stays_where_the_nli_overflows() -> None:
    values = np.array([[1e308], [-1e308], [1e308]])
    result = batch.segments(values, np.array([0.0, -10.0]), np.array([1.0, 10.0]))
    assert np.isfinite(result[0]).all() and not np.isfinite(result[1]).all()
    with pytest.raises(polarcad.NumericalOverflowError):
        polarcad.BezierCurve(values).segments([[0.0, 1.0], [-10.0, 10.0]])


def test_degrees_above_the_fast_kernel_run_the_nli() -> None:
    degree = batch.MAX_FAST_DEGREE + 2
    rng = np.random.default_rng(9)
    values = rng.normal(size=(degree + 1, 2))
    intervals = np.array([[0.25, 0.5], [0.9, 0.1]])
    np.testing.assert_array_equal(batch.segments(values, intervals[:, 0], intervals[:, 1]), _nli_rows(values, intervals))
    ts = np.array([0.3, 0.6])
    np.testing.assert_array_equal(batch.evaluate(values, ts), [evaluate_kernel(values, t) for t in ts])


# --------------------------------------------------------------------------- segments: edges
def test_segments_edge_cases() -> None:
    values = np.array([[1.0, -2.0], [3.0, 0.5]])
    empty = batch.segments(values, np.zeros(0), np.zeros(0))
    assert empty.shape == (0, 2, 2) and empty.dtype == np.float64
    one = batch.segments(values, np.array([0.25]), np.array([0.75]))
    assert one.shape == (1, 2, 2) and one.flags.c_contiguous
    np.testing.assert_array_equal(one[0], [[1.5, -1.375], [2.5, -0.125]])  # degree 1: the two end points
    constant = np.array([[-0.0, 4.0, 2.5]])
    pieces = batch.segments(constant, np.array([0.0, -3.0, 7.0]), np.array([1.0, 2.0, 7.0]))
    assert pieces.shape == (3, 1, 3)
    np.testing.assert_array_equal(pieces, np.broadcast_to(constant, (3, 1, 3)))
    assert np.signbit(pieces[:, 0, 0]).all()
    assert batch.segments(constant, np.zeros(0), np.zeros(0)).shape == (0, 1, 3)


def test_public_segments_degree_0_and_1() -> None:
    line = polarcad.BezierCurve([[0.0, 1.0], [4.0, -1.0]])
    np.testing.assert_array_equal(line.segments([[0.5, 0.25]]), [[[2.0, 0.0], [1.0, 0.5]]])
    point = polarcad.BezierCurve([[2.0, 3.0]], weights=[0.5])
    pieces = point.segments([[0.0, 1.0], [-2.0, 5.0]])
    np.testing.assert_array_equal(pieces.points, [[[2.0, 3.0]], [[2.0, 3.0]]])
    np.testing.assert_array_equal(pieces.weights, [[0.5], [0.5]])


# --------------------------------------------------------------------------- evaluate
def _parameters(rng: np.random.Generator) -> np.ndarray:
    return np.concatenate(
        [
            rng.uniform(0, 1, 6),
            rng.uniform(-2, 3, 6),
            rng.uniform(1e-12, 1e-9, 2),
            1 - rng.uniform(1e-12, 1e-9, 2),
            [0.0, 1.0, 0.5],
        ]
    )


@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("degree", range(1, 26))
def test_fast_evaluate_within_the_bound(degree: int, dim: int, rational: bool) -> None:
    rng = np.random.default_rng(9000 + 100 * degree + 10 * dim + rational)
    values = _values(_random_curve(rng, degree, dim, rational))
    ts = _parameters(rng)
    result = batch.evaluate(values, ts)
    assert result.shape == (len(ts), values.shape[1]) and result.flags.c_contiguous
    _assert_values_within_bound(values, ts, result)
    np.testing.assert_array_equal(result[-3], values[0])  # t = 0 and t = 1 give the end points exactly
    np.testing.assert_array_equal(result[-2], values[-1])


def test_evaluate_where_the_basis_could_underflow_or_overflow() -> None:
    degree = 25
    values = np.zeros((degree + 1, 2))
    values[-1] = [1e300, 1.0]
    values[0] = [1e-300, 2.0]
    ts = np.array([1e-20, 1.0 - 2.0**-53, 2.0**-60, 0.5])
    result = batch.evaluate(values, ts)
    _assert_values_within_bound(values, ts, result)
    assert result[0, 0] != 0
    tiny = np.random.default_rng(3).uniform(-1, 1, (degree + 1, 3)) * 1e-250
    far = np.array([3e12, -4e12])  # t^25 overflows, the curve there does not
    result = batch.evaluate(tiny, far)
    assert np.isfinite(result).all()
    np.testing.assert_array_equal(result, [evaluate_kernel(tiny, t) for t in far])
    _assert_values_within_bound(tiny, far, result)


def test_evaluate_across_chunks() -> None:
    rng = np.random.default_rng(12)
    for degree in (1, 3, 25):
        values = rng.normal(size=(degree + 1, 3))
        ts = rng.uniform(-0.5, 1.5, 20001)[::2]  # non-contiguous
        result = batch.evaluate(values, ts)
        assert result.shape == (10001, 3) and result.flags.c_contiguous
        rows = [0, 4095, 4096, 8192, 10000]
        _assert_values_within_bound(values, ts[rows], result[rows])


def test_exact_evaluate_is_de_casteljau() -> None:
    curve = _random_curve(np.random.default_rng(1), 5, 2, False).to_exact()
    ts = np.array([Fraction(1, 3), Fraction(-2), Fraction(7, 5)], dtype=object)
    result = batch.evaluate(np.array(curve.points), ts)
    assert result.dtype == object
    assert result.tolist() == [evaluate_kernel(curve.points, t).tolist() for t in ts]
    assert batch.evaluate(np.array(curve.points), ts[:0]).shape == (0, 2)


def test_evaluate_edge_cases() -> None:
    constant = np.array([[-0.0, 1.5]])
    result = batch.evaluate(constant, np.array([0.0, 3.0, -7.0]))
    np.testing.assert_array_equal(result, [[0.0, 1.5]] * 3)
    assert np.signbit(result[:, 0]).all()  # the sign of a zero is kept, as by de Casteljau
    assert batch.evaluate(constant, np.zeros(0)).shape == (0, 2)
    line = np.array([[1.0, 0.0], [3.0, 4.0]])
    assert batch.evaluate(line, np.zeros(0)).shape == (0, 2)
    np.testing.assert_array_equal(batch.evaluate(line, np.array([0.5])), [[2.0, 2.0]])
    _assert_values_within_bound(line, np.array([0.1, -3.0, 0.3]), batch.evaluate(line, np.array([0.1, -3.0, 0.3])))
    curve = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
    x, y = curve.evaluate(np.linspace(0, 1, 101)).T
    np.testing.assert_allclose(x * x + y * y, 1.0, rtol=0, atol=1e-15)


# --------------------------------------------------------------------------- constants, bit for bit (issue 11)
@pytest.mark.parametrize("degree", [1, 2, 3, 7, 25, batch.MAX_FAST_DEGREE + 2])
def test_constant_curves_evaluate_to_their_point_bit_for_bit(degree: int) -> None:
    """Partition of unity: all control points equal -> that point, at any parameter (issue 11)."""
    rng = np.random.default_rng(degree)
    ts = np.concatenate([rng.uniform(0, 1, 3000), rng.uniform(-3, 4, 500), [0.0, 1.0, 0.5]])
    for value in (1.0, 0.1, -3.7, 1e300, 5e-324):
        values = np.full((degree + 1, 2), value)
        values[:, 1] = -2.0 / 3.0
        np.testing.assert_array_equal(batch.evaluate(values, ts), np.broadcast_to(values[0], (ts.shape[0], 2)))
        curve = polarcad.BezierCurve(values)  # the public method too (the NLI, curve(t), can round -2/3 here)
        np.testing.assert_array_equal(curve.evaluate(ts[:50]), np.broadcast_to(values[0], (50, 2)))


def test_a_constant_coordinate_stays_constant_and_the_rest_keeps_its_bound() -> None:
    """A planar curve in z = c evaluates to z = c exactly; x and y keep the 4 d eps S bound."""
    rng = np.random.default_rng(5)
    for degree in (3, 25):
        values = np.column_stack([rng.uniform(-1, 1, (degree + 1, 2)), np.full(degree + 1, 0.3)])
        ts = rng.uniform(-0.5, 1.5, 200)
        result = batch.evaluate(values, ts)
        assert (result[:, 2] == 0.3).all()
        _assert_values_within_bound(values, ts, result)


def test_the_constant_check_can_fail_before_the_fix() -> None:
    """The unfixed basis sum is not 1 in float64: the property is not vacuous (the kernel without the fill)."""
    degree, ts = 25, np.random.default_rng(7).uniform(0, 1, 2000)
    values = np.ones((degree + 1, 1))
    raw = np.empty((ts.shape[0], 1))
    work = {name: np.empty((degree + 1, ts.shape[0])) for name in ("s", "t", "basis")}
    batch._evaluate_chunk(batch._binomials(degree)[degree] * values, ts, work, raw)
    assert (raw[:, 0] != 1.0).mean() > 0.5
    assert (batch.evaluate(values, ts)[:, 0] == 1.0).all()


@pytest.mark.parametrize("degree", [1, 3, 25])
def test_constant_curves_have_constant_segments_bit_for_bit(degree: int) -> None:
    rng = np.random.default_rng(degree + 40)
    intervals = rng.uniform(-1, 2, (500, 2))
    values = np.full((degree + 1, 3), [1.0, 0.1, -7.25])
    result = batch.segments(values, intervals[:, 0], intervals[:, 1])
    np.testing.assert_array_equal(result, np.broadcast_to(values, result.shape))
    rational = polarcad.BezierCurve(np.full((degree + 1, 2), 1.0), weights=np.full(degree + 1, 2.0))
    pieces = rational.segments(intervals)
    assert (pieces.points == 1.0).all() and (pieces.weights == 2.0).all()


def test_affine_images_evaluate_to_the_affine_image_within_the_bound() -> None:
    """An affine image of the control points evaluates within the same 4 d eps S bound (S on the image's points)."""
    rng = np.random.default_rng(11)
    matrix, shift = rng.uniform(-2, 2, (3, 3)), rng.uniform(-5, 5, 3)
    for degree in (2, 9, 25):
        points = rng.uniform(-1, 1, (degree + 1, 3))
        image = points @ matrix.T + shift
        ts = rng.uniform(-0.25, 1.25, 100)
        _assert_values_within_bound(image, ts, batch.evaluate(image, ts))
