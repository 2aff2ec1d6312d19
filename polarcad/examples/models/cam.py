"""A disc cam whose outline is made of rational Bezier pieces: base circle, rise, dwell, fall (build123d)."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.examples import Model

import math

STACK = "build123d"
NAME = "cam"


def _arc(radius: float, start: float, end: float):
    import polarcad

    half = (end - start) / 2
    middle = (start + end) / 2
    shoulder = radius / math.cos(half)
    return polarcad.BezierCurve(
        [
            [radius * math.cos(start), radius * math.sin(start)],
            [shoulder * math.cos(middle), shoulder * math.sin(middle)],
            [radius * math.cos(end), radius * math.sin(end)],
        ],
        weights=[1.0, math.cos(half), 1.0],
    )


def build(base: float = 20.0, lift: float = 8.0, thickness: float = 6.0, bore: float = 5.0) -> Model:
    """Base-circle arcs and a rational nose arc, joined by cubic rise and fall pieces; extruded, with a bore."""
    from build123d import Cylinder, Face, Wire, extrude

    import polarcad
    from polarcad.build123d import to_edge
    from polarcad.examples import Model

    nose = base + lift
    dwell = _arc(nose, math.radians(-25), math.radians(25))
    base_arc = _arc(base, math.radians(150), math.radians(210))
    rise_start, fall_end = _arc(base, math.radians(210), math.radians(270)), _arc(base, math.radians(90), math.radians(150))

    def blend(p0, t0, p3, t3):
        p0, p3 = [float(x) for x in p0], [float(x) for x in p3]
        reach = math.dist(p0, p3) / 3
        inner = [[p0[0] + reach * t0[0], p0[1] + reach * t0[1]], [p3[0] - reach * t3[0], p3[1] - reach * t3[1]]]
        return polarcad.BezierCurve([p0, *inner, p3])

    def tangent(curve, end):
        points = curve.points
        vector = points[-1] - points[-2] if end else points[1] - points[0]
        return vector / math.hypot(*vector)

    rise = blend(rise_start.points[-1], tangent(rise_start, True), dwell.points[0], tangent(dwell, False))
    fall = blend(dwell.points[-1], tangent(dwell, True), fall_end.points[0], tangent(fall_end, False))
    outline = [rise_start, rise, dwell, fall, fall_end, base_arc]
    profile = Face(Wire([to_edge(piece) for piece in outline]))
    cam = extrude(profile, amount=thickness) - Cylinder(bore, 4 * thickness)
    return Model(
        name=NAME,
        description=f"base circle {base}, lift {lift}: rational quadratic arcs (exact circles) and cubic rise/fall blends",
        curves=outline,
        shape=cam,
    )
