"""A shape's fingerprint as plain data: its topology, its CAx-IF validation properties, its exact geometry.

:func:`fingerprint` is computed where the shape is -- in the parent for an
in-memory shape, in the STEP reader's process for a file (the request's
``fingerprint``, :mod:`polarcad.occt.step.child`) -- and holds only floats,
ints, strings, lists and dicts, so it crosses the process boundary pickled and
is compared by :mod:`polarcad.occt.step.verify`.

* ``counts``: distinct solids, shells, faces, wires, edges and vertices
  (``TopExp.MapShapes``); wires are counted in faces only (a loose wire is
  written as its edges: a STEP curve set holds no wire).
* ``adjacency``: order-independent -- the sorted multisets face -> number of
  wires, face -> number of edges, edge -> number of faces, vertex -> number of
  edges, and ``signature``, a SHA-256 of three rounds of Weisfeiler-Lehman
  refinement of the face-edge-vertex incidence graph.
* ``properties``: per solid its volume, area and centroid (``BRepGProp``);
  without a solid per shell its area and centroid; without a shell one entry
  for all faces; without a face one for all edges (their length and centroid).
  ``scale`` is the bounding box's diagonal (the centroid's tolerance is stated
  relative to it).
* ``curves`` (one per distinct edge, in map order; None for an edge without a
  3D curve) and ``surfaces`` (one per distinct face): :func:`geometry_data`
  (an edge's trimmed curve, a face's trimmed surface as its basis: the edge's
  range and the face's wires bound them), and ``pcurves``, every face's
  edges' curves on its surface (:func:`pcurve_data`),
  every number as OCCT holds it, a Bezier curve or surface as the B-spline it
  is (STEP writes Bezier data as B-splines), a periodic B-spline as the
  clamped one OCCT's writer writes (``SetNotPeriodic``; OCCT's reader may make
  a closed one periodic again: ``periodic`` says so, and is not compared);
  an elementary surface's placement by its location, main and x directions
  (``direct``, its handedness, is not compared: STEP's placements are
  right-handed, OCCT's writer reparametrizes a left-handed one's surface).

>>> import polarcad
>>> data = fingerprint(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [3.0, 4.0]])))
>>> data["counts"]["edges"], data["properties"][0]["kind"], data["properties"][0]["length"]
(1, 'edges', 5.0)
>>> data["curves"][0]["kind"], data["curves"][0]["ints"], data["curves"][0]["periodic"]
('bspline', [1, 0, 2, 2], [False])
"""

from __future__ import annotations

import hashlib
from collections import Counter
from typing import Any

from polarcad.occt import compat
from polarcad.occt.helpers import type_name, xyz

from OCP.Bnd import Bnd_Box
from OCP.BRep import BRep_Tool
from OCP.BRepBndLib import BRepBndLib
from OCP.BRepGProp import BRepGProp
from OCP.Geom import Geom_BezierCurve, Geom_BezierSurface, Geom_BSplineCurve, Geom_BSplineSurface
from OCP.GProp import GProp_GProps
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE, TopAbs_SHELL, TopAbs_SOLID, TopAbs_VERTEX, TopAbs_WIRE
from OCP.TopExp import TopExp

__all__ = ["ROUNDS", "fingerprint", "geometry_data", "pcurve_data", "curve_data", "curve_2d_data", "surface_data"]

ROUNDS = 3
"""Rounds of Weisfeiler-Lehman refinement in the topology signature."""

Quantity = list[Any]
"""[name, values (a flat list of floats), is_length (bool: a length, scaled by a unit change)]."""

_KINDS = {"solids": TopAbs_SOLID, "shells": TopAbs_SHELL, "faces": TopAbs_FACE, "edges": TopAbs_EDGE, "vertices": TopAbs_VERTEX}


def _map(shape: Any, kind: Any) -> Any:
    found = compat.shape_map()
    TopExp.MapShapes_s(shape, kind, found)
    return found


def _digest(value: object) -> str:
    return hashlib.sha256(repr(value).encode()).hexdigest()[:16]


