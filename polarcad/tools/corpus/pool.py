"""The isolation of a corpus run: each file in a validation process that a crash, a hang or a memory blow-up cannot pass.

A :class:`ValidationProcess` is one fresh Python (``python -P -m
polarcad.tools.corpus.worker``, never a fork; tied to this process, with its
``sys.path``: :func:`polarcad.occt.step.worker.environment`) that validates one
file at a time over the STEP reader worker's protocol
(:class:`polarcad.occt.step.worker.WorkerProcess`). It is started when first
needed (its start and OCP import have their own limit, :data:`STARTUP_TIMEOUT`)
and reused for the next file, except after

* a **time-out**: past the file's hard wall-clock limit (``timeout``, counted
  from when the file is sent) the process is SIGKILLed and reaped: "timed-out";
* a **crash**: the process died by a signal: "crashed" with the signal's name
  (``SIGSEGV``), and its last line on stderr; an exit without an answer too;
* **out of memory**: the process answered a MemoryError (it is then stopped), or
  died with ``std::bad_alloc`` / ``Standard_OutOfMemory`` on its stderr, or was
  SIGKILLed by someone else than polarcad (the kernel's OOM killer): "out-of-memory",
  naming the cap.

The next file then gets a new process. The memory cap is ``RLIMIT_AS`` (the
address space), set by the process on itself before it imports OCP.
**Measured** (``/proc/self/status`` of a validation process, via its
``status`` request; December 2026, 2 cores, 24 GiB): after its start and OCP
import, VmSize 736 MiB (build123d stack, OCP 8.0) and 789 MiB (CadQuery stack,
OCP 7.9), resident 254 and 313 MiB; after validating all 19 shared corpus
files in turn (the largest ``psstep17_wuerth_614004185023.stp``, 1.0 MB, 1506
edges) VmPeak 800 and 854 MiB, resident peak 306 and 364 MiB. The default
cap, :func:`default_memory`, is :data:`DEFAULT_MEMORY`: 4 GiB, about 5 times
the measured peak (room for files many times larger), and at most the
machine's memory divided by the number of processes (24 GiB / 2 jobs = 12 GiB
here, so 4 GiB); ``memory=None`` (``--memory none``) sets no cap. A reused
process costs about 2.5 ms per file over the file's own validation (a 15-edge
file: 46 ms in all, build123d stack; 65 ms, CadQuery stack); a fresh process
per file would cost 1.8 s (build123d) and 2.9 s (CadQuery) per file.

:class:`Pool` runs ``jobs`` such processes at once, a thread supervising each;
:meth:`Pool.map_unordered` yields records as files finish. An interruption
(KeyboardInterrupt) kills the processes.
"""

from __future__ import annotations

import os
import queue
import re
import signal
import subprocess
import threading
import time
from collections.abc import Iterable, Iterator
from typing import Any

from polarcad.errors import InvalidParameterError
from polarcad.occt.step.ties import tied_command
from polarcad.occt.step.worker import GRACE, WorkerDied, WorkerProcess, environment
from polarcad.tools.corpus.records import make_record
from polarcad.tools.corpus.tasks import Task, unreadable_record
from polarcad.tools.corpus.worker import memory_argument, memory_text

__all__ = ["DEFAULT_MEMORY", "STARTUP_TIMEOUT", "default_memory", "memory_option", "timeout_option", "ValidationProcess", "Pool"]

DEFAULT_MEMORY = 4 << 30
"""The default address-space cap of a validation process, in bytes (see the module docstring)."""

MIN_MEMORY = 256 << 20
"""The smallest cap accepted: below it Python and OCP cannot start."""

STARTUP_TIMEOUT = 120.0
"""Seconds a validation process may take to start and import OCP (a busy machine takes several)."""

LOG_LIMIT = 16 << 20
"""A process whose stderr file (kept to explain a crash) passed this many bytes is replaced after its file."""

_OUT_OF_MEMORY = ("std::bad_alloc", "Standard_OutOfMemory", "MemoryError")
_TEMPORARY = re.compile(r"\S*polarcad-corpus-[^/\s]+/[^\s:'\"]*")


def _machine_memory() -> int | None:
    try:
        return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        return None


def default_memory(jobs: int = 1) -> int:
    """The default cap per process: :data:`DEFAULT_MEMORY`, at most the machine's memory / ``jobs`` (not below :data:`MIN_MEMORY`).

    >>> 0 < default_memory(2) <= DEFAULT_MEMORY
    True
    """
    total = _machine_memory()
    share = DEFAULT_MEMORY if total is None else total // max(1, int(jobs))
    return max(MIN_MEMORY, min(DEFAULT_MEMORY, share))


