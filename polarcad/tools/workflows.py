"""The STEP workflows behind the ``polarcad trim`` and ``polarcad bezierize`` commands.

Each reads a file with :mod:`polarcad.occt.step` (in its child process) and
writes a lossless STEP file of exact pieces.

>>> import tempfile, pathlib, polarcad
>>> with tempfile.TemporaryDirectory() as folder:
...     source = polarcad.export_step(polarcad.BezierCurve([[0.0], [4.0]]), pathlib.Path(folder) / "in.step")
...     trim_step(source, pathlib.Path(folder) / "out.step", 0, 0.5, 0.75).points[:, 0].tolist()
[2.0, 3.0]
"""

from __future__ import annotations

import os
from pathlib import Path

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import StepError
from polarcad.occt import STEP_TIMEOUT

__all__ = ["trim_step", "bezierize_step"]


def trim_step(
    source: str | os.PathLike[str],
    target: str | os.PathLike[str],
    edge: int,
    a: float,
    b: float,
    *,
    timeout: float = STEP_TIMEOUT,
) -> BezierCurve | BSplineCurve:
    """Write the exact piece of edge ``edge`` of ``source`` over its curve's native parameters [a, b] to ``target``.

    ``edge`` numbers the curve edges as :func:`polarcad.import_step` lists them (from
    0); [a, b] is in the parameters of the edge's untrimmed curve, whatever the
    edge's own range (a > b: the reversed piece), as
    :func:`polarcad.occt.edges.trim_edge` takes them
    (:func:`polarcad.occt.step.read.read_trimmed_piece`). The output file holds
    the piece alone, written losslessly.

    Returns
    -------
    BezierCurve or BSplineCurve
        The piece written.

    Raises
    ------
    StepError
        ``source`` cannot be read or ``target`` cannot be written.
    InvalidParameterError
        No such edge, or a, b not finite, equal, or outside a B-spline's domain.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.workflows import trim_step
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]), pathlib.Path(folder) / "in.step")
    ...     piece = trim_step(source, pathlib.Path(folder) / "out.step", 0, 0.25, 0.75)
    >>> piece.points[:, :2].tolist()
    [[1.0, 0.75], [2.0, 1.25], [3.0, 0.75]]
    >>> type(piece).__name__
    'BezierCurve'
    """
    from polarcad.occt.step import export_step, read_trimmed_piece

    piece = read_trimmed_piece(source, edge, a, b, timeout=timeout)
    export_step([piece], target)
    return piece


def bezierize_step(source: str | os.PathLike[str], target: str | os.PathLike[str], *, timeout: float = STEP_TIMEOUT) -> int:
    """Write every curve edge of ``source`` as its exact Bezier pieces to ``target``; return the number of pieces.

    Each edge's curve (:func:`polarcad.import_step`) is cut at its knots
    (:meth:`polarcad.BSplineCurve.bezier_pieces`, joins bitwise equal), as
    :func:`polarcad.occt.edges.bezier_edges` does, and consecutive
    pieces share their join vertex. The output is a wireframe of the pieces
    (faces are not kept), written losslessly.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.workflows import bezierize_step
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(spline, pathlib.Path(folder) / "in.step")
    ...     bezierize_step(source, pathlib.Path(folder) / "out.step")
    2
    """
    from polarcad.occt import edges
    from polarcad.occt.step import export_step, import_step

    curves = import_step(source, timeout=timeout)
    if not curves:
        raise StepError(f"{Path(os.fspath(source))} has no curve edge to cut into Bezier pieces")
    shapes, count = [], 0
    for curve in curves:
        pieces = [curve] if isinstance(curve, BezierCurve) else list(curve.bezier_pieces())
        shapes.extend(edges.to_topods_edges(pieces))
        count += len(pieces)
    export_step(shapes, target)
    return count
