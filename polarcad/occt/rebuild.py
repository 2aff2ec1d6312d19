"""Shapes rebuilt with exact Bezier edges: the same solids, shells and faces, every curve edge cut into pieces.

:func:`bezierize_shape` replaces each curve edge of a shape by the chain of its
exact Bezier pieces (:func:`polarcad.occt.edges.bezier_pieces`, each on [0, 1]):

* consecutive pieces of one edge share ONE ``TopoDS_Vertex``, built exactly at their bitwise-equal join point;
  the chain's first and last vertices are the original edge's own, so it still connects to its neighbours in every wire;
* a piece's curve on each face (its pcurve) follows from the original's: where
  the piece is an affine reparametrization of the edge's curve (lines, Bezier
  curves, B-splines) and the original pcurve is a line or a B-spline, the
  pcurve is the original's restricted to the piece's span and reparametrized
  to [0, 1] (no approximation; seams keep both of theirs). A circle's or
  ellipse's rational pieces do not run at the angle's speed: on a plane OCCT
  projects the piece exactly (``ShapeFix_Edge::FixAddPCurve``); on other
  surfaces the pcurve is the original's sampled at the angle each parameter
  reaches, interpolated (:func:`_followed`). Other cases are projected, shifted
  by whole periods to start where the original's span does. Every piece then
  goes through ``ShapeFix_Edge::FixSameParameter``, which measures its pcurves
  against its exact 3D curve and raises the edge's tolerance where needed
  (exact pcurves keep the original's; some files' pcurves already deviate
  beyond their declared tolerance, e.g. 2.9e-4 against 1e-7 in
  ``ideas_dm1.stp``, and that deviation is then stated as the tolerance);
* the wires' edges are put back in connection order (``ShapeFix_Wire::FixReorder``);
* shells, solids and compounds are rebuilt around the new faces by
  ``BRepTools_ReShape``.

Each solid, shell or free face (each top-level piece of the shape) is rebuilt on its own and kept only if
``BRepCheck_Analyzer`` finds it valid; otherwise the original is kept as it was and the pieces of its edges
are returned separately (:attr:`Rebuilt.wireframe`), so that a solid never silently becomes loose edges.
Edges polarcad does not convert (offset curves, degenerated edges) keep their geometry. Loose edges (not on
any face) become their pieces.

>>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
>>> rebuilt = bezierize_shape(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape())
>>> rebuilt.kept_solids, rebuilt.replaced_edges, rebuilt.pieces, rebuilt.invalid
(1, 3, 9, 0)
"""

from __future__ import annotations

import json
import math
import sys
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from polarcad.core.bezier import BezierCurve
from polarcad.errors import PolarcadError, StepError, UnsupportedCurveError
from polarcad.occt import compat, convert, edges
from polarcad.occt.helpers import CONFUSION, compound

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepLib import BRepLib
from OCP.BRepTools import BRepTools_ReShape
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve, Geom_Circle, Geom_Ellipse, Geom_Line, Geom_Parabola, Geom_Plane
from OCP.Geom2d import Geom2d_BSplineCurve, Geom2d_Line, Geom2d_TrimmedCurve
from OCP.Geom2dAPI import Geom2dAPI_Interpolate
from OCP.Geom2dConvert import Geom2dConvert
from OCP.gp import gp_Pnt, gp_Vec2d
from OCP.ShapeAnalysis import ShapeAnalysis_Wire
from OCP.ShapeFix import ShapeFix_Edge, ShapeFix_Wire
from OCP.TopAbs import TopAbs_COMPOUND, TopAbs_EDGE, TopAbs_FACE, TopAbs_FORWARD, TopAbs_REVERSED, TopAbs_SHELL, TopAbs_SOLID, TopAbs_WIRE
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Edge, TopoDS_Iterator, TopoDS_Shape, TopoDS_Vertex

try:  # OCP 8.0 (kept here rather than in compat: only this module needs them)
    from OCP.collections import HArray1_double as _RealHArray
    from OCP.collections import HArray1_gp_Pnt2d as _Point2dHArray
    from OCP.collections import IndexedDataMap_TopoDS_Shape_List_TopoDS_Shape_TopTools_ShapeMapHasher as _EdgeFaces
