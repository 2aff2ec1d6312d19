"""Checks of STEP files: what ``polarcad validate`` reports.

OCCT's own checker (``BRepCheck_Analyzer``) calls an edge with NaN poles valid,
and its STEP reader silently enlarges a vertex's tolerance until it covers the
vertex's distance from its curve, or silently drops a curve it cannot hold (a
negative weight, degree 26). :func:`validate_step` reads the file as OCCT does
(in a child process, :func:`polarcad.occt.step.read_step_records`) and checks
the data directly:

==================  ==========================================================================
check               a finding when
==================  ==========================================================================
``non-finite``      a pole, weight or knot of an edge's OCCT curve, or a coordinate or weight
                    of a B-spline entity of the file, is NaN or infinite (read directly from
                    the ``Geom`` curve / the parsed entity, not through a polarcad curve,
                    which refuses NaN)
``weights``         a weight is zero or negative (edge curve or file entity)
``degree``          a degree above 25, OCCT's limit (OCCT drops such curves)
``unreadable``      polarcad cannot make the edge's curve (an offset curve, ...)
``deviation``       polarcad's curve (:func:`polarcad.import_step`) differs from OCCT's
                    ``Geom_Curve::Value`` (never an adaptor) at a sample point by more than
                    ``deviation_limit`` units of eps * scale (below)
``vertex-gap``      a vertex lies farther from its curve end than the tolerance
``c0-gap``          the curve ends meeting at a vertex are farther apart than the tolerance
``g1-gap``          two curves meeting at a vertex turn by an angle between
                    ``angle_tolerance`` (OCCT's ``Precision::Angular``, 1e-12 rad) and
                    ``corner_angle`` (0.01 rad): meant to be tangent, but not
``lossy-reals``     the file's REALs look rounded (rule below)
``occt-reader``     OCCT's reader reported a failure, or an entity it could not transfer
                    ("not mapped to TopoDS"; its healing notes are not findings)
==================  ==========================================================================

The tolerance is described below. A ``TRIMMED_CURVE``'s trim points are not
vertices (OCCT builds the edge from its parameters), so a wireframe's vertices
have no gap to check. OCCT's reader projects a B-rep vertex onto its curve to
find the edge's range, so a gap shows as the distance of the vertex from the
curve.

Deviation units: at a sample the deviation is ``max_i |polarcad_i - occt_i| /
(eps * scale)``, eps = 2**-52, scale = ``S + |C'(u)| (|a| + |b|)`` where S is
the largest control point coordinate of polarcad's piece (times max w / min w
for a rational curve) and the second term, used where polarcad's parameter maps
affinely onto OCCT's native [a, b] (Bezier curves, lines, parabolas), covers the
rounding of that map. Samples: where the two parametrizations are the same
point (see :mod:`polarcad.occt.convert`): evenly in s for affine maps,
max(8, degree + 1) per span of a B-spline, the knots and piece middles of a
conic.

Rule for rounded REALs: a float64 needs up to 17 significant digits to be
read back exactly, while OCCT's default writer keeps 12 decimals (``%.12E`` or
``%.12f``, trailing zeros cut: 12 to 14 significant digits, fewer only when
the cut digits were zeros). A REAL token of the DATA section is
*rounded-looking* when it has from 9 to 15 significant digits (trailing zeros
count: they were written) and its decimal value is not exactly a float64.
Shorter values prove nothing and are ignored: exact ones (``0.``, ``1.``,
``0.5``, ``-0.375``, ``1024.``) and short decimals (``0.1``, ``2.54``,
``1.E-07``), which every writer, lossless or not, writes the same way and which
read back as the float64 they came from when that was the nearest to them.
The finding is raised when there are rounded-looking values and no REAL of
the file has 16 or more significant digits: a writer that keeps 16-17 digits
for the values that need them (polarcad writes 17 always; a
shortest-round-trip writer writes pi as ``3.141592653589793``) is not
rounding. ``NAN`` or ``INF`` written where a REAL belongs counts as non-finite.

Tolerance: by default the smaller of the uncertainty the file declares (its
``UNCERTAINTY_MEASURE_WITH_UNIT`` length value, the smallest if several) and
OCCT's ``Precision::Confusion`` (1e-7). A STEP file holds no vertex
tolerances: OCCT's reader gives every vertex the declared uncertainty and then
enlarges it to cover the vertex's gap (which is why the read shape passes
``BRepCheck``), and OCCT's writer declares the average of the shape's
tolerances, inflated ones included -- so a tolerance taken from the file alone
can hide the very gap. polarcad's own edges have gap 0 (vertices exactly at
the end control points). Pass ``tolerance`` to check against another value.


The checks live in one module each: :mod:`~polarcad.tools.validate.reals`
(the file's text: REALs, declared uncertainty, labels),
:mod:`~polarcad.tools.validate.edges` (an edge's data and deviation),
:mod:`~polarcad.tools.validate.gaps` (vertex gaps),
:mod:`~polarcad.tools.validate.joins` (C0 and G1 at shared vertices),
:mod:`~polarcad.tools.validate.entities` (the parsed B-spline entities and
the reader's messages); :mod:`~polarcad.tools.validate.report` holds the
result types. :data:`MAX_DEGREE` and :data:`CONFUSION` are OCCT's own
(:mod:`polarcad.occt.helpers`), asked of OCCT when first used, so that
importing the validator needs no OCP.

>>> import tempfile, pathlib, polarcad
>>> from polarcad.tools.validate import validate_step
>>> with tempfile.TemporaryDirectory() as folder:
...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0 / 3.0], [2.0, 0.0]]), pathlib.Path(folder) / "a.step")
...     report = validate_step(path)
>>> report.verdict, report.exit_code, len(report.edges)
('clean', 0, 1)
"""


