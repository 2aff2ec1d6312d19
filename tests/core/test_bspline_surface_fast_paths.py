"""The fast float64 path of BSplineSurface.trim (issue 16 part I): bit for bit the code of before.

The reference below is a copy of ``BSplineSurface.trim`` as it was before
:func:`polarcad.core.kernels.surface_knots.far_trim_view`: every direction ran
``BSplineCurve.trim(start, end, True)`` (the curve's general path) on the
direction view. Every result of the new code must equal it byte for byte (points,
weights, both knot vectors): polynomial and rational, clamped or not, repeated
knots, ends on knots and on the domain's ends, reversed and extrapolated
intervals, and exact surfaces.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from polarcad.core.bspline import BSplineCurve
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.kernels import deboor
from polarcad.core.kernels.surface import u_view
from polarcad.core.kernels.surface_knots import ends_blossoms, far_trim_view
from polarcad.errors import InvalidCurveError, PolarcadError
from tests.core.test_bspline_surface import random_surface

# ---------------------------------------------------------------- the code of before (the reference)


def old_trim(surface: BSplineSurface, a: Any, b: Any, c: Any, d: Any, extrapolate: bool = False) -> BSplineSurface:
    bounds = []
    for direction, pair in (("u", (a, b)), ("v", (c, d))):
        low, high = (
            surface._parameter(x, direction, f"the {direction} interval {end}", extrapolate)
            for x, end in zip(pair, ("start", "end"), strict=True)
        )
        bounds.append((low, high))
    (u0, u1), (v0, v1) = bounds
    if (u0, u1) == surface._domain("u") and (v0, v1) == surface._domain("v") and surface.is_clamped:
        return surface
    return surface._through(lambda curve: curve.trim(u0, u1, True), lambda curve: curve.trim(v0, v1, True), "the trimmed surface")


def old_ends_blossoms(values: np.ndarray, knots: np.ndarray, degree: int, span: int, start: Any, end: Any) -> np.ndarray:
    spans = np.full(degree + 1, span, dtype=np.intp)
    arguments = [np.array([start if r <= degree - i else end for i in range(degree + 1)], dtype=knots.dtype) for r in range(1, degree + 1)]
    return deboor.span_blossoms(values, knots, degree, spans, arguments)


# ---------------------------------------------------------------- checks


def _same(new: BSplineSurface, old: BSplineSurface) -> None:
    for name in ("points", "weights", "u_knots", "v_knots"):
        mine, theirs = getattr(new, name), getattr(old, name)
        assert (mine is None) == (theirs is None), name
        if mine is not None:
            assert mine.dtype == theirs.dtype and mine.shape == theirs.shape, name
            assert mine.tobytes() == theirs.tobytes() if mine.dtype != object else mine.tolist() == theirs.tolist(), name


def _end(rng: np.random.Generator, knots: np.ndarray, degree: int, kind: str) -> float:
    low, high = float(knots[degree]), float(knots[len(knots) - degree - 1])
    if kind == "knot":
        return float(rng.choice(knots[degree : len(knots) - degree]))
    if kind == "outside":
        return float(rng.uniform(low - 0.5, high + 0.5))
    return float(rng.uniform(low, high))


@settings(max_examples=80, deadline=None, derandomize=True)
@given(
    st.integers(1, 4),
    st.integers(1, 4),
    st.booleans(),
    st.booleans(),
    st.integers(1, 9),
    st.lists(st.sampled_from(["inside", "inside", "knot", "outside"]), min_size=4, max_size=4),
    st.integers(0, 2**32 - 1),
)
def test_trim_is_bit_for_bit_the_code_of_before(
    p: int, q: int, rational: bool, clamped: bool, spans: int, kinds: list[str], seed: int
) -> None:
    rng = np.random.default_rng(seed)
    try:
        surface = random_surface(rng, p, q, rational, clamped, spans=spans)
    except InvalidCurveError:  # the random knots repeated one more than the degree allows
        assume(False)
    ends = [
        _end(rng, surface.u_knots, p, kinds[0]),
        _end(rng, surface.u_knots, p, kinds[1]),
        _end(rng, surface.v_knots, q, kinds[2]),
        _end(rng, surface.v_knots, q, kinds[3]),
    ]
    extrapolate = "outside" in kinds
    if ends[0] == ends[1] or ends[2] == ends[3]:
        return
    try:
        reference = old_trim(surface, *ends, extrapolate=extrapolate)
    except PolarcadError as problem:  # an extrapolated rational piece with mixed-sign weights: the same refusal
        with pytest.raises(type(problem)):
            surface.trim(*ends, extrapolate=extrapolate)
        return
    _same(surface.trim(*ends, extrapolate=extrapolate), reference)


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("clamped", [False, True])
def test_trim_on_domain_ends_whole_directions_and_exact_surfaces(rational: bool, clamped: bool) -> None:
    rng = np.random.default_rng(17)
    surface = random_surface(rng, 3, 2, rational, clamped, spans=7)
    (u_low, u_high), (v_low, v_high) = surface.u_domain, surface.v_domain
    cases = [
        (u_low, u_high, 0.2, 0.8),  # the whole u domain: the curve's identity (clamped) or general path
        (u_low, 0.7, v_low, v_high),
        (0.3, u_high, 0.1, 0.9),
        (0.9, 0.1, 0.8, 0.15),  # reversed: the curve's general path
        (float(surface.u_knots[4]), float(surface.u_knots[-5]), 0.05, 0.95),  # ends on knots
    ]
    for case in cases:
        _same(surface.trim(*case), old_trim(surface, *case))
    exact = surface.to_exact()
    fractions = (Fraction(1, 5), Fraction(7, 8), Fraction(1, 10), Fraction(9, 10))
    _same(exact.trim(*fractions), old_trim(exact, *fractions))


def test_far_trim_view_declines_what_the_curve_fast_path_declines() -> None:
    values = np.arange(12.0).reshape(6, 2)
    knots = np.array([0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1.0])
    assert far_trim_view(values, knots, 2, 0.0, 1.0) is None  # the whole domain
    reversed_piece = far_trim_view(values, knots, 2, 0.9, 0.1)  # reversed: BSplineCurve.trim's piece, the same bits
    curve = BSplineCurve(values, knots).trim(0.9, 0.1, True)
    assert reversed_piece is not None
    assert reversed_piece[0].tobytes() == curve.points.tobytes() and reversed_piece[1].tobytes() == curve.knots.tobytes()
    assert far_trim_view(values, knots, 2, 0.5, 0.5) is None  # empty
    assert far_trim_view(values, knots, 2, -0.1, 0.9) is None  # outside
    assert far_trim_view(values, knots, 2, 0.3, 0.6) is None  # one span between
    assert far_trim_view(values, knots, 2, 0.1, 0.9) is not None


@settings(max_examples=60, deadline=None, derandomize=True)
@given(
    st.integers(1, 5),
    st.booleans(),
    st.booleans(),
    st.integers(1, 6),
    st.lists(st.floats(-0.5, 1.5, allow_nan=False) | st.sampled_from([0.0, 1.0, -0.0]), min_size=2, max_size=2),
    st.integers(0, 2**32 - 1),
)
def test_ends_blossoms_are_bit_for_bit_the_code_of_before(
    degree: int, rational: bool, clamped: bool, spans: int, ends: list[float], seed: int
) -> None:
    rng = np.random.default_rng(seed)
    try:
        surface = random_surface(rng, degree, 2, rational, clamped, spans=spans)
    except InvalidCurveError:
        assume(False)
    values, knots = u_view(surface._values()), surface.u_knots
    for span in surface._span_table("u")[0]:
        new = ends_blossoms(values, knots, degree, int(span), ends[0], ends[1])
        assert new.tobytes() == old_ends_blossoms(values, knots, degree, int(span), ends[0], ends[1]).tobytes()
