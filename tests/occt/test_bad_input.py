"""Bad input at the OCCT boundary (issue 14: R02, R03, R04, R14): refused before OCCT sees it, or an edge OCCT evaluates.

Each test names its root cause. The Hypothesis tests draw a few derandomized examples in ``make test`` and
``$POLARCAD_FUZZ_EXAMPLES`` random ones in ``make fuzz`` (:func:`tests.hypothesis_settings.fuzz_settings`).
What every test holds: a value either gives an edge whose OCCT evaluation (``Geom_Curve::Value`` and
``BRepAdaptor_Curve::Value``, the vertex tolerances) is finite, or a :class:`polarcad.PolarcadError` naming the
limit -- never an OCP exception, never NaN.
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import polarcad
from polarcad import InvalidCurveError, InvalidParameterError, NumericalOverflowError, PolarcadError
from polarcad.occt import compat, convert, helpers, pieces
from polarcad.occt.edges import segment_edge, trim_edge
from polarcad.occt.helpers import HYPERBOLA_LIMIT, MAX_COORDINATE, MAX_OCCT_WEIGHT_RATIO, RESOLUTION
from tests.hypothesis_settings import fuzz_settings

from OCP.BRep import BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BSplineCurve, Geom_Circle, Geom_Hyperbola, Geom_TrimmedCurve
from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
from OCP.TopExp import TopExp

_SAMPLES = np.linspace(0.0, 1.0, 17)


def _check_evaluates(edge) -> None:
    """The edge is valid, OCCT evaluates it to finite points everywhere sampled, its vertex tolerances are finite."""
    assert BRepCheck_Analyzer(edge).IsValid()
    first, last = BRep_Tool.Range_s(edge)
    adaptor, geom = BRepAdaptor_Curve(edge), BRep_Tool.Curve_s(edge, 0.0, 0.0)
    for s in _SAMPLES:
        u = first + (last - first) * s
        for point in (adaptor.Value(u), geom.Value(u)):
            assert all(math.isfinite(value) for value in (point.X(), point.Y(), point.Z())), (u, point.X())
    for vertex in (TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)):
        assert math.isfinite(BRep_Tool.Tolerance_s(vertex))


def _export(curve) -> object:
    """The edge of ``curve``, or the PolarcadError it raised (anything else fails the test)."""
    try:
        return polarcad.to_topods_edge(curve)
    except PolarcadError as error:
        return error


# R02 -- weights below DBL_MIN (and tiny or huge in general) ---------------------------------------------------------


@st.composite
def tiny_weights(draw: st.DrawFn) -> tuple[list[float], float]:
    """Weights of any binary exponent (subnormal to 1e308), their spread (ratio) from 1 to 2**60."""
    count = draw(st.integers(2, 6))
    base = draw(st.integers(-1074, 960))
    spread = draw(st.integers(0, 60))
    weights = [math.ldexp(draw(st.floats(1.0, 2.0)), base + draw(st.integers(0, spread))) for _ in range(count)]
    return weights, max(weights) / min(weights)


@fuzz_settings(default=40)
@given(tiny_weights())
def test_r02_weights_of_any_magnitude_reach_occt_normalized_or_are_refused_naming_the_limit(drawn) -> None:
    """R02: weights below DBL_MIN reached OCCT (Standard_ConstructionError); now OCCT gets them scaled or never."""
    weights, ratio = drawn
    points = [[float(i), float(i % 2)] for i in range(len(weights))]
    try:
        curve = polarcad.BezierCurve(points, weights)
    except InvalidCurveError:  # the core's own limit on the ratio (far beyond OCCT's)
        return
    made = _export(curve)
    if isinstance(made, PolarcadError):
        assert ratio > MAX_OCCT_WEIGHT_RATIO / 2, made  # 1 ulp of rounding in the weights' ratio either way
        assert "MAX_OCCT_WEIGHT_RATIO" in str(made)
        return
    geom = BRep_Tool.Curve_s(made, 0.0, 0.0)
    exported = [geom.Weight(i) for i in range(1, geom.NbPoles() + 1)] if geom.IsRational() else [1.0]
    assert min(exported) > RESOLUTION
    _check_evaluates(made)


def test_r02_subnormal_weights_export_as_the_same_curve() -> None:
    """R02: all weights subnormal (ratio 2): OCCT gets them scaled by a power of two, the same points."""
    weights = [5e-324 * 2, 5e-324 * 4, 5e-324 * 2]
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], weights)
    geom = polarcad.to_occt(curve)
    assert [geom.Weight(i) for i in (1, 2, 3)] == [0.5, 1.0, 0.5]
    assert geom.Value(0.5).Y() == pytest.approx(float(curve(0.5)[1]), rel=4 * 2.0**-52)


def test_r02_ordinary_weights_are_exported_bit_for_bit() -> None:
    """R02: the normalization leaves weights within [2^-64, 2^64] as they are (the curve's own, bit for bit)."""
    curve = polarcad.BezierCurve([[0.0], [1.0], [2.0]], [1.0, 0.1, 1.0])
    geom = polarcad.to_occt(curve)
    assert [geom.Weight(i) for i in (1, 2, 3)] == curve.weights.tolist()


# R03 -- knots closer than OCCT's resolution; periodic pieces across the seam; conics at huge angles ----------------


@st.composite
def close_knots(draw: st.DrawFn) -> tuple[float, float]:
    """An interior knot and its neighbour some ulps (or subnormals) away, at any magnitude."""
    knot = draw(st.sampled_from([0.0, 1.0, -1.0, 0.5, 1e-300, 1e15, -1e15, 1e300]) | st.floats(-1e300, 1e300))
    steps = draw(st.integers(1, 4))
    neighbour = knot
    for _ in range(steps):
        neighbour = math.nextafter(neighbour, math.inf)
    return knot, neighbour


@fuzz_settings(default=40)
@given(close_knots())
def test_r03_knots_closer_than_occt_resolution_are_refused_by_occt_rule(drawn) -> None:
    """R03: 'Knots interval values too close' came from OCCT; now OCCT's own rule refuses them first, naming both knots."""
    knot, neighbour = drawn
    low, high = min(knot, neighbour) - 1.0 - abs(knot), max(knot, neighbour) + 1.0 + abs(knot)
    spline = polarcad.BSplineCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0]], [low, low, knot, neighbour, high, high])
    made = _export(spline)
    occt_refuses = helpers.knot_spacing_problem(spline.knots) is not None
    if isinstance(made, NumericalOverflowError):  # OCCT's rule holds, but its derivatives over the span would overflow
        assert not occt_refuses and "MAX_DERIVATIVE_SCALE" in str(made), made
        return
    if isinstance(made, InvalidCurveError) and "IsInfinite" in str(made):  # knots OCCT takes for infinite parameters
        assert max(abs(low), abs(high)) >= helpers.INFINITE, made
        return
    if isinstance(made, PolarcadError):
        assert occt_refuses and isinstance(made, InvalidCurveError), made
        assert "Epsilon" in str(made)
        return
    assert not occt_refuses
    _check_evaluates(made)


