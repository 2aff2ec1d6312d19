"""A 1,000-span cubic B-spline: polarcad's trim and Bezier extraction against OCCT's.

* ``BSplineCurve.trim(a, b)`` (Boehm insertions through blossoms, a new
  clamped curve) against ``Geom_BSplineCurve.Copy()`` + ``Segment(a, b)``;
* ``BSplineCurve.bezier_pieces()`` (one vectorised de Boor-Ramshaw pass over all
  spans, joins computed once) against ``GeomConvert_BSplineCurveToBezierCurve``
  plus reading every piece's poles back into an array, from Python.
"""

from __future__ import annotations

import numpy as np

import polarcad
from benchmarks.timing import Row, best_and_median, scaled


def _curve(spans: int = 1000) -> polarcad.BSplineCurve:
    rng = np.random.default_rng(1000)
    degree = 3
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    points = rng.normal(size=(len(knots) - degree - 1, 3))
    return polarcad.BSplineCurve(points, knots)


def run(repeats: int = 7) -> list[Row]:
    from OCP.GeomConvert import GeomConvert_BSplineCurveToBezierCurve

    curve = _curve()
    geom = polarcad.to_occt(curve)
    a, b = 0.123456, 0.876543

    def occt_segment() -> object:
        copy = geom.Copy()
        copy.Segment(a, b)
        return copy

    def occt_segment_read() -> np.ndarray:
        copy = occt_segment()
        return np.array([copy.Pole(i).Coord() for i in range(1, copy.NbPoles() + 1)])

    def occt_pieces() -> np.ndarray:
        converter = GeomConvert_BSplineCurveToBezierCurve(geom)
        pieces = []
        for index in range(1, converter.NbArcs() + 1):
            arc = converter.Arc(index)
            pieces.append([arc.Pole(i).Coord() for i in range(1, arc.NbPoles() + 1)])
        return np.array(pieces)

    def loop(function, count: int):
        return lambda: [function() for _ in range(count)]

    segment = scaled(best_and_median(loop(lambda: curve.trim(a, b), 50), repeats), 1 / 50)
    occt = scaled(best_and_median(loop(occt_segment, 50), repeats), 1 / 50)
    occt_read = scaled(best_and_median(loop(occt_segment_read, 10), repeats), 1 / 10)
    pieces = best_and_median(curve.bezier_pieces, repeats)
    return [
        Row("BSplineCurve.trim", "cubic, 1000 spans (per call, 50 in a row)", segment,
            {"OCCT Copy + Segment": occt, "OCCT Copy + Segment + poles read back": occt_read}, target="faster than OCCT",
            minimum={"OCCT Copy + Segment": 1.0, "OCCT Copy + Segment + poles read back": 1.0}),
        Row("BSplineCurve.bezier_pieces", "cubic, 1000 spans", pieces,
            {"GeomConvert_BSplineCurveToBezierCurve + poles": best_and_median(occt_pieces, repeats)}, target="faster than OCCT",
            minimum={"GeomConvert_BSplineCurveToBezierCurve + poles": 1.0}),
    ]
