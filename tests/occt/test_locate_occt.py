"""closest_point and bounding_box against OCCT on the same curves (GeomAPI_ProjectPointOnCurve, BndLib_Add3dCurve).

polarcad's distance is never larger than OCCT's (plus polarcad's bound; OCCT's projector
reports perpendicular feet only, polarcad also the ends), OCCT evaluates polarcad's parameter
to polarcad's distance, and OCCT's optimal box holds polarcad's tight box.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad

from OCP.Bnd import Bnd_Box
from OCP.BndLib import BndLib_Add3dCurve
from OCP.GeomAdaptor import GeomAdaptor_Curve
from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
from OCP.gp import gp_Pnt

R2 = 2.0**-0.5


def _curves() -> list[polarcad.BezierCurve | polarcad.BSplineCurve]:
    rng = np.random.default_rng(17)
    interior = np.sort(rng.uniform(0.0, 1.0, 19))
    knots = np.concatenate([[0.0] * 4, interior, [1.0] * 4])
    square = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
    return [
        polarcad.BezierCurve(rng.normal(size=(6, 3))),
        polarcad.BezierCurve(rng.normal(size=(4, 3)), rng.uniform(0.5, 2.0, 4)),
        polarcad.BSplineCurve(rng.normal(size=(len(knots) - 4, 3)), knots),
        polarcad.BSplineCurve(
            [[x, y, 0.0] for x, y in square], [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], weights=[1, R2, 1, R2, 1, R2, 1, R2, 1]
        ),
    ]


@pytest.mark.parametrize("index", range(4))
def test_closest_distance_never_beaten_by_occt(index: int) -> None:
    curve = _curves()[index]
    geom = polarcad.to_occt(curve)
    rng = np.random.default_rng(index)
    targets = rng.normal(size=(100, 3)) * 1.5
    ts, distances = curve.closest_points(targets)
    for target, t, distance in zip(targets, ts, distances, strict=True):
        projector = GeomAPI_ProjectPointOnCurve(gp_Pnt(*map(float, target)), geom)
        if projector.NbPoints() > 0:
            assert distance <= projector.LowerDistance() + curve.distance_bound(target)
        # OCCT's own value at t: its evaluation error is of the same eps * S kind, so twice polarcad's bound holds both
        point = geom.Value(float(t))
        assert abs(point.Distance(gp_Pnt(*map(float, target))) - distance) <= 2 * curve.distance_bound(target)


@pytest.mark.parametrize("index", range(4))
def test_occt_optimal_box_holds_the_tight_box(index: int) -> None:
    curve = _curves()[index]
    box = Bnd_Box()
    BndLib_Add3dCurve.AddOptimal_s(GeomAdaptor_Curve(polarcad.to_occt(curve)), 0.0, box)
    occt_lower, occt_upper = np.array(box.CornerMin().Coord()), np.array(box.CornerMax().Coord())
    lower, upper = curve.bounding_box()
    bound = curve.box_bound()
    assert np.all(occt_lower <= lower + bound) and np.all(upper - bound <= occt_upper)
