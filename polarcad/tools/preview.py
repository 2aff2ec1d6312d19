"""trimesh previews: a GLB of curves and control polygons, and mesh-level comparisons of shapes.

trimesh is imported inside the functions (``pip install ".[report]" in a clone of polarcad``);
meshing a shape needs OCP (:mod:`polarcad.occt.mesh`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import MissingDependencyError
from polarcad.occt.output import checked_path, write_atomically

__all__ = ["write_glb", "mesh_comparison"]


def _trimesh() -> Any:
    try:
        import trimesh
    except ImportError:
        raise MissingDependencyError('previews need trimesh: pip install ".[report]" in a clone of polarcad') from None
    return trimesh


def _in_3d(points: np.ndarray) -> np.ndarray:
    points = np.asarray(points, dtype=np.float64)
    padded = np.zeros((points.shape[0], 3))
    padded[:, : min(3, points.shape[1])] = points[:, :3]
    return padded


PALETTE = ((31, 78, 121), (192, 57, 43), (39, 174, 96), (142, 68, 173), (211, 84, 0), (22, 160, 133), (44, 62, 80))
"""Curve colours, one per group (model), in turn; control polygons are grey."""

POLYGON_COLOUR = (150, 150, 150, 255)


def _polylines(curve: BezierCurve | BSplineCurve, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The curve sampled (``samples`` per span) and its control polygon, in 3D."""
    curve = curve.to_float()
    if isinstance(curve, BSplineCurve):
        ts = np.linspace(*curve.domain, samples * len(curve.spans))
    else:
        ts = np.linspace(0.0, 1.0, samples)
    return _in_3d(curve.evaluate(ts)), _in_3d(curve.points)


def _offsets(groups: dict[str, list[tuple[np.ndarray, np.ndarray]]]) -> dict[str, np.ndarray]:
    """Where each group goes: side by side along x, in order, a gap of a tenth of the largest group between them."""
    boxes = {}
    for name, lines in groups.items():
        every = np.vstack([np.vstack(pair) for pair in lines]) if lines else np.zeros((1, 3))
        boxes[name] = (every.min(axis=0), every.max(axis=0))
    gap = 0.1 * max((float(np.max(high - low)) for low, high in boxes.values()), default=0.0)
    offsets, cursor = {}, 0.0
    for name, (low, high) in boxes.items():
        offsets[name] = np.array([cursor - low[0], -(low[1] + high[1]) / 2, 0.0])
        cursor += float(high[0] - low[0]) + gap
    return offsets


