"""The round-trip certificate: a STEP file read back is the shape that was written, or what differs.

:func:`verify_step` reads a file in the STEP reader's isolated process
(:mod:`polarcad.occt.step.worker`), takes its fingerprint there
(:mod:`polarcad.occt.step.fingerprint`), and compares it with the fingerprint of
its rewrite (polarcad's writer, in the unit the file was read in, re-read in a
fresh read call) or of a second file; ``export_step(..., verify=True)``
compares the in-memory shape with the file just written (:func:`verify_shape`).
The :class:`Certificate` says what matched and what did not, with the numbers:

* topology: the counts of solids, shells, faces, wires, edges and vertices,
  the adjacency multisets and the Weisfeiler-Lehman signature, all equal;
* properties (per solid, else shell, else face set, else edge set): volume,
  area and length within :data:`RELATIVE_TOLERANCE` of the value, centroid
  within :data:`RELATIVE_TOLERANCE` of the bounding box's diagonal. Measured
  (OCP 7.9 and 8.0): polarcad's own exports read back with the very same
  numbers (0.0; 1.4e-16 for a pipe sweep, a cap's x direction read 1 ulp
  off); the 13 corpus files that certify differ by at most 5.9e-13
  (faces summed in another order); the real changes seen start at 1.6e-8
  (p-curves OCCT's reader rebuilt: 1.6e-8 to 2.1e-3; a torus written as a
  surface of revolution: 4.7e-7). 1e-9 sits three orders of magnitude above
  the round-off and one below the smallest real change;
* geometry: every edge's curve and face's surface, first pair by pair in the
  same order, then as multisets of exact keys (every float's bit pattern);
  those left are compared with their partner in order, the largest
  difference in ulps of the quantity's scale (its largest magnitude) and
  which quantity. Where polarcad wrote the file (its header says so),
  B-spline data must be bit for bit and analytic parameters within
  :data:`ANALYTIC_ULPS` (OCCT renormalizes directions and rebuilds axes on
  reading); for a file by another writer the geometry is reported, not held.
  Edge ranges and p-curves (the edges' curves on their faces) are reported,
  not held: OCCT's reader rebuilds those it finds off their 3D curve (measured
  on the corpus: then the faces' areas move, and the properties say so).

>>> import tempfile, pathlib, polarcad
>>> curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0 / 3.0, 0.1], [2.0, 0.0, 0.0]], [1.0, 0.7, 1.0])
>>> with tempfile.TemporaryDirectory() as folder:
...     certificate = verify_step(polarcad.export_step(curve, pathlib.Path(folder) / "a.step"))
>>> certificate.ok, certificate.geometry["curves"]["bit_for_bit"], certificate.geometry["curves"]["compared"]
(True, 1, 1)
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from polarcad.errors import StepError, VerificationError
from polarcad.occt import STEP_TIMEOUT
from polarcad.occt.step import worker
from polarcad.occt.step.checks import _check_step_file, _check_timeout
from polarcad.occt.step.records import LENGTH_UNITS, ChildResult, Request, StepRecords

__all__ = [
    "RELATIVE_TOLERANCE", "ANALYTIC_ULPS", "Certificate", "verify_step", "verify_shape",
    "compare", "refusal", "ulps", "written_by_polarcad",
]

RELATIVE_TOLERANCE = 1e-9
"""Volume, area and length: relative to the value; centroid: relative to the bounding box's diagonal."""

ANALYTIC_ULPS = 4.0
"""The largest difference allowed in an analytic curve's or surface's parameters, in ulps of the quantity's scale.

Measured on the corpus's rewrites (OCP 7.9 and 8.0): at most 2 ulps (a line's direction; planes' and
cylinders' x directions 1 ulp), plus signed zeros (0.0 read for -0.0, 0 ulps): OCCT normalizes every
direction it reads. Twice the measured bound.
"""

_FIELDS = ("volume", "area", "length")


