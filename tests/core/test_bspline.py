"""BSplineCurve: knot insertion, Bezier extraction, trim, split, elevate, against exact Cox-de Boor references."""

from __future__ import annotations

from fractions import Fraction as Fr

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import BSplineCurve
from tests import reference

EPS = Fr(1, 2**52)


def random_knots(rng: np.random.Generator, count: int, degree: int, clamped: bool, uniform: bool) -> list[float]:
    """A knot vector for ``count`` points, with some repeated interior knots."""
    interior = count - degree - 1
    if uniform:
        inner = [float(k) for k in range(1, interior + 1)]
        span = interior + 1.0
    else:
        inner = sorted(rng.uniform(0.1, 0.9, interior).round(3).tolist())
        span = 1.0
        for index in range(1, len(inner)):  # repeat some knots, at most degree times
            if rng.random() < 0.3 and inner[index - 1] != inner[index] and inner[:index].count(inner[index - 1]) < degree:
                inner[index] = inner[index - 1]
    if clamped:
        return [0.0] * (degree + 1) + inner + [span] * (degree + 1)
    below = [-(degree - k) * 0.25 for k in range(degree)] + [0.0]
    above = [span] + [span + (k + 1) * 0.25 for k in range(degree)]
    return below + inner + above


def random_bspline(rng: np.random.Generator, degree: int, clamped: bool, uniform: bool, rational: bool, dim: int = 3) -> BSplineCurve:
    count = degree + 1 + int(rng.integers(0, 5))
    knots = random_knots(rng, count, degree, clamped, uniform)
    points = rng.uniform(-1, 1, (count, dim)) * 10
    weights = rng.uniform(0.5, 2.0, count) if rational else None
    return BSplineCurve(points, knots, weights)


def exact_parts(curve: BSplineCurve):
    points = reference.exact(curve.points)
    knots = [Fr(k) for k in curve.knots]
    weights = None if curve.weights is None else [Fr(w) for w in curve.weights]
    return points, knots, weights


def assert_close_to_curve(curve: BSplineCurve, ts, values, factor: int = 8) -> None:
    """Each value within factor * d * eps * scale of the exact curve at t (Cox-de Boor, exact)."""
    points, knots, weights = exact_parts(curve)
    for t, value in zip(ts, values, strict=True):
        exact, scale = reference.bspline_value_and_scale(points, knots, curve.degree, Fr(t), weights)
        for k in range(curve.dim):
            error = abs(Fr(value[k]) - exact[k])
            assert error <= factor * curve.degree * EPS * scale[k], (t, k, float(error / (EPS * scale[k])))


CASES = [
    (d, clamped, uniform, rational)
    for d in (1, 2, 3, 5, 8, 13, 25)
    for clamped in (True, False)
    for uniform in (True, False)
    for rational in (False, True)
]