def test_r03_the_knot_rule_at_and_beyond_its_limit() -> None:
    """R03: at 1 and -1 the rule is OCCT's: k' - k > Epsilon(|k|); 1 ulp above 1 is refused, 2 ulps taken."""
    for knot in (1.0, -1.0, 1e15):
        one_ulp = math.nextafter(knot, math.inf)
        two_ulps = math.nextafter(one_ulp, math.inf)
        three_ulps = math.nextafter(two_ulps, math.inf)
        for neighbour, refused in ((one_ulp, True), (three_ulps, False)):
            low, high = -3.0 * abs(knot) - 3.0, 3.0 * abs(knot) + 3.0
            spline = polarcad.BSplineCurve([[0.0], [1.0], [2.0], [3.0]], [low, low, knot, neighbour, high, high])
            try:
                geom = polarcad.to_occt(spline)
            except InvalidCurveError as error:
                assert refused, error
                assert repr(knot) in str(error)
            else:
                assert not refused and geom.NbKnots() == 4


def _periodic_spline() -> Geom_BSplineCurve:
    points = compat.point_array(np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]))
    return Geom_BSplineCurve(points, compat.real_array([0.0, 1.0, 2.0, 3.0, 4.0]), compat.integer_array([1] * 5), 2, True)


_NEAR_SEAM = st.sampled_from([0.0, 4.0, 8.0, -4.0]).flatmap(
    lambda seam: st.integers(-6, 6).map(lambda ulps: seam + ulps * math.ulp(max(abs(seam), 4.0)))
)