# --------------------------------------------------------------------------------------------- geometry


def _flat(points: list[list[float]]) -> list[float]:
    return [value for point in points for value in point]


def _axis(place: Any) -> list[Quantity]:
    """A ``gp_Ax3``/``gp_Ax2``'s location, main and x directions (the y direction follows, by the handedness)."""
    return [
        ["location", xyz(place.Location()), True],
        ["direction", xyz(place.Direction()), False],
        ["x_direction", xyz(place.XDirection()), False],
    ]


def _not_periodic(geom: Any) -> Any:
    """A periodic B-spline as the clamped one OCCT's STEP writer writes (``SetNotPeriodic`` on a copy); others as they are."""
    if isinstance(geom, Geom_BSplineCurve) and geom.IsPeriodic():
        first, last, geom = geom.FirstParameter(), geom.LastParameter(), geom.Copy()
        geom.SetNotPeriodic()  # the same poles, end knots not clamped: clamped on the domain (knots inserted exactly)
        if min(geom.Multiplicity(1), geom.Multiplicity(geom.NbKnots())) <= geom.Degree():
            geom.Segment(first, last)
    elif isinstance(geom, Geom_BSplineSurface) and (geom.IsUPeriodic() or geom.IsVPeriodic()):
        bounds, geom = geom.Bounds(), geom.Copy()
        if geom.IsUPeriodic():
            geom.SetUNotPeriodic()
        if geom.IsVPeriodic():
            geom.SetVNotPeriodic()
        geom.Segment(*bounds)
    return geom


def _bspline_curve(geom: Any) -> tuple[list[int], list[Quantity]]:
    geom = _not_periodic(geom)
    if isinstance(geom, Geom_BezierCurve):
        knots, counts = [0.0, 1.0], [geom.Degree() + 1] * 2
    else:
        knots = [geom.Knot(i) for i in range(1, geom.NbKnots() + 1)]
        counts = [geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)]
    poles = _flat([xyz(geom.Pole(i)) for i in range(1, geom.NbPoles() + 1)])
    quantities: list[Quantity] = [["poles", poles, True], ["knots", knots, False]]
    if geom.IsRational():
        quantities.append(["weights", [geom.Weight(i) for i in range(1, geom.NbPoles() + 1)], False])
    return [geom.Degree(), int(geom.IsRational()), *counts], quantities


def _analytic_curve(geom: Any) -> list[Quantity]:
    """The parameters of a line or a conic (location, axes, radii); empty for other kinds."""
    name = type_name(geom)
    if name == "Geom_Line":
        line = geom.Lin()
        return [["location", xyz(line.Location()), True], ["direction", xyz(line.Direction()), False]]
    if name in ("Geom_Circle", "Geom_Ellipse", "Geom_Hyperbola", "Geom_Parabola"):
        radii = {
            "Geom_Circle": lambda: [geom.Radius()],
            "Geom_Ellipse": lambda: [geom.MajorRadius(), geom.MinorRadius()],
            "Geom_Hyperbola": lambda: [geom.MajorRadius(), geom.MinorRadius()],
            "Geom_Parabola": lambda: [geom.Focal()],
        }[name]()
        return [*_axis(geom.Position()), ["radii", radii, True]]
    return []


def curve_data(geom: Any) -> dict[str, Any]:
    """A ``Geom_Curve`` as plain data: ``kind``, ``ints`` (degree, rational, multiplicities), ``quantities``.

    A trimmed or offset curve holds its basis curve's data (``basis``) and its own numbers.

    >>> import polarcad
    >>> data = curve_data(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0], [3.0]], [1.0, 0.5, 1.0])))
    >>> data["kind"], [quantity[0] for quantity in data["quantities"]]
    ('bspline', ['poles', 'knots', 'weights'])
    """
    name = type_name(geom)
    if isinstance(geom, (Geom_BezierCurve, Geom_BSplineCurve)):
        ints, quantities = _bspline_curve(geom)
        return {"kind": "bspline", "ints": ints, "quantities": quantities, "periodic": [_periodic(geom, "")]}
    if name == "Geom_TrimmedCurve":
        bounds = [geom.FirstParameter(), geom.LastParameter()]
        return {"kind": name, "ints": [], "quantities": [["bounds", bounds, False]], "basis": curve_data(geom.BasisCurve())}
    if name == "Geom_OffsetCurve":
        quantities = [["offset", [geom.Offset()], True], ["direction", xyz(geom.Direction()), False]]
        return {"kind": name, "ints": [], "quantities": quantities, "basis": curve_data(geom.BasisCurve())}
    return {"kind": name, "ints": [], "quantities": _analytic_curve(geom)}


