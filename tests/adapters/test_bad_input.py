"""Bad input at the adapters (issue 14: R18, with R02 and R04 through them), in each stack's environment.

Every adapter input -- ``BezierSegment`` / ``Workplane.bezier_segment``'s points, weights and piece, ``to_edge``'s
curve, ``trim``'s positions and flags, ``from_edge`` / ``edge_curve`` / ``bezier_edges``' edge and flags -- is
checked before the framework's ``Vector`` or OCCT sees it: None, strings, 4-d points (OCCT curves are 3-d: refused,
never cut to 3-d), NaN, wrong types give a :class:`polarcad.PolarcadError` naming what came. The Hypothesis test
draws a few derandomized values in ``make test`` and ``$POLARCAD_FUZZ_EXAMPLES`` random ones in ``make fuzz``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from decimal import Decimal
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import polarcad
from polarcad import InvalidCurveError, InvalidParameterError, NumericalOverflowError, PolarcadError
from tests.adapters.stacks import StackUnderTest
from tests.hypothesis_settings import fuzz_settings

BAD_VALUES: list[Any] = [
    None, "abc", b"xy", "", 1j, Decimal("NaN"), math.nan, math.inf, -math.inf, True, {1: 2}, {1.0, 2.0}, object(),
    np.datetime64("2020-01-01"), [], (), [[]], [None], ["1", "2"], 10**400,
]  # fmt: skip
"""Values that are neither a number nor a point (or not a finite one)."""

BAD_POINTS: list[Any] = [
    (0.0, 0.0, 0.0, 0.0), [1.0, 2.0, 3.0, 4.0, 5.0], (1.0,), (), (math.nan, 0.0), (0.0, math.inf, 0.0), ("0", "1"),
    (None, 1.0), (1.0, 1j), np.array([1.0, 2.0, 3.0, 4.0]), ((0.0, 1.0),), (True, 0.0), (10**400, 0.0),
]  # fmt: skip
"""Points that are not 2 or 3 finite real coordinates (4-d ones among them: never cut to 3-d)."""


def _segment(stack: StackUnderTest) -> Callable[..., Any]:
    """The stack's own idiom for a piece of a Bezier curve, as a function of (points, **options) giving the edge."""
    if stack.name == "build123d":
        import build123d as bd

        def build123d_segment(points: Any, **options: Any) -> Any:
            with bd.BuildLine() as line:
                stack.module.BezierSegment(points, **options)
            return line.line.edges()[0]

        return build123d_segment
    import cadquery as cq

    return lambda points, **options: cq.Workplane().bezier_segment(points, **options).val()


def _refused(call: Callable[[], Any], *names: str) -> PolarcadError:
    """The PolarcadError ``call`` raises (anything else, or no error, fails); ``names`` must be in its message."""
    with pytest.raises(PolarcadError) as caught:
        call()
    for name in names:
        assert name in str(caught.value), (name, str(caught.value))
    return caught.value


@pytest.mark.parametrize("bad", BAD_VALUES + BAD_POINTS, ids=repr)
def test_r18_bezier_segment_points_are_checked(stack: StackUnderTest, bad: Any) -> None:
    """R18: BezierSegment / bezier_segment handed raw points to Vector (TypeError, 4-d cut to 3-d); now refused."""
    segment = _segment(stack)
    _refused(lambda: segment(bad))
    nested = isinstance(bad, tuple) and len(bad) == 1 and isinstance(bad[0], tuple)
    if not (nested and stack.name == "build123d"):  # build123d's points may come in nested sequences, flattened
        _refused(lambda: segment([(0.0, 0.0), bad]))
    if bad is not None:  # no weights: a polynomial curve
        _refused(lambda: segment([(0.0, 0.0), (1.0, 1.0)], weights=bad))
    _refused(lambda: segment([(0.0, 0.0), (1.0, 1.0)], start=bad))


def test_r18_four_dimensional_points_are_refused_not_cut(stack: StackUnderTest) -> None:
    """R18: the measured case: 4-d points were accepted, their 4th coordinate dropped silently."""
    error = _refused(lambda: _segment(stack)([(0.0, 0.0, 0.0, 0.0), (1.0, 1.0, 1.0, 1.0)]), "(0.0, 0.0, 0.0, 0.0)")
    assert isinstance(error, InvalidCurveError)
    error = _refused(lambda: stack.module.to_edge(polarcad.BezierCurve([[0, 0, 0, 0], [1, 1, 1, 1]])), "dim 4")
    assert isinstance(error, InvalidCurveError)