def memory_option(options: dict[str, Any], jobs: int = 1) -> int | None:
    """The cap a run's options ask for: ``options["memory"]`` (bytes, or None for none), or :func:`default_memory`.

    >>> memory_option({"memory": None}), memory_option({"memory": 1 << 30})
    (None, 1073741824)
    >>> memory_option({"memory": 5})
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: memory must be None (no cap) or a whole number of bytes >= 268435456, got 5
    """
    if "memory" not in options:
        return default_memory(jobs)
    value = options["memory"]
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < MIN_MEMORY:
        raise InvalidParameterError(f"memory must be None (no cap) or a whole number of bytes >= {MIN_MEMORY}, got {value!r}")
    return int(value)


def timeout_option(options: dict[str, Any]) -> float:
    """The per-file time limit the options ask for (default :data:`polarcad.occt.STEP_TIMEOUT`), checked.

    >>> timeout_option({}), timeout_option({"timeout": 2})
    (120.0, 2.0)
    """
    from polarcad.occt import STEP_TIMEOUT
    from polarcad.occt.step.checks import _check_timeout

    return _check_timeout(options.get("timeout", STEP_TIMEOUT))


class ValidationProcess:
    """One isolated validation process, started when first needed and replaced after a crash, a time-out or OOM.

    ``run(task)`` returns the task's record and never raises for a bad file;
    ``close()`` stops the process; ``kill()`` (from another thread) kills it at once.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.corpus.tasks import make_task
    >>> process = ValidationProcess(memory=None)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
    ...     record = process.run(make_task(path, {"timeout": 60.0}))
    >>> process.close()
    >>> record["status"], record["edges"], record["occt"] == process.hello["occt"]
    ('ok', 1, True)
    """

    def __init__(self, memory: int | None) -> None:
        self.memory = memory
        self.process: WorkerProcess | None = None
        self.hello: dict[str, Any] = {}
        self.started = 0  # how many processes this one has started (the tests count them)
        self.halted = False  # kill() was called: no more files until it is set back to False

    def _start(self) -> None:
        command = tied_command("polarcad.tools.corpus.worker", None, [memory_argument(self.memory)])
        self.process = WorkerProcess((tuple(command), tuple(sorted(environment().items()))))
        self.started += 1
        hello = self.process.exchange(("timed", STARTUP_TIMEOUT, ("read", "", {"kind": "hello"})), time.monotonic() + STARTUP_TIMEOUT)
        self.hello = dict(hello)

    def _stop(self, kill: bool) -> int | None:
        process, self.process = self.process, None
        return None if process is None else process.stop(kill)

    def close(self) -> None:
        """Stop the process (asked, killed after a grace period) and reap it."""
        self._stop(kill=False)

    def kill(self) -> None:
        """Kill the process now (from any thread) and halt: files sent later are not run (until ``halted`` is False)."""
        self.halted = True
        process = self.process
        if process is not None and process.process.poll() is None:
            process.process.kill()

    def status(self) -> dict[str, int]:
        """The running process's ``Vm*`` figures in bytes (starting one if none runs): how its memory was measured.

        >>> process = ValidationProcess(None)
        >>> figures = process.status()
        >>> process.close()
        >>> figures["VmPeak"] >= figures["VmSize"] > 0
        True
        """
        if self.process is None:
            self._start()
        assert self.process is not None
        return dict(self.process.exchange(("timed", 60.0, ("read", "", {"kind": "status"})), time.monotonic() + 60.0))

    def run(self, task: Task) -> dict[str, Any]:
        """The record of ``task`` (validated in the process; see the module docstring for what a death records)."""
        if not task.sha256:
            return unreadable_record(task)
        timeout, begin = timeout_option(task.options), time.monotonic()
        try:
            if self.process is None or self.process.process.poll() is not None:
                self._stop(kill=True)
                self._start()
        except (OSError, WorkerDied, queue.Empty) as error:
            return self._died(task, begin, "while starting: ", kill=not isinstance(error, WorkerDied), timeout=STARTUP_TIMEOUT)
        assert self.process is not None
        if self.halted:  # killed while it started
            self._stop(kill=True)
            return make_record(task.path, task.size, task.sha256, "crashed", message="the run was stopped", occt=self.hello.get("occt"))
        request = {"kind": "validate", "path": task.path, "size": task.size, "sha256": task.sha256, "data": task.data,
                   "options": task.options}
        offset, begin = os.fstat(self.process.log.fileno()).st_size, time.monotonic()
        try:
            record = self.process.exchange(("timed", timeout, ("read", task.path, request)), begin + timeout)
        except queue.Empty:
            return self._died(task, begin, "", kill=True, timeout=timeout)
        except WorkerDied:
            return self._died(task, begin, "", kill=False, timeout=timeout, offset=offset)
        except BaseException:
            self._stop(kill=True)
            raise
        if record.get("status") == "out-of-memory" or os.fstat(self.process.log.fileno()).st_size > LOG_LIMIT:
            self._stop(kill=False)
        return dict(record)

    def _died(self, task: Task, begin: float, when: str, *, kill: bool, timeout: float, offset: int = 0) -> dict[str, Any]:
        """The record of a file whose process was killed (``kill``: past the time limit) or died."""
        process, occt = self.process, self.hello.get("occt")
        if process is None:  # it could not even be started
            return make_record(task.path, task.size, task.sha256, "crashed", message=f"{when}cannot start a validation process",
                               seconds=time.monotonic() - begin, occt=occt)
        if not kill:
            try:  # it may still be on its way out
                process.process.wait(timeout=GRACE)
            except subprocess.TimeoutExpired:
                pass
        tail = process.last_line(offset)
        process.log.seek(offset)
        said = process.log.read()[-65536:].decode(errors="replace")
        code = self._stop(kill=True)
        seconds = time.monotonic() - begin
        if kill:
            return make_record(task.path, task.size, task.sha256, "timed-out", message=f"{when}stopped after {timeout:g} s (--timeout)",
                               seconds=seconds, occt=occt)
        name = signal.Signals(-code).name if code is not None and code < 0 and -code in signal.Signals._value2member_map_ else None
        if task.data is not None:
            tail = _TEMPORARY.sub(task.path, tail)
        cap = f"under its address-space cap of {memory_text(self.memory)} (RLIMIT_AS, --memory)"
        if name == "SIGKILL" and not self.halted:
            status = "out-of-memory"
            message = f"{when}the reader process was killed by SIGKILL, not by polarcad (the kernel's out-of-memory killer?), {cap}"
        elif any(marker in said for marker in _OUT_OF_MEMORY):
            status, message = "out-of-memory", f"{when}the reader process ran out of memory {cap} ({tail})"
        elif name is not None:
            status, message = "crashed", f"{when}the reader process was killed by {name} ({tail})"
        else:
            status, message = "crashed", f"{when}the reader process exited with status {code} ({tail})"
        return make_record(task.path, task.size, task.sha256, status, message=message, signal=name, seconds=seconds, occt=occt)


