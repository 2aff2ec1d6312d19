"""polarcad.occt.rebuild: solids and faces kept, every curve edge replaced by exact Bezier pieces sharing vertices.

The shapes are made with OCP alone (no build123d, no CadQuery): a box with
fillets (BRepFilletAPI_MakeFillet: circular arcs on planes and cylinders), a
cylinder (full circles, a seam) and a prism turned into B-spline faces
(BRepBuilderAPI_NurbsConvert: B-spline edges of several spans on B-spline surfaces).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import compat, edges, rebuild
from polarcad.occt.step import export_step

from OCP.BRep import BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeWire, BRepBuilderAPI_NurbsConvert
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
from OCP.BRepGProp import BRepGProp
from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder, BRepPrimAPI_MakePrism, BRepPrimAPI_MakeTorus
from OCP.gp import gp_Vec
from OCP.GProp import GProp_GProps
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE, TopAbs_SHELL, TopAbs_SOLID, TopAbs_VERTEX
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopoDS import TopoDS_Shape


def filleted_box() -> TopoDS_Shape:
    box = BRepPrimAPI_MakeBox(10.0, 20.0, 30.0).Shape()
    fillet = BRepFilletAPI_MakeFillet(box)
    explorer = TopExp_Explorer(box, TopAbs_EDGE)
    for _ in range(4):
        fillet.Add(2.0, compat.as_edge(explorer.Current()))
        explorer.Next()
    return fillet.Shape()


def cylinder() -> TopoDS_Shape:
    return BRepPrimAPI_MakeCylinder(3.0, 5.0).Shape()


def spline_prism() -> TopoDS_Shape:
    """A prism over a B-spline of three spans closed by a line, converted to B-spline faces."""
    spline = polarcad.BSplineCurve(
        [[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [5.0, 1.0], [6.0, 0.5], [7.0, 0.0]], [0, 0, 0, 0, 1, 2, 3, 3, 3, 3]
    )
    curve = edges.to_topods_edge(spline)
    chord = BRepBuilderAPI_MakeEdge(TopExp.LastVertex_s(curve), TopExp.FirstVertex_s(curve)).Edge()
    wire = BRepBuilderAPI_MakeWire(curve, chord).Wire()
    face = BRepBuilderAPI_MakeFace(wire, True).Face()
    prism = BRepPrimAPI_MakePrism(face, gp_Vec(0.0, 0.0, 4.0)).Shape()
    return BRepBuilderAPI_NurbsConvert(prism, True).Shape()


SHAPES = {"filleted box": filleted_box, "cylinder": cylinder, "B-spline prism": spline_prism}


def count(shape: TopoDS_Shape, kind: object) -> int:
    found = compat.shape_map()
    TopExp.MapShapes_s(shape, kind, found)
    return int(found.Extent())


def volume(shape: TopoDS_Shape) -> float:
    """OCCT's volume, integrated adaptively to a relative error of 1e-12 (the default's fixed Gauss order
    depends on the pcurves' knots: cutting a pcurve at its knots changes its result by up to 4e-5 relative)."""
    properties = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, properties, 1e-12, False)
    return float(properties.Mass())


def read_back(path: Path) -> TopoDS_Shape:
    reader = STEPControl_Reader()
    reader.ReadFile(str(path))
    reader.TransferRoots()
    return reader.OneShape()


def curve_edges(shape: TopoDS_Shape) -> list[object]:
    found = compat.shape_map()
    TopExp.MapShapes_s(shape, TopAbs_EDGE, found)
    every = (compat.as_edge(found.FindKey(index)) for index in range(1, found.Extent() + 1))
    return [edge for edge in every if not BRep_Tool.Degenerated_s(edge)]


def piece_bits(piece: polarcad.BezierCurve) -> bytes:
    weights = b"" if piece.weights is None else np.asarray(piece.weights, dtype=float).tobytes()
    return np.asarray(piece.points, dtype=float).tobytes() + weights


@pytest.fixture(params=sorted(SHAPES))
def written(request: pytest.FixtureRequest, tmp_path: Path) -> tuple[TopoDS_Shape, TopoDS_Shape, Path]:
    """The shape as read from its STEP file, and the bezierized file read back, and its path."""
    source = export_step(SHAPES[request.param](), tmp_path / "in.step")
    target = tmp_path / "out.step"
    assert rebuild.bezierize_file(str(source), str(target))["invalid"] == 0
    return read_back(source), read_back(target), target


def test_the_model_is_kept_valid(written: tuple[TopoDS_Shape, TopoDS_Shape, Path]) -> None:
    source, back, _ = written
    for kind in (TopAbs_SOLID, TopAbs_SHELL, TopAbs_FACE):
        assert count(back, kind) == count(source, kind) > 0
    assert BRepCheck_Analyzer(back).IsValid()


