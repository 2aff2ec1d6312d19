"""The adapters' ``to_edge(curve, degree_tolerance=...)``: degree 30 as a degree-25 edge within the returned bound.

Runs once per stack (the ``stack`` fixture; the absent stack skips). OCCT's
``Geom_BSplineCurve::Value`` on the edge's curve is compared with the exact curve
(Fractions): |Value(t) - C(t)| <= bound + 8 d eps S (OCCT's own float64 evaluation).
"""

from __future__ import annotations

import inspect
import sys

import numpy as np
import pytest

pytest.importorskip("OCP", reason="no CAD stack here: the adapters' shared tests run in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.core.reduce import Reduced, point_scale
from polarcad.occt.helpers import xyz
from tests.adapters.stacks import StackUnderTest
from tests.occt.test_degree_limit import worst_gap

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BSplineCurve
from OCP.TopExp import TopExp

EPS = sys.float_info.epsilon


@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
def test_degree_30_edge_within_the_returned_bound(stack: StackUnderTest, rational: bool) -> None:
    rng = np.random.default_rng(31)
    curve = polarcad.BezierCurve(rng.normal(size=(31, 3)), rng.uniform(0.5, 2.0, 31) if rational else None)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25.*degree_tolerance="):
        stack.module.to_edge(curve)
    made = stack.module.to_edge(curve, degree_tolerance=1e-10)
    assert isinstance(made, Reduced) and isinstance(made.value, stack.Edge) and stack.is_valid(made.value)
    assert made.bound <= 1e-10 and made.curve.degree == 25
    geom = BRep_Tool.Curve_s(made.value.wrapped, 0.0, 0.0)
    assert isinstance(geom, Geom_BSplineCurve) and geom.Degree() == 25
    assert worst_gap(geom, curve) <= made.bound + 8 * curve.degree * EPS * point_scale(curve)
    assert np.array(xyz(BRep_Tool.Pnt_s(TopExp.FirstVertex_s(made.value.wrapped)))).tobytes() == curve.points[0].tobytes()
    assert np.array(xyz(BRep_Tool.Pnt_s(TopExp.LastVertex_s(made.value.wrapped)))).tobytes() == curve.points[-1].tobytes()


def test_the_option_on_a_low_degree_curve(stack: StackUnderTest) -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [2.0, 0.0, 0.0]])
    made = stack.module.to_edge(curve, degree_tolerance=0.0)
    assert made.bound == 0.0 and made.curve == curve and stack.kind(made.value) == "BEZIER"
    assert stack.module.from_edge(made.value) == curve


def test_the_option_is_keyword_only_and_documented(stack: StackUnderTest) -> None:
    parameter = inspect.signature(stack.module.to_edge).parameters["degree_tolerance"]
    assert parameter.kind is inspect.Parameter.KEYWORD_ONLY and parameter.default is None
    assert "degree_tolerance : float, optional" in stack.module.to_edge.__doc__
    with pytest.raises(TypeError):
        stack.module.to_edge(polarcad.BezierCurve([[0.0], [1.0]]), 1e-9)