def write_glb(
    curves: Sequence[BezierCurve | BSplineCurve] | Mapping[str, Sequence[BezierCurve | BSplineCurve]],
    path: str | Path,
    samples: int = 64,
    shapes: Sequence[Any] = (),
    unit: str = "mm",
) -> Path:
    """A GLB (binary glTF) that any glTF viewer opens: each curve as a polyline, its control polygon in grey.

    ``curves`` is one sequence, or a mapping of group names (models) to
    sequences: the groups are laid out side by side along x (never stacked at
    the origin), each group's curves in its own colour, nodes named
    ``"<group> edge <i>"`` and ``"<group> edge <i> control polygon"``.
    glTF's unit is the metre: coordinates in ``unit`` (the length unit of the
    curves' numbers, default mm; any name :func:`polarcad.export_step` takes)
    are scaled to metres, and the scene's ``extras`` state the source unit and
    the scale. ``shapes`` (build123d / CadQuery shapes or ``TopoDS_Shape``) are
    added as OCCT-meshed surfaces, scaled the same way, at their place.

    Examples
    --------
    >>> import polarcad, tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "preview.glb"
    >>> _ = write_glb({"arch": [polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])]}, out)
    >>> out.read_bytes()[:4]
    b'glTF'
    """
    from polarcad.errors import InvalidParameterError
    from polarcad.occt.step.records import LENGTH_UNITS, UNIT_NAMES

    if not isinstance(unit, str) or unit.strip().lower() not in UNIT_NAMES:
        raise InvalidParameterError(f"expected a length unit, one of {sorted(LENGTH_UNITS)}, got {unit!r}")
    metres = LENGTH_UNITS[UNIT_NAMES[unit.strip().lower()]][1] / 1000.0
    trimesh = _trimesh()
    named = dict(curves) if isinstance(curves, Mapping) else {"curves": list(curves)}
    groups = {name: [_polylines(curve, samples) for curve in group] for name, group in named.items()}
    offsets = _offsets(groups)
    scene = trimesh.Scene()
    for number, (name, lines) in enumerate(groups.items()):
        colour = (*PALETTE[number % len(PALETTE)], 255)
        for index, (values, points) in enumerate(lines):
            pairs = ((values, f"{name} edge {index}", colour), (points, f"{name} edge {index} control polygon", POLYGON_COLOUR))
            for geometry, label, rgba in pairs:
                line = trimesh.load_path((geometry + offsets[name]) * metres)
                line.colors = np.tile(rgba, (len(line.entities), 1))
                scene.add_geometry(line, geom_name=label, node_name=label)
    for index, shape in enumerate(shapes):
        from polarcad.interop import triangulate

        vertices, triangles = triangulate(shape)
        mesh = trimesh.Trimesh(vertices * metres, triangles, process=False)
        scene.add_geometry(mesh, geom_name=f"shape {index}", node_name=f"shape {index}")
    source = UNIT_NAMES[unit.strip().lower()]
    scene.metadata.update({"unit": "m", "source_unit": source, "scale_to_metres": metres, "layout": "groups side by side along x"})
    path = checked_path(path, "the GLB preview")
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomically(path, scene.export(file_type="glb"), "the GLB preview")


def mesh_comparison(before: Any, after: Any, deflection: float = 0.005, samples: int = 3000, seed: int = 0) -> dict[str, float]:
    """Mesh-level comparison of two shapes meshed by OCCT: symmetric Hausdorff distance and volume difference.

    The Hausdorff distance is measured between ``samples`` points drawn
    (fixed seed) on each mesh and the other mesh's surface (trimesh's exact
    closest point on triangles); the volume difference is that of the two
    closed meshes. Both are relative to nothing: absolute, in model units, and
    the size of the first shape's bounding box is given for scale.

    Returns
    -------
    dict
        ``hausdorff``, ``volume_before``, ``volume_after``, ``volume_difference``, ``size``.

    Examples
    --------
    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> result = mesh_comparison(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape(), BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape(), samples=500)
    >>> result["hausdorff"] < 1e-12, abs(result["volume_difference"]) < 1e-12
    (True, True)
    """
    trimesh = _trimesh()
    from polarcad.interop import triangulate

    meshes = [trimesh.Trimesh(*triangulate(shape, deflection), process=True) for shape in (before, after)]
    generator = np.random.default_rng(seed)
    distances = []
    for source, target in (meshes, meshes[::-1]):
        points, _ = trimesh.sample.sample_surface(source, samples, seed=int(generator.integers(2**31)))
        _, distance, _ = trimesh.proximity.closest_point_naive(target, points) if len(target.faces) < 2000 else _closest(target, points)
        distances.append(float(np.max(distance)) if len(distance) else 0.0)
    volume_before, volume_after = float(meshes[0].volume), float(meshes[1].volume)
    return {
        "hausdorff": max(distances),
        "volume_before": volume_before,
        "volume_after": volume_after,
        "volume_difference": volume_after - volume_before,
        "size": float(np.linalg.norm(np.ptp(meshes[0].vertices, axis=0))),
    }


def _closest(mesh: Any, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact closest points on a large mesh, chunked over the points to bound memory."""
    import trimesh

    closest, distance, triangle = [], [], []
    for start in range(0, len(points), 256):
        c, d, t = trimesh.proximity.closest_point_naive(mesh, points[start : start + 256])
        closest.append(c), distance.append(d), triangle.append(t)
    return np.concatenate(closest), np.concatenate(distance), np.concatenate(triangle)
