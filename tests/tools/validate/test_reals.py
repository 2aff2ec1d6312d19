"""polarcad.tools.validate.reals: the file's text (REALs, declared uncertainty, labels); no OCP needed."""

from __future__ import annotations

import pytest

from polarcad.tools.validate import RealsReport, scan_reals
from polarcad.tools.validate.reals import (
    choose_tolerance,
    declared_tolerance,
    entity_labels,
    reals_findings,
    significant_digits,
)


@pytest.mark.parametrize(
    ("text", "rounded", "longest", "lossy"),
    [
        (
            b"DATA; #1=P('',(0.,1.,0.5,-0.375,1024.,1.E-07,0.1,2.54)); ENDSEC;",
            0,
            4,
            False,
        ),  # short values prove nothing
        (
            b"DATA; #1=P('',(3.14159265359,0.666666666667,1.234567890123E+04)); ENDSEC;",
            3,
            13,
            True,
        ),  # OCCT's 12 decimals
        (b"DATA; #1=P('',(3.1415926535897931,0.50000000000000000)); ENDSEC;", 0, 17, False),  # polarcad's 17 digits
        (b"DATA; #1=P('',(3.141592653589793,0.1,0.123456789)); ENDSEC;", 1, 16, False),  # shortest round trip
        (b"DATA; #1=P('3.14159265359',(1.,2.)) /* 0.666666666667 */; ENDSEC;", 0, 1, False),  # strings, comments
        (b"HEADER; FILE_NAME(3.14159265359); DATA; #1=P('',(1.)); ENDSEC;", 0, 1, False),  # the header is not data
    ],
)
def test_rounded_reals_rule(text: bytes, rounded: int, longest: int, lossy: bool) -> None:
    report = scan_reals(text)
    assert (report.rounded, report.longest, report.lossy) == (rounded, longest, lossy)


def test_nan_tokens_count_as_non_finite() -> None:
    assert scan_reals(b"DATA; #1=P('',(NAN,1.,-INF)); #2=Q(.NAN.); ENDSEC;") == RealsReport(1, 0, 1, 2, ())


@pytest.mark.parametrize(
    ("token", "digits"),
    [("0.", 0), ("1.", 1), ("-0.375", 3), ("1.E-07", 1), ("3.14159265359", 12), ("0.50000000000000000", 17), ("+1024.5E+3", 5)],
)
def test_significant_digits_count_written_zeros_but_not_leading_ones(token: str, digits: int) -> None:
    assert significant_digits(token) == digits


def test_the_smallest_positive_declared_uncertainty_is_taken() -> None:
    text = (
        b"#5=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(0.01),#4,'distance_accuracy_value','');\n"
        b"#6=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-05),#4,'distance_accuracy_value','');\n"
        b"#7=UNCERTAINTY_MEASURE_WITH_UNIT(0.,#4,'zero','');\n"
        b"#8=uncertainty_measure_with_unit ( -1. ,#4,'negative','');\n"
    )
    assert declared_tolerance(text) == 1e-5
    assert declared_tolerance(text.replace(b"1.E-05", b"0.")) == 0.01
    assert declared_tolerance(b"#7=UNCERTAINTY_MEASURE_WITH_UNIT(0.,#4,'zero','');") is None


@pytest.mark.parametrize(
    ("given", "declared", "expected"),
    [
        (1e-3, 1e-9, (1e-3, "given")),  # the caller's tolerance wins, even above the declared one
        (0.0, None, (0.0, "given")),
        (None, None, (1e-7, "the file declares none: OCCT's Precision::Confusion")),
        (None, 1e-9, (1e-9, "declared by the file")),
        (None, 1e-7 * (1 + 1e-10), (1e-7 * (1 + 1e-10), "declared by the file")),  # OCCT's own 1e-7, rounded on the way
        (None, 0.05, (1e-7, "OCCT's Precision::Confusion, below the 0.05 the file declares")),
    ],
)
def test_the_tolerance_is_the_smaller_of_the_declared_one_and_confusion(given, declared, expected) -> None:
    assert choose_tolerance(given, declared, 1e-7) == expected


def test_entity_labels_only_when_they_line_up_with_occt_model() -> None:
    text = b"HEADER; #99=NOT_DATA(); ENDSEC;\nDATA;\n#10=A();\n#11=B(#10);#20 = C();\nENDSEC;"
    assert entity_labels(text, 3) == ["10", "11", "20"]
    assert entity_labels(text, 4) is None and entity_labels(text, None) is None


def test_reals_findings_say_what_was_expected_and_found() -> None:
    lossy, nan = reals_findings(RealsReport(count=10, rounded=4, longest=13, non_finite=2, examples=("0.1234567891", "3.14159265359")))
    assert lossy.check == "lossy-reals" and lossy.value == 4.0
    assert "got 4 of 10 with 9 to 15 significant digits" in lossy.message and "(e.g. 0.1234567891, 3.14159265359)" in lossy.message
    assert nan.check == "non-finite" and nan.value == 2.0 and "got 2 NAN or INF tokens" in nan.message
    assert reals_findings(RealsReport(count=10, rounded=4, longest=17, non_finite=0)) == []  # a 17-digit writer is not rounding
