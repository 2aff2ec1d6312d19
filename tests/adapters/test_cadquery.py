"""CadQuery's own idiom: Workplane.bezier_segment in real CadQuery scripts (skipped where CadQuery is absent).

The functions both stacks share (to_edge, from_edge, trim, bezier_edges) are tested
for both in tests/adapters/test_common.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

cq = pytest.importorskip("cadquery", reason="CadQuery is not installed here: its idioms are tested in .venv/cadquery")

import polarcad
from polarcad.cadquery import from_edge
from tests.occt.support import xyz
from tests.occt.test_edges import check_exact_edge

from OCP.BRep import BRep_Tool
from OCP.BRepGProp import BRepGProp
from OCP.GProp import GProp_GProps

EPS = 2.0**-52
SQRT_HALF = 2**-0.5


def test_workplane_segments_refuse_degree_26() -> None:
    points = np.random.default_rng(3).normal(size=(27, 3))
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        cq.Workplane().bezier_segment([tuple(p) for p in points])
    check_exact_edge(cq.Workplane().bezier_segment([tuple(p) for p in points[:26]]).val().wrapped)


def test_a_workplane_chain_of_segments_extrudes_to_a_valid_solid() -> None:
    workplane = (
        cq.Workplane("XY")
        .bezier_segment([(-2, 0), (0, 4), (2, 0)], 0.25, 0.75)
        .lineTo(1, -1.5)
        .bezier_segment([(2, 0), (0, -4), (-2, 0)], 0.25, 0.75)
        .close()
        .extrude(2.0)
    )
    solid = workplane.val()
    assert solid.isValid()
    for edge in workplane.edges("%BEZIER").vals():
        check_exact_edge(edge.wrapped)
    assert abs(solid.Volume() - 2.0 * 22.0 / 3.0) <= 64 * EPS * solid.Volume()


def test_workplane_segments_are_placed_in_local_coordinates() -> None:
    piece = cq.Workplane("XZ", origin=(0, 0, 5)).bezier_segment([(0, 0), (1, 1), (2, 0)], 0.5, 1.0).val()
    assert piece.startPoint().toTuple() == (1.0, 0.0, 5.5)
    assert piece.endPoint().toTuple() == (2.0, 0.0, 5.0)
    construction = cq.Workplane().bezier_segment([(0, 0), (1, 1)], forConstruction=True)
    assert construction.ctx.pendingEdges == []
    wire = cq.Workplane().bezier_segment([(0, 0), (1, 1), (2, 0)], makeWire=True).val()
    assert isinstance(wire, cq.Wire)


def test_rational_workplane_segments_make_an_exact_disk() -> None:
    quarter = [(1, 0), (1, 1), (0, 1)]
    workplane = cq.Workplane("XY")
    for c, s in [(1, 0), (0, 1), (-1, 0), (0, -1)]:
        workplane = workplane.bezier_segment(
            [(c * x - s * y, s * x + c * y) for x, y in quarter], weights=[1, SQRT_HALF, 1]
        )
    disk = workplane.close().extrude(1.0)
    solid = disk.val()
    assert solid.isValid()
    for edge in disk.edges("%BEZIER").vals():
        geom = BRep_Tool.Curve_s(edge.wrapped, 0.0, 0.0)
        for t in np.linspace(0, 1, 9):
            x, y, _ = xyz(geom.Value(t))
            assert abs(math.hypot(x, y) - 1.0) <= 4 * EPS
    # the bottom face's area by OCCT's finest surface integration (its volume integration is only 1e-11)
    properties = GProp_GProps()
    BRepGProp.SurfaceProperties_s(disk.faces("<Z").val().wrapped, properties, 1e-13)
    assert abs(properties.Mass() - math.pi) <= 16 * EPS * math.pi


def test_includecurrent_adds_the_current_point_as_first_control_point() -> None:
    chain = cq.Workplane().moveTo(0, 0).lineTo(1, 0).bezier_segment([(2, 1), (3, 0)], includeCurrent=True)
    piece = chain.val()
    assert piece.startPoint().toTuple() == (1.0, 0.0, 0.0)
    assert from_edge(piece).degree == 2
