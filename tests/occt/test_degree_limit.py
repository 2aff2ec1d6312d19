"""Degree above 25: refused without ``degree_tolerance``, exported as degree-25 pieces within a certified bound with it.

The check is OCCT's own ``Geom_BSplineCurve::Value`` against the exact curve
(Fractions) at dense parameters: |Value(t) - C(t)| <= bound + 8 d eps S, the
second term OCCT's float64 evaluation (S = max |P_i|).
"""

from __future__ import annotations

import sys
from fractions import Fraction

import numpy as np
import pytest

pytest.importorskip("OCP", reason="OCCT export: runs in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.core.reduce import Reduced, point_scale
from polarcad.occt.helpers import xyz
from tests.occt.test_edges import check_exact_edge

from OCP.BRep import BRep_Tool
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve

EPS = sys.float_info.epsilon


def worst_gap(geom, curve, samples: int = 41) -> float:
    """max |geom.Value(t) - curve(t)| over native parameters, the curve evaluated exactly."""
    exact = curve.to_exact()
    start, end = curve.domain if isinstance(curve, polarcad.BSplineCurve) else (0.0, 1.0)
    ts = np.linspace(start, end, samples)
    reference = exact.evaluate([Fraction(t) for t in ts])
    worst = 0.0
    for t, row in zip(ts, reference, strict=True):
        point = xyz(geom.Value(float(t)))[: curve.dim]
        worst = max(worst, float(np.sqrt(sum(float(Fraction(x) - y) ** 2 for x, y in zip(point, row, strict=True)))))
    return worst


def degree_30(kind: str) -> polarcad.BezierCurve | polarcad.BSplineCurve:
    rng = np.random.default_rng(30)
    if kind == "bezier":
        return polarcad.BezierCurve(rng.normal(size=(31, 3)))
    if kind == "rational":
        return polarcad.BezierCurve(rng.normal(size=(31, 3)), rng.uniform(0.5, 2.0, 31))
    if kind == "exact":
        return polarcad.BezierCurve([[Fraction(int(x), 7) for x in row] for row in rng.integers(-20, 20, size=(31, 2))])
    return polarcad.BSplineCurve(rng.normal(size=(32, 3)), [1.0] * 31 + [1.5] + [2.0] * 31)


@pytest.mark.parametrize("kind", ["bezier", "rational", "exact", "bspline"])
@pytest.mark.parametrize("tolerance", [1e-6, 1e-12])
def test_degree_30_exported_within_the_returned_bound(kind: str, tolerance: float) -> None:
    curve = degree_30(kind)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25.*degree_tolerance="):
        polarcad.to_occt(curve)
    made = polarcad.to_occt(curve, degree_tolerance=tolerance)
    assert isinstance(made, Reduced) and isinstance(made.value, Geom_BSplineCurve)
    assert made.value.Degree() == 25 and made.curve.degree == 25 and made.bound <= tolerance
    assert made.value.FirstParameter() == float(made.curve.domain[0]) and made.value.LastParameter() == float(made.curve.domain[1])
    assert worst_gap(made.value, curve) <= made.bound + 8 * curve.degree * EPS * point_scale(curve)


def test_the_edge_of_a_degree_30_curve() -> None:
    curve = degree_30("bezier")
    with pytest.raises(polarcad.DegreeLimitError, match="degree_tolerance"):
        polarcad.to_topods_edge(curve)
    made = polarcad.to_topods_edge(curve, degree_tolerance=1e-9)
    assert isinstance(made, Reduced) and made.bound <= 1e-9
    check_exact_edge(made.value)
    assert BRepCheck_Analyzer(made.value).IsValid()
    geom = BRep_Tool.Curve_s(made.value, 0.0, 0.0)
    assert isinstance(geom, Geom_BSplineCurve) and geom.Degree() == 25
    assert np.array(xyz(geom.Pole(1))).tobytes() == curve.points[0].tobytes()  # the ends are the curve's own, bit for bit
    assert np.array(xyz(geom.Pole(geom.NbPoles()))).tobytes() == curve.points[-1].tobytes()
    assert worst_gap(geom, curve) <= made.bound + 8 * curve.degree * EPS * point_scale(curve)


def test_the_option_on_a_low_degree_curve_changes_nothing_but_the_type() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(25).normal(size=(26, 3)))
    made = polarcad.to_occt(curve, degree_tolerance=1e-9)
    assert isinstance(made.value, Geom_BezierCurve) and made.bound == 0.0 and made.curve == curve
    assert polarcad.from_occt(made.value) == polarcad.from_occt(polarcad.to_occt(curve))
    edge = polarcad.to_topods_edge(curve, degree_tolerance=0.0)
    check_exact_edge(edge.value, curve)


@pytest.mark.parametrize("tolerance", [float("nan"), -1.0, float("inf")])
def test_a_bad_tolerance_is_refused(tolerance: float) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match="tolerance must be a finite real >= 0"):
        polarcad.to_occt(degree_30("bezier"), degree_tolerance=tolerance)
    with pytest.raises(polarcad.InvalidParameterError, match="tolerance must be a finite real >= 0"):
        polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]]), degree_tolerance=tolerance)


def test_not_a_curve_is_refused_with_the_option() -> None:
    with pytest.raises(polarcad.UnsupportedCurveError, match="must be a polarcad.BezierCurve or BSplineCurve, got str"):
        polarcad.to_occt("curve", degree_tolerance=1e-9)  # type: ignore[call-overload]
