"""What :func:`polarcad.tools.validate.validate_step` returns: findings, measurements, the verdict.

Every type turns into JSON-ready data with ``to_dict()`` (NaN as null, the
policy of :mod:`polarcad.tools.jsonio`); :meth:`Report.to_text` is the summary
``polarcad validate`` prints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from polarcad.tools.jsonio import jsonable

__all__ = ["SEVERITIES", "CHECKS", "OPT_IN", "Finding", "EdgeReport", "JoinReport", "RealsReport", "Report"]

SEVERITIES = ("error", "warning", "info")
"""The severities, worst first: an error means broken geometry, a warning something to look at, info a note."""

CHECKS = {
    "non-finite": "error",
    "weights": "error",
    "degree": "error",
    "unreadable": "error",
    "deviation": "error",
    "vertex-gap": "error",
    "c0-gap": "error",
    "g1-gap": "warning",
    "lossy-reals": "warning",
    "occt-reader": "warning",
    "syntax": "error",
    "face-boundary": "error",
}
"""Every check and its default severity (``occt-reader`` findings about non-geometric entities are ``info``)."""

OPT_IN: frozenset[str] = frozenset()
"""Checks reported only when selected (none today; ``face-boundary`` was, until the shared corpus's two files with
p-curves off their surface were pinned by tests/tools/validate/test_corpus.py)."""


class _Fields:
    """``to_dict`` of the record types below: their fields, JSON-ready."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (NaN as null, tuples as lists)."""
        return jsonable(self.__dict__)


@dataclass(frozen=True)
class Finding(_Fields):
    """One finding: the check, a message saying what was expected and what was found, its severity.

    ``severity`` defaults to the check's (:data:`CHECKS`).

    Examples
    --------
    >>> Finding("vertex-gap", "expected ...", edge=3, value=float("nan")).to_dict()
    {'check': 'vertex-gap', 'message': 'expected ...', 'edge': 3, 'entity': None, 'value': None, 'limit': None, 'severity': 'error'}
    """

    check: str
    message: str
    edge: int | None = None
    entity: str | None = None
    value: float | None = None
    limit: float | None = None
    severity: str = ""

    def __post_init__(self) -> None:
        if not self.severity:
            object.__setattr__(self, "severity", CHECKS.get(self.check, "error"))


@dataclass(frozen=True)
class EdgeReport(_Fields):
    """What was measured on one curve edge (numbered as :func:`polarcad.import_step` lists them)."""

    index: int
    occt_type: str
    kind: str
    degree: int | None
    rational: bool | None
    range: tuple[float, float]
    deviation: float | None
    samples: int
    vertex_gaps: tuple[float | None, float | None]
    vertex_tolerances: tuple[float | None, float | None]


@dataclass(frozen=True)
class JoinReport(_Fields):
    """Curve ends meeting at one vertex: (edge, "start" or "end") pairs, the C0 gap, the G1 angle and its limit (two ends only)."""

    ends: tuple[tuple[int, str], ...]
    c0_gap: float
    g1_angle: float | None
    g1_limit: float | None = None