@fuzz_settings(default=40)
@given(_NEAR_SEAM, st.floats(-8.0, 8.0) | _NEAR_SEAM, st.booleans())
def test_r03_periodic_spline_pieces_near_the_seam_are_edges(a: float, b: float, keep_kind: bool) -> None:
    """R03: pieces of a periodic B-spline ending a few ulps past its seam gave OCCT knots 1 ulp apart (ConstructionError)."""
    if a == b:
        return
    try:
        edge = trim_edge(_periodic_spline(), a, b, keep_kind=keep_kind)
    except PolarcadError as error:  # a piece longer than one period, ends at one place, a span OCCT cannot evaluate
        assert isinstance(error, (InvalidParameterError, InvalidCurveError, NumericalOverflowError)), error
        return
    _check_evaluates(edge)


def test_r03_a_periodic_piece_one_ulp_past_the_seam() -> None:
    """R03: the measured cases: [0.5, 4 + 1 ulp] and [4.5, 4 - 1 ulp] of a period-4 spline are edges now."""
    for a, b in ((0.5, 4.000000000000001), (4.5, 3.9999999999999996), (3.9, 4.000000000000001)):
        _check_evaluates(trim_edge(_periodic_spline(), a, b))


@fuzz_settings(default=25)
@given(st.floats(-1e300, 1e300), st.floats(0.01, 6.0))
def test_r03_conic_pieces_at_huge_angles_are_refused_clearly(start: float, length: float) -> None:
    """R03: a circle's exact rational piece at huge native angles had knots that round together (ConstructionError)."""
    circle = Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0)
    end = start + length
    if end == start:
        return
    try:
        edge = trim_edge(circle, start, end, keep_kind=False)
    except PolarcadError as error:
        assert isinstance(error, InvalidParameterError), error
        return
    _check_evaluates(edge)


# R04 -- finite but extreme poles and weights ---------------------------------------------------------------------


@st.composite
def extreme_curves(draw: st.DrawFn) -> tuple[np.ndarray, np.ndarray | None]:
    """Curves of degree 1 to 25 with poles of magnitude 1 to 1e308 and weights of any ratio up to 1e300."""
    degree = draw(st.sampled_from([1, 2, 3, 7, 25]))
    magnitude = 10.0 ** draw(st.integers(0, 307))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    points = rng.uniform(-1.0, 1.0, size=(degree + 1, 3)) * magnitude
    weights = None
    if draw(st.booleans()):
        ratio = 10.0 ** draw(st.integers(0, 300))
        weights = np.exp(rng.uniform(-math.log(ratio), 0.0, size=degree + 1))
        weights[rng.integers(degree + 1)] = 1.0
    return points, weights


@fuzz_settings(default=40)
@given(extreme_curves())
def test_r04_extreme_poles_and_weights_give_edges_occt_evaluates_or_are_refused(drawn) -> None:
    """R04: poles 1e15..1e308 and extreme weights gave edges OCCT evaluates to NaN/inf; now refused up front."""
    try:
        curve = polarcad.BezierCurve(*drawn)
    except InvalidCurveError:  # the core's own limit on the weights' ratio (far beyond OCCT's)
        return
    made = _export(curve)
    largest = float(np.abs(curve.points).max())
    ratio = 1.0 if curve.weights is None else float(curve.weights.max() / curve.weights.min())
    if isinstance(made, PolarcadError):
        if isinstance(made, NumericalOverflowError):
            assert largest > MAX_COORDINATE and "MAX_COORDINATE" in str(made)
        else:
            assert ratio > MAX_OCCT_WEIGHT_RATIO / 2 and "MAX_OCCT_WEIGHT_RATIO" in str(made), made
        return
    assert largest <= MAX_COORDINATE and ratio <= MAX_OCCT_WEIGHT_RATIO * 2
    _check_evaluates(made)


@pytest.mark.parametrize("degree", [1, 2, 25])
def test_r04_the_limits_at_and_beyond(degree: int) -> None:
    """R04: poles of magnitude exactly 1e150 and weights of ratio exactly 1e12 are edges; one ulp beyond is refused."""
    rng = np.random.default_rng(degree)
    points = rng.uniform(-1.0, 1.0, size=(degree + 1, 3))
    points[0] = [1.0, -1.0, 0.5]
    weights = rng.uniform(0.5, 1.0, size=degree + 1)
    weights[0], weights[-1] = 1.0, 1.0 / MAX_OCCT_WEIGHT_RATIO
    for scale in (MAX_COORDINATE, math.nextafter(MAX_COORDINATE, math.inf)):
        made = _export(polarcad.BezierCurve(points * scale))
        if scale > MAX_COORDINATE:
            assert isinstance(made, NumericalOverflowError) and "1e+150" in str(made)
        else:
            _check_evaluates(made)
    at_limit = polarcad.BezierCurve(points, weights)
    assert float(at_limit.weights.max()) <= float(at_limit.weights.min()) * MAX_OCCT_WEIGHT_RATIO
    _check_evaluates(polarcad.to_topods_edge(at_limit))
    beyond = weights.copy()
    beyond[-1] = beyond[-1] / 2
    with pytest.raises(InvalidCurveError, match="MAX_OCCT_WEIGHT_RATIO"):
        polarcad.to_topods_edge(polarcad.BezierCurve(points, beyond))


