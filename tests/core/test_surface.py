"""BezierSurface against exact references written as the literal formulas, and its float64 bounds.

The exact references here do not use polarcad's kernels: a patch is
M_u(a, b) P M_v(c, d)^T with the segment matrices of tests/reference.py (the
expansion of F[a^(m-i) b^i ; c^(n-j) d^j] in the control points), a blossom
the sum of b_i(us) b_j(vs) P_ij with b_i the polar form of the Bernstein
polynomial (the coefficients of prod_k ((1 - u_k) + u_k x)), a value or a
derivative the Bernstein double sum (and the quotient rule spelled out for a
rational surface). Float64 results are compared with the exact result in units
of eps times the documented scale; every bound must hold (ratio <= 1).
"""

from __future__ import annotations

from fractions import Fraction
from math import comb, factorial

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from polarcad.core.bezier import BezierCurve
from polarcad.core.kernels import surface as kernel
from polarcad.core.surface import BezierSurface
from polarcad.errors import InvalidCurveError, InvalidParameterError, PolarcadError, UnsupportedOperationError
from tests import reference
from tests.hypothesis_settings import fuzz_settings

EPS = Fraction(2) ** -52
DEGREES = [(1, 1), (1, 25), (25, 1), (3, 2), (6, 9), (25, 25)]
INTERVALS = ["inside", "reversed", "extrapolated"]
WORST: dict[str, float] = {}
"""The largest measured error / bound of each check (read by the report script; every entry <= 1)."""


def _fractions(values: np.ndarray) -> np.ndarray:
    return np.vectorize(Fraction, otypes=[object])(np.asarray(values))


def _surface(rng: np.random.Generator, m: int, n: int, rational: bool, dim: int = 3) -> BezierSurface:
    points = rng.uniform(-1, 1, (m + 1, n + 1, dim)) * 10.0 ** int(rng.integers(-3, 4))
    return BezierSurface(points, rng.uniform(0.5, 2.0, (m + 1, n + 1)) if rational else None)


def _interval(rng: np.random.Generator, kind: str) -> tuple[float, float]:
    if kind == "inside":
        a, b = sorted(rng.uniform(0, 1, 2))
    elif kind == "reversed":
        b, a = sorted(rng.uniform(0, 1, 2))
    else:
        a, b = rng.uniform(-0.5, 0.0), rng.uniform(1.0, 1.5)
    return float(a), float(b)


def _record(name: str, ratio: float) -> None:
    WORST[name] = max(WORST.get(name, 0.0), ratio)
    assert ratio <= 1.0, f"{name}: error / bound = {ratio}"


def _ratio(computed: np.ndarray, exact: np.ndarray, bound: np.ndarray) -> float:
    """The largest |computed - exact| / bound (exact differences, float bounds; 0 / 0 counts as 0)."""
    errors = np.array([float(abs(Fraction(x) - y)) for x, y in zip(np.ravel(computed), np.ravel(exact), strict=True)])
    bounds = np.ravel(np.asarray(bound, dtype=np.float64))
    if np.any((errors > 0) & (bounds == 0)):
        return float("inf")
    return float(np.max(np.where(errors > 0, errors / np.where(bounds > 0, bounds, 1.0), 0.0)))


# ---------------------------------------------------------------------------- literal references
def _polar_bernstein(arguments: list[Fraction]) -> np.ndarray:
    """b_i(u_1 .. u_m): the coefficients of prod_k ((1 - u_k) + u_k x), the blossom of B^m_i."""
    coefficients = [Fraction(1)]
    for u in arguments:
        coefficients = reference._multiply(coefficients, [1 - u, u])
    return np.array(coefficients, dtype=object)


def _bernstein(degree: int, t: Fraction, order: int = 0) -> np.ndarray:
    """The order-th derivatives of B^degree_i at t: d!/(d-k)! sum_p (-1)^(k-p) C(k, p) B^(d-k)_(i-p)."""
    if order > degree:
        return np.array([Fraction(0)] * (degree + 1), dtype=object)
    low = degree - order
    basis = [comb(low, i) * (1 - t) ** (low - i) * t**i for i in range(low + 1)]
    factor = Fraction(factorial(degree), factorial(low))
    values = [
        factor * sum((-1) ** (order - p) * comb(order, p) * basis[i - p] for p in range(order + 1) if 0 <= i - p <= low)
        for i in range(degree + 1)
    ]
    return np.array(values, dtype=object)


