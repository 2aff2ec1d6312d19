"""Closest points and tight boxes: polarcad against OCCT (and dhermes/bezier's ``Curve.locate``).

* ``closest_points`` for 1000 random points near a cubic Bezier, a 100-span cubic
  B-spline and a rational circle, against ``GeomAPI_ProjectPointOnCurve`` looped
  from Python on ``polarcad.to_occt(curve)``;
* ``locate`` of 100 points on the cubic against ``bezier.Curve.locate``;
* ``bounding_box`` against ``BndLib_Add3dCurve.AddOptimal_s``, and how far each
  box is from the circle's closed-form box (center +- r), in eps * r.
"""

from __future__ import annotations

from typing import Any

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled

EPS = 2.0**-52
R2 = 2.0**-0.5


def curves() -> dict[str, Any]:
    """The three curves of the benchmark (3D: OCCT's projections are 3D)."""
    rng = np.random.default_rng(2026)
    cubic = polarcad.BezierCurve(rng.normal(size=(4, 3)))
    degree, spans = 3, 100
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    spline = polarcad.BSplineCurve(rng.normal(size=(len(knots) - degree - 1, 3)), knots)
    square = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
    circle = polarcad.BSplineCurve([[x, y, 0.0] for x, y in square], [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
                                   weights=[1, R2, 1, R2, 1, R2, 1, R2, 1])
    return {"cubic Bezier": cubic, "cubic B-spline, 100 spans": spline, "rational circle": circle}


def _near_points(curve: Any, count: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lower, upper = curve.bounding_box()
    middle, size = (lower + upper) / 2, (upper - lower).max()
    return middle + rng.uniform(-0.75, 0.75, (count, 3)) * size


def _occt_project(geom: Any, targets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    ts, distances = np.empty(len(targets)), np.empty(len(targets))
    first, last = geom.FirstParameter(), geom.LastParameter()
    ends = [(first, geom.Value(first)), (last, geom.Value(last))]
    for k, (x, y, z) in enumerate(targets):
        point = gp_Pnt(float(x), float(y), float(z))
        projector = GeomAPI_ProjectPointOnCurve(point, geom)
        # the projector reports perpendicular feet only: the ends are checked beside it (the global minimum may be there)
        best = min((point.Distance(value), t) for t, value in ends)
        if projector.NbPoints() > 0:
            best = min(best, (projector.LowerDistance(), projector.LowerDistanceParameter()))
        distances[k], ts[k] = best
    return ts, distances


def _occt_box(geom: Any) -> tuple[np.ndarray, np.ndarray]:
    from OCP.Bnd import Bnd_Box
    from OCP.BndLib import BndLib_Add3dCurve
    from OCP.GeomAdaptor import GeomAdaptor_Curve

    box = Bnd_Box()
    BndLib_Add3dCurve.AddOptimal_s(GeomAdaptor_Curve(geom), 0.0, box)
    return np.array(box.CornerMin().Coord()), np.array(box.CornerMax().Coord())  # Get() is unbound in OCP 8.0


def accuracy() -> dict[str, float]:
    """Worst distance by which each closest point is beaten (by the other or a dense sample), and the circle box errors.

    All in eps * S (S = max |P_i| + |p| for distances, r = 1 for the circle box).
    """
    results: dict[str, float] = {}
    for name, curve in curves().items():
        targets = _near_points(curve, 200, 7)
        _, mine = curve.closest_points(targets)
        _, theirs = _occt_project(polarcad.to_occt(curve), targets)
        scale = np.abs(curve.points).max() + np.sqrt((targets**2).sum(axis=1))
        results[f"{name}: polarcad farther than OCCT by (worst)"] = float(((mine - theirs) / (EPS * scale)).max())
        results[f"{name}: OCCT farther than polarcad by (worst)"] = float(((theirs - mine) / (EPS * scale)).max())
    circle = curves()["rational circle"]
    expected = (np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 0.0]))
    for label, (lower, upper) in (("polarcad", circle.bounding_box()), ("OCCT AddOptimal", _occt_box(polarcad.to_occt(circle)))):
        results[f"circle box, {label}: worst face error"] = float(
            max(np.abs(lower - expected[0]).max(), np.abs(upper - expected[1]).max()) / EPS
        )
    return results


def run(repeats: int = 7) -> list[Row]:
    rows = []
    for name, curve in curves().items():
        geom = polarcad.to_occt(curve)
        targets = _near_points(curve, 1000, 1)
        mine = best_and_median(lambda curve=curve, targets=targets: curve.closest_points(targets), repeats)
        few = targets[:100]
        occt = scaled(best_and_median(lambda geom=geom, few=few: _occt_project(geom, few), repeats), 10)
        rows.append(Row("closest_points", f"{name}, 1000 points", mine, {"OCCT GeomAPI_ProjectPointOnCurve + ends (loop)": occt}))
        box = best_and_median(curve.bounding_box, repeats)
        occt_box = best_and_median(lambda geom=geom: _occt_box(geom), repeats)
        rows.append(Row("bounding_box", name, box, {"OCCT BndLib_Add3dCurve.AddOptimal": occt_box}))
    rows.append(_locate_row(repeats))
    return rows


def _locate_row(repeats: int) -> Row:
    cubic = curves()["cubic Bezier"]
    on_curve = np.array(cubic.evaluate(np.linspace(0.01, 0.99, 100)))  # writable: bezier needs it
    mine = best_and_median(lambda: [cubic.locate(point) for point in on_curve], repeats)
    peers = {}
    try:
        import bezier

        peer = bezier.Curve(np.asfortranarray(cubic.points.T), degree=3)
        columns = [np.asfortranarray(point[:, None]) for point in on_curve]
        peers["bezier Curve.locate"] = best_and_median(lambda: [peer.locate(column) for column in columns], repeats)
    except ImportError:  # pragma: no cover - the peer is in the stacks' environments only
        pass
    return Row("locate", "cubic Bezier, 100 points on it (one call each)", mine, peers)


if __name__ == "__main__":  # pragma: no cover
    from benchmarks.timing import table

    print(table(run(3)))
    for key, value in accuracy().items():
        print(f"{key}: {value:.1f} eps*S")