@pytest.mark.parametrize("bad", BAD_VALUES + BAD_POINTS, ids=repr)
def test_r18_trim_positions_are_checked(stack: StackUnderTest, bad: Any) -> None:
    """R18: trim's positions, as numbers or as points (by='point'), are refused naming which one came wrong."""
    line = stack.bezier([(0.0, 0.0), (10.0, 0.0)])
    _refused(lambda: stack.module.trim(line, bad, 0.5), "start")
    _refused(lambda: stack.module.trim(line, (2.0, 0.0, 0.0), bad, by="point"), "end")


@pytest.mark.parametrize("bad", [None, "yes", 1, 0.0, "False", [True]], ids=repr)
def test_r18_flags_are_bools(stack: StackUnderTest, bad: Any) -> None:
    """R18: extrapolate, keep_kind and oriented took anything (a string 'False' meant True); now True or False only."""
    edge = stack.bezier([(0.0, 0.0), (1.0, 2.0), (2.0, 0.0)])
    _refused(lambda: stack.module.trim(edge, 0.25, 0.5, extrapolate=bad), "extrapolate")
    _refused(lambda: stack.module.trim(edge, 0.25, 0.5, keep_kind=bad), "keep_kind")
    for function in (stack.module.from_edge, stack.module.edge_curve, stack.module.bezier_edges):
        _refused(lambda function=function: function(edge, oriented=bad), "oriented")


@pytest.mark.parametrize("bad", [None, "edge", 3, [1, 2], polarcad.BezierCurve([[0.0], [1.0]])], ids=repr)
def test_r18_edges_are_the_stacks_edges(stack: StackUnderTest, bad: Any) -> None:
    """R18: anything but the stack's Edge is refused by every function taking one, naming the class expected."""
    for call in (
        lambda: stack.module.from_edge(bad), lambda: stack.module.edge_curve(bad),
        lambda: stack.module.bezier_edges(bad), lambda: stack.module.trim(bad, 0.25, 0.5),
    ):  # fmt: skip
        _refused(call, stack.edge_name)
    if not isinstance(bad, polarcad.BezierCurve):
        _refused(lambda: stack.module.to_edge(bad), "polarcad.BezierCurve")


_COORDINATES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**400), 10**400), st.sampled_from(BAD_VALUES)
)


_SETTINGS = fuzz_settings(default=40)


@settings(_SETTINGS, suppress_health_check=[*_SETTINGS.suppress_health_check, HealthCheck.function_scoped_fixture])
@given(st.lists(st.lists(_COORDINATES, min_size=1, max_size=5), min_size=0, max_size=4), st.booleans())
def test_r18_any_points_give_an_edge_or_a_polarcad_error(stack: StackUnderTest, points: list[list[Any]], weighted: bool) -> None:
    """R18: whatever the points, the stack's segment gives a valid edge with 3-d points as given or a PolarcadError."""
    weights = [1.0] * len(points) if weighted else None
    try:
        edge = _segment(stack)(points, weights=weights)
    except PolarcadError:
        return
    assert all(len(point) in (2, 3) for point in points)
    assert stack.is_valid(edge)
    start = stack.start(edge)
    assert all(math.isfinite(value) for value in start)


def test_r02_r04_extreme_weights_and_poles_through_the_adapters(stack: StackUnderTest) -> None:
    """R02, R04: subnormal or huge weights, 1e308 poles reached OCCT through the adapters; refused naming the limit."""
    segment = _segment(stack)
    for weights in ([1.0, 1e-320, 1.0], [1.0, 1e308, 1.0], [1.0, 1e13, 1.0]):
        _refused(lambda weights=weights: segment([(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], weights=weights), "ratio")
    error = _refused(lambda: stack.module.to_edge(polarcad.BezierCurve([[0.0, 0.0], [1e308, 1.0]])), "MAX_COORDINATE")
    assert isinstance(error, NumericalOverflowError)
    same = segment([(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)], weights=[1e-300, 2e-300, 1e-300])  # ratio 2: the same curve
    assert stack.is_valid(same) and stack.start(same) == (0.0, 0.0, 0.0)


def test_r18_trim_point_positions_four_d_refused(stack: StackUnderTest) -> None:
    """R18: a 4-d point for trim's start is refused naming its coordinates count, never cut to 3-d."""
    line = stack.bezier([(0.0, 0.0), (10.0, 0.0)])
    error = _refused(lambda: stack.module.trim(line, (2.0, 0.0, 0.0, 0.0), (5.0, 0.0, 0.0), by="point"), "got 4")
    assert isinstance(error, InvalidParameterError)
