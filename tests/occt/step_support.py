"""STEP files for the tests: lossless ones, OCCT default-writer ones, and seeded defects that BRepCheck passes.

OCP is imported inside the functions: this module is imported (for doctests) where OCP is absent too.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import polarcad

REAL = re.compile(r"(?<![\w.#$])[+-]?\d+\.\d*(?:[eE][+-]?\d+)?")


def data_reals(text: str) -> list[str]:
    """Every REAL token of the DATA section (strings removed)."""
    data = text[text.index("DATA;") :]
    return REAL.findall(re.sub(r"'(?:[^']|'')*'", "''", data))


def significant_digits(token: str) -> int:
    mantissa = re.split("[eE]", token.lstrip("+-"))[0]
    return len(mantissa.replace(".", "").lstrip("0"))


def geom_data(edge) -> tuple[np.ndarray, np.ndarray | None, np.ndarray | None]:
    """Poles, weights and the full knot vector of an edge's curve, read with plain OCP calls."""
    from OCP.BRep import BRep_Tool
    from OCP.Geom import Geom_BSplineCurve

    geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    count = geom.NbPoles()
    poles = np.array([[geom.Pole(i).X(), geom.Pole(i).Y(), geom.Pole(i).Z()] for i in range(1, count + 1)])
    weights = np.array([geom.Weight(i) for i in range(1, count + 1)]) if geom.IsRational() else None
    knots = None
    if isinstance(geom, Geom_BSplineCurve):
        knots = np.array([geom.Knot(i) for i in range(1, geom.NbKnots() + 1) for _ in range(geom.Multiplicity(i))])
    return poles, weights, knots


def default_writer(shape, path: Path) -> Path:
    """Write with OCCT's plain STEPControl_Writer (12 decimals), its messages silenced."""
    from OCP.Message import Message, Message_Gravity
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

    printers = list(Message.DefaultMessenger_s().Printers())
    levels = [printer.GetTraceLevel() for printer in printers]
    for printer in printers:
        printer.SetTraceLevel(Message_Gravity.Message_Fail)
    try:
        writer = STEPControl_Writer()
        writer.Transfer(shape, STEPControl_AsIs)
        writer.Write(str(path))
    finally:
        for printer, level in zip(printers, levels, strict=True):
            printer.SetTraceLevel(level)
    return path


def compound(shapes):
    from polarcad.occt.helpers import compound as make_compound

    return make_compound(shapes)


def same_bits(curve, points: np.ndarray, weights: np.ndarray | None, knots: np.ndarray | None = None) -> None:
    """The curve's points, weights (and knots) are exactly these float64s, bit for bit."""
    padded = np.zeros((len(curve.points), 3))
    padded[:, : curve.dim] = curve.points
    assert padded.tobytes() == np.asarray(points, dtype=float).tobytes()
    if weights is None:
        assert curve.weights is None
    else:
        assert np.asarray(curve.weights, dtype=float).tobytes() == np.asarray(weights, dtype=float).tobytes()
    if knots is not None:
        assert np.asarray(curve.knots, dtype=float).tobytes() == np.asarray(knots, dtype=float).tobytes()


def wiggly_curves() -> list[polarcad.BezierCurve | polarcad.BSplineCurve]:
    """Curves whose coordinates need 17 digits: a degree-25 Bezier, a rational one, a rational B-spline."""
    rng = np.random.default_rng(20240)
    bezier = polarcad.BezierCurve(rng.uniform(-1.0, 1.0, (26, 3)) * 123.456)
    rational = polarcad.BezierCurve(rng.uniform(-1.0, 1.0, (5, 3)), rng.uniform(0.3, 3.0, 5))
    knots = [0.1] * 4 + [0.35, 2.0 / 3.0, 1.7] + [2.3] * 4
    spline = polarcad.BSplineCurve(rng.uniform(-1e3, 1e3, (7, 3)), knots, rng.uniform(0.3, 3.0, 7))
    return [bezier, rational, spline]


def nan_pole_file(path: Path):
    """A Bezier edge with a NaN pole, built with OCP directly and written by OCCT's default writer."""
    from polarcad.occt import compat

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.Geom import Geom_BezierCurve

    geom = Geom_BezierCurve(compat.point_array(np.array([[0.0, 0.0, 0.0], [np.nan, 1.0, 0.0], [2.0, 0.0, 0.0]])))
    edge = BRepBuilderAPI_MakeEdge(geom, 0.0, 1.0).Edge()
    default_writer(edge, path)
    return edge


def negative_weight_file(path: Path) -> Path:
    """A lossless file of a rational curve whose middle weight is then made negative in the text."""
    polarcad.export_step(
        polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]], [1.0, 0.5, 1.0]), path
    )
    text = path.read_text()
    weight = re.compile(r"(?<![\d.E+-])0\.5(?![\dE])")  # the REAL 0.5 (shortest form), not a part of another number
    assert len(weight.findall(text)) == 1, text
    path.write_text(weight.sub("-0.5", text))
    return path


def vertex_gap_face(gap: float = 1e-4, tolerance: float = 1e-3):
    """A unit square face whose corner vertex is moved ``gap`` off both its edges, its tolerance set to ``tolerance``."""
    from polarcad.occt import edges

    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeWire
    from OCP.gp import gp_Pnt
    from OCP.TopExp import TopExp

    corners = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]
    sides = edges.to_topods_edges([polarcad.BezierCurve([corners[i], corners[(i + 1) % 4]]) for i in range(4)])
    wire = BRepBuilderAPI_MakeWire()
    for side in sides:
        wire.Add(side)
    face = BRepBuilderAPI_MakeFace(wire.Wire(), True).Face()
    BRep_Builder().UpdateVertex(TopExp.FirstVertex_s(sides[0]), gp_Pnt(gap, gap, 0.0), tolerance)
    return face


def degree_26_file(path: Path) -> Path:
    """A lossless degree-25 Bezier file whose B-spline entity is then edited to say degree 26."""
    curve = polarcad.BezierCurve(np.linspace(0.0, 1.0, 26)[:, None] * np.array([[1.0, 2.0, 0.5]]) ** 1.5)
    polarcad.export_step(curve, path)
    text = path.read_text()
    edited = re.sub(r"B_SPLINE_CURVE_WITH_KNOTS\('',25,", "B_SPLINE_CURVE_WITH_KNOTS('',26,", text, count=1)
    assert edited != text
    path.write_text(edited)
    return path


def kinked_curves(angle: float) -> list[polarcad.BezierCurve]:
    """Two cubics meeting at (1, 0, 0): the second leaves at ``angle`` radians from the first's direction."""
    first = polarcad.BezierCurve([[0.0, 0.0, 0.0], [0.3, 0.2, 0.0], [0.6, 0.0, 0.0], [1.0, 0.0, 0.0]])
    direction = np.array([np.cos(angle), np.sin(angle), 0.0])
    start = np.array([1.0, 0.0, 0.0])
    second = polarcad.BezierCurve([start, start + 0.4 * direction, [1.7, 0.3, 0.0], [2.0, 0.0, 0.0]])
    return [first, second]