def test_every_curve_edge_is_its_exact_bezier_pieces(written: tuple[TopoDS_Shape, TopoDS_Shape, Path]) -> None:
    source, back, _ = written
    expected = sorted(piece_bits(piece) for edge in curve_edges(source) for piece in edges.bezier_pieces(edge))
    for edge in curve_edges(back):  # STEP writes a Bezier curve as a B-spline of one span on [0, 1]
        geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)  # type: ignore[call-overload]
        assert type(geom).__name__ in ("Geom_BezierCurve", "Geom_BSplineCurve")
        assert (geom.FirstParameter(), geom.LastParameter()) == BRep_Tool.Range_s(edge) == (0.0, 1.0)
        assert type(geom).__name__ == "Geom_BezierCurve" or geom.NbKnots() == 2
    found = sorted(piece_bits(polarcad.from_occt(edge)) for edge in curve_edges(back))  # type: ignore[arg-type]
    assert found == expected  # bit for bit, every piece once


def test_consecutive_pieces_share_one_vertex(written: tuple[TopoDS_Shape, TopoDS_Shape, Path]) -> None:
    source, back, target = written
    joins = sum(len(edges.bezier_pieces(edge)) - 1 for edge in curve_edges(source))
    expected = count(source, TopAbs_VERTEX) + joins  # the original vertices, and one per join
    assert count(back, TopAbs_VERTEX) == expected
    assert target.read_text().count("VERTEX_POINT(") == expected
    assert joins > 0 or count(source, TopAbs_EDGE) == count(back, TopAbs_EDGE)


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_volume(name: str) -> None:
    """The same volume to a few ulps where every pcurve follows exactly; within the pcurves' tolerance otherwise.

    OCCT integrates the volume over each face's domain, bounded by the pcurves.
    For B-splines and lines the pieces' pcurves are the originals' restricted and
    reparametrized (the same boundary, to round-off): measured 0 ulp (B-spline
    prism). A circle's rational pieces do not run at the angle's speed, so their
    pcurves on a cylinder are interpolated (``rebuild._followed``): measured 1 ulp
    for the cylinder, 1.5e5 ulp (2.3e-11 relative) for the fillets' quarter
    circles, within their tolerance (1e-7) times the area.
    """
    shape = SHAPES[name]()
    rebuilt = rebuild.bezierize_shape(shape)
    before, after = volume(shape), volume(rebuilt.shape)
    if name == "filleted box":
        tolerance = max(BRep_Tool.Tolerance_s(edge) for edge in curve_edges(rebuilt.shape))  # type: ignore[arg-type]
        area = GProp_GProps()
        BRepGProp.SurfaceProperties_s(shape, area)
        assert 0 < abs(after - before) <= tolerance * area.Mass()
    else:
        assert abs(after - before) <= 4 * math.ulp(before)


def test_an_invalid_rebuild_keeps_the_original_and_its_wireframe(monkeypatch: pytest.MonkeyPatch) -> None:
    class Refusing:
        def __init__(self, shape: TopoDS_Shape) -> None:
            pass

        def IsValid(self) -> bool:
            return False

    monkeypatch.setattr(rebuild, "BRepCheck_Analyzer", Refusing)
    shape = cylinder()
    result = rebuild.bezierize_shape(shape)
    assert result.shape.IsSame(shape) and result.invalid == 1 and result.replaced_edges == 0
    assert len(result.wireframe) == 9
    assert "1 part kept as they were (invalid when rebuilt), their 9 exact Bezier pieces written next to them" in result.summary()


def test_piece_chain_shares_the_given_end_vertices() -> None:
    spline = polarcad.BSplineCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 2.0, 0.0], [4.0, 0.0, 0.0]], [0, 0, 0, 1, 2, 2, 2])
    edge = edges.to_topods_edge(spline)
    first, last = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
    chain = rebuild.piece_chain(list(spline.bezier_pieces()), first, last)
    assert TopExp.FirstVertex_s(chain[0]).IsSame(first) and TopExp.LastVertex_s(chain[-1]).IsSame(last)
    assert TopExp.LastVertex_s(chain[0]).IsSame(TopExp.FirstVertex_s(chain[1]))
    join = BRep_Tool.Pnt_s(TopExp.LastVertex_s(chain[0]))
    assert [join.X(), join.Y(), join.Z()] == spline.bezier_pieces()[0].points[-1].tolist()


@pytest.mark.parametrize("reversed_", [False, True])
def test_seams_on_reversed_faces_and_circles_on_a_torus(reversed_: bool) -> None:
    """A reversed face swaps a seam's pcurves in BRep_Tool but not in BRep_Builder; a torus's seams are circles.

    The volumes against the exact ones (pi r^2 h, 2 pi^2 R r^2; negative when
    reversed), within 16 ulps: OCCT integrates the originals to 1 and 6 ulps of
    them, the rebuilt ones (interpolated pcurves on the torus) to 1 and 1 to 2.
    """
    exact = (math.pi * 9.0 * 5.0, 2.0 * math.pi**2 * 5.0)
    for shape, volume_ in zip((cylinder(), BRepPrimAPI_MakeTorus(5.0, 1.0).Shape()), exact, strict=True):
        given = shape.Reversed() if reversed_ else shape
        rebuilt = rebuild.bezierize_shape(given)
        assert rebuilt.invalid == 0 and rebuilt.replaced_edges == count(given, TopAbs_EDGE)
        assert BRepCheck_Analyzer(rebuilt.shape).IsValid()
        signed = -volume_ if reversed_ else volume_
        assert abs(volume(rebuilt.shape) - signed) <= 16 * math.ulp(volume_)