@pytest.mark.parametrize(("degree", "clamped", "uniform", "rational"), CASES)
def test_float_operations_against_exact_cox_de_boor(degree: int, clamped: bool, uniform: bool, rational: bool) -> None:
    rng = np.random.default_rng(degree * 8 + clamped * 4 + uniform * 2 + rational)
    curve = random_bspline(rng, degree, clamped, uniform, rational)
    start, end = curve.domain
    ts = np.concatenate([[start, end], rng.uniform(start, end, 5), curve.knots[list(curve.spans)]])
    assert_close_to_curve(curve, ts, curve.evaluate(ts))
    u = float(rng.uniform(start, end))
    refined = curve.insert_knot(u)
    assert refined.points.shape[0] == curve.points.shape[0] + 1
    assert_close_to_curve(curve, ts, refined.evaluate(ts))
    pieces = curve.bezier_pieces()
    assert len(pieces) == len(curve.spans)
    for k, piece in zip(curve.spans, pieces, strict=True):
        left, right = curve.knots[k], curve.knots[k + 1]
        s = np.array([0.0, 0.3, 1.0])
        exact_ts = [Fr(left) + (Fr(right) - Fr(left)) * Fr(x) for x in s]  # where the piece's parameters land, exactly
        assert_close_to_curve(curve, exact_ts, piece.evaluate(s))
    for left, right in zip(pieces, pieces[1:], strict=False):
        assert left.points[-1].tobytes() == right.points[0].tobytes()
    a, b = sorted(rng.uniform(start, end, 2).tolist())
    piece = curve.trim(a, b)
    assert piece.domain == (a, b) and piece.is_clamped
    assert all(a < k < b for k in piece.knots[degree + 1 : -degree - 1])
    inner = np.linspace(a, b, 5)
    assert_close_to_curve(curve, inner, piece.evaluate(inner))
    reversed_piece = curve.trim(b, a)
    assert reversed_piece.domain == (a, b)
    mirrored = [Fr(a) + Fr(b) - Fr(r) for r in inner]  # exactly where the reversed piece's parameters land
    assert_close_to_curve(curve, mirrored, reversed_piece.evaluate(inner))
    if degree < 25:
        elevated = curve.elevate()
        assert elevated.degree == degree + 1 and elevated.domain == curve.domain
        assert_close_to_curve(curve, ts, elevated.evaluate(ts))


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 7])
@pytest.mark.parametrize("clamped", [True, False])
@pytest.mark.parametrize("rational", [False, True])
def test_exact_operations_are_exact(degree: int, clamped: bool, rational: bool) -> None:
    rng = np.random.default_rng(degree + 10 * clamped + 100 * rational)
    curve = random_bspline(rng, degree, clamped, False, rational).to_exact()
    points, knots, weights = exact_parts(curve)
    start, end = curve.domain
    samples = [start, end, start + (end - start) * Fr(1, 3), start + (end - start) * Fr(5, 7)]

    def exact_value(t):
        return reference.bspline_value_and_scale(points, knots, degree, t, weights)[0]

    for t in samples:
        assert curve(t).tolist() == exact_value(t)
    refined = curve.insert_knot(Fr(1, 3) * (start + 2 * end) / 1, times=min(2, degree))
    for t in samples:
        assert refined(t).tolist() == exact_value(t)
    for k, piece in zip(curve.spans, curve.bezier_pieces(), strict=True):
        for s in (Fr(0), Fr(2, 5), Fr(1)):
            assert piece(s).tolist() == exact_value(knots[k] + (knots[k + 1] - knots[k]) * s)
    a, b = start + (end - start) * Fr(1, 5), start + (end - start) * Fr(4, 5)
    piece = curve.trim(a, b)
    for t in (a, (a + b) / 2, b):
        assert piece(t).tolist() == exact_value(t)
    elevated = curve.elevate()
    assert elevated.degree == degree + 1
    for t in samples:
        assert elevated(t).tolist() == exact_value(t)
    assert curve.reverse()(start + end - samples[2]).tolist() == exact_value(samples[2])


def test_extrapolation_only_when_asked() -> None:
    curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.raises(polarcad.InvalidParameterError, match=r"must lie in the domain \[0.0, 1.0\], got 1.5 .*extrapolate=True"):
        curve.trim(0.5, 1.5)
    with pytest.raises(polarcad.InvalidParameterError, match="must lie in the domain"):
        curve.evaluate([0.5, -0.1])
    extended = curve.trim(0.5, 1.5, extrapolate=True)
    last = curve.bezier_pieces()[-1]  # its polynomial, extended: t = 0.5 + 0.5 s
    np.testing.assert_allclose(extended(1.5), last(2.0), rtol=0, atol=8 * 2.0**-52 * 8)
    np.testing.assert_array_equal(curve(1.25, extrapolate=True), curve.evaluate([1.25], extrapolate=True)[0])


