"""The ONE table of the adapters' face operations: ``face``, ``surface``, ``patch``, ``iso_edges`` for every stack.

As :mod:`polarcad.adapters.table` does for edges, a row holds the signature (a
``Protocol`` generic in the stack's face class ``F``, and its edge class ``E``
for ``iso_edges``), the function that does the work (imported at its first
call: no OCP and no framework here), the body given the stack, and the
NumPy-style docstring with one example in the stack's idioms
(:class:`FaceExamples`). :func:`generate_faces` makes a stack's four functions.

The convention is the framework's own, as ``trim``'s is for edges:
``patch(face, u0, u1, v0, v1)`` takes what the framework's ``Face`` methods
take (``by=`` the stack's ``FaceStack.by``): build123d's ``position_at`` /
``normal_at`` / ``location_at`` take u, v normalized 0..1 over the face's
``BRepTools::UVBounds`` (``by="normalized"``); CadQuery's ``positionAt`` /
``normalAt`` / ``Face.trim`` take the native parameters of the face's surface
(``by="parameter"``). The patch is of the face's SURFACE over that rectangle
(as CadQuery's ``Face.trim(u0, u1, v0, v1)``: trimming wires and holes are
not kept), exact through the polar form, and it keeps the
face's orientation: at every point the framework's normal of the patch is the
face's own (see :func:`polarcad.adapters.face_work.patch_face`).

>>> [operation.name for operation in FACE_OPERATIONS]
['face', 'surface', 'patch', 'iso_edges']
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Generic, Literal, Protocol, TypeVar, cast

from polarcad.adapters.generator import finish, render, signature_of
from polarcad.adapters.stack import Stack, unwrapped
from polarcad.adapters.table import OcctFunction, Operation, StackDefault
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.errors import InvalidParameterError

if TYPE_CHECKING:
    from OCP.TopoDS import TopoDS_Face

__all__ = [
    "FACE_BY", "FACE_OPERATIONS", "FaceAdapter", "FaceBy", "FaceExamples", "FaceStack", "IsoEdges", "Patch", "SurfaceOf", "ToFace",
    "generate_faces",
]  # fmt: skip

F = TypeVar("F")
F_co = TypeVar("F_co", covariant=True)
F_contra = TypeVar("F_contra", contravariant=True)
E = TypeVar("E")

FaceBy = Literal["normalized", "parameter"]
"""How ``patch`` measures u and v: 0 to 1 over the face's UV bounds, or the native parameters of its surface."""
FACE_BY: tuple[FaceBy, ...] = ("normalized", "parameter")


class ToFace(Protocol[F_co]):
    """``face(surface)`` of a stack whose faces are ``F_co``."""

    def __call__(self, surface: BezierSurface | BSplineSurface) -> F_co:
        """The operation's parameters, named and typed as the stack module's function has them."""


class SurfaceOf(Protocol[F_contra]):
    """``surface(face)`` of a stack whose faces are ``F_contra``."""

    def __call__(self, face: F_contra) -> BezierSurface | BSplineSurface:
        """The operation's parameters, named and typed as the stack module's function has them."""


class Patch(Protocol[F]):
    """``patch(face, u0, u1, v0, v1, *, by=<the stack's>, extrapolate=False)`` of a stack whose faces are ``F``."""

    def __call__(self, face: F, u0: float, u1: float, v0: float, v1: float, *, by: FaceBy = "normalized", extrapolate: bool = False) -> F:
        """The operation's parameters, named and typed as the stack module's function has them (``by``'s default: the stack's)."""


class IsoEdges(Protocol[F_contra, E]):
    """``iso_edges(face)`` of a stack whose faces are ``F_contra`` and edges ``E``."""

    def __call__(self, face: F_contra) -> list[E]:
        """The operation's parameters, named and typed as the stack module's function has them."""


