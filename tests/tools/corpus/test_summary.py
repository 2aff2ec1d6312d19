"""The corpus summary (:mod:`polarcad.tools.corpus.summary`): counts, lists, exit code, text and HTML, on records made here."""

from __future__ import annotations

import html
import json
import random
import re
from typing import Any

import pytest

from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus.summary import STATUSES, TOP, WIDTH, summarize
from tests.tools.html_cells import html_cells


def record(path: str, status: str = "ok", seconds: float = 0.5, edges: int | None = 10, **findings: dict[str, int]) -> dict[str, Any]:
    """A record as validate_corpus gives it; ``findings`` by check (``c0_gap={"error": 2}``)."""
    checks = {check.replace("_", "-"): counts for check, counts in findings.items()}
    errors = sum(counts.get("error", 0) for counts in checks.values())
    warnings = sum(counts.get("warning", 0) for counts in checks.values())
    validated = status in ("ok", "findings")
    return {
        "path": path, "size": 100, "sha256": "0" * 64, "status": status, "findings": checks, "errors": errors,
        "warnings": warnings, "edges": edges if validated else None,
        "message": None if validated else f"{status} <because> & more", "signal": "SIGSEGV" if status == "crashed" else None,
        "seconds": seconds, "polarcad": "0", "occt": "OCCT 7.9",
    }  # fmt: skip


def corpus() -> list[dict[str, Any]]:
    return [
        record("a.step", seconds=0.25),
        record("b.step", "ok", seconds=0.5, occt_reader={"info": 4}),
        record("c.step", "findings", seconds=3.0, c0_gap={"error": 3}, vertex_gap={"error": 1}),
        record("d.step", "findings", seconds=1.0, g1_gap={"warning": 2}),
        record("e.step", "findings", seconds=2.0, c0_gap={"error": 1}, lossy_reals={"warning": 1}),
        record("f.step", "crashed", seconds=0.75),
        record("g.step", "timed-out", seconds=60.0),
        record("h.step", "unreadable", seconds=0.125),
        record("i.step", "out-of-memory", seconds=4.0),
    ]


def test_counts_by_status_and_by_check_and_severity() -> None:
    summary = summarize(corpus())
    assert summary.files == 9 and summary.edges == 50 and summary.seconds == 0.25 + 0.5 + 3 + 1 + 2 + 0.75 + 60 + 0.125 + 4
    assert list(summary.by_status) == list(STATUSES)
    assert summary.by_status == {"ok": 2, "findings": 3, "unreadable": 1, "crashed": 1, "timed-out": 1, "out-of-memory": 1}
    assert summary.findings == {
        "c0-gap": {"error": 4, "warning": 0, "info": 0},
        "g1-gap": {"error": 0, "warning": 2, "info": 0},
        "lossy-reals": {"error": 0, "warning": 1, "info": 0},
        "occt-reader": {"error": 0, "warning": 0, "info": 4},
        "vertex-gap": {"error": 1, "warning": 0, "info": 0},
    }
    assert summary.files_by_check == {"c0-gap": 2, "g1-gap": 1, "lossy-reals": 1, "occt-reader": 1, "vertex-gap": 1}


def test_the_slowest_and_the_worst_files_in_order() -> None:
    summary = summarize(corpus())
    assert [line.path for line in summary.slowest] == ["g.step", "i.step", "c.step", "e.step", "d.step"][:TOP]
    assert [(line.path, line.errors, line.warnings) for line in summary.worst] == [("c.step", 4, 0), ("e.step", 1, 1), ("d.step", 0, 2)]
    assert [line.path for line in summary.not_validated] == ["f.step", "g.step", "h.step", "i.step"]


def test_the_summary_does_not_depend_on_the_order_of_the_records() -> None:
    records = corpus() + [record(f"tie{k}.step", seconds=3.0) for k in range(3)]
    expected = summarize(records).to_dict()
    for seed in range(5):
        random.Random(seed).shuffle(records)
        assert summarize(records).to_dict() == expected
    assert [line["path"] for line in expected["slowest"]][:5] == ["g.step", "i.step", "c.step", "tie0.step", "tie1.step"]


