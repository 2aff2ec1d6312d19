"""Lossless STEP files: polarcad curves, surfaces and OCCT shapes out, polarcad curves and surfaces in.

=========================================  ==============================================================
module                                     its one job
=========================================  ==============================================================
:mod:`polarcad.occt.step.write`            the lossless writer: :func:`export_step`, :func:`step_bytes`
:mod:`polarcad.occt.step.read`             the parent side of reading: file checks, the child process
                                           with a time limit, :func:`read_step_records`,
                                           :func:`curve_from_record`, :func:`import_step`
:mod:`polarcad.occt.step.worker`           the reader's process, kept across calls and replaced after a
                                           crash or a time-out; :func:`~polarcad.occt.step.worker.close_reader`
:mod:`polarcad.occt.step.child`            what runs in the child process: OCCT's reader and the probes
:mod:`polarcad.occt.step.faces`            polarcad surfaces as the faces the writer writes (what the file holds)
:mod:`polarcad.occt.step.surfaces`         the child's side of faces: surfaces bit for bit, boundary probes
:mod:`polarcad.occt.step.surface_data`     the parent's side: polarcad surfaces of the face records
:mod:`polarcad.occt.step.records`          the typed records that cross the process boundary
:mod:`polarcad.occt.step.fingerprint`      a shape's fingerprint: topology, properties, exact geometry
:mod:`polarcad.occt.step.verify`           the round-trip certificate: :func:`verify_step`
=========================================  ==============================================================

Writing keeps every real with 17 significant digits (OCCT's own writer rounds
to 12), so every control point, weight and knot reads back bit for bit, of
curves and of surfaces (``import_step(...).surfaces``); loose trimmed edges are
written as polarcad's exact pieces. Reading runs OCCT's
reader in a child process: a file that makes it crash or hang costs the
caller a clear :class:`~polarcad.StepError`, never the process. The command
workflows built on these (``trim_step``, ``bezierize_step``) live in
:mod:`polarcad.tools.workflows`.

>>> import tempfile, pathlib, polarcad
>>> curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0 / 3.0, 0.1], [2.0, 0.0, 0.0]], [1.0, 0.7, 1.0])
>>> with tempfile.TemporaryDirectory() as folder:
...     path = polarcad.export_step([curve], pathlib.Path(folder) / "curve.step")
...     (back,) = polarcad.import_step(path)
>>> back.points.tobytes() == curve.points.tobytes(), back.weights.tobytes() == curve.weights.tobytes()
(True, True)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from polarcad.occt.step.fingerprint import fingerprint
    from polarcad.occt.step.read import DEFAULT_TIMEOUT, curve_from_record, import_step, read_step_records, read_trimmed_piece
    from polarcad.occt.step.surface_data import Unconverted, surface_from_record
    from polarcad.occt.step.verify import Certificate, verify_step
    from polarcad.occt.step.write import REAL_FORMAT, export_step, step_bytes

_LAZY = {
    **dict.fromkeys(
        ["DEFAULT_TIMEOUT", "curve_from_record", "import_step", "read_step_records", "read_trimmed_piece"], "polarcad.occt.step.read"
    ),
    **dict.fromkeys(["REAL_FORMAT", "export_step", "step_bytes"], "polarcad.occt.step.write"),
    **dict.fromkeys(["Certificate", "verify_step"], "polarcad.occt.step.verify"),
    "fingerprint": "polarcad.occt.step.fingerprint",
    **dict.fromkeys(["Unconverted", "surface_from_record"], "polarcad.occt.step.surface_data"),
}
# Loaded on first use: importing this package (or its worker, which a reader child imports first to tie itself
# to its parent before OCP loads) imports no OCP.


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'polarcad.occt.step' has no attribute {name!r}")


__all__ = [
    "DEFAULT_TIMEOUT",
    "REAL_FORMAT",
    "export_step",
    "step_bytes",
    "import_step",
    "read_step_records",
    "read_trimmed_piece",
    "curve_from_record",
    "surface_from_record",
    "Unconverted",
    "verify_step",
    "Certificate",
    "fingerprint",
]