def _periodic(geom: Any, direction: str) -> bool:
    """Whether a B-spline is periodic (in ``direction``, "U" or "V", for a surface); False for a Bezier one."""
    return isinstance(geom, (Geom_BSplineCurve, Geom_BSplineSurface)) and bool(getattr(geom, f"Is{direction}Periodic")())


def _bspline_surface(geom: Any) -> tuple[list[int], list[Quantity]]:
    geom = _not_periodic(geom)
    rows, columns = geom.NbUPoles(), geom.NbVPoles()
    poles = _flat([xyz(geom.Pole(i, j)) for i in range(1, rows + 1) for j in range(1, columns + 1)])
    ints = [geom.UDegree(), geom.VDegree(), rows, columns, int(geom.IsURational()), int(geom.IsVRational())]
    if isinstance(geom, Geom_BezierSurface):
        u_knots, v_knots, u_counts, v_counts = [0.0, 1.0], [0.0, 1.0], [geom.UDegree() + 1] * 2, [geom.VDegree() + 1] * 2
    else:
        u_knots = [geom.UKnot(i) for i in range(1, geom.NbUKnots() + 1)]
        v_knots = [geom.VKnot(i) for i in range(1, geom.NbVKnots() + 1)]
        u_counts = [geom.UMultiplicity(i) for i in range(1, geom.NbUKnots() + 1)]
        v_counts = [geom.VMultiplicity(i) for i in range(1, geom.NbVKnots() + 1)]
    quantities: list[Quantity] = [["poles", poles, True], ["u_knots", u_knots, False], ["v_knots", v_knots, False]]
    if geom.IsURational() or geom.IsVRational():
        weights = [geom.Weight(i, j) for i in range(1, rows + 1) for j in range(1, columns + 1)]
        quantities.append(["weights", weights, False])
    return [*ints, len(u_counts), *u_counts, *v_counts], quantities


_RADII = {
    "Geom_Plane": lambda geom: [],
    "Geom_CylindricalSurface": lambda geom: [["radii", [geom.Radius()], True]],
    "Geom_ConicalSurface": lambda geom: [["radii", [geom.RefRadius()], True], ["semi_angle", [geom.SemiAngle()], False]],
    "Geom_SphericalSurface": lambda geom: [["radii", [geom.Radius()], True]],
    "Geom_ToroidalSurface": lambda geom: [["radii", [geom.MajorRadius(), geom.MinorRadius()], True]],
}


