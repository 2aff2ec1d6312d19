"""The round-trip certificate (issue 15): polarcad's own exports certify bit for bit, alterations are caught and named.

Every file of the shared corpus gets a certificate; the ones that do not certify are listed with the reason
measured (``NOT_CERTIFIED``), so a new false alarm -- or a file that starts certifying -- fails here.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step import fingerprint as fingerprint_module
from polarcad.occt.step import verify

from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeWire
from OCP.BRepOffsetAPI import BRepOffsetAPI_MakePipe, BRepOffsetAPI_ThruSections
from OCP.gp import gp_Ax2, gp_Circ, gp_Dir, gp_Pnt

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"

MEASURED_ULPS = 2.0
"""The largest analytic difference measured on the corpus's rewrites (stdev_colorsegment_42811.stp: a line's direction)."""

CRUDE = "no entry read back like ('bspline', [1, 0, 2, 2]"
"""A degree-1 p-curve of 2 poles that OCCT's reader replaced on reading the rewrite."""

NOT_CERTIFIED = {
    # Measured (OCP 7.9 and 8.0). Where only the properties move, every 3D curve and surface is bit for bit: the
    # source has no p-curves, OCCT's reader projected crude ones (degree-1, 2 poles, edge tolerances up to 0.0097 mm)
    # which polarcad writes as they are; reading the rewrite, OCCT's shape healing finds them off their edges and
    # projects new ones, and the faces' areas, integrated over the p-curves, move (up to 2.6 % for one face).
    # 60 faces outside any shell (STEP holds each in an open shell: 60 shells read back), a loose trimmed line written
    # as polarcad's exact piece (a degree-1 B-spline), 14 p-curves rebuilt: the total area moves by 3.6e-5
    "autocad2000i_k1.stp": ("shells: 0 in the source, 60 read back", "Geom_Line", "area"),  # 14 p-curves (13 with OCP 7.9)
    "build123d_occt75_m6_screw.step": ("volume", CRUDE),  # volume 1.6e-8; 10 of 142 p-curves rebuilt
    "fusion_atf_screw.stp": ("volume", CRUDE),  # volume 2.1e-3; 176 of 649 p-curves rebuilt
    # a spindle torus (minor radius 0.00254 m past its major 0.00146 m): OCCT writes a surface of revolution
    "onshape_glue_connector_top_A.step": ("Geom_ToroidalSurface", "volume"),
    # two free vertices (no edge) are not written, loose trimmed lines become exact pieces, 18 p-curves rebuilt
    "proe2001_k1.stp": ("vertices: 104 in the source, 102 read back", "Geom_Line"),
    "psstep17_wuerth_614004185023.stp": ("volume", CRUDE),  # solid 1: volume 2e-5; 809 of 3012 p-curves rebuilt
}


def _loft() -> Any:
    """A closed loft between two closed B-spline sections: B-spline faces, a periodic seam OCCT's reader makes."""
    sections = BRepOffsetAPI_ThruSections(True, False)
    bottom = polarcad.BSplineCurve([[0, 0, 0], [4, 1, 0], [6, 5, 0], [1, 6, 0], [-2, 3, 0], [0, 0, 0]], [0, 0, 0, 0, 0.4, 0.7, 1, 1, 1, 1])
    top = polarcad.BSplineCurve([[0, 0, 5], [3, 1, 5], [5, 4, 5], [1, 5, 5], [-1, 2, 5], [0, 0, 5]], [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1])
    for section in (bottom, top):
        sections.AddWire(BRepBuilderAPI_MakeWire(polarcad.to_topods_edge(section)).Wire())
    sections.Build()
    return sections.Shape()


def _pipe() -> Any:
    """A disc swept along a B-spline (``BRepOffsetAPI_MakePipe``): a B-spline side face, two plane caps."""
    spine = polarcad.BSplineCurve([[0, 0, 0], [0, 0, 5], [5, 2, 10], [10, 0, 12]], [0, 0, 0, 0, 1, 1, 1, 1])
    circle = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), 1.0)).Edge()
    disc = BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire()).Face()
    return BRepOffsetAPI_MakePipe(BRepBuilderAPI_MakeWire(polarcad.to_topods_edge(spine)).Wire(), disc).Shape()


def _filleted_box() -> Any:
    """A box with every edge filleted, made by the installed stack (build123d, else CadQuery)."""
    try:
        import build123d
    except ImportError:
        cadquery = pytest.importorskip("cadquery")
        return cadquery.Workplane().box(10.0, 20.0, 30.0).edges().fillet(2.0)
    box = build123d.Box(10.0, 20.0, 30.0)
    return build123d.fillet(box.edges(), 2.0)