@dataclass(frozen=True)
class RealsReport(_Fields):
    """The REAL values of the file's DATA section (see :mod:`polarcad.tools.validate` for the rule).

    ``count``, ``longest`` and ``non_finite`` are of every REAL; ``written``
    (the most significant digits), ``magnitude`` (the largest absolute value)
    and ``rounded`` (those written with ``written`` digits that are not exact
    binary values) of the CARTESIAN_POINT coordinates; ``needed`` the digits
    the tolerance asks for at that magnitude (0: not judged).
    """

    count: int
    rounded: int
    longest: int
    non_finite: int
    examples: tuple[str, ...] = ()
    written: int = 0
    magnitude: float = 0.0
    needed: int = 0

    @property
    def lossy(self) -> bool:
        """Coordinates rounded to fewer digits than the tolerance needs."""
        return self.rounded > 0 and self.written < self.needed

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields, and ``lossy``."""
        return {**super().to_dict(), "lossy": self.lossy}


def counted(count: int, noun: str) -> str:
    """``"1 edge"``, ``"2 edges"``: a count with its noun in the right number.

    >>> counted(1, "degenerated edge"), counted(3, "curve edge")
    ('1 degenerated edge', '3 curve edges')
    """
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


def _where(finding: Finding) -> str:
    """The place a finding names, as the summary prints it before the message."""
    if finding.edge is not None:
        return f"edge {finding.edge}: "
    return f"entity {finding.entity}: " if finding.entity else ""


@dataclass(frozen=True)
class Report:
    """The result of :func:`polarcad.tools.validate.validate_step`: measurements, findings, verdict and exit code."""

    path: str
    occt: str
    tolerance: float
    tolerance_source: str
    edges: tuple[EdgeReport, ...]
    joins: tuple[JoinReport, ...]
    reals: RealsReport
    findings: tuple[Finding, ...]
    skipped_edges: int = 0
    entities: int = 0
    extra: dict[str, Any] = field(default_factory=dict)
    strict: bool = False
    """Warnings fail too (``--strict``)."""

    def counts(self) -> dict[str, int]:
        """The number of findings of each severity, worst first."""
        return {severity: sum(finding.severity == severity for finding in self.findings) for severity in SEVERITIES}

    @property
    def verdict(self) -> str:
        """``"clean"`` (no finding), else the worst severity found: ``"error"``, ``"warning"`` or ``"info"``."""
        return next((severity for severity, count in self.counts().items() if count), "clean")

    @property
    def exit_code(self) -> int:
        """1 when there is an error (or, ``strict``, a warning), else 0 (2, could not read, is the command's)."""
        counts = self.counts()
        return 1 if counts["error"] or (self.strict and counts["warning"]) else 0

    def to_dict(self) -> dict[str, Any]:
        """Everything, JSON-ready (NaN as null)."""
        return {
            "path": self.path,
            "verdict": self.verdict,
            "exit_code": self.exit_code,
            "strict": self.strict,
            "counts": self.counts(),
            "occt": self.occt,
            "tolerance": self.tolerance,
            "tolerance_source": self.tolerance_source,
            "skipped_edges": self.skipped_edges,
            "bspline_entities": self.entities,
            "reals": self.reals.to_dict(),
            "findings": [finding.to_dict() for finding in self.findings],
            "edges": [edge.to_dict() for edge in self.edges],
            "joins": [join.to_dict() for join in self.joins],
        }

    def _measurements(self) -> list[str]:
        """The summary's lines before the findings: what was read and measured."""
        kinds: dict[str, int] = {}
        for edge in self.edges:
            kinds[edge.kind] = kinds.get(edge.kind, 0) + 1
        listing = ", ".join(f"{count} {kind}" for kind, count in sorted(kinds.items())) or "none"
        deviations = [edge.deviation for edge in self.edges if edge.deviation is not None and math.isfinite(edge.deviation)]
        gaps = [join.c0_gap for join in self.joins if math.isfinite(join.c0_gap)]
        skipped = f", {counted(self.skipped_edges, 'degenerated edge')} skipped" if self.skipped_edges else ""
        return [
            f"{self.path}",
            f"  read by OCCT ({self.occt}): {counted(len(self.edges), 'curve edge')} ({listing}){skipped}",
            f"  tolerance {self.tolerance:g} ({self.tolerance_source})",
            f"  REALs: {self.reals.count}, longest {self.reals.longest} significant digits; coordinates up to "
            f"{self.reals.written} digits ({self.reals.needed or '-'} needed), {self.reals.rounded} rounded",
            f"  largest deviation from OCCT: {max(deviations):.3g} eps*scale" if deviations else "  no deviation measured",
            f"  joins: {len(self.joins)}" + (f", largest C0 gap {max(gaps):.3g}" if gaps else ""),
        ] + self._surface_line()

    def _surface_line(self) -> list[str]:
        """The summary's line about faces (none for a file without faces)."""
        if not self.extra.get("faces"):
            return []
        return [f"  faces: {self.extra['faces']}, largest boundary gap {self.extra['largest_boundary_gap']:.3g}"]

    def to_text(self, quiet: bool = False) -> str:
        """A short human summary: counts, then one line per finding, then the verdict.

        ``quiet``: the findings and the verdict only, and nothing at all for a
        clean file (what ``polarcad validate --quiet`` prints).
        """
        if quiet and not self.findings:
            return ""
        lines = [f"{self.path}"] if quiet else self._measurements()
        lines += [f"  {finding.severity} [{finding.check}] {_where(finding)}{finding.message}" for finding in self.findings]
        counts = ", ".join(
            f"{count} {severity}{'s' if count != 1 and severity != 'info' else ''}" for severity, count in self.counts().items()
        )
        lines.append(f"verdict: {self.verdict}" + (f" ({counts}; exit {self.exit_code})" if self.findings else ""))
        return "\n".join(lines) + "\n"