def surface_data(geom: Any) -> dict[str, Any]:
    """A ``Geom_Surface`` as plain data, as :func:`curve_data` (swept surfaces hold their basis curve's data).

    >>> from OCP.Geom import Geom_Plane
    >>> from OCP.gp import gp_Pln
    >>> data = surface_data(Geom_Plane(gp_Pln()))
    >>> data["kind"], data["quantities"][1]
    ('Geom_Plane', ['direction', [0.0, 0.0, 1.0], False])
    """
    name = type_name(geom)
    if isinstance(geom, (Geom_BezierSurface, Geom_BSplineSurface)):
        ints, quantities = _bspline_surface(geom)
        return {"kind": "bspline", "ints": ints, "quantities": quantities, "periodic": [_periodic(geom, "U"), _periodic(geom, "V")]}
    if name in _RADII:  # "direct": the placement's handedness (STEP's is always right-handed), not compared
        quantities = [*_axis(geom.Position()), *_RADII[name](geom)]
        return {"kind": name, "ints": [], "quantities": quantities, "direct": [bool(geom.Position().Direct())]}
    if name == "Geom_SurfaceOfRevolution":
        axis = geom.Axis()
        quantities = [["location", xyz(axis.Location()), True], ["direction", xyz(axis.Direction()), False]]
        return {"kind": name, "ints": [], "quantities": quantities, "basis": curve_data(geom.BasisCurve())}
    if name == "Geom_SurfaceOfLinearExtrusion":
        quantities = [["direction", xyz(geom.Direction()), False]]
        return {"kind": name, "ints": [], "quantities": quantities, "basis": curve_data(geom.BasisCurve())}
    if name == "Geom_OffsetSurface":
        return {"kind": name, "ints": [], "quantities": [["offset", [geom.Offset()], True]], "basis": surface_data(geom.BasisSurface())}
    if name == "Geom_RectangularTrimmedSurface":
        bounds = list(geom.Bounds())
        return {"kind": name, "ints": [], "quantities": [["bounds", bounds, False]], "basis": surface_data(geom.BasisSurface())}
    return {"kind": name, "ints": [], "quantities": []}


def _untrimmed(geom: Any) -> Any:
    """The basis of a trimmed curve or surface (an edge's range and a face's wires bound it; STEP writers drop the trim)."""
    while type_name(geom) in ("Geom_TrimmedCurve", "Geom2d_TrimmedCurve", "Geom_RectangularTrimmedSurface"):
        geom = geom.BasisSurface() if type_name(geom) == "Geom_RectangularTrimmedSurface" else geom.BasisCurve()
    return geom


def _xy(point: Any) -> list[float]:
    return [point.X(), point.Y()]


def curve_2d_data(geom: Any) -> dict[str, Any]:
    """A ``Geom2d_Curve`` (a p-curve) as plain data, as :func:`curve_data`: B-splines, lines and circles in full.

    >>> from OCP.Geom2d import Geom2d_Line
    >>> from OCP.gp import gp_Dir2d, gp_Pnt2d
    >>> curve_2d_data(Geom2d_Line(gp_Pnt2d(1.0, 2.0), gp_Dir2d(0.0, 1.0)))["quantities"]
    [['location', [1.0, 2.0], False], ['direction', [0.0, 1.0], False]]
    """
    geom = _untrimmed(geom)
    name = type_name(geom)
    if name in ("Geom2d_BSplineCurve", "Geom2d_BezierCurve"):
        bezier = name == "Geom2d_BezierCurve"
        knots = [0.0, 1.0] if bezier else [geom.Knot(i) for i in range(1, geom.NbKnots() + 1)]
        counts = [geom.Degree() + 1] * 2 if bezier else [geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)]
        poles = _flat([_xy(geom.Pole(i)) for i in range(1, geom.NbPoles() + 1)])
        quantities: list[Quantity] = [["poles", poles, False], ["knots", knots, False]]
        if geom.IsRational():
            quantities.append(["weights", [geom.Weight(i) for i in range(1, geom.NbPoles() + 1)], False])
        return {"kind": "bspline", "ints": [geom.Degree(), int(geom.IsRational()), *counts], "quantities": quantities}
    if name == "Geom2d_Line":
        line = geom.Lin2d()
        quantities = [["location", _xy(line.Location()), False], ["direction", _xy(line.Direction()), False]]
        return {"kind": name, "ints": [], "quantities": quantities}
    if name == "Geom2d_Circle":
        axis = geom.Position()
        quantities = [["location", _xy(axis.Location()), False], ["x_direction", _xy(axis.XDirection()), False]]
        quantities.append(["radii", [geom.Radius()], False])
        return {"kind": name, "ints": [], "quantities": quantities}
    return {"kind": name, "ints": [], "quantities": []}


