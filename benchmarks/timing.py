"""Timing helpers shared by the benchmarks: repeats, best and median, one table."""

from __future__ import annotations

import gc
import platform
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Timing:
    """Seconds of the best and the median of several repeats."""

    best: float
    median: float


@dataclass(frozen=True)
class Row:
    """One comparison: polarcad's timing and each peer's, on the same inputs."""

    operation: str
    size: str
    polarcad: Timing
    peers: dict[str, Timing] = field(default_factory=dict)
    target: str = ""


def best_and_median(function: Callable[[], object], repeats: int) -> Timing:
    """Run ``function`` ``repeats`` times (after one warm-up), garbage collection off while timing."""
    function()
    times = []
    for _ in range(repeats):
        gc.collect()
        gc.disable()
        try:
            start = time.perf_counter()
            function()
            times.append(time.perf_counter() - start)
        finally:
            gc.enable()
    return Timing(min(times), statistics.median(times))


def _seconds(value: float) -> str:
    if value >= 1:
        return f"{value:.3g} s"
    if value >= 1e-3:
        return f"{value * 1e3:.3g} ms"
    return f"{value * 1e6:.3g} us"


def machine() -> str:
    """CPU, Python, numpy and OCCT versions, for the table's heading."""
    import numpy

    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as info:
            cpu = next(line.split(":", 1)[1].strip() for line in info if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    parts = [cpu, f"Python {platform.python_version()}", f"numpy {numpy.__version__}"]
    try:
        from polarcad.occt import compat

        parts.append(compat.ocp_version())
    except ImportError:
        pass
    return ", ".join(parts)


def table(rows: list[Row]) -> str:
    """A Markdown table: operation, size, polarcad best/median, each peer, the ratio, the target."""
    lines = [
        "| operation | size | polarcad best (median) | peer | peer best (median) | peer / polarcad | target |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        ours = f"{_seconds(row.polarcad.best)} ({_seconds(row.polarcad.median)})"
        if not row.peers:
            lines.append(f"| {row.operation} | {row.size} | {ours} | — | — | — | {row.target} |")
        for name, timing in row.peers.items():
            ratio = timing.best / row.polarcad.best
            peer = f"{_seconds(timing.best)} ({_seconds(timing.median)})"
            lines.append(f"| {row.operation} | {row.size} | {ours} | {name} | {peer} | {ratio:.2f}x | {row.target} |")
    return "\n".join(lines)
