"""The validation processes: reuse, the hard time limit, files sent as bytes, run_task, Pool's jobs and its interruption."""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus import tasks
from polarcad.tools.corpus.pool import DEFAULT_MEMORY, MIN_MEMORY, Pool, ValidationProcess, default_memory, memory_option
from polarcad.tools.corpus.tasks import Task, make_task, run_task
from tests.tools.corpus.faults import faults_enabled, seeded_file

OPTIONS = {"timeout": 30.0, "memory": 2 << 30}


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Path]]:
    folder = tmp_path_factory.mktemp("pool")
    made = {
        "line": polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]), folder / "line.step"),
        "arc": polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], weights=[1, 0.5, 1]), folder / "arc.step"),
        "cubic": polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, -1.0], [3.0, 0.0]]), folder / "cubic.stp"),
        "hang": seeded_file(folder / "hang.step", "hang"),
        "bad-alloc": seeded_file(folder / "bad-alloc.step", "bad-alloc"),
    }
    (folder / "text.step").write_text("hello\n")
    made["text"] = folder / "text.step"
    with faults_enabled():
        yield made


def _task(path: Path, **options: object) -> Task:
    return make_task(path, {**OPTIONS, **options})


def test_one_process_validates_file_after_file(files: dict[str, Path]) -> None:
    process = ValidationProcess(OPTIONS["memory"])
    try:
        records = [process.run(_task(files[name])) for name in ("line", "arc", "cubic", "text")]
        assert process.started == 1
        assert [record["status"] for record in records] == ["ok", "ok", "ok", "unreadable"]
        assert records[0]["occt"] == process.hello["occt"] and process.hello["memory"] == OPTIONS["memory"]
        assert records[3]["message"].startswith(f"{files['text']} is not a STEP file")
        assert 0 < process.status()["VmPeak"] < OPTIONS["memory"]
    finally:
        process.close()


def test_past_its_time_limit_the_process_is_killed_and_the_next_file_gets_a_new_one(files: dict[str, Path]) -> None:
    process = ValidationProcess(OPTIONS["memory"])
    try:
        assert process.run(_task(files["line"]))["status"] == "ok"
        first = process.hello["pid"]
        stopped = process.run(_task(files["hang"], timeout=2.0))
        assert (stopped["status"], stopped["message"], stopped["signal"]) == ("timed-out", "stopped after 2 s (--timeout)", None)
        assert stopped["seconds"] >= 2.0 and stopped["occt"] == process.hello["occt"]
        with pytest.raises(ProcessLookupError):
            os.kill(first, 0)  # killed and reaped
        assert process.run(_task(files["arc"]))["status"] == "ok" and process.started == 2
    finally:
        process.close()


def test_a_bad_alloc_on_stderr_or_a_sigkill_from_outside_is_out_of_memory(files: dict[str, Path]) -> None:
    process = ValidationProcess(OPTIONS["memory"])
    try:
        aborted = process.run(_task(files["bad-alloc"]))
        assert (aborted["status"], aborted["signal"]) == ("out-of-memory", "SIGABRT")
        assert "cap of 2 GiB" in aborted["message"] and "std::bad_alloc" in aborted["message"]
        answers: list[dict[str, object]] = []
        runner = threading.Thread(target=lambda: answers.append(process.run(_task(files["hang"], timeout=600.0))))
        runner.start()
        while process.process is None and runner.is_alive():  # started (or starting): then killed as the kernel's OOM killer does
            time.sleep(0.05)
        assert process.process is not None
        process.process.process.send_signal(signal.SIGKILL)
        runner.join()
        [killed] = answers
        assert (killed["status"], killed["signal"]) == ("out-of-memory", "SIGKILL")
        assert "not by polarcad" in str(killed["message"])
    finally:
        process.close()


