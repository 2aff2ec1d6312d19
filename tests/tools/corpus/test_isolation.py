"""Seeded faults: a corpus with files that crash, hang and exhaust memory in the reader process finishes with those
three recorded (crashed SIGSEGV, timed-out, out-of-memory) and every other file validated as without faults;
``resume`` then runs nothing, and a changed file is run again.

One run with faults and one without are shared by every test (module fixtures). The real files are copies of three
small shared corpus files when ``../shared`` is there, plus files polarcad writes (so the test runs without it).
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.tools.corpus import pool, validate_corpus
from polarcad.tools.corpus.records import recorded
from tests.tools.corpus.faults import faults_enabled, seeded_corpus

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"
SHARED = ("catia5_sg1.stp", "fusion_atf106_two_ellipses.step", "ug19_io1.stp")
CAP = 2 << 30  # 2 GiB: a validation process peaks near 0.8 GiB; the memory seed reaches the cap in about a second
TIMEOUT = 6.0  # seconds per file: the real files here take well under one


def _without_seconds(records: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    return {record["path"]: {**record, "seconds": None} for record in records}


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    folder = tmp_path_factory.mktemp("isolation")
    real = [shutil.copy(CORPUS / name, folder / name) for name in SHARED if (CORPUS / name).is_file()]
    real.append(polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), folder / "polarcad_arc.step"))
    real.append(polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 1.0]]), folder / "polarcad_line.stp"))
    seeds = seeded_corpus(folder / "seeded")
    results = folder / "results.jsonl"
    with faults_enabled():
        faulty = list(validate_corpus([folder], jobs=2, timeout=TIMEOUT, memory=CAP, results=results))
    clean = list(validate_corpus(real, jobs=1, timeout=TIMEOUT, memory=CAP))
    return {"folder": folder, "real": [str(path) for path in real], "seeds": seeds, "results": results, "faulty": faulty, "clean": clean}


def test_the_three_seeded_files_are_recorded_crashed_timed_out_and_out_of_memory(corpus: dict[str, Any]) -> None:
    by_path = {record["path"]: record for record in corpus["faulty"]}
    seeds = {fault: by_path[str(path)] for fault, path in corpus["seeds"].items()}
    assert (seeds["crash"]["status"], seeds["crash"]["signal"]) == ("crashed", "SIGSEGV")
    assert seeds["crash"]["message"].startswith("the reader process was killed by SIGSEGV (")
    assert (seeds["hang"]["status"], seeds["hang"]["message"]) == ("timed-out", f"stopped after {TIMEOUT:g} s (--timeout)")
    assert seeds["memory"]["status"] == "out-of-memory" and "cap of 2 GiB" in seeds["memory"]["message"]
    for record in seeds.values():
        assert (record["findings"], record["edges"], record["occt"] is not None) == ({}, None, True)


def test_every_other_file_is_validated_as_in_a_run_without_faults(corpus: dict[str, Any]) -> None:
    seeded = {str(path) for path in corpus["seeds"].values()}
    others = [record for record in corpus["faulty"] if record["path"] not in seeded]
    assert len(corpus["faulty"]) == len(corpus["real"]) + 3
    assert sorted(record["path"] for record in others) == sorted(corpus["real"])
    assert all(record["status"] in ("ok", "findings") and record["edges"] > 0 for record in others)
    assert _without_seconds(others) == _without_seconds(corpus["clean"])


def test_the_results_file_holds_every_record_as_it_was_yielded(corpus: dict[str, Any]) -> None:
    lines = corpus["results"].read_text().splitlines()
    assert len(lines) == len(corpus["faulty"])
    assert list(recorded(corpus["results"]).values()) == corpus["faulty"]


def test_resume_runs_nothing_and_a_changed_file_is_run_again(corpus: dict[str, Any], monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(self: pool.ValidationProcess) -> None:
        raise AssertionError("resume started a validation process")

    results, before = corpus["results"], corpus["results"].read_bytes()
    with monkeypatch.context() as patched:
        patched.setattr(pool.ValidationProcess, "_start", refuse)
        assert list(validate_corpus([corpus["folder"]], jobs=2, timeout=TIMEOUT, memory=CAP, results=results, resume=True)) == []
    assert results.read_bytes() == before
    changed = Path(corpus["real"][-1])
    old = recorded(results)
    polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0, 0.0], [2.0, 0.0, 1.0]]), changed)
    again = list(validate_corpus([corpus["folder"]], jobs=2, timeout=TIMEOUT, memory=CAP, results=results, resume=True))
    assert [(record["path"], record["status"]) for record in again] == [(str(changed), "ok")]
    assert (str(changed), again[0]["sha256"]) not in old and results.read_text().splitlines()[-1].startswith('{"path": ')
