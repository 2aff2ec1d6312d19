"""Checks of STEP files: what ``polarcad validate`` reports, how severe it is, and against which tolerance.

OCCT's own checker (``BRepCheck_Analyzer``) calls an edge with NaN poles valid,
and its STEP reader silently enlarges a vertex's tolerance until it covers the
vertex's distance from its curve, or silently drops a curve it cannot hold (a
negative weight, degree 26). :func:`validate_step` reads the file as OCCT does
(in a child process, :func:`polarcad.occt.step.read_step_records`, numbers in
the file's own length unit) and checks the data directly. Every check has a
severity: an *error* means the geometry is broken, a *warning* something to
look at (it may be intended), *info* a note. The exit code is 1 when there is
an error (with ``strict``, ``--strict``, also a warning), else 0;
``select``/``ignore`` (``--select``/``--ignore CHECK[,CHECK]``) keep or drop
checks by name.

==================  ========  ================================================================
check               severity  a finding when
==================  ========  ================================================================
``non-finite``      error     a pole, weight or knot of an edge's OCCT curve or of a face's
                              B-spline / Bezier surface (the face and index (i, j) named), a
                              coordinate or weight of a B-spline entity, a NAN / INF token in a
                              surface's control point, or a REAL token is NaN or infinite
``weights``         error     a weight is zero or negative (edge curve, face surface or file
                              entity, curve or surface: index (i, j))
``degree``          error     a degree above 25, OCCT's limit (OCCT drops such curves and
                              surfaces), in u or v for a surface
``face-boundary``   error     a face's boundary edge lies farther from the surface on its
                    / info    p-curve than the edge's tolerance + the gap tolerance; info: past
                              the gap tolerance, within the tolerance OCCT's reader enlarged
                              (:mod:`~polarcad.tools.validate.surfaces`)
``unreadable``      error     polarcad cannot make the edge's curve (an offset curve, ...)
``deviation``       error     polarcad's curve (:func:`polarcad.import_step`) differs from OCCT's
                              ``Geom_Curve::Value`` at a sample by more than ``deviation_limit``
                              units of eps * scale (below)
``vertex-gap``      error     a vertex lies farther from its curve end than the *tolerance*
``c0-gap``          error     curve ends meeting at a vertex are farther apart than the tolerance
``g1-gap``          warning   two curves meeting at a vertex turn by more than the *G1 limit*
                              and less than ``corner_angle`` (0.01 rad): meant to be tangent?
``lossy-reals``     warning   the coordinates are written with fewer digits than the tolerance
                              needs (rule below)
``occt-reader``     warning   OCCT's reader reported a failure, or an entity it could not
                    / info    transfer ("not mapped to TopoDS"; healing notes are not findings);
                              info when the entity is no geometry (fonts, styles, colours,
                              presentation, PMI, product data); :func:`polarcad.import_step`
                              refuses a file with such a warning (its curves would be fewer)
``syntax``          error     a token ISO 10303-21's grammar does not allow (``.5``, ``1..2``,
                              ``E5``, ``1E5``: OCCT's lexer reads other numbers); ``import_step``
                              refuses such a file
==================  ========  ================================================================

The tolerance model (lengths in the unit of the numbers the reader gives: the
file's own unit; OCCT's millimetres when a file mixes several units):

=====================================  ==================================================================
quantity                               value
=====================================  ==================================================================
gap tolerance (``vertex-gap``,          ``--tolerance`` when given; else the ``UNCERTAINTY_MEASURE_WITH_UNIT``
``c0-gap``, which vertices meet)        length value of the ``GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT`` that the
                                        shape representations holding geometry name as ``context_of_items``
                                        (converted from its own unit); when such contexts declare different
                                        values, the largest (the reader does not say which context an edge
                                        came from, so no edge can be judged by its own); no such context but
                                        a declared uncertainty: the largest declared; none declared:
                                        :data:`~polarcad.tools.validate.context.DEFAULT_RELATIVE` (1e-6)
                                        times the model size (the diagonal of the box of the edges' ends)
G1 limit (``g1-gap``)                   ``--angle`` when given; else per join 2 delta_a / L_a + 2 delta_b /
                                        L_b + 8 eps, delta = 4 (d + 2) eps S (d the degree, S the largest control
                                        point coordinate, L the end leg |P1 - P0| of each curve): what
                                        round-off of exactly cut pieces can turn (:mod:`.joins`)
corner angle                            0.01 rad: a sharper turn is a corner, not a G1 gap
deviation limit (``deviation``)         64 eps * scale (below)
digits needed (``lossy-reals``)         the smallest d with 0.5 * 10**(E - d + 1) <= tolerance, E =
                                        floor(log10 M), M the largest CARTESIAN_POINT coordinate magnitude
=====================================  ==================================================================

A ``TRIMMED_CURVE``'s trim points are not vertices (OCCT builds the edge from
its parameters), so a wireframe's vertices have no gap to check. OCCT's reader
projects a B-rep vertex onto its curve to find the edge's range, so a gap
shows as the distance of the vertex from the curve. A STEP file holds no
vertex tolerances: OCCT's reader gives every vertex the declared uncertainty
and then enlarges it to cover the vertex's gap, which is why the gaps are
measured here, not read.

Deviation units: at a sample the deviation is ``max_i |polarcad_i - occt_i| /
(eps * scale)``, eps = 2**-52, scale = ``S + |C'(u)| (|a| + |b|)`` where S is
the largest control point coordinate of polarcad's piece (times max w / min w
for a rational curve) and the second term, used where polarcad's parameter maps
affinely onto OCCT's native [a, b] (Bezier curves, lines, parabolas), covers the
rounding of that map. Samples: where the two parametrizations are the same
point (see :mod:`polarcad.occt.convert`): evenly in s for affine maps,
max(8, degree + 1) per span of a B-spline, the knots and piece middles of a
conic.

What the lossy check measures: a coordinate written with d significant digits
is off by at most half a unit of its last digit, 0.5 * 10**(E - d + 1) at
magnitude 10**E. The *digits needed* (table above) keep that within the
tolerance for the file's largest coordinate. The *digits written* are the most
significant digits of any CARTESIAN_POINT coordinate (a writer that rounds to
d digits writes at most d; trailing zeros count, they were written). The
finding is raised when fewer are written than needed and the file shows
rounding: coordinates with exactly the written count, at least
:data:`~polarcad.tools.validate.reals.MIN_EVIDENCE_DIGITS` (6) digits, whose
decimal value is not exactly a float64 (shorter values such as ``0.1``,
``2.54`` prove nothing: designed values are written so by every writer). So a
15-digit file at magnitude 10**4 needs a tolerance below 5e-11 to be lossy --
none a CAD system uses; OCCT's default writer (12 decimals) is not lossy for
its 1e-7; polarcad's shortest-round-trip output (``0.1`` as ``0.1``, pi as
``3.141592653589793``) reads back to the same doubles and is never lossy: no
more than 16 digits are ever needed (16 digits round within 2.25 eps
relative, float64's own resolution). ``NAN`` or ``INF`` written where a REAL
belongs counts as non-finite.

The checks live in one module each: :mod:`~polarcad.tools.validate.reals`
(the file's REALs and labels), :mod:`~polarcad.tools.validate.context` (the
declared uncertainties and units), :mod:`~polarcad.tools.validate.edges` (an
edge's data and deviation), :mod:`~polarcad.tools.validate.gaps` (vertex
gaps), :mod:`~polarcad.tools.validate.joins` (C0 and G1 at shared vertices),
:mod:`~polarcad.tools.validate.entities` (the parsed B-spline entities and
the reader's messages), :mod:`~polarcad.tools.validate.surfaces` (faces, their surfaces, their
boundary edges); :mod:`~polarcad.tools.validate.report` holds the
result types and :data:`CHECKS` (each check's severity). :data:`MAX_DEGREE`
and :data:`CONFUSION` are OCCT's own (:mod:`polarcad.occt.helpers`), asked of
OCCT when first used, so that importing the validator needs no OCP.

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
import tempfile
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from polarcad.errors import InvalidParameterError, StepError
from polarcad.tools.progress import bar, working
from polarcad.tools.validate import surfaces
from polarcad.tools.validate.context import choose_tolerance, context_tolerances, entity_types, parse_instances
from polarcad.tools.validate.edges import DEVIATION_LIMIT, EPS, check_edge
from polarcad.tools.validate.entities import entity_findings, message_findings
from polarcad.tools.validate.joins import ANGULAR_TOLERANCE, CORNER_ANGLE, find_joins
from polarcad.tools.validate.reals import entity_labels, reals_findings, scan_reals, syntax_findings
from polarcad.tools.validate.report import CHECKS, OPT_IN, SEVERITIES, EdgeReport, Finding, JoinReport, RealsReport, Report

if TYPE_CHECKING:
    from polarcad.occt.step.records import EdgeRecord, StepRecords

__all__ = [
    "EPS",
    "ANGULAR_TOLERANCE",
    "CORNER_ANGLE",
    "CONFUSION",  # from polarcad.occt.helpers, by __getattr__
    "DEVIATION_LIMIT",
    "MAX_DEGREE",  # from polarcad.occt.helpers, by __getattr__
    "CHECKS",
    "OPT_IN",
    "SEVERITIES",
    "Finding",
    "EdgeReport",
    "JoinReport",
    "RealsReport",
    "Report",
    "scan_reals",
    "chosen_checks",
    "validate_step",
    "check_records",
    "validate_shape",
]

_OCCT_LIMITS = ("MAX_DEGREE", "CONFUSION")


def __getattr__(name: str) -> Any:
    """OCCT's ``MAX_DEGREE`` and ``CONFUSION`` (:mod:`polarcad.occt.helpers`), imported when first asked for."""
    if name in _OCCT_LIMITS:
        from polarcad.occt import helpers

        return getattr(helpers, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _check_tolerance(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise InvalidParameterError(f"{name} must be a finite number >= 0, got {value!r}")
    return float(value)


def _names(value: str | Iterable[str] | None) -> list[str]:
    """Check names from a comma-separated string or an iterable of them."""
    if value is None:
        return []
    items = value.split(",") if isinstance(value, str) else [part for item in value for part in str(item).split(",")]
    return [item.strip() for item in items if item.strip()]


def chosen_checks(select: str | Iterable[str] | None = None, ignore: str | Iterable[str] | None = None) -> frozenset[str]:
    """The checks to report: ``select`` (default all of :data:`CHECKS` but :data:`OPT_IN`) less ``ignore``, like ruff's options.

    Parameters
    ----------
    select, ignore : str or iterable of str, optional
        Check names, comma-separated or as items.

    Returns
    -------
    frozenset of str

    Raises
    ------
    InvalidParameterError
        An unknown check name (the message lists the valid ones).

    Examples
    --------
    >>> sorted(chosen_checks("c0-gap,g1-gap", ignore=["g1-gap"]))
    ['c0-gap']
    >>> chosen_checks(ignore="lossy-reals") == frozenset(CHECKS) - OPT_IN - {"lossy-reals"}
    True
    >>> "face-boundary" in chosen_checks(), "face-boundary" in chosen_checks("c0-gap")
    (True, False)
    """
    chosen, dropped = _names(select), _names(ignore)
    unknown = sorted(set(chosen + dropped) - set(CHECKS))
    if unknown:
        raise InvalidParameterError(f"expected check names among {', '.join(CHECKS)}, got {', '.join(unknown)}")
    return frozenset(chosen or frozenset(CHECKS) - OPT_IN) - frozenset(dropped)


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
    for index, record in enumerate(bar(edges, "checking edges", "edge", progress)):
        report, found = check_edge(index, record, tolerance, deviation_limit)
        reports.append(report)
        findings += found
    return reports, findings


def _model_size(edges: Sequence[EdgeRecord]) -> float:
    """The diagonal of the box of the edges' finite curve ends (0 without edges)."""
    import numpy as np

    ends = np.array([end["value"] for edge in edges for end in edge["ends"]], dtype=float).reshape(-1, 3)
    ends = ends[np.isfinite(ends).all(axis=1)]
    return float(np.linalg.norm(ends.max(axis=0) - ends.min(axis=0))) if len(ends) else 0.0


def validate_step(
    path: str | os.PathLike[str],
    *,
    timeout: float | None = None,
    progress: bool = False,
    deviation_limit: float = DEVIATION_LIMIT,
    angle: float | None = None,
    corner_angle: float = CORNER_ANGLE,
    tolerance: float | None = None,
    strict: bool = False,
    select: str | Iterable[str] | None = None,
    ignore: str | Iterable[str] | None = None,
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
    angle : float, optional
        The G1 limit in radians for every join; default derived per join
        from the round-off of its pieces (the module docstring's table).
    corner_angle : float
        A join that turns by more than the G1 limit and less than this (radians) is a G1 gap.
    tolerance : float, optional
        The largest acceptable vertex and C0 gap; default from the file's
        declared uncertainty (the module docstring's table).
    strict : bool
        Warnings make the exit code 1 too.
    select, ignore : str or iterable of str, optional
        The checks to report (default all) and those to leave out (:func:`chosen_checks`).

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
    InvalidParameterError
        A negative or non-finite limit, or an unknown check name.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = pathlib.Path(folder) / "lossy.step"
    ...     data = b"DATA;\n#1=CARTESIAN_POINT('',(0.666667,0.,0.));\nENDSEC;\n"
    ...     _ = path.write_bytes(b"ISO-10303-21;\nHEADER;\nENDSEC;\n" + data + b"END-ISO-10303-21;\n")
    ...     report = validate_step(path, tolerance=1e-7)
    ...     strict = validate_step(path, tolerance=1e-7, strict=True)
    >>> report.verdict, [(finding.check, finding.severity) for finding in report.findings], report.exit_code, strict.exit_code
    ('warning', [('lossy-reals', 'warning')], 0, 1)
    """
    from polarcad.occt import step

    options = _checked_options(deviation_limit, angle, corner_angle, tolerance, select, ignore)
    with working(f"reading {Path(os.fspath(path)).name} (OCCT)", progress):
        records = step.read_step_records(path, samples=True, entities=True, timeout=step.DEFAULT_TIMEOUT if timeout is None else timeout)
    target, text = _read_bytes(path)
    return _checked(str(target), text, records, options, strict, progress)


def _checked_options(
    deviation_limit: Any, angle: Any, corner_angle: Any, tolerance: Any, select: Any, ignore: Any
) -> tuple[float, float | None, float, float | None, frozenset[str]]:
    """The checked limits and the chosen checks; InvalidParameterError for a bad one."""
    given = None if tolerance is None else _check_tolerance(tolerance, "tolerance")
    deviation = _check_tolerance(deviation_limit, "deviation_limit")
    limit = None if angle is None else _check_tolerance(angle, "angle")
    return deviation, limit, _check_tolerance(corner_angle, "corner_angle"), given, chosen_checks(select, ignore)


def check_records(
    path: str,
    text: bytes,
    records: StepRecords,
    *,
    progress: bool = False,
    deviation_limit: float = DEVIATION_LIMIT,
    angle: float | None = None,
    corner_angle: float = CORNER_ANGLE,
    tolerance: float | None = None,
    strict: bool = False,
    select: str | Iterable[str] | None = None,
    ignore: str | Iterable[str] | None = None,
) -> Report:
    """The checks of :func:`validate_step` on what was read already: the file's bytes and OCCT's records.

    ``records`` are :func:`polarcad.occt.step.read_step_records`'s (or
    :func:`polarcad.occt.step.child.read_in_child`'s) with ``samples`` and
    ``entities``; ``path`` is the name the report gives. The options are
    :func:`validate_step`'s. No process is started: the corpus worker
    (:mod:`polarcad.tools.corpus.worker`) reads with OCCT in its own process and
    calls this.

    Returns
    -------
    Report

    Raises
    ------
    InvalidParameterError
        A negative or non-finite limit, or an unknown check name.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.occt.step import read_step_records
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), pathlib.Path(folder) / "a.step")
    ...     records = read_step_records(path, samples=True, entities=True)
    ...     report = check_records("a.step", path.read_bytes(), records)
    >>> report.path, report.verdict, len(report.edges)
    ('a.step', 'clean', 1)
    """
    options = _checked_options(deviation_limit, angle, corner_angle, tolerance, select, ignore)
    return _checked(path, text, records, options, strict, progress)


def _checked(
    path: str, text: bytes, records: StepRecords, options: tuple[float, float | None, float, float | None, frozenset[str]],
    strict: bool, progress: bool,
) -> Report:
    deviation_limit, angle, corner_angle, given, checks = options
    instances = parse_instances(text)
    contexts, declared = context_tolerances(instances, records.get("unit_mm") or 1.0)
    chosen, source = choose_tolerance(given, contexts, declared, _model_size(records["edges"]))
    reals = scan_reals(text, chosen)
    labels = entity_labels(text, records.get("entity_count"))
    edges, edge_findings = _check_edges(records["edges"], chosen, deviation_limit, progress)
    joins, join_findings = find_joins(records["edges"], chosen, angle, corner_angle)
    entities = records["entities"] or []
    faces = records.get("faces", [])
    largest_gap, boundary = surfaces.boundary_findings(faces, chosen)
    findings = [
        *syntax_findings(text),
        *reals_findings(reals, chosen),
        *edge_findings,
        *join_findings,
        *entity_findings(entities, labels),
        *surfaces.face_findings(faces),
        *surfaces.surface_entity_findings(records.get("surface_entities", []), labels),
        *surfaces.text_findings(instances),
        *boundary,
        *message_findings(records["messages"], labels, entity_types(instances)),
    ]
    return Report(
        path=path,
        occt=records["occt"],
        tolerance=chosen,
        tolerance_source=source,
        edges=tuple(edges),
        joins=tuple(joins),
        reals=reals,
        findings=tuple(finding for finding in findings if finding.check in checks),
        skipped_edges=records["skipped"],
        entities=len(entities),
        extra={"faces": len(faces), "largest_boundary_gap": largest_gap},
        strict=strict,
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