except ImportError:  # OCP 7.9
    from OCP.TColgp import TColgp_HArray1OfPnt2d as _Point2dHArray
    from OCP.TColStd import TColStd_HArray1OfReal as _RealHArray
    from OCP.TopTools import TopTools_IndexedDataMapOfShapeListOfShape as _EdgeFaces

__all__ = ["Rebuilt", "bezierize_shape", "piece_chain", "bezierize_file"]

_BUILDER = BRep_Builder()
_wire_cast = getattr(TopoDS, "Wire_s", None) or TopoDS.Wire  # OCP 7.9 / 8.0
_AFFINE = (Geom_Line, Geom_Parabola, Geom_BezierCurve, Geom_BSplineCurve)  # pieces run at the edge's own speed
_SAMPLES = 65  # points of a conic piece's pcurve (cubic interpolation: error ~ 1e-9 of the radius for a quarter turn)


@dataclass
class Rebuilt:
    """What :func:`bezierize_shape` made: the shape, its wireframe, and what was kept and replaced.

    Attributes
    ----------
    shape : TopoDS_Shape
        The rebuilt shape: the same solids, shells and faces (or the originals where
        a rebuilt one was invalid), curve edges replaced by their Bezier pieces.
    wireframe : list of TopoDS_Edge
        The Bezier pieces of the edges of the parts kept as they were (invalid when rebuilt).
    kept_solids, kept_shells, kept_faces : int
        Solids, shells and faces in ``shape`` (rebuilt or original).
    replaced_edges, pieces : int
        Edges replaced by pieces, and the number of pieces.
    unconverted_edges : int
        Curve edges whose geometry polarcad does not convert (kept as they are).
    invalid : int
        Top-level parts whose rebuilt form ``BRepCheck_Analyzer`` refused (kept as
        they were, their pieces in ``wireframe``).

    Examples
    --------
    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> bezierize_shape(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape()).summary()
    '1 solid, 1 shell, 6 faces kept; 12 edges replaced by 12 exact Bezier pieces'
    """

    shape: TopoDS_Shape
    wireframe: list[TopoDS_Edge] = field(default_factory=list)
    kept_solids: int = 0
    kept_shells: int = 0
    kept_faces: int = 0
    replaced_edges: int = 0
    pieces: int = 0
    unconverted_edges: int = 0
    invalid: int = 0

    def summary(self) -> str:
        """One line: what was kept and what replaced.

        >>> Rebuilt(TopoDS_Shape(), kept_faces=1, replaced_edges=2, pieces=3).summary()
        '0 solids, 0 shells, 1 face kept; 2 edges replaced by 3 exact Bezier pieces'
        """

        def count(number: int, noun: str) -> str:
            return f"{number} {noun}{'' if number == 1 else 's'}"

        line = (
            f"{count(self.kept_solids, 'solid')}, {count(self.kept_shells, 'shell')}, {count(self.kept_faces, 'face')} kept; "
            f"{count(self.replaced_edges, 'edge')} replaced by {count(self.pieces, 'exact Bezier piece')}"
        )
        if self.unconverted_edges:
            line += f"; {count(self.unconverted_edges, 'edge')} of other kinds kept as they were"
        if self.invalid:
            line += (
                f"; {count(self.invalid, 'part')} kept as they were (invalid when rebuilt), "
                f"their {count(len(self.wireframe), 'exact Bezier piece')} written next to them"
            )
        return line


def _vertex(point: list[float], tolerance: float) -> TopoDS_Vertex:
    vertex = TopoDS_Vertex()
    _BUILDER.MakeVertex(vertex, gp_Pnt(*point), tolerance)
    return vertex


