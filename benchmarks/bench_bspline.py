"""Cubic B-splines of 1,000 spans and of 32,000 points: polarcad's construction, trim, insertion and Bezier extraction against OCCT's.

* ``BSplineCurve(points, knots)`` (every check: finite, knots non-decreasing,
  multiplicities, a non-empty domain; the arrays frozen) against the
  ``Geom_BSplineCurve`` constructor, its OCCT arrays of poles, knots and
  multiplicities filled beforehand (not timed);
* ``BSplineCurve.trim(a, b)`` (the two ends' de Boor triangles, the points
  between copied once) against ``Geom_BSplineCurve.Copy()`` + ``Segment(a, b)``;
* ``BSplineCurve.insert_knot(u)`` (Boehm on the d + 1 points of u's span, the
  arrays copied once) against ``Copy()`` + ``InsertKnot(u)``;
* ``BSplineCurve.bezier_pieces()`` (one vectorised de Boor-Ramshaw pass over all
  spans, joins computed once) against ``GeomConvert_BSplineCurveToBezierCurve``
  plus reading every piece's poles back into an array, from Python.

Every polarcad operation is linear in what it touches (no per-knot Python
work: tests/core/test_bspline_scaling.py counts the calls); the per-call
rows time 50 calls in a row (20 for the 32,000-point curve).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

import polarcad
from benchmarks.timing import Row, Timing, best_and_median, scaled

LONG = 32_000
"""The control points of the long curve (issue 17: its construction took 14.7 s before the vectorised knot check)."""


def _curve(spans: int = 1000) -> polarcad.BSplineCurve:
    rng = np.random.default_rng(1000)
    degree = 3
    interior = np.sort(rng.uniform(0.0, 1.0, spans - 1))
    knots = np.concatenate([[0.0] * (degree + 1), interior, [1.0] * (degree + 1)])
    points = rng.normal(size=(len(knots) - degree - 1, 3))
    return polarcad.BSplineCurve(points, knots)


def _long_arrays(count: int = LONG) -> tuple[np.ndarray, np.ndarray]:
    """The points and knots of a clamped uniform cubic with ``count`` control points."""
    degree = 3
    knots = np.concatenate([np.zeros(degree), np.linspace(0.0, 1.0, count - degree + 1), np.ones(degree)])
    points = np.random.default_rng(LONG).normal(size=(count, 3))
    return points, knots


def _per_call(function: Callable[[], object], count: int, repeats: int) -> Timing:
    return scaled(best_and_median(lambda: [function() for _ in range(count)], repeats), 1 / count)


def _occt_construction(points: np.ndarray, knots: np.ndarray) -> Callable[[], object]:
    """The ``Geom_BSplineCurve`` constructor on OCCT arrays filled once, outside the timing."""
    from polarcad.occt import compat

    from OCP.Geom import Geom_BSplineCurve

    values, counts = np.unique(knots, return_counts=True)
    poles, occt_knots, multiplicities = compat.point_array(points), compat.real_array(values), compat.integer_array(counts)
    return lambda: Geom_BSplineCurve(poles, occt_knots, multiplicities, 3)


def _occt_segment(geom: Any, a: float, b: float) -> Callable[[], object]:
    def segment() -> object:
        copy = geom.Copy()
        copy.Segment(a, b)
        return copy

    return segment


def _occt_insert(geom: Any, u: float) -> Callable[[], object]:
    def insert() -> object:
        copy = geom.Copy()
        copy.InsertKnot(u, 1, 0.0, True)
        return copy

    return insert


def run(repeats: int = 7) -> list[Row]:
    from OCP.GeomConvert import GeomConvert_BSplineCurveToBezierCurve

    curve = _curve()
    geom = polarcad.to_occt(curve)
    a, b, u = 0.123456, 0.876543, 0.3001
    occt_segment = _occt_segment(geom, a, b)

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

    points, knots = _long_arrays()
    long_curve = polarcad.BSplineCurve(points, knots)
    long_geom = polarcad.to_occt(long_curve)
    build = best_and_median(lambda: polarcad.BSplineCurve(points, knots), repeats)
    occt_build = best_and_median(_occt_construction(points, knots), repeats)

    segment = _per_call(lambda: curve.trim(a, b), 50, repeats)
    occt = _per_call(occt_segment, 50, repeats)
    occt_read = _per_call(occt_segment_read, 10, repeats)
    long_segment = _per_call(lambda: long_curve.trim(a, b), 20, repeats)
    long_occt = _per_call(_occt_segment(long_geom, a, b), 20, repeats)
    insert = _per_call(lambda: curve.insert_knot(u), 50, repeats)
    occt_insert = _per_call(_occt_insert(geom, u), 50, repeats)
    pieces = best_and_median(curve.bezier_pieces, repeats)
    return [
        Row("BSplineCurve(points, knots)", f"cubic, {LONG} points", build,
            {"Geom_BSplineCurve constructor (arrays filled beforehand)": occt_build}, target="at OCCT's pace (issue 17: was 14.7 s)",
            minimum={"Geom_BSplineCurve constructor (arrays filled beforehand)": 1.0}),
        Row("BSplineCurve.trim", "cubic, 1000 spans (per call, 50 in a row)", segment,
            {"OCCT Copy + Segment": occt, "OCCT Copy + Segment + poles read back": occt_read},
            targets={"OCCT Copy + Segment": ">= 2x faster than OCCT (issue 17; goal 5x)",
                     "OCCT Copy + Segment + poles read back": "faster than OCCT"},
            minimum={"OCCT Copy + Segment": 2.0, "OCCT Copy + Segment + poles read back": 1.0}),
        Row("BSplineCurve.trim", f"cubic, {LONG} points (per call, 20 in a row)", long_segment,
            {"OCCT Copy + Segment": long_occt}, target="faster than OCCT", minimum={"OCCT Copy + Segment": 1.0}),
        Row("BSplineCurve.insert_knot", "cubic, 1000 spans (per call, 50 in a row)", insert,
            {"OCCT Copy + InsertKnot": occt_insert}, target="faster than OCCT", minimum={"OCCT Copy + InsertKnot": 1.0}),
        Row("BSplineCurve.bezier_pieces", "cubic, 1000 spans", pieces,
            {"GeomConvert_BSplineCurveToBezierCurve + poles": best_and_median(occt_pieces, repeats)}, target="faster than OCCT",
            minimum={"GeomConvert_BSplineCurveToBezierCurve + poles": 1.0}),
    ]
