"""How polarcad's child processes are tied to their parent: they die with it, and stop after a time limit of their own.

The STEP reader's worker (:mod:`polarcad.occt.step.worker`) and bezierize's child
(:func:`polarcad.tools.workflows.bezierize_step`) run :func:`tied_command`: a
short prologue ties the new Python to this process before it imports anything
(Linux: ``prctl(PR_SET_PDEATHSIG, SIGKILL)``: the kernel kills it when the
parent dies, SIGKILL included; a parent already gone kills it at once), then
:func:`run_tied` adds a watcher thread (everywhere: it kills the child once it
has been adopted) and, asked, an alarm (SIGALRM ends the child 1 s past its
time limit, parent or not). The parent's side: :func:`spawn` starts children
from a thread that lives as long as the process (``PR_SET_PDEATHSIG`` follows
the thread that started the child).

>>> tied_command("polarcad.occt.rebuild", 10.0, ["in.step"])[1:3]
['-P', '-c']
"""

from __future__ import annotations

import os
import queue
import signal
import sys
import threading
import time
from collections.abc import Callable
from typing import Any

__all__ = ["PARENT_VARIABLE", "MARGIN", "tie_to_parent", "run_tied", "tied_command", "spawn"]

PARENT_VARIABLE = "POLARCAD_STEP_PARENT"
"""The environment variable naming the parent's process id in a child (:func:`tie_to_parent` reads it)."""

MARGIN = 1.0  # seconds a child's own time limit runs past the parent's: the parent stops it first when alive




def _die_with_parent_linux() -> bool:
    """Linux: ask the kernel to SIGKILL this process when its parent dies (``prctl(PR_SET_PDEATHSIG)``)."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        return bool(libc.prctl(1, int(signal.SIGKILL), 0, 0, 0) == 0)  # 1: PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - no libc prctl: the watcher thread alone
        return False


def _watch_parent(parent: int) -> None:
    """Kill this process as soon as its parent is gone (it is then adopted: getppid() changes)."""
    while os.getppid() == parent:
        time.sleep(0.1)
    os.kill(os.getpid(), signal.SIGKILL)


def tie_to_parent(parent: int | None = None, seconds: float | None = None) -> bool:
    """In a child process: die with the parent ``parent``, and (``seconds``) stop after a time limit of its own.

    ``parent`` defaults to the process id in :data:`PARENT_VARIABLE` (set by
    :func:`environment`); without one (a process started by hand) nothing is
    tied. On Linux the kernel kills the child when the parent dies
    (``prctl(PR_SET_PDEATHSIG, SIGKILL)``, the parent being the thread that
    started it: :func:`ask` starts workers from a thread that lives as long as the
    process); everywhere a watcher thread also kills it once it has been
    adopted (``os.getppid()`` changed), and a parent already gone kills it at
    once. ``seconds``: SIGALRM ends the process after that many seconds (plus
    a 1 s margin), parent or not. The answer says whether a parent was tied.

    Examples
    --------
    >>> import os
    >>> os.environ.get(PARENT_VARIABLE) is None and tie_to_parent() is False
    True
    """
    if parent is None:
        named = os.environ.pop(PARENT_VARIABLE, "")  # not inherited by this process's own children
        if not named.isdigit():
            return False
        parent = int(named)
    _die_with_parent_linux()
    if os.getppid() != parent:  # the parent died before the tie: nobody is waiting for this process
        os.kill(os.getpid(), signal.SIGKILL)
    threading.Thread(target=_watch_parent, args=(parent,), name="polarcad-parent-watch", daemon=True).start()
    if seconds is not None and hasattr(signal, "setitimer"):
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.setitimer(signal.ITIMER_REAL, float(seconds) + MARGIN)
    return True


def run_tied(module: str, seconds: float | None) -> None:
    """Run ``module`` as ``__main__`` (``python -m``), tied to the parent, with a time limit of ``seconds`` (None: none).

    What :func:`tied_command` starts; the module's own ``sys.exit`` ends the process.
    """
    import runpy

    tie_to_parent(seconds=seconds)
    runpy.run_module(module, run_name="__main__", alter_sys=True)


def tied_command(module: str, seconds: float | None, arguments: list[str]) -> list[str]:
    """The command that runs ``python -m module arguments`` tied to this process, stopping itself after ``seconds``.

    For children started with :func:`subprocess.run` and :func:`environment` (the bezierize child).

    >>> tied_command("polarcad.occt.rebuild", 10.0, ["in.step"])[1:3]
    ['-P', '-c']
    """
    limit = None if seconds is None else float(seconds)
    script = f"{_PROLOGUE}from polarcad.occt.step.ties import run_tied; run_tied({module!r}, {limit!r})"
    return [sys.executable, "-P", "-c", script, *arguments]


_PROLOGUE = (  # before polarcad (and numpy) is imported, which takes a while on a busy machine: tied at once
    "import os, signal, sys\n"
    "if sys.platform.startswith('linux'):\n"
    "    import ctypes\n"
    "    ctypes.CDLL(None).prctl(1, int(signal.SIGKILL), 0, 0, 0)\n"
    f"if os.environ.get({PARENT_VARIABLE!r}, '').isdigit() and os.getppid() != int(os.environ[{PARENT_VARIABLE!r}]):\n"
    "    os.kill(os.getpid(), signal.SIGKILL)\n"
)


class _Spawner:
    """A thread that lives as long as the process and starts the workers.

    On Linux a child tied with ``PR_SET_PDEATHSIG`` dies when the *thread* that
    started it ends: a worker started by a short-lived thread (a thread pool's)
    would die with that thread, in the middle of another thread's call.
    """

    def __init__(self) -> None:
        self.jobs: queue.SimpleQueue[tuple[Callable[[], Any], queue.SimpleQueue[tuple[bool, Any]]]] = queue.SimpleQueue()
        self.thread = threading.Thread(target=self._run, name="polarcad-step-spawner", daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while True:
            job, done = self.jobs.get()
            try:
                done.put((True, job()))
            except BaseException as error:  # handed to the caller, raised there
                done.put((False, error))

    def call(self, job: Callable[[], Any]) -> Any:
        done: queue.SimpleQueue[tuple[bool, Any]] = queue.SimpleQueue()
        self.jobs.put((job, done))
        ok, value = done.get()
        if not ok:
            raise value
        return value


_spawner: _Spawner | None = None


def spawn(job: Callable[[], Any]) -> Any:
    """``job()`` (which starts a child) in the main thread or the spawner thread: the child's parent thread lives on."""
    global _spawner
    if threading.current_thread() is threading.main_thread():
        return job()
    if _spawner is None or not _spawner.thread.is_alive():
        _spawner = _Spawner()
    return _spawner.call(job)


def _forget() -> None:
    """In a forked child: the spawner thread is the parent's."""
    global _spawner
    _spawner = None


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget)
