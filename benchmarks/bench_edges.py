"""Exporting N exact Bezier edges, against the raw OCP calls an edge needs (same inputs, same run).

polarcad.to_topods_edge does what the raw loop does (fill the pole array,
Geom_BezierCurve, BRepBuilderAPI_MakeEdge) plus its checks and two exact
vertices whose tolerance covers the adaptor gap.
"""

from __future__ import annotations

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median


def run(count: int = 2000, repeats: int = 7) -> list[Row]:
    from polarcad.occt import compat

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.Geom import Geom_BezierCurve
    from OCP.gp import gp_Pnt

    rng = np.random.default_rng(0)
    curve = polarcad.BezierCurve(rng.normal(size=(4, 3)))
    intervals = np.sort(rng.uniform(0, 1, (count, 2)), axis=1)
    polygons = curve.segments(intervals)
    pieces = [polarcad.BezierCurve(polygon) for polygon in polygons]

    def raw_ocp() -> list:
        made = []
        for polygon in polygons:
            poles = compat._PointArray(1, len(polygon))
            for index, (x, y, z) in enumerate(polygon.tolist(), start=1):
                poles.SetValue(index, gp_Pnt(x, y, z))
            made.append(BRepBuilderAPI_MakeEdge(Geom_BezierCurve(poles)).Edge())
        return made

    def with_polarcad() -> list:
        return [polarcad.to_topods_edge(piece) for piece in pieces]

    ours = best_and_median(with_polarcad, repeats)
    peer = best_and_median(raw_ocp, repeats)
    return [
        Row("to_topods_edge, degree 3", f"{count} edges", ours, {"raw OCP loop": peer},
            target="polarcad <= 1.5x raw (ratio >= 0.67x)", minimum={"raw OCP loop": 1 / 1.5})
    ]
