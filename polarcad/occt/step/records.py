"""The typed records that cross the process boundary between the STEP reader's parent and its child.

The child process (:mod:`polarcad.occt.step.child`) reads the file with OCCT and
sends back plain data -- floats, ints, strings, lists, tuples and dicts, pickled --
never an OCCT object. These ``TypedDict`` describe every key of it: the request
the parent sends (:class:`Request`), the child's answer (:class:`ChildSuccess` or
:class:`ChildFailure`) and what it holds (:class:`StepRecords`, one
:class:`EdgeRecord` per curve edge). They are plain dicts at run time (importing
this module needs no OCP), so the validator and the tests index them as before.

>>> record: CurveData = {"kind": "bezier", "points": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "weights": None, "knots": None}
>>> record["kind"]
'bezier'
"""

from __future__ import annotations

from typing import Any, Literal, NotRequired, TypedDict

__all__ = [
    "LENGTH_UNITS",
    "UNIT_NAMES",
    "Position",
    "Request",
    "CurveData",
    "RawGeom",
    "EndRecord",
    "VertexRecord",
    "Sample",
    "ClampRecord",
    "EdgeRecord",
    "EntityRecord",
    "MessageRecord",
    "SurfaceData",
    "RawSurface",
    "BoundaryRecord",
    "FaceRecord",
    "StepRecords",
    "ChildSuccess",
    "ChildFailure",
    "ChildResult",
]

Point = list[float]
"""Three coordinates (x, y, z)."""

Position = float | list[float]
"""A place on an edge in a trim request: a position in the request's convention, or a point (2 or 3 coordinates)."""

LENGTH_UNITS: dict[str, tuple[str, float]] = {
    "mm": ("MM", 1.0),
    "cm": ("CM", 10.0),
    "m": ("M", 1000.0),
    "km": ("KM", 1.0e6),
    "um": ("UM", 1.0e-3),
    "inch": ("INCH", 25.4),
    "foot": ("FT", 304.8),
    "mile": ("MI", 1609344.0),
    "mil": ("MIL", 0.0254),
    "microinch": ("UIN", 2.54e-5),
}
"""The length units polarcad reads and writes STEP numbers in: name -> (OCCT's ``write.step.unit`` value, mm per unit).

These are the units OCCT's STEP writer can declare (``write.step.unit``:
INCH, MM, FT, MI, M, KM, MIL, UM, CM, UIN); a file in one of them is read and
written with its numbers unchanged.
"""

UNIT_NAMES: dict[str, str] = {
    **{name: name for name in LENGTH_UNITS},
    **dict.fromkeys(("millimetre", "millimeter", "millimetres", "millimeters"), "mm"),
    **dict.fromkeys(("centimetre", "centimeter", "centimetres", "centimeters"), "cm"),
    **dict.fromkeys(("metre", "meter", "metres", "meters"), "m"),
    **dict.fromkeys(("kilometre", "kilometer", "kilometres", "kilometers"), "km"),
    **dict.fromkeys(("micrometre", "micrometer", "micrometres", "micrometers", "micron", "\u00b5m", "\u03bcm"), "um"),
    **dict.fromkeys(("in", "inches"), "inch"),
    **dict.fromkeys(("ft", "feet"), "foot"),
    **dict.fromkeys(("mi", "miles"), "mile"),
    **dict.fromkeys(("mils", "thou"), "mil"),
    **dict.fromkeys(("uin", "microinches"), "microinch"),
}
"""Every spelling polarcad takes for a length unit (lower case; OCCT's ``FileUnits`` names included) -> its :data:`LENGTH_UNITS` name.

>>> UNIT_NAMES["millimetre"], UNIT_NAMES["inches"], LENGTH_UNITS[UNIT_NAMES["metre"]]
('mm', 'inch', ('M', 1000.0))
"""


class Request(TypedDict):
    """What the parent asks of the child (pickled to a file the child reads)."""

    samples: bool
    """Probe the OCCT curve at sample points (:attr:`EdgeRecord.samples`)."""
    entities: bool
    """List every B-spline curve entity as parsed (:attr:`StepRecords.entities`)."""
    trim: NotRequired[tuple[int, Position, Position]]
    """(edge number, start, end): also make the exact piece of that edge from start to end (:attr:`StepRecords.trim`).

    ``start`` and ``end`` are positions in the convention ``by`` (a float), or points (a list of 2 or 3 floats,
    a point whatever ``by``), measured along the edge as the file lists it (the curve's direction).
    """
    by: NotRequired[str]
    """With ``trim``: the convention of its positions, one of :data:`polarcad.occt.positions.BY` (default ``parameter``)."""
    extrapolate: NotRequired[bool]
    """With ``trim``: let the piece reach past the edge's range, its curve extended (default False: an error)."""
    edges: NotRequired[bool]
    """False: leave out the edge records (:attr:`StepRecords.edges` empty, ``skipped`` every edge); default True."""
    fingerprint: NotRequired[bool]
    """Add the shapes' fingerprint (:attr:`StepRecords.fingerprint`, :mod:`polarcad.occt.step.fingerprint`)."""
    rewrite: NotRequired[str]
    """Write the shapes read to this path with polarcad's writer, in :attr:`StepRecords.unit` (``verify_step``)."""


