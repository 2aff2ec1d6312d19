"""The STEP reader's worker: one Python process with OCP, kept across calls, replaced after a crash or a time-out.

:func:`polarcad.import_step` and the other readers of :mod:`polarcad.occt.step.read`
ask this module (:func:`ask`) to read a file. The first call starts the worker as
the reader always started its child -- ``python -P -m polarcad.occt.step.child``, a
fresh Python (never a fork: forking after OCP is imported is unsafe) with the
parent's ``sys.path`` as ``PYTHONPATH`` (:func:`environment`) -- and later calls
reuse it, so a call costs OCCT's reading, not a Python start and an OCP import
(about 1.5 s). The isolation is the same as with one process per call:

* a crash (a segfault in OCCT, an exit) during a call is a clear
  :class:`~polarcad.StepError` naming the file, the signal or exit status and
  the worker's last line on stderr; the dead worker is reaped and the next call
  starts a new one;
* each call has its own time limit, counted from when it holds the worker
  (it includes the worker's start when one must be started, not the wait for
  other threads' calls); past it the worker is killed and reaped, the error
  names the file, and the next call starts a new one;
* a worker that died between calls (killed from outside) is replaced without
  an error; so is one started for another ``sys.executable`` or environment
  (the worker must import what the parent does);
* one request at a time, under a lock: calls from several threads are served
  in turn, each with its own answer;
* the worker dies with its parent (SIGKILL, SIGTERM, SIGHUP of the parent: it
  is tied before it imports anything, :func:`tied_command`, :func:`tie_to_parent`)
  and has a time limit of its own: each request runs under an alarm 1 s past the
  parent's limit, so it stops even when no parent is left to stop it.

The protocol: length-prefixed pickles (:func:`write_message`,
:func:`read_message`: a 4-byte tag, an 8-byte big-endian length, the pickle) on
the worker's stdin (requests) and stdout (answers); the worker moves anything
else printed to its stdout onto stderr, which goes to a temporary file read
only to explain a crash. A request is ``("read", path, request)``; the answer
is a :class:`~polarcad.occt.step.records.ChildResult`. Two more kinds exist for
the tests that prove the isolation: ``("crash",)`` makes the worker kill itself
with SIGSEGV, ``("sleep", seconds)`` makes it sleep, then answer ``"slept"``.

The worker ends at the interpreter's exit (``atexit``: its stdin is closed, it
exits; one that does not within :data:`GRACE` seconds is killed, and reaped),
or when :func:`close_reader` is called; :func:`keep_reader` turns reuse off
(a new worker per call, closed after it, as before) or back on.

>>> close_reader()
>>> reader_pid() is None
True
"""

from __future__ import annotations

import atexit
import os
import pickle
import queue
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from polarcad.errors import StepError
from polarcad.occt.step.ties import MARGIN, PARENT_VARIABLE, run_tied, spawn, tie_to_parent, tied_command

__all__ = [
    "GRACE",
    "environment",
    "command",
    "ask",
    "reader_pid",
    "close_reader",
    "keep_reader",
    "write_message",
    "read_message",
    "serve",
    "PARENT_VARIABLE",
    "tie_to_parent",
    "run_tied",
    "tied_command",
    "WorkerProcess",
    "WorkerDied",
]

GRACE = 5.0
"""Seconds a worker asked to stop (its stdin closed) may take to exit before it is killed."""

_TAG = b"PCW1"
_HEADER = struct.Struct(">4sQ")
_LOG_LIMIT = 1 << 20  # a worker whose stderr file passed 1 MiB is replaced before the next call


# --------------------------------------------------------------------------------------------- the protocol


def write_message(stream: IO[bytes], message: object) -> None:
    """Write one length-prefixed pickle to ``stream`` and flush it.

    >>> import io
    >>> buffer = io.BytesIO()
    >>> write_message(buffer, ("read", "a.step", {}))
    >>> read_message(io.BytesIO(buffer.getvalue()))
    ('read', 'a.step', {})
    """
    payload = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(_HEADER.pack(_TAG, len(payload)) + payload)
    stream.flush()


def _exactly(stream: IO[bytes], size: int) -> bytes:
    data = stream.read(size)
    while data is not None and 0 < len(data) < size:
        more = stream.read(size - len(data))
        if not more:
            break
        data += more
    if not data or len(data) < size:
        raise EOFError(f"expected {size} bytes, the stream ended after {len(data or b'')}")
    return data