def _double_sum(bu: np.ndarray, grid: np.ndarray, bv: np.ndarray) -> np.ndarray:
    """sum_ij bu_i bv_j grid_ij, ``(c,)``, in Fractions."""
    return np.tensordot(bv, np.tensordot(bu, grid, axes=(0, 0)), axes=(0, 0))


def _reference_patch(grid: np.ndarray, a: Fraction, b: Fraction, c: Fraction, d: Fraction) -> np.ndarray:
    m, n = grid.shape[0] - 1, grid.shape[1] - 1
    in_u = np.tensordot(np.array(reference.segment_matrix(m, a, b), dtype=object), grid, axes=(1, 0))
    return np.tensordot(in_u, np.array(reference.segment_matrix(n, c, d), dtype=object), axes=(1, 1)).transpose(0, 2, 1)


def _homogeneous(surface: BezierSurface) -> np.ndarray:
    return surface.to_exact().homogeneous_points


def _project(values: np.ndarray) -> np.ndarray:
    return values[..., :-1] / values[..., -1:]


def _point_bound(bound: np.ndarray, scale: np.ndarray, exact: np.ndarray) -> np.ndarray:
    """The projected bound B (S + |P| S^w) / |w| + eps |P| from the homogeneous bound factor B and scales S."""
    weights = np.abs(np.asarray(exact[..., -1:], dtype=np.float64))
    points = np.abs(np.asarray(_project(exact), dtype=np.float64))
    return bound * (scale[..., :-1] + points * scale[..., -1:]) / weights + float(EPS) * points


def _record_points(name: str, computed: np.ndarray, exact: np.ndarray, bound: float, scale: np.ndarray, rational: bool) -> None:
    """Check points against exact (homogeneous when rational) values: ``bound * scale``, projected when rational."""
    if rational:
        _record(name, _ratio(computed, _project(exact), _point_bound(np.float64(bound), scale, exact)))
    else:
        _record(name, _ratio(computed, exact, bound * scale))


# ---------------------------------------------------------------------------- float64 bounds
@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), DEGREES)
def test_patch_bound(m: int, n: int, rational: bool) -> None:
    """|Q_ij - exact| <= 4 (m + n) eps S_ij (homogeneous), and the projected bound for the points."""
    rng = np.random.default_rng(1000 * m + 10 * n + rational)
    surface = _surface(rng, m, n, rational, dim=1 if m + n > 30 else 3)  # the exact reference's cost grows with the width
    exact_grid = _homogeneous(surface) if rational else surface.to_exact().points
    for kind in INTERVALS if m + n <= 30 else INTERVALS[1:]:  # inside [0, 1] is covered at the other degrees
        (a, b), (c, d) = _interval(rng, kind), _interval(rng, kind)
        exact = _reference_patch(exact_grid, Fraction(a), Fraction(b), Fraction(c), Fraction(d))
        scale = kernel.patch_error_scale(surface._values(), a, b, c, d)
        bound = 4 * (m + n) * float(EPS)
        _record("patch (homogeneous)", _ratio(kernel.patch(surface._values(), a, b, c, d), exact, bound * scale))
        try:
            patch = surface.patch(a, b, c, d)
        except InvalidCurveError:  # mixed-sign weights of an extrapolated rational patch: refused, as documented
            assert rational and kind == "extrapolated"
            continue
        if rational:
            exact = exact * np.where(exact[..., -1:] < 0, -1, 1)
        _record_points("patch (points)", patch.points, exact, bound, scale, rational)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), DEGREES)
