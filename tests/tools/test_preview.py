"""polarcad.tools.preview: the GLB preview and the mesh-level comparison of shapes."""

from __future__ import annotations

import numpy as np
import pytest

trimesh = pytest.importorskip("trimesh")
pytest.importorskip("OCP")

import polarcad
from polarcad.tools.preview import mesh_comparison, write_glb

from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder


def test_glb_holds_every_curve_and_its_control_polygon(tmp_path) -> None:
    curves = [
        polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]),
        polarcad.BSplineCurve([[0, 0, 1], [1, 2, 1], [3, 2, 1], [4, 0, 1]], [0, 0, 0, 0.5, 1, 1, 1], weights=[1, 2, 2, 1]),
    ]
    path = write_glb(curves, tmp_path / "preview.glb", shapes=[BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape()])
    scene = trimesh.load(path, file_type="glb")
    names = sorted(scene.geometry)
    assert sum("Path3D" in type(g).__name__ for g in scene.geometry.values()) == 4
    assert any(isinstance(g, trimesh.Trimesh) for g in scene.geometry.values()), names
    polygon = scene.geometry["curves edge 1 control polygon"]  # millimetres to metres, centred on y = 0 (glTF stores float32)
    expected = (np.array([[0.0, 0.0, 1.0], [1.0, 2.0, 1.0], [3.0, 2.0, 1.0], [4.0, 0.0, 1.0]]) + [0.0, -1.0, 0.0]) * 0.001
    assert {tuple(v) for v in polygon.vertices.tolist()} == {tuple(v) for v in expected.astype(np.float32).astype(np.float64).tolist()}


def glb_json(path) -> dict:
    """The JSON chunk of a GLB file."""
    import json
    import struct

    data = path.read_bytes()
    (length,) = struct.unpack("<I", data[12:16])
    return json.loads(data[20 : 20 + length])


def test_glb_models_side_by_side_named_coloured_and_in_metres(tmp_path) -> None:
    arch = polarcad.BezierCurve([[0.0, 0.0], [10.0, 20.0], [20.0, 0.0]])
    bar = polarcad.BezierCurve([[0.0, 0.0, 5.0], [30.0, 0.0, 5.0]])
    path = write_glb({"arch": [arch], "bar": [bar, bar.reverse()]}, tmp_path / "models.glb", unit="inch")
    tree = glb_json(path)
    assert tree["scenes"][0]["extras"]["unit"] == "m" and tree["scenes"][0]["extras"]["source_unit"] == "inch"
    assert [node.get("name") for node in tree["nodes"]][1:] == [
        "arch edge 0", "arch edge 0 control polygon",
        "bar edge 0", "bar edge 0 control polygon", "bar edge 1", "bar edge 1 control polygon",
    ]  # fmt: skip
    assert all("COLOR_0" in mesh["primitives"][0]["attributes"] for mesh in tree["meshes"])
    scene = trimesh.load(path, file_type="glb")
    arch_box, bar_box = scene.geometry["arch edge 0 control polygon"].bounds, scene.geometry["bar edge 0"].bounds
    assert arch_box[1][0] < bar_box[0][0]  # side by side along x, not stacked
    inch = 0.0254
    assert float(arch_box[1][0] - arch_box[0][0]) == pytest.approx(20 * inch, rel=2**-23)  # float32 in the file
    with pytest.raises(polarcad.InvalidParameterError, match="expected a length unit"):
        write_glb([arch], tmp_path / "never.glb", unit="furlong")


def test_mesh_comparison_sees_a_real_change_and_no_change() -> None:
    box = BRepPrimAPI_MakeBox(2.0, 2.0, 2.0).Shape()
    same = mesh_comparison(box, BRepPrimAPI_MakeBox(2.0, 2.0, 2.0).Shape(), samples=500)
    eps = 2.0**-52  # the same mesh: only the closest-point arithmetic's round-off remains
    assert same["hausdorff"] <= 8 * eps * same["size"] and same["volume_difference"] == 0.0
    taller = mesh_comparison(box, BRepPrimAPI_MakeBox(2.0, 2.0, 2.5).Shape(), samples=500)
    assert abs(taller["hausdorff"] - 0.5) <= 1e-12 and abs(taller["volume_difference"] - 2.0) <= 1e-12
    cylinder = mesh_comparison(BRepPrimAPI_MakeCylinder(1.0, 1.0).Shape(), BRepPrimAPI_MakeCylinder(1.0, 1.0).Shape(), samples=500)
    assert cylinder["hausdorff"] <= 256 * eps * cylinder["size"]  # closest points on curved-surface triangles round more
    assert abs(cylinder["volume_before"] - np.pi) < 0.01 * np.pi  # the mesh's volume, not the exact one
