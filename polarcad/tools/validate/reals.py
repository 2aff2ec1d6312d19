"""The file's text: its REALs (rounded or not, NaN tokens), its declared uncertainty, its entity labels.

These checks read the STEP file's bytes directly, not OCCT's model: the rule
for lossy REALs is in :mod:`polarcad.tools.validate`, the tolerance in
:mod:`polarcad.tools.validate.context`.
"""

from __future__ import annotations

import math
import re
from decimal import Decimal, InvalidOperation

from polarcad.occt.step.tokens import entity_labels
from polarcad.tools.validate.report import Finding, RealsReport

__all__ = [
    "MIN_EVIDENCE_DIGITS", "scan_reals", "significant_digits", "needed_digits", "entity_labels", "reals_findings", "syntax_findings",
]

MIN_EVIDENCE_DIGITS = 6
"""Coordinates written with fewer significant digits prove no rounding (``0.1``, ``2.54``, ``12.7`` are designed values)."""

_TOKENS = re.compile(
    rb"'(?:[^']|'')*'"  # strings: skipped
    rb"|/\*.*?\*/"  # comments: skipped
    rb"|(?P<real>(?<![\w.#$])[+-]?\d+\.\d*(?:[eE][+-]?\d+)?)"
    rb"|(?P<bad>(?<![\w.#$'])[+-]?(?:NAN|INF(?:INITY)?)(?![\w.]))",
    re.S | re.I,
)
_POINT = re.compile(rb"CARTESIAN_POINT\s*\(\s*'(?:[^']|'')*'\s*,\s*\(([^)]*)\)", re.I)
_REAL = re.compile(rb"[+-]?\d+\.\d*(?:[eE][+-]?\d+)?")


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


def needed_digits(magnitude: float, tolerance: float) -> int:
    """The significant digits a coordinate of ``magnitude`` needs so that its rounding stays within ``tolerance``.

    A REAL written with d significant digits is off by at most half a unit
    of its last digit, 0.5 * 10**(E - d + 1) with E = floor(log10(magnitude)):
    the result is the smallest d (1 to 16) for which that is at most
    ``tolerance``. At most 16: 16 digits round within 5e-16 relative
    (2.25 eps), the resolution of float64 itself, so no tolerance a gap can
    be measured against asks for more.

    Examples
    --------
    >>> needed_digits(100.0, 1e-7), needed_digits(100.0, 0.01), needed_digits(1e4, 1e-9), needed_digits(1.0, 0.0)
    (10, 5, 14, 16)
    """
    if not (magnitude > 0 and math.isfinite(magnitude)):
        return 1
    if not tolerance > 0:
        return 16
    exponent = math.floor(math.log10(magnitude))
    return max(1, min(16, math.ceil(exponent + 1 - math.log10(2 * tolerance) - 1e-12)))


def _coordinates(data: bytes) -> list[str]:
    """The coordinate tokens of the CARTESIAN_POINTs of the DATA section."""
    return [token.decode("ascii") for match in _POINT.finditer(data) for token in _REAL.findall(match.group(1))]


def scan_reals(text: bytes, tolerance: float | None = None, examples: int = 5) -> RealsReport:
    """Count the REALs of a STEP file's DATA section and judge its coordinates' digits (see :mod:`polarcad.tools.validate`).

    Parameters
    ----------
    text : bytes
        The file's content.
    tolerance : float, optional
        The file's tolerance: the coordinates' needed digits
        (:func:`needed_digits`) are judged against it; None: not judged.
    examples : int
        How many rounded-looking coordinates to keep as examples.

    Returns
    -------
    RealsReport
        The counts, the longest significant-digit counts (all REALs, the
        coordinates), the coordinates' magnitude, the digits needed, examples.

    Examples
    --------
    >>> report = scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.14159,0.5,1.E-07)); ENDSEC;", 1e-7)
    >>> report.written, report.needed, report.lossy, report.examples
    (6, 8, True, ('3.14159',))
    >>> scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.14159265359,0.5)); ENDSEC;", 1e-7).lossy
    False
    """
    data = _data_section(text)
    count = longest = non_finite = 0
    for match in _TOKENS.finditer(data):
        if match.group("bad") is not None:
            non_finite += 1
        elif match.group("real") is not None:
            count += 1
            longest = max(longest, significant_digits(match.group("real").decode("ascii")))
    coordinates = _coordinates(data)
    digits = [significant_digits(token) for token in coordinates]
    written = max(digits, default=0)
    magnitude = max((abs(float(token)) for token in coordinates), default=0.0)
    evidence = [
        token for token, d in zip(coordinates, digits, strict=True)
        if d == written and MIN_EVIDENCE_DIGITS <= d <= 16 and not _is_exact(token)
    ]  # fmt: skip
    needed = 0 if tolerance is None else needed_digits(magnitude, tolerance)
    distinct = tuple(dict.fromkeys(evidence))[:examples]  # each example once, in file order
    return RealsReport(count, len(evidence), longest, non_finite, distinct, written, magnitude, needed)


def reals_findings(reals: RealsReport, tolerance: float) -> list[Finding]:
    """The ``lossy-reals`` (a warning) and ``non-finite`` (an error) findings of the file's REALs.

    Examples
    --------
    >>> lossy = RealsReport(count=4, rounded=2, longest=7, non_finite=1, examples=("0.123457",), written=6, magnitude=10.0, needed=9)
    >>> [(finding.check, finding.severity) for finding in reals_findings(lossy, 1e-7)]
    [('lossy-reals', 'warning'), ('non-finite', 'error')]
    """
    findings = []
    if reals.lossy:
        findings.append(
            Finding(
                "lossy-reals",
                f"expected coordinates with at least {reals.needed} significant digits (rounding within the tolerance "
                f"{tolerance:g} at their magnitude {reals.magnitude:.6g}), got at most {reals.written}: {reals.rounded} "
                f"coordinates are rounded to {reals.written} digits (e.g. {', '.join(reals.examples[:3])})",
                value=float(reals.written),
                limit=float(reals.needed),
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


_NON_FINITE = re.compile(r"[+-]?(?:NAN|INF(?:INITY)?)", re.I)
_REAL_RULE = "a REAL is [sign] digits '.' [digits] [E [sign] digits]"


def syntax_findings(text: bytes) -> list[Finding]:
    r"""The ``syntax`` findings: tokens ISO 10303-21's grammar does not allow (:func:`polarcad.occt.step.tokens.token_errors`).

    OCCT's lexer reads them as other numbers (``.5``, ``1..2``) or drops them; ``NAN`` and ``INF`` are
    ``non-finite`` findings instead (:func:`reals_findings`). :func:`polarcad.import_step` refuses such a file.

    Examples
    --------
    >>> [finding.message for finding in syntax_findings(b"DATA;\n#1=A((1.,.5,INF));\nENDSEC;")]
    ["expected a token of ISO 10303-21 (a REAL is [sign] digits '.' [digits] [E [sign] digits]), got '.5' on line 2"]
    """
    from polarcad.occt.step.tokens import token_errors

    return [
        Finding("syntax", f"expected a token of ISO 10303-21 ({_REAL_RULE}), got {token!r} on line {line}")
        for line, token in token_errors(text, limit=20)
        if not _NON_FINITE.fullmatch(token)
    ]