def test_blossom_evaluate_and_call_bounds(m: int, n: int, rational: bool) -> None:
    rng = np.random.default_rng(2000 * m + 10 * n + rational)
    surface = _surface(rng, m, n, rational)
    grid = _homogeneous(surface) if rational else surface.to_exact().points
    values = surface._values()
    bound = 4 * (m + n) * float(EPS)
    for _ in range(3):
        us, vs = rng.uniform(-0.5, 1.5, m).tolist(), rng.uniform(-0.5, 1.5, n).tolist()
        exact = _double_sum(_polar_bernstein(_fractions(us).tolist()), grid, _polar_bernstein(_fractions(vs).tolist()))
        scale = kernel.absolute_blossom(values, us, vs)
        _record("blossom (homogeneous)", _ratio(kernel.blossom(values, us, vs), exact, bound * scale))
        if not rational:
            _record("blossom (points)", _ratio(surface.blossom(us, vs), exact, bound * scale))
    u, v = rng.uniform(-0.25, 1.25, 12), rng.uniform(-0.25, 1.25, 12)
    exact = np.array([_double_sum(_bernstein(m, Fraction(s)), grid, _bernstein(n, Fraction(t))) for s, t in zip(u, v, strict=True)])
    scale = kernel.evaluate_error_scale(values, u, v)
    _record("evaluate (homogeneous)", _ratio(kernel.evaluate(values, u, v), exact, bound * scale))
    calls = np.array([surface(s, t) for s, t in zip(u, v, strict=True)])
    _record_points("evaluate (points)", surface.evaluate(u, v), exact, bound, scale, rational)
    _record_points("__call__ (points)", calls, exact, bound, scale, rational)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), DEGREES)
def test_iso_curve_bounds(m: int, n: int, rational: bool) -> None:
    """iso_u(u0): 4 m eps S_j per control point, S_j = sum_i |B_i(u0)| |P_ij|; iso_v likewise with n."""
    rng = np.random.default_rng(3000 * m + 10 * n + rational)
    surface = _surface(rng, m, n, rational)
    grid = _homogeneous(surface) if rational else surface.to_exact().points
    for parameter in (float(rng.uniform(0, 1)), float(rng.uniform(-0.5, 0)), float(rng.uniform(1, 1.5))):
        for direction, degree in (("u", m), ("v", n)):
            oriented = grid if direction == "u" else grid.transpose(1, 0, 2)
            values = surface._values() if direction == "u" else surface._values().transpose(1, 0, 2)
            exact = np.tensordot(_bernstein(degree, Fraction(parameter)), oriented, axes=(0, 0))
            scale = kernel.patch_error_scale(values, parameter, parameter, 0.0, 1.0)[0]
            try:
                curve = surface.iso_u(parameter) if direction == "u" else surface.iso_v(parameter)
            except InvalidCurveError:  # an extrapolated rational iso-curve with mixed-sign weights: refused
                assert rational and not 0 <= parameter <= 1
                continue
            bound = 4 * degree * float(EPS)
            if rational:
                exact = exact * np.where(exact[..., -1:] < 0, -1, 1)  # an iso-curve with negative weights is negated
                _record(
                    "iso curves (homogeneous)",
                    _ratio(curve.homogeneous_points, exact, bound * scale + float(EPS) * np.abs(np.asarray(exact, dtype=float))),
                )
            _record_points("iso curves (points)", curve.points, exact, bound, scale, rational)


