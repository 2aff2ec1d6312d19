"""Run every benchmark and print one table (``make bench``).

Each module's ``run()`` returns table rows (polarcad and its peers on the
same inputs, in the same run, best and median of several repeats, fixed
seeds). ``python -m benchmarks.run`` from the repository root; about a minute
or two per environment.

The BLAS kernel matters for the numbers: if OPENBLAS_CORETYPE or
OPENBLAS_L2_SIZE are set, the machine line shows them. To benchmark numpy as
it runs by default, unset them in the command that runs the suite, e.g.
``env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python -m benchmarks.run``.
"""

from __future__ import annotations

import sys
import time

from benchmarks import bench_bspline, bench_edges, bench_evaluate, bench_exact, bench_segments
from benchmarks.timing import machine, table

MODULES = (
    bench_segments,
    bench_evaluate,
    bench_exact,
    bench_edges,
    bench_bspline,
)


def main() -> int:
    started = time.perf_counter()
    rows = []
    for module in MODULES:
        rows.extend(module.run())
    notes = [bench_segments.accuracy()]
    print(f"Machine: {machine()}\n")
    print(table(rows))
    print()
    for note in notes:
        print(f"- {note}")
    print(f"\n(whole run: {time.perf_counter() - started:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
