"""Signals as exceptions for the ``polarcad`` command: every ``finally`` runs, every exit code says what happened.

While :func:`signals_as_exceptions` is active (the command line runs each sub-command inside it, in the main
thread):

=======  ===========================================================================================
SIGINT   raises ``KeyboardInterrupt`` (as Python does) and records it: an error that comes out of an
         interrupted import (pybind11 turns a ``KeyboardInterrupt`` during OCP's initialisation into
         ``ImportError('initialization failed')``, which polarcad reports as a missing OCP) is still
         reported as the interrupt it was (exit 130)
SIGTERM  raises :class:`Terminated` (a ``SystemExit`` with code 128 + 15 = 143)
SIGHUP   raises :class:`Terminated` (code 128 + 1 = 129)
=======  ===========================================================================================

so temporary files (:mod:`polarcad.occt.output`), temporary folders and child processes are cleaned up by the
code that made them, on its way out. A signal the process inherited as ignored (``nohup`` ignores SIGHUP, a
background job of a non-interactive shell SIGINT) stays ignored. The previous handlers are restored on exit.

>>> import os, signal
>>> with signals_as_exceptions() as caught:
...     try:
...         os.kill(os.getpid(), signal.SIGTERM)
...     except Terminated as ended:
...         print(ended.code, ended.name)
143 SIGTERM
>>> caught.signal_name
'SIGTERM'
"""

from __future__ import annotations

import contextlib
import signal
import threading
from collections.abc import Iterator
from types import FrameType

__all__ = ["Terminated", "Caught", "signals_as_exceptions", "interrupted_by"]


class Terminated(SystemExit):
    """SIGTERM or SIGHUP, raised where the program is so that every ``finally`` runs; ``code`` is 128 + the signal."""

    def __init__(self, number: int) -> None:
        super().__init__(128 + number)
        self.number = number
        self.name = signal.Signals(number).name


class Caught:
    """The signal caught while :func:`signals_as_exceptions` was active (``None`` before one)."""

    def __init__(self) -> None:
        self.number: int | None = None

    @property
    def signal_name(self) -> str | None:
        """The signal's name (``"SIGINT"``), or None."""
        return None if self.number is None else signal.Signals(self.number).name

    @property
    def exit_code(self) -> int | None:
        """128 + the signal's number (130 for SIGINT), or None."""
        return None if self.number is None else 128 + self.number


_HANDLED = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


@contextlib.contextmanager
def signals_as_exceptions() -> Iterator[Caught]:
    """SIGINT as ``KeyboardInterrupt``, SIGTERM and SIGHUP as :class:`Terminated`, each recorded (module docstring).

    Outside the main thread (where Python cannot set handlers) nothing changes.

    Yields
    ------
    Caught
        Which signal came, once one did.
    """
    caught = Caught()
    if threading.current_thread() is not threading.main_thread():
        yield caught
        return

    def handler(number: int, frame: FrameType | None) -> None:
        caught.number = number
        if number == signal.SIGINT:
            raise KeyboardInterrupt
        raise Terminated(number)

    previous = {}
    for number in _HANDLED:
        if signal.getsignal(number) is not signal.SIG_IGN:
            previous[number] = signal.signal(number, handler)
    try:
        yield caught
    finally:
        for number, old in previous.items():
            signal.signal(number, old)


def interrupted_by(error: BaseException) -> bool:
    """Whether ``error`` is, or came from, a ``KeyboardInterrupt`` (through its ``__cause__`` or ``__context__``).

    >>> try:
    ...     try:
    ...         raise KeyboardInterrupt
    ...     except KeyboardInterrupt as interrupt:
    ...         raise ImportError("initialization failed") from interrupt
    ... except ImportError as error:
    ...     interrupted_by(error), interrupted_by(ValueError())
    (True, False)
    """
    seen: set[int] = set()
    waiting: list[BaseException | None] = [error]
    while waiting:
        current = waiting.pop()
        if current is None or id(current) in seen:
            continue
        if isinstance(current, KeyboardInterrupt):
            return True
        seen.add(id(current))
        waiting += [current.__cause__, current.__context__]
    return False
