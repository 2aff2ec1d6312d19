"""The fast float64 paths of BezierSurface.patch / patches (issue 16 part I): bit for bit the code of before.

The references below are copies of ``kernels.surface.patch``, ``kernels.surface.patches``
and ``BezierSurface._patch_surface`` as they were before the one-pass kernel
(:func:`polarcad.core.kernels.surface._segments_float`): every float64 result of the
new code must equal theirs byte for byte (polynomial, rational, reversed,
extrapolated, degenerate, ends at 0 and 1, signed zeros and constant coordinates),
and exact results must be the same Fractions.
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from polarcad.core.kernels import nli
from polarcad.core.kernels import surface as kernel
from polarcad.core.surface import BezierSurface

# ---------------------------------------------------------------- the code of before (the reference)


def old_keep_own(stage: np.ndarray, source: np.ndarray, a: Any, b: Any) -> np.ndarray:
    for i, k in kernel.own_indices(a, b, source.shape[0] - 1):
        stage[i] = source[k]
    return stage


def old_patch(grid: np.ndarray, a: Any, b: Any, c: Any, d: Any) -> np.ndarray:
    rows, columns = grid.shape[:2]
    u_grid = kernel.from_u_view(old_keep_own(nli.segment_kernel(kernel.u_view(grid), a, b), kernel.u_view(grid), a, b), columns)
    return kernel.from_v_view(old_keep_own(nli.segment_kernel(kernel.v_view(u_grid), c, d), kernel.v_view(u_grid), c, d), rows)


def old_patches(grid: np.ndarray, u_breaks: Sequence[Any], v_breaks: Sequence[Any]) -> list[list[np.ndarray]]:
    rows, columns = grid.shape[:2]
    out = []
    for i, piece in enumerate(nli.split_kernel(kernel.u_view(grid), u_breaks)):
        u_grid = kernel.from_u_view(old_keep_own(piece, kernel.u_view(grid), u_breaks[i], u_breaks[i + 1]), columns)
        cells = nli.split_kernel(kernel.v_view(u_grid), v_breaks)
        out.append(
            [
                kernel.from_v_view(old_keep_own(cell, kernel.v_view(u_grid), v_breaks[j], v_breaks[j + 1]), rows)
                for j, cell in enumerate(cells)
            ]
        )
    return out


def old_patch_surface(surface: BezierSurface, grid: np.ndarray, ends: tuple[Any, Any, Any, Any]) -> tuple[np.ndarray, np.ndarray | None]:
    points, weights = surface._grid(grid, "the reference patch")
    a, b, c, d = ends
    for i, k in kernel.own_indices(a, b, surface.degree_u):
        for j, own in kernel.own_indices(c, d, surface.degree_v):
            points[i, j] = surface.points[k, own]
            if weights is not None and surface.weights is not None:
                weights[i, j] = surface.weights[k, own]
    return points, weights


# ---------------------------------------------------------------- inputs

ENDS = [0.0, 1.0, 0.5, 0.25, -0.0, 2.0, -0.75, 1.0 / 3.0]


def _grid(rng: np.random.Generator, m: int, n: int, special: bool) -> np.ndarray:
    grid = rng.uniform(-1, 1, (m + 1, n + 1, 3)) * 10.0 ** int(rng.integers(-3, 4))
    if special:  # a plane z = -0.0 or 0.0, a repeated row, a constant coordinate: where the same-value rule acts
        grid[..., 2] = rng.choice([0.0, -0.0, 1.5])
        grid[0] = grid[-1]
        grid[:, 0, 0] = -0.0
    return grid


def _same(new: np.ndarray | None, old: np.ndarray | None) -> None:
    assert (new is None) == (old is None)
    if new is not None and old is not None:
        assert new.dtype == old.dtype and new.shape == old.shape
        assert np.asarray(new).tobytes() == np.asarray(old).tobytes()


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    st.integers(0, 7),
    st.integers(0, 7),
    st.booleans(),
    st.booleans(),
    st.lists(st.sampled_from(ENDS) | st.floats(-2, 2, allow_nan=False), min_size=4, max_size=4),
    st.integers(0, 2**32 - 1),
)
def test_patch_is_bit_for_bit_the_code_of_before(m: int, n: int, rational: bool, special: bool, ends: list[float], seed: int) -> None:
    rng = np.random.default_rng(seed)
    grid = _grid(rng, m, n, special)
    weights = rng.uniform(0.5, 2.0, (m + 1, n + 1)) if rational else None
    surface = BezierSurface(grid, weights)
    a, b, c, d = ends
    _same(kernel.patch(surface._values(), a, b, c, d), old_patch(surface._values(), a, b, c, d))
    try:
        old_points, old_weights = old_patch_surface(surface, old_patch(surface._values(), a, b, c, d), (a, b, c, d))
    except Exception as problem:  # the same refusal (mixed-sign weights of an extrapolated rational patch)
        with pytest.raises(type(problem)):
            surface.patch(a, b, c, d)
        return
    piece = surface.patch(a, b, c, d)
    if (a, b, c, d) != (0, 1, 0, 1):
        _same(piece.points, old_points)
        _same(piece.weights, old_weights)


@settings(max_examples=30, deadline=None, derandomize=True)
@given(
    st.integers(0, 6),
    st.integers(0, 6),
    st.booleans(),
    st.booleans(),
    st.lists(st.floats(-1.5, 2.5, allow_nan=False), min_size=2, max_size=5, unique=True),
    st.lists(st.sampled_from([-0.5, 0.0, 0.3, 0.5, 1.0, 1.25]), min_size=2, max_size=4, unique=True),
    st.integers(0, 2**32 - 1),
)
def test_patches_are_bit_for_bit_the_code_of_before(
    m: int, n: int, rational: bool, special: bool, u_breaks: list[float], v_breaks: list[float], seed: int
) -> None:
    rng = np.random.default_rng(seed)
    grid = _grid(rng, m, n, special)
    surface = BezierSurface(grid, rng.uniform(0.5, 2.0, (m + 1, n + 1)) if rational else None)
    u_breaks, v_breaks = sorted(u_breaks), sorted(v_breaks)
    new, old = kernel.patches(surface._values(), u_breaks, v_breaks), old_patches(surface._values(), u_breaks, v_breaks)
    assert len(new) == len(old)
    for new_row, old_row in zip(new, old, strict=True):
        assert len(new_row) == len(old_row)
        for new_cell, old_cell in zip(new_row, old_row, strict=True):
            _same(new_cell, old_cell)


@pytest.mark.parametrize("rational", [False, True])
def test_exact_patches_are_the_same_fractions(rational: bool) -> None:
    rng = np.random.default_rng(16)
    grid = np.vectorize(Fraction, otypes=[object])(rng.integers(-9, 9, (4, 3, 2)))
    weights = np.vectorize(Fraction, otypes=[object])(rng.integers(1, 5, (4, 3))) if rational else None
    surface = BezierSurface(grid, weights)
    ends = (Fraction(1, 3), Fraction(-1, 2), Fraction(0), Fraction(5, 4))
    assert kernel.patch(surface._values(), *ends).tolist() == old_patch(surface._values(), *ends).tolist()
    breaks = [Fraction(0), Fraction(1, 3), Fraction(1)]
    assert [[cell.tolist() for cell in row] for row in kernel.patches(surface._values(), breaks, breaks)] == [
        [cell.tolist() for cell in row] for row in old_patches(surface._values(), breaks, breaks)
    ]


def test_patches_in_chunks_are_the_same_bits(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(5)
    surface = BezierSurface(_grid(rng, 4, 3, True), rng.uniform(0.5, 2.0, (5, 4)))
    breaks = [-0.25, 0.0, 0.3, 0.7, 1.0]
    whole = kernel.patches(surface._values(), breaks, breaks)
    monkeypatch.setattr(kernel, "_WAVEFRONT_SIZE", 300)  # a few pieces per chunk
    chunked = kernel.patches(surface._values(), breaks, breaks)
    old = old_patches(surface._values(), breaks, breaks)
    for i in range(len(breaks) - 1):
        for j in range(len(breaks) - 1):
            _same(chunked[i][j], old[i][j])
            _same(whole[i][j], old[i][j])
