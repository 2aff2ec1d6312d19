"""polarcad.tools.progress: progress on terminals only, after a delay, cleared when done."""

from __future__ import annotations

import io
import time

import pytest

from polarcad.tools import progress

pytest.importorskip("tqdm")


class Terminal(io.StringIO):
    """A stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


def test_a_slow_step_shows_its_description_and_time_then_clears_its_line() -> None:
    stream = Terminal()
    with progress.working("reading part.step (OCCT)", stream=stream, interval=0.05):
        time.sleep(progress.DELAY + 0.3)
    text = stream.getvalue()
    assert "reading part.step (OCCT): 00:00" in text
    assert text.endswith("\r" + " " * len("reading part.step (OCCT): 00:00") + "\r")


def test_a_fast_step_a_pipe_and_disabled_progress_draw_nothing() -> None:
    fast, pipe, disabled = Terminal(), io.StringIO(), Terminal()
    with progress.working("fast", stream=fast):
        pass
    with progress.working("piped", stream=pipe, interval=0.05):
        time.sleep(progress.DELAY + 0.2)
    with progress.working("off", enabled=False, stream=disabled, interval=0.05):
        time.sleep(progress.DELAY + 0.2)
    assert (fast.getvalue(), pipe.getvalue(), disabled.getvalue()) == ("", "", "")


def test_an_error_in_the_step_still_stops_the_refresh() -> None:
    stream = Terminal()
    with pytest.raises(RuntimeError, match="boom"), progress.working("failing", stream=stream, interval=0.05):
        time.sleep(progress.DELAY + 0.1)
        raise RuntimeError("boom")
    size = len(stream.getvalue())
    time.sleep(0.2)
    assert len(stream.getvalue()) == size  # nothing refreshes after the step ended


def test_the_bar_passes_the_items_through_and_draws_only_on_a_terminal() -> None:
    pipe, terminal = io.StringIO(), Terminal()
    assert list(progress.bar([1, 2, 3], "checking edges", "edge", stream=pipe)) == [1, 2, 3] and pipe.getvalue() == ""
    assert list(progress.bar(list(range(3)), "checking edges", "edge", stream=terminal)) == [0, 1, 2]