def read_message(stream: IO[bytes]) -> Any:
    """Read one message written by :func:`write_message`.

    Raises
    ------
    EOFError
        The stream ended (before or inside the message).
    StepError
        The bytes are not a message (another tag than polarcad's).

    Examples
    --------
    >>> import io
    >>> read_message(io.BytesIO(b"hello, world"))
    Traceback (most recent call last):
    ...
    polarcad.errors.StepError: expected a message of the STEP reader's worker (tag b'PCW1'), got b'hello, world'
    """
    head = _exactly(stream, _HEADER.size)
    tag, size = _HEADER.unpack(head)
    if tag != _TAG:
        raise StepError(f"expected a message of the STEP reader's worker (tag {_TAG!r}), got {head[:32]!r}")
    return pickle.loads(_exactly(stream, size))


# --------------------------------------------------------------------------------------------- the worker's side


def _timed(seconds: Any, message: Any, answer: Callable[[str, Any], Any]) -> Any:
    """The answer to ``message`` under the child's own time limit: SIGALRM ends the process past it (default action)."""
    limit = float(seconds) + MARGIN
    if not hasattr(signal, "setitimer"):  # pragma: no cover - not on Windows: the parent's limit alone
        return _handle(message, answer)
    signal.signal(signal.SIGALRM, signal.SIG_DFL)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        return _handle(message, answer)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)


def _handle(message: Any, answer: Callable[[str, Any], Any]) -> Any:
    kind = message[0] if isinstance(message, tuple) and message else None
    if kind == "timed":  # ("timed", seconds, request): the request under the child's own time limit
        return _timed(message[1], message[2], answer)
    if kind == "read":
        return answer(message[1], message[2])
    if kind == "crash":  # for the tests: a segfault during a request
        os.kill(os.getpid(), signal.SIGSEGV)
    if kind == "sleep":  # for the tests: a request that takes longer than its time limit
        time.sleep(float(message[1]))
        return "slept"
    return {"status": "error", "class": "StepError", "message": f"the STEP reader's worker got an unknown request {message!r}"}


def serve(answer: Callable[[str, Any], Any]) -> int:
    """The worker's loop: read requests from stdin, write answers to stdout, until stdin ends; 0 then.

    ``answer(path, request)`` makes the answer of a ``("read", path, request)``
    request (:func:`polarcad.occt.step.child.child_main` passes the function that
    reads with OCCT). Before the loop, the protocol's pipes get their own file
    descriptors, stdin becomes ``os.devnull`` and stdout a copy of stderr
    (nothing printed can break a message), and SIGINT is ignored (Ctrl-C stops
    the parent, which then kills the worker); :func:`command` has tied the
    process to its parent already (:func:`tie_to_parent`: it dies with it). A request wrapped as
    ``("timed", seconds, request)`` (how :func:`ask` sends every request) runs
    under the worker's own time limit, ``seconds`` + 1: past it SIGALRM ends
    the worker, even when no parent is left to stop it.

    Examples
    --------
    >>> import subprocess, sys
    >>> script = "import sys; from polarcad.occt.step.worker import serve; sys.exit(serve(lambda path, request: path))"
    >>> with subprocess.Popen([sys.executable, "-c", script], stdin=subprocess.PIPE, stdout=subprocess.PIPE) as process:
    ...     write_message(process.stdin, ("read", "a.step", {}))
    ...     process.stdin.close()
    ...     read_message(process.stdout), process.wait()
    ('a.step', 0)
    """
    if hasattr(signal, "SIGINT"):
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    requests = os.fdopen(os.dup(0), "rb")
    answers = os.fdopen(os.dup(1), "wb")
    empty = os.open(os.devnull, os.O_RDONLY)
    os.dup2(empty, 0)
    os.close(empty)
    sys.stdout.flush()
    os.dup2(2, 1)
    with requests, answers:
        while True:
            try:
                message = read_message(requests)
            except EOFError:
                return 0
            write_message(answers, _handle(message, answer))


# --------------------------------------------------------------------------------------------- the parent's side


def environment() -> dict[str, str]:
    """The environment of this process with its ``sys.path`` as ``PYTHONPATH``: the worker imports what the parent does.

    It also names this process in :data:`PARENT_VARIABLE`: the child ties itself to it (:func:`tie_to_parent`).

    >>> import os, sys
    >>> os.path.abspath(sys.path[-1]) in environment()["PYTHONPATH"].split(os.pathsep)
    True
    """
    try:
        here = os.getcwd()
    except OSError:  # a working folder removed or unreadable: relative entries cannot be resolved, and are left out
        here = None
    absolute = (entry if os.path.isabs(entry) else None if here is None else os.path.join(here, entry) for entry in sys.path)
    paths = dict.fromkeys(os.path.normpath(entry) for entry in absolute if entry)
    return {**os.environ, "PYTHONPATH": os.pathsep.join(paths), PARENT_VARIABLE: str(os.getpid())}