def piece_chain(pieces: list[BezierCurve], first: TopoDS_Vertex | None = None, last: TopoDS_Vertex | None = None,
                tolerance: float = CONFUSION) -> list[TopoDS_Edge]:
    """Edges of consecutive Bezier ``pieces`` (3D, joins bitwise equal) sharing ONE vertex at each join.

    Each edge holds its piece's ``Geom_BezierCurve`` (poles bit for bit) on [0, 1].
    The join vertices are made exactly at the join points; ``first`` and ``last``
    (an original edge's vertices, possibly the same one for a closed edge) are
    used at the chain's ends, else vertices at the end control points.
    ``tolerance`` is each new vertex's and edge's tolerance.

    Examples
    --------
    >>> import polarcad
    >>> from OCP.TopExp import TopExp, TopExp_Explorer
    >>> left, right = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]]).split(0.5)
    >>> one, two = piece_chain([left, right])
    >>> TopExp.LastVertex_s(one).IsSame(TopExp.FirstVertex_s(two))
    True
    """
    if not pieces or not all(isinstance(piece, BezierCurve) and piece.dim == 3 for piece in pieces):
        raise UnsupportedCurveError(f"piece_chain takes a non-empty list of 3-d polarcad.BezierCurve pieces, got {pieces!r:.80}")
    start = first if first is not None else _vertex(pieces[0].points[0].tolist(), tolerance)
    chain = []
    for index, piece in enumerate(pieces):
        at_end = index == len(pieces) - 1
        end = last if at_end and last is not None else _vertex(piece.points[-1].tolist(), tolerance)
        edge = TopoDS_Edge()
        _BUILDER.MakeEdge(edge, convert.geom_of(piece), tolerance)
        _BUILDER.Add(edge, start.Oriented(TopAbs_FORWARD))
        _BUILDER.Add(edge, end.Oriented(TopAbs_REVERSED))
        _BUILDER.Range(edge, 0.0, 1.0)
        chain.append(edge)
        start = end
    return chain


def _breaks(edge: TopoDS_Edge, count: int) -> list[float]:
    """The native parameters where the edge's pieces meet (first, the interior knots, last)."""
    curve = convert.from_occt(edge)
    first, last = BRep_Tool.Range_s(edge)
    if isinstance(curve, BezierCurve):
        inner: list[float] = []
    else:
        inner = sorted({float(k) for k in curve.knots if first < float(k) < last})
    result = [first, *inner, last]
    if len(result) != count + 1:
        raise PolarcadError(f"expected {count + 1} breakpoints for {count} pieces, got {len(result)}")
    return result


def _restricted(curve: Any, t0: float, t1: float) -> Geom2d_BSplineCurve | None:
    """The 2D curve on [t0, t1] reparametrized affinely to [0, 1], or None if its kind does not allow it exactly."""
    if not isinstance(curve, (Geom2d_Line, Geom2d_BSplineCurve)):
        return None
    spline = Geom2dConvert.CurveToBSplineCurve_s(Geom2d_TrimmedCurve(curve, t0, t1))
    knots = [spline.Knot(i) for i in range(1, spline.NbKnots() + 1)]
    scaled = [(k - t0) / (t1 - t0) for k in knots]
    scaled[0], scaled[-1] = 0.0, 1.0
    spline.SetKnots(compat.real_array(scaled))
    return spline


def _in_period(piece: TopoDS_Edge, face: Any, starts: list[Any], tolerance: float) -> None:
    """Shift a projected pcurve by whole periods of a periodic surface so it starts where the original's span does.

    A projection may land in another period (u + 2 pi on a cylinder or torus):
    the face's wire would no longer close in its parameter plane.
    """
    surface = BRep_Tool.Surface_s(face)
    periods = (surface.UPeriod() if surface.IsUPeriodic() else 0.0, surface.VPeriod() if surface.IsVPeriodic() else 0.0)
    if periods == (0.0, 0.0):
        return
    oriented = [piece] if len(starts) == 1 else [piece, compat.as_edge(piece.Reversed())]
    curves = [BRep_Tool.CurveOnSurface_s(edge, face, 0.0, 0.0) for edge in oriented]
    for curve, start in zip(curves, starts, strict=True):
        found = curve.Value(0.0)
        shift = [round((want - got) / period) * period if period else 0.0
                 for want, got, period in ((start.X(), found.X(), periods[0]), (start.Y(), found.Y(), periods[1]))]
        if shift != [0.0, 0.0]:
            curve.Translate(gp_Vec2d(*shift))
    if len(curves) == 2:
        _BUILDER.UpdateEdge(piece, curves[0], curves[1], face, tolerance)
    else:
        _BUILDER.UpdateEdge(piece, curves[0], face, tolerance)


