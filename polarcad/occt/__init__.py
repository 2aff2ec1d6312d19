"""The bridge to OpenCASCADE: the only package that imports OCP.

Nothing is imported from OCP until one of these functions is called, so
``import polarcad`` works without any CAD stack; without OCP they raise
:class:`~polarcad.MissingDependencyError` naming the extras to install.
"""

from __future__ import annotations

from typing import Any

from polarcad.core.bezier import BezierCurve

__all__ = ["to_occt", "from_occt", "to_topods_edge"]


def to_occt(curve: BezierCurve) -> Any:
    """The ``Geom_BezierCurve`` of a polarcad curve (see :func:`polarcad.occt.convert.to_occt`).

    >>> import polarcad
    >>> polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]])).Degree()
    1
    """
    from polarcad.occt import convert

    return convert.to_occt(curve)


def from_occt(obj: Any) -> BezierCurve:
    """The polarcad curve of an OCCT curve or edge, on its range (see :func:`polarcad.occt.convert.from_occt`).

    >>> import polarcad
    >>> polarcad.from_occt(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))).points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    from polarcad.occt import convert

    return convert.from_occt(obj)


def to_topods_edge(curve: BezierCurve) -> Any:
    """An exact, untrimmed ``TopoDS_Edge`` (see :func:`polarcad.occt.edges.to_topods_edge`).

    >>> import polarcad
    >>> polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])).IsNull()
    False
    """
    from polarcad.occt import edges

    return edges.to_topods_edge(curve)