def command() -> list[str]:
    """The command that starts a worker: this Python, ``-P`` (no working folder on the path), the child module, tied.

    ``python -P -c ...`` runs :func:`run_tied` (``polarcad.occt.step.child`` as ``__main__``, as ``-m`` would):
    the worker ties itself to this process (:func:`tie_to_parent`) before it imports OCP.

    >>> command()[1:3], "run_tied('polarcad.occt.step.child', None)" in command()[3]
    (['-P', '-c'], True)
    """
    return tied_command("polarcad.occt.step.child", None, [])


class _Died(Exception):
    """The worker ended (or broke the protocol) before answering."""


class _Worker:
    """One worker process, a thread that reads its answers into a queue, and its stderr file."""

    def __init__(self, key: tuple[tuple[str, ...], tuple[tuple[str, str], ...]]) -> None:
        self.key, self.owner = key, os.getpid()
        self.log = tempfile.TemporaryFile(prefix="polarcad-step-worker-")
        try:
            self.process: subprocess.Popen[bytes] = spawn(
                lambda: subprocess.Popen(
                    list(key[0]), stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=self.log, env=dict(key[1])
                )
            )
        except OSError:
            self.log.close()
            raise
        self.answers: queue.SimpleQueue[tuple[bool, Any]] = queue.SimpleQueue()
        self.thread = threading.Thread(target=self._receive, name=f"polarcad-step-worker-{self.process.pid}", daemon=True)
        self.thread.start()

    def _receive(self) -> None:
        stream = self.process.stdout
        assert stream is not None  # Popen made the pipe
        while True:
            try:
                self.answers.put((True, read_message(stream)))
            except EOFError:
                self.answers.put((False, None))
                return
            except Exception as error:  # a broken message: the worker is no longer trusted
                self.answers.put((False, f"it broke the protocol: {error}"))
                return

    def usable(self, key: object) -> bool:
        return self.key == key and self.process.poll() is None and os.fstat(self.log.fileno()).st_size < _LOG_LIMIT

    def exchange(self, message: object, deadline: float) -> Any:
        """The worker's answer; _Died when it ended first, queue.Empty past the deadline."""
        assert self.process.stdin is not None  # Popen made the pipe
        try:
            write_message(self.process.stdin, message)
        except OSError:  # a broken pipe: the worker is gone; its exit status says how
            raise _Died(None) from None
        answered, value = self.answers.get(timeout=max(0.0, deadline - time.monotonic()))
        if not answered:
            raise _Died(value)
        return value

    def stop(self, kill: bool) -> int:
        """End the worker (ask, or kill at once), reap it, close its pipes and file; its exit status."""
        if kill:
            self.process.kill()
        try:
            if self.process.stdin is not None:
                self.process.stdin.close()
        except OSError:
            pass
        try:
            code = self.process.wait(timeout=GRACE)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = self.process.wait()
        self.thread.join(timeout=GRACE)
        if self.process.stdout is not None:
            self.process.stdout.close()
        self.log.close()
        return code

    def last_line(self, start: int) -> str:
        """The worker's last line on stderr since ``start`` (a byte offset of its stderr file)."""
        self.log.seek(start)
        lines = self.log.read().decode(errors="replace").strip().splitlines()
        return lines[-1][:300] if lines else "no message"


WorkerProcess = _Worker
"""One worker process (the class :func:`ask` keeps): ``WorkerProcess((command, sorted environment items))`` starts it
(from a thread that lives on, :func:`spawn`); ``exchange(message, deadline)`` answers, raises :class:`WorkerDied` when
it ended first and ``queue.Empty`` past the deadline; ``stop(kill)`` ends and reaps it; ``last_line(offset)`` is its last
stderr line since a byte offset of ``log``. :mod:`polarcad.tools.corpus.pool` runs its validation processes with it."""

WorkerDied = _Died
"""What :meth:`WorkerProcess.exchange` raises when the process ended (or broke the protocol) before answering."""

_lock = threading.Lock()
_worker: _Worker | None = None
_keep = True


