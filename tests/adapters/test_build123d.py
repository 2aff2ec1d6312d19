"""build123d's own idiom: BezierSegment in BuildLine scripts (skipped where build123d is absent).

The functions both stacks share (to_edge, from_edge, trim, bezier_edges) are tested
for both in tests/adapters/test_common.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("build123d", reason="build123d is not installed here: its idioms are tested in .venv/build123d")

from build123d import BuildLine, BuildPart, BuildSketch, Edge, Plane, extrude, make_face

import polarcad
from polarcad.build123d import BezierSegment, to_edge
from tests.occt.support import xyz
from tests.occt.test_edges import check_exact_edge

from OCP.BRep import BRep_Tool
from OCP.BRepGProp import BRepGProp
from OCP.GProp import GProp_GProps

EPS = 2.0**-52
SQRT_HALF = 2**-0.5


def test_degree_25_is_exported_where_make_bezier_stops() -> None:
    points = np.random.default_rng(3).normal(size=(26, 3))
    with pytest.raises(ValueError, match="maximum number of control points is 25"):
        Edge.make_bezier(*map(tuple, points))
    check_exact_edge(to_edge(polarcad.BezierCurve(points)).wrapped)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        to_edge(polarcad.BezierCurve(np.vstack([points, points[:1]])))
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"), BuildLine():
        BezierSegment([tuple(p) for p in np.vstack([points, points[:1]])])


def test_a_profile_of_segments_extrudes_to_a_valid_solid() -> None:
    # A lens of two parabolic arcs, each a piece of a larger curve: only [0.25, 0.75] of each is used.
    big_top = [(-2, 0), (0, 4), (2, 0)]  # y = 4t(1-t)*2 ... the piece on [0.25, 0.75] runs from (-1, 1.5) to (1, 1.5)
    with BuildPart() as part:
        with BuildSketch(Plane.XY):
            with BuildLine():
                top = BezierSegment(big_top, start=0.25, end=0.75)
                right = BezierSegment((1, 1.5), (1, -1.5))
                bottom = BezierSegment([(2, 0), (0, -4), (-2, 0)], start=0.25, end=0.75)
                left = BezierSegment((-1, -1.5), (-1, 1.5))
            make_face()
        extrude(amount=2.0)
    solid = part.part
    assert solid.is_valid
    for segment in (top, right, bottom, left):
        check_exact_edge(segment.wrapped)
    # joins are exact: the top piece ends bitwise where the right line starts
    assert xyz_of(top.end_point()) == xyz_of(right.start_point())
    # area of the lens: 2 * integral of (piece height - 0) ... exact value 2 * (2 * 1.5 + 2 * 2 / 3 * 0.5) = 22/3
    volume = solid.volume
    assert abs(volume - 2.0 * 22.0 / 3.0) <= 64 * EPS * volume


def xyz_of(vector) -> tuple[float, float, float]:
    return tuple(vector)


def test_rational_segments_make_an_exact_disk() -> None:
    quarter = [(1, 0), (1, 1), (0, 1)]
    with BuildSketch() as sketch:
        with BuildLine():
            arcs = [
                BezierSegment([(c * x - s * y, s * x + c * y) for x, y in quarter], weights=[1, SQRT_HALF, 1])
                for c, s in [(1, 0), (0, 1), (-1, 0), (0, -1)]
            ]
        make_face()
    face = sketch.sketch.faces()[0]
    assert face.is_valid
    for arc in arcs:
        geom = BRep_Tool.Curve_s(arc.wrapped, 0.0, 0.0)
        for s in np.linspace(0, 1, 9):
            x, y, _ = xyz(geom.Value(s))
            assert abs(math.hypot(x, y) - 1.0) <= 4 * EPS
    # OCCT's surface integration at its finest setting (build123d's default .area is off by 2e-3 here)
    properties = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face.wrapped, properties, 1e-13)
    assert abs(properties.Mass() - math.pi) <= 16 * EPS * math.pi