def _reference_derivative(grid: np.ndarray, u: Fraction, v: Fraction, du: int, dv: int, rational: bool) -> np.ndarray:
    """The partial derivative by the Bernstein double sum; rational: the quotient rule written out (orders <= 2)."""
    m, n = grid.shape[0] - 1, grid.shape[1] - 1

    def h(i: int, j: int) -> np.ndarray:
        return _double_sum(_bernstein(m, u, i), grid, _bernstein(n, v, j))

    if not rational:
        return h(du, dv)
    a = {(i, j): h(i, j)[:-1] for i in range(3) for j in range(3)}
    w = {(i, j): h(i, j)[-1] for i in range(3) for j in range(3)}
    s = a[0, 0] / w[0, 0]
    if (du, dv) == (0, 0):
        return s
    if du + dv == 1:
        key = (du, dv)
        return (a[key] * w[0, 0] - a[0, 0] * w[key]) / w[0, 0] ** 2
    if (du, dv) == (1, 1):
        numerator = a[1, 1] * w[0, 0] ** 2 - a[1, 0] * w[0, 1] * w[0, 0] - a[0, 1] * w[1, 0] * w[0, 0]
        numerator = numerator - a[0, 0] * w[1, 1] * w[0, 0] + 2 * a[0, 0] * w[1, 0] * w[0, 1]
        return numerator / w[0, 0] ** 3
    key, first = ((2, 0), (1, 0)) if du == 2 else ((0, 2), (0, 1))
    numerator = a[key] * w[0, 0] ** 2 - 2 * a[first] * w[first] * w[0, 0] - a[0, 0] * w[key] * w[0, 0] + 2 * a[0, 0] * w[first] ** 2
    return numerator / w[0, 0] ** 3


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), [(1, 1), (3, 2), (6, 9), (25, 3)])
def test_derivative_bounds(m: int, n: int, rational: bool) -> None:
    """Polynomial 4 (m + n) eps S; rational 4 (m + n + (du + 1)(dv + 1)) eps R (first order)."""
    rng = np.random.default_rng(4000 * m + 10 * n + rational)
    surface = _surface(rng, m, n, rational)
    grid = _homogeneous(surface) if rational else surface.to_exact().points
    for du, dv in ((1, 0), (0, 1), (1, 1), (2, 0), (0, 2)):
        u, v = (float(x) for x in rng.uniform(-0.25, 1.25, 2))
        exact = _reference_derivative(grid, Fraction(u), Fraction(v), du, dv, rational)
        scales = kernel.derivative_error_scales(surface._values(), u, v, du, dv)
        if rational:
            table = kernel.derivative_table(surface._values(), u, v, du, dv)
            scales = kernel.projected_mixed_scales(table, scales, kernel.project_mixed(table))
        bound = 4 * (m + n + (du + 1) * (dv + 1) * rational) * float(EPS) * scales[du, dv]
        _record("derivative", _ratio(surface.derivative(u, v, du, dv), exact, bound))


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n", "times_u", "times_v"), [(1, 1, 1, 1), (3, 2, 2, 5), (25, 1, 1, 24), (6, 9, 3, 0)])
def test_elevate_bound(m: int, n: int, times_u: int, times_v: int, rational: bool) -> None:
    """Each homogeneous coordinate within 2 (times_u + times_v) eps M, M its largest magnitude over the grid."""
    rng = np.random.default_rng(5000 * m + 10 * n + rational)
    surface = _surface(rng, m, n, rational)
    elevated = surface.elevate(times_u, times_v)
    exact = surface.to_exact().elevate(times_u, times_v)
    assert elevated.degrees == exact.degrees == (m + times_u, n + times_v)
    largest = np.abs(surface._values()).max(axis=(0, 1))
    bound = 2 * (times_u + times_v) * float(EPS) * largest
    if rational:
        homogeneous = exact.homogeneous_points
        absolute = np.broadcast_to(bound, homogeneous.shape)
        _record("elevate (points)", _ratio(elevated.points, exact.points, _point_bound(np.float64(1.0), absolute, homogeneous)))
    else:
        _record("elevate (points)", _ratio(elevated.points, exact.points, np.broadcast_to(bound, elevated.points.shape)))


# ---------------------------------------------------------------------------- exact mode
def _exact_surface(rng: np.random.Generator, m: int, n: int, rational: bool) -> BezierSurface:
    points = [[[Fraction(int(x), 7) for x in rng.integers(-20, 21, 2)] for _ in range(n + 1)] for _ in range(m + 1)]
    weights = [[Fraction(int(w), 5) for w in rng.integers(3, 12, n + 1)] for _ in range(m + 1)] if rational else None
    return BezierSurface(points, weights)


EXACT_CASES = [(m, n, rational) for m, n in ((0, 2), (1, 1), (2, 3), (4, 1)) for rational in (False, True)]
PARAMETERS = [Fraction(1, 3), Fraction(-2, 5), Fraction(7, 4), Fraction(0), Fraction(1)]