@dataclass(frozen=True)
class FaceExamples:
    """How a stack's own idiom reads in a face docstring example (the same examples in every stack).

    Parameters
    ----------
    setup : str
        The import line the examples need.
    cylinder : str
        An expression giving the framework's own lateral face of a cylinder of radius 2 and height 5 on the
        XY plane (its seam at x = 2, y = 0), as its users make it.
    quarter : str
        The framework's-convention ``u0, u1, v0, v1`` of that face's quarter turn from angle 0, whole height.
    outside : str
        The same with ``u1`` a quarter turn past the face's end.
    kind : str
        A template (``{}`` is the shape) giving a face's or edge's geometry kind, e.g. ``'CYLINDER'``.
    area : str
        A template giving a face's area as a float.
    valid : str
        A template giving the framework's own validity check of a face (BRepCheck), a bool.
    corner : str
        A template giving a face's point at its first corner (u0, v0) in the framework's own call, a tuple.
    """

    setup: str
    cylinder: str
    quarter: str
    outside: str
    kind: str
    area: str
    valid: str
    corner: str


@dataclass(frozen=True)
class FaceStack(Generic[F, E]):
    """A CAD stack's faces as the face generator sees them.

    Parameters
    ----------
    edges : Stack
        The stack's edges (its module, extra and edge class: ``iso_edges`` wraps its edges with it).
    face_type : type
        The stack's face class.
    face_name : str
        How docstrings and errors name it (``"build123d.Face"``).
    wrap, unwrap : callable
        A ``TopoDS_Face`` into the stack's face, and back (``unwrap`` only ever given a ``face_type``).
    by : {"normalized", "parameter"}
        What the framework's own ``Face`` methods take (:data:`FACE_BY`): ``patch``'s default ``by``.
    examples : FaceExamples
        The stack's idioms for the docstring examples.
    """

    edges: Stack[E]
    face_type: type[F]
    face_name: str
    wrap: Callable[[TopoDS_Face], F]
    unwrap: Callable[[F], TopoDS_Face]
    by: FaceBy
    examples: FaceExamples

    def __post_init__(self) -> None:
        if self.by not in FACE_BY:
            raise InvalidParameterError(f"a face stack's by is one of {', '.join(map(repr, FACE_BY))}, got {self.by!r}")

    def shape_of(self, face: object) -> TopoDS_Face:
        """The ``TopoDS_Face`` of one of the stack's faces, or a clear error for anything else.

        Examples
        --------
        >>> from polarcad.adapters import Examples, Stack
        >>> edges = Stack("toy", dict, "toy.Edge", "toy", dict, dict, Examples(*"abcdefghij"), "parameter")
        >>> faces = FaceStack(edges, list, "toy.Face", list, lambda face: face[0], "parameter", FaceExamples(*"abcdefgh"))
        >>> faces.shape_of(["the TopoDS_Face"])
        'the TopoDS_Face'
        >>> faces.shape_of("face")
        Traceback (most recent call last):
        ...
        polarcad.errors.UnsupportedCurveError: expected a toy.Face, got str
        """
        return unwrapped(face, self.face_type, self.face_name, self.unwrap)


@dataclass(frozen=True)
class FaceAdapter(Generic[F, E]):
    """The face functions :func:`generate_faces` made for one stack."""

    faces: FaceStack[F, E]
    face: ToFace[F]
    surface: SurfaceOf[F]
    patch: Patch[F]
    iso_edges: IsoEdges[F, E]


def _face(stack: FaceStack[F, Any], work: OcctFunction) -> ToFace[F]:
    def face(surface: BezierSurface | BSplineSurface) -> F:
        return stack.wrap(work(surface))

    return face


def _surface(stack: FaceStack[F, Any], work: OcctFunction) -> SurfaceOf[F]:
    def surface(face: F) -> BezierSurface | BSplineSurface:
        found: BezierSurface | BSplineSurface = work(stack.shape_of(face))
        return found

    return surface


