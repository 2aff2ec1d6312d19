"""One file's task of a corpus run, and how any process runs it: :func:`make_task`, :func:`run_task`.

A :class:`Task` names the file (its path, size and SHA-256), the run's options and,
when the file is not on the machine that runs it, its bytes. :func:`run_task`
is what a Dask worker calls (:mod:`polarcad.tools.corpus.cluster`): it runs the
task in this process's one isolated validation process
(:class:`~polarcad.tools.corpus.pool.ValidationProcess`, started when first
needed, reused, replaced after a crash, a time-out or running out of memory,
closed at exit) and returns the record; it never raises for a bad file. A task
without bytes whose path is not readable here, or whose bytes here differ
(another SHA-256), gives ``{"status": "need-bytes", "path": ...}``: the caller
sends it again with ``data`` (:meth:`Task.with_data`); with bytes, the worker
validates a private temporary copy and reports it under the task's path.

``options``: ``"timeout"`` (seconds per file, default
:data:`polarcad.occt.STEP_TIMEOUT`), ``"memory"`` (the address-space cap of a
validation process in bytes, or None for none; see :mod:`~polarcad.tools.corpus.pool`)
and those of :func:`~polarcad.tools.validate.validate_step`: ``"tolerance"``,
``"angle"``, ``"corner_angle"``, ``"deviation_limit"``, ``"strict"``,
``"select"``, ``"ignore"``.

>>> task = make_task("/no/such/file.step", {})
>>> task.size, task.sha256, run_task(task)["status"]
(0, '', 'unreadable')
"""

from __future__ import annotations

import atexit
import hashlib
import os
import threading
from pathlib import Path
from typing import Any, NamedTuple

from polarcad.tools.corpus.records import make_record

__all__ = ["Task", "make_task", "file_digest", "run_task", "close_task_process", "unreadable_record", "UNREADABLE_OPTION"]

UNREADABLE_OPTION = "unreadable"
"""The option :func:`make_task` sets to the error's message when the file cannot be read where the task was made."""

_CHUNK = 1 << 20


class Task(NamedTuple):
    """One file to validate: ``path`` (as the run names it), ``size``, ``sha256``, ``options``, ``data`` (bytes or None)."""

    path: str
    size: int
    sha256: str
    options: dict[str, Any]
    data: bytes | None = None

    def with_data(self) -> Task:
        """The task with the file's bytes (read here), for a process that cannot read the path.

        >>> make_task("/no/such/file.step", {}).with_data().data
        b''
        """
        try:
            data = Path(self.path).read_bytes()
        except OSError:
            data = b""
        return self._replace(data=data)


def file_digest(path: str | os.PathLike[str]) -> tuple[int, str]:
    """The size and hex SHA-256 of a file, read in chunks; OSError when it cannot be read.

    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     target = pathlib.Path(folder) / "a.step"
    ...     _ = target.write_bytes(b"abc")
    ...     file_digest(target)[0], file_digest(target)[1][:12]
    (3, 'ba7816bf8f01')
    """
    digest, size = hashlib.sha256(), 0
    with open(path, "rb") as stream:
        while chunk := stream.read(_CHUNK):
            digest.update(chunk)
            size += len(chunk)
    return size, digest.hexdigest()


def make_task(path: str | os.PathLike[str], options: dict[str, Any]) -> Task:
    """The task of one file: its path (``os.fspath``), size and SHA-256 read now, the options; no bytes.

    A file that cannot be read (missing, a folder, no permission) gives a task
    of size 0 and SHA-256 "" whose run records it "unreadable" with the reason.

    Examples
    --------
    >>> task = make_task("/no/such/file.step", {"timeout": 5.0})
    >>> task.options["unreadable"]
    'cannot read the STEP file /no/such/file.step: No such file or directory'
    """
    name = os.fspath(path)
    try:
        size, sha256 = file_digest(name)
    except OSError as error:
        reason = f"cannot read the STEP file {name}: {error.strerror or error}"
        return Task(name, 0, "", {**options, UNREADABLE_OPTION: reason}, None)
    return Task(name, size, sha256, dict(options), None)


def unreadable_record(task: Task) -> dict[str, Any]:
    """The record of a task whose file could not be read where it was made.

    >>> unreadable_record(make_task("/no/such.step", {}))["message"]
    'cannot read the STEP file /no/such.step: No such file or directory'
    """
    reason = task.options.get(UNREADABLE_OPTION) or f"cannot read the STEP file {task.path}"
    return make_record(task.path, task.size, task.sha256, "unreadable", message=reason)


_lock = threading.Lock()
_process: Any = None  # this process's ValidationProcess, made when first needed


def _readable_here(task: Task) -> bool:
    try:
        return file_digest(task.path) == (task.size, task.sha256)
    except OSError:
        return False


def run_task(task: Task) -> dict[str, Any]:
    """Run ``task`` in this process's isolated validation process: its record (or ``need-bytes``; never raises for a bad file).

    One validation process per calling process (a Dask worker's), under a
    lock; it is replaced when the memory option changes, and after a crash, a
    time-out or running out of memory.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
    ...     task = make_task(path, {"timeout": 60.0})
    ...     record = run_task(task)
    >>> record["status"], record["edges"], run_task(task)["status"]
    ('ok', 1, 'need-bytes')
    """
    global _process
    if not task.sha256:
        return unreadable_record(task)
    if task.data is None and not _readable_here(task):
        return {"status": "need-bytes", "path": task.path}
    from polarcad.tools.corpus.pool import ValidationProcess, memory_option

    memory = memory_option(task.options, jobs=1)
    with _lock:
        if _process is None or _process.memory != memory:
            if _process is not None:
                _process.close()
            _process = ValidationProcess(memory)
        return _process.run(task)


def close_task_process() -> None:
    """Stop this process's validation process (:func:`run_task` starts another when needed); also at exit.

    >>> close_task_process()
    """
    global _process
    with _lock:
        if _process is not None:
            _process.close()
        _process = None


atexit.register(close_task_process)