@pytest.mark.parametrize(("m", "n", "rational"), EXACT_CASES)
def test_exact_blossom_values_and_patches_equal_the_literal_formulas(m: int, n: int, rational: bool) -> None:
    rng = np.random.default_rng(6000 + 100 * m + 10 * n + rational)
    surface = _exact_surface(rng, m, n, rational)
    grid = surface.homogeneous_points if rational else surface.points
    finish = _project if rational else (lambda values: values)
    us, vs = list(rng.choice(PARAMETERS, m)), list(rng.choice(PARAMETERS, n))
    assert surface.blossom(us, vs).tolist() == finish(_double_sum(_polar_bernstein(us), grid, _polar_bernstein(vs))[None])[0].tolist()
    for u, v in zip(PARAMETERS, PARAMETERS[::-1], strict=True):
        literal = finish(_double_sum(_bernstein(m, u), grid, _bernstein(n, v))[None])[0]
        assert surface(u, v).tolist() == literal.tolist() == surface.evaluate([u], [v])[0].tolist()
    far = Fraction(3, 4) if rational else Fraction(5, 4)  # rational: where the weights stay positive
    for a, b, c, d in ((Fraction(1, 3), Fraction(3, 4), Fraction(0), Fraction(1, 2)), (far, 1 - far, Fraction(1), Fraction(0))):
        literal = _reference_patch(grid, a, b, c, d)
        patch = surface.patch(a, b, c, d)
        assert patch.homogeneous_points.tolist() == literal.tolist() if rational else patch.points.tolist() == literal.tolist()
    for u0 in PARAMETERS if not rational else PARAMETERS[::3]:
        iso_u, iso_v = surface.iso_u(u0), surface.iso_v(u0)
        homogeneous = surface.homogeneous_points
        assert iso_u.homogeneous_points.tolist() == np.tensordot(_bernstein(m, u0), homogeneous, axes=(0, 0)).tolist()
        assert iso_v.homogeneous_points.tolist() == np.tensordot(_bernstein(n, u0), homogeneous, axes=(0, 1)).tolist()


@pytest.mark.parametrize(("m", "n", "rational"), EXACT_CASES)
def test_exact_derivatives_elevation_and_normal(m: int, n: int, rational: bool) -> None:
    rng = np.random.default_rng(7000 + 100 * m + 10 * n + rational)
    surface = _exact_surface(rng, m, n, rational)
    grid = surface.homogeneous_points if rational else surface.points
    for du, dv in ((0, 0), (1, 0), (0, 1), (1, 1), (2, 0), (0, 2)):
        u, v = Fraction(2, 7), Fraction(-1, 3)
        assert surface.derivative(u, v, du, dv).tolist() == _reference_derivative(grid, u, v, du, dv, rational).tolist()
    elevated = surface.elevate(2, 1)
    for u, v in zip(PARAMETERS, PARAMETERS[1:], strict=False):
        assert elevated(u, v).tolist() == surface(u, v).tolist()
    space = BezierSurface(np.concatenate([surface.points, surface.points[..., :1] * surface.points[..., 1:]], axis=2), surface.weights)
    if m and n:
        su, sv = space.derivative(Fraction(1, 3), Fraction(1, 2), 1, 0), space.derivative(Fraction(1, 3), Fraction(1, 2), 0, 1)
        cross = np.array([su[1] * sv[2] - su[2] * sv[1], su[2] * sv[0] - su[0] * sv[2], su[0] * sv[1] - su[1] * sv[0]], dtype=float)
        normal = space.normal(Fraction(1, 3), Fraction(1, 2))
        assert np.all(np.abs(normal - cross / np.linalg.norm(cross)) <= 4 * float(EPS))


# ---------------------------------------------------------------------------- bit for bit
@pytest.mark.parametrize("rational", [False, True])
def test_corners_boundary_rows_and_iso_curves_are_the_surfaces_own(rational: bool) -> None:
    rng = np.random.default_rng(8000 + rational)
    surface = _surface(rng, 4, 3, rational)
    surface = BezierSurface(np.where(surface.points > 0.5, -0.0, surface.points), surface.weights)  # signed zeros too
    for u0, row in ((0, 0), (1, -1)):
        assert surface.iso_u(u0) == BezierCurve(surface.points[row], None if surface.weights is None else surface.weights[row])
        assert surface.iso_v(u0) == BezierCurve(surface.points[:, row], None if surface.weights is None else surface.weights[:, row])
    patch = surface.patch(1, 0.25, 0, 1)
    assert patch.points[0].tobytes() == surface.points[-1].tobytes()
    assert patch.iso_u(0) == surface.iso_u(1)
    corner = surface.patch(0.4, 1, 0.3, 0)
    assert corner.points[-1, -1].tobytes() == surface.points[-1, 0].tobytes()
    assert surface.patch(0, 1, 0, 1) is surface and surface.patch(1, 0, 1, 0) == surface.reverse_u().reverse_v()
    side = surface.patch(0.2, 0.7, 0, 1)
    assert side.iso_v(0) == surface.iso_v(0).segment(0.2, 0.7) and side.iso_v(1) == surface.iso_v(1).segment(0.2, 0.7)


