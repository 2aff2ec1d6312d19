"""The adapters against each framework's own calls, on real parts (tests/adapters/parts.py), in both stacks.

For every edge of a filleted box, a mirrored part and a revolved part (and the
box moved, so that its edges carry a Location), with the edge as found in the
solid (its orientation kept):

- ``trim`` with the framework's own convention (build123d: fractions of the arc
  length along the oriented edge; CadQuery: native parameters) ends where the
  framework's own ``Edge.trim`` ends, within ``FRAMEWORK`` x the part size,
  wherever the framework is consistent; where it is not (build123d on a reversed
  edge with start > end, CadQuery with u0 > u1 or on a moved edge), the
  difference is shown to be the framework's and the adapter is held to the exact
  reference instead;
- the piece is exact: its ends and samples are the edge's own OCCT curve
  (``Geom_Curve::Value``) at the native parameters, within ``ULPS`` ulps of the
  part size;
- the ordered edges of every face's outer wire chain end to start through
  ``from_edge`` and ``bezier_edges`` (the raw curves, ``oriented=False``, do not);
- a trimmed circle is a circle (kind, radius, centre, selectors, length r x angle);
- every position off an open edge, in every convention, is refused naming the range.

``python -m tests.adapters.test_semantics`` prints the measured figures.
"""

from __future__ import annotations

import itertools
import math
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np
import pytest

