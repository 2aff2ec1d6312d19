"""Run every benchmark and print one table (``make bench``)."""

from __future__ import annotations

import sys

from benchmarks import bench_edges
from benchmarks.timing import machine, table


def main() -> int:
    rows = []
    for module in (bench_edges,):
        rows.extend(module.run())
    print(f"Machine: {machine()}\n")
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