@pytest.mark.parametrize("rational", [False, True])
def test_patches_share_their_joins_and_equal_single_patches(rational: bool) -> None:
    rng = np.random.default_rng(8100 + rational)
    surface = _surface(rng, 3, 5, rational)
    u_breaks, v_breaks = ([0.0, 0.3, 0.6, 1.0], [0.0, 0.5, 0.75, 1.0]) if rational else ([-0.25, 0.0, 0.3, 1.0], [0.0, 0.5, 0.75, 1.25])
    grid = surface.patches(u_breaks, v_breaks)
    assert len(grid) == 3 and all(len(row) == 3 for row in grid)
    for i in range(3):
        for j in range(3):
            cell = grid[i][j]
            assert cell == surface.patch(u_breaks[i], u_breaks[i + 1], v_breaks[j], v_breaks[j + 1])
            if i < 2:
                assert cell.points[-1].tobytes() == grid[i + 1][j].points[0].tobytes()
            if j < 2:
                assert cell.points[:, -1].tobytes() == grid[i][j + 1].points[:, 0].tobytes()
    pieces = surface.split_u(0.25, 0.5)
    assert len(pieces) == 3 and pieces[0].points[0].tobytes() == surface.points[0].tobytes()
    assert all(left.points[-1].tobytes() == right.points[0].tobytes() for left, right in zip(pieces, pieces[1:], strict=False))
    columns = surface.split_v(0.5)
    assert (
        columns[0].points[:, -1].tobytes() == columns[1].points[:, 0].tobytes()
        and columns[1].points[:, -1].tobytes() == surface.points[:, -1].tobytes()
    )


def test_orientation_the_normal_flips_with_one_reversal() -> None:
    surface = BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.2]], [[1.0, 0.0, 0.1], [1.0, 1.0, 1.0]]])
    normal = surface.normal(0.3, 0.6)
    assert np.array_equal(surface.reverse_u().normal(0.7, 0.6), -normal) or np.allclose(
        surface.reverse_u().normal(0.7, 0.6), -normal, rtol=0, atol=4 * float(EPS)
    )
    assert np.all(np.abs(surface.transpose().normal(0.6, 0.3) + normal) <= 4 * float(EPS))
    assert np.all(np.abs(surface.patch(1, 0, 0, 1).normal(0.7, 0.6) + normal) <= 8 * float(EPS))
    assert np.all(np.abs(surface.patch(1, 0, 1, 0).normal(0.7, 0.4) - normal) <= 8 * float(EPS))
    assert surface.reverse_u().reverse_u() == surface and surface.transpose().transpose() == surface


def test_constant_coordinates_stay_constant_in_evaluate() -> None:
    rng = np.random.default_rng(8200)
    points = rng.uniform(-1, 1, (4, 5, 3))
    points[..., 2] = -2.0 / 3.0
    values = BezierSurface(points).evaluate(rng.uniform(-1, 2, 1000), rng.uniform(-1, 2, 1000))
    assert np.all(values[:, 2] == -2.0 / 3.0)


