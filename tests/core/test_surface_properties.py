"""Property tests (Hypothesis) of the surface polar-form identities, in exact arithmetic: equalities, not tolerances."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from polarcad.core.kernels import surface as kernel
from polarcad.core.surface import BezierSurface

numbers = st.fractions(min_value=-4, max_value=4, max_denominator=8)
unit = st.fractions(min_value=0, max_value=1, max_denominator=8)
positive = st.fractions(min_value=Fraction(1, 4), max_value=4, max_denominator=8)
SETTINGS = settings(max_examples=40, deadline=None)


@st.composite
def surfaces(draw: st.DrawFn, rational: bool | None = None, max_degree: int = 3) -> BezierSurface:
    m, n = draw(st.integers(0, max_degree)), draw(st.integers(0, max_degree))
    dim = draw(st.integers(1, 3))
    points = [[[draw(numbers) for _ in range(dim)] for _ in range(n + 1)] for _ in range(m + 1)]
    if rational is None:
        rational = draw(st.booleans())
    weights = [[draw(positive) for _ in range(n + 1)] for _ in range(m + 1)] if rational else None
    return BezierSurface(points, weights)


def rows(array: np.ndarray) -> list:
    return np.asarray(array).tolist()


def _arguments(surface: BezierSurface) -> st.SearchStrategy[Fraction]:
    return unit if surface.is_rational else numbers  # where a rational surface's weight function stays positive


@SETTINGS
@given(surfaces(), st.data())
def test_the_blossom_is_symmetric_in_the_us_and_in_the_vs(surface: BezierSurface, data: st.DataObject) -> None:
    arguments = _arguments(surface)
    us = data.draw(st.lists(arguments, min_size=surface.degree_u, max_size=surface.degree_u))
    vs = data.draw(st.lists(arguments, min_size=surface.degree_v, max_size=surface.degree_v))
    value = rows(surface.blossom(us, vs))
    assert rows(surface.blossom(data.draw(st.permutations(us)), vs)) == value
    assert rows(surface.blossom(us, data.draw(st.permutations(vs)))) == value


@SETTINGS
@given(surfaces(), st.data(), numbers, numbers, numbers)
def test_the_homogeneous_blossom_is_affine_in_every_argument(surface: BezierSurface, data: st.DataObject, x, y, s) -> None:
    assume(surface.degree_u + surface.degree_v >= 1)
    us = data.draw(st.lists(numbers, min_size=surface.degree_u, max_size=surface.degree_u))
    vs = data.draw(st.lists(numbers, min_size=surface.degree_v, max_size=surface.degree_v))
    in_u = surface.degree_u >= 1 and (surface.degree_v == 0 or data.draw(st.booleans()))
    slot = data.draw(st.integers(0, (surface.degree_u if in_u else surface.degree_v) - 1))
    values = surface.homogeneous_points

    def at(argument: Fraction) -> np.ndarray:
        if in_u:
            return kernel.blossom(values, us[:slot] + [argument] + us[slot + 1 :], vs)
        return kernel.blossom(values, us, vs[:slot] + [argument] + vs[slot + 1 :])

    assert rows(at((1 - s) * x + s * y)) == rows((1 - s) * at(x) + s * at(y))


@SETTINGS
@given(surfaces(), numbers, numbers)
def test_the_diagonal_is_the_surface(surface: BezierSurface, u, v) -> None:
    if surface.is_rational:
        assume(kernel.blossom(surface.homogeneous_points, [u] * surface.degree_u, [v] * surface.degree_v)[-1] != 0)
    value = rows(surface.blossom([u] * surface.degree_u, [v] * surface.degree_v))
    assert value == rows(surface(u, v)) == rows(surface.evaluate([u, 0], [v, 0])[0])


@SETTINGS
@given(surfaces(), st.data())
def test_a_patch_of_a_patch_is_the_patch_of_the_composed_rectangle(surface: BezierSurface, data: st.DataObject) -> None:
    arguments = _arguments(surface)
    a, b, c, d, e, f, g, h = (data.draw(arguments) for _ in range(8))
    outer = surface.patch(a, b, c, d)
    composed = surface.patch(a + (b - a) * e, a + (b - a) * f, c + (d - c) * g, c + (d - c) * h)
    inner = outer.patch(e, f, g, h)
    assert rows(inner.points) == rows(composed.points)
    assert (inner.weights is None and composed.weights is None) or rows(inner.weights) == rows(composed.weights)


@SETTINGS
@given(surfaces(), st.data())
def test_iso_curves_are_the_surface_along_a_parameter_line(surface: BezierSurface, data: st.DataObject) -> None:
    arguments = _arguments(surface)
    u0, v0, t = data.draw(arguments), data.draw(arguments), data.draw(arguments)
    assert rows(surface.iso_u(u0)(t)) == rows(surface(u0, t))
    assert rows(surface.iso_v(v0)(t)) == rows(surface(t, v0))
    assert surface.iso_u(u0).degree == surface.degree_v and surface.iso_v(v0).degree == surface.degree_u


@SETTINGS
@given(surfaces(), st.data())
def test_transpose_and_reversals(surface: BezierSurface, data: st.DataObject) -> None:
    arguments = _arguments(surface)
    u, v = data.draw(arguments), data.draw(arguments)
    assert rows(surface.transpose()(v, u)) == rows(surface(u, v))
    assert rows(surface.reverse_u()(1 - u, v)) == rows(surface(u, v))
    assert rows(surface.reverse_v()(u, 1 - v)) == rows(surface(u, v))
    assert surface.transpose().transpose() == surface and surface.reverse_u().reverse_u() == surface
    assert surface.patch(1, 0, 0, 1) == surface.reverse_u() and surface.patch(0, 1, 1, 0) == surface.reverse_v()
    assert surface.transpose().iso_u(u) == surface.iso_v(u)


@SETTINGS
@given(surfaces(), st.integers(0, 3), st.integers(0, 3), st.data())
def test_elevation_keeps_the_point_set(surface: BezierSurface, times_u: int, times_v: int, data: st.DataObject) -> None:
    arguments = _arguments(surface)
    u, v = data.draw(arguments), data.draw(arguments)
    elevated = surface.elevate(times_u, times_v)
    assert elevated.degrees == (surface.degree_u + times_u, surface.degree_v + times_v)
    assert rows(elevated(u, v)) == rows(surface(u, v))
    assert rows(elevated.points[[0, 0, -1, -1], [0, -1, 0, -1]]) == rows(surface.points[[0, 0, -1, -1], [0, -1, 0, -1]])


@SETTINGS
@given(surfaces(max_degree=2), st.lists(unit, min_size=1, max_size=2, unique=True), st.lists(unit, min_size=1, max_size=2, unique=True))
def test_patches_tile_the_surface_with_shared_edges(surface: BezierSurface, inner_u: list, inner_v: list) -> None:
    u_breaks = sorted({Fraction(0), Fraction(1), *inner_u})
    v_breaks = sorted({Fraction(0), Fraction(1), *inner_v})
    grid = surface.patches(u_breaks, v_breaks)
    for i, row in enumerate(grid):
        for j, cell in enumerate(row):
            assert cell == surface.patch(u_breaks[i], u_breaks[i + 1], v_breaks[j], v_breaks[j + 1])
            if i + 1 < len(grid):
                assert rows(cell.points[-1]) == rows(grid[i + 1][j].points[0])
            if j + 1 < len(row):
                assert rows(cell.points[:, -1]) == rows(row[j + 1].points[:, 0])
