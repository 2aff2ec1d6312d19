"""trimesh previews: a GLB of curves and control polygons, and mesh-level comparisons of shapes.

trimesh is imported inside the functions (``pip install polarcad[report]``);
meshing a shape needs OCP (:mod:`polarcad.occt.mesh`).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import MissingDependencyError

__all__ = ["write_glb", "mesh_comparison"]


def _trimesh() -> Any:
    try:
        import trimesh
    except ImportError:
        raise MissingDependencyError("previews need trimesh: pip install polarcad[report]") from None
    return trimesh


def _in_3d(points: np.ndarray) -> np.ndarray:
    points = np.asarray(points, dtype=np.float64)
    padded = np.zeros((points.shape[0], 3))
    padded[:, : min(3, points.shape[1])] = points[:, :3]
    return padded


def write_glb(curves: Sequence[BezierCurve | BSplineCurve], path: str | Path, samples: int = 64, shapes: Sequence[Any] = ()) -> Path:
    """A GLB (binary glTF) that any glTF viewer opens: each curve as a polyline, its control polygon in grey.

    ``shapes`` (build123d / CadQuery shapes or ``TopoDS_Shape``) are added as
    OCCT-meshed surfaces.

    Examples
    --------
    >>> import polarcad, tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "preview.glb"
    >>> _ = write_glb([polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])], out)
    >>> out.read_bytes()[:4]
    b'glTF'
    """
    trimesh = _trimesh()
    scene = trimesh.Scene()
    for index, curve in enumerate(curves):
        curve = curve.to_float()
        if isinstance(curve, BSplineCurve):
            ts = np.linspace(*curve.domain, samples * len(curve.spans))
        else:
            ts = np.linspace(0.0, 1.0, samples)
        line = trimesh.load_path(_in_3d(curve.evaluate(ts)))
        line.colors = np.tile([31, 78, 121, 255], (len(line.entities), 1))
        scene.add_geometry(line, geom_name=f"curve {index}")
        polygon = trimesh.load_path(_in_3d(curve.points))
        polygon.colors = np.tile([150, 150, 150, 255], (len(polygon.entities), 1))
        scene.add_geometry(polygon, geom_name=f"control polygon {index}")
    for index, shape in enumerate(shapes):
        from polarcad.interop import triangulate

        vertices, triangles = triangulate(shape)
        scene.add_geometry(trimesh.Trimesh(vertices, triangles, process=False), geom_name=f"shape {index}")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(scene.export(file_type="glb"))
    return path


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
