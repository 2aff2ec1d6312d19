"""The bridge to OpenCASCADE: the only package that imports OCP, and it knows no CAD framework.

====================================  ===========================================================================
module                                its one job
====================================  ===========================================================================
:mod:`polarcad.occt.compat`           every difference between OCP 7.9 (CadQuery 2.8) and OCP 8.0 (build123d 0.13)
:mod:`polarcad.occt.helpers`          the shared helpers and OCCT's limits (``MAX_DEGREE`` 25, ``CONFUSION`` 1e-7)
:mod:`polarcad.occt.convert`          polarcad curves <-> ``Geom`` curves and edges
:mod:`polarcad.occt.pieces`           the exact rational pieces of conics and periodic B-splines
:mod:`polarcad.occt.edges`            exact ``TopoDS_Edge`` of curves and pieces
:mod:`polarcad.occt.surfaces`         polarcad surfaces <-> ``Geom`` surfaces and faces; exact faces, iso-curve edges
:mod:`polarcad.occt.surface_kinds`    OCCT's surface kinds read: analytic ones as exact rational B-spline surfaces
:mod:`polarcad.occt.trim`             ``trim_edge``: a piece of an edge over native parameters, arcs kept arcs
:mod:`polarcad.occt.places`           what a position names (a number or a point) and what an edge's range is
:mod:`polarcad.occt.maps`             the exact map between an edge's native parameter and its curve's
:mod:`polarcad.occt.positions`        the conventions ``by`` for places on an edge, and their native parameters
:mod:`polarcad.occt.mesh`             OCCT's meshes as vertex and triangle arrays
:mod:`polarcad.occt.step`             lossless STEP files (write, read in a child process, typed records)
:mod:`polarcad.occt.output`           every output file written whole or not at all (standard library only, no OCP)
====================================  ===========================================================================

Its functions take polarcad curves and OCCT objects; the front doors that also
take build123d and CadQuery objects are in :mod:`polarcad.interop` (re-exported
by :mod:`polarcad`). Nothing is imported from OCP until a submodule is: the
names in ``__all__`` (``trim_edge``, ``bezier_edges``, ``export_step``, ...)
are those of its submodules, loaded on first use; without OCP they raise
:class:`~polarcad.MissingDependencyError` naming the extras to install.

>>> import polarcad.occt
>>> polarcad.occt.STEP_TIMEOUT, polarcad.occt.MAX_DEGREE, polarcad.occt.native_parameters.__module__
(120.0, 25, 'polarcad.occt.positions')
"""

from __future__ import annotations

import importlib
from typing import Any

__all__ = [
    "STEP_TIMEOUT",
    "MAX_DEGREE",
    "CONFUSION",
    "to_occt",
    "from_occt",
    "to_topods_edge",
    "to_topods_edges",
    "segment_edge",
    "trim_edge",
    "bezier_pieces",
    "bezier_edges",
    "bezier_curves",
    "bezier_topods_edges",
    "export_step",
    "import_step",
    "BY",
    "ParameterMap",
    "EdgeCurve",
    "edge_curve",
    "parameter_map",
    "native_parameters",
    "surface_to_occt",
    "surface_from_occt",
    "to_topods_face",
    "iso_edges",
    "analytic_surface",
    "surface_maps",
]

STEP_TIMEOUT = 120.0
"""Seconds OCCT's STEP reader may take (in its child process) before it is stopped."""

_LAZY = {
    "MAX_DEGREE": "polarcad.occt.helpers",
    "CONFUSION": "polarcad.occt.helpers",
    "to_occt": "polarcad.occt.convert",
    "from_occt": "polarcad.occt.convert",
    **dict.fromkeys(
        [
            "to_topods_edge",
            "to_topods_edges",
            "segment_edge",
            "trim_edge",
            "bezier_pieces",
            "bezier_edges",
            "bezier_curves",  # deprecated: bezier_pieces
            "bezier_topods_edges",  # deprecated: bezier_edges
        ],
        "polarcad.occt.edges",
    ),
    **dict.fromkeys(["BY", "ParameterMap", "EdgeCurve", "edge_curve", "parameter_map", "native_parameters"],
                    "polarcad.occt.positions"),
    **dict.fromkeys(["surface_to_occt", "surface_from_occt", "to_topods_face", "iso_edges"], "polarcad.occt.surfaces"),
    **dict.fromkeys(["analytic_surface", "surface_maps"], "polarcad.occt.surface_kinds"),
    "export_step": "polarcad.occt.step",
    "import_step": "polarcad.occt.step",
}


def __getattr__(name: str) -> Any:
    """The lazily loaded functions of the submodules (PEP 562): OCP is imported on first use."""
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'polarcad.occt' has no attribute {name!r}")
