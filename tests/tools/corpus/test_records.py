"""Records: the fields in order, statuses from a report, the JSON Lines writer and reader (truncated lines, need-bytes)."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

import pytest

import polarcad
from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus.records import FIELDS, STATUSES, ResultsWriter, make_record, recorded, report_record
from polarcad.tools.validate import Finding


def _report(*findings: Finding) -> SimpleNamespace:
    return SimpleNamespace(findings=findings, edges=())  # what report_record reads of a Report


def test_a_record_has_every_field_in_order_and_is_json() -> None:
    record = make_record("a.step", 3, "ab", "crashed", message="killed", signal="SIGSEGV", seconds=1.25, occt="OCP 8")
    assert tuple(record) == FIELDS
    assert json.loads(json.dumps(record)) == record
    assert record["polarcad"] == polarcad.__version__ and record["findings"] == {} and record["edges"] is None


def test_info_findings_stay_ok_and_warnings_or_errors_are_findings() -> None:
    info = Finding("occt-reader", "a font", severity="info")
    ok = report_record("a.step", 1, "00", _report(info), seconds=0.0, occt=None)
    assert (ok["status"], ok["findings"], ok["errors"], ok["warnings"]) == ("ok", {"occt-reader": {"info": 1}}, 0, 0)
    found = report_record("a.step", 1, "00", _report(info, Finding("g1-gap", "turns"), Finding("c0-gap", "gap")), seconds=0.0, occt=None)
    assert (found["status"], found["errors"], found["warnings"]) == ("findings", 1, 1)
    assert list(found["findings"]) == ["c0-gap", "g1-gap", "occt-reader"]


def test_an_unknown_status_is_refused() -> None:
    with pytest.raises(InvalidParameterError, match="need-bytes"):
        make_record("a.step", 1, "00", "need-bytes")
    assert "need-bytes" not in STATUSES


def test_the_writer_appends_whole_flushed_lines_after_a_truncated_one(tmp_path: Path) -> None:
    results = tmp_path / "r.jsonl"
    first = make_record("a.step", 1, "00", "ok")
    results.write_text(json.dumps(first) + "\n" + json.dumps(make_record("b.step", 1, "11", "ok"))[:20])
    with ResultsWriter(results) as writer:
        writer.write(make_record("c.step", 2, "22", "timed-out", message="stopped after 5 s (--timeout)"))
        assert results.read_text().endswith("\n")  # flushed at once, whole
    lines = results.read_text().splitlines()
    assert len(lines) == 3 and json.loads(lines[2])["path"] == "c.step"
    assert list(recorded(results)) == [("a.step", "00"), ("c.step", "22")]


def test_recorded_skips_need_bytes_and_keeps_the_last_record_of_a_file(tmp_path: Path) -> None:
    results = tmp_path / "r.jsonl"
    lines = [make_record("a.step", 1, "00", "crashed"), {"status": "need-bytes", "path": "b.step"}, make_record("a.step", 1, "00", "ok")]
    results.write_text("".join(json.dumps(line) + "\n" for line in lines) + "[1, 2]\n")
    assert {key: record["status"] for key, record in recorded(results).items()} == {("a.step", "00"): "ok"}
    assert recorded(tmp_path / "none.jsonl") == {}