def pcurve_data(shape: Any) -> list[dict[str, Any] | None]:
    """Every face's p-curves (its edges' curves on its surface), face by face in map order, each face's edges in map order.

    None for an edge with no p-curve on the face.
    """
    found: list[dict[str, Any] | None] = []
    for face in (compat.as_face(face) for face in _keys(_map(shape, TopAbs_FACE))):
        for edge in (compat.as_edge(edge) for edge in _keys(_map(face, TopAbs_EDGE))):
            curve = BRep_Tool.CurveOnSurface_s(edge, face, 0.0, 0.0)
            found.append(None if curve is None else curve_2d_data(curve))
    return found


def geometry_data(shape: Any) -> tuple[list[dict[str, Any] | None], list[dict[str, Any] | None]]:
    """Every distinct edge's curve (with its ``range``) and every distinct face's surface, in map order.

    None for an edge without a 3D curve (a degenerated edge) or a face without a surface.
    """
    curves: list[dict[str, Any] | None] = []
    edge_map = _map(shape, TopAbs_EDGE)
    for index in range(1, edge_map.Extent() + 1):
        edge = compat.as_edge(edge_map.FindKey(index))
        geom = None if BRep_Tool.Degenerated_s(edge) else BRep_Tool.Curve_s(edge, 0.0, 0.0)
        if geom is None:
            curves.append(None)
            continue
        data = curve_data(_untrimmed(geom))
        data["range"] = list(BRep_Tool.Range_s(edge))  # the edge's, not the curve's: compared on its own
        curves.append(data)
    surfaces: list[dict[str, Any] | None] = []
    face_map = _map(shape, TopAbs_FACE)
    for index in range(1, face_map.Extent() + 1):
        geom = BRep_Tool.Surface_s(compat.as_face(face_map.FindKey(index)))
        surfaces.append(None if geom is None else surface_data(_untrimmed(geom)))
    return curves, surfaces


# --------------------------------------------------------------------------------------------- topology


def _incidence(shape: Any, faces: Any, edges: Any, vertices: Any) -> dict[str, list[list[int]]]:
    """Per face its edges and wire count, per edge its vertices (indices into the maps, 0-based)."""
    face_edges, face_wires, edge_vertices = [], [], []
    for index in range(1, faces.Extent() + 1):
        face = faces.FindKey(index)
        face_edges.append(sorted({edges.FindIndex(edge) - 1 for edge in _keys(_map(face, TopAbs_EDGE))}))
        face_wires.append([_map(face, TopAbs_WIRE).Extent()])
    for index in range(1, edges.Extent() + 1):
        edge_vertices.append(sorted({vertices.FindIndex(vertex) - 1 for vertex in _keys(_map(edges.FindKey(index), TopAbs_VERTEX))}))
    return {"face_edges": face_edges, "face_wires": face_wires, "edge_vertices": edge_vertices}


def _keys(found: Any) -> list[Any]:
    return [found.FindKey(index) for index in range(1, found.Extent() + 1)]


def _refined(incidence: dict[str, list[list[int]]], vertex_count: int) -> str:
    """The Weisfeiler-Lehman signature of the face-edge-vertex graph: :data:`ROUNDS` rounds, hashed to hex."""
    nodes = [("f", index) for index in range(len(incidence["face_edges"]))]
    nodes += [("e", index) for index in range(len(incidence["edge_vertices"]))] + [("v", index) for index in range(vertex_count)]
    neighbours: dict[tuple[str, int], list[tuple[str, int]]] = {node: [] for node in nodes}
    for face, edge_list in enumerate(incidence["face_edges"]):
        for edge in edge_list:
            neighbours[("f", face)].append(("e", edge))
            neighbours[("e", edge)].append(("f", face))
    for edge, vertex_list in enumerate(incidence["edge_vertices"]):
        for vertex in vertex_list:
            neighbours[("e", edge)].append(("v", vertex))
            neighbours[("v", vertex)].append(("e", edge))
    labels = {node: f"{node[0]}{len(neighbours[node])}" for node in nodes}
    for _ in range(ROUNDS):
        labels = {node: _digest((labels[node], sorted(labels[other] for other in neighbours[node]))) for node in nodes}
    return hashlib.sha256(repr(sorted(Counter(labels.values()).items())).encode()).hexdigest()


