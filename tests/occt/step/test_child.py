"""polarcad.occt.step.child and records: what crosses the process boundary, and how the child is started."""

from __future__ import annotations

import os
import pickle
import subprocess
import sys
import typing
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step import read, records
from tests.occt.step_support import wiggly_curves


def keys(kind: type) -> set[str]:
    return set(typing.get_type_hints(kind))


@pytest.fixture(scope="module")
def probed(tmp_path_factory: pytest.TempPathFactory) -> records.StepRecords:
    path = polarcad.export_step(wiggly_curves(), tmp_path_factory.mktemp("child") / "probed.step")
    return read.read_step_records(path, samples=True, entities=True)


def test_every_record_has_exactly_the_typed_keys(probed: records.StepRecords) -> None:
    assert set(probed) == keys(records.StepRecords) - {"trim", "fingerprint"}
    assert len(probed["edges"]) == 3 and probed["entities"] is not None and len(probed["entities"]) == 3
    for edge in probed["edges"]:
        assert set(edge) == keys(records.EdgeRecord)
        assert set(edge["raw"]) == keys(records.RawGeom)
        assert edge["curve"] is not None and set(edge["curve"]) == keys(records.CurveData)
        assert all(set(end) == keys(records.EndRecord) for end in edge["ends"])
        assert all(vertex is not None and set(vertex) == keys(records.VertexRecord) for vertex in edge["vertices"])
        assert edge["samples"] and all(len(sample) == 4 and len(sample[2]) == len(sample[3]) == 3 for sample in edge["samples"])
    for entity in probed["entities"]:
        assert set(entity) == keys(records.EntityRecord)
    assert all(set(message) == keys(records.MessageRecord) for message in probed["messages"])


def test_the_child_runs_as_a_module_with_the_parents_path(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """No package-root trick: ``python -P -m polarcad.occt.step.child`` from a folder without polarcad in it."""
    path = polarcad.export_step(wiggly_curves()[0], tmp_path / "a.step")
    request, result = tmp_path / "request.pickle", tmp_path / "result.pickle"
    request.write_bytes(pickle.dumps({"samples": False, "entities": False}))
    monkeypatch.chdir(tmp_path)
    environment = read._environment()
    assert all(entry in environment["PYTHONPATH"].split(os.pathsep) for entry in sys.path if entry)
    finished = subprocess.run(
        [sys.executable, "-P", "-m", "polarcad.occt.step.child", str(path), str(request), str(result)],
        env=environment,
        capture_output=True,
        check=False,
        timeout=120,
    )
    assert finished.returncode == 0, finished.stderr.decode()
    answer = pickle.loads(result.read_bytes())
    assert answer["status"] == "ok" and len(answer["data"]["edges"]) == 1
    assert len(read.read_step_records(path)["edges"]) == 1  # and through the parent, from this folder


def test_a_failure_in_the_child_is_a_typed_failure(tmp_path: Path) -> None:
    from polarcad.occt.step.child import child_main

    request, result = tmp_path / "request.pickle", tmp_path / "result.pickle"
    request.write_bytes(pickle.dumps({"samples": False, "entities": False}))
    (tmp_path / "bad.step").write_bytes(b"not a step file")
    assert child_main([str(tmp_path / "bad.step"), str(request), str(result)]) == 0
    answer = pickle.loads(result.read_bytes())
    assert set(answer) == keys(records.ChildFailure) and answer["class"] == "StepError"


def test_a_trim_request_crosses_as_plain_data_and_gives_the_edge_with_its_piece(tmp_path: Path) -> None:
    import numpy as np

    spline = wiggly_curves()[2]
    path = polarcad.export_step(wiggly_curves(), tmp_path / "three.step")
    request = read._trim_request(2, np.array([1.0, 2.0, 3.0]), np.float64(0.5), "point", False)
    assert request["trim"] == (2, [1.0, 2.0, 3.0], 0.5) and request["by"] == "point" and request["extrapolate"] is False
    assert type(request["trim"][2]) is float and all(type(value) is float for value in request["trim"][1])
    assert set(request) <= keys(records.Request)
    found = read.read_trimmed_edge(path, 2, 0.5, 1.5)
    assert found.curve.points.tobytes() == spline.points.tobytes() and found.unit == "mm"
    assert found.piece.points.tobytes() == spline.trim(0.5, 1.5).points.tobytes()
    with pytest.raises(polarcad.InvalidParameterError, match=r"three\.step: expected an edge number from 0 to 2 .*got 3"):
        read.read_trimmed_edge(path, 3, 0.5, 1.5)


def test_steps_bezier_is_cut_by_its_polar_form_within_the_edges_range_only() -> None:
    """A one-span B-spline on [0, 1] (how STEP stores a Bezier curve): cut as the Bezier curve, never silently past its range."""
    import math

    from polarcad.occt.step import pieces

    bezier = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.5], [3.0, 2.0, 0.0], [4.0, 0.0, 1.0]])  # 3D, as read
    edge = polarcad.to_topods_edge(polarcad.BSplineCurve(bezier.points, [0, 0, 0, 0, 1, 1, 1, 1]))
    piece = pieces.trimmed_curve(edge, 0.75, 0.25)
    assert isinstance(piece, polarcad.BezierCurve) and piece.points.tobytes() == bezier.segment(0.75, 0.25).points.tobytes()
    with pytest.raises(polarcad.InvalidParameterError, match=r"end parameter 3\.0 lies outside the edge.s range \[0\.0, 1\.0\]"):
        pieces.trimmed_curve(edge, 0.5, 3.0)
    assert pieces.trimmed_curve(edge, 0.5, 3.0, extrapolate=True).points.tobytes() == bezier.segment(0.5, 3.0).points.tobytes()
    near = 1.0 + 4 * math.ulp(1.0)  # the 4-ulp rule: clamped onto the range
    assert pieces.trimmed_curve(edge, 0.25, near).points.tobytes() == bezier.segment(0.25, 1.0).points.tobytes()
    with pytest.raises(polarcad.InvalidParameterError, match="start parameter -1e-15 lies outside"):
        pieces.trimmed_curve(edge, -1e-15, 0.5)
