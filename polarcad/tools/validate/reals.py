"""The file's text: its REALs (rounded or not, NaN tokens), its declared uncertainty, its entity labels.

These checks read the STEP file's bytes directly, not OCCT's model: the rule
for rounded REALs and the choice of the tolerance are in
:mod:`polarcad.tools.validate`.
"""

from __future__ import annotations

import math
import re
from decimal import Decimal, InvalidOperation

from polarcad.tools.validate.report import Finding, RealsReport

__all__ = ["scan_reals", "significant_digits", "declared_tolerance", "choose_tolerance", "entity_labels", "reals_findings"]

_TOKENS = re.compile(
    rb"'(?:[^']|'')*'"  # strings: skipped
    rb"|/\*.*?\*/"  # comments: skipped
    rb"|(?P<real>(?<![\w.#$])[+-]?\d+\.\d*(?:[eE][+-]?\d+)?)"
    rb"|(?P<bad>(?<![\w.#$'])[+-]?(?:NAN|INF(?:INITY)?)(?![\w.]))",
    re.S | re.I,
)
_UNCERTAINTY = re.compile(rb"UNCERTAINTY_MEASURE_WITH_UNIT\s*\(\s*(?:LENGTH_MEASURE\s*\(\s*)?([+-]?\d+\.\d*(?:[eE][+-]?\d+)?)", re.I)
_IDS = re.compile(rb"(?:^|;)\s*#(\d+)\s*=", re.M)


def _data_section(text: bytes) -> bytes:
    start = text.find(b"DATA;")
    return text[start:] if start >= 0 else text


def significant_digits(token: str) -> int:
    """The number of significant digits written in a REAL token (trailing zeros count: they were written).

    Examples
    --------
    >>> significant_digits("3.14159265359"), significant_digits("0.50000000000000000"), significant_digits("-1.E-07")
    (12, 17, 1)
    """
    mantissa = re.split("[eE]", token.lstrip("+-"))[0]
    return len(mantissa.replace(".", "").lstrip("0"))


def _is_exact(token: str) -> bool:
    """The token's decimal value is exactly a float64."""
    try:
        return Decimal(token) == Decimal(float(token))
    except (InvalidOperation, OverflowError, ValueError):
        return False


def scan_reals(text: bytes, examples: int = 5) -> RealsReport:
    """Count the REALs of a STEP file's DATA section, and those that look rounded (see :mod:`polarcad.tools.validate`).

    Parameters
    ----------
    text : bytes
        The file's content.
    examples : int
        How many rounded-looking values to keep as examples.

    Returns
    -------
    RealsReport
        The counts, the longest significant-digit count and the examples.

    Examples
    --------
    >>> scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.14159265359,0.5,1.E-07)); ENDSEC;")
    RealsReport(count=3, rounded=1, longest=12, non_finite=0, examples=('3.14159265359',))
    >>> scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.1415926535897931,0.50000000000000000)); ENDSEC;").lossy
    False
    """
    count = rounded = longest = non_finite = 0
    kept: list[str] = []
    for match in _TOKENS.finditer(_data_section(text)):
        if match.group("bad") is not None:
            non_finite += 1
            continue
        if match.group("real") is None:
            continue
        token = match.group("real").decode("ascii")
        count += 1
        digits = significant_digits(token)
        longest = max(longest, digits)
        if 9 <= digits <= 15 and not _is_exact(token):
            rounded += 1
            if len(kept) < examples:
                kept.append(token)
    return RealsReport(count, rounded, longest, non_finite, tuple(kept))


def declared_tolerance(text: bytes) -> float | None:
    """The smallest positive finite length value of the file's ``UNCERTAINTY_MEASURE_WITH_UNIT`` entities, if any.

    Examples
    --------
    >>> declared_tolerance(b"#9=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#8,'distance_accuracy_value','');")
    1e-07
    >>> declared_tolerance(b"DATA; ENDSEC;") is None
    True
    """
    values = []
    for match in _UNCERTAINTY.finditer(text):
        try:
            value = float(match.group(1))
        except ValueError:
            continue
        if math.isfinite(value) and value > 0:
            values.append(value)
    return min(values) if values else None


def choose_tolerance(given: float | None, declared: float | None, confusion: float) -> tuple[float, str]:
    """The tolerance of the gap checks and where it comes from (see :mod:`polarcad.tools.validate`).

    Parameters
    ----------
    given : float, optional
        The caller's tolerance; it wins when given.
    declared : float, optional
        The file's declared uncertainty (:func:`declared_tolerance`).
    confusion : float
        OCCT's ``Precision::Confusion()``.

    Returns
    -------
    tuple of (float, str)
        The tolerance and the reason, as the report prints it.

    Examples
    --------
    >>> choose_tolerance(None, 0.01, 1e-7)
    (1e-07, "OCCT's Precision::Confusion, below the 0.01 the file declares")
    >>> choose_tolerance(None, 1e-8, 1e-7)
    (1e-08, 'declared by the file')
    """
    if given is not None:
        return given, "given"
    if declared is None:
        return confusion, "the file declares none: OCCT's Precision::Confusion"
    if declared <= confusion * (1 + 1e-9):
        return declared, "declared by the file"
    return confusion, f"OCCT's Precision::Confusion, below the {declared:g} the file declares"


def entity_labels(text: bytes, count: int | None) -> list[str] | None:
    r"""The ``#N`` labels of the DATA section in order, when there are as many as OCCT's model has entities.

    Examples
    --------
    >>> entity_labels(b"DATA;\n#10=A();\n#12=B();\nENDSEC;", 2)
    ['10', '12']
    >>> entity_labels(b"DATA;\n#10=A();\nENDSEC;", 2) is None
    True
    """
    ids = [match.group(1).decode() for match in _IDS.finditer(_data_section(text))]
    return ids if count is not None and len(ids) == count else None


def reals_findings(reals: RealsReport) -> list[Finding]:
    """The ``lossy-reals`` and ``non-finite`` findings of the file's REALs.

    Examples
    --------
    >>> [finding.check for finding in reals_findings(RealsReport(count=4, rounded=2, longest=12, non_finite=1, examples=("0.1234567891",)))]
    ['lossy-reals', 'non-finite']
    """
    findings = []
    if reals.lossy:
        findings.append(
            Finding(
                "lossy-reals",
                f"expected REALs that round-trip float64 (up to 17 significant digits), got {reals.rounded} of "
                f"{reals.count} with 9 to 15 significant digits that are not exact binary values and none with 16 "
                f"or more: the exporter rounded them (e.g. {', '.join(reals.examples[:3])})",
                value=float(reals.rounded),
            )
        )
    if reals.non_finite:
        findings.append(
            Finding(
                "non-finite",
                f"expected numbers, got {reals.non_finite} NAN or INF tokens where REALs belong",
                value=float(reals.non_finite),
            )
        )
    return findings