@dataclass(frozen=True)
class Certificate:
    """What matched and what did not between a shape and the shape read back (see the module docstring).

    ``topology``, ``properties`` and ``geometry`` are plain dicts (``ok`` and the numbers); ``to_dict``
    is JSON-able, ``to_text`` a few lines for the terminal.
    """

    source: str
    written: str
    ok: bool
    topology: dict[str, Any]
    properties: dict[str, Any]
    geometry: dict[str, Any]
    unit: str
    exact: bool
    """The written file names polarcad's writer: B-spline data is held bit for bit."""

    def to_dict(self) -> dict[str, Any]:
        """The certificate as a JSON-able dict.

        >>> sorted(compare(_EMPTY, _EMPTY, "a", "b", exact=True).to_dict())[:3]
        ['exact', 'geometry', 'ok']
        """
        return asdict(self)

    def to_text(self) -> str:
        """The certificate as a few plain lines.

        >>> print(compare(_EMPTY, _EMPTY, "a", "b", exact=True).to_text().splitlines()[0])
        certified: b reads back as a (unit mm, polarcad's writer: B-splines bit for bit)
        """
        writer = "polarcad's writer: B-splines bit for bit" if self.exact else "another writer: geometry reported, not held"
        lines = [f"{'certified' if self.ok else 'NOT certified'}: {self.written} reads back as {self.source} (unit {self.unit}, {writer})"]
        counts = ", ".join(f"{count} {name}" for name, count in self.topology["counts"].items())
        lines.append(f"  topology {'equal' if self.topology['ok'] else 'DIFFERS'}: {counts}")
        lines += [f"    {line}" for line in self.topology["differences"]]
        largest = ", ".join(f"{name} {value:.3g}" for name, value in self.properties["largest"].items())
        lines.append(f"  properties {'within' if self.properties['ok'] else 'OUTSIDE'} {RELATIVE_TOLERANCE:g} "
                     f"({self.properties['compared']} {self.properties['kind'] or 'items'}; largest relative: {largest or 'none'})")
        lines += [f"    {line}" for line in self.properties["differences"]]
        for name in ("curves", "surfaces", "pcurves"):
            part = self.geometry[name]
            line = f"  {name}: {part['bit_for_bit']} of {part['compared']} bit for bit ({part['in_order']} in order)"
            if part["differ"]:
                line += f", {part['differ']} differ (largest {part['largest_ulps']:.3g} ulps, {part['quantity']} of {part['where']})"
            lines.append(line)
        ranges = self.geometry["ranges"]
        lines.append(f"  edge ranges: {ranges['equal']} of {ranges['compared']} equal (largest {ranges['largest_ulps']:.3g} ulps)")
        return "\n".join(lines)


_EMPTY: dict[str, Any] = {
    "counts": {"solids": 0, "shells": 0, "faces": 0, "wires": 0, "edges": 0, "vertices": 0},
    "adjacency": {},
    "properties": [],
    "scale": 0.0,
    "curves": [],
    "surfaces": [],
    "pcurves": [],
}


# --------------------------------------------------------------------------------------------- topology and properties


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 120 else text[:117] + "..."


def _topology(first: dict[str, Any], second: dict[str, Any]) -> dict[str, Any]:
    differences = [
        f"{name}: {count} in the source, {second['counts'].get(name)} read back"
        for name, count in first["counts"].items()
        if second["counts"].get(name) != count
    ]
    for name, value in first["adjacency"].items():
        if second["adjacency"].get(name) != value:
            differences.append(f"{name} differs: {_short(value)} in the source, {_short(second['adjacency'].get(name))} read back")
    return {"ok": not differences, "counts": first["counts"], "differences": differences}


def _relative(a: float, b: float, scale: float) -> float:
    if a == b:
        return 0.0
    return abs(a - b) / scale if scale > 0 else math.inf