# ---------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("call", "error", "message"),
    [
        (lambda s: s.blossom([0.5], [0.5, 0.5]), InvalidParameterError, r"takes exactly 2 u-arguments, got 1"),
        (lambda s: s.blossom([0.5, 0.5], [0.5]), InvalidParameterError, r"takes exactly 2 v-arguments, got 1"),
        (
            lambda s: s.blossom(0.5, [0.5, 0.5]),
            InvalidParameterError,
            r"u-arguments of a blossom must be a sequence of 2 real numbers, got 0.5",
        ),
        (
            lambda s: s.blossom([0.5, float("nan")], [0.5, 0.5]),
            InvalidParameterError,
            r"blossom u-argument 2 must be a finite real number, got nan",
        ),
        (
            lambda s: s.blossom([0.5, True], [0.5, 0.5]),
            InvalidParameterError,
            r"blossom u-argument 2 must be a finite real number, got True \(bool\)",
        ),
        (lambda s: s(float("inf"), 0.5), InvalidParameterError, r"u must be a finite real number, got inf"),
        (lambda s: s(0.5, 1j), InvalidParameterError, r"v must be a finite real number, got 1j \(complex\)"),
        (lambda s: s.evaluate([0.5, 0.25], [0.5]), InvalidParameterError, r"expected two arrays of the same length, got 2 and 1"),
        (
            lambda s: s.evaluate([[0.5]], [[0.5]]),
            InvalidParameterError,
            r"the u parameters must be a 1-d array, got an array of shape \(1, 1\)",
        ),
        (
            lambda s: s.evaluate([0.5], [float("nan")]),
            InvalidParameterError,
            r"the v parameters\[0\] must be a finite real number, got nan",
        ),
        (lambda s: s.patch(0, float("nan"), 0, 1), InvalidParameterError, r"the u interval end b must be a finite real number, got nan"),
        (
            lambda s: s.patches([0, 0.5, 0.5], [0, 1]),
            InvalidParameterError,
            r"u_breaks must be strictly increasing, got 0.5 then 0.5 at index 2",
        ),
        (lambda s: s.patches([0], [0, 1]), InvalidParameterError, r"u_breaks must be a sequence of at least 2 increasing reals"),
        (lambda s: s.split_u(1.5), InvalidParameterError, r"u split parameters must lie strictly inside \(0, 1\), got 1.5"),
        (lambda s: s.split_v(0.5, 0.25), InvalidParameterError, r"v split parameters must be strictly increasing, got 0.5 then 0.25"),
        (lambda s: s.iso_u("x"), InvalidParameterError, r"u0 must be a finite real number, got 'x' \(str\)"),
        (lambda s: s.derivative(0.5, 0.5, -1), InvalidParameterError, r"du must be a non-negative integer, got -1"),
        (lambda s: s.derivative(0.5, 0.5, 1, True), InvalidParameterError, r"dv must be a non-negative integer, got True \(bool\)"),
        (lambda s: s.derivative(0.5, 0.5, 0, 10**9), InvalidParameterError, r"dv must be at most 64 \(MAX_ORDER\), got 1000000000"),
        (lambda s: s.elevate(2000), InvalidParameterError, r"times_u must be at most 1022 \(MAX_DEGREE_ELEVATED\), got 2000"),
        (lambda s: s.elevate(0, 1.5), InvalidParameterError, r"times_v must be a non-negative integer, got 1.5 \(float\)"),
        (
            lambda s: BezierSurface(s.points[..., :2]).normal(0.5, 0.5),
            UnsupportedOperationError,
            r"normal needs a 3-d surface, got dim = 2",
        ),
    ],
)
def test_bad_arguments_are_refused_saying_what_was_expected(call: object, error: type[Exception], message: str) -> None:
    surface = BezierSurface(np.random.default_rng(9000).uniform(-1, 1, (3, 3, 3)))
    with pytest.raises(error, match=message):
        call(surface)  # type: ignore[operator]  # the lambdas of the table


def test_degenerate_normals_mixed_sign_patches_and_zero_weights_are_errors() -> None:
    cone = BezierSurface([[[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])  # the edge u = 0 collapsed
    with pytest.raises(InvalidParameterError, match=r"the normal is undefined at \(u, v\) = \(0, 0.5\): S_u x S_v = 0"):
        cone.normal(0, 0.5)
    surface = BezierSurface([[[0.0], [1.0]], [[1.0], [2.0]]], weights=[[1.0, 1.0], [1.0, 1e-3]])
    with pytest.raises(InvalidCurveError, match=r"the patch on \[0, 3\] x \[0, 3\] needs positive weights"):
        surface.patch(0, 3, 0, 3)
    pole = BezierSurface([[[Fraction(0)]], [[Fraction(1)]]], weights=[[1], [3]])  # w(u) = 1 + 2 u: 0 at u = -1/2
    for call in (
        lambda: pole(Fraction(-1, 2), 0),
        lambda: pole.evaluate([0, Fraction(-1, 2)], [0, 0]),
        lambda: pole.derivative(Fraction(-1, 2), 0),
    ):
        with pytest.raises(InvalidParameterError, match="the rational surface has no point"):
            call()
    assert pole(1, 0).tolist() == [Fraction(1)]


junk = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-(10**400), 10**400),
    st.fractions(max_denominator=10),
    st.booleans(),
    st.complex_numbers(),
    st.text(max_size=2),
    st.none(),
    st.decimals(allow_nan=True, allow_infinity=True),
)
grids = st.recursive(junk, lambda inner: st.lists(inner, max_size=3), max_leaves=30)


