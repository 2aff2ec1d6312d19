"""Exporting edges, against the raw OCP calls an edge needs (same inputs, same run).

polarcad.to_topods_edge does what the raw loop does (fill the pole array,
Geom_BezierCurve, BRepBuilderAPI_MakeEdge) plus its checks and two exact
vertices whose tolerance covers the adaptor gap (two GeomAdaptor_Curve values
and their distances, which the raw loop leaves to OCCT's default vertices).

Rows:

* one edge per cubic piece (2000 pieces), against the raw loop of
  ``BRepBuilderAPI_MakeEdge(Geom_BezierCurve(poles))``: target 1.2x;
* ``to_topods_edges`` on a chain of 2000 cubic pieces sharing their joints,
  against a raw loop sharing its vertices through
  ``BRepBuilderAPI_MakeEdge(curve, V1, V2)`` (OCCT projects each vertex on the
  curve: more work than polarcad's, target 1.2x) and, reported only, through
  ``MakeEdge(curve, V1, V2, 0, 1)`` (vertices of tolerance Confusion, no gap
  measured: less work than polarcad's);
* one B-spline edge of a 1000-span cubic, against the raw
  ``Geom_BSplineCurve`` (poles, knots, multiplicities filled one by one) and
  ``BRepBuilderAPI_MakeEdge``: target 1.2x.

The machine is shared: each row's functions run interleaved, one call of each
per repeat (:func:`interleaved`), so that a change of load hits polarcad and
its peers alike; 15 repeats (30 for the B-spline), the best kept: under a load
of 5 on the 2 cores, a single ratio of the best times still moved by about 10%
between runs (0.84x-1.07x for the first row).
"""

from __future__ import annotations

import numpy as np

import polarcad
from benchmarks.timing import Row, interleaved

TARGET = "polarcad <= 1.2x raw (ratio >= 0.83x)"


def _pole_array(rows: list[list[float]]):
    from polarcad.occt import compat

    from OCP.gp import gp_Pnt

    poles = compat._PointArray(1, len(rows))
    for index, (x, y, z) in enumerate(rows, start=1):
        poles.SetValue(index, gp_Pnt(x, y, z))
    return poles


def _pieces(count: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    curve = polarcad.BezierCurve(rng.normal(size=(4, 3)))
    return curve.segments(np.sort(rng.uniform(0, 1, (count, 2)), axis=1))


def single_edges(count: int, repeats: int) -> Row:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.Geom import Geom_BezierCurve

    polygons = _pieces(count)
    pieces = [polarcad.BezierCurve(polygon) for polygon in polygons]

    def raw_ocp() -> list:
        return [BRepBuilderAPI_MakeEdge(Geom_BezierCurve(_pole_array(polygon.tolist()))).Edge() for polygon in polygons]

    def with_polarcad() -> list:
        return [polarcad.to_topods_edge(piece) for piece in pieces]

    timings = interleaved({"polarcad": with_polarcad, "raw OCP loop": raw_ocp}, repeats)
    return Row("to_topods_edge, degree 3", f"{count} edges", timings["polarcad"], {"raw OCP loop": timings["raw OCP loop"]},
               target=TARGET, minimum={"raw OCP loop": 1 / 1.2})  # fmt: skip


PROJECTED, GIVEN = "raw OCP loop, MakeEdge(C, V1, V2)", "raw OCP loop, MakeEdge(C, V1, V2, 0, 1)"


def chain_edges(count: int, repeats: int) -> Row:
    from polarcad.occt import edges

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeVertex
    from OCP.Geom import Geom_BezierCurve
    from OCP.gp import gp_Pnt
    from OCP.TopExp import TopExp

    rng = np.random.default_rng(2)
    curve = polarcad.BezierCurve(rng.normal(size=(4, 3)))
    breaks = np.sort(rng.uniform(0, 1, count + 1))
    polygons = np.array(curve.segments(np.stack([breaks[:-1], breaks[1:]], axis=1)))
    polygons[1:, 0] = polygons[:-1, -1]  # each piece starts bitwise where the one before ends (they differ by ulps)
    pieces = [polarcad.BezierCurve(polygon) for polygon in polygons]

    def raw_ocp(projected: bool) -> list:
        made = []
        start = BRepBuilderAPI_MakeVertex(gp_Pnt(*polygons[0, 0].tolist())).Vertex()
        for polygon in polygons:
            rows = polygon.tolist()
            geom = Geom_BezierCurve(_pole_array(rows))
            end = BRepBuilderAPI_MakeVertex(gp_Pnt(*rows[-1])).Vertex()
            maker = BRepBuilderAPI_MakeEdge(geom, start, end) if projected else BRepBuilderAPI_MakeEdge(geom, start, end, 0.0, 1.0)
            made.append(maker.Edge())
            start = end
        return made

    for made in (edges.to_topods_edges(pieces), raw_ocp(True), raw_ocp(False)):  # the same chain each way
        assert all(TopExp.LastVertex_s(a).IsSame(TopExp.FirstVertex_s(b)) for a, b in zip(made, made[1:], strict=False))
    timings = interleaved(
        {"polarcad": lambda: edges.to_topods_edges(pieces), PROJECTED: lambda: raw_ocp(True), GIVEN: lambda: raw_ocp(False)},
        repeats,
    )
    return Row(
        "to_topods_edges, a chain of degree 3", f"{count} edges", timings["polarcad"],
        {PROJECTED: timings[PROJECTED], GIVEN: timings[GIVEN]},
        targets={PROJECTED: TARGET, GIVEN: "reported: the raw loop measures no adaptor gap"},
        minimum={PROJECTED: 1 / 1.2},
    )  # fmt: skip


def bspline_edge(spans: int, repeats: int) -> Row:
    from polarcad.occt import compat

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.Geom import Geom_BSplineCurve

    rng = np.random.default_rng(1)
    points = rng.normal(size=(spans + 3, 3))
    breaks = np.linspace(0.0, 1.0, spans + 1)
    spline = polarcad.BSplineCurve(points, np.concatenate([[0.0] * 3, breaks, [1.0] * 3]))
    rows, values = points.tolist(), breaks.tolist()

    def raw_ocp():
        knots, multiplicities = compat._RealArray(1, len(values)), compat._IntegerArray(1, len(values))
        for index, knot in enumerate(values, start=1):
            knots.SetValue(index, knot)
            multiplicities.SetValue(index, 4 if index in (1, len(values)) else 1)
        return BRepBuilderAPI_MakeEdge(Geom_BSplineCurve(_pole_array(rows), knots, multiplicities, 3)).Edge()

    timings = interleaved({"polarcad": lambda: polarcad.to_topods_edge(spline), "raw OCP loop": raw_ocp}, repeats)
    return Row("to_topods_edge, B-spline of degree 3", f"{spans} spans", timings["polarcad"],
               {"raw OCP loop": timings["raw OCP loop"]}, target=TARGET, minimum={"raw OCP loop": 1 / 1.2})  # fmt: skip


def run(count: int = 2000, repeats: int = 15) -> list[Row]:
    return [single_edges(count, repeats), chain_edges(count, repeats), bspline_edge(1000, 2 * repeats)]