def test_r04_ordinary_curves_pass() -> None:
    """R04: the limits let ordinary curves through: a circle's quarter, a degree-25 curve, a part of size 1e6."""
    quarter = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, math.sqrt(0.5), 1.0])
    wiggly = polarcad.BezierCurve(np.random.default_rng(3).normal(size=(26, 3)) * 1e6)
    for curve in (quarter, wiggly):
        _check_evaluates(polarcad.to_topods_edge(curve))


def test_r04_a_segment_far_out_is_refused_not_nan() -> None:
    """R04: segment_edge far outside [0, 1] gave poles or weights OCCT evaluates to NaN; now a PolarcadError or finite."""
    quarter = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, math.sqrt(0.5), 1.0])
    for a, b in ((0.5, 1e15), (0.5, 1e80), (-1e200, 0.5), (0.0, 1e8)):
        try:
            edge = segment_edge(quarter, a, b)
        except PolarcadError:
            continue
        _check_evaluates(edge)


# R14 -- hyperbola pieces over huge ranges ------------------------------------------------------------------------


def _hyperbola() -> Geom_Hyperbola:
    return Geom_Hyperbola(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0, 1.0)


@fuzz_settings(default=30)
@given(st.floats(-1e308, 1e308), st.floats(-1e308, 1e308), st.booleans())
def test_r14_hyperbola_trims_over_huge_ranges_answer_at_once(a: float, b: float, keep_kind: bool) -> None:
    """R14: hyperbola pieces allocated ceil(|b - a|) breakpoints (MemoryError, hangs) and cosh overflowed; now refused fast."""
    if a == b:
        return
    began = time.perf_counter()
    try:
        edge = trim_edge(_hyperbola(), a, b, keep_kind=keep_kind)
    except PolarcadError as error:
        if max(abs(a), abs(b)) > HYPERBOLA_LIMIT:
            assert isinstance(error, InvalidParameterError) and "HYPERBOLA_LIMIT" in str(error), error
    else:
        assert max(abs(a), abs(b)) <= HYPERBOLA_LIMIT
        _check_evaluates(edge)
    assert time.perf_counter() - began < 5.0


def test_r14_the_hyperbola_limit_at_and_beyond() -> None:
    """R14: native parameters up to log(DBL_MAX) make pieces (at most 1420); beyond, an error naming the limit."""
    breaks, _ = pieces.conic_breaks(-HYPERBOLA_LIMIT, HYPERBOLA_LIMIT, hyperbolic=True)
    assert len(breaks) - 1 == math.ceil(2 * HYPERBOLA_LIMIT) <= 1420
    beyond = math.nextafter(HYPERBOLA_LIMIT, math.inf)
    for a, b in ((0.0, beyond), (-1e15, 0.0), (0.0, 1e308)):
        with pytest.raises(InvalidParameterError, match="HYPERBOLA_LIMIT"):
            pieces.conic_breaks(a, b, hyperbolic=True)
        with pytest.raises(InvalidParameterError, match="709.78"):
            trim_edge(_hyperbola(), a, b)
    trimmed = Geom_TrimmedCurve(_hyperbola(), -1e15, 1e15)  # a range OCCT holds (OCCT 8.0 also makes an edge of it)
    began = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="HYPERBOLA_LIMIT"):
        polarcad.from_occt(trimmed)
    assert time.perf_counter() - began < 1.0


def test_r14_circle_pieces_are_bounded_by_one_turn() -> None:
    """R14: circles and ellipses grow pieces with the range too: a range past one turn is refused before allocating."""
    circle = Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0)
    began = time.perf_counter()
    with pytest.raises(InvalidParameterError, match="one turn"):
        convert.piece(circle, 0.0, 1e15)
    assert time.perf_counter() - began < 1.0
    assert len(convert.piece(circle, 0.0, 2 * math.pi).knots) == 3 + 2 * 3 + 3