def _patch(stack: FaceStack[F, Any], work: OcctFunction) -> Patch[F]:
    default = cast(FaceBy, StackDefault(stack.by))

    def patch(face: F, u0: float, u1: float, v0: float, v1: float, *, by: FaceBy = default, extrapolate: bool = False) -> F:
        if not isinstance(by, str) or by not in FACE_BY:
            raise InvalidParameterError(f"by is one of {', '.join(map(repr, FACE_BY))}, got {by!r}")
        shape = stack.shape_of(face)
        return stack.wrap(work(shape, u0, u1, v0, v1, by=str(by), extrapolate=extrapolate))

    return patch


def _iso_edges(stack: FaceStack[Any, E], work: OcctFunction) -> IsoEdges[Any, E]:
    def iso_edges(face: Any) -> list[E]:
        return [stack.edges.wrap(edge) for edge in work(stack.shape_of(face)) if edge is not None]

    return iso_edges


_NOT_A_FACE = (
    "UnsupportedCurveError",
    "``face`` is not a ``{face}``, or its surface is of a kind polarcad does not convert (offset, ...).",
)
_ANY_FACE = "A face on a Bezier, B-spline, plane, cylinder, cone, sphere, torus, revolution or extrusion surface."
_BY = (
    "by",
    "{{'normalized', 'parameter'}}, optional",
    "How u and v are measured: ``'normalized'`` 0 to 1 over the face's UV bounds (``BRepTools::UVBounds``),\n"
    "    ``'parameter'`` the native parameters of its surface. Defaults to ``{by}``, what {face}'s own {position} takes.",
)

