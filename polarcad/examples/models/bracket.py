"""A CadQuery Workplane part drawn with polarcad's plugin methods: a bracket with rational-arc corners."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.examples import Model

STACK = "cadquery"
NAME = "bracket"


def build(width: float = 60.0, height: float = 40.0, corner: float = 10.0, thickness: float = 8.0, hole: float = 6.0) -> Model:
    """An outline of lines and exact quarter circles (bezier_segment with weights), extruded, with a hole."""
    import cadquery as cq

    import polarcad.cadquery  # noqa: F401 - registers Workplane.bezier_segment
    from polarcad.cadquery import from_edge
    from polarcad.examples import Model

    w, h, r = width / 2, height / 2, corner
    k = 2**-0.5
    sketch = (
        cq.Workplane("XY")
        .moveTo(-w + r, -h)
        .lineTo(w - r, -h)
        .bezier_segment([(w - r, -h), (w, -h), (w, -h + r)], weights=[1, k, 1])
        .lineTo(w, h - r)
        .bezier_segment([(w, h - r), (w, h), (w - r, h)], weights=[1, k, 1])
        # the top edge: a polynomial quadratic arch, drawn whole (its parameters [0, 1]), rising r above the edge
        .bezier_segment([(w - r, h), (0, h + 2 * r), (-w + r, h)], start=0.0, end=1.0)
        .bezier_segment([(-w + r, h), (-w, h), (-w, h - r)], weights=[1, k, 1])
        .lineTo(-w, -h + r)
        .bezier_segment([(-w, -h + r), (-w, -h), (-w + r, -h)], weights=[1, k, 1])
        .close()
    )
    part = sketch.extrude(thickness).faces(">Z").workplane().hole(hole)
    curves = [from_edge(edge) for edge in part.edges("%BEZIER").vals()]
    return Model(
        name=NAME,
        description=f"{width} x {height} bracket, corners of radius {corner} as exact rational quarter circles, a {hole} hole",
        curves=curves,
        shape=part.val(),
    )