def _forget() -> None:
    """In a forked child: the worker belongs to the parent; this process starts its own when it needs one."""
    global _lock, _worker
    _lock, _worker = threading.Lock(), None


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget)


def _discard(kill: bool) -> int | None:
    global _worker
    worker, _worker = _worker, None
    return None if worker is None else worker.stop(kill)


_VOLATILE = frozenset({"PYTEST_CURRENT_TEST"})
"""Variables that change while the reader's answers do not (pytest renames the running test in it every test):
left out of the key, so one worker serves them all."""


def _ready(path: Path) -> _Worker:
    """The running worker, or a new one (a dead one, or one for another Python or environment, is replaced)."""
    global _worker
    variables = environment()
    key = (tuple(command()), tuple(sorted((name, value) for name, value in variables.items() if name not in _VOLATILE)))
    if _worker is not None and not _worker.usable(key):
        _discard(kill=False)
    if _worker is None:
        if not sys.executable:
            raise StepError(f"cannot read {path}: no Python executable to run OCCT's reader in (sys.executable is empty)")
        try:
            _worker = _Worker(key)
        except OSError as error:
            raise StepError(f"cannot read {path}: cannot start OCCT's reader ({sys.executable}): {error}") from None
    return _worker


def ask(path: Path, message: object, timeout: float) -> Any:
    """The worker's answer to ``message``, within ``timeout`` seconds; a clear StepError naming ``path`` otherwise.

    ``message`` is a request of the protocol (see the module docstring); ``timeout``
    a positive number of seconds (checked by the caller).

    Raises
    ------
    StepError
        The worker crashed (the signal or exit status, its last line on stderr)
        or took longer than ``timeout``; either way it is gone, and reaped.

    Examples
    --------
    >>> from pathlib import Path
    >>> ask(Path("nap.step"), ("sleep", 0.0), 60.0)
    'slept'
    >>> try:
    ...     ask(Path("nap.step"), ("sleep", 60.0), 0.01)
    ... except StepError as error:
    ...     print(str(error).split(":")[0])
    reading nap.step took longer than 0.01 s
    """
    timeout = min(float(timeout), threading.TIMEOUT_MAX / 2)
    with _lock:
        deadline = time.monotonic() + timeout
        worker = _ready(path)
        start = os.fstat(worker.log.fileno()).st_size
        try:
            return worker.exchange(("timed", timeout, message), deadline)
        except queue.Empty:
            _discard(kill=True)
            raise StepError(
                f"reading {path} took longer than {timeout:g} s: OCCT's STEP reader was stopped "
                "(a malformed file, or a larger one than the time limit allows: raise timeout)"
            ) from None
        except _Died as died:
            broke = died.args[0] is not None  # it wrote something else than a message: kill it now
            try:  # else it may still be on its way out: give it a moment (within the time limit) to end, then kill it
                worker.process.wait(timeout=0.0 if broke else min(GRACE, max(0.0, deadline - time.monotonic())))
            except subprocess.TimeoutExpired:
                pass
            line = died.args[0] if broke else worker.last_line(start)
            code = _discard(kill=worker.process.poll() is None)
            how = f"signal {-code}" if code is not None and code < 0 else f"exit status {code}"
            raise StepError(f"OCCT's STEP reader crashed on {path} ({how}): {line}") from None
        except BaseException:  # interrupted (KeyboardInterrupt, ...): the worker's state is unknown
            _discard(kill=True)
            raise
        finally:
            if not _keep:
                _discard(kill=False)


def reader_pid() -> int | None:
    """The process id of the running worker, or None when none runs.

    >>> close_reader()
    >>> print(reader_pid())
    None
    """
    with _lock:
        if _worker is None or _worker.process.poll() is not None:
            return None
        return _worker.process.pid


def close_reader() -> None:
    """Stop the worker now (it is asked to exit, killed after :data:`GRACE` seconds, and reaped); the next read starts one.

    Called at the interpreter's exit too (``atexit``).

    >>> close_reader()
    >>> print(reader_pid())
    None
    """
    with _lock:
        _discard(kill=False)


def keep_reader(keep: bool) -> bool:
    """Keep the worker across calls (True, the default) or close it after each call (False); the previous setting.

    >>> keep_reader(False)
    True
    >>> keep_reader(True)
    False
    """
    global _keep
    with _lock:
        previous, _keep = _keep, bool(keep)
        if not _keep:
            _discard(kill=False)
    return previous


atexit.register(close_reader)