def test_a_file_sent_as_bytes_is_reported_under_its_own_path(files: dict[str, Path], tmp_path: Path) -> None:
    process = ValidationProcess(None)
    try:
        for name in ("cubic", "text"):
            local = process.run(_task(files[name]))
            gone = tmp_path / files[name].name
            task = _task(files[name]).with_data()._replace(path=os.fspath(gone))  # the path does not exist here
            sent = process.run(task)
            assert {**sent, "seconds": 0} == {**local, "path": os.fspath(gone), "seconds": 0, "message": sent["message"]}
            if sent["message"] is not None:
                assert sent["message"] == local["message"].replace(os.fspath(files[name]), os.fspath(gone))
                assert "polarcad-corpus-" not in sent["message"]
    finally:
        process.close()


def test_run_task_asks_for_the_bytes_when_the_file_is_not_here(files: dict[str, Path], tmp_path: Path) -> None:
    moved = tmp_path / "moved.step"
    moved.write_bytes(files["line"].read_bytes())
    task = _task(moved)
    moved.write_bytes(files["arc"].read_bytes())  # another file at that path now
    assert run_task(task) == {"status": "need-bytes", "path": os.fspath(moved)}
    moved.unlink()
    assert run_task(task)["status"] == "need-bytes"
    record = run_task(task._replace(data=files["line"].read_bytes()))
    assert (record["path"], record["status"], record["sha256"]) == (os.fspath(moved), "ok", task.sha256)
    assert run_task(_task(files["cubic"]))["status"] == "ok"  # the same process, reused
    assert tasks._process is not None and tasks._process.started == 1
    tasks.close_task_process()


def test_a_pool_runs_its_jobs_at_once_and_yields_every_record(files: dict[str, Path]) -> None:
    pool = Pool(2, OPTIONS)
    names = ["line", "arc", "cubic", "text", "line"]
    records = list(pool.map_unordered(_task(files[name]) for name in names))
    assert sorted(record["path"] for record in records) == sorted(os.fspath(files[name]) for name in names)
    assert [process.started for process in pool.processes] == [1, 1]
    assert all(process.process is None for process in pool.processes)  # closed at the end


def test_stopping_a_pool_early_kills_its_processes(files: dict[str, Path]) -> None:
    pool = Pool(2, {**OPTIONS, "timeout": 600.0})
    records = pool.map_unordered(_task(files[name]) for name in ("line", "hang", "hang", "hang"))
    first = next(records)
    assert first["status"] == "ok"
    running = [process.process.process.pid for process in pool.processes if process.process is not None]
    assert running
    records.close()  # as a KeyboardInterrupt does
    for pid in running:
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def test_the_memory_option() -> None:
    assert memory_option({}, 1) == default_memory(1) <= DEFAULT_MEMORY
    assert default_memory(10**9) == MIN_MEMORY
    with pytest.raises(InvalidParameterError, match="memory must be"):
        memory_option({"memory": "4G"})
    with pytest.raises(InvalidParameterError, match="jobs must be"):
        Pool(True, {})


def test_a_cap_too_small_for_ocp_is_out_of_memory_while_starting(files: dict[str, Path]) -> None:
    process = ValidationProcess(300 << 20)
    try:
        record = process.run(_task(files["line"], memory=300 << 20))
        assert record["status"] == "out-of-memory" and record["message"].startswith("while starting: ")
        assert "cannot import OCP under the address-space cap of 300 MiB" in record["message"]
    finally:
        process.close()


def test_a_process_whose_stderr_grew_past_the_limit_is_replaced(files: dict[str, Path], monkeypatch: pytest.MonkeyPatch) -> None:
    from polarcad.tools.corpus import pool

    monkeypatch.setattr(pool, "LOG_LIMIT", -1)  # every stderr file is past it
    process = ValidationProcess(OPTIONS["memory"])
    try:
        assert [process.run(_task(files[name]))["status"] for name in ("line", "arc")] == ["ok", "ok"]
        assert process.started == 2 and process.process is None
    finally:
        process.close()
