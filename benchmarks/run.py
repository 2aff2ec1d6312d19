"""Run every benchmark and print one table (``make bench``); ``--check`` fails on a missed target.

Each module's ``run()`` returns table rows (polarcad and its peers on the
same inputs, in the same run, best and median of several repeats, fixed
seeds). ``python -m benchmarks.run`` from the repository root; about a minute
or two per environment.

``make bench-check`` runs it in both stacks with ``--check`` (exit 1 when a row
with a target misses it, or the accuracy bound is exceeded; the missed rows are
listed), ``--results benchmarks/RESULTS.md`` (the build123d run writes the file,
the CadQuery run appends its section) and ``--readme README.md`` (the README's
speed table, between its ``bench:start`` / ``bench:end`` markers, from the same
run as RESULTS.md).

The BLAS kernel matters for the numbers: if OPENBLAS_CORETYPE or
OPENBLAS_L2_SIZE are set, the machine line shows them. To benchmark numpy as
it runs by default, unset them in the command that runs the suite, e.g.
``env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE python -m benchmarks.run``.
"""

from __future__ import annotations

import argparse
import datetime
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from benchmarks import (
    bench_bspline,
    bench_corpus,
    bench_differential,
    bench_edges,
    bench_elevate,
    bench_evaluate,
    bench_exact,
    bench_import,
    bench_intersect,
    bench_length,
    bench_locate,
    bench_reduce,
    bench_segments,
    bench_step_sizes,
    bench_surface,
)
from benchmarks.timing import Row, machine, missed, table

MODULES = (
    bench_segments,
    bench_evaluate,
    bench_exact,
    bench_edges,
    bench_bspline,
    bench_elevate,
    bench_import,
    bench_differential,
    bench_length,
    bench_locate,
    bench_intersect,
    bench_reduce,
    bench_corpus,
    bench_surface,
)

RESULTS_HEADER = """# Benchmark results

Written by `make bench-check` on {date} (the machine is in each table's first line): one run per
stack, `python -m benchmarks.run --check` from the repository root. Each row's polarcad and peer
timings come from the same run; best and median of several repeats, fixed seeds; on a shared
2-core machine absolute times are noisy by up to about 1.5x between runs.

How to read a row: "peer / polarcad" is the peer's best time over polarcad's best time (above 1:
polarcad is faster); "met" compares it with the target ("NO" rows make `make bench-check` fail;
"—" rows are reported, not targeted). Peers named "timed on M, scaled" were timed on the first M
items only and scaled per item to the row's size (OCCT from Python and geomdl are too slow to
time on all of them). The memory floor is one `np.copyto` of an output-sized float64 array. The
accuracy line is the worst error over 12 degree-25 pieces, in units of eps S_i, against the exact
Fraction pieces (the documented bound is 4 d = 100).
"""

README_START, README_END = "<!-- bench:start -->", "<!-- bench:end -->"


def _stack_name() -> str:
    from polarcad.occt import compat

    version = compat.ocp_version()
    return "build123d stack (OCCT 8.0)" if "novtk" in version or " 8." in version else "CadQuery stack (OCCT 7.9)"


def _section(rows: list[Row], notes: list[str], seconds: float) -> str:
    body = "\n".join([f"Machine: {machine()}", "", table(rows), "", *(f"- {note}" for note in notes)])
    return f"## {_stack_name()}\n\n```\n{body}\n\n(whole run: {seconds:.0f} s)\n```\n"


def _write_results(path: Path, section: str, append: bool) -> None:
    if append and path.exists():
        path.write_text(path.read_text().rstrip("\n") + "\n\n" + section)
    else:
        path.write_text(RESULTS_HEADER.format(date=datetime.date.today().isoformat()) + "\n" + section)


def _write_readme(path: Path, rows: list[Row], notes: list[str]) -> None:
    text = path.read_text()
    start, end = text.find(README_START), text.find(README_END)
    if start < 0 or end < start:
        raise SystemExit(f"{path} has no {README_START} ... {README_END} block for the speed table")
    block = "\n".join([README_START, f"Machine: {machine()}", "", table(rows), "", *(f"- {note}" for note in notes), ""])
    path.write_text(text[:start] + block + text[end:])


def _arguments(argv: Sequence[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.run", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 when a row misses its target")
    parser.add_argument("--results", type=Path, metavar="FILE", help="write this run's section to FILE (Markdown)")
    parser.add_argument("--append", action="store_true", help="with --results: append instead of starting the file anew")
    parser.add_argument("--readme", type=Path, metavar="FILE", help="rewrite the speed table between the bench markers of FILE")
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    arguments = _arguments(argv)
    started = time.perf_counter()
    rows = []
    for module in MODULES:
        rows.extend(module.run())
    accuracy, accurate = bench_segments.accuracy()
    surface_accuracy, surface_accurate = bench_surface.accuracy()  # the patch rows' figures, computed once per process
    notes = [accuracy, surface_accuracy]
    sizes = bench_step_sizes.sizes_table()  # empty without the shared corpus
    if sizes:
        notes.append("STEP file sizes on the shared corpus (bytes; the same transfer, four REAL formats):\n\n" + sizes)
    throughput = bench_corpus.throughput_table()  # the corpus rows' measurements; empty without the shared corpus
    if throughput:
        notes.append(
            "Corpus validation on the shared corpus (wall clock, process starts included; steady state = the files' "
            "own seconds in their workers / the processes at once):\n\n" + throughput
        )
    seconds = time.perf_counter() - started
    print(f"Machine: {machine()}\n")
    print(table(rows))
    print()
    for note in notes:
        print(f"- {note}")
    print(f"\n(whole run: {seconds:.0f} s)")
    if arguments.results is not None:
        _write_results(arguments.results, _section(rows, notes, seconds), arguments.append)
    if arguments.readme is not None:
        _write_readme(arguments.readme, rows, notes)
    failures = missed(rows) + ([] if accurate else ["segments accuracy: polarcad exceeded its documented bound"])
    failures += [] if surface_accurate else ["surface patch accuracy: polarcad exceeded its documented bound"]
    if arguments.check and failures:
        print("\nmissed targets:\n" + "\n".join(f"  {line}" for line in failures), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
