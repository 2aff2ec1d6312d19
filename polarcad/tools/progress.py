"""Progress on a terminal for every step of a command that can take more than a second.

Two shapes, both drawn on stderr only when it is a terminal and tqdm is
installed (a pipe, a log file or a test sees nothing), both appearing only
after a short delay (a fast step draws nothing):

* :func:`bar` wraps a loop with a known length (``checking edges 12/286``);
* :func:`working` wraps one blocking call of unknown length, such as OCCT's
  STEP reader in its child process, and shows its description and the time
  elapsed, refreshed from a background thread while the call runs.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from typing import IO, Any, TypeVar

__all__ = ["DELAY", "bar", "working"]

DELAY = 0.5
"""Seconds a step runs before its progress is drawn."""

_Item = TypeVar("_Item")


def _tqdm(stream: IO[str], enabled: bool) -> Any:
    """Tqdm's class when progress should be drawn on ``stream``, else None."""
    if not enabled or not stream.isatty():
        return None
    try:
        from tqdm import tqdm  # type: ignore[import-untyped]  # tqdm ships no type information
    except ImportError:  # progress is a courtesy: without tqdm, none
        return None
    return tqdm


def bar(items: Sequence[_Item], description: str, unit: str, enabled: bool = True, stream: IO[str] | None = None) -> Iterable[_Item]:
    """``items``, behind a progress bar when enabled and ``stream`` (default stderr) is a terminal.

    >>> list(bar([1, 2, 3], "checking edges", "edge"))  # not a terminal here: the items as they are
    [1, 2, 3]
    """
    stream = sys.stderr if stream is None else stream
    tqdm = _tqdm(stream, enabled)
    if tqdm is None:
        return items
    return tqdm(items, total=len(items), desc=description, unit=unit, delay=DELAY, leave=False, file=stream)


@contextmanager
def working(
    description: str, enabled: bool = True, stream: IO[str] | None = None, interval: float = 0.25, report: bool = False
) -> Iterator[None]:
    """Show ``description`` and the seconds elapsed while the body runs (terminals only).

    Parameters
    ----------
    description : str
        What is being done, e.g. ``"reading part.step (OCCT)"``.
    enabled : bool
        False: draw nothing.
    stream : file, optional
        Where to draw (default stderr); nothing is drawn unless it is a terminal.
    interval : float
        Seconds between refreshes of the elapsed time.
    report : bool
        When the body finished, write ``"<description>: <seconds> s"`` as a
        line on ``stream`` (terminal or not: what ``--verbose`` asks for).

    Examples
    --------
    >>> with working("reading part.step (OCCT)"):  # not a terminal here: nothing is drawn
    ...     pass
    """
    stream = sys.stderr if stream is None else stream
    start = time.monotonic()
    try:
        with _drawn(description, stream, _tqdm(stream, enabled), interval):
            yield
    finally:
        if report:
            stream.write(f"{description}: {time.monotonic() - start:.2f} s\n")


@contextmanager
def _drawn(description: str, stream: IO[str], tqdm: Any, interval: float) -> Iterator[None]:
    """The refreshed line of :func:`working` (nothing when ``tqdm`` is None)."""
    if tqdm is None:
        yield
        return
    indicator = tqdm(total=None, desc=description, bar_format="{desc}: {elapsed}", delay=DELAY, leave=False, file=stream)
    done = threading.Event()
    start = time.monotonic()
    shown = threading.Event()

    def refresh() -> None:
        while not done.wait(interval):
            if time.monotonic() - start >= DELAY:  # tqdm's own delay applies to updates, not to refresh()
                indicator.refresh()
                shown.set()

    thread = threading.Thread(target=refresh, name="polarcad-progress", daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
        if shown.is_set():  # tqdm clears only what it drew itself: clear the refreshed line
            indicator.display(msg="")
            stream.write("\r")
        indicator.close()
