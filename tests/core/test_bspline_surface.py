"""BSplineSurface: exact mode against a Cox-de Boor double sum, float64 against its documented bounds, bad input.

The float64 tests measure every result of the table in :mod:`polarcad.core.bspline_surface`
against the exact (Fraction) result of the same operation on the same surface, in
units of eps S, S the scale the docstring names: for operations inside the domain
(convex stages) the exact operation applied to |P| (homogeneous |w P|, w); for
extrapolated ones the stages on |P| with |alpha|, |beta| (:func:`absolute_blossoms`,
float64: its own rounding is a relative 1e-14 of S, far below the bound's slack).
``WORST`` collects the measured worst error / bound of each operation; the last
test prints it (``pytest -s``).
"""

from __future__ import annotations

import pickle
from fractions import Fraction as Fr

import numpy as np
import pytest

import polarcad
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.kernels import deboor
from polarcad.core.kernels import knots as knot_kernels
from polarcad.core.surface import BezierSurface
from tests import reference
from tests.core.test_bspline import random_knots

EPS = Fr(1, 2**52)
WORST: dict[str, float] = {}


# ---------------------------------------------------------------------- surfaces and references
def random_surface(
    rng: np.random.Generator, p: int, q: int, rational: bool, clamped: bool = True, dim: int = 3, spans: int = 2
) -> BSplineSurface:
    m, n = p + spans, q + spans  # spans - 1 interior knots each way (some may repeat)
    points = rng.uniform(-1, 1, (m, n, dim)) * 10
    weights = rng.uniform(0.5, 2.0, (m, n)) if rational else None
    return BSplineSurface(points, random_knots(rng, m, p, clamped, False), random_knots(rng, n, q, clamped, False), weights)


def absolute(surface: BSplineSurface) -> BSplineSurface:
    """The same surface with |P| (and the same weights): its homogeneous points are |w P|, w."""
    return BSplineSurface(np.abs(np.asarray(surface.points, dtype=np.float64)), surface.u_knots, surface.v_knots, surface.weights)


def exact_value(surface: BSplineSurface, u: Fr, v: Fr) -> list[Fr]:
    """S(u, v) by the Cox-de Boor double sum, exactly (written out, independent of polarcad's de Boor)."""
    p, q = surface.degrees
    u_knots, v_knots = [Fr(k) for k in surface.u_knots], [Fr(k) for k in surface.v_knots]
    nu, nv = reference.bspline_basis(u_knots, p, Fr(u)), reference.bspline_basis(v_knots, q, Fr(v))
    rows, columns, dim = surface.points.shape
    weights = surface.weights
    total, weight = [Fr(0)] * dim, Fr(0)
    for i in range(rows):
        for j in range(columns):
            w = Fr(1) if weights is None else Fr(weights[i, j])
            b = nu[i] * nv[j] * w
            weight += b
            total = [t + b * Fr(x) for t, x in zip(total, surface.points[i, j], strict=True)]
    return [t / weight for t in total]


def absolute_blossoms(values: np.ndarray, knots: np.ndarray, degree: int, spans: np.ndarray, arguments: list[np.ndarray]) -> np.ndarray:
    """The de Boor-Ramshaw stages of F_k[arguments] on |values| with |alpha|, |beta| (float64): the bound's scale."""
    knots = np.asarray(knots, dtype=np.float64)
    points = np.abs(np.asarray(values, dtype=np.float64))[spans[:, None] + np.arange(-degree, 1)[None, :]]
    local = knots[spans[:, None] + np.arange(-degree + 1, degree + 1)[None, :]]
    for r, u in enumerate(arguments, start=1):
        lefts, rights = local[:, r - 1 : degree], local[:, degree : 2 * degree + 1 - r]
        u = np.asarray(u, dtype=np.float64)[:, None]
        alpha, beta = np.abs((u - lefts) / (rights - lefts)), np.abs((rights - u) / (rights - lefts))
        points = beta[..., None] * points[:, :-1] + alpha[..., None] * points[:, 1:]
    return points[:, 0]


def homogeneous(surface) -> np.ndarray:
    """The exact homogeneous grid (w P, w) of the stored values (each float converted exactly)."""
    return np.asarray(surface.to_exact().homogeneous_points)


def record(label: str, ratio: float) -> None:
    WORST[label] = max(WORST.get(label, 0.0), ratio)


def check_grid(label: str, computed, exact, scale: np.ndarray, units: float) -> None:
    """|homogeneous(computed) - homogeneous(exact)| <= units eps scale, coordinate by coordinate (+ 1 eps S if rational)."""
    got, want = homogeneous(computed), homogeneous(exact)
    assert got.shape == want.shape == scale.shape, (got.shape, want.shape, scale.shape)
    bound = units + (1 if computed.is_rational else 0)
    worst = Fr(0)
    for index in np.ndindex(got.shape):
        worst = max(worst, _ulps(got[index], want[index], scale[index]))
    record(label, float(worst) / bound)
    assert worst <= bound, f"{label}: error {float(worst):.3g} eps S, bound {bound}"


def _ulps(got: Fr, want: Fr, scale) -> Fr:
    error = abs(got - want)
    if error == 0:
        return Fr(0)
    return error / (EPS * Fr(scale)) if scale else Fr(10**30)


def check_points(label: str, computed: np.ndarray, exact: np.ndarray, scales: np.ndarray, units: float) -> None:
    """Projected points: |p - exact| <= units eps R coordinate by coordinate (R from :func:`point_scales`)."""
    worst = max(
        (_ulps(Fr(float(x)), Fr(y), s) for x, y, s in zip(computed.ravel(), exact.ravel(), scales.ravel(), strict=True)), default=Fr(0)
    )
    record(label, float(worst) / units)
    assert worst <= units, f"{label}: error {float(worst):.3g} eps R, bound {units}"


def point_scales(homogeneous_scales: np.ndarray, exact_points: np.ndarray, exact_weights: np.ndarray | None) -> np.ndarray:
    """R = (S_wP + |P| S_w) / |w| (a polynomial surface: S itself, without the weight column)."""
    if exact_weights is None:
        return homogeneous_scales[..., :-1]
    s_x, s_w = homogeneous_scales[..., :-1], homogeneous_scales[..., -1:]
    magnitudes = np.abs(np.asarray(exact_points, dtype=np.float64))
    return (s_x + magnitudes * s_w) / np.abs(np.asarray(exact_weights, dtype=np.float64))[..., None]


def u_view(grid: np.ndarray) -> np.ndarray:
    return grid.reshape(grid.shape[0], -1)


