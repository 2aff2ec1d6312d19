"""polarcad.tools.validate.reals: the file's REALs (digits written against digits needed), labels; no OCP needed."""

from __future__ import annotations

import pytest

from polarcad.tools.validate import RealsReport, scan_reals
from polarcad.tools.validate.reals import entity_labels, needed_digits, reals_findings, significant_digits


def points(*coordinates: str) -> bytes:
    """A DATA section with one CARTESIAN_POINT per three coordinates."""
    rows = [coordinates[k : k + 3] for k in range(0, len(coordinates), 3)]
    body = "".join(f"#{n}=CARTESIAN_POINT('',({','.join(row)}));\n" for n, row in enumerate(rows, 1))
    return f"DATA;\n{body}ENDSEC;\n".encode()


@pytest.mark.parametrize(
    ("text", "tolerance", "written", "needed", "lossy"),
    [
        (points("0.", "1.", "0.5", "-0.375", "1024.", "0.1", "2.54", "12.7", "0.3"), 1e-7, 4, 11, False),  # short: no proof
        (points("3.14159", "0.666667", "12.3457"), 1e-7, 6, 9, True),  # rounded to 6 digits, 9 needed at magnitude 12
        (points("3.14159", "0.666667", "12.3457"), 1e-3, 6, 5, False),  # enough for a coarse tolerance
        (points("3.14159265359", "0.666666666667", "12.3456789012"), 1e-7, 12, 9, False),  # OCCT's default writer
        (points("3.14159265358979", "0.666666666666667", "12.3456789012346"), 1e-7, 15, 9, False),  # 15 digits
        (points("3.14159265358979", "0.666666666666667", "12345.6789012346"), 1e-10, 15, 15, False),  # still enough
        (points("3.14159265358979", "0.666666666666667", "12345.6789012346"), 1e-11, 15, 16, True),  # no CAD tolerance
        (points("3.141592653589793", "0.1", "0.6666666666666666"), 1e-12, 16, 13, False),  # shortest round trip
        (points("12345.67890123457", "0.1", "0.6666666666666666"), 1e-14, 16, 16, False),  # 16 digits: float64's own
        (points("3.1415926535897931", "0.50000000000000000", "1."), 0.0, 17, 16, False),  # 17 digits: always exact
    ],
)
def test_coordinates_are_lossy_when_written_with_fewer_digits_than_the_tolerance_needs(
    text: bytes, tolerance: float, written: int, needed: int, lossy: bool
) -> None:
    report = scan_reals(text, tolerance)
    assert (report.written, report.needed, report.lossy) == (written, needed, lossy)


def test_only_coordinates_are_judged_and_strings_comments_header_are_skipped() -> None:
    text = (
        b"HEADER; FILE_NAME(3.14159); ENDSEC;\nDATA;\n#1=CARTESIAN_POINT('3.14159 (',(1.,2.,3.)) /* 0.666667 */;\n"
        b"#2=B_SPLINE_CURVE_WITH_KNOTS('',2,(#1),.U.,.F.,.F.,(3),(0.123457));\nENDSEC;\n"
    )
    report = scan_reals(text, 1e-7)
    assert (report.count, report.longest, report.written, report.magnitude, report.rounded) == (4, 6, 1, 3.0, 0)
    assert not report.lossy


def test_without_a_tolerance_nothing_is_judged() -> None:
    report = scan_reals(points("3.14159", "0.666667", "12.3457"))
    assert report.needed == 0 and report.rounded == 3 and not report.lossy


@pytest.mark.parametrize(
    ("magnitude", "tolerance", "digits"),
    [(100.0, 1e-7, 10), (99.0, 1e-7, 9), (1.0, 5e-8, 8), (1.0, 4.9e-8, 9), (1e4, 1e-9, 14), (1.0, 0.0, 16), (0.0, 1e-7, 1)],
)
def test_needed_digits_keep_half_a_last_digit_within_the_tolerance(magnitude: float, tolerance: float, digits: int) -> None:
    assert needed_digits(magnitude, tolerance) == digits
    if 1 < digits < 16:  # the rounding bound holds with the needed digits and fails with one fewer
        exponent = len(str(int(magnitude))) - 1
        assert 0.5 * 10.0 ** (exponent - digits + 1) <= tolerance * (1 + 1e-9)
        assert 0.5 * 10.0 ** (exponent - digits + 2) > tolerance


def test_nan_tokens_count_as_non_finite() -> None:
    report = scan_reals(b"DATA; #1=P('',(NAN,1.,-INF)); #2=Q(.NAN.); ENDSEC;")
    assert (report.count, report.non_finite) == (1, 2)


@pytest.mark.parametrize(
    ("token", "digits"),
    [("0.", 0), ("1.", 1), ("-0.375", 3), ("1.E-07", 1), ("3.14159265359", 12), ("0.50000000000000000", 17), ("+1024.5E+3", 5)],
)
def test_significant_digits_count_written_zeros_but_not_leading_ones(token: str, digits: int) -> None:
    assert significant_digits(token) == digits


def test_entity_labels_only_when_they_line_up_with_occt_model() -> None:
    text = b"HEADER; #99=NOT_DATA(); ENDSEC;\nDATA;\n#10=A();\n#11=B(#10);#20 = C();\nENDSEC;"
    assert entity_labels(text, 3) == ["10", "11", "20"]
    assert entity_labels(text, 4) is None and entity_labels(text, None) is None


def test_reals_findings_say_what_was_expected_and_found() -> None:
    report = RealsReport(10, 4, 6, 2, ("0.123457", "3.14159"), written=6, magnitude=12.5, needed=9)
    lossy, nan = reals_findings(report, 1e-7)
    assert (lossy.check, lossy.severity, lossy.value, lossy.limit) == ("lossy-reals", "warning", 6.0, 9.0)
    assert "expected coordinates with at least 9 significant digits" in lossy.message
    assert "got at most 6: 4 coordinates are rounded to 6 digits (e.g. 0.123457, 3.14159)" in lossy.message
    assert (nan.check, nan.severity, nan.value) == ("non-finite", "error", 2.0) and "got 2 NAN or INF tokens" in nan.message
    assert reals_findings(RealsReport(10, 4, 17, 0, written=17, needed=16), 0.0) == []


def test_examples_name_each_rounded_coordinate_once() -> None:
    report = scan_reals(points("-167.112", "-167.112", "-167.112", "3.14159", "-167.112", "0.666667"), 1e-7)
    assert report.rounded == 6  # every occurrence counts as evidence ...
    assert report.examples == ("-167.112", "3.14159", "0.666667")  # ... and each value is shown once
