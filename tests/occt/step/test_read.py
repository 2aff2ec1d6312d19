"""polarcad.occt.step.read: a reader that never takes the caller down, and clear errors naming the file."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step import read_step_records, worker
from tests.occt.step_support import wiggly_curves

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"

# --------------------------------------------------------------------------------------------- unreadable files


@pytest.fixture(scope="module")
def good_text(tmp_path_factory: pytest.TempPathFactory) -> bytes:
    return polarcad.export_step(wiggly_curves(), tmp_path_factory.mktemp("good") / "good.step").read_bytes()


@pytest.mark.parametrize(
    ("name", "make", "message"),
    [
        ("missing", None, r"no STEP file at .*missing\.step: the file does not exist"),
        ("empty", lambda good: b"", r"empty\.step is empty"),
        ("garbage", lambda good: bytes(range(256)) * 8, r"garbage\.step is not a STEP file: expected it to begin with"),
        ("truncated", lambda good: good[: len(good) // 2], r"truncated\.step is truncated or incomplete"),
        ("no end", lambda good: good[: good.rindex(b"END-ISO")], r"no end\.step is truncated"),
    ],
)
def test_unreadable_files_raise_a_clear_step_error_naming_the_path(
    tmp_path: Path,
    good_text: bytes,
    name: str,
    make,
    message: str,
) -> None:
    path = tmp_path / f"{name}.step"
    if make is not None:
        path.write_bytes(make(good_text))
    with pytest.raises(polarcad.StepError, match=message):
        polarcad.import_step(path)


def test_a_file_occt_cannot_parse_fails_in_the_child_not_the_caller(tmp_path: Path, good_text: bytes) -> None:
    """Right head and tail, garbage between: OCCT's parser fails in the child process; a clear error here."""
    path = tmp_path / "middle.step"
    path.write_bytes(b"ISO-10303-21;\nHEADER;\n" + bytes(range(1, 256)) * 4 + b"\nEND-ISO-10303-21;\n")
    with pytest.raises(polarcad.StepError, match=r"middle\.step: OCCT's STEP reader could not parse the file"):
        read_step_records(path)  # as OCCT reads it: no token check in the parent
    with pytest.raises(polarcad.StepError, match=r"middle\.step is not valid ISO 10303-21: expected tokens of its grammar"):
        polarcad.import_step(path)  # refused in the parent (issue 14, R22), before the child
    assert isinstance(polarcad.StepError("x"), OSError)


def test_a_directory_and_a_non_path_are_refused(tmp_path: Path) -> None:
    with pytest.raises(polarcad.StepError, match="is not a file"):
        polarcad.import_step(tmp_path)
    with pytest.raises(polarcad.StepError, match="expected the path of a STEP file"):
        polarcad.import_step(12)  # type: ignore[arg-type]


def test_a_reader_that_takes_too_long_is_stopped(tmp_path: Path, good_text: bytes) -> None:
    path = tmp_path / "slow.step"
    path.write_bytes(good_text)
    worker.close_reader()  # the time limit counts the worker's start when one must be started
    start = time.monotonic()
    with pytest.raises(polarcad.StepError, match=r"slow\.step took longer than 0\.05 s"):
        polarcad.import_step(path, timeout=0.05)  # the child cannot even import OCP that fast
    assert time.monotonic() - start < 10
    with pytest.raises(polarcad.InvalidParameterError, match="timeout must be a positive number"):
        polarcad.import_step(path, timeout=-1)


def test_a_reader_that_crashes_is_a_clear_error(
    tmp_path: Path, good_text: bytes, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "crash.step"
    path.write_bytes(good_text)
    crasher = tmp_path / "python-that-crashes"
    crasher.write_text("#!/bin/sh\nkill -SEGV $$\n")
    crasher.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(crasher))
    with pytest.raises(polarcad.StepError, match=r"OCCT's STEP reader crashed on .*crash\.step \(signal 11\)"):
        polarcad.import_step(path)


def test_an_edge_polarcad_cannot_read_names_the_path_and_edge(tmp_path: Path) -> None:
    from tests.occt.step_support import nan_pole_file

    path = tmp_path / "nan.step"
    nan_pole_file(path)
    with pytest.raises(polarcad.StepError, match=r"nan\.step is not valid ISO 10303-21: .*got line \d+: 'NAN'"):
        polarcad.import_step(path)  # OCCT writes NaN as NAN, no STEP token: refused before the reader (issue 14, R22)
    with pytest.raises(polarcad.InvalidCurveError, match=r"nan\.step: edge 0 \(Geom_BSplineCurve\) is not a polarcad curve"):
        polarcad.occt.step.read._curves(path, read_step_records(path))  # what the reader makes of them: named


# --------------------------------------------------------------------------------------------- one worker across calls


def test_a_file_that_fails_leaves_the_worker_serving(tmp_path: Path, good_text: bytes) -> None:
    """An error OCCT or polarcad reports (not a crash) is an answer: the same worker reads the next file."""
    from tests.occt.step_support import nan_pole_file

    good = tmp_path / "good.step"
    good.write_bytes(good_text)
    expected = [curve.points.tobytes() for curve in polarcad.import_step(good)]
    pid = worker.reader_pid()
    assert pid is not None
    (tmp_path / "middle.step").write_bytes(b"ISO-10303-21;\nHEADER;\n" + bytes(range(1, 256)) * 4 + b"\nEND-ISO-10303-21;\n")
    with pytest.raises(polarcad.StepError, match=r"middle\.step: OCCT's STEP reader could not parse the file"):
        read_step_records(tmp_path / "middle.step")  # import_step refuses it before the worker (issue 14, R22)
    nan_pole_file(tmp_path / "nan.step")
    assert read_step_records(tmp_path / "nan.step")["edges"][0]["error"][0] == "InvalidCurveError"  # polarcad's refusal
    assert [curve.points.tobytes() for curve in polarcad.import_step(good)] == expected
    assert worker.reader_pid() == pid


def test_a_crash_on_a_warm_worker_names_the_file_and_the_next_file_is_read(
    tmp_path: Path, good_text: bytes, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The worker is killed by SIGSEGV while it reads (a stand-in for OCCT crashing): a clear error, then a new worker."""
    path = tmp_path / "boom.step"
    path.write_bytes(good_text)
    polarcad.import_step(path)
    pid = worker.reader_pid()
    assert pid is not None
    real_ask = worker.ask

    def crash_instead(target: Path, message: object, timeout: float) -> object:
        return real_ask(target, ("crash",), timeout)

    monkeypatch.setattr(worker, "ask", crash_instead)
    with pytest.raises(polarcad.StepError, match=r"OCCT's STEP reader crashed on .*boom\.step \(signal 11\)"):
        polarcad.import_step(path)
    monkeypatch.undo()
    assert len(polarcad.import_step(path)) == 3 and worker.reader_pid() not in (None, pid)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
def test_corpus_files_read_twice_give_the_same_records_from_one_worker() -> None:
    from polarcad.occt.step import read_step_records

    names = ("catia5_sg1.stp", "fusion_atf106_two_ellipses.step", "ug19_io1.stp")
    first = {name: read_step_records(CORPUS / name) for name in names}
    pid = worker.reader_pid()
    for name in names:
        again = read_step_records(CORPUS / name)
        assert len(again["edges"]) > 0
        pieces = [(edge["range"], edge["curve"]) for edge in again["edges"]]
        assert pieces == [(edge["range"], edge["curve"]) for edge in first[name]["edges"]]
    assert worker.reader_pid() == pid