class CurveData(TypedDict):
    """A polarcad curve as plain data (float64 values as Python floats); see ``curve_from_record``."""

    kind: Literal["bezier", "bspline"]
    points: list[list[float]]
    """The control points, each of the curve's dimension (3 for curves read from OCCT)."""
    weights: list[float] | None
    """The weights of a rational curve, None for a polynomial one."""
    knots: list[float] | None
    """A B-spline's full knot vector (multiplicities spelled out); None for a Bezier curve."""


class RawGeom(TypedDict):
    """A ``Geom_BezierCurve`` or ``Geom_BSplineCurve`` as OCCT holds it: nothing checked (NaN stays NaN).

    Every value is None (``periodic`` False) for other curve kinds (lines, conics, ...).
    """

    degree: int | None
    poles: list[Point] | None
    weights: list[float] | None
    """None also for a polynomial curve."""
    knots: list[float] | None
    """The distinct knots of a B-spline (None for a Bezier curve)."""
    multiplicities: list[int] | None
    periodic: bool


class EndRecord(TypedDict):
    """OCCT's curve at one end of the edge's range."""

    parameter: float
    """The native parameter of the end."""
    value: Point
    """``Geom_Curve::Value`` there (NaN when OCCT raised)."""
    derivative: Point
    """The derivative of ``Geom_Curve::D1`` there (NaN when OCCT raised)."""


class VertexRecord(TypedDict):
    """One vertex of an edge."""

    index: int
    """The vertex's 1-based index in the file's map of vertices (shared vertices share it)."""
    point: Point
    tolerance: float


Sample = tuple[float, float, Point, Point]
"""(polarcad parameter s, native parameter u, Geom value at u, Geom derivative at u)."""


class ClampRecord(TypedDict):
    """One end of an edge's range clamped onto its B-spline's domain (see ``polarcad.occt.convert.clamp_to_domain``)."""

    end: Literal["first", "last"]
    """Which end of the range."""
    value: float
    """The parameter as OCCT's reader gave it."""
    ulps: float
    """Its distance from the domain in ulps of the domain's magnitude max(|start|, |end|) (at most 4)."""


class EdgeRecord(TypedDict):
    """What the child reads of one curve edge (degenerated edges and edges without a 3D curve have none)."""

    type: str
    """The untrimmed OCCT curve's type, e.g. ``Geom_BSplineCurve``."""
    range: list[float]
    """The edge's native range [first, last]."""
    reversed: bool
    """The edge's orientation is reversed."""
    raw: RawGeom
    curve: CurveData | None
    """polarcad's exact piece on the range, or None when polarcad refused it (see ``error``)."""
    error: tuple[str, str] | None
    """(error class name, message) of the refusal, or None."""
    vertices: list[VertexRecord | None]
    """The first and last vertex (None: a null vertex)."""
    ends: list[EndRecord]
    """OCCT's curve at the first and last parameter."""
    samples: list[Sample]
    """With ``Request.samples``: the probes; otherwise empty."""
    clamped: list[ClampRecord]
    """The ends of ``range`` that lay a few ulps past the B-spline's domain (``curve`` is the piece on the clamped range); often empty."""


class EntityRecord(TypedDict):
    """One B-spline curve entity of the file as parsed (before any transfer)."""

    number: int
    """The entity's number in OCCT's model (1-based)."""
    type: str
    degree: int
    points: list[list[float] | None]
    """The control points' coordinates as written (2 or 3 each); None where the file names no point (damaged)."""
    weights: list[float] | None


class MessageRecord(TypedDict):
    """What OCCT's reader reported about one entity."""

    number: int
    """The model's entity number."""
    stage: Literal["load", "transfer"]
    fails: list[str]
    warnings: list[str]


class SurfaceData(TypedDict):
    """A polarcad surface as plain data (float64 values as Python floats); see ``surface_from_record``."""

    kind: Literal["bezier", "bspline"]
    points: list[list[list[float]]]
    """The control grid ``(m + 1, n + 1, 3)``, the u index first."""
    weights: list[list[float]] | None
    """The ``(m + 1, n + 1)`` weights of a rational surface, None for a polynomial one."""
    u_knots: list[float] | None
    """A B-spline surface's full u knot vector (multiplicities spelled out); None for a Bezier surface."""
    v_knots: list[float] | None


