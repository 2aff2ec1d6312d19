"""The stack-free half of the two CAD-stack adapters: one table of operations and its generator.

:mod:`polarcad.build123d` and :mod:`polarcad.cadquery` have the same five
functions -- ``to_edge``, ``from_edge``, ``edge_curve``, ``trim``, ``bezier_edges``
-- written once, in :data:`~polarcad.adapters.table.OPERATIONS`. A stack module
imports its framework, describes it in a :class:`Stack` (its edge class, how it
wraps and unwraps a ``TopoDS_Edge``, the convention its own ``Edge.trim`` takes,
its idioms for the examples) and declares what :func:`generate` made; then it
adds only its own types and idioms (build123d's ``BezierSegment``, CadQuery's
``Workplane.bezier_segment``).

This package imports no CAD framework and no OCP: the occt functions the table
names are imported at their first call.

>>> from polarcad.adapters import OPERATIONS
>>> {operation.name: operation.occt.path for operation in OPERATIONS}["bezier_edges"]
'polarcad.occt.edges.bezier_edges'
"""

from polarcad.adapters.generator import Adapter, generate
from polarcad.adapters.stack import BY, By, Examples, Stack, missing_stack
from polarcad.adapters.table import OPERATIONS, BezierEdges, EdgeCurveOf, FromEdge, Operation, Position, ToEdge, Trim, TrimByMode

__all__ = [
    "BY",
    "OPERATIONS",
    "Adapter",
    "BezierEdges",
    "By",
    "EdgeCurveOf",
    "Examples",
    "FromEdge",
    "Operation",
    "Position",
    "Stack",
    "ToEdge",
    "Trim",
    "TrimByMode",
    "generate",
    "missing_stack",
]
