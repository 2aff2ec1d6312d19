"""The bridge to OpenCASCADE: the only package that imports OCP.

Nothing is imported from OCP until one of these functions is called, so
``import polarcad`` works without any CAD stack; without OCP they raise
:class:`~polarcad.MissingDependencyError` naming the extras to install.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve

__all__ = ["STEP_TIMEOUT", "to_occt", "from_occt", "to_topods_edge", "export_step", "import_step"]

STEP_TIMEOUT = 120.0
"""Seconds OCCT's STEP reader may take (in its child process) before it is stopped."""


def to_occt(curve: BezierCurve | BSplineCurve) -> Any:
    """The ``Geom_BezierCurve`` or ``Geom_BSplineCurve`` of a polarcad curve (see :func:`polarcad.occt.convert.to_occt`).

    >>> import polarcad
    >>> polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]])).Degree()
    1
    """
    from polarcad.occt import convert

    return convert.to_occt(curve)


def from_occt(obj: Any) -> BezierCurve | BSplineCurve:
    """The polarcad curve of an OCCT curve or edge, on its range (see :func:`polarcad.occt.convert.from_occt`).

    >>> import polarcad
    >>> polarcad.from_occt(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))).points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    from polarcad.occt import convert

    return convert.from_occt(obj)


def to_topods_edge(curve: BezierCurve | BSplineCurve) -> Any:
    """An exact, untrimmed ``TopoDS_Edge`` (see :func:`polarcad.occt.edges.to_topods_edge`).

    >>> import polarcad
    >>> polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])).IsNull()
    False
    """
    from polarcad.occt import edges

    return edges.to_topods_edge(curve)


def export_step(items: Any, path: str | os.PathLike[str]) -> Path:
    """Write curves and shapes to a lossless STEP file (see :func:`polarcad.occt.step.export_step`).

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step").name
    'a.step'
    """
    from polarcad.occt import step

    return step.export_step(items, path)


def import_step(path: str | os.PathLike[str], *, timeout: float | None = None) -> list[BezierCurve | BSplineCurve]:
    """The polarcad curve of every edge of a STEP file, in order (see :func:`polarcad.occt.step.import_step`).

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
    ...     polarcad.import_step(path)[0].points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    from polarcad.occt import step

    return step.import_step(path, timeout=STEP_TIMEOUT if timeout is None else timeout)