def _total(entries: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """One entry for all: the sums, and the centroid weighted by volume (else area, else length)."""
    if not entries:
        return []
    weight = next(name for name in _FIELDS if name in entries[0])
    total: dict[str, Any] = {"kind": "total", **{name: sum(entry[name] for entry in entries) for name in _FIELDS if name in entries[0]}}
    mass = total[weight] or 1.0
    total["centroid"] = [sum(entry[weight] * entry["centroid"][axis] for entry in entries) / mass for axis in range(3)]
    return [total]


def _properties(first: dict[str, Any], second: dict[str, Any], ratio: float) -> dict[str, Any]:
    """Pairwise in order (or the totals when the entries differ in kind or number): the largest relative differences."""
    ours, theirs = first["properties"], second["properties"]
    differences = []
    if [entry["kind"] for entry in ours] != [entry["kind"] for entry in theirs]:
        differences.append(f"{len(ours)} {ours[0]['kind'] if ours else 'no'} entries in the source, "
                           f"{len(theirs)} {theirs[0]['kind'] if theirs else 'no'} read back: their totals compared")
        ours, theirs = _total(ours), _total(theirs)
    largest: dict[str, float] = {}
    outside = 0
    powers = {"volume": 3, "area": 2, "length": 1}
    for index, (mine, other) in enumerate(zip(ours, theirs, strict=False)):
        for name in (*_FIELDS, "centroid"):
            if name not in mine or name not in other:
                continue
            if name == "centroid":
                gap = math.dist(mine[name], [value * ratio for value in other[name]])
                relative = _relative(0.0, gap, first["scale"])
            else:
                relative = _relative(mine[name], other[name] * ratio ** powers[name], abs(mine[name]))
            largest[name] = max(largest.get(name, 0.0), relative)
            if not relative <= RELATIVE_TOLERANCE:
                outside += 1
                differences.append(f"{mine['kind']} {index}: {name} {mine[name]!r} in the source, {other[name]!r} read back "
                                   f"(relative difference {relative:.3g}, tolerance {RELATIVE_TOLERANCE:g})")
    kind = ours[0]["kind"] if ours else None
    ok, compared = outside == 0 and len(ours) == len(theirs), min(len(ours), len(theirs))
    return {"ok": ok, "kind": kind, "compared": compared, "largest": largest, "differences": differences}


# --------------------------------------------------------------------------------------------- geometry


def _key(entry: dict[str, Any] | None) -> str:
    """The exact key: every float by its shortest repr (one per bit pattern), the edge range left out."""
    if entry is None:
        return "None"
    return repr((entry["kind"], entry["ints"], entry["quantities"], _key(entry.get("basis")) if "basis" in entry else None))


def _flat(entry: dict[str, Any], prefix: str = "") -> list[tuple[str, list[float], bool]]:
    named = [(f"{prefix}{name}", values, length) for name, values, length in entry["quantities"]]
    return named + (_flat(entry["basis"], f"{prefix}basis.") if "basis" in entry else [])


def _structure(entry: dict[str, Any] | None) -> Any:
    if entry is None:
        return None
    return (entry["kind"], entry["ints"], [(name, len(values)) for name, values, _ in _flat(entry)])


def ulps(first: list[float], second: list[float]) -> float:
    """The largest difference of two equally long lists, in ulps of their scale (their largest magnitude).

    >>> ulps([1.0, 0.0], [1.0, 2.0 ** -52])
    1.0
    """
    scale = max((abs(value) for value in (*first, *second)), default=0.0)
    gaps = [abs(a - b) for a, b in zip(first, second, strict=True) if a != b]
    return max(gaps, default=0.0) / math.ulp(scale)


def _is_spline(entry: dict[str, Any] | None) -> bool:
    return entry is not None and (entry["kind"] == "bspline" or _is_spline(entry.get("basis")))


def _worst(mine: dict[str, Any] | None, other: dict[str, Any] | None) -> tuple[float, str]:
    """(ulps, which quantity) of one entry and another of the same structure: the largest difference.

    Equal numbers with different bit patterns (0.0 and -0.0) are 0 ulps, named ``sign of zero in ...``.
    """
    if mine is None or other is None:
        return 0.0, "no curve"
    found = (-1.0, "")
    for (name, values, _), (_, others, _) in zip(_flat(mine), _flat(other), strict=True):
        gap = ulps(values, others)
        if gap == 0.0 and repr(values) != repr(others):
            name = f"sign of zero in {name}"
        elif gap == 0.0:
            continue
        if gap > found[0]:
            found = (gap, name)
    return max(found[0], 0.0), found[1]


_CANDIDATES = 64
"""How many unmatched entries of the same structure an unmatched one is compared with, to find its nearest."""


def _pairs(first: list[Any], second: list[Any]) -> tuple[dict[int, int], int, dict[int, tuple[int | None, float, str]]]:
    """Exact pairs (in order first, then by exact key), how many in order, and per other entry its nearest partner.

    The nearest: among the unpaired entries of ``second`` with the same structure, the one with the smallest
    largest difference in ulps (``(index, ulps, quantity)``; ``(None, inf, why)`` when there is none).
    """
    keys, others = [_key(entry) for entry in first], [_key(entry) for entry in second]
    pairs = {index: index for index in range(min(len(keys), len(others))) if keys[index] == others[index]}
    in_order = len(pairs)
    pool: dict[str, list[int]] = {}
    for index, key in enumerate(others):
        if index not in pairs:
            pool.setdefault(key, []).append(index)
    for index, key in enumerate(keys):
        if index not in pairs and pool.get(key):
            pairs[index] = pool[key].pop(0)
    spare: dict[Any, list[int]] = {}
    for index in sorted(index for indices in pool.values() for index in indices):
        spare.setdefault(repr(_structure(second[index])), []).append(index)
    nearest: dict[int, tuple[int | None, float, str]] = {}
    for index in (index for index in range(len(first)) if index not in pairs):
        candidates = spare.get(repr(_structure(first[index])), [])
        if not candidates:
            nearest[index] = (None, math.inf, f"structure (no entry read back like {_short(_structure(first[index]))[:80]})")
            continue
        scored = [(*_worst(first[index], second[other]), other) for other in candidates[:_CANDIDATES]]
        gap, name, other = min(scored, key=lambda score: score[0])
        candidates.remove(other)
        nearest[index] = (other, gap, name)
    return pairs, in_order, nearest


def _geometry(first: list[Any], second: list[Any], exact: bool, what: str) -> tuple[dict[str, Any], dict[int, int]]:
    """The report of one kind of geometry and every pairing made (exact and nearest)."""
    pairs, in_order, nearest = _pairs(first, second)
    report: dict[str, Any] = {"compared": len(first), "read_back": len(second), "in_order": in_order, "bit_for_bit": len(pairs),
                              "differ": len(nearest), "largest_ulps": 0.0, "quantity": None, "where": None, "ok": True}
    for index, (_, gap, name) in nearest.items():
        if gap >= report["largest_ulps"]:
            report |= {"largest_ulps": gap, "quantity": name, "where": f"{what} {index} ({(first[index] or {}).get('kind')})"}
        if exact and (_is_spline(first[index]) or not gap <= ANALYTIC_ULPS):
            report["ok"] = False
    if len(first) != len(second):
        report["ok"] = False
    return report, pairs | {index: other for index, (other, _, _) in nearest.items() if other is not None}


def _ranges(first: list[Any], second: list[Any], pairs: dict[int, int]) -> dict[str, Any]:
    compared = [(first[index]["range"], second[other]["range"]) for index, other in pairs.items() if first[index] and second[other]]
    gaps = [ulps(mine, other) for mine, other in compared]
    return {"compared": len(compared), "equal": sum(gap == 0.0 for gap in gaps), "largest_ulps": max(gaps, default=0.0)}


def compare(first: dict[str, Any], second: dict[str, Any], source: str, written: str, *, exact: bool,
            unit: str = "mm", ratio: float = 1.0) -> Certificate:
    """The certificate of two fingerprints: ``first`` (the source's) and ``second`` (read back from ``written``).

    ``exact``: the written file is polarcad's (B-splines held bit for bit); ``ratio``: the written file's
    unit in the source's (1.0 when both are read in one unit; else the properties are scaled, and the
    geometry is compared as read: reported, not held).

    >>> compare(_EMPTY, {**_EMPTY, "counts": {**_EMPTY["counts"], "faces": 1}}, "a", "b", exact=True).topology["differences"]
    ['faces: 0 in the source, 1 read back']
    """
    topology = _topology(first, second)
    properties = _properties(first, second, ratio)
    curves, pairs = _geometry(first["curves"], second["curves"], exact, "edge")
    surfaces, _ = _geometry(first["surfaces"], second["surfaces"], exact, "face")
    pcurves, _ = _geometry(first.get("pcurves", []), second.get("pcurves", []), False, "p-curve")
    pcurves["ok"] = True  # reported, not held: OCCT's reader rebuilds p-curves it finds off their edge; the properties hold the effect
    geometry = {"curves": curves, "surfaces": surfaces, "pcurves": pcurves, "ranges": _ranges(first["curves"], second["curves"], pairs)}
    ok = topology["ok"] and properties["ok"] and geometry["curves"]["ok"] and geometry["surfaces"]["ok"]
    return Certificate(source, written, ok, topology, properties, geometry, unit, exact)


# --------------------------------------------------------------------------------------------- reading


def written_by_polarcad(path: str | os.PathLike[str]) -> bool:
    """Whether a STEP file's header names polarcad's writer (its ``FILE_NAME`` originating system).

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     written_by_polarcad(polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step"))
    True
    """
    with open(path, "rb") as stream:
        head = stream.read(1 << 16)
    header = head.split(b"DATA;", 1)[0]
    return b"'polarcad " in header and b"polarcad lossless STEP" in header


def _read(path: Path, timeout: float, rewrite: Path | None = None, shown: str | None = None) -> StepRecords:
    """The records (fingerprint, no edge records) of ``path``, read in the reader's process; ``rewrite`` it there too."""
    request: Request = {"samples": False, "entities": False, "edges": False, "fingerprint": True}
    if rewrite is not None:
        request["rewrite"] = str(rewrite)
    result: ChildResult = worker.ask(Path(shown or path), ("read", str(path), request), timeout)
    if result["status"] == "ok":
        return result["data"]
    message = result["message"].replace(str(path), shown or str(path))
    raise StepError(f"{shown or path}: {message}")


def verify_step(source: str | os.PathLike[str], written: str | os.PathLike[str] | None = None, *,
                timeout: float = STEP_TIMEOUT) -> Certificate:
    """The round-trip certificate of a STEP file: its rewrite by polarcad (or ``written``) read back and compared.

    Parameters
    ----------
    source : str or os.PathLike
        The STEP file.
    written : str or os.PathLike, optional
        A rewrite of ``source`` to compare with it. By default ``source`` is
        read in the reader's isolated process, written there again by
        polarcad's writer in the unit it was read in (its own when polarcad
        writes it) to a private temporary file, and that file re-read in a
        fresh read call.
    timeout : float
        Seconds each read may take.

    Returns
    -------
    Certificate
        ``ok`` and the numbers (see the module docstring).

    Raises
    ------
    StepError
        A file is missing or unreadable, or the reader crashed or took longer than ``timeout``.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.1]]), pathlib.Path(folder) / "a.step", unit="inch")
    ...     certificate = verify_step(path, path)
    >>> certificate.ok, certificate.unit, certificate.exact
    (True, 'inch', True)
    """
    seconds = _check_timeout(timeout)
    target = _check_step_file(source)
    if written is not None:
        other = _check_step_file(written)
        first, second = _read(target, seconds), _read(other, seconds)
        ratio = LENGTH_UNITS[second["unit"]][1] / LENGTH_UNITS[first["unit"]][1]
        return compare(first["fingerprint"], second["fingerprint"], str(target), str(other),
                       exact=written_by_polarcad(other) and ratio == 1.0, unit=first["unit"], ratio=ratio)
    folder = Path(tempfile.mkdtemp(prefix="polarcad-verify-"))  # private (0700), removed whatever happens
    try:
        rewrite = folder / "rewrite.step"
        first = _read(target, seconds, rewrite=rewrite)
        second = _read(rewrite, seconds, shown=f"polarcad's rewrite of {target}")
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    return compare(first["fingerprint"], second["fingerprint"], str(target), f"polarcad's rewrite of {target}",
                   exact=True, unit=first["unit"])


def verify_shape(shape: Any, path: str | os.PathLike[str], *, timeout: float = STEP_TIMEOUT) -> Certificate:
    """The certificate of a file polarcad just wrote from ``shape`` (a ``TopoDS_Shape``, in the file's unit).

    The in-memory shape is fingerprinted here, the file in the reader's isolated process.

    Raises
    ------
    VerificationError
        Never here: :func:`polarcad.occt.step.write.export_step` raises it when the certificate is not ok.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> from polarcad.occt.step import export_step
    >>> box = BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     certificate = verify_shape(box, export_step(box, pathlib.Path(folder) / "box.step"))
    >>> certificate.ok, certificate.topology["counts"]["faces"], certificate.properties["largest"]["volume"]
    (True, 6, 0.0)
    """
    from polarcad.occt.step.fingerprint import fingerprint

    target = _check_step_file(path)
    mine = fingerprint(shape)
    read_back = _read(target, _check_timeout(timeout))
    return compare(mine, read_back["fingerprint"], "the shape in memory", str(target), exact=written_by_polarcad(target),
                   unit=read_back["unit"])


def refusal(certificate: Certificate) -> VerificationError:
    """The error of a certificate that is not ok: what did not match, with the numbers.

    >>> str(refusal(compare(_EMPTY, {**_EMPTY, "counts": {**_EMPTY["counts"], "faces": 1}}, "a", "b", exact=True)))[:60]
    'b does not read back as a: topology: faces: 0 in the source,'
    """
    parts = []
    if not certificate.topology["ok"]:
        parts.append("topology: " + "; ".join(certificate.topology["differences"]))
    if not certificate.properties["ok"]:
        parts.append("properties: " + "; ".join(certificate.properties["differences"][:3]))
    for name in ("curves", "surfaces"):
        part = certificate.geometry[name]
        if not part["ok"]:
            parts.append(f"{name}: {part['differ']} of {part['compared']} differ (largest {part['largest_ulps']:.3g} ulps, "
                         f"{part['quantity']} of {part['where']})")
    return VerificationError(f"{certificate.written} does not read back as {certificate.source}: " + "; ".join(parts), certificate)
