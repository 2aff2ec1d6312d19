"""validate_corpus: records like validate_step's findings, unreadable files recorded, results written line by line,
options passed on, bad arguments refused at once."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus import validate_corpus
from polarcad.tools.corpus.records import FIELDS, finding_counts
from polarcad.tools.validate import validate_step

LOSSY = b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.666667,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n"
OPTIONS: dict[str, Any] = {"timeout": 60.0, "memory": 2 << 30}


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("corpus")
    polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), root / "arc.step")
    (root / "lossy.step").write_bytes(LOSSY)
    (root / "text.stp").write_text("hello\n")
    (root / "cut.step").write_bytes(LOSSY[:-30])
    (root / "list.txt").write_text("arc.step\nlossy.step\ntext.stp\ncut.step\nmissing.step\n")
    return root


@pytest.fixture(scope="module")
def records(folder: Path) -> list[dict[str, Any]]:
    results = folder / "results.jsonl"
    found = []
    for record in validate_corpus([folder / "list.txt"], jobs=2, results=results, tolerance=1e-7, **OPTIONS):
        assert len(results.read_text().splitlines()) == len(found) + 1  # written (whole, flushed) before it is yielded
        found.append(record)
    return found


def test_records_in_the_results_file_are_those_yielded(folder: Path, records: list[dict[str, Any]]) -> None:
    lines = [json.loads(line) for line in (folder / "results.jsonl").read_text().splitlines()]
    assert lines == records and all(tuple(record) == FIELDS for record in records)


def test_findings_are_validate_steps(folder: Path, records: list[dict[str, Any]]) -> None:
    by_name = {Path(record["path"]).name: record for record in records}
    for name in ("arc.step", "lossy.step"):
        report = validate_step(folder / name, tolerance=1e-7)
        record = by_name[name]
        assert record["findings"] == finding_counts(report.findings) and record["edges"] == len(report.edges)
        assert record["occt"] == report.occt and record["message"] is None
    assert (by_name["arc.step"]["status"], by_name["lossy.step"]["status"]) == ("ok", "findings")
    assert by_name["lossy.step"]["warnings"] == 1 and by_name["lossy.step"]["findings"] == {"lossy-reals": {"warning": 1}}


def test_unreadable_files_are_records_with_the_reason(folder: Path, records: list[dict[str, Any]]) -> None:
    by_name = {Path(record["path"]).name: record for record in records}
    assert len(records) == 5
    for name, said in [("text.stp", "is not a STEP file"), ("cut.step", "is truncated"), ("missing.step", "No such file")]:
        record = by_name[name]
        assert (record["status"], record["edges"], record["findings"]) == ("unreadable", None, {})
        assert str(folder / name) in record["message"] and said in record["message"]
    assert by_name["missing.step"]["size"] == 0 and by_name["missing.step"]["sha256"] == ""
    assert by_name["text.stp"]["size"] == 6 and len(by_name["text.stp"]["sha256"]) == 64


def test_the_checks_options_are_passed_on(folder: Path) -> None:
    [record] = validate_corpus([folder / "lossy.step"], tolerance=1e-7, ignore="lossy-reals", **OPTIONS)
    assert (record["status"], record["findings"]) == ("ok", {})


@pytest.mark.parametrize(
    ("arguments", "said"),
    [
        ({"colour": "red"}, "expected options among"),
        ({"tolerance": -1.0}, "tolerance must be"),
        ({"select": "no-such-check"}, "expected check names"),
        ({"timeout": 0}, "timeout must be"),
        ({"memory": 1}, "memory must be"),
        ({"resume": True}, "resume needs a results file"),
        ({"jobs": 0}, "jobs must be"),
    ],
)
def test_bad_arguments_are_refused_at_once(folder: Path, arguments: dict[str, Any], said: str) -> None:
    with pytest.raises(InvalidParameterError, match=said):
        validate_corpus([folder / "arc.step"], **arguments)


def test_a_missing_path_given_is_refused_before_anything_runs(folder: Path) -> None:
    with pytest.raises(InvalidParameterError, match="lost.step"):
        validate_corpus([folder / "arc.step", folder / "lost.step"])