class Pool:
    """``jobs`` validation processes at once, a thread supervising each; ``options`` give the memory cap.

    Examples
    --------
    >>> Pool(0, {})
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: jobs must be a whole number >= 1, got 0
    """

    def __init__(self, jobs: int, options: dict[str, Any]) -> None:
        if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
            raise InvalidParameterError(f"jobs must be a whole number >= 1, got {jobs!r}")
        self.jobs, self.memory = jobs, memory_option(options, jobs)
        self.processes = [ValidationProcess(self.memory) for _ in range(jobs)]

    def map_unordered(self, tasks: Iterable[Task]) -> Iterator[dict[str, Any]]:
        """The records of ``tasks`` as they finish (``tasks`` is consumed lazily, under a lock, by the threads).

        >>> from polarcad.tools.corpus.tasks import make_task
        >>> [record["status"] for record in Pool(2, {}).map_unordered([make_task("/no/such.step", {})])]
        ['unreadable']
        """
        source, lock, stop = iter(tasks), threading.Lock(), threading.Event()
        for process in self.processes:
            process.halted = False
        results: queue.SimpleQueue[tuple[str, Any]] = queue.SimpleQueue()

        def supervise(process: ValidationProcess) -> None:
            try:
                while not stop.is_set():
                    with lock:
                        task = next(source, None)
                    if task is None:
                        break
                    record = process.run(task)
                    if not stop.is_set():
                        results.put(("record", record))
            except BaseException as error:  # handed to the caller, raised there
                results.put(("error", error))
            finally:
                process.close()
                results.put(("done", None))

        threads = [threading.Thread(target=supervise, args=(process,), name=f"polarcad-corpus-{index}", daemon=True)
                   for index, process in enumerate(self.processes)]
        for thread in threads:
            thread.start()
        return self._collect(results, threads, stop)

    def _collect(self, results: queue.SimpleQueue[tuple[str, Any]], threads: list[threading.Thread], stop: threading.Event
                 ) -> Iterator[dict[str, Any]]:
        running = len(threads)
        try:
            while running:
                try:
                    kind, value = results.get(timeout=0.2)
                except queue.Empty:
                    continue
                if kind == "done":
                    running -= 1
                elif kind == "error":
                    raise value
                else:
                    yield value
        finally:
            if running:  # interrupted, an error, or the caller stopped early: kill what still runs
                stop.set()
                for process in self.processes:
                    process.kill()
            for thread in threads:
                thread.join(timeout=GRACE + 1.0)