def _curves() -> list[Any]:
    return [
        polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0 / 3.0, 0.1], [2.0, 0.0, 0.0]], [1.0, 0.7, 1.0]),
        polarcad.BSplineCurve([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3.1, 1, 1]], [0, 0, 0, 0.5, 1, 1, 1]),
    ]


EXPORTS = {"curves": _curves, "filleted box": _filleted_box, "loft": _loft}


def _only_signed_zeros(part: dict[str, Any]) -> bool:
    return part["differ"] == 0 or (part["largest_ulps"] == 0.0 and part["quantity"].startswith("sign of zero"))


@pytest.mark.parametrize("unit", ["mm", "inch"])
@pytest.mark.parametrize("name", list(EXPORTS))
def test_polarcads_exports_certify_bit_for_bit(tmp_path: Path, name: str, unit: str) -> None:
    path = polarcad.export_step(EXPORTS[name](), tmp_path / "a.step", unit=unit, verify=True)  # raises unless certified
    certificate = verify.verify_step(path)
    assert certificate.ok and certificate.exact and certificate.unit == unit, certificate.to_text()
    assert certificate.topology["differences"] == [] and certificate.properties["largest"]
    assert set(certificate.properties["largest"].values()) == {0.0}  # the same geometry: the same BRepGProp numbers
    for part in (certificate.geometry["curves"], certificate.geometry["surfaces"]):
        assert _only_signed_zeros(part), certificate.to_text()  # every number equal, at most -0.0 read as 0.0
    assert certificate.geometry["ranges"]["largest_ulps"] == 0.0
    pcurves = certificate.geometry["pcurves"]
    assert pcurves["bit_for_bit"] == pcurves["compared"] == pcurves["read_back"], certificate.to_text()


@pytest.mark.parametrize("unit", ["mm", "inch"])
def test_a_sweep_certifies_its_b_splines_bit_for_bit(tmp_path: Path, unit: str) -> None:
    """The pipe's B-spline face and every edge read back bit for bit; one cap's x direction 1 ulp off (OCCT normalizes it)."""
    certificate = verify.verify_step(polarcad.export_step(_pipe(), tmp_path / "a.step", unit=unit, verify=True))
    text = certificate.to_text()
    assert certificate.ok and certificate.exact and certificate.unit == unit, text
    curves, surfaces = certificate.geometry["curves"], certificate.geometry["surfaces"]
    assert curves["bit_for_bit"] == curves["compared"] == 3, text
    assert (surfaces["compared"], surfaces["differ"], surfaces["quantity"]) == (3, 1, "x_direction"), text
    assert surfaces["largest_ulps"] <= MEASURED_ULPS and "Geom_Plane" in surfaces["where"], text
    assert max(certificate.properties["largest"].values()) <= 1e-15, text  # the cap's ulp: round-off in BRepGProp


def test_a_pole_one_ulp_off_is_caught_and_named(tmp_path: Path) -> None:
    path = polarcad.export_step(_curves(), tmp_path / "a.step")
    text = path.read_text()
    assert text.count("0.6666666666666666") == 1
    altered = tmp_path / "b.step"
    altered.write_text(text.replace("0.6666666666666666", repr(math.nextafter(2.0 / 3.0, 1.0))))
    certificate = verify.verify_step(path, altered)
    assert not certificate.ok and certificate.topology["ok"]
    curves = certificate.geometry["curves"]
    assert (curves["compared"], curves["bit_for_bit"], curves["differ"]) == (2, 1, 1)
    # one ulp of 2/3 is a quarter ulp of the poles' scale, 2.0 (their largest magnitude)
    assert curves["largest_ulps"] == 0.25 and curves["quantity"] == "poles", certificate.to_text()
    assert "1 differ (largest 0.25 ulps, poles of edge 0 (bspline))" in certificate.to_text()
    assert verify.verify_step(path, path).ok


def test_a_face_removed_is_caught_and_named(tmp_path: Path) -> None:
    path = polarcad.export_step(_loft(), tmp_path / "a.step")
    text = path.read_text()
    shell = re.search(r"CLOSED_SHELL\('',\((#\d+),(#\d+),(#\d+)\)\)", text)
    assert shell is not None
    altered = tmp_path / "b.step"
    altered.write_text(text.replace(shell.group(0), f"CLOSED_SHELL('',({shell.group(1)},{shell.group(2)}))"))
    certificate = verify.verify_step(path, altered)
    assert not certificate.ok
    assert "faces: 3 in the source, 2 read back" in certificate.topology["differences"], certificate.to_text()
    assert "topology DIFFERS" in certificate.to_text()