@pytest.mark.parametrize(
    ("points", "knots", "weights", "message"),
    [
        ([[0.0], [1.0]], [0, 0, 1], None, r"needs at least 4 knots \(degree >= 1\), got 3"),
        ([[0.0], [1.0]], [0, 0, 1, float("nan")], None, r"knots must be finite, got nan at index 3"),
        ([[0.0], [1.0], [2.0]], [0, 0, 0.7, 0.5, 1, 1], None, r"non-decreasing, got 0.5 after 0.7 at index 3"),
        ([[0.0]] * 5, [0, 0, 0.5, 0.5, 0.5, 1, 1], None, r"interior knot 0.5 has multiplicity 3, more than the degree 1"),
        ([[0.0]] * 2, [0, 0, 0, 1], None, r"the first knot 0.0 has multiplicity 3, more than degree \+ 1 = 2"),
        ([[0.0], [1.0]], [0, 0, 0, 0], None, r"multiplicity 4"),
        ([[0.0], [float("inf")]], [0, 0, 1, 1], None, r"control points must be finite, got inf"),
        ([[0.0], [1.0]], [0, 0, 1, 1], [1.0, -1.0], r"weights must be positive, got -1.0 at index 1"),
        ([[0.0], [1.0]], [0, 0, 1, 1], [1.0], r"needs 2 weights, got 1"),
        ([[0.0], [1.0]], [0, 0, 1, 1], [1.0, float("nan")], r"weights must be finite, got nan"),
        ([[Fr(0)], [Fr(1)]], [0.0, 0.0, 1.0, 1.0], None, r"mix Fractions and floats"),
        ([[0.0], [1.0]], [[0, 0, 1, 1]], None, r"knots must be a 1-d array"),
        ([[0.0], [1.0], [2.0]], [0, 1, 1, 1, 1, 2], None, r"interior knot 1.0 has multiplicity 4|domain"),
    ],
)
def test_bad_bsplines(points, knots, weights, message: str) -> None:
    with pytest.raises(polarcad.InvalidCurveError, match=message):
        BSplineCurve(points, knots, weights)


def test_bad_operations() -> None:
    curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.raises(polarcad.InvalidParameterError, match=r"multiplicity 3, more than 2 \(the degree\)"):
        curve.insert_knot(0.5, times=2)
    with pytest.raises(polarcad.InvalidParameterError, match=r"more than 3 \(the degree \+ 1 at the end knots\)"):
        curve.insert_knot(1.0)
    with pytest.raises(polarcad.InvalidParameterError, match="times must be a positive integer"):
        curve.insert_knot(0.2, times=0)
    with pytest.raises(polarcad.InvalidParameterError, match=r"non-empty interval \(a != b\)"):
        curve.trim(0.3, 0.3)
    with pytest.raises(polarcad.InvalidParameterError, match="must be a finite real number, got nan"):
        curve.trim(float("nan"), 0.3)
    with pytest.raises(polarcad.InvalidParameterError, match=r"span must be the knot index of a non-empty span, one of \[2, 3\]"):
        curve.blossom(1, 0.1, 0.2)
    with pytest.raises(polarcad.InvalidParameterError, match="takes exactly 2 arguments, got 1"):
        curve.blossom(2, 0.1)
    with pytest.raises(polarcad.InvalidParameterError, match="strictly increasing and strictly inside the domain"):
        curve.split(0.6, 0.4)


def test_attributes_and_value_semantics() -> None:
    curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1], weights=[1, 2, 2, 1])
    assert (curve.degree, curve.dim, curve.is_rational, curve.is_exact, curve.is_clamped) == (2, 2, True, False, True)
    assert curve.spans == (2, 3) and curve.domain == (0.0, 1.0)
    assert curve == BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1], weights=[1, 2, 2, 1])
    assert hash(curve) == hash(curve.to_exact().to_float())
    with pytest.raises(AttributeError, match="immutable"):
        curve.degree = 3  # type: ignore[misc]
    bezier = polarcad.BezierCurve([[0.0], [1.0], [4.0]])
    as_spline = BSplineCurve.from_bezier(bezier, (2.0, 3.0))
    assert as_spline(2.5).tolist() == bezier(0.5).tolist()
    assert as_spline.bezier_pieces() == (bezier,)


