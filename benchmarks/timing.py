"""Timing helpers shared by the benchmarks: repeats, best and median, one table."""

from __future__ import annotations

import gc
import os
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
    """One comparison: polarcad's timing and each peer's, on the same inputs.

    ``target`` is the text shown for every peer, ``targets`` overrides it per
    peer; ``minimum`` maps a peer to the least ``peer / polarcad`` ratio (of the
    best times) that meets its target, and the table says whether it was met.
    """

    operation: str
    size: str
    polarcad: Timing
    peers: dict[str, Timing] = field(default_factory=dict)
    target: str = ""
    targets: dict[str, str] = field(default_factory=dict)
    minimum: dict[str, float] = field(default_factory=dict)


def scaled(timing: Timing, factor: float) -> Timing:
    """A timing measured on fewer items, scaled per item to the full size."""
    return Timing(timing.best * factor, timing.median * factor)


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


def interleaved(functions: dict[str, Callable[[], object]], repeats: int) -> dict[str, Timing]:
    """Best and median of ``repeats`` calls of each function, one call of each in turn (after one warm-up each).

    The machine is shared: interleaving makes a change of load hit polarcad
    and its peer alike.
    """
    times: dict[str, list[float]] = {name: [] for name in functions}
    for function in functions.values():
        function()
    for _ in range(repeats):
        for name, function in functions.items():
            gc.collect()
            gc.disable()
            try:
                start = time.perf_counter()
                function()
                times[name].append(time.perf_counter() - start)
            finally:
                gc.enable()
    return {name: Timing(min(values), statistics.median(values)) for name, values in times.items()}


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
    parts = [cpu, f"{os.cpu_count()} cores", f"Python {platform.python_version()}", f"numpy {numpy.__version__}"]
    parts.append(blas())
    try:
        from polarcad.occt import compat

        parts.append(compat.ocp_version())
    except ImportError:
        pass
    for name in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"):
        if name in os.environ:
            parts.append(f"{name}={os.environ[name]}")
    return ", ".join(parts)


def blas() -> str:
    """The BLAS numpy runs and the kernel it picked (threadpoolctl if installed, else OpenBLAS itself)."""
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return _openblas_by_ctypes()
    for library in threadpool_info():
        if library.get("user_api") == "blas":
            return (
                f"{library.get('internal_api')} {library.get('version')} "
                f"({library.get('architecture')} kernel, {library.get('num_threads')} threads)"
            )
    return "BLAS unknown"


def _openblas_by_ctypes() -> str:
    """Ask numpy's bundled OpenBLAS for its version and kernel, as threadpoolctl does."""
    import ctypes
    import glob

    import numpy

    folder = os.path.dirname(numpy.__file__)
    candidates = glob.glob(os.path.join(folder, os.pardir, "numpy.libs", "*openblas*.so*"))
    candidates += glob.glob(os.path.join(folder, ".libs", "*openblas*.so*"))
    for path in candidates:
        try:
            library = ctypes.CDLL(path)  # already loaded by numpy: the same handle
        except OSError:
            continue
        found = {}
        for key, names in (
            ("config", ("scipy_openblas_get_config64_", "openblas_get_config64_", "openblas_get_config")),
            ("core", ("scipy_openblas_get_corename64_", "openblas_get_corename64_", "openblas_get_corename")),
            ("threads", ("scipy_openblas_get_num_threads64_", "openblas_get_num_threads64_", "openblas_get_num_threads")),
        ):
            for name in names:
                function = getattr(library, name, None)
                if function is not None:
                    function.restype = ctypes.c_char_p if key != "threads" else ctypes.c_int
                    value = function()
                    found[key] = value.decode() if isinstance(value, bytes) else value
                    break
        if found:
            version = str(found.get("config", "OpenBLAS")).split(" ")[:2]
            return f"{' '.join(version)} ({found.get('core', '?')} kernel, {found.get('threads', '?')} threads)"
    return "BLAS unknown (no threadpoolctl, no OpenBLAS found)"


def table(rows: list[Row]) -> str:
    """A Markdown table: operation, size, polarcad best/median, each peer, the ratio, the target, met or not.

    The ratio is peer best / polarcad best: above 1 polarcad is faster.
    """
    lines = [
        "| operation | size | polarcad best (median) | peer | peer best (median) | peer / polarcad | target | met |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        ours = f"{_seconds(row.polarcad.best)} ({_seconds(row.polarcad.median)})"
        if not row.peers:
            lines.append(f"| {row.operation} | {row.size} | {ours} | — | — | — | {row.target} | — |")
        for name, timing in row.peers.items():
            ratio = timing.best / row.polarcad.best
            peer = f"{_seconds(timing.best)} ({_seconds(timing.median)})"
            target = row.targets.get(name, row.target)
            met = "—" if name not in row.minimum else ("yes" if ratio >= row.minimum[name] else "NO")
            lines.append(
                f"| {row.operation} | {row.size} | {ours} | {name} | {peer} | {_ratio(ratio)} | {target} | {met} |"
            )
    return "\n".join(lines)


def missed(rows: list[Row]) -> list[str]:
    """One line per (row, peer) whose ratio is below the row's minimum for that peer: the missed targets."""
    lines = []
    for row in rows:
        for name, least in row.minimum.items():
            if name not in row.peers:  # a peer absent from this environment: nothing to compare
                continue
            ratio = row.peers[name].best / row.polarcad.best
            if ratio < least:
                target = row.targets.get(name, row.target)
                lines.append(f"{row.operation} ({row.size}) against {name}: {_ratio(ratio)}, target {target}")
    return lines


def _ratio(value: float) -> str:
    return f"{value:.2f}x" if value < 100 else f"{value:.0f}x"