def v_view(grid: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(grid.transpose(1, 0, 2)).reshape(grid.shape[1], -1)


def absolute_values(surface: BSplineSurface, us: np.ndarray, vs: np.ndarray) -> np.ndarray:
    """The stages on |w P|, w at each (u, v), |alpha|, |beta|: the homogeneous scale of evaluate ``(N, c)``."""
    grid = np.abs(np.asarray(homogeneous(surface), dtype=np.float64))
    p, q = surface.degrees
    u_spans = knot_kernels.span_indices(*knot_kernels.span_table(surface.u_knots, p, grid.shape[0]), us)
    v_spans = knot_kernels.span_indices(*knot_kernels.span_table(surface.v_knots, q, grid.shape[1]), vs)
    rows = absolute_blossoms(u_view(grid), surface.u_knots, p, u_spans, [us] * p).reshape(len(us), grid.shape[1], -1)
    return np.stack(
        [
            absolute_blossoms(row, surface.v_knots, q, np.array([k]), [np.array([v])] * q)[0]
            for row, k, v in zip(rows, v_spans, vs, strict=True)
        ]
    )


def absolute_iso(surface: BSplineSurface, direction: str, at: float) -> np.ndarray:
    """The scale of iso_u(at) / iso_v(at): the stages at ``at`` on |w P|, w with |alpha|, |beta| in that direction: ``(count, c)``."""
    grid = np.abs(np.asarray(homogeneous(surface), dtype=np.float64))
    view, knots, degree = (
        (u_view(grid), surface.u_knots, surface.degree_u) if direction == "u" else (v_view(grid), surface.v_knots, surface.degree_v)
    )
    span = knot_kernels.span_indices(*knot_kernels.span_table(knots, degree, view.shape[0]), np.array([at]))
    values = absolute_blossoms(view, knots, degree, span, [np.array([at])] * degree)[0]
    return values.reshape(grid.shape[1] if direction == "u" else grid.shape[0], -1)


def absolute_patch(surface: BSplineSurface, spans: tuple[int, int], a: float, b: float, c: float, d: float) -> np.ndarray:
    """The stages of F_kl[a^(p-i) b^i ; c^(q-j) d^j] on |w P|, w with |alpha|, |beta|: ``(p + 1, q + 1, c)``."""
    grid = np.abs(np.asarray(homogeneous(surface), dtype=np.float64))
    p, q = surface.degrees

    def ends(values, knots, degree, span, start, end):
        arguments = [np.array([start if r <= degree - i else end for i in range(degree + 1)]) for r in range(1, degree + 1)]
        return absolute_blossoms(values, knots, degree, np.full(degree + 1, span), arguments)

    rows = ends(u_view(grid), surface.u_knots, p, spans[0], a, b).reshape(p + 1, grid.shape[1], -1)
    return np.ascontiguousarray(ends(v_view(rows), surface.v_knots, q, spans[1], c, d).reshape(q + 1, p + 1, -1).transpose(1, 0, 2))


def absolute_refined_u(surface: BSplineSurface, new_knots: np.ndarray) -> np.ndarray:
    """The scale of an extrapolated u-trim: each new row F_k[new knots j+1 .. j+p] on |w P|, w with |alpha|, |beta|."""
    grid = np.abs(np.asarray(homogeneous(surface), dtype=np.float64))
    p = surface.degree_u
    table = knot_kernels.span_table(surface.u_knots, p, grid.shape[0])
    spans = deboor.refinement_spans(table, new_knots, p)
    count = new_knots.shape[0] - p - 1
    arguments = np.asarray(new_knots, dtype=np.float64)[np.arange(count)[:, None] + np.arange(1, p + 1)[None, :]]
    rows = absolute_blossoms(u_view(grid), surface.u_knots, p, spans, [arguments[:, r] for r in range(p)])
    return rows.reshape(count, grid.shape[1], -1)


# ---------------------------------------------------------------------- exact mode: the double sum, bit for bit
EXACT_CASES = [(1, 1, False, True), (2, 1, True, True), (1, 3, False, False), (3, 2, True, False), (2, 2, True, True)]


@pytest.mark.parametrize(("p", "q", "rational", "clamped"), EXACT_CASES)
def test_exact_mode_equals_the_cox_de_boor_double_sum(p: int, q: int, rational: bool, clamped: bool) -> None:
    rng = np.random.default_rng(100 * p + 10 * q + 2 * rational + clamped)
    surface = random_surface(rng, p, q, rational, clamped, dim=2).to_exact()
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    samples = [
        (u0 + (u1 - u0) * Fr(s), v0 + (v1 - v0) * Fr(t))
        for s, t in [(0, 0), (1, 1), (Fr(1, 3), Fr(5, 7)), (Fr(3, 4), Fr(1, 9)), (1, Fr(1, 2))]
    ]
    us, vs = [u for u, _ in samples], [v for _, v in samples]
    assert surface.evaluate(us, vs).tolist() == [exact_value(surface, u, v) for u, v in samples]
    outside = (u0 - Fr(1, 4), v1 + Fr(1, 3))
    assert surface(*outside, extrapolate=True).tolist() == exact_value(surface, *outside)
    a, b, c, d = u0 + (u1 - u0) * Fr(1, 5), u0 + (u1 - u0) * Fr(4, 5), v0 + (v1 - v0) * Fr(2, 7), v0 + (v1 - v0) * Fr(6, 7)
    operations = {
        "trim": (surface.trim(a, b, c, d), lambda u, v: (u, v)),
        "reversed trim": (surface.trim(b, a, c, d), lambda u, v: (a + b - u, v)),
        "insert_knot_u": (surface.insert_knot_u((a + b) / 2, times=p), lambda u, v: (u, v)),
        "insert_knot_v": (surface.insert_knot_v((c + d) / 3), lambda u, v: (u, v)),
        "elevate": (surface.elevate(1, 1), lambda u, v: (u, v)),
        "reverse_u": (surface.reverse_u(), lambda u, v: (u0 + u1 - u, v)),
        "reverse_v": (surface.reverse_v(), lambda u, v: (u, v0 + v1 - v)),
    }
    for name, (result, where) in operations.items():
        (r0, r1), (s0, s1) = result.u_domain, result.v_domain
        for s, t in [(0, 0), (Fr(2, 3), Fr(1, 4)), (1, 1)]:
            u, v = r0 + (r1 - r0) * s, s0 + (s1 - s0) * t
            assert result(u, v).tolist() == exact_value(surface, *where(u, v)), name
    transposed = surface.transpose()
    assert transposed(v0, u1).tolist() == exact_value(surface, u1, v0)


def test_exact_patches_iso_curves_and_derivatives_match_the_double_sum() -> None:
    rng = np.random.default_rng(7)
    surface = random_surface(rng, 2, 3, True, dim=2).to_exact()
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    spans_u, spans_v = knot_kernels.span_table(surface.u_knots, 2, 4)[0], knot_kernels.span_table(surface.v_knots, 3, 5)[0]
    patches = surface.bezier_patches()
    assert (len(patches), len(patches[0])) == (len(spans_u), len(spans_v))
    for i, k in enumerate(spans_u):
        for j, k_v in enumerate(spans_v):
            as_spline = BSplineSurface.from_bezier(patches[i][j])
            for s, t in [(0, 0), (Fr(1, 3), Fr(3, 5)), (1, 1)]:
                u = surface.u_knots[k] + (surface.u_knots[k + 1] - surface.u_knots[k]) * s
                v = surface.v_knots[k_v] + (surface.v_knots[k_v + 1] - surface.v_knots[k_v]) * t
                assert as_spline(s, t).tolist() == exact_value(surface, u, v)
    a, b = surface.u_knots[spans_u[0]], surface.u_knots[spans_u[0] + 1]
    c, d = surface.v_knots[spans_v[-1]], surface.v_knots[spans_v[-1] + 1]
    for corners in [(a, b, c, d), (b, a, d, c), (a - Fr(1, 16), (a + b) / 2, c, d + Fr(1, 16))]:
        extrapolate = corners[0] < u0 or corners[3] > v1
        patch = BSplineSurface.from_bezier(surface.patch(*corners, extrapolate=extrapolate))
        for s, t in [(0, 1), (Fr(1, 4), Fr(1, 2))]:
            u, v = corners[0] + (corners[1] - corners[0]) * s, corners[2] + (corners[3] - corners[2]) * t
            assert patch(s, t).tolist() == exact_value(surface, u, v)
    for t in (Fr(0), Fr(2, 7), Fr(1)):
        u, v = u0 + (u1 - u0) * t, v0 + (v1 - v0) * (1 - t)
        assert surface.iso_u(u)(v).tolist() == exact_value(surface, u, v)
        assert surface.iso_v(v)(u).tolist() == exact_value(surface, u, v)
        # first partials: the iso curves' derivatives (rational quotient rule in the curve code)
        assert surface.derivative(u, v, 1, 0).tolist() == surface.iso_v(v).derivatives([u], 2)[0, 1].tolist()
        assert surface.derivative(u, v, 2, 0).tolist() == surface.iso_v(v).derivatives([u], 2)[0, 2].tolist()
        assert surface.derivative(u, v, 0, 1).tolist() == surface.iso_u(u).derivatives([v], 1)[0, 1].tolist()


def test_the_mixed_derivative_matches_the_quotient_rule_written_out() -> None:
    rng = np.random.default_rng(8)
    surface = random_surface(rng, 2, 2, True, dim=1).to_exact()
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    u, v = u0 + (u1 - u0) * Fr(2, 5), v0 + (v1 - v0) * Fr(3, 7)
    h = Fr(1, 10**6)  # the partials of the numerator and weight by exact divided differences of polynomials of degree 2:

    # a degree-2 polynomial's derivative at x is (f(x + h) - f(x - h)) / 2h exactly; S_uv from A, w and their partials
    def parts(x, y):
        value = exact_value(surface, x, y)[0]
        weight = _weight(surface, x, y)
        return value * weight, weight

    def partial(f, x, y, du, dv):
        if du:
            return (partial(f, x + h, y, du - 1, dv) - partial(f, x - h, y, du - 1, dv)) / (2 * h)
        if dv:
            return (partial(f, x, y + h, du, dv - 1) - partial(f, x, y - h, du, dv - 1)) / (2 * h)
        return f(x, y)

    numerator = [partial(lambda x, y: parts(x, y)[0], u, v, a, b) for a, b in [(0, 0), (1, 0), (0, 1), (1, 1)]]
    weight = [partial(lambda x, y: parts(x, y)[1], u, v, a, b) for a, b in [(0, 0), (1, 0), (0, 1), (1, 1)]]
    s = numerator[0] / weight[0]
    s_u = (numerator[1] - weight[1] * s) / weight[0]
    s_v = (numerator[2] - weight[2] * s) / weight[0]
    s_uv = (numerator[3] - weight[3] * s - weight[1] * s_v - weight[2] * s_u) / weight[0]
    assert surface.derivative(u, v, 1, 1).tolist() == [s_uv]


def _weight(surface: BSplineSurface, u: Fr, v: Fr) -> Fr:
    p, q = surface.degrees
    nu = reference.bspline_basis([Fr(k) for k in surface.u_knots], p, u)
    nv = reference.bspline_basis([Fr(k) for k in surface.v_knots], q, v)
    assert surface.weights is not None
    return sum((nu[i] * nv[j] * Fr(surface.weights[i, j]) for i in range(len(nu)) for j in range(len(nv))), Fr(0))


# ---------------------------------------------------------------------- float64: the documented bounds
FLOAT_CASES = [(p, q, rational, True) for p, q in [(1, 1), (2, 3), (3, 2), (5, 4), (1, 25), (25, 2), (9, 7)] for rational in (False, True)]
FLOAT_CASES += [(2, 3, False, False), (3, 2, True, False), (4, 4, True, False)]  # unclamped knot vectors


def _inside(rng: np.random.Generator, domain: tuple[float, float], count: int) -> np.ndarray:
    start, end = domain
    return np.concatenate([[start, end], rng.uniform(start, end, count)])


def _weight_values(surface: BSplineSurface, us: np.ndarray, vs: np.ndarray) -> np.ndarray | None:
    """w(u, v) exactly (the weights as a polynomial surface), or None."""
    if surface.weights is None:
        return None
    weights = BSplineSurface(np.asarray(surface.weights)[..., None], surface.u_knots, surface.v_knots).to_exact()
    return weights.evaluate([Fr(u) for u in us], [Fr(v) for v in vs], extrapolate=True)[:, 0]


def check_evaluate(label: str, surface: BSplineSurface, us: np.ndarray, vs: np.ndarray) -> None:
    p, q = surface.degrees
    computed = surface.evaluate(us, vs, extrapolate=True)
    exact = surface.to_exact().evaluate([Fr(u) for u in us], [Fr(v) for v in vs], extrapolate=True)
    scales = point_scales(absolute_values(surface, us, vs), exact, _weight_values(surface, us, vs))
    check_points(label, computed, exact, scales, 3 * (p + q) + (1 if surface.is_rational else 0))


def _patch_corners(rng: np.random.Generator, surface: BSplineSurface) -> list[tuple[tuple[float, ...], bool]]:
    """Inside one span pair, reversed, and extrapolated past the first u and last v span."""
    p, q = surface.degrees
    uk, vk = (knot_kernels.span_table(k, d, k.shape[0] - d - 1)[0] for k, d in ((surface.u_knots, p), (surface.v_knots, q)))
    u_span, v_span = uk[len(uk) // 2], vk[-1]
    a, b = sorted(rng.uniform(surface.u_knots[u_span], surface.u_knots[u_span + 1], 2).tolist())
    c, d = sorted(rng.uniform(surface.v_knots[v_span], surface.v_knots[v_span + 1], 2).tolist())
    first = surface.u_knots[uk[0] + 1] - surface.u_knots[uk[0]]
    outside = (surface.u_domain[0] - 0.2 / p * first, surface.u_knots[uk[0] + 1], c, surface.v_domain[1] + 0.05 / q)
    return [((a, b, c, d), False), ((b, a, d, c), False), (outside, True)]


@pytest.mark.parametrize(("p", "q", "rational", "clamped"), FLOAT_CASES)
def test_float_results_within_the_documented_bounds(p: int, q: int, rational: bool, clamped: bool) -> None:
    rng = np.random.default_rng(1000 * p + 10 * q + 2 * rational + clamped)
    surface = random_surface(rng, p, q, rational, clamped, dim=1 if max(p, q) > 20 else 3)  # dim 1 keeps the exact degree 25 runs short
    exact, magnitudes = surface.to_exact(), absolute(surface).to_exact()
    us, vs = _inside(rng, surface.u_domain, 4), _inside(rng, surface.v_domain, 4)[::-1]
    check_evaluate("evaluate", surface, us, vs)
    check_evaluate("evaluate extrapolated", surface, us * 1.25 - 0.1, vs * 1.2 - 0.05)
    for corners, outside in _patch_corners(rng, surface):
        spans = tuple(
            knot_kernels.span_index(*knot_kernels.span_table(k, d, k.shape[0] - d - 1), min(x))
            for k, d, x in ((surface.u_knots, p, corners[:2]), (surface.v_knots, q, corners[2:]))
        )
        scale = absolute_patch(surface, spans, *corners)
        label = "patch extrapolated" if outside else "patch"
        check_grid(
            label, surface.patch(*corners, extrapolate=outside), exact.patch(*map(Fr, corners), extrapolate=outside), scale, 3 * (p + q)
        )
    a, b = sorted(rng.uniform(*surface.u_domain, 2).tolist())
    c, d = sorted(rng.uniform(*surface.v_domain, 2).tolist())
    for corners in [(a, b, c, d), (b, a, d, c), (a, b, d, c)]:
        scale = np.asarray(magnitudes.trim(*map(Fr, corners)).homogeneous_points, dtype=np.float64)
        check_grid("trim", surface.trim(*corners), exact.trim(*map(Fr, corners)), scale, 6 * (p + q))
    for direction, cuts in (("u", (a, b)), ("v", (c, d))):
        split = "split_u" if direction == "u" else "split_v"
        exact_pieces, scale_pieces = getattr(exact, split)(*map(Fr, cuts)), getattr(magnitudes, split)(*map(Fr, cuts))
        for piece, want, scale_piece in zip(getattr(surface, split)(*cuts), exact_pieces, scale_pieces, strict=True):
            check_grid("split", piece, want, np.asarray(scale_piece.homogeneous_points, dtype=np.float64), 6 * (p + q))
    first = knot_kernels.span_table(surface.u_knots, p, surface.points.shape[0])[0][0]
    start = surface.u_domain[0] - 0.2 / p * (surface.u_knots[first + 1] - surface.u_knots[first])  # weights stay positive
    extended = surface.trim(start, b, *surface.v_domain, extrapolate=True)
    reference_trim = exact.trim(Fr(start), Fr(b), *map(Fr, surface.v_domain), extrapolate=True)
    check_grid("trim extrapolated", extended, reference_trim, absolute_refined_u(surface, extended.u_knots), 6 * (p + q))
    last_v = knot_kernels.span_table(surface.v_knots, q, surface.points.shape[1])[0][-1]
    past_v = surface.v_domain[1] + 0.1 / q * (surface.v_knots[last_v + 1] - surface.v_knots[last_v])
    for name, direction, at in [("iso_u extrapolated", "u", start), ("iso_v extrapolated", "v", past_v)]:  # weights stay positive
        iso = getattr(surface, f"iso_{direction}")(at, extrapolate=True)
        want = getattr(exact, f"iso_{direction}")(Fr(at), extrapolate=True)
        check_grid(name, iso, want, absolute_iso(surface, direction, at), 3 * (p if direction == "u" else q))
    knot, times = float(rng.uniform(*surface.u_domain)), min(p, 2)
    scale = np.asarray(magnitudes.insert_knot_u(Fr(knot), times).homogeneous_points, dtype=np.float64)
    check_grid("insert_knot_u", surface.insert_knot_u(knot, times), exact.insert_knot_u(Fr(knot), times), scale, 3 * times)
    knot = float(rng.uniform(*surface.v_domain))
    scale = np.asarray(magnitudes.insert_knot_v(Fr(knot)).homogeneous_points, dtype=np.float64)
    check_grid("insert_knot_v", surface.insert_knot_v(knot), exact.insert_knot_v(Fr(knot)), scale, 3)
    for name, at_u, at_v in [("iso_u", float(us[2]), None), ("iso_v", None, float(vs[3]))]:
        iso = surface.iso_u(at_u) if at_v is None else surface.iso_v(at_v)
        want = exact.iso_u(Fr(at_u)) if at_v is None else exact.iso_v(Fr(at_v))
        scale_curve = magnitudes.iso_u(Fr(at_u)) if at_v is None else magnitudes.iso_v(Fr(at_v))
        check_grid(name, iso, want, np.asarray(scale_curve.homogeneous_points, dtype=np.float64), 3 * (p if at_v is None else q))
    if p + q <= 27:
        for row, want_row, scale_row in zip(surface.bezier_patches(), exact.bezier_patches(), magnitudes.bezier_patches(), strict=True):
            for patch, want, scale_patch in zip(row, want_row, scale_row, strict=True):
                check_grid("bezier_patches", patch, want, np.asarray(scale_patch.homogeneous_points, dtype=np.float64), 3 * (p + q))


@pytest.mark.parametrize("rational", [False, True])
def test_degree_25_each_way_within_the_bounds(rational: bool) -> None:
    """Degrees (25, 25), the most OCCT accepts: values, iso curves, patch, trim, knot insertion, elevation (dim 1: exact runs short).

    The interior knots are k / 64 (the exact references' Fractions stay small); the Bezier extraction at
    degree 25 (O(d^3) exact blossoms, one grid per span pair) runs in the (25, 2) and (1, 25) cases above.
    """
    rng = np.random.default_rng(25 + rational)
    surface = random_surface(rng, 25, 25, rational, dim=1)
    u_knots, v_knots = np.array(surface.u_knots), np.array(surface.v_knots)
    u_knots[26], v_knots[26] = 41 / 64, 9 / 32
    surface = BSplineSurface(surface.points, u_knots, v_knots, surface.weights)
    exact, magnitudes = surface.to_exact(), absolute(surface).to_exact()
    corners = (0.25, 0.75, 0.875, 0.125)
    scale = np.asarray(magnitudes.trim(*map(Fr, corners)).homogeneous_points, dtype=np.float64)
    check_grid("trim", surface.trim(*corners), exact.trim(*map(Fr, corners)), scale, 6 * 50)
    scale = np.asarray(magnitudes.insert_knot_v(Fr(0.5), 3).homogeneous_points, dtype=np.float64)
    check_grid("insert_knot_v", surface.insert_knot_v(0.5, 3), exact.insert_knot_v(Fr(0.5), 3), scale, 3 * 3)
    check_elevation("elevate", surface, (1, 1))
    corners = (1 / 64, 1 / 2, 31 / 32, 3 / 8)  # in the span pair [0, 41/64] x [9/32, 1], v reversed
    scale = absolute_patch(surface, (25, 26), *corners)
    check_grid("patch", surface.patch(*corners), exact.patch(*map(Fr, corners)), scale, 3 * 50)
    one_span = random_surface(rng, 25, 25, rational, dim=1, spans=1)  # Bezier form: the Bezier formula
    check_elevation("elevate", one_span, (2, 1))
    check_evaluate("evaluate", surface, np.array([0.3, 1.0]), np.array([0.6, 0.2]))
    check_evaluate("evaluate extrapolated", surface, np.array([1.004]), np.array([-0.003]))
    for name, iso, want, scale in [
        ("iso_u", surface.iso_u(0.4), exact.iso_u(Fr(0.4)), magnitudes.iso_u(Fr(0.4))),
        ("iso_v", surface.iso_v(0.7), exact.iso_v(Fr(0.7)), magnitudes.iso_v(Fr(0.7))),
    ]:
        check_grid(name, iso, want, np.asarray(scale.homogeneous_points, dtype=np.float64), 3 * 25)


def check_elevation(label: str, surface: BSplineSurface, times: tuple[int, int]) -> None:
    """elevate(*times) against the exact elevation of the same float surface, every homogeneous coordinate.

    Bound (module docstring): elevation_bound(p, times_u, S) + elevation_bound(q, times_v, S), S the largest
    absolute homogeneous coordinate, + 6 (p + q) eps S when a direction is unclamped (clamped first by a trim
    of its domain: convex stages, so trim's scale is at most S), + 1.51 eps S for a rational surface's stored
    projection (w P rounded again).
    """
    from polarcad.core.kernels.elevation import elevation_bound

    p, q = surface.degrees
    got, want = homogeneous(surface.elevate(*times)), homogeneous(surface.to_exact().elevate(*times))
    assert got.shape == want.shape
    largest = float(np.abs(np.asarray(homogeneous(surface), dtype=np.float64)).max())
    bound = Fr(elevation_bound(p, times[0], largest)) + Fr(elevation_bound(q, times[1], largest))
    bound += 6 * (p + q) * EPS * Fr(largest) if not surface.is_clamped else 0
    bound += Fr(1.51) * EPS * Fr(largest) if surface.is_rational else 0
    worst = max(abs(x - y) for x, y in zip(got.ravel(), want.ravel(), strict=True))
    record(label, float(worst / bound))
    assert worst <= bound, f"{label}: error {float(worst / bound):.3g} of the bound"


@pytest.mark.parametrize(
    ("p", "q", "rational", "clamped"),
    [(1, 1, False, True), (2, 3, True, True), (4, 2, False, True), (3, 3, True, True), (2, 3, False, False), (3, 2, True, False)],
)
def test_float_elevation_within_the_curve_bounds(p: int, q: int, rational: bool, clamped: bool) -> None:
    rng = np.random.default_rng(50 + p + 7 * q + rational + 100 * clamped)
    surface = random_surface(rng, p, q, rational, clamped)
    check_elevation("elevate" if clamped else "elevate unclamped", surface, (1, 2))
    if not clamped:  # one direction: the other stays unclamped
        check_elevation("elevate unclamped", surface, (0, 1))
        assert surface.elevate(0, 1).v_knots[0] == surface.elevate(0, 1).v_knots[q + 1] and not surface.elevate(0, 1).is_clamped


def test_exact_elevation_never_runs_the_cross_span_blossoms(monkeypatch: pytest.MonkeyPatch) -> None:
    """Exact elevation is the Bezier formula (Bezier form) or the convex-blossom plan, not deboor.elevate_once (O(n d^3))."""
    rng = np.random.default_rng(61)
    shapes = ((True, 1), (True, 3), (False, 2))
    cases = [random_surface(rng, 2, 3, True, clamped, dim=2, spans=spans).to_exact() for clamped, spans in shapes]
    references = [s._through(lambda curve: curve.elevate(2), lambda curve: curve.elevate(1), "the reference") for s in cases]
    monkeypatch.setattr(deboor, "elevate_once", lambda *args: pytest.fail("elevate_once ran"))
    for surface, reference_surface in zip(cases, references, strict=True):
        elevated = surface.elevate(2, 1)
        assert elevated == reference_surface and elevated.degrees == (4, 4) and elevated.is_exact


def test_exact_elevation_refuses_past_its_work_limit_before_any_arithmetic(monkeypatch: pytest.MonkeyPatch) -> None:
    from polarcad.core import bspline_surface
    from polarcad.core.kernels import surface_knots

    rng = np.random.default_rng(62)
    big = random_surface(rng, 25, 25, True, dim=3).to_exact()  # 27 x 27 grid, 108 columns in the u-view
    one_span = random_surface(rng, 25, 25, True, dim=3, spans=1).to_exact()
    monkeypatch.setattr(bspline_surface, "elevate_view", lambda *args: pytest.fail("the arithmetic started"))
    refused = r"elevate\(4, 4\) of an exact degree \(25, 25\) .*27 x 27 grid.*MAX_EXACT_ELEVATION_WORK 200000"
    with pytest.raises(polarcad.UnsupportedOperationError, match=refused):
        big.elevate(4, 4)
    limit = r"times_v must be at most 999 \(MAX_DEGREE_ELEVATED 1024 - degree_v 25\), got 1000"
    with pytest.raises(polarcad.InvalidParameterError, match=limit):
        one_span.elevate(0, 1000)
    # the work counts the view's columns: the same request on a 1-d grid of the same shape is 3 times smaller
    work = surface_knots.elevation_work(27, 27 * 4, 25, 4, 2, False)
    assert surface_knots.elevation_work(27, 27 * 2, 25, 4, 2, False) * 2 == work > bspline_surface.MAX_EXACT_ELEVATION_WORK
    bezier_form = surface_knots.elevation_work(26, 26 * 4, 25, 30, 1, True)  # Bezier form: O(n) per step
    assert bezier_form < bspline_surface.MAX_EXACT_ELEVATION_WORK


@pytest.mark.parametrize(
    ("orders", "p", "q", "clamped"),
    [((1, 0), 3, 2, True), ((0, 1), 3, 2, True), ((1, 1), 4, 5, True), ((2, 1), 5, 3, True), ((0, 3), 2, 7, True), ((1, 2), 3, 3, False)],
)
def test_float_derivatives_within_the_curve_derivative_bound(orders: tuple[int, int], p: int, q: int, clamped: bool) -> None:
    """4 (p + q) eps S inside and extrapolated (S: the stages on |P| with |alpha|, |beta|), clamped or not."""
    rng = np.random.default_rng(sum(orders) + 10 * p + q + 100 * clamped)
    surface = random_surface(rng, p, q, False, clamped)
    exact = surface.to_exact()
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    points = list(zip(_inside(rng, surface.u_domain, 3), _inside(rng, surface.v_domain, 3), strict=True))
    points += [(u0 - 0.02 * (u1 - u0), v1 + 0.03 * (v1 - v0)), (u1 + 0.01 * (u1 - u0), v0 - 0.02 * (v1 - v0))]  # extrapolated
    for u, v in points:
        units, scale = derivative_bound(surface, u, v, orders)
        assert units == 4 * (p + q)
        got, want = surface.derivative(u, v, *orders, extrapolate=True), exact.derivative(Fr(u), Fr(v), *orders, extrapolate=True)
        worst = max(_ulps(Fr(x), y, s) for x, y, s in zip(got, want, scale, strict=True))
        record(f"derivative {orders}", float(worst) / units)
        assert worst <= units


def test_a_power_basis_like_route_misses_the_bound() -> None:
    """The bound test can fail: perturbing one control point of the result by 50 (p + q) eps S is caught."""
    rng = np.random.default_rng(3)
    surface = random_surface(rng, 3, 3, False)
    a, b, c, d = 0.2, 0.6, 0.3, 0.7
    piece = surface.trim(a, b, c, d)
    scale = np.asarray(absolute(surface).to_exact().trim(*map(Fr, (a, b, c, d))).homogeneous_points, dtype=np.float64)
    points = np.array(piece.points)
    points[1, 1, 0] += 50 * 6 * float(EPS) * scale[1, 1, 0]
    spoiled = BSplineSurface(points, piece.u_knots, piece.v_knots)
    with pytest.raises(AssertionError, match="bound 36"):
        check_grid("spoiled", spoiled, surface.to_exact().trim(*map(Fr, (a, b, c, d))), scale, 6 * 6)
    WORST.pop("spoiled")  # not one of the operations


# ---------------------------------------------------------------------- bit for bit
@pytest.mark.parametrize("rational", [False, True])
def test_joins_corners_and_symmetries_are_bitwise(rational: bool) -> None:
    rng = np.random.default_rng(11 + rational)
    surface = random_surface(rng, 3, 2, rational, spans=3)
    patches = surface.bezier_patches()
    for i, row in enumerate(patches):
        for j, patch in enumerate(row):
            if i + 1 < len(patches):
                assert patch.points[-1].tobytes() == patches[i + 1][j].points[0].tobytes()
            if j + 1 < len(row):
                assert patch.points[:, -1].tobytes() == row[j + 1].points[:, 0].tobytes()
            if rational:
                assert patch.weights is not None and bool((patch.weights > 0).all())
    for i, j in ((0, 0), (0, -1), (-1, 0), (-1, -1)):
        assert patches[i][j].points[i, j].tobytes() == surface.points[i, j].tobytes()
    refined = surface.insert_knot_u(0.5)  # the rows the insertion does not touch come back bit for bit (rational too)
    k = int(np.searchsorted(surface.u_knots, 0.5, side="right")) - 1
    assert refined.points[: k - 3 + 1].tobytes() == surface.points[: k - 3 + 1].tobytes()
    assert refined.points[k + 1 :].tobytes() == surface.points[k:].tobytes()
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    for iso, row in (
        (surface.iso_u(u0), surface.points[0]),
        (surface.iso_u(u1), surface.points[-1]),
        (surface.iso_v(v1), surface.points[:, -1]),
    ):
        assert iso.points.tobytes() == np.ascontiguousarray(row).tobytes() and iso.is_rational == rational
    for pieces, axis in ((surface.split_u(0.3, 0.7), 0), (surface.split_v(0.5), 1)):
        for left, right in zip(pieces, pieces[1:], strict=False):
            assert np.take(left.points, -1, axis).tobytes() == np.take(right.points, 0, axis).tobytes()
    exact = surface.to_exact()  # float knots a + b - (a + b - t) may round; the points come back bit for bit
    assert exact.reverse_u().reverse_u() == exact and exact.reverse_v().reverse_v() == exact
    assert surface.reverse_u().reverse_u().points.tobytes() == surface.points.tobytes()
    assert surface.transpose().transpose() == surface
    assert surface.transpose().reverse_u() == surface.reverse_v().transpose()
    assert surface.trim(u0, u1, v0, v1) is surface  # the clamped surface itself
    one = BSplineSurface.from_bezier(patches[1][1], (2.0, 3.0), (-1.0, 0.5))
    assert one.to_bezier() == patches[1][1] and one.is_clamped and one.u_domain == (2.0, 3.0)
    assert pickle.loads(pickle.dumps(surface)) == surface and hash(surface.to_exact().to_float()) == hash(surface)
    assert repr(surface).startswith(f"BSplineSurface(degrees=(3, 2), dim=3, {'rational' if rational else 'polynomial'}, float64")
    u, v = 0.37, 0.61
    assert surface(u, v).tobytes() == surface.evaluate([u], [v])[0].tobytes()
    fu, fv = Fr(u), Fr(v)
    assert exact.transpose()(fv, fu).tolist() == exact(fu, fv).tolist()
    normal = exact.normal(fu, fv)  # exact cross product S_u x S_v, then normalized in float64
    assert abs(float(np.linalg.norm(normal)) - 1) <= 4 * float(EPS)
    np.testing.assert_array_equal(exact.reverse_u().normal(u0 + u1 - fu, fv), -normal)
    np.testing.assert_array_equal(exact.transpose().normal(fv, fu), -normal)
    np.testing.assert_array_equal(exact.trim(u1, u0, v1, v0).normal(u0 + u1 - fu, v0 + v1 - fv), normal)  # both reversed: kept
    np.testing.assert_array_equal(exact.trim(u0, u1, v1, v0).normal(fu, v0 + v1 - fv), -normal)  # one reversed: flipped
    k, l = (int(np.searchsorted(knots, x, side="right")) - 1 for knots, x in ((surface.u_knots, u), (surface.v_knots, v)))  # noqa: E741
    a, b, c, d = (Fr(x) for x in (surface.u_knots[k], surface.u_knots[k + 1], surface.v_knots[l], surface.v_knots[l + 1]))
    s, t = (fu - a) / (b - a), (fv - c) / (d - c)  # (u, v) in the patch of its span pair, each direction either way
    for corners, where, sign in [
        ((a, b, c, d), (s, t), 1),
        ((b, a, c, d), (1 - s, t), -1),
        ((a, b, d, c), (s, 1 - t), -1),
        ((b, a, d, c), (1 - s, 1 - t), 1),
    ]:
        turned = exact.patch(*corners).normal(*where)  # the exact cross product times (b - a) (d - c), rounded and normalised
        assert np.abs(turned - sign * normal).max() <= 4 * float(EPS), corners


def test_rational_trim_and_split_keep_the_surfaces_own_boundary_rows_and_corners() -> None:
    """What a trim or split takes from a clamped end is the surface's own points and weights bit for bit, not (w P) / w."""
    rng = np.random.default_rng(13)
    surface = random_surface(rng, 3, 2, True, spans=3)
    points, weights = np.array(surface.points), np.asarray(surface.weights)
    for index in np.ndindex(points.shape):  # every coordinate one whose (w x) / w rounds off x, so the test can fail
        while (points[index] * weights[index[:2]]) / weights[index[:2]] == points[index]:
            points[index] = rng.uniform(-10, 10)
    surface = BSplineSurface(points, surface.u_knots, surface.v_knots, weights)
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain

    def same(got: BSplineSurface, index: tuple, own: tuple) -> bool:
        return bool(got.points[index].tobytes() == points[own].tobytes() and got.weights[index].tobytes() == weights[own].tobytes())

    first, *_, last = surface.split_u(0.3, 0.6)
    assert same(first, (0,), (0,)) and same(last, (-1,), (-1,))
    left, right = surface.split_v(0.4)
    assert same(left, (slice(None), 0), (slice(None), 0)) and same(right, (slice(None), -1), (slice(None), -1))
    assert same(surface.trim(u0, 0.5, v0, v1), (0,), (0,))  # the whole v domain: the first row is the surface's
    assert same(surface.trim(0.5, u0, v0, v1), (-1,), (0,))  # reversed: it is the last row
    corner_cases = [((u0, 0.5, v0, 0.7), (0, 0), (0, 0)), ((0.2, u1, 0.6, v1), (-1, -1), (-1, -1)), ((u1, 0.5, 0.3, v0), (0, -1), (-1, 0))]
    for corners, at, own in corner_cases:
        assert same(surface.trim(*corners), at, own), corners


# ---------------------------------------------------------------------- bad input
GRID = [[[0.0], [1.0], [2.0]], [[1.0], [2.0], [3.0]], [[2.0], [3.0], [5.0]]]
KNOTS = [0, 0, 0, 1, 1, 1]


@pytest.mark.parametrize(
    ("u_knots", "v_knots", "weights", "message"),
    [
        ([0, 0, 1, 1], KNOTS, None, r"the u knots \(3 control points in u\): a B-spline with 3 control points needs at least 5 knots"),
        (KNOTS, [0, 0, 1, 1], None, r"the v knots \(3 control points in v\): a B-spline with 3 control points needs at least 5 knots"),
        (KNOTS, [0, 0, 0.7, 0.5, 1, 1], None, r"the v knots .*non-decreasing, got 0.5 after 0.7 at index 3"),
        ([0, 0, 0, float("nan"), 1, 1], KNOTS, None, r"u_knots must be finite, got nan at index 3"),
        ([0, 0.5, 0.5, 0.5, 1, 1], KNOTS, None, r"the u knots .*multiplicity"),
        (KNOTS, [0, 0, 0, 0, 1, 1], None, r"the v knots .*the first knot 0.0 has multiplicity 4, more than degree \+ 1 = 3"),
        (KNOTS, KNOTS, [[1.0, 1.0]], r"needs weights of shape \(3, 3\), got \(1, 2\)"),
        (KNOTS, KNOTS, [[1.0] * 3, [1.0, 0.0, 1.0], [1.0] * 3], r"weights must be positive, got 0.0 at index \(1, 1\)"),
        (KNOTS, KNOTS, [[1.0] * 3, [1.0, float("nan"), 1.0], [1.0] * 3], r"weights must be finite"),
        ([[0, 0, 0, 1, 1, 1]], KNOTS, None, r"u_knots must be a 1-d array"),
        ([True] * 6, KNOTS, None, r"bool"),
    ],
)
def test_bad_surfaces(u_knots, v_knots, weights, message: str) -> None:
    with pytest.raises(polarcad.InvalidCurveError, match=message):
        BSplineSurface(GRID, u_knots, v_knots, weights)


def test_bad_operations_name_the_direction() -> None:
    surface = BSplineSurface(GRID, [0, 0, 0.5, 1, 1], KNOTS)  # u: degree 1 with a knot at 0.5, v: one quadratic span
    assert surface.degrees == (1, 2)
    bad = polarcad.InvalidParameterError
    with pytest.raises(bad, match=r"the parameter u must lie in the u domain \[0.0, 1.0\], got 1.5 .*extrapolate=True"):
        surface(1.5, 0.5)
    with pytest.raises(bad, match=r"the v parameters must lie in the v domain \[0.0, 1.0\], got -0.25 at index 1"):
        surface.evaluate([0.5, 0.5], [0.5, -0.25])
    with pytest.raises(bad, match=r"us and vs are paired: expected as many v parameters as u parameters \(2\), got 1"):
        surface.evaluate([0.5, 0.5], [0.5])
    with pytest.raises(bad, match=r"the u parameters\[0\] must be a finite real number, got nan"):
        surface.evaluate([float("nan")], [0.5])
    with pytest.raises(bad, match=r"the parameter v must be a finite real number, got True \(bool\)"):
        surface(0.5, True)
    with pytest.raises(bad, match=r"non-empty v interval, got v from 0.25 to 0.25"):
        surface.trim(0.0, 1.0, 0.25, 0.25)
    with pytest.raises(bad, match=r"the u interval end must lie in the u domain"):
        surface.trim(0.0, 1.25, 0.0, 1.0)
    with pytest.raises(bad, match=r"the u interval \[0.25, 0.75\] crosses the knot 0.5; use trim\(\)"):
        surface.patch(0.25, 0.75, 0.0, 1.0)
    with pytest.raises(bad, match=r"in the u direction: inserting 0.5 2 time\(s\) makes its multiplicity 3"):
        surface.insert_knot_u(0.5, times=2)
    with pytest.raises(bad, match=r"in the v direction: times must be a positive integer, got 0"):
        surface.insert_knot_v(0.5, times=0)
    with pytest.raises(bad, match=r"in the v direction: split parameters must be strictly increasing"):
        surface.split_v(0.6, 0.4)
    with pytest.raises(bad, match=r"the iso parameter u0 must lie in the u domain"):
        surface.iso_u(-1.0)
    with pytest.raises(bad, match=r"to_bezier needs one span in each direction, got 2 x 1 spans; use bezier_patches\(\)"):
        surface.to_bezier()
    with pytest.raises(bad, match=r"extrapolate must be"):
        surface.evaluate([0.5], [0.5], extrapolate="yes")  # type: ignore[arg-type]
    with pytest.raises(bad, match=r"times_u"):
        surface.elevate(-1)
    with pytest.raises(bad, match=r"du must be a non-negative integer, got True \(bool\)"):
        surface.derivative(0.5, 0.5, True, 0)  # type: ignore[arg-type]
    with pytest.raises(bad, match=r"the parameter u must lie in the u domain"):
        surface.derivative(2.0, 0.5)
    assert surface.evaluate([], []).shape == (0, 1)
    with pytest.raises(polarcad.UnsupportedOperationError, match=r"the normal needs a surface in 3-d, got dimension 1"):
        surface.normal(0.5, 0.5)
    flat = BSplineSurface(np.zeros((2, 2, 3)), [0, 0, 1, 1], [0, 0, 1, 1])
    with pytest.raises(bad, match=r"the normal vanishes at \(u, v\) = \(0.5, 0.5\)"):
        flat.normal(0.5, 0.5)
    with pytest.raises(polarcad.InvalidCurveError, match=r"from_bezier needs a polarcad.BezierSurface, got BSplineSurface"):
        BSplineSurface.from_bezier(surface)  # type: ignore[arg-type]
    with pytest.raises(polarcad.InvalidCurveError, match=r"needs degree >= 1 in u, got a degree 0 Bezier surface in u"):
        BSplineSurface.from_bezier(BezierSurface([[[0.0], [1.0]]]))
    with pytest.raises(bad, match=r"the v domain must be an interval \[a, b\] with a < b, got \[1.0, 1.0\]"):
        BSplineSurface.from_bezier(BezierSurface(GRID), (0, 1), (1, 1))
    with pytest.raises(AttributeError, match="immutable"):
        surface.u_knots = np.zeros(3)  # type: ignore[misc]


def _homogeneous_scale_table(surface: BSplineSurface, u: float, v: float, orders: tuple[int, int]) -> np.ndarray:
    """S^(i,j) of the homogeneous partials: the derivative stages on |w P|, w in u, then in v: ``(ou + 1, ov + 1, c)``."""
    from polarcad.core.kernels.derivatives import spline_error_scales

    grid = np.abs(np.asarray(homogeneous(surface), dtype=np.float64))
    p, q = surface.degrees
    span_u = knot_kernels.span_indices(*knot_kernels.span_table(surface.u_knots, p, grid.shape[0]), np.array([u]))
    span_v = knot_kernels.span_indices(*knot_kernels.span_table(surface.v_knots, q, grid.shape[1]), np.array([v]))
    in_u = spline_error_scales(u_view(grid), surface.u_knots, p, span_u, np.array([u]), orders[0])[0]
    rows = [spline_error_scales(row.reshape(grid.shape[1], -1), surface.v_knots, q, span_v, np.array([v]), orders[1])[0] for row in in_u]
    return np.stack(rows)


def derivative_bound(surface: BSplineSurface, u: float, v: float, orders: tuple[int, int]) -> tuple[float, np.ndarray]:
    """(units, R): derivative(u, v, *orders) is within units eps R, coordinate by coordinate (module docstring).

    Polynomial: 4 (p + q) eps S, S the derivative stages on |P|. Rational: the quotient rule's
    (4 (p + q) + 1 + (k + l + 1) ((k + 1) (l + 1) + 2) / 2) eps R_kl with the running scale R_kl.
    """
    from math import comb

    p, q = surface.degrees
    k, l = orders  # noqa: E741 - the v order, as in the formula
    scales = _homogeneous_scale_table(surface, u, v, orders)
    if not surface.is_rational:
        return 4 * (p + q), scales[k, l, :-1]
    exact = surface.to_exact()
    weights = BSplineSurface(np.asarray(surface.weights)[..., None], surface.u_knots, surface.v_knots).to_exact()
    orders_up_to = [(i, j) for i in range(k + 1) for j in range(l + 1)]
    partials = {(i, j): np.abs(np.asarray(exact.derivative(Fr(u), Fr(v), i, j), dtype=np.float64)) for i, j in orders_up_to}
    w = {(i, j): abs(float(weights.derivative(Fr(u), Fr(v), i, j)[0])) for i, j in orders_up_to}
    running: dict[tuple[int, int], np.ndarray] = {}
    for a, b in orders_up_to:  # (a, b) after every (i, j) <= it
        total = scales[a, b, :-1] + scales[0, 0, -1] * partials[a, b]
        for i, j in orders_up_to:
            if (i or j) and i <= a and j <= b:
                total = total + comb(a, i) * comb(b, j) * (scales[i, j, -1] * partials[a - i, b - j] + w[i, j] * running[a - i, b - j])
        running[a, b] = total / w[0, 0]
    return 4 * (p + q) + 1 + (k + l + 1) * ((k + 1) * (l + 1) + 2) / 2, running[k, l]


@pytest.mark.parametrize(("orders", "p", "q"), [((1, 0), 3, 2), ((0, 1), 2, 4), ((1, 1), 3, 3), ((2, 1), 4, 2), ((2, 2), 2, 2)])
def test_float_rational_derivatives_within_the_quotient_rule_bound(orders: tuple[int, int], p: int, q: int) -> None:
    """|computed - exact| <= (4 (p + q) + 1 + (k + l + 1) ((k + 1) (l + 1) + 2) / 2) eps R (module docstring), R the running scale."""
    rng = np.random.default_rng(70 + sum(orders) + 10 * p + q)
    surface = random_surface(rng, p, q, True)
    exact = surface.to_exact()
    for u, v in zip(_inside(rng, surface.u_domain, 2), _inside(rng, surface.v_domain, 2)[::-1], strict=True):
        units, running = derivative_bound(surface, u, v, orders)
        got, want = surface.derivative(u, v, *orders), exact.derivative(Fr(u), Fr(v), *orders)
        worst = max(_ulps(Fr(x), y, s) for x, y, s in zip(got, want, running, strict=True))
        record(f"rational derivative {orders}", float(worst) / units)
        assert worst <= units


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize(("p", "q", "clamped"), [(1, 1, True), (3, 2, True), (2, 5, False), (25, 2, True)])
def test_normal_within_its_bound(p: int, q: int, clamped: bool, rational: bool) -> None:
    """|normal - exact unit normal| <= (E_u |S_v| + |S_u| E_v + 2 eps |S_u| |S_v|) / |S_u x S_v| + 3 eps (Euclidean, first order)."""
    from decimal import Decimal, localcontext

    rng = np.random.default_rng(90 + 10 * p + q + rational + 2 * clamped)
    surface = random_surface(rng, p, q, rational, clamped)
    exact, eps = surface.to_exact(), float(EPS)
    for u, v in zip(_inside(rng, surface.u_domain, 2), _inside(rng, surface.v_domain, 2)[::-1], strict=True):
        a, b = exact.derivative(Fr(u), Fr(v), 1, 0), exact.derivative(Fr(u), Fr(v), 0, 1)
        cross = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        with localcontext() as context:
            context.prec = 60
            length = Fr(
                sum(Decimal(c.numerator) / Decimal(c.denominator) * Decimal(c.numerator) / Decimal(c.denominator) for c in cross).sqrt()
            )
        (units_u, scale_u), (units_v, scale_v) = derivative_bound(surface, u, v, (1, 0)), derivative_bound(surface, u, v, (0, 1))
        error_u, error_v = float(np.linalg.norm(units_u * eps * scale_u)), float(np.linalg.norm(units_v * eps * scale_v))
        size_u, size_v = float(np.linalg.norm(np.asarray(a, dtype=float))), float(np.linalg.norm(np.asarray(b, dtype=float)))
        bound = (error_u * size_v + size_u * error_v + 2 * eps * size_u * size_v) / float(length) + 3 * eps
        error = float(sum((Fr(x) - c / length) ** 2 for x, c in zip(surface.normal(u, v), cross, strict=True))) ** 0.5
        record("normal", error / bound)
        assert error <= bound
        exact_error = float(sum((Fr(x) - c / length) ** 2 for x, c in zip(exact.normal(Fr(u), Fr(v)), cross, strict=True))) ** 0.5
        record("normal of an exact surface", exact_error / (3 * eps))
        assert exact_error <= 3 * eps


def test_report_the_measured_worst_error_over_bound() -> None:
    """Prints WORST (run with -s after the tests above): each operation's measured worst error / bound, all <= 1."""
    print("\nworst error / bound:", ", ".join(f"{name} {ratio:.3f}" for name, ratio in sorted(WORST.items())))
    assert all(ratio <= 1 for ratio in WORST.values())