FACE_OPERATIONS: tuple[Operation, ...] = (
    Operation(
        name="face",
        signature=ToFace,
        occt=OcctFunction("polarcad.occt.surfaces.to_topods_face"),
        build=_face,
        summary="An exact, untrimmed ``{face}`` of ``surface``: the whole surface, its boundary edges the exact iso-curves.",
        description=(
            "The face's surface is ``surface`` itself (poles and weights bit for bit) over its whole\n"
            "parameter rectangle ([0, 1] x [0, 1] for a Bezier surface, the domains for a B-spline);\n"
            "its four boundary edges carry the surface's own boundary curves, so the faces of\n"
            "neighbouring patches share their edges' curves bitwise."
        ),
        parameters=(
            ("surface", "BezierSurface or BSplineSurface", "Polynomial or rational, dimension 3 (an exact surface is rounded to float64)."),
        ),
        returns=("{face}", "A FORWARD face that passes ``BRepCheck_Analyzer``."),
        raises=(
            ("DegreeLimitError", "A degree above 25 in u or in v (OCCT's limit), naming the direction."),
            ("InvalidCurveError", "A surface OCCT cannot hold (see :func:`polarcad.occt.surfaces.to_topods_face`)."),
            ("UnsupportedCurveError", "``surface`` is not a polarcad surface."),
        ),
        see_also="polarcad.occt.surfaces.to_topods_face : The same face as a ``TopoDS_Face``.",
        example=(
            ">>> from polarcad.core.surface import BezierSurface\n"
            ">>> from {module} import face\n"
            ">>> saddle = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])\n"
            ">>> panel = face(saddle)\n"
            ">>> {kind:panel}, {valid:panel}, {corner:panel}\n"
            "('BEZIER', True, (0.0, 0.0, 0.0))"
        ),
    ),
    Operation(
        name="surface",
        signature=SurfaceOf,
        occt=OcctFunction("polarcad.occt.surfaces.surface_from_occt"),
        build=_surface,
        summary="The exact polarcad surface of a face: its surface over the face's UV bounds, the face's Location applied.",
        description=(
            "A Bezier or B-spline face gives its own poles, weights and knots restricted exactly to\n"
            "the face's UV bounds; a plane, cylinder, cone, sphere, torus, surface of revolution or\n"
            "of extrusion gives its exact rational B-spline form (the parameter maps: see\n"
            ":mod:`polarcad.occt.surface_kinds`). The surface's normal S_u x S_v is the OCCT\n"
            "surface's: on a face whose orientation is ``TopAbs_REVERSED`` the face's normal is its opposite."
        ),
        parameters=(("face", "{face}", _ANY_FACE),),
        returns=("BezierSurface or BSplineSurface", "The float64 surface of the face's rectangle."),
        raises=(_NOT_A_FACE, ("InvalidCurveError", "NaN or infinite poles, weights or knots, or non-positive weights.")),
        see_also="polarcad.occt.surfaces.surface_from_occt : The same for OCCT surfaces and ``TopoDS_Face``.",
        example=(
            ">>> {setup}\n"
            ">>> from {module} import surface\n"
            ">>> exact = surface({cylinder})\n"
            ">>> type(exact).__name__, exact.is_rational\n"
            "('BSplineSurface', True)"
        ),
    ),
    Operation(
        name="patch",
        signature=Patch,
        occt=OcctFunction("polarcad.adapters.face_work.patch_face"),
        build=_patch,
        summary="ONE exact face: the patch [u0, u1] x [v0, v1] of the face's surface, u and v as {face}'s {position} takes them.",
        description=(
            "u and v are measured as ``by`` says, by default as {face}'s own {position} measures them\n"
            "(``by={by}``), so that the patch's first corner is the face's point at (u0, v0) and every\n"
            "point of the patch is the face's point at the mapped parameters (for Bezier and B-spline\n"
            "faces an affine map each way).\n"
            "A Bezier or B-spline face's patch is exact through the polar form (control points\n"
            "F[a^(m-i) b^i ; c^(n-j) d^j]); a plane, cylinder, cone, sphere, torus, revolution or\n"
            "extrusion face gives the exact rational B-spline patch (its parameters the native ones at\n"
            "its knots, the stereographic map of an angle between: :mod:`polarcad.occt.surface_kinds`).\n"
            "u0 > u1 or v0 > v1 runs the patch\n"
            "backwards; the patch keeps the face's orientation (each reversed run, and a ``TopAbs_REVERSED``\n"
            "face, flips the patch's orientation once), so {face}'s normal of the patch is the face's own at\n"
            "every point. The patch is of the face's surface, not of its trimming wires (holes are not kept)."
        ),
        parameters=(
            ("face", "{face}", _ANY_FACE),
            ("u0", "float", "Where the patch starts in u, in the convention ``by``."),
            ("u1", "float", "Where it ends in u; ``u0`` == ``u1`` is refused."),
            ("v0", "float", "Where the patch starts in v."),
            ("v1", "float", "Where it ends in v; ``v0`` == ``v1`` is refused."),
            _BY,
            (
                "extrapolate",
                "bool, optional",
                "Let the rectangle leave the face's UV bounds (the surface extends; an angle at most one turn, a\n"
                "    sphere's latitude within [-pi/2, pi/2]). Defaults to False.",
            ),
        ),
        returns=("{face}", "One face on the patch's rectangle, BRepCheck valid."),
        raises=(
            (
                "InvalidParameterError",
                "A value off the face's UV bounds without ``extrapolate`` (the message names the range in ``by``'s\n"
                "    units), u0 == u1 or v0 == v1, a value that is not a finite real, an unknown ``by``, ``extrapolate`` not a\n"
                "    bool, more than one turn of an angle.",
            ),
            _NOT_A_FACE,
        ),
        see_also=(
            "polarcad.adapters.face_work.patch_face : The same for ``TopoDS_Face``.\n"
            "polarcad.BSplineSurface.trim : The exact patch of a B-spline surface."
        ),
        example=(
            ">>> import math\n"
            ">>> {setup}\n"
            ">>> from {module} import patch\n"
            ">>> side = {cylinder}\n"
            ">>> quarter = patch(side, {quarter})  # by={by}: a quarter turn, the whole height\n"
            ">>> {kind:quarter}, {valid:quarter}, {corner:quarter}\n"
            "('BSPLINE', True, (2.0, 0.0, 0.0))\n"
            ">>> patch(side, {outside})  # doctest: +ELLIPSIS\n"
            "Traceback (most recent call last):\n"
            "...\n"
            "polarcad.errors.InvalidParameterError: u1 ... lies outside the face's u range [...] (by={by}); pass extrapolate=True ..."
        ),
        stack_defaults=("by",),
    ),
    Operation(
        name="iso_edges",
        signature=IsoEdges,
        occt=OcctFunction("polarcad.occt.surfaces.iso_edges"),
        build=_iso_edges,
        summary="The exact boundary iso-curves of a face's surface over its UV bounds, as {edge}s.",
        description=(
            "The curves u = u_min, u = u_max, v = v_min, v = v_max of the face's surface (:func:`surface`),\n"
            "in that order, each the surface's exact iso-curve (``iso_u`` / ``iso_v``: the blossom with every\n"
            "argument of one direction at that value; its control points the boundary row of poles bit for\n"
            "bit), as exact edges running with the other parameter (see :func:`polarcad.occt.surfaces.iso_edges`);\n"
            "a side that collapses to a point (a sphere's pole, a cone's apex) is left out."
        ),
        parameters=(("face", "{face}", _ANY_FACE),),
        returns=("list of {edge}", "The boundary iso-curve edges (a collapsed boundary, such as a sphere's pole, left out)."),
        raises=(_NOT_A_FACE,),
        see_also="polarcad.occt.surfaces.iso_edges : The same as ``TopoDS_Edge`` objects.",
        example=(
            ">>> from polarcad.core.surface import BezierSurface\n"
            ">>> from {module} import face, iso_edges\n"
            ">>> saddle = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])\n"
            ">>> edges = iso_edges(face(saddle))\n"
            ">>> len(edges), sorted({{{kind:edge} for edge in edges}})\n"
            "(4, ['BEZIER'])"
        ),
    ),
)