from __future__ import annotations

import dataclasses
import math
import os
import sys
import tempfile
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

from polarcad.errors import InvalidParameterError, StepError
from polarcad.tools.validate.edges import DEVIATION_LIMIT, EPS, check_edge
from polarcad.tools.validate.entities import entity_findings, message_findings
from polarcad.tools.validate.joins import ANGULAR_TOLERANCE, CORNER_ANGLE, find_joins
from polarcad.tools.validate.reals import choose_tolerance, declared_tolerance, entity_labels, reals_findings, scan_reals
from polarcad.tools.validate.report import EdgeReport, Finding, JoinReport, RealsReport, Report

if TYPE_CHECKING:
    from polarcad.occt.step.records import EdgeRecord

__all__ = [
    "EPS",
    "ANGULAR_TOLERANCE",
    "CORNER_ANGLE",
    "CONFUSION",  # from polarcad.occt.helpers, by __getattr__
    "DEVIATION_LIMIT",
    "MAX_DEGREE",  # from polarcad.occt.helpers, by __getattr__
    "Finding",
    "EdgeReport",
    "JoinReport",
    "RealsReport",
    "Report",
    "scan_reals",
    "validate_step",
    "validate_shape",
]

_OCCT_LIMITS = ("MAX_DEGREE", "CONFUSION")
_Item = TypeVar("_Item")


