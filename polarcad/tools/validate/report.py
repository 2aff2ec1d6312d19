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

__all__ = ["Finding", "EdgeReport", "JoinReport", "RealsReport", "Report"]


class _Fields:
    """``to_dict`` of the record types below: their fields, JSON-ready."""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (NaN as null, tuples as lists)."""
        return jsonable(self.__dict__)


@dataclass(frozen=True)
class Finding(_Fields):
    """One defect: the check that found it, a message saying what was expected and what was found.

    Examples
    --------
    >>> Finding("vertex-gap", "expected ...", edge=3, value=float("nan")).to_dict()
    {'check': 'vertex-gap', 'message': 'expected ...', 'edge': 3, 'entity': None, 'value': None, 'limit': None}
    """

    check: str
    message: str
    edge: int | None = None
    entity: str | None = None
    value: float | None = None
    limit: float | None = None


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
    """Curve ends meeting at one vertex: (edge, "start" or "end") pairs, the C0 gap, the G1 angle (two ends only)."""

    ends: tuple[tuple[int, str], ...]
    c0_gap: float
    g1_angle: float | None


@dataclass(frozen=True)
class RealsReport(_Fields):
    """The REAL values of the file's DATA section (see :mod:`polarcad.tools.validate` for the rule)."""

    count: int
    rounded: int
    longest: int
    non_finite: int
    examples: tuple[str, ...] = ()

    @property
    def lossy(self) -> bool:
        """Rounded-looking values, and none with 16 or more significant digits."""
        return self.rounded > 0 and self.longest < 16

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields, and ``lossy``."""
        return {**super().to_dict(), "lossy": self.lossy}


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

    @property
    def verdict(self) -> str:
        """``"clean"`` or ``"findings"``."""
        return "findings" if self.findings else "clean"

    @property
    def exit_code(self) -> int:
        """0 clean, 1 findings (2, could not read, is the command's: ``validate_step`` raises then)."""
        return 1 if self.findings else 0

    def to_dict(self) -> dict[str, Any]:
        """Everything, JSON-ready (NaN as null)."""
        return {
            "path": self.path,
            "verdict": self.verdict,
            "exit_code": self.exit_code,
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
        skipped = f", {self.skipped_edges} degenerated edges skipped" if self.skipped_edges else ""
        return [
            f"{self.path}",
            f"  read by OCCT ({self.occt}): {len(self.edges)} curve edges ({listing}){skipped}",
            f"  tolerance {self.tolerance:g} ({self.tolerance_source})",
            f"  REALs: {self.reals.count}, longest {self.reals.longest} significant digits, {self.reals.rounded} rounded-looking",
            f"  largest deviation from OCCT: {max(deviations):.3g} eps*scale" if deviations else "  no deviation measured",
            f"  joins: {len(self.joins)}" + (f", largest C0 gap {max(gaps):.3g}" if gaps else ""),
        ]

    def to_text(self) -> str:
        """A short human summary: counts, then one line per finding, then the verdict."""
        lines = self._measurements()
        lines += [f"  [{finding.check}] {_where(finding)}{finding.message}" for finding in self.findings]
        count = len(self.findings)
        lines.append(f"verdict: {self.verdict}" + (f" ({count} finding{'s' if count != 1 else ''})" if count else ""))
        return "\n".join(lines) + "\n"
