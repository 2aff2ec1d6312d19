"""polarcad.core.compose.join (issue 11, H1): the joined curve is each input on its interval."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

from polarcad import BezierCurve, BSplineCurve, InvalidCurveError, InvalidParameterError
from polarcad.core.compose import join

EPS = 2.0**-52


def _exact_inputs() -> list:
    f = Fraction
    line = BezierCurve([[f(0), f(0)], [f(1), f(0)]])
    arc = BezierCurve([[f(1), f(0)], [f(2), f(0)], [f(2), f(1)]], weights=[f(1), f(1, 2), f(1)])
    spline = BSplineCurve([[f(2), f(1)], [f(2), f(3)], [f(4), f(3)], [f(5), f(1)], [f(6), f(2)]], [3, 3, 3, 3, 4, 5, 5, 5, 5])
    return [line, arc, spline]


def test_join_mixed_exact_is_each_curve_bit_for_bit() -> None:
    line, arc, spline = _exact_inputs()
    joined = join([line, arc, spline])
    assert joined.degree == 3 and joined.is_rational and joined.is_exact
    assert joined.domain == (0, 4)  # [0, 1], [1, 2], then the spline's span of length 2
    samples = [Fraction(k, 7) for k in range(8)]
    for t in samples:
        assert joined(t).tolist() == line(t).tolist()
        assert joined(1 + t).tolist() == arc(t).tolist()
        assert joined(2 + 2 * t).tolist() == spline(3 + 2 * t).tolist()
    knots = joined.knots.tolist()
    assert knots.count(1) == 3 and knots.count(2) == 3  # multiplicity d at the joins


def test_join_float_within_the_evaluation_bounds() -> None:
    line, arc, spline = (curve.to_float() for curve in _exact_inputs())
    joined = join([line, arc, spline])
    scale = max(np.abs(curve.points).max() for curve in (line, arc, spline))
    ts = np.linspace(0, 1, 17)  # dyadic-friendly: the shifted parameters are exact
    # both evaluations within 4 d eps S (S <= max |P| inside the domain, rational: (d + 1) for the projection),
    # plus the elevation's one rounding per control point and the weight scaling's
    bound = (2 * 4 * (3 + 1) + 2) * EPS * scale
    assert np.abs(joined.evaluate(ts) - line.evaluate(ts)).max() <= bound
    assert np.abs(joined.evaluate(1 + ts) - arc.evaluate(ts)).max() <= bound
    assert np.abs(joined.evaluate(2 + 2 * ts) - spline.evaluate(3 + 2 * ts)).max() <= bound


def test_join_breaks_and_a_single_curve() -> None:
    line, arc, _ = _exact_inputs()
    joined = join([line, arc], breaks=[Fraction(-1), Fraction(0), Fraction(5)])
    assert joined.domain == (-1, 5)
    assert joined(Fraction(5, 2)).tolist() == arc(Fraction(1, 2)).tolist()
    single = join([line])
    assert single.degree == 1 and single.knots.tolist() == [0, 0, 1, 1]
    with pytest.raises(InvalidParameterError, match="3 strictly increasing"):
        join([line, arc], breaks=[0, 1])


def test_join_weights_are_rescaled_to_agree() -> None:
    f = Fraction
    left = BezierCurve([[f(0)], [f(1)]], weights=[f(1), f(3)])
    right = BezierCurve([[f(1)], [f(2)]], weights=[f(2), f(5)])
    joined = join([left, right])
    assert joined.weights.tolist() == [1, 3, f(15, 2)]
    assert joined(f(3, 2)).tolist() == right(f(1, 2)).tolist()


def test_join_checks_each_join() -> None:
    a = BezierCurve([[0.0, 0.0], [1.0, 0.0]])
    b = BezierCurve([[1.0 + 2**-52, 0.0], [2.0, 0.0]])
    with pytest.raises(InvalidCurveError, match="curves 1 and 2 do not join: curve 1 ends at \\[1.0, 0.0\\]"):
        join([a, b])
    joined = join([a, b], tolerance=2)  # 2 eps S with S = 2
    assert joined.points[1].tolist() == [1.0, 0.0]
    with pytest.raises(InvalidCurveError, match="distance 4.440892098500626e-16; expected a distance <= 2.22"):
        join([a, BezierCurve([[1.0 + 2**-51, 0.0], [2.0, 0.0]])], tolerance=0.5)
    with pytest.raises(InvalidCurveError, match="at least one curve"):
        join([])
    with pytest.raises(InvalidCurveError, match="one arithmetic"):
        join([a, a.to_exact()])
    with pytest.raises(InvalidCurveError, match="got list"):
        join([a, [[1.0, 0.0]]])  # type: ignore[list-item]