def __getattr__(name: str) -> Any:
    """OCCT's ``MAX_DEGREE`` and ``CONFUSION`` (:mod:`polarcad.occt.helpers`), imported when first asked for."""
    if name in _OCCT_LIMITS:
        from polarcad.occt import helpers

        return getattr(helpers, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _progress(items: Sequence[_Item], enabled: bool) -> Iterable[_Item]:
    """``items``, behind a progress bar on stderr when enabled, stderr is a terminal and tqdm is installed."""
    if not enabled or not sys.stderr.isatty():
        return items
    try:
        from tqdm import tqdm  # type: ignore[import-untyped]  # tqdm ships no type information
    except ImportError:  # the bar is a courtesy: without tqdm, no bar
        return items
    return tqdm(items, total=len(items), desc="checking edges", unit="edge", delay=0.5, leave=False, file=sys.stderr)


def _check_tolerance(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise InvalidParameterError(f"{name} must be a finite number >= 0, got {value!r}")
    return float(value)


def _read_bytes(path: str | os.PathLike[str]) -> tuple[Path, bytes]:
    target = Path(os.fspath(path))
    try:
        return target, target.read_bytes()
    except OSError as error:
        raise StepError(f"cannot read the STEP file {target}: {error.strerror or error}") from None


def _check_edges(
    edges: Sequence[EdgeRecord], tolerance: float, deviation_limit: float, progress: bool
) -> tuple[list[EdgeReport], list[Finding]]:
    """Every edge's measurements and findings (:func:`polarcad.tools.validate.edges.check_edge`), edge by edge."""
    reports, findings = [], []
    for index, record in enumerate(_progress(edges, progress)):
        report, found = check_edge(index, record, tolerance, deviation_limit)
        reports.append(report)
        findings += found
    return reports, findings


def validate_step(
    path: str | os.PathLike[str],
    *,
    timeout: float | None = None,
    progress: bool = False,
    deviation_limit: float = DEVIATION_LIMIT,
    angle_tolerance: float = ANGULAR_TOLERANCE,
    corner_angle: float = CORNER_ANGLE,
    tolerance: float | None = None,
) -> Report:
    r"""Check every curve edge and B-spline entity of a STEP file, and its REALs (see the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    timeout : float, optional
        Seconds OCCT's reader may take (default
        :data:`polarcad.occt.step.DEFAULT_TIMEOUT`).
    progress : bool
        Show a progress bar on stderr over the edges when it is a terminal
        (and the run is long enough to notice).
    deviation_limit : float
        The largest acceptable deviation, in units of eps * scale.
    angle_tolerance, corner_angle : float
        A join that turns by an angle strictly between the two (radians) is a G1 gap.
    tolerance : float, optional
        The largest acceptable vertex and C0 gap; default the smaller of the
        file's declared uncertainty and ``Precision::Confusion`` (1e-7), see
        the module docstring.

    Returns
    -------
    Report
        ``report.findings`` (empty when clean), ``report.exit_code`` (0 or 1),
        ``report.to_dict()`` for JSON, ``report.to_text()`` for people.

    Raises
    ------
    StepError
        The file cannot be read (missing, not STEP, truncated, unparsable, a
        reader crash or time-out).

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = pathlib.Path(folder) / "lossy.step"
    ...     data = b"DATA;\n#1=CARTESIAN_POINT('',(0.666666666667,0.,0.));\nENDSEC;\n"
    ...     _ = path.write_bytes(b"ISO-10303-21;\nHEADER;\nENDSEC;\n" + data + b"END-ISO-10303-21;\n")
    ...     report = validate_step(path)
    >>> report.verdict, [finding.check for finding in report.findings]
    ('findings', ['lossy-reals'])
    """
    from polarcad.occt import step
    from polarcad.occt.helpers import CONFUSION

    given = None if tolerance is None else _check_tolerance(tolerance, "tolerance")
    deviation_limit = _check_tolerance(deviation_limit, "deviation_limit")
    angle_tolerance = _check_tolerance(angle_tolerance, "angle_tolerance")
    corner_angle = _check_tolerance(corner_angle, "corner_angle")
    records = step.read_step_records(path, samples=True, entities=True, timeout=step.DEFAULT_TIMEOUT if timeout is None else timeout)
    target, text = _read_bytes(path)
    chosen, source = choose_tolerance(given, declared_tolerance(text), CONFUSION)
    reals = scan_reals(text)
    labels = entity_labels(text, records.get("entity_count"))
    edges, edge_findings = _check_edges(records["edges"], chosen, deviation_limit, progress)
    joins, join_findings = find_joins(records["edges"], chosen, angle_tolerance, corner_angle)
    entities = records["entities"] or []
    findings = [
        *reals_findings(reals),
        *edge_findings,
        *join_findings,
        *entity_findings(entities, labels),
        *message_findings(records["messages"], labels),
    ]
    return Report(
        path=str(target),
        occt=records["occt"],
        tolerance=chosen,
        tolerance_source=source,
        edges=tuple(edges),
        joins=tuple(joins),
        reals=reals,
        findings=tuple(findings),
        skipped_edges=records["skipped"],
        entities=len(entities),
    )


def validate_shape(items: Any, **options: Any) -> Report:
    """Check what polarcad writes for ``items``: a lossless temporary STEP file, validated (see :func:`validate_step`).

    ``items`` are whatever :func:`polarcad.export_step` takes (curves, build123d
    or CadQuery shapes, TopoDS_Shapes); ``options`` are those of
    :func:`validate_step`. The checks see the shape as a STEP reader does.

    Examples
    --------
    >>> import polarcad
    >>> validate_shape(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0], [2.0, 0.0]])).verdict
    'clean'
    """
    from polarcad.interop import export_step

    with tempfile.TemporaryDirectory(prefix="polarcad-validate-") as folder:
        report = validate_step(export_step(items, Path(folder) / "shape.step"), **options)
    return dataclasses.replace(report, path="(shape, as polarcad writes it)")
