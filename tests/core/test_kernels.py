"""Kernel-level properties of polarcad.core.kernels (the arrays under the curve classes)."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import BezierCurve, BSplineCurve, InvalidCurveError
from polarcad.core import batch, kernels
from polarcad.core._checks import format_number
from polarcad.core.blossom import error_scale, segment_kernel
from polarcad.core.kernels.knots import check_knots


def quadratic_check_knots(knots: np.ndarray, count: int) -> None:
    """The knot check as it was before it was vectorised (list.count per distinct knot): the reference."""
    degree = knots.shape[0] - count - 1
    if degree < 1:
        raise InvalidCurveError(
            f"a B-spline with {count} control points needs at least {count + 2} knots (degree >= 1), got {knots.shape[0]}"
        )
    for index in range(1, knots.shape[0]):
        if knots[index] < knots[index - 1]:
            raise InvalidCurveError(
                f"knots must be non-decreasing, got {format_number(knots[index])} after {format_number(knots[index - 1])} at index {index}"
            )
    values = list(knots)
    first, last = values[0], values[-1]
    for value in sorted(set(values)):
        multiplicity = values.count(value)
        if value in (first, last):
            if multiplicity > degree + 1:
                which = "first" if value == first else "last"
                raise InvalidCurveError(
                    f"the {which} knot {format_number(value)} has multiplicity {multiplicity}, more than degree + 1 = {degree + 1}"
                )
        elif multiplicity > degree:
            raise InvalidCurveError(f"interior knot {format_number(value)} has multiplicity {multiplicity}, more than the degree {degree}")
    if not knots[degree] < knots[count]:
        raise InvalidCurveError(
            f"the domain [t_{degree}, t_{count}] = [{format_number(knots[degree])}, {format_number(knots[count])}] is empty"
        )


def verdict(check, knots: np.ndarray, count: int) -> str | None:
    try:
        check(knots, count)
    except InvalidCurveError as error:
        return str(error)
    return None


@settings(max_examples=300, deadline=None)
@given(
    st.lists(st.integers(0, 6), min_size=2, max_size=24),
    st.integers(1, 12),
    st.booleans(),
    st.booleans(),
)
def test_vectorised_knot_check_says_what_the_quadratic_one_said(values: list[int], count: int, exact: bool, sort: bool) -> None:
    """Random knot vectors (sorted or not, many repeats): the same verdict and the same message, float64 and Fractions."""
    if sort:
        values = sorted(values)
    knots = np.array([Fraction(v, 2) for v in values], dtype=object) if exact else np.array([v / 2 for v in values])
    assert verdict(check_knots, knots, count) == verdict(quadratic_check_knots, knots, count)


def test_knot_check_is_linear_for_long_vectors() -> None:
    """100 000 distinct knots (the quadratic check took minutes there); float64 and Fractions both pass quickly."""
    count = 100_000
    knots = np.concatenate([np.zeros(3), np.arange(1, count - 2, dtype=np.float64), np.full(3, float(count - 2))])
    check_knots(knots, count)
    exact = np.array([Fraction(int(k)) for k in knots[:20_000]] + [Fraction(20_000)] * 2, dtype=object)
    check_knots(exact, exact.shape[0] - 3)
    bad = knots.copy()
    bad[50_000:50_003] = bad[50_000]
    with pytest.raises(InvalidCurveError, match=r"^interior knot 49998.0 has multiplicity 3, more than the degree 2$"):
        check_knots(bad, count)


def test_knot_runs_and_span_lookup() -> None:
    knots = np.array([0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0])
    starts, lengths = kernels.knots.knot_runs(knots)
    assert starts.tolist() == [0, 3, 5] and lengths.tolist() == [3, 2, 3]
    spans, lefts = kernels.knots.span_table(knots, 2, 5)
    assert spans == (2, 4) and lefts.tolist() == [0.0, 0.5]
    assert [kernels.knots.span_index(spans, lefts, u) for u in (-1.0, 0.0, 0.49, 0.5, 1.0, 2.0)] == [2, 2, 2, 4, 4, 4]
    assert [kernels.knots.span_index(spans, lefts, u, "left") for u in (0.0, 0.5, 0.51)] == [2, 2, 4]
    assert kernels.knots.span_indices(spans, lefts, np.array([0.0, 0.5, 1.0])).tolist() == [2, 4, 4]


def test_old_import_paths_reexport_the_kernels() -> None:
    assert batch.segments is kernels.batch.segments and batch.evaluate is kernels.batch.evaluate
    assert segment_kernel is kernels.nli.segment_kernel and error_scale is kernels.nli.error_scale


def test_blossom_function_builds_no_curve(monkeypatch: pytest.MonkeyPatch) -> None:
    """polarcad.blossom checks its input and calls the kernel: no BezierCurve is made on the way."""

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("polarcad.blossom built a BezierCurve")

    monkeypatch.setattr(BezierCurve, "__init__", refuse)
    monkeypatch.setattr(BezierCurve, "_trusted", refuse)
    assert polarcad.blossom([[0.0], [1.0], [4.0]], [0.5, 0.5]).tolist() == [1.5]
    assert polarcad.blossom([[1, 0], [1, 1], [0, 1]], [1, 1], weights=[1, 1, 2]).tolist() == [0.0, 1.0]


@pytest.mark.parametrize("exact", [False, True])
def test_split_kernel_joins_are_shared(exact: bool) -> None:
    values = np.array([[0.0, 1.0], [2.0, -1.0], [3.0, 3.0], [5.0, 0.0]])
    if exact:
        values = np.vectorize(Fraction, otypes=[object])(values)
    pieces = kernels.nli.split_kernel(values, [0, Fraction(1, 3), Fraction(1, 2), 1])
    assert len(pieces) == 3
    for left, right in zip(pieces, pieces[1:], strict=False):
        assert left[-1].tolist() == right[0].tolist()
    assert pieces[0][0].tolist() == values[0].tolist() and pieces[-1][-1].tolist() == values[-1].tolist()


def test_one_base_for_value_semantics() -> None:
    """to_exact, to_float, ==, hash, repr and pickling come from one base class, for both curve kinds."""
    from polarcad.core.base import CurveBase

    for name in ("to_exact", "to_float", "__eq__", "__hash__", "__repr__", "__reduce__", "homogeneous_points"):
        assert name not in vars(BezierCurve) and name not in vars(BSplineCurve), name
        assert name in vars(CurveBase)
    spline = BSplineCurve([[0.0], [1.0], [3.0]], [0, 0, 0, 1, 1, 1], weights=[1.0, 0.5, 1.0])
    assert spline.to_exact().to_float() == spline and hash(spline.to_exact().to_float()) == hash(spline)
    assert repr(spline).endswith("knots=[0.0, 0.0, 0.0, 1.0, 1.0, 1.0], weights=[1.0, 0.5, 1.0])")


@settings(max_examples=200, deadline=None)
@given(
    value=st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300),
    degree=st.integers(1, 25),
    t=st.floats(-2.0, 3.0),
    a=st.floats(-2.0, 3.0),
)
def test_the_point_by_point_nli_keeps_a_constant_curve_its_point_bit_for_bit(value: float, degree: int, t: float, a: float) -> None:
    curve = BezierCurve([[value, -2 / 3, 0.1]] * (degree + 1))
    point = np.array([value, -2 / 3, 0.1])
    assert curve(t).tobytes() == point.tobytes()  # (1 - t) x + t x rounds: -2/3 came back as -0.6666666666666665
    assert curve.blossom(*([t, a] * degree)[:degree]).tobytes() == point.tobytes()
    if a != t:
        assert curve.segment(a, t).points.tobytes() == np.tile(point, (degree + 1, 1)).tobytes()