def _followed(curve: Any, t0: float, t1: float) -> Any:
    """A conic piece's pcurve: the original pcurve at the angle the piece's parameter s reaches, interpolated.

    A rational quadratic arc of half-angle a (weights 1, cos a, 1) reaches the
    angle m + 2 atan(tan(a / 2) (2 s - 1)) at s, m the middle angle
    (:mod:`polarcad.occt.convert`: the angle is exact at the ends and the
    middle). The original pcurve is sampled there (so the pcurve stays in the
    original's period), and interpolated by a cubic B-spline on [0, 1];
    ``ShapeFix_Edge::FixSameParameter`` then sets the tolerance it needs.
    """
    middle, half = (t0 + t1) / 2.0, (t1 - t0) / 2.0
    scale = math.tan(half / 2.0)
    points, parameters = _Point2dHArray(1, _SAMPLES), _RealHArray(1, _SAMPLES)
    for index in range(_SAMPLES):
        s = index / (_SAMPLES - 1)
        angle = t0 if index == 0 else t1 if index == _SAMPLES - 1 else middle + 2.0 * math.atan(scale * (2.0 * s - 1.0))
        points.SetValue(index + 1, curve.Value(angle))
        parameters.SetValue(index + 1, s)
    interpolation = Geom2dAPI_Interpolate(points, parameters, False, 1e-12)
    interpolation.Perform()
    return interpolation.Curve() if interpolation.IsDone() else None


def _add_pcurves(original: TopoDS_Edge, face: Any, chain: list[TopoDS_Edge], breaks: list[float], affine: bool) -> None:
    """Give every piece of ``chain`` its curve on ``face`` (see the module docstring).

    The face is taken FORWARD: OCCT's ``BRep_Tool::CurveOnSurface`` swaps a
    seam's two pcurves on a reversed face, ``BRep_Builder::UpdateEdge`` does not.
    """
    face = compat.as_face(face.Oriented(TopAbs_FORWARD))
    seam = BRep_Tool.IsClosed_s(original, face)
    curves = [BRep_Tool.CurveOnSurface_s(original, face, 0.0, 0.0)]
    if seam:
        curves.append(BRep_Tool.CurveOnSurface_s(compat.as_edge(original.Reversed()), face, 0.0, 0.0))
    tolerance = BRep_Tool.Tolerance_s(original)
    fixer = ShapeFix_Edge()
    conic = isinstance(convert.native_curve(original)[0], (Geom_Circle, Geom_Ellipse))
    planar = isinstance(BRep_Tool.Surface_s(face), Geom_Plane)  # OCCT projects a rational curve on a plane exactly
    for piece, t0, t1 in zip(chain, breaks[:-1], breaks[1:], strict=True):
        if affine:
            restricted = [_restricted(curve, t0, t1) for curve in curves]
        elif conic and not planar:
            restricted = [_followed(curve, t0, t1) for curve in curves]
        else:
            restricted = [None]
        if all(part is not None for part in restricted):
            if seam:
                _BUILDER.UpdateEdge(piece, restricted[0], restricted[1], face, tolerance)
            else:
                _BUILDER.UpdateEdge(piece, restricted[0], face, tolerance)
            _BUILDER.SameParameter(piece, False)  # ShapeFix measures the deviation (the original's too) and sets the tolerance
        else:
            fixer.FixAddPCurve(piece, face, seam)
            _in_period(piece, face, [curve.Value(t0) for curve in curves], tolerance)
            _BUILDER.SameParameter(piece, False)
    for piece in chain:
        if not BRep_Tool.SameParameter_s(piece):
            fixer.FixSameParameter(piece)


def _faces_of_edges(shape: TopoDS_Shape) -> Any:
    found = _EdgeFaces()
    TopExp.MapShapesAndAncestors_s(shape, TopAbs_EDGE, TopAbs_FACE, found)
    return found


def _replace_edges(part: TopoDS_Shape, result: Rebuilt) -> tuple[TopoDS_Shape, list[TopoDS_Edge]]:
    """``part`` with every convertible curve edge replaced by its chain of pieces, and all the pieces."""
    reshape = BRepTools_ReShape()
    found = _faces_of_edges(part)
    every = compat.shape_map()
    TopExp.MapShapes_s(part, TopAbs_EDGE, every)
    all_pieces: list[TopoDS_Edge] = []
    for index in range(1, every.Extent() + 1):
        edge = compat.as_edge(every.FindKey(index).Oriented(TopAbs_FORWARD))
        if BRep_Tool.Degenerated_s(edge):
            continue
        try:
            pieces = edges.bezier_pieces(edge)
            breaks = _breaks(edge, len(pieces))
        except PolarcadError:
            result.unconverted_edges += 1
            continue
        first, last = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
        chain = piece_chain(pieces, first, last, BRep_Tool.Tolerance_s(edge))
        affine = isinstance(convert.native_curve(edge)[0], _AFFINE)
        for face in found.FindFromKey(edge) if found.Contains(edge) else []:
            _add_pcurves(edge, compat.as_face(face), chain, breaks, affine)
        reshape.Replace(edge, compound(chain))
        all_pieces.extend(chain)
        result.replaced_edges += 1
        result.pieces += len(chain)
    return _reordered(reshape.Apply(part)), all_pieces


