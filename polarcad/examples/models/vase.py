"""A vase revolved from a profile of trimmed Bezier segments (build123d)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.examples import Model

STACK = "build123d"
NAME = "vase"


def build(height: float = 120.0, belly: float = 38.0, neck: float = 14.0, lip: float = 22.0, foot: float = 26.0) -> Model:
    """Revolve a profile whose side is two pieces of one cubic, cut at its parameters 0.15 .. 0.55 .. 0.95."""
    from build123d import Axis, Edge, Face, Wire, revolve

    import polarcad
    from polarcad.build123d import to_edge
    from polarcad.examples import Model

    side = [[foot, 0.0, -10.0], [belly * 1.9, 0.0, height * 0.25], [neck * 0.2, 0.0, height * 0.8], [lip, 0.0, height * 1.1]]
    cuts = (0.15, 0.55, 0.95)
    curve = polarcad.BezierCurve(side)
    lower, upper = (
        curve.segment(cuts[0], cuts[1]),
        curve.segment(cuts[1], cuts[2]),
    )
    bottom, top = lower.points[0].tolist(), upper.points[-1].tolist()
    profile = Wire(
        [
            to_edge(lower),
            to_edge(upper),
            Edge.make_line(top, (0.0, 0.0, top[2])),
            Edge.make_line((0.0, 0.0, top[2]), (0.0, 0.0, bottom[2])),
            Edge.make_line((0.0, 0.0, bottom[2]), bottom),
        ]
    )
    vase = revolve(Face(profile), Axis.Z)
    return Model(
        name=NAME,
        description=f"a cubic side profile cut at its parameters {cuts} into two exact pieces, revolved about Z",
        curves=[lower, upper],
        shape=vase,
    )