def _calls(surface: BezierSurface, data: st.DataObject) -> list:
    return [
        lambda: surface(data.draw(junk), data.draw(junk)),
        lambda: surface.patch(*(data.draw(junk) for _ in range(4))),
        lambda: surface.patches(data.draw(grids), data.draw(grids)),  # type: ignore[arg-type]  # garbage break lists
        lambda: surface.iso_u(data.draw(junk)),
        lambda: surface.derivative(data.draw(junk), data.draw(junk), data.draw(junk), data.draw(junk)),
        lambda: surface.elevate(data.draw(junk), data.draw(junk)),
        lambda: surface.blossom(data.draw(grids), data.draw(grids)),  # type: ignore[arg-type]  # garbage argument lists
        lambda: surface.evaluate(data.draw(grids), data.draw(grids)),  # type: ignore[arg-type]
    ]


@fuzz_settings(default=60)
@given(points=grids, weights=st.one_of(st.none(), grids))
def test_any_grid_builds_a_surface_or_raises_a_polarcad_error(points: object, weights: object) -> None:
    """Garbage grids and weights: a surface, or a PolarcadError (never another exception)."""
    try:
        BezierSurface(points, weights)  # type: ignore[arg-type]  # the point: anything at run time
    except PolarcadError:
        pass


@fuzz_settings(default=60)
@given(rational=st.booleans(), exact=st.booleans(), data=st.data())
def test_any_argument_gives_a_result_or_a_polarcad_error(rational: bool, exact: bool, data: st.DataObject) -> None:
    """Garbage parameters, breaks, orders and argument lists: a result, or a PolarcadError (never another exception)."""
    surface = _surface(np.random.default_rng(9100), 2, 1, rational)
    surface = surface.to_exact() if exact else surface
    for call in _calls(surface, data):
        try:
            call()
        except PolarcadError:
            pass


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("m", "n"), [(1, 1), (3, 2), (6, 9), (25, 3)])
def test_normal_bound(m: int, n: int, rational: bool) -> None:
    """|normal - exact unit normal| <= (E_u |S_v| + |S_u| E_v + 2 eps |S_u| |S_v|) / |S_u x S_v| + 3 eps (first order)."""
    from decimal import Decimal, localcontext

    rng = np.random.default_rng(9200 + 10 * m + n + rational)
    surface = _surface(rng, m, n, rational)
    grid = _homogeneous(surface) if rational else surface.to_exact().points
    for _ in range(3):
        u, v = (float(x) for x in rng.uniform(0, 1, 2))
        a = _reference_derivative(grid, Fraction(u), Fraction(v), 1, 0, rational)
        b = _reference_derivative(grid, Fraction(u), Fraction(v), 0, 1, rational)
        cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        with localcontext() as context:
            context.prec = 60
            length = Fraction(
                sum(Decimal(c.numerator) / Decimal(c.denominator) * (Decimal(c.numerator) / Decimal(c.denominator)) for c in cross).sqrt()
            )
        exact_normal = np.array([c / length for c in cross], dtype=object)
        scales = kernel.derivative_error_scales(surface._values(), u, v, 1, 1)
        if rational:
            table = kernel.derivative_table(surface._values(), u, v, 1, 1)
            scales = kernel.projected_mixed_scales(table, scales, kernel.project_mixed(table))
        error_u = np.linalg.norm(4 * (m + n + 2 * rational) * float(EPS) * scales[1, 0])
        error_v = np.linalg.norm(4 * (m + n + 2 * rational) * float(EPS) * scales[0, 1])
        size_u, size_v = np.linalg.norm(np.asarray(a, dtype=float)), np.linalg.norm(np.asarray(b, dtype=float))
        bound = (error_u * size_v + size_u * error_v + 2 * float(EPS) * size_u * size_v) / float(length) + 3 * float(EPS)
        error = float(sum((Fraction(x) - y) ** 2 for x, y in zip(surface.normal(u, v), exact_normal, strict=True))) ** 0.5
        _record("normal", error / bound)
