"""Three real parts in each CAD stack, built the way that stack's users build them, for the framework comparisons.

- a filleted box, 10 x 8 x 6: vertical edges r = 2, then the top edges r = 2.5
  (the corner blends are B-spline surfaces: B-spline edges beside the circles)
  and the bottom edges r = 1 (tori: more circles);
- a mirrored part: an asymmetric L-shaped block with a spline side, two edges
  filleted and one chamfered, mirrored across the YZ plane (mirroring reverses
  orientation: build123d issue 1180's case);
- a revolved part: a profile of a line, an arc and a spline revolved 270
  degrees about Z (circles, seam-free partial revolution, B-splines);

each also moved by a rigid motion (its edges then carry a ``Location``, which
CadQuery's ``Edge.trim`` drops). A part's size is its bounding-box diagonal.
Each builder returns the stack's solid; :func:`parts` gives them by name.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

NAMES = ["filleted box", "mirrored part", "revolved part", "moved filleted box"]
PROFILE = [(0, 0), (6, 0), (6, 2), (2, 2)]  # then a spline from (2, 2) up to (1.5, 5), then (0, 5) and back to (0, 0)
SPLINE = [(2, 2), (2.6, 3.2), (1.5, 5)]
REVOLVED = {"line": [(1, 0), (4, 0)], "arc": [(4, 0), (5, 1.5), (4, 3)], "spline": [(4, 3), (3, 4), (2, 3.5), (1, 5)]}
MOTION = ((5.0, -3.0, 2.0), (1.0, 1.0, 1.0), 30.0)  # translate, then rotate 30 degrees about (1, 1, 1)


def _build123d_parts() -> dict[str, Any]:
    import build123d as bd

    box = bd.fillet(bd.Box(10, 8, 6).edges().filter_by(bd.Axis.Z), 2)
    box = bd.fillet(box.edges().group_by(bd.Axis.Z)[-1], 2.5)
    box = bd.fillet(box.edges().group_by(bd.Axis.Z)[0], 1)

    with bd.BuildPart() as block:
        with bd.BuildSketch(bd.Plane.XZ):
            with bd.BuildLine():
                bd.Polyline(*PROFILE)
                bd.Spline(*SPLINE)
                bd.Polyline(SPLINE[-1], (0, 5), (0, 0))
            bd.make_face()
        bd.extrude(amount=4)
        bd.fillet(block.edges().filter_by(bd.Axis.Y).group_by(bd.Axis.X)[-1], 0.8)
        bd.chamfer(block.edges().filter_by(bd.Axis.Y).group_by(bd.Axis.Z)[-1].sort_by(bd.Axis.X)[0], 0.5)  # the top edge at x = 0
    mirrored = bd.mirror(block.part, about=bd.Plane.YZ)

    with bd.BuildPart() as turned:
        with bd.BuildSketch(bd.Plane.XZ):
            with bd.BuildLine():
                bd.Line(*REVOLVED["line"])
                bd.ThreePointArc(*REVOLVED["arc"])
                bd.Spline(*REVOLVED["spline"])
                bd.Line(REVOLVED["spline"][-1], REVOLVED["line"][0])
            bd.make_face()
        bd.revolve(axis=bd.Axis.Z, revolution_arc=270)

    (x, y, z), axis, angle = MOTION
    motion = bd.Location((x, y, z)) * bd.Location((0, 0, 0), axis, angle)
    return {"filleted box": box, "mirrored part": mirrored, "revolved part": turned.part, "moved filleted box": box.moved(motion)}


def _cadquery_parts() -> dict[str, Any]:
    import cadquery as cq

    box = cq.Workplane().box(10, 8, 6).edges("|Z").fillet(2).edges(">Z").fillet(2.5).faces("<Z").edges().fillet(1).val()

    block = (
        cq.Workplane("XZ")
        .polyline(PROFILE)
        .spline(SPLINE[1:], includeCurrent=True)
        .polyline([SPLINE[-1], (0, 5), (0, 0)])
        .close()
        .extrude(4)
    )
    block = block.edges("|Y").edges(">X").fillet(0.8)
    block = block.edges(cq.selectors.NearestToPointSelector((0.0, -2.0, 5.0))).chamfer(0.5)  # the top edge at x = 0
    mirrored = block.val().mirror("YZ")

    line, arc, spline = REVOLVED["line"], REVOLVED["arc"], REVOLVED["spline"]
    turned = (
        cq.Workplane("XZ")
        .moveTo(*line[0])
        .lineTo(*line[1])
        .threePointArc(arc[1], arc[2])
        .spline(spline[1:], includeCurrent=True)
        .close()
        .revolve(270, (0, 0, 0), (0, 1, 0))
        .val()
    )

    (x, y, z), axis, angle = MOTION
    motion = cq.Location(cq.Vector(x, y, z)) * cq.Location(cq.Vector(0, 0, 0), cq.Vector(*axis), angle)
    return {"filleted box": box, "mirrored part": mirrored, "revolved part": turned, "moved filleted box": box.moved(motion)}


_BUILDERS: dict[str, Callable[[], dict[str, Any]]] = {"build123d": _build123d_parts, "cadquery": _cadquery_parts}
_MADE: dict[str, dict[str, Any]] = {}


def parts(stack: str) -> dict[str, Any]:
    """The stack's parts by name (built once per session): its own solids."""
    if stack not in _MADE:
        _MADE[stack] = _BUILDERS[stack]()
    return _MADE[stack]


def size(part: Any) -> float:
    """The part's size: its bounding box's diagonal (OCCT's tight box, the stack's own wrapper unwrapped)."""
    from OCP.Bnd import Bnd_Box
    from OCP.BRepBndLib import BRepBndLib

    box = Bnd_Box()
    BRepBndLib.AddOptimal_s(part.wrapped, box, False, False)
    low, high = box.CornerMin(), box.CornerMax()
    return math.dist((low.X(), low.Y(), low.Z()), (high.X(), high.Y(), high.Z()))
