"""``polarcad plot``: a picture of a STEP file's edge, the piece ``polarcad trim`` would write, or every edge's deviation.

:func:`plot_step` draws from a file what the command asks; a piece
(``--from/--to/--by``) is asked of the STEP reader's child exactly as
``polarcad trim`` asks for it (:func:`polarcad.occt.step.read.read_trimmed_edge`,
the same request), so the polygon drawn is the control polygon of the file
``trim`` writes, bit for bit; the result (:class:`StepPlot`) carries both.
The drawing itself is :func:`polarcad.tools.report.plot_curve`'s.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError
from polarcad.occt import STEP_TIMEOUT
from polarcad.occt.output import refuse_same_file
from polarcad.tools.report import FORMATS, plot_curve, plot_deviation, plot_nli_triangle, save_figure
from polarcad.tools.workflows import position_text

__all__ = ["StepPlot", "plot_step"]

Curve = BezierCurve | BSplineCurve


@dataclass(frozen=True)
class StepPlot:
    """What :func:`plot_step` drew: the file written, and for one edge its curve and the piece.

    ``os.fspath`` and ``str`` of it are the path of the picture.

    Examples
    --------
    >>> plot = StepPlot(Path("out.png"), None, None, None, None)
    >>> str(plot), os.fspath(plot)
    ('out.png', 'out.png')
    """

    path: Path
    """The PNG or SVG written."""
    edge: int | None
    """The edge drawn (None: the deviation plot of every edge)."""
    curve: Curve | None
    """The edge's curve on its range, as :func:`polarcad.import_step` lists it (None for the deviation plot)."""
    piece: Curve | None
    """The piece drawn (``--from/--to``): the one ``polarcad trim`` with the same options writes; else None."""
    polygon: np.ndarray | None
    """The piece's control polygon as drawn: (number of points, 2), the plot's two coordinates; else None."""

    def __fspath__(self) -> str:
        return os.fspath(self.path)

    def __str__(self) -> str:
        return str(self.path)


def _check_plot_choices(edge: int | None, interval: Any, nli: float | None, deviation: bool, by: str, extrapolate: bool) -> None:
    """Refuse the combinations of :func:`plot_step`'s choices that contradict each other, naming both."""
    if deviation:
        choices = (("an edge (--edge)", edge), ("a piece (--from/--to)", interval), ("an NLI parameter (--nli)", nli))
        given = " and ".join(name for name, value in choices if value is not None)
        if given:
            raise InvalidParameterError(f"the deviation plot (--deviation) shows every edge: expected no other choice with it, got {given}")
    if nli is not None and interval is not None:
        raise InvalidParameterError(
            "the NLI triangle (--nli) is drawn over the whole edge: expected no piece (--from/--to) with it, "
            f"got [{position_text(interval[0])}, {position_text(interval[1])}]"
        )
    if interval is None and (by != "parameter" or extrapolate):
        named = ((f"by={by!r} (--by)", by != "parameter"), ("extrapolate (--extrapolate)", extrapolate))
        given = " and ".join(name for name, used in named if used)
        raise InvalidParameterError(f"{given} describe a piece's ends: expected a piece (--from/--to) with them, got none")


def _plot_piece(
    path: str | os.PathLike[str], output: Path, edge: int, interval: tuple[Any, Any], by: str, extrapolate: bool, timeout: float
) -> StepPlot:
    """Edge ``edge`` and the piece ``polarcad trim`` would write, drawn; the polygon read back from the drawing."""
    from polarcad.occt.step.read import read_trimmed_edge

    start, end = interval
    found = read_trimmed_edge(path, edge, start, end, by=by, timeout=timeout, extrapolate=extrapolate)
    label = f"piece from {position_text(start)} to {position_text(end)} (by {by})"
    figure = plot_curve(found.curve, path=None, title=f"{Path(path).name}, edge {edge}", piece=found.piece, piece_label=label)
    (drawn,) = [line for line in figure.axes[0].lines if line.get_label() == "its control polygon"]
    polygon = np.asarray(drawn.get_xydata(), dtype=np.float64)
    save_figure(figure, output)
    return StepPlot(output, edge, found.curve, found.piece, polygon)