def _reordered(shape: TopoDS_Shape) -> TopoDS_Shape:
    """``shape`` with the edges of every face's wires in connection order (``ShapeFix_Wire::FixReorder`` only).

    ``BRepTools_ReShape`` puts an edge's pieces where the edge was in the order
    of the edge's own direction; where a wire runs the edge reversed, its pieces
    must come last to first. Nothing is moved: edges are only reordered.
    """
    reshape = BRepTools_ReShape()
    faces = TopExp_Explorer(shape, TopAbs_FACE)
    while faces.More():
        face = compat.as_face(faces.Current())
        wires = TopExp_Explorer(face, TopAbs_WIRE)
        while wires.More():
            wire = _wire_cast(wires.Current())
            if ShapeAnalysis_Wire(wire, face, CONFUSION).CheckOrder():
                fixer = ShapeFix_Wire(wire, face, CONFUSION)
                if fixer.FixReorder():
                    reshape.Replace(wire, fixer.Wire())
            wires.Next()
        faces.Next()
    return reshape.Apply(shape)


def _parts(shape: TopoDS_Shape) -> Iterator[TopoDS_Shape]:
    """The top-level solids, shells, faces and loose edges of ``shape`` (compounds opened), with their locations."""
    if shape.ShapeType() != TopAbs_COMPOUND:
        yield shape
        return
    iterator = TopoDS_Iterator(shape)
    while iterator.More():
        yield from _parts(iterator.Value())
        iterator.Next()


def _count(shape: TopoDS_Shape, kind: Any) -> int:
    found = compat.shape_map()
    TopExp.MapShapes_s(shape, kind, found)
    return int(found.Extent())


def _rebuild_part(part: TopoDS_Shape, result: Rebuilt) -> TopoDS_Shape:
    """One top-level part rebuilt in its own frame, or the original if the rebuilt one is not valid."""
    location = part.Location()
    local = part.Located(TopLoc_Location())
    before = (result.replaced_edges, result.pieces)
    rebuilt, pieces = _replace_edges(local, result)
    BRepLib.UpdateTolerances_s(rebuilt, False)
    if part.ShapeType() in (TopAbs_SOLID, TopAbs_SHELL, TopAbs_FACE) and not BRepCheck_Analyzer(rebuilt).IsValid():
        result.replaced_edges, result.pieces = before
        result.invalid += 1
        result.wireframe.extend(piece.Located(location) for piece in pieces)
        return part
    return rebuilt.Located(location)


def bezierize_shape(shape: TopoDS_Shape) -> Rebuilt:
    """``shape`` with every curve edge replaced by its exact Bezier pieces, solids, shells and faces kept.

    See the module docstring for how pieces, vertices and pcurves are made,
    and when a part is kept as it was.

    Parameters
    ----------
    shape : TopoDS_Shape
        Any shape: solids, shells, faces, wires, loose edges, compounds of them.

    Returns
    -------
    Rebuilt
        The rebuilt shape, the wireframe of the parts kept as they were, and the counts.

    Examples
    --------
    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> from OCP.BRep import BRep_Tool
    >>> from OCP.TopAbs import TopAbs_EDGE
    >>> from OCP.TopExp import TopExp_Explorer
    >>> from polarcad.occt import compat
    >>> rebuilt = bezierize_shape(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
    >>> edge = compat.as_edge(TopExp_Explorer(rebuilt.shape, TopAbs_EDGE).Current())
    >>> type(BRep_Tool.Curve_s(edge, 0.0, 0.0)).__name__
    'Geom_BezierCurve'
    """
    if not isinstance(shape, TopoDS_Shape) or shape.IsNull():
        raise UnsupportedCurveError(f"bezierize_shape takes a non-null TopoDS_Shape, got {type(shape).__name__}")
    result = Rebuilt(shape)
    parts = [_rebuild_part(part, result) for part in _parts(shape)]
    result.shape = parts[0] if len(parts) == 1 and shape.ShapeType() != TopAbs_COMPOUND else compound(parts)
    result.kept_solids = _count(result.shape, TopAbs_SOLID)
    result.kept_shells = _count(result.shape, TopAbs_SHELL)
    result.kept_faces = _count(result.shape, TopAbs_FACE)
    return result


