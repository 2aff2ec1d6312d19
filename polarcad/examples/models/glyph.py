"""Glyph outlines (build123d Text) cut into exact Bezier pieces, and the letters rebuilt from them."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.examples import Model

STACK = "build123d"
NAME = "glyph"


def build(text: str = "pc", size: float = 20.0, depth: float = 2.0) -> Model:
    """Every outline edge of the text becomes exact Bezier pieces; faces rebuilt from them and extruded."""
    from build123d import Face, Text, Wire, extrude

    from polarcad.build123d import bezier_edges, from_edge
    from polarcad.examples import Model

    sketch = Text(text, size)
    original = extrude(sketch, amount=depth, dir=(0, 0, 1))
    faces, curves = [], []
    for face in sketch.faces():
        wires = []
        for wire in [face.outer_wire(), *face.inner_wires()]:
            pieces = [piece for edge in wire.order_edges() for piece in bezier_edges(edge)]
            curves += [from_edge(piece) for piece in pieces]
            wires.append(Wire(pieces))
        faces.append(Face(wires[0], wires[1:]))
    rebuilt = extrude(faces[0] if len(faces) == 1 else faces[0].fuse(*faces[1:]), amount=depth, dir=(0, 0, 1))
    return Model(
        name=NAME,
        description=f"the outline of {text!r} ({size} units) as {len(curves)} exact Bezier pieces, letters rebuilt and extruded",
        curves=curves,
        shape=rebuilt,
        original=original,
    )