def plot_step(
    path: str | os.PathLike[str],
    output: str | os.PathLike[str],
    edge: int | None = None,
    interval: tuple[Any, Any] | None = None,
    nli: float | None = None,
    deviation: bool = False,
    *,
    by: str = "parameter",
    extrapolate: bool = False,
    timeout: float = STEP_TIMEOUT,
) -> StepPlot:
    """Plot from a STEP file (what ``polarcad plot`` runs): one edge's curve, a piece of it, its NLI triangle, or every edge's deviation.

    ``edge`` (default 0) numbers the curve edges as :func:`polarcad.import_step`
    and ``polarcad edges`` list them. ``interval`` = (start, end) draws the
    edge's curve and the piece from start to end, with their control
    polygons: start and end are positions in the convention ``by``
    (``parameter``, ``normalized``, ``length``, ``fraction``, ``point``:
    :data:`polarcad.occt.positions.BY`), with ``extrapolate``, exactly as
    :func:`polarcad.tools.workflows.trim_step` (``polarcad trim``) takes
    them, and the piece is the one it writes (asked of the reader's child by
    the same request). ``nli`` draws the NLI triangle at that parameter of
    the edge's polarcad curve instead (Bezier edges); ``deviation`` plots
    :func:`polarcad.tools.validate.validate_step`'s per-edge deviations.
    PNG or SVG by the suffix of ``output``. Contradictory choices are refused
    (``deviation`` plots every edge, so it takes no edge, interval or
    ``nli``; ``nli`` draws the whole edge, so it takes no interval; ``by``
    and ``extrapolate`` need an interval).

    Returns
    -------
    StepPlot
        The picture's path, and for a piece the edge's curve, the piece and
        its polygon as drawn.

    Raises
    ------
    InvalidParameterError
        Contradictory choices, no such edge, or a piece ``polarcad trim``
        refuses (out of range: the message names the range).

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> source = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]), folder / "in.step")
    >>> plot = plot_step(source, folder / "piece.svg", 0, (0.25, 0.75))
    >>> plot.piece.points[:, :2].tolist(), plot.polygon.tolist()
    ([[1.0, 0.75], [2.0, 1.25], [3.0, 0.75]], [[1.0, 0.75], [2.0, 1.25], [3.0, 0.75]])
    """
    output = Path(os.fspath(output))
    if output.suffix.lower() not in FORMATS:
        raise InvalidParameterError(f"plots are written as PNG or SVG: expected a .png or .svg path, got {output.name!r}")
    _check_plot_choices(edge, interval, nli, deviation, by, extrapolate)
    refuse_same_file(output, [path], "the plot")
    if deviation:
        from polarcad.tools.validate import validate_step

        report = validate_step(path, timeout=timeout)
        plot_deviation([{"edge": e.index, "kind": e.kind, "deviation": e.deviation} for e in report.edges], output)
        return StepPlot(output, None, None, None, None)
    edge = 0 if edge is None else edge
    if interval is not None:
        return _plot_piece(path, output, edge, interval, by, extrapolate, timeout)
    return _plot_edge(path, output, edge, nli, timeout)


def _plot_edge(path: str | os.PathLike[str], output: Path, edge: int, nli: float | None, timeout: float) -> StepPlot:
    """Edge ``edge``'s curve and control polygon, or its NLI triangle at ``nli``."""
    from polarcad.occt import import_step

    curves = import_step(path, timeout=timeout)
    if isinstance(edge, bool) or not isinstance(edge, (int, np.integer)) or not 0 <= edge < len(curves):
        raise InvalidParameterError(f"expected an edge number 0 .. {len(curves) - 1} of {path}, got {edge!r}")
    curve = curves[edge]
    if nli is not None:
        if not isinstance(curve, BezierCurve):
            raise InvalidParameterError(
                f"the NLI triangle is drawn for a Bezier edge, got a B-spline at edge {edge} (polarcad bezierize first)"
            )
        plot_nli_triangle(curve, nli, path=output)
    else:
        plot_curve(curve, None, output, title=f"{Path(path).name}, edge {edge}")
    return StepPlot(output, int(edge), curve, None, None)