def test_split_joins_bitwise_and_clamped_ends_exact() -> None:
    rng = np.random.default_rng(4)
    for rational in (False, True):
        curve = random_bspline(rng, 3, True, False, rational)
        start, end = curve.domain
        ts = sorted(rng.uniform(start, end, 3).tolist())
        pieces = curve.split(*ts)
        for left, right in zip(pieces, pieces[1:], strict=False):
            assert left.points[-1].tobytes() == right.points[0].tobytes()
        bezier = curve.bezier_pieces()
        assert bezier[0].points[0].tobytes() == curve.points[0].tobytes()
        assert bezier[-1].points[-1].tobytes() == curve.points[-1].tobytes()


fractions = st.fractions(min_value=-6, max_value=6, max_denominator=8)


@st.composite
def exact_bsplines(draw) -> BSplineCurve:
    degree = draw(st.integers(1, 4))
    count = draw(st.integers(degree + 1, degree + 4))
    gaps = draw(st.lists(st.sampled_from([Fr(0), Fr(1, 4), Fr(1, 2), Fr(1)]), min_size=count + degree + 1, max_size=count + degree + 1))
    knots = [Fr(0)]
    for gap in gaps:
        knots.append(knots[-1] + gap)
    points = [[draw(fractions) for _ in range(2)] for _ in range(count)]
    rational = draw(st.booleans())
    weights = [draw(st.fractions(min_value=Fr(1, 2), max_value=3, max_denominator=4)) for _ in range(count)] if rational else None
    try:
        return BSplineCurve(points, knots, weights)
    except polarcad.InvalidCurveError:
        from hypothesis import assume

        assume(False)
        raise


@settings(max_examples=80)
@given(exact_bsplines(), st.data())
def test_inserting_a_knot_does_not_change_the_curve(curve: BSplineCurve, data: st.DataObject) -> None:
    start, end = curve.domain
    u = data.draw(st.fractions(min_value=start, max_value=end, max_denominator=16))
    try:
        refined = curve.insert_knot(u)
    except polarcad.InvalidParameterError:
        return  # multiplicity limit reached: refused, as documented
    for s in (Fr(0), Fr(1, 3), Fr(1, 2), Fr(1)):
        t = start + (end - start) * s
        assert refined(t).tolist() == curve(t).tolist()


@settings(max_examples=80)
@given(exact_bsplines())
def test_bezier_pieces_reassemble_the_curve(curve: BSplineCurve) -> None:
    for k, piece in zip(curve.spans, curve.bezier_pieces(), strict=True):
        left, right = curve.knots[k], curve.knots[k + 1]
        for s in (Fr(0), Fr(1, 4), Fr(1)):
            assert piece(s).tolist() == curve(left + (right - left) * s).tolist()


@settings(max_examples=80)
@given(exact_bsplines(), st.data())
def test_trim_of_a_trim_is_one_trim(curve: BSplineCurve, data: st.DataObject) -> None:
    start, end = curve.domain
    fractions = st.fractions(min_value=start, max_value=end, max_denominator=12)
    cuts = sorted(data.draw(st.lists(fractions, min_size=4, max_size=4, unique=True)))
    a, c, e, b = cuts
    assert curve.trim(a, b).trim(c, e) == curve.trim(c, e)


def test_segment_is_a_deprecated_alias_of_trim() -> None:
    curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    with pytest.warns(DeprecationWarning, match=r"^BSplineCurve\.segment is deprecated, use trim: "):
        piece = curve.segment(0.75, 0.25, extrapolate=False)
    assert piece == curve.trim(0.75, 0.25)
    with pytest.warns(DeprecationWarning, match="use trim"), pytest.raises(polarcad.InvalidParameterError, match=r"a != b"):
        curve.segment(0.3, 0.3)