def _multiset(values: list[int]) -> list[list[int]]:
    """[value, how many] pairs, sorted by value."""
    return [[value, count] for value, count in sorted(Counter(values).items())]


def _topology(shape: Any) -> tuple[dict[str, int], dict[str, Any]]:
    maps = {name: _map(shape, kind) for name, kind in _KINDS.items()}
    incidence = _incidence(shape, maps["faces"], maps["edges"], maps["vertices"])
    edge_faces = [0] * maps["edges"].Extent()
    for face_edges in incidence["face_edges"]:
        for edge in face_edges:
            edge_faces[edge] += 1
    vertex_edges = [0] * maps["vertices"].Extent()
    for edge_vertices in incidence["edge_vertices"]:
        for vertex in edge_vertices:
            vertex_edges[vertex] += 1
    counts = {name: found.Extent() for name, found in maps.items()}
    counts["wires"] = sum(wires[0] for wires in incidence["face_wires"])
    adjacency = {
        "face_wires": _multiset([wires[0] for wires in incidence["face_wires"]]),
        "face_edges": _multiset([len(edges) for edges in incidence["face_edges"]]),
        "edge_faces": _multiset(edge_faces),
        "vertex_edges": _multiset(vertex_edges),
        "signature": _refined(incidence, maps["vertices"].Extent()),
    }
    order = ("solids", "shells", "faces", "wires", "edges", "vertices")
    return {name: counts[name] for name in order}, adjacency


# --------------------------------------------------------------------------------------------- properties


def _property(kind: str, shape: Any, volume: bool) -> dict[str, Any]:
    entry: dict[str, Any] = {"kind": kind}
    surface = GProp_GProps()
    if kind == "edges":
        BRepGProp.LinearProperties_s(shape, surface)
        entry["length"] = surface.Mass()
    else:
        BRepGProp.SurfaceProperties_s(shape, surface)
        entry["area"] = surface.Mass()
    centre = surface
    if volume:
        centre = GProp_GProps()
        BRepGProp.VolumeProperties_s(shape, centre)
        entry["volume"] = centre.Mass()
    entry["centroid"] = xyz(centre.CentreOfMass())
    return entry


def _properties(shape: Any, counts: dict[str, int]) -> list[dict[str, Any]]:
    """Per solid, else per shell, else all faces, else all edges (see the module docstring)."""
    if counts["solids"]:
        return [_property("solid", solid, True) for solid in _keys(_map(shape, TopAbs_SOLID))]
    if counts["shells"]:
        return [_property("shell", shell, False) for shell in _keys(_map(shape, TopAbs_SHELL))]
    if counts["faces"]:
        return [_property("faces", shape, False)]
    if counts["edges"]:
        return [_property("edges", shape, False)]
    return []


def _diagonal(shape: Any) -> float:
    box = Bnd_Box()
    BRepBndLib.Add_s(shape, box, False)
    if box.IsVoid():
        return 0.0
    low, high = box.CornerMin(), box.CornerMax()
    return float(low.Distance(high))


def fingerprint(shape: Any) -> dict[str, Any]:
    """The fingerprint of a ``TopoDS_Shape`` (see the module docstring): plain data, JSON-able.

    Keys: ``counts``, ``adjacency``, ``properties``, ``scale``, ``curves``, ``surfaces``, ``pcurves``.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> data = fingerprint(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
    >>> data["counts"]
    {'solids': 1, 'shells': 1, 'faces': 6, 'wires': 6, 'edges': 12, 'vertices': 8}
    >>> data["properties"][0]["volume"], data["adjacency"]["edge_faces"]
    (6.0, [[2, 12]])
    """
    counts, adjacency = _topology(shape)
    curves, surfaces = geometry_data(shape)
    return {
        "counts": counts,
        "adjacency": adjacency,
        "properties": _properties(shape, counts),
        "scale": _diagonal(shape),
        "curves": curves,
        "surfaces": surfaces,
        "pcurves": pcurve_data(shape),
    }