def bezierize_file(source: str, target: str, uncertainty_mm: float | None = None) -> dict[str, Any]:
    """Read the STEP file ``source``, write its shapes with exact Bezier edges to ``target``; the counts.

    ``uncertainty_mm`` (millimetres), when given, is the length uncertainty the
    output declares (converted to the unit its numbers are in): the source's,
    so that the output is judged by the same tolerance as its source.

    The file is read as :func:`polarcad.import_step` reads it (in its own
    unit), rebuilt by :func:`bezierize_shape` and written losslessly by
    :func:`polarcad.occt.step.export_step`: the rebuilt shape, and next to it
    the Bezier wireframe of any part kept as it was. This runs in the calling
    process; :func:`polarcad.tools.workflows.bezierize_step` runs it in a child
    process with a time limit (``python -m polarcad.occt.rebuild SOURCE TARGET``).

    Returns
    -------
    dict
        The counts of :class:`Rebuilt` (``solids``, ``shells``, ``faces``,
        ``replaced_edges``, ``pieces``, ``unconverted_edges``, ``invalid``,
        ``wireframe_pieces``) and its ``summary`` line.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder
    >>> from polarcad.occt.step import export_step
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = export_step(BRepPrimAPI_MakeCylinder(1.0, 2.0).Shape(), pathlib.Path(folder) / "in.step")
    ...     bezierize_file(str(source), str(pathlib.Path(folder) / "out.step"))["summary"]
    '1 solid, 1 shell, 3 faces kept; 3 edges replaced by 9 exact Bezier pieces'
    """
    from polarcad.occt.step import export_step
    from polarcad.occt.step.child import _load, kept_unit
    from polarcad.occt.step.records import LENGTH_UNITS

    reader, unit_mm, _ = _load(source)
    if reader.NbShapes() == 0:
        raise StepError(f"{source} has no shape to cut into Bezier pieces: expected solids, faces or curve edges, got none")
    rebuilt = bezierize_shape(reader.OneShape())
    if rebuilt.replaced_edges == 0 and not rebuilt.wireframe:
        raise StepError(f"{source} has no curve edge to cut into Bezier pieces: expected at least one, got none")
    unit = kept_unit(unit_mm)  # the numbers' unit: the same size
    uncertainty = None if uncertainty_mm is None else uncertainty_mm / LENGTH_UNITS[unit][1]
    export_step([rebuilt.shape, *rebuilt.wireframe], target, unit=unit, uncertainty=uncertainty)
    return {
        "solids": rebuilt.kept_solids,
        "shells": rebuilt.kept_shells,
        "faces": rebuilt.kept_faces,
        "replaced_edges": rebuilt.replaced_edges,
        "pieces": rebuilt.pieces,
        "unconverted_edges": rebuilt.unconverted_edges,
        "invalid": rebuilt.invalid,
        "wireframe_pieces": len(rebuilt.wireframe),
        "summary": rebuilt.summary(),
    }


def _main(arguments: Sequence[str]) -> int:
    """``python -m polarcad.occt.rebuild SOURCE TARGET [UNCERTAINTY_MM]``: one JSON line, the counts or the error."""
    try:
        uncertainty = float(arguments[2]) if len(arguments) > 2 else None
        answer: dict[str, Any] = {"status": "ok", "data": bezierize_file(arguments[0], arguments[1], uncertainty)}
    except PolarcadError as error:
        answer = {"status": "error", "class": type(error).__name__, "message": str(error)}
    except Exception as error:
        answer = {"status": "error", "class": "StepError", "message": f"OCCT failed: {type(error).__name__}: {error}"}
    print(json.dumps(answer))
    return 0


if __name__ == "__main__":  # pragma: no cover - run in a child process by bezierize_step
    sys.exit(_main(sys.argv[1:]))