class RawSurface(TypedDict):
    """A ``Geom_BezierSurface`` or ``Geom_BSplineSurface`` as OCCT holds it (or as the file's entity says): nothing checked."""

    u_degree: int
    v_degree: int
    poles: list[list[list[float]]]
    weights: list[list[float]] | None
    """None also for a polynomial surface."""
    u_knots: list[float] | None
    """The distinct u knots of a B-spline surface (None for a Bezier surface)."""
    u_multiplicities: list[int] | None
    v_knots: list[float] | None
    v_multiplicities: list[int] | None
    periodic: list[bool]
    """(u, v) periodic, as OCCT's face holds the surface (``source`` says whether the file's entity was read instead)."""


class BoundaryRecord(TypedDict):
    """One boundary edge of a face against its surface: the 3-d curve C(t) vs S(p-curve(t)) at sample points."""

    edge: int | None
    """The edge's number among the file's curve edges (as ``StepRecords.edges`` and ``import_step`` list them); None without."""
    gap: float
    """The largest distance |C(t) - S(p(t))| at the samples (NaN when OCCT could not evaluate one)."""
    at: float
    """The edge parameter t of the largest distance."""
    geometric: float
    """``gap`` when it is within ``tolerance``; else the largest distance of S(p(t)) from the 3-d curve (projected)."""
    samples: int
    tolerance: float
    """OCCT's tolerance of the edge (the reader's: the declared uncertainty, enlarged by its healing)."""


class FaceRecord(TypedDict):
    """What the child reads of one face's surface (every face, in OCCT's order; see ``polarcad.occt.step.surfaces``)."""

    type: str
    """The OCCT surface type of the face, e.g. ``Geom_BSplineSurface``, ``Geom_Plane``."""
    source: Literal["face", "entity", "unperiodized", "analytic", "none"]
    """Where ``raw`` and ``surface`` come from: the face's Geom surface, the file's B-spline entity (OCCT made the
    face's surface periodic), that periodic surface unperiodized (the entity unreadable), an analytic surface's exact
    conversion (``surface`` only), or nowhere."""
    raw: RawSurface | None
    surface: SurfaceData | None
    """The polarcad surface (bit for bit ``raw`` when there is one); None when refused or not converted (``error``)."""
    error: tuple[str, str] | None
    """(error class name, message) of the refusal, or None."""
    boundary: list[BoundaryRecord]
    """With ``Request.samples``: the face's boundary edges against its surface; otherwise empty."""


class StepRecords(TypedDict):
    """Everything the child read of a file (``read_step_records``)."""

    occt: str
    """The OCP distribution and version that read it."""
    roots: int
    """The number of root shapes transferred."""
    unit_mm: float | None
    """The file's one length unit in millimetres, None when unknown, several or undeclared."""
    unit: str
    """The :data:`LENGTH_UNITS` name of the unit every length of these records is in.

    The file's own unit (its numbers as written) when the file declares one unit
    that polarcad writes; otherwise ``"mm"``: OCCT's reader converted the numbers
    to millimetres.
    """
    millimetres_per_unit: float
    """Millimetres per :attr:`unit` (1.0 for ``"mm"``, 25.4 for ``"inch"``)."""
    edges: list[EdgeRecord]
    """One per curve edge, in order."""
    skipped: int
    """Edges left out: degenerated, or without a 3D curve."""
    messages: list[MessageRecord]
    entity_count: int
    entities: list[EntityRecord] | None
    """With ``Request.entities``; None otherwise."""
    trim: NotRequired[CurveData]
    """With ``Request.trim``: the exact piece asked for."""
    fingerprint: NotRequired[dict[str, Any]]
    """With ``Request.fingerprint``: counts, adjacency, properties, curves and surfaces (plain data)."""
    faces: NotRequired[list[FaceRecord]]
    """One per face, in OCCT's order (records from a child without the field: none)."""
    surface_entities: NotRequired[list[dict[str, Any]]]
    """With ``Request.entities``: every B-spline surface entity as parsed (``polarcad.occt.step.surfaces.surface_entity_records``)."""


class ChildSuccess(TypedDict):
    """The child's answer when it read the file."""

    status: Literal["ok"]
    data: StepRecords


ChildFailure = TypedDict("ChildFailure", {"status": Literal["error"], "class": str, "message": str})
"""The child's answer when it failed: the error's class name (a :mod:`polarcad.errors` class or ``StepError``) and message."""

ChildResult = ChildSuccess | ChildFailure
"""What the child writes to its result file (pickled)."""