def test_export_step_verify_raises_what_differs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The in-memory fingerprint with one pole moved by an ulp: export_step(verify=True) must refuse the file."""
    original = fingerprint_module.fingerprint

    def moved(shape: Any) -> dict[str, Any]:
        data = original(shape)
        poles = data["curves"][0]["quantities"][0][1]
        poles[1] = math.nextafter(poles[1], math.inf)
        return data

    monkeypatch.setattr(fingerprint_module, "fingerprint", moved)
    with pytest.raises(polarcad.VerificationError) as caught:
        polarcad.export_step(_curves()[0], tmp_path / "a.step", verify=True)
    assert "curves: 1 of 1 differ" in str(caught.value) and "poles of edge 0" in str(caught.value)
    assert isinstance(caught.value.certificate, verify.Certificate) and not caught.value.certificate.ok
    assert polarcad.export_step(_curves()[0], tmp_path / "b.step").exists()  # verify=False: no check, no cost


def test_the_certificate_is_json_able(tmp_path: Path) -> None:
    from polarcad.tools.jsonio import dumps

    certificate = verify.verify_step(polarcad.export_step(_loft(), tmp_path / "a.step"))
    data = certificate.to_dict()
    assert list(data) == ["source", "written", "ok", "topology", "properties", "geometry", "unit", "exact"]
    assert "rewrite.step" not in dumps(data) and "polarcad-verify-" not in dumps(data)  # no temporary path
    assert data["topology"]["counts"] == {"solids": 1, "shells": 1, "faces": 3, "wires": 3, "edges": 3, "vertices": 2}


def test_an_unreadable_file_is_a_step_error(tmp_path: Path) -> None:
    broken = tmp_path / "broken.step"
    broken.write_text("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=FOO(;\nENDSEC;\nEND-ISO-10303-21;\n")
    with pytest.raises(polarcad.StepError, match="broken.step"):
        verify.verify_step(broken)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus) is absent")
def test_every_corpus_file_gets_a_certificate_with_its_reason() -> None:
    found = {}
    for path in sorted(CORPUS.glob("*.st*p")):
        certificate = verify.verify_step(path)
        found[path.name] = certificate
        text = certificate.to_text()
        if path.name in NOT_CERTIFIED:
            assert not certificate.ok, f"{path.name} certifies now: update NOT_CERTIFIED\n{text}"
            assert all(reason in text for reason in NOT_CERTIFIED[path.name]), text
        else:
            assert certificate.ok, f"{path.name} no longer certifies\n{text}"
            for name in ("curves", "surfaces"):  # what certifies: B-splines bit for bit, analytic within the measured 2 ulps
                assert certificate.geometry[name]["largest_ulps"] <= MEASURED_ULPS <= verify.ANALYTIC_ULPS, text
            assert max(certificate.properties["largest"].values(), default=0.0) <= 1e-12, text  # round-off only
    assert len(found) == 19 and sum(certificate.ok for certificate in found.values()) == 19 - len(NOT_CERTIFIED)


def test_two_files_in_different_units_compare_their_sizes(tmp_path: Path) -> None:
    """A file in inches against one in millimetres: the properties scaled, the geometry reported but not held."""
    points = [[0.0, 0.0, 0.0], [25.4, 50.8, 0.0], [76.2, 0.0, 25.4]]
    in_mm = polarcad.export_step(polarcad.BezierCurve(points), tmp_path / "mm.step")
    inches = polarcad.BezierCurve([[x / 25.4 for x in point] for point in points])
    in_inches = polarcad.export_step(inches, tmp_path / "in.step", unit="inch")
    certificate = verify.verify_step(in_mm, in_inches)
    assert certificate.ok and not certificate.exact and certificate.unit == "mm", certificate.to_text()
    assert certificate.properties["largest"]["length"] <= 1e-15
    assert certificate.geometry["curves"]["differ"] == 1  # the numbers differ by the unit: reported
    moved = polarcad.BezierCurve([[x / 25.4 + 1e-6 for x in point] for point in points])
    shifted = polarcad.export_step(moved, tmp_path / "off.step", unit="inch")
    assert not verify.verify_step(in_mm, shifted).ok  # 25.4 nm off: the centroid is 2.5e-7 of the diagonal away


def test_the_rewrite_is_private_and_removed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import tempfile

    private = tmp_path / "temporary"
    private.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(private))
    path = polarcad.export_step(_curves(), tmp_path / "a.step")
    assert verify.verify_step(path).ok and list(private.iterdir()) == []
    broken = tmp_path / "broken.step"
    broken.write_text("ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=FOO(;\nENDSEC;\nEND-ISO-10303-21;\n")
    with pytest.raises(polarcad.StepError) as caught:
        verify.verify_step(broken)
    assert list(private.iterdir()) == [] and str(private) not in str(caught.value)