def _words(stack: FaceStack[Any, Any]) -> dict[str, str]:
    """What the face table's texts may name of the stack, beside its idioms."""
    examples = stack.examples
    return {
        "face": stack.face_name,
        "edge": stack.edges.edge_name,
        "module": stack.edges.module,
        "extra": stack.edges.extra,
        "by": repr(stack.by),
        "position": "position_at" if stack.by == "normalized" else "positionAt",
        "table": "polarcad.adapters.faces",
    } | {name: getattr(examples, name) for name in FaceExamples.__dataclass_fields__}


def generate_faces(stack: FaceStack[F, E]) -> FaceAdapter[F, E]:
    """The face functions of one stack: every row of :data:`FACE_OPERATIONS`, in the stack's words.

    Parameters
    ----------
    stack : FaceStack
        The stack's face class, how it wraps and unwraps a ``TopoDS_Face``, its convention and idioms.

    Returns
    -------
    FaceAdapter
        ``face``, ``surface``, ``patch`` and ``iso_edges`` of the stack.

    Raises
    ------
    TypeError
        A row whose body and signature disagree (a bug of the table).

    Examples
    --------
    >>> import inspect
    >>> from polarcad.adapters import Examples, Stack
    >>> edges = Stack("toy", dict, "toy.Edge", "toy", dict, dict, Examples(*"abcdefghij"), "parameter")
    >>> faces = FaceStack(edges, list, "toy.Face", list, lambda face: face[0], "normalized", FaceExamples(*"abcdefgh"))
    >>> made = generate_faces(faces)
    >>> made.patch.__module__, str(inspect.signature(made.patch).parameters["by"])
    ('toy', "by: Literal['normalized', 'parameter'] = 'normalized'")
    >>> made.patch("not a face", 0, 1, 0, 1)
    Traceback (most recent call last):
    ...
    polarcad.errors.UnsupportedCurveError: expected a toy.Face, got str
    """

    def binding(variable: TypeVar) -> type:
        return stack.face_type if variable.__name__.startswith("F") else stack.edges.edge_type

    made: dict[str, Callable[..., Any]] = {}
    for operation in FACE_OPERATIONS:
        function = operation.build(stack, operation.occt)
        signature = signature_of(operation.name, function, operation.signature, binding, operation.stack_defaults)
        made[operation.name] = finish(function, operation.name, stack.edges.module, signature, render(operation, signature, _words(stack)))
    return FaceAdapter(stack, made["face"], made["surface"], made["patch"], made["iso_edges"])