@pytest.mark.parametrize(
    ("statuses", "strict", "code"),
    [(["ok", "ok"], False, 0), (["ok", "warned"], False, 0), (["ok", "warned"], True, 1), (["ok", "error"], False, 1),
     (["ok", "crashed"], False, 1), (["unreadable"], False, 1), (["timed-out"], False, 1), (["out-of-memory"], False, 1), ([], False, 0)],
)  # fmt: skip
def test_the_exit_code(statuses: list[str], strict: bool, code: int) -> None:
    made = {
        "ok": lambda k: record(f"{k}.step", occt_reader={"info": 1}),
        "warned": lambda k: record(f"{k}.step", "findings", g1_gap={"warning": 1}),
        "error": lambda k: record(f"{k}.step", "findings", c0_gap={"error": 1}),
    }
    records = [made[status](k) if status in made else record(f"{k}.step", status) for k, status in enumerate(statuses)]
    assert summarize(records).exit_code(strict=strict) == code


def test_the_text_fits_100_columns_and_names_every_part() -> None:
    records = corpus() + [record("/very/long/" + "folder/" * 30 + "deep.step", "findings", seconds=90.0, c0_gap={"error": 9})]
    text = summarize(records).to_text()
    assert max(len(line) for line in text.splitlines()) <= WIDTH
    for heading in ("files by status", "findings by check", "slowest files", "worst files", "not validated (4)"):
        assert heading in text
    assert text.splitlines()[0] == "10 files: 2 ok, 4 with findings, 4 not validated; 60 edges, 161.62 s of validation"
    assert re.search(r"\n  \.\.\.[a-z/]+/folder/deep\.step +90\.00  findings\n", text)  # shortened at its start: the name stays
    assert "  c0-gap" in text and "timed-out <because> & more" in text


def test_quiet_text_is_one_line_per_file_that_is_not_ok() -> None:
    quiet = summarize(corpus()).to_text(quiet=True).splitlines()
    assert quiet[:3] == ["c.step: 4 errors, 0 warnings", "e.step: 1 error, 1 warning", "d.step: 0 errors, 2 warnings"]
    assert quiet[3:] == [f"{name}.step: {status} ({status} <because> & more)"
                         for name, status in zip("fghi", ["crashed", "timed-out", "unreadable", "out-of-memory"], strict=True)]  # fmt: skip
    assert summarize(corpus()[:2]).to_text(quiet=True) == ""


def test_the_html_page_is_standalone_and_escapes_paths_and_messages() -> None:
    records = [*corpus(), record("<script>alert(1)</script>.step", "findings", c0_gap={"error": 20})]
    page = summarize(records).to_html()
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")
    assert "<script>" not in page and "src=" not in page and "href=" not in page
    parser = html_cells(page)
    assert {"html", "head", "style", "body", "section", "table"} <= parser.tags and "script" not in parser.tags
    assert "<script>alert(1)</script>.step" in parser.cells and "crashed <because> & more" in parser.cells
    assert ["out-of-memory", "1"] == parser.cells[parser.cells.index("out-of-memory") : parser.cells.index("out-of-memory") + 2]
    section = summarize(records).to_html(standalone=False)
    assert section.startswith('<section class="polarcad-corpus">') and section in page and html.escape("c0-gap") in section


def test_to_dict_is_json_and_an_empty_run_is_summarized() -> None:
    data = summarize(corpus()).to_dict()
    assert json.loads(json.dumps(data)) == data and data["by_status"]["crashed"] == 1
    empty = summarize([])
    assert empty.files == 0 and empty.exit_code() == 0 and "findings by check: none" in empty.to_text()
    assert "worst files: none" in empty.to_text()


@pytest.mark.parametrize(
    ("bad", "message"),
    [({"path": "a.step"}, r"expected a corpus record with a path and a status, got keys \['path'\]"),
     ({"path": "a.step", "status": "need-bytes"}, r"got a 'need-bytes' answer for a.step"),
     ("a.step", r"expected a corpus record with a path and a status, got keys str")],
)  # fmt: skip
def test_what_is_no_record_is_refused(bad: Any, message: str) -> None:
    with pytest.raises(InvalidParameterError, match=message):
        summarize([bad])
