"""``polarcad edges FILE``: every curve edge of a STEP file, numbered as ``trim`` and ``plot`` take them.

One row per curve edge, in the order polarcad reads the file (the ``--edge N``
of the other commands): its kind (:func:`polarcad.tools.validate.edges.edge_kind`:
a one-span B-spline is a Bezier curve), degree, rational or not, the native
parameter range OCCT holds, the certified arc length of polarcad's exact piece
(:meth:`polarcad.BezierCurve.length`, with its error bound), the orientation
of the edge in its shape (``reversed``: the edge runs against its curve's
parameter) and the two end points of the range, in the file's length unit.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

from polarcad.errors import PolarcadError

__all__ = ["EdgeRow", "EdgeListing", "list_edges"]


@dataclass(frozen=True)
class EdgeRow:
    """One curve edge of a STEP file."""

    index: int
    """0-based, in file order: the ``--edge N`` of ``polarcad trim`` and ``plot``."""
    kind: str
    """``Bezier``, ``B-spline``, ``line``, ``circle``, ``ellipse``, ... (the validator's names)."""
    occt_type: str
    """The untrimmed OCCT curve's type, e.g. ``Geom_BSplineCurve``."""
    degree: int | None
    """The degree of polarcad's exact piece (None: polarcad refused the curve, see ``error``)."""
    rational: bool | None
    range: tuple[float, float]
    """The edge's native parameter range [first, last] as OCCT holds it."""
    length: float | None
    """The arc length of the piece over the range, in the file's unit (None with ``error``)."""
    length_bound: float | None
    """A proven bound on the length's error."""
    orientation: str
    """``forward`` or ``reversed`` (the edge's orientation in its shape)."""
    start: tuple[float, ...] | None
    """The curve's point at ``range[0]`` (where a ``reversed`` edge ends)."""
    end: tuple[float, ...] | None
    """The curve's point at ``range[1]``."""
    error: str | None
    """Why polarcad has no exact piece for this edge (None when it has one)."""


@dataclass(frozen=True)
class EdgeListing:
    """What :func:`list_edges` read: the file's unit, its edges and how many were skipped."""

    path: str
    unit: str
    edges: tuple[EdgeRow, ...]
    skipped: int
    """Degenerated edges and edges without a 3D curve (not numbered)."""

    def to_text(self) -> str:
        """An aligned table with one line per edge, then the number of edges skipped.

        >>> row = EdgeRow(0, "circle", "Geom_Circle", 2, True, (0.0, 1.5707963267948966), 15.707963267948966, 3.6e-15,
        ...               "reversed", (10.0, 0.0, 0.0), (0.0, 10.0, 0.0), None)
        >>> print(EdgeListing("part.step", "mm", (row,), 0).to_text())
        part.step: 1 curve edge, lengths in mm
        edge  kind    degree  rational  range                 length     orientation  first -> last
           0  circle       2  yes       [0, 1.5707963267949]  15.707963  reversed     (10, 0, 0) -> (0, 10, 0)
        """
        from polarcad.tools.validate.report import counted

        header = ("edge", "kind", "degree", "rational", "range", "length", "orientation", "first -> last")
        rows = [header, *(_cells(row) for row in self.edges)]
        widths = [max(len(cells[k]) for cells in rows) for k in range(len(header))]
        right = {0, 2}  # numbers right-aligned
        lines = [f"{self.path}: {counted(len(self.edges), 'curve edge')}, lengths in {self.unit}"]
        for cells in rows:
            line = "  ".join(cell.rjust(w) if k in right else cell.ljust(w) for k, (cell, w) in enumerate(zip(cells, widths, strict=True)))
            lines.append(line.rstrip())
        if self.skipped:
            lines.append(f"({counted(self.skipped, 'degenerated edge')} without a 3D curve not listed)")
        return "\n".join(lines)


def _number(value: float) -> str:
    return f"{value:.14g}"


def _point(point: tuple[float, ...] | None) -> str:
    return "?" if point is None else "(" + ", ".join(f"{c:.8g}" for c in point) + ")"


def _cells(row: EdgeRow) -> tuple[str, ...]:
    rational = "?" if row.rational is None else ("yes" if row.rational else "no")
    length = "?" if row.length is None else f"{row.length:.8g}"
    ends = f"{_point(row.start)} -> {_point(row.end)}" if row.error is None else f"refused: {row.error}"
    degree = "?" if row.degree is None else str(row.degree)
    return (str(row.index), row.kind, degree, rational, f"[{_number(row.range[0])}, {_number(row.range[1])}]", length,
            row.orientation, ends)  # fmt: skip


def _row(index: int, record: Any) -> EdgeRow:
    """One edge record of :func:`polarcad.occt.step.read_step_records` as a row (its piece measured here)."""
    from polarcad.occt.step.read import curve_from_record
    from polarcad.tools.validate.edges import edge_kind

    first, last = (float(value) for value in record["range"])
    orientation = "reversed" if record["reversed"] else "forward"
    kind = edge_kind(record)
    if record["curve"] is None:
        message = record["error"][1] if record["error"] is not None else "no exact piece"
        return EdgeRow(index, kind, record["type"], None, None, (first, last), None, None, orientation, None, None, message)
    curve = curve_from_record(record["curve"])
    try:
        length, bound = curve.length(with_bound=True)
    except PolarcadError as error:  # e.g. a piece whose length cannot be certified: say so in the row
        length, bound = math.nan, math.inf
        message: str | None = str(error)
    else:
        message = None
    ends = curve.evaluate([0.0, 1.0]) if curve.__class__.__name__ == "BezierCurve" else curve.evaluate(list(curve.domain))
    return EdgeRow(
        index, kind, record["type"], curve.degree, curve.is_rational, (first, last), float(length), float(bound), orientation,
        tuple(float(c) for c in ends[0]), tuple(float(c) for c in ends[1]), message,
    )  # fmt: skip


def list_edges(path: str | os.PathLike[str], timeout: float | None = None) -> EdgeListing:
    """Every curve edge of a STEP file, numbered as ``polarcad trim`` / ``plot`` take them (what ``polarcad edges`` prints).

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    timeout : float, optional
        Seconds OCCT's reader may take (default :data:`polarcad.occt.STEP_TIMEOUT`).

    Returns
    -------
    EdgeListing
        The file's length unit and one :class:`EdgeRow` per curve edge.

    Raises
    ------
    StepError
        When the file cannot be read (missing, not STEP, the reader crashed or timed out).

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> path = polarcad.export_step([polarcad.BezierCurve([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])], folder / "line.step")
    >>> row = list_edges(path).edges[0]
    >>> row.kind, row.degree, row.length, row.orientation
    ('Bezier', 1, 5.0, 'forward')
    """
    from polarcad.occt import step

    records = step.read_step_records(path, timeout=step.DEFAULT_TIMEOUT if timeout is None else timeout)
    rows = tuple(_row(index, record) for index, record in enumerate(records["edges"]))
    return EdgeListing(str(path), records["unit"], rows, int(records["skipped"]))
