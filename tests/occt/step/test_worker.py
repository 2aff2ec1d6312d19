"""polarcad.occt.step.worker: one reader process across calls, replaced after a crash or a hang, never left behind."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step import read_step_records, worker
from tests.occt.step_support import wiggly_curves


def gone(pid: int) -> bool:
    """True when our child ``pid`` has exited and been reaped (not running, not a zombie)."""
    try:
        os.waitpid(pid, os.WNOHANG)  # (0, 0) while it runs; it reaps a zombie, which is a failure too
    except ChildProcessError:
        return True
    return False


@pytest.fixture(autouse=True)
def fresh_reader() -> Iterator[None]:
    worker.close_reader()
    yield
    worker.keep_reader(True)
    worker.close_reader()


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("worker")
    line = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]])
    return polarcad.export_step(wiggly_curves(), folder / "wiggly.step"), polarcad.export_step(line, folder / "line.step")


def points(curves: list) -> list[bytes]:
    return [curve.points.tobytes() for curve in curves]


# --------------------------------------------------------------------------------------------- reuse


def test_the_second_call_is_served_by_the_same_worker(files: tuple[Path, Path]) -> None:
    wiggly, line = files
    assert worker.reader_pid() is None
    first = polarcad.import_step(wiggly)
    pid = worker.reader_pid()
    assert pid is not None
    assert points(polarcad.import_step(wiggly)) == points(first) and worker.reader_pid() == pid
    assert len(polarcad.import_step(line)) == 1 and worker.reader_pid() == pid
    assert len(read_step_records(wiggly, samples=True)["edges"]) == 3 and worker.reader_pid() == pid


def test_a_warm_call_is_fast(files: tuple[Path, Path]) -> None:
    """A Python start and an OCP import take about 1 s; a warm call on a one-edge file, milliseconds."""
    polarcad.import_step(files[1])
    start = time.perf_counter()
    polarcad.import_step(files[1])
    assert time.perf_counter() - start < 0.25


def test_close_reader_stops_and_reaps_the_worker_and_the_next_call_starts_one(files: tuple[Path, Path]) -> None:
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    worker.close_reader()
    assert worker.reader_pid() is None and gone(pid)
    assert len(polarcad.import_step(files[1])) == 1
    assert worker.reader_pid() not in (None, pid)


def test_keep_reader_false_gives_a_fresh_process_per_call(files: tuple[Path, Path]) -> None:
    assert worker.keep_reader(False) is True
    assert len(polarcad.import_step(files[1])) == 1
    assert worker.reader_pid() is None
    assert worker.keep_reader(True) is False
    polarcad.import_step(files[1])
    assert worker.reader_pid() is not None


def test_another_environment_gets_another_worker(files: tuple[Path, Path], monkeypatch: pytest.MonkeyPatch) -> None:
    """The worker must import what the parent would: a changed environment (or Python) starts a new one."""
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    monkeypatch.setenv("POLARCAD_TEST_WORKER_KEY", "1")
    polarcad.import_step(files[1])
    assert worker.reader_pid() not in (None, pid) and gone(pid)


# --------------------------------------------------------------------------------------------- crashes and hangs


def test_a_crash_during_a_request_is_a_clear_error_and_the_next_call_works(files: tuple[Path, Path]) -> None:
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    with pytest.raises(polarcad.StepError, match=r"OCCT's STEP reader crashed on bad\.step \(signal 11\)"):
        worker.ask(Path("bad.step"), ("crash",), 60.0)
    assert worker.reader_pid() is None and gone(pid)
    assert len(polarcad.import_step(files[1])) == 1
    assert worker.reader_pid() not in (None, pid)


def test_a_worker_killed_between_calls_is_replaced_without_an_error(files: tuple[Path, Path]) -> None:
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    os.kill(pid, signal.SIGSEGV)
    deadline = time.monotonic() + 30
    while worker.reader_pid() is not None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert len(polarcad.import_step(files[0])) == 3
    assert worker.reader_pid() not in (None, pid) and gone(pid)


def test_a_hang_is_stopped_at_the_time_limit_and_the_next_call_works(files: tuple[Path, Path]) -> None:
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    start = time.monotonic()
    with pytest.raises(polarcad.StepError, match=r"reading slow\.step took longer than 0\.5 s: OCCT's STEP reader was stopped"):
        worker.ask(Path("slow.step"), ("sleep", 120.0), 0.5)
    assert 0.5 <= time.monotonic() - start < 10
    assert worker.reader_pid() is None and gone(pid)
    assert len(polarcad.import_step(files[1], timeout=60)) == 1
    assert worker.reader_pid() not in (None, pid)


def test_the_time_limit_holds_per_call_on_a_warm_worker(files: tuple[Path, Path]) -> None:
    """A nap shorter than the limit is answered; the same worker then stops a longer one."""
    assert worker.ask(Path("nap.step"), ("sleep", 0.2), 30.0) == "slept"
    pid = worker.reader_pid()
    with pytest.raises(polarcad.StepError, match=r"nap\.step took longer than 0\.3 s"):
        worker.ask(Path("nap.step"), ("sleep", 5.0), 0.3)
    assert pid is not None and gone(pid)


def test_an_interrupted_call_kills_and_reaps_the_worker(files: tuple[Path, Path]) -> None:
    """Ctrl-C while the worker reads: the caller gets KeyboardInterrupt, the worker (whose state is unknown) is gone."""
    polarcad.import_step(files[1])
    pid = worker.reader_pid()
    assert pid is not None
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            worker.ask(Path("nap.step"), ("sleep", 30.0), 60.0)
    finally:
        timer.cancel()
    assert worker.reader_pid() is None and gone(pid)
    assert len(polarcad.import_step(files[1])) == 1


def test_a_worker_that_breaks_the_protocol_is_killed_with_a_clear_error(
    tmp_path: Path, files: tuple[Path, Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    noisy = tmp_path / "python-that-chatters"
    noisy.write_text("#!/bin/sh\nprintf 'this is not a message of the protocol'\nexec sleep 120\n")
    noisy.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(noisy))
    start = time.monotonic()
    with pytest.raises(polarcad.StepError, match=r"crashed on .*line\.step .*broke the protocol: expected a message"):
        polarcad.import_step(files[1])
    assert time.monotonic() - start < 10 and worker.reader_pid() is None


def test_a_python_that_cannot_start_is_a_clear_error(tmp_path: Path, files: tuple[Path, Path], monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "executable", str(tmp_path / "no-such-python"))
    with pytest.raises(polarcad.StepError, match=r"cannot read .*line\.step: cannot start OCCT's reader"):
        polarcad.import_step(files[1])
    monkeypatch.setattr(sys, "executable", "")
    with pytest.raises(polarcad.StepError, match=r"sys\.executable is empty"):
        polarcad.import_step(files[1])


# --------------------------------------------------------------------------------------------- threads and exit


def test_concurrent_calls_from_threads_each_get_their_own_answer(files: tuple[Path, Path]) -> None:
    wiggly, line = files
    expected = {wiggly: points(polarcad.import_step(wiggly)), line: points(polarcad.import_step(line))}
    pid = worker.reader_pid()
    results: list[tuple[Path, list[bytes]]] = []
    failures: list[BaseException] = []

    def read(path: Path) -> None:
        try:
            for _ in range(3):
                results.append((path, points(polarcad.import_step(path))))
        except BaseException as error:  # collected: the test fails on it below
            failures.append(error)

    threads = [threading.Thread(target=read, args=(path,)) for path in (wiggly, line) * 3]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=120)
    assert not failures and len(results) == 18
    assert all(found == expected[path] for path, found in results)
    assert worker.reader_pid() == pid


def test_the_worker_ends_with_the_interpreter(files: tuple[Path, Path], tmp_path: Path) -> None:
    """atexit closes the worker and reaps it, before the interpreter is gone.

    The check is registered before polarcad's (atexit runs last-in first-out), so it runs after the close.
    """
    script = textwrap.dedent(
        f"""
        import atexit, os
        found = []
        def check():
            try:
                state = "running" if os.waitpid(found[0], os.WNOHANG)[0] == 0 else "a zombie"
            except ChildProcessError:
                state = "reaped"
            print(found[0], state)
        atexit.register(check)
        import polarcad
        from polarcad.occt.step import worker
        polarcad.import_step({str(files[1])!r})
        found.append(worker.reader_pid())
        """
    )
    finished = subprocess.run(
        [sys.executable, "-c", script], env=worker.environment(), capture_output=True, check=False, timeout=120, cwd=tmp_path
    )
    assert finished.returncode == 0, finished.stderr.decode()
    assert finished.stdout.decode().split()[-1] == "reaped"


# --------------------------------------------------------------------------------------------- the protocol


def test_messages_round_trip_and_foreign_bytes_are_refused() -> None:
    buffer = io.BytesIO()
    worker.write_message(buffer, {"a": [1.0, float("nan")]})
    worker.write_message(buffer, "second")
    stream = io.BytesIO(buffer.getvalue())
    first = worker.read_message(stream)
    assert first["a"][0] == 1.0 and first["a"][1] != first["a"][1] and worker.read_message(stream) == "second"
    with pytest.raises(EOFError):
        worker.read_message(stream)
    with pytest.raises(EOFError, match="the stream ended after 5"):
        worker.read_message(io.BytesIO(buffer.getvalue()[:17]))
    with pytest.raises(polarcad.StepError, match="expected a message of the STEP reader's worker"):
        worker.read_message(io.BytesIO(b"x" * 40))


def test_what_the_worker_prints_cannot_break_a_message() -> None:
    """print() and C-level writes to fd 1 in the worker go to stderr, never into the answers."""
    script = textwrap.dedent(
        """
        import os, sys
        from polarcad.occt.step.worker import serve
        def answer(path, request):
            print("noise from print")
            os.write(1, b"noise at fd 1")
            return path.upper()
        sys.exit(serve(answer))
        """
    )
    with subprocess.Popen(
        [sys.executable, "-c", script], stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=worker.environment()
    ) as process:
        assert process.stdin is not None and process.stdout is not None and process.stderr is not None
        for name in ("a.step", "b.step"):
            worker.write_message(process.stdin, ("read", name, {}))
        worker.write_message(process.stdin, ("what is this",))
        process.stdin.close()
        assert [worker.read_message(process.stdout) for _ in range(2)] == ["A.STEP", "B.STEP"]
        assert "unknown request" in worker.read_message(process.stdout)["message"]
        assert process.stdout.read() == b"" and process.wait(timeout=60) == 0
        assert b"noise from print" in process.stderr.read()
