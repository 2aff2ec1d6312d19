"""The bridge to OpenCASCADE: the only package that imports OCP, and it knows no CAD framework.

==============================  ===========================================================================
module                          its one job
==============================  ===========================================================================
:mod:`polarcad.occt.compat`     every difference between OCP 7.9 (CadQuery 2.8) and OCP 8.0 (build123d 0.13)
:mod:`polarcad.occt.helpers`    the shared helpers and OCCT's limits (``MAX_DEGREE`` 25, ``CONFUSION`` 1e-7)
:mod:`polarcad.occt.convert`    polarcad curves <-> ``Geom`` curves and edges
:mod:`polarcad.occt.edges`      exact ``TopoDS_Edge`` of curves and pieces
:mod:`polarcad.occt.mesh`       OCCT's meshes as vertex and triangle arrays
:mod:`polarcad.occt.step`       lossless STEP files (write, read in a child process, typed records)
==============================  ===========================================================================

Its functions take polarcad curves and OCCT objects; the front doors that also
take build123d and CadQuery objects are in :mod:`polarcad.interop` (re-exported
by :mod:`polarcad`). Nothing is imported from OCP until a submodule is: this
package's ``to_occt``, ``from_occt``, ``to_topods_edge``, ``export_step`` and
``import_step`` are those of its submodules, loaded on first use; without OCP
they raise :class:`~polarcad.MissingDependencyError` naming the extras to install.

>>> import polarcad.occt
>>> polarcad.occt.STEP_TIMEOUT
120.0
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = ["STEP_TIMEOUT", "to_occt", "from_occt", "to_topods_edge", "export_step", "import_step"]

STEP_TIMEOUT = 120.0
"""Seconds OCCT's STEP reader may take (in its child process) before it is stopped."""

_LAZY = {
    "to_occt": "polarcad.occt.convert",
    "from_occt": "polarcad.occt.convert",
    "to_topods_edge": "polarcad.occt.edges",
    "export_step": "polarcad.occt.step",
    "import_step": "polarcad.occt.step",
}


def __getattr__(name: str) -> Any:
    """The lazily loaded functions of the submodules (PEP 562): OCP is imported on first use."""
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'polarcad.occt' has no attribute {name!r}")