pytest.importorskip("OCP", reason="no CAD stack here: the adapters' framework comparisons run in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.occt import positions
from polarcad.occt.compat import as_face
from tests.adapters.parts import NAMES, parts, size

from OCP.BRep import BRep_Tool
from OCP.BRepTools import BRepTools, BRepTools_WireExplorer
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve
from OCP.TopAbs import TopAbs_REVERSED, TopAbs_VERTEX
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS

_as_vertex = getattr(TopoDS, "Vertex_s", None) or TopoDS.Vertex

EPS = sys.float_info.epsilon
FRAMEWORK = 1e-9
"""The issue's bound on adapter vs framework end points, in units of the part size."""
ULPS = 16
"""The bound on the adapter's piece vs the edge's own curve at the same native parameter, in ulps of the part size."""
FRACTIONS = [(0.25, 0.75), (0.0, 0.5), (0.1, 0.9), (0.75, 0.25)]


def xyz(point: Any) -> np.ndarray:
    return np.array([point.X(), point.Y(), point.Z()])


def located_curve(shape: Any) -> tuple[Any, float, float]:
    """The edge's OCCT curve with its Location applied, and its native range (the reference evaluator)."""
    first, last = BRep_Tool.Range_s(shape)
    return BRep_Tool.Curve_s(shape, 0.0, 0.0), first, last


def is_reversed(edge: Any) -> bool:
    return bool(edge.wrapped.Orientation() == TopAbs_REVERSED)


@dataclass(frozen=True)
class Framework:
    """One stack's own calls, as its users write them."""

    name: str
    module: ModuleType
    edges: Callable[[Any], list[Any]]
    faces: Callable[[Any], list[Any]]
    trim: Callable[[Any, float, float], Any]
    start: Callable[[Any], np.ndarray]
    end: Callable[[Any], np.ndarray]
    kind: Callable[[Any], str]
    radius: Callable[[Any], float]
    center: Callable[[Any], np.ndarray]
    length: Callable[[Any], float]
    circles: Callable[[list[Any]], list[Any]]
    wrap: Callable[[Any], Any]
    made: Callable[[], dict[str, Any]]
    """Edges the framework's own constructors make: a Bezier curve, an ellipse arc, a whole circle."""

    def positions(self, edge: Any) -> Iterator[tuple[float, float, float, float]]:
        """(fraction start, fraction end, start, end) in the framework's own convention for every pair of FRACTIONS."""
        first, last = BRep_Tool.Range_s(edge.wrapped)
        for s, e in FRACTIONS:
            if self.name == "build123d":
                yield s, e, s, e
            else:
                yield s, e, first + s * (last - first), first + e * (last - first)

    def wire(self, face: Any) -> list[Any]:
        """The face's outer wire's edges in wire order, oriented as the wire runs (BRepTools_WireExplorer), but degenerated ones."""
        explorer = BRepTools_WireExplorer(BRepTools.OuterWire_s(as_face(face.wrapped)), as_face(face.wrapped))
        found = []
        while explorer.More():
            if not BRep_Tool.Degenerated_s(explorer.Current()):  # a pole of a blend: a point, no curve
                found.append(self.wrap(explorer.Current()))
            explorer.Next()
        return found


def _build123d() -> Framework:
    bd = pytest.importorskip("build123d", reason="build123d is not installed here: its comparisons run in .venv/build123d")
    import polarcad.build123d

    return Framework(
        name="build123d",
        module=polarcad.build123d,
        edges=lambda part: list(part.edges()),
        faces=lambda part: list(part.faces()),
        trim=lambda edge, s, e: edge.trim(s, e),
        start=lambda edge: np.array(tuple(edge.start_point())),
        end=lambda edge: np.array(tuple(edge.end_point())),
        kind=lambda edge: edge.geom_type.name,
        radius=lambda edge: edge.radius,
        center=lambda edge: np.array(tuple(edge.arc_center)),
        length=lambda edge: edge.length,
        circles=lambda edges: list(bd.ShapeList(edges).filter_by(bd.GeomType.CIRCLE)),
        wrap=bd.Edge,
        made=lambda: {
            "BEZIER": bd.Edge.make_bezier((0, 0), (1, 2), (3, 1), (4, 3)),
            "ELLIPSE": bd.Edge.make_ellipse(3, 1.5, start_angle=20, end_angle=160),
            "whole circle": bd.Edge.make_circle(3),
        },
    )


def _cadquery() -> Framework:
    cq = pytest.importorskip("cadquery", reason="CadQuery is not installed here: its comparisons run in .venv/cadquery")
    import polarcad.cadquery

    return Framework(
        name="cadquery",
        module=polarcad.cadquery,
        edges=lambda part: part.Edges(),
        faces=lambda part: part.Faces(),
        trim=lambda edge, u0, u1: edge.trim(u0, u1),
        start=lambda edge: np.array(edge.startPoint().toTuple()),
        end=lambda edge: np.array(edge.endPoint().toTuple()),
        kind=lambda edge: edge.geomType(),
        radius=lambda edge: edge.radius(),
        center=lambda edge: np.array(edge.arcCenter().toTuple()),
        length=lambda edge: edge.Length(),
        circles=lambda edges: cq.Workplane().add(edges).edges("%CIRCLE").vals(),
        wrap=cq.Edge,
        made=lambda: {
            "BEZIER": cq.Edge.makeBezier([cq.Vector(*point) for point in [(0, 0, 0), (1, 2, 0), (3, 1, 0), (4, 3, 0)]]),
            "ELLIPSE": cq.Edge.makeEllipse(3, 1.5, angle1=20, angle2=160),
            "whole circle": cq.Edge.makeCircle(3),
        },
    )


FRAMEWORKS = {"build123d": _build123d, "cadquery": _cadquery}


@pytest.fixture(params=list(FRAMEWORKS))
def framework(request: pytest.FixtureRequest) -> Framework:
    return FRAMEWORKS[request.param]()


# --------------------------------------------------------------------------- the exact reference


def native_of(piece_geom: Any, a: float, b: float, t: float) -> float:
    """The native parameter of the edge's curve at the piece's parameter t (the piece runs from a to b).

    A Bezier piece lives on [0, 1] (``segment``); a B-spline piece keeps the
    native parameters, and so does a line or conic kept its kind; reversed
    (a > b), both run on the reversed parametrization (``ReversedParameter``:
    first + last - t for a B-spline, 2 pi - t for a circle, -t for a line).
    """
    if isinstance(piece_geom, Geom_BezierCurve):
        return a + t * (b - a)
    return t if a < b else piece_geom.ReversedParameter(t)


GAUSS = np.polynomial.legendre.leggauss(20)


def _spans(geom: Any, low: float, high: float, parts_per_span: int = 8) -> np.ndarray:
    """[low, high] cut at the curve's knots (B-splines), each span into equal parts: where the speed is smooth."""
    cuts = [low, high]
    if isinstance(geom, Geom_BSplineCurve):
        cuts += [knot for knot in (geom.Knot(i) for i in range(1, geom.NbKnots() + 1)) if low < knot < high]
    cuts = sorted(cuts)
    return np.unique(np.concatenate([np.linspace(left, right, parts_per_span + 1) for left, right in itertools.pairwise(cuts)]))


def _length(geom: Any, low: float, high: float) -> float:
    """Gauss-Legendre (20 nodes) of |C'(u)| over [low, high] (one smooth piece): float64-accurate, independent of polarcad."""
    nodes, weights = GAUSS
    half, middle = (high - low) / 2, (high + low) / 2
    return half * sum(weight * geom.DN(half * node + middle, 1).Magnitude() for node, weight in zip(nodes, weights, strict=True))


def fraction_parameter(geom: Any, first: float, last: float, fraction: float, reversed_: bool) -> float:
    """The native parameter at ``fraction`` of the arc length from the edge's start (its orientation applied).

    The exact reference for build123d's convention: composite Gauss-Legendre on
    the knot spans (each cut in 8), then Newton on the one piece that holds the
    target length (the speed |C'(u)| is the derivative of the length).
    """
    cuts = _spans(geom, first, last)
    lengths = np.array([_length(geom, left, right) for left, right in itertools.pairwise(cuts)])
    target = (1.0 - fraction if reversed_ else fraction) * lengths.sum()
    cumulative = np.concatenate([[0.0], np.cumsum(lengths)])
    index = int(min(np.searchsorted(cumulative, target, side="right") - 1, len(lengths) - 1))
    left, rest = cuts[index], target - cumulative[index]
    u = left + (cuts[index + 1] - left) * rest / lengths[index]
    for _ in range(30):
        step = (_length(geom, left, u) - rest) / geom.DN(u, 1).Magnitude()
        u -= step
        if abs(step) <= EPS * max(abs(first), abs(last)):
            break
    return u


def exact_ends(framework: Framework, edge: Any, start: float, end: float) -> np.ndarray:
    """Where the framework's convention puts ``start`` and ``end``, computed without polarcad (Geom_Curve::Value)."""
    geom, first, last = located_curve(edge.wrapped)
    if framework.name == "cadquery":  # native parameters
        return np.array([xyz(geom.Value(start)), xyz(geom.Value(end))])
    return np.array([xyz(geom.Value(fraction_parameter(geom, first, last, f, is_reversed(edge)))) for f in (start, end)])


def piece_deviation(edge: Any, piece: Any, a: float, b: float) -> float:
    """max |piece(t) - edge's curve(native u)| over the piece's ends and 7 samples (the Geom curves' Value)."""
    geom, _, _ = located_curve(edge.wrapped)
    piece_geom, low, high = located_curve(piece.wrapped)
    worst = 0.0
    for t in np.linspace(low, high, 9):
        worst = max(worst, float(np.linalg.norm(xyz(piece_geom.Value(t)) - xyz(geom.Value(native_of(piece_geom, a, b, t))))))
    ends = [xyz(piece_geom.Value(low)), xyz(piece_geom.Value(high))]
    return max(worst, *(float(np.linalg.norm(end - xyz(geom.Value(u)))) for end, u in zip(ends, (a, b), strict=True)))


def curved(framework: Framework, part: Any) -> list[Any]:
    return [edge for edge in framework.edges(part) if framework.kind(edge) != "LINE"]


# --------------------------------------------------------------------------- the framework's convention


@dataclass
class Comparison:
    """What one (edge, start, end) gave: the adapter's and the framework's end points, and why they may differ."""

    ours: np.ndarray
    theirs: np.ndarray
    exact: np.ndarray
    why: str  # "" where the framework is consistent


def compare(framework: Framework, edge: Any, s: float, e: float, start: float, end: float) -> Comparison:
    """The adapter's trim (default convention) and the framework's own, at the same positions."""
    ours = framework.module.trim(edge, start, end)
    theirs = framework.trim(edge, start, end)
    exact = exact_ends(framework, edge, start, end)
    pair = np.array([framework.start(ours), framework.end(ours)])
    other = np.array([framework.start(theirs), framework.end(theirs)])
    why = ""
    if framework.name == "build123d" and is_reversed(edge) and s > e:
        why = "build123d on a reversed edge with start > end gives the piece from end to start"
        other = other[::-1]
    elif framework.name == "cadquery" and not edge.wrapped.Location().IsIdentity():
        why = "CadQuery's Edge.trim drops the edge's Location"
    elif framework.name == "cadquery" and s > e and framework.kind(edge) not in ("CIRCLE", "ELLIPSE"):
        why = "CadQuery's Edge.trim with u0 > u1 gives the piece from u1 to u0"
        other = other[::-1]
    return Comparison(pair, other, exact, why)


def comparisons(framework: Framework, name: str, curved_only: bool = True) -> Iterator[tuple[Any, Comparison]]:
    part = parts(framework.name)[name]
    for edge in curved(framework, part) if curved_only else framework.edges(part):
        for s, e, start, end in framework.positions(edge):
            yield edge, compare(framework, edge, s, e, start, end)


def framework_error(found: Comparison, scale: float) -> float:
    """How far the framework's own trim ends from the exact reference, where the adapter's is exact (units: part size)."""
    return float(np.linalg.norm(found.theirs - found.exact, axis=1).max()) / scale


@pytest.mark.parametrize("name", NAMES)
def test_trim_in_the_frameworks_convention_ends_where_the_frameworks_trim_ends(framework: Framework, name: str) -> None:
    scale = size(parts(framework.name)[name])
    within = 0
    for edge, found in comparisons(framework, name, curved_only=False):
        assert np.abs(found.ours - found.exact).max() <= ULPS * EPS * scale, (framework.kind(edge), found)
        gap = float(np.linalg.norm(found.ours - found.theirs, axis=1).max())
        if "Location" in found.why:  # the framework's piece is the unmoved edge's: far from the edge itself
            assert gap > 1e-3 * scale
        elif gap > FRAMEWORK * scale:  # the framework's arc length (GCPnts_AbscissaPoint) is off: the difference is all its own
            assert framework.name == "build123d" and framework.kind(edge) == "BSPLINE", (framework.kind(edge), found)
            assert framework_error(found, scale) >= gap / scale - ULPS * EPS
        else:
            within += 1
    assert within > 0 or (framework.name == "cadquery" and name.startswith("moved"))  # there every edge carries a Location


def test_cadquery_trims_an_unmoved_edge_like_the_adapter(framework: Framework) -> None:
    """The moved box's deviation is CadQuery's dropped Location: its trim equals its trim of the unmoved edge."""
    if framework.name != "cadquery":
        pytest.skip("CadQuery's Location bug only")
    moved, unmoved = (framework.edges(parts("cadquery")[name]) for name in ("moved filleted box", "filleted box"))
    scale = size(parts("cadquery")["filleted box"])
    for here, there in zip(moved, unmoved, strict=True):
        for _, _, start, end in framework.positions(here):
            theirs, reference = framework.trim(here, start, end), framework.trim(there, start, end)
            assert np.linalg.norm(framework.start(theirs) - framework.start(reference)) <= FRAMEWORK * scale
            assert np.linalg.norm(framework.end(theirs) - framework.end(reference)) <= FRAMEWORK * scale


@pytest.mark.parametrize("name", NAMES)
def test_the_adapters_pieces_are_the_edges_own_curve(framework: Framework, name: str) -> None:
    part = parts(framework.name)[name]
    scale = size(part)
    by = framework.module.trim.__kwdefaults__["by"]
    for edge in framework.edges(part):
        for _, _, start, end in framework.positions(edge):
            piece = framework.module.trim(edge, start, end)
            assert piece.wrapped.Orientation() != TopAbs_REVERSED
            a, b = positions.native_parameters(edge.wrapped, start, end, by=by)
            assert piece_deviation(edge, piece, a, b) <= ULPS * EPS * scale, (framework.kind(edge), start, end)


def test_the_frameworks_own_positions_are_the_exact_ones_on_lines_and_circles(framework: Framework) -> None:
    """Arc length is proportional to the native parameter on lines and circles: the fractions' native parameters exactly."""
    part = parts(framework.name)["filleted box"]
    by = framework.module.trim.__kwdefaults__["by"]
    for edge in framework.edges(part):
        if framework.kind(edge) not in ("LINE", "CIRCLE"):
            continue
        first, last = BRep_Tool.Range_s(edge.wrapped)
        for s, e, start, end in framework.positions(edge):
            expected = [last - f * (last - first) if is_reversed(edge) else first + f * (last - first) for f in (s, e)]
            if framework.name == "cadquery":  # native parameters name places whatever the orientation
                expected = [first + f * (last - first) for f in (s, e)]
            found = positions.native_parameters(edge.wrapped, start, end, by=by)
            assert np.abs(np.array(found) - expected).max() <= 8 * EPS * max(abs(first), abs(last), math.pi)


def test_cadquery_goes_the_long_way_round_a_circle_for_u0_above_u1(framework: Framework) -> None:
    """CadQuery's Edge.trim(u0, u1) with u0 > u1 on a circle is the complementary arc; the adapter's the reversed short one."""
    if framework.name != "cadquery":
        pytest.skip("CadQuery's circle trim only")
    for edge in framework.edges(parts("cadquery")["filleted box"]):
        if framework.kind(edge) != "CIRCLE":
            continue
        first, last = BRep_Tool.Range_s(edge.wrapped)
        u0, u1 = first + 0.75 * (last - first), first + 0.25 * (last - first)
        ours, theirs = framework.module.trim(edge, u0, u1), framework.trim(edge, u0, u1)
        radius = framework.radius(edge)
        assert abs(framework.length(ours) - radius * (u0 - u1)) <= 8 * EPS * radius * math.pi
        assert abs(framework.length(theirs) - radius * (2 * math.pi - (u0 - u1))) <= 8 * EPS * radius * math.pi


# --------------------------------------------------------------------------- CadQuery's mode=, build123d's points


def test_cadquery_mode_length_is_the_fraction_of_arc_length(framework: Framework) -> None:
    if framework.name != "cadquery":
        pytest.skip("CadQuery's positionAt modes only")
    part = parts("cadquery")["revolved part"]
    scale = size(part)
    for edge in curved(framework, part):
        geom, first, last = located_curve(edge.wrapped)
        by_mode = framework.module.trim(edge, 0.25, 0.75, mode="length")
        by_name = framework.module.trim(edge, 0.25, 0.75, by="fraction")
        ends = np.array([framework.start(by_mode), framework.end(by_mode)])
        assert ends.tobytes() == np.array([framework.start(by_name), framework.end(by_name)]).tobytes()
        exact = [xyz(geom.Value(fraction_parameter(geom, first, last, f, is_reversed(edge)))) for f in (0.25, 0.75)]
        assert np.abs(ends - exact).max() <= ULPS * EPS * scale
        if framework.kind(edge) == "CIRCLE":  # positionAt's arc length is exact there (numerical on B-splines: GCPnts)
            # positionAt measures from the curve's first parameter whatever the orientation; trim from the edge's start
            fractions = (0.75, 0.25) if is_reversed(edge) else (0.25, 0.75)
            theirs = [np.array(edge.positionAt(f, mode="length").toTuple()) for f in fractions]
            assert np.linalg.norm(ends - theirs, axis=1).max() <= FRAMEWORK * scale
        middle = first + 0.5 * (last - first)
        by_parameter = framework.module.trim(edge, first, middle, mode="parameter")
        theirs_middle = np.array(edge.positionAt(middle, mode="parameter").toTuple())
        assert np.linalg.norm(framework.end(by_parameter) - theirs_middle) <= ULPS * EPS * scale


def test_build123d_points_trim_like_its_own_trim(framework: Framework) -> None:
    if framework.name != "build123d":
        pytest.skip("build123d's VectorLike positions only")
    part = parts("build123d")["filleted box"]
    scale = size(part)
    for edge in curved(framework, part):
        start, end = edge.position_at(0.2), edge.position_at(0.7)
        ours, theirs = framework.module.trim(edge, start, end), edge.trim(start, end)
        assert np.linalg.norm(framework.start(ours) - framework.start(theirs)) <= FRAMEWORK * scale
        assert np.linalg.norm(framework.end(ours) - framework.end(theirs)) <= FRAMEWORK * scale
        as_tuples = framework.module.trim(edge, tuple(start), tuple(end), by="point")
        assert framework.start(as_tuples).tobytes() == framework.start(ours).tobytes()


# --------------------------------------------------------------------------- ordered wires


def curve_ends(curve: polarcad.BezierCurve | polarcad.BSplineCurve) -> np.ndarray:
    """The curve's start and end point (a B-spline's at its domain's ends)."""
    if isinstance(curve, polarcad.BSplineCurve):
        return np.asarray(curve.evaluate(np.array(curve.domain, dtype=float)))
    return np.asarray(curve.points[[0, -1]])


def chain_gaps(framework: Framework, face: Any, oriented: bool) -> list[float]:
    """|end of curve i - start of curve i + 1| around the face's ordered outer wire (from_edge)."""
    ends = [curve_ends(framework.module.from_edge(edge, oriented=oriented)) for edge in framework.wire(face)]
    return [float(np.linalg.norm(left[1] - right[0])) for left, right in itertools.pairwise([*ends, ends[0]])]


def vertex_tolerance(framework: Framework, face: Any) -> float:
    explorer, worst = TopExp_Explorer(face.wrapped, TopAbs_VERTEX), 0.0
    while explorer.More():
        worst = max(worst, BRep_Tool.Tolerance_s(_as_vertex(explorer.Current())))
        explorer.Next()
    return worst


@pytest.mark.parametrize("name", NAMES)
def test_ordered_wires_chain_end_to_start(framework: Framework, name: str) -> None:
    part = parts(framework.name)[name]
    scale = size(part)
    broken_raw = 0
    for face in framework.faces(part):
        gaps = chain_gaps(framework, face, oriented=True)
        assert max(gaps) <= max(vertex_tolerance(framework, face), ULPS * EPS * scale), gaps
        broken_raw += max(chain_gaps(framework, face, oriented=False)) > 1e-3 * scale
        pieces = [piece for edge in framework.wire(face) for piece in framework.module.bezier_edges(edge)]
        starts = np.array([framework.start(piece) for piece in pieces])
        ends = np.array([framework.end(piece) for piece in pieces])
        bound = max(vertex_tolerance(framework, face), ULPS * EPS * scale)
        assert np.linalg.norm(ends - np.roll(starts, -1, axis=0), axis=1).max() <= bound
    assert broken_raw > 0, "some wire has a reversed edge: its raw curves do not chain"


def test_the_raw_option_is_the_occt_layers_raw_curve(framework: Framework) -> None:
    from polarcad.occt import convert

    for edge in framework.edges(parts(framework.name)["mirrored part"]):
        raw = framework.module.from_edge(edge, oriented=False)
        assert raw == convert.from_occt(edge.wrapped)
        oriented = framework.module.from_edge(edge)
        assert (oriented == raw) is not is_reversed(edge)
        start = curve_ends(oriented)[0]
        assert np.linalg.norm(start - framework.start(edge)) <= ULPS * EPS * size(parts(framework.name)["mirrored part"])


# --------------------------------------------------------------------------- arcs stay arcs


def test_a_trimmed_circle_is_a_circle(framework: Framework) -> None:
    found = 0
    for name in NAMES:
        part = parts(framework.name)[name]
        for edge in framework.edges(part):
            if framework.kind(edge) != "CIRCLE":
                continue
            for _, _, start, end in framework.positions(edge):
                piece = framework.module.trim(edge, start, end)
                assert framework.kind(piece) == "CIRCLE"
                assert framework.radius(piece) == framework.radius(edge)
                assert np.abs(framework.center(piece) - framework.center(edge)).max() <= ULPS * EPS * size(part)
                assert framework.circles([piece]) == [piece]
                a, b = positions.native_parameters(edge.wrapped, start, end, by=framework.module.trim.__kwdefaults__["by"])
                exact = framework.radius(edge) * abs(b - a)
                assert abs(framework.length(piece) - exact) <= 8 * EPS * exact
                rational = framework.module.trim(edge, start, end, keep_kind=False)
                geom, _, _ = located_curve(rational.wrapped)
                assert framework.kind(rational) == "BSPLINE" and isinstance(geom, Geom_BSplineCurve) and geom.IsRational()
                found += 1
    assert found >= 40


# --------------------------------------------------------------------------- out of range


@pytest.mark.parametrize("by", ["parameter", "normalized", "length", "fraction"])
def test_every_position_off_an_open_edge_is_refused_naming_the_range(framework: Framework, by: str) -> None:
    kinds: dict[str, Any] = {kind: edge for kind, edge in framework.made().items() if kind != "whole circle"}
    for name in NAMES:
        for edge in framework.edges(parts(framework.name)[name]):
            kinds.setdefault(framework.kind(edge), edge)
    assert set(kinds) == {"LINE", "CIRCLE", "BSPLINE", "BEZIER", "ELLIPSE"}
    for kind, edge in kinds.items():
        first, last = BRep_Tool.Range_s(edge.wrapped)
        high = {"parameter": last, "normalized": 1.0, "fraction": 1.0, "length": framework.length(edge)}[by]
        low = first if by == "parameter" else 0.0
        for start, end, which in [(low, high + 0.25 * (high - low), "end"), (low - 0.25 * (high - low), high, "start")]:
            with pytest.raises(polarcad.InvalidParameterError, match=rf"{which} .* lies outside the edge's range \[.*, .*\] \(by='{by}'"):
                framework.module.trim(edge, start, end, by=by)
            if kind not in ("LINE", "CIRCLE") and by in ("length", "fraction"):  # no arc length past its ends: refused, saying so
                refused = r"\(by='\w+'\): extrapolate=True extends a Geom_\w+ only by='parameter' or by='normalized'"
                with pytest.raises(polarcad.InvalidParameterError, match=refused):
                    framework.module.trim(edge, start, end, by=by, extrapolate=True)
            else:
                piece = framework.module.trim(edge, start, end, by=by, extrapolate=True)
                assert framework.length(piece) > framework.length(edge)


def test_a_point_off_the_edge_is_refused(framework: Framework) -> None:
    edge = framework.edges(parts(framework.name)["revolved part"])[0]
    far = framework.start(edge) + size(parts(framework.name)["revolved part"])
    off = r"start point .* lies .* from the edge \(by='point'\); expected a point on it"
    with pytest.raises(polarcad.InvalidParameterError, match=off):
        framework.module.trim(edge, tuple(far), tuple(framework.end(edge)))


def test_a_whole_circle_wraps_across_its_seam_as_the_framework_does(framework: Framework) -> None:
    circle = framework.made()["whole circle"]
    turn = 1.0 if framework.name == "build123d" else 2 * math.pi  # fractions, or native angles
    across = [(0.75 * turn, 1.25 * turn), (-0.25 * turn, 0.25 * turn)]
    for start, end in across:
        ours, theirs = framework.module.trim(circle, start, end), framework.trim(circle, start, end)
        assert framework.kind(ours) == "CIRCLE"
        assert abs(framework.length(ours) - 3 * math.pi) <= 8 * EPS * 3 * math.pi
        assert np.linalg.norm(framework.start(ours) - framework.start(theirs)) <= ULPS * EPS * 3
        assert np.linalg.norm(framework.end(ours) - framework.end(theirs)) <= ULPS * EPS * 3


# --------------------------------------------------------------------------- the figures


def _trim_figures(framework: Framework, name: str) -> dict[str, Any]:
    scale = size(parts(framework.name)[name])
    part = parts(framework.name)[name]
    figures = {"edges": len(framework.edges(part)), "curved edges": len(curved(framework, part))}
    worst = {"trims": 0, "within 1e-9": 0, "adapter vs framework / size": 0.0, "adapter vs exact / ulp of size": 0.0}
    deviations: dict[str, float] = {}
    for _, found in comparisons(framework, name, curved_only=False):
        worst["trims"] += 1
        exact = float(np.abs(found.ours - found.exact).max()) / (EPS * scale)
        worst["adapter vs exact / ulp of size"] = max(worst["adapter vs exact / ulp of size"], exact)
        gap = float(np.linalg.norm(found.ours - found.theirs, axis=1).max()) / scale
        if "Location" in found.why or gap > FRAMEWORK:
            why = found.why if "Location" in found.why else "build123d's arc length (GCPnts_AbscissaPoint) on a B-spline"
            deviations[why] = max(deviations.get(why, 0.0), framework_error(found, scale))
        else:
            worst["within 1e-9"] += 1
            worst["adapter vs framework / size"] = max(worst["adapter vs framework / size"], gap)
    return figures | worst | {"framework vs exact / size, where it differs": deviations}


def measure(stack: str) -> dict[str, Any]:
    """The figures of the issue's closing note, for one stack (run: ``python -m tests.adapters.test_semantics``)."""
    framework = FRAMEWORKS[stack]()
    figures: dict[str, Any] = {}
    for name in NAMES:
        part = parts(stack)[name]
        scale, faces = size(part), framework.faces(part)
        tolerance = [max(vertex_tolerance(framework, face), ULPS * EPS * scale) for face in faces]
        oriented = [max(chain_gaps(framework, face, True)) for face in faces]
        raw = [max(chain_gaps(framework, face, False)) for face in faces]
        circles = [edge for edge in framework.edges(part) if framework.kind(edge) == "CIRCLE"]
        kept = sum(framework.kind(framework.module.trim(edge, start, end)) == "CIRCLE"
                   for edge in circles for _, _, start, end in framework.positions(edge))  # fmt: skip
        figures[name] = _trim_figures(framework, name) | {
            "size": scale,
            "wires": len(faces),
            "wire edges": sum(len(framework.wire(face)) for face in faces),
            "wires chained (oriented)": sum(gap <= bound for gap, bound in zip(oriented, tolerance, strict=True)),
            "worst chain gap / size": max(oriented) / scale,
            "wires broken raw (oriented=False)": sum(gap > 1e-3 * scale for gap in raw),
            "trimmed circles still circles": f"{kept}/{len(circles) * len(FRACTIONS)}",
        }
    return figures


if __name__ == "__main__":
    import pprint

    for stack in FRAMEWORKS:
        try:
            pprint.pprint({stack: measure(stack)}, sort_dicts=False, width=140)
        except pytest.skip.Exception as skipped:
            print(stack, "skipped:", skipped)
