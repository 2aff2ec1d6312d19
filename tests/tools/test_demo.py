"""The demo end to end, through the real command: every model, lossless STEP, validation, the report."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("OCP")
pytest.importorskip("matplotlib")
pytest.importorskip("trimesh")

import polarcad
from polarcad.examples import load_models

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def demo(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("demo")
    # Run from another folder than the clone: the models ship inside the package, and the other
    # stack's environment is found next to the package's source folder.
    command = [sys.executable, "-m", "polarcad", "demo", "--out", str(out)]
    result = subprocess.run(command, capture_output=True, text=True, cwd=out, timeout=900, check=False)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    assert "P_1 = F[0, 1] = (1, 7/2)" in result.stdout and "verdict: clean" in result.stdout
    return out


def test_every_model_is_exported_reimported_and_validated(demo: Path) -> None:
    data = json.loads((demo / "report.json").read_text())
    built = {entry["module"]: entry for entry in data["models"]}
    assert set(built) == set(load_models())  # both stacks' models: the other one built in its own environment
    for name, entry in built.items():
        assert entry["validation"]["verdict"] == "clean", (name, entry["validation"]["findings"])
        curves = polarcad.import_step(demo / f"{name}.step")
        assert len(curves) == entry["curves"] > 0
        assert entry["validation"]["reals"]["longest"] >= 16  # lossless: 17 significant digits
    assert data["combined"]["verdict"] == "clean"
    glyph = built["glyph"]["mesh_comparison"]
    assert glyph["hausdorff"] <= 0.01 * glyph["size"]


def test_the_report_embeds_plots_and_the_preview_opens(demo: Path) -> None:
    import trimesh

    page = (demo / "report.html").read_text()
    assert page.count("data:image/svg+xml;base64,") >= 2 + 2 * len(load_models())  # the lecture's two, each model's two
    assert page.count("data:image/png;base64,") >= len(load_models())  # a picture of each part
    assert "<?xml" not in page and "<!DOCTYPE svg" not in page and "<svg" not in page  # plots are images, not inline XML
    assert "<pre>power form: degree 2" in page and "pass limit is 64 eps * S" in page
    assert page.count("<details><summary>every edge (") == len(load_models())
    for name in load_models():
        assert name in page
    scene = trimesh.load(demo / "preview.glb", file_type="glb")
    assert len(scene.geometry) >= 2
    assert (demo / "trimmed-curves.step").read_text().startswith("ISO-10303-21;")


def test_the_lecture_model_round_trips_bit_for_bit(demo: Path) -> None:
    from polarcad.examples.lecture import LECTURE_INTERVAL, lecture_curves

    curves = polarcad.import_step(demo / "lecture_curves.step")
    expected = []
    for curve in lecture_curves().values():
        expected += [curve, curve.segment(*LECTURE_INTERVAL)]
    for read, original in zip(curves, expected, strict=True):
        exported = polarcad.from_occt(polarcad.to_occt(original))  # float64, embedded in 3D
        assert read.points.tobytes() == exported.points.tobytes()


def test_the_surface_models_show_their_surface_patch_grid_and_iso_curves(demo: Path) -> None:
    data = json.loads((demo / "report.json").read_text())
    panel = next(entry for entry in data["models"] if entry["module"] == "panel")
    faces = {"faces": 6, "faces_read_back_bit_for_bit": True, "faces_validation": "clean", "exit_code": 0}
    assert panel["surface"] == {"degrees": [3, 3], "rational": True, "patches": 24, **faces} and panel["curves"] == 7
    assert panel["validation"]["verdict"] == "clean"
    assert (demo / "panel-surface.png").read_bytes()[:4] == b"\x89PNG"
    assert (demo / "panel-part.step").read_text().count("ADVANCED_FACE") == 6  # the six faces, written losslessly
    page = (demo / "report.html").read_text()
    assert 'alt="panel-surface"' in page and "panel (panel.py, any)" in page
    blade = next(entry for entry in data["models"] if entry["module"] == "turbine_blade")
    assert blade["surface"] == {"degrees": [5, 4], "rational": False, "patches": 6, **faces} and 'alt="turbine_blade-surface"' in page
    assert "6 faces in panel-part.step, their surfaces read back bit for bit; validation with face-boundary: clean." in page


def test_a_model_of_an_absent_stack_is_skipped_with_a_line(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    from polarcad.tools import demo as demo_module

    monkeypatch.setenv("POLARCAD_NOSTACK_PYTHON", str(tmp_path / "no" / "python"))
    lines: list[str] = []
    assert demo_module._model_summary("widget", "nostack", tmp_path, None, lines.append) is None
    assert lines == [
        "skipped the widget model: it needs nostack, which is not installed here, and no nostack environment "
        "was found (set POLARCAD_NOSTACK_PYTHON to its Python)"
    ]


def _chromium() -> str | None:
    """A Chromium the test can drive: Playwright's own, else the system's (Debian's ``chromium``)."""
    import shutil

    return next((found for name in ("chromium", "chromium-browser", "google-chrome") if (found := shutil.which(name))), None)


@pytest.mark.parametrize("width", [1280, 800])
def test_the_report_in_a_real_browser_loads_every_image_and_overflows_nothing(demo: Path, width: int) -> None:
    sync = pytest.importorskip("playwright.sync_api", reason="the browser test needs the 'browser' extra (playwright)")
    executable = _chromium()
    with sync.sync_playwright() as playwright:
        try:
            browser = playwright.chromium.launch(executable_path=executable, args=["--no-sandbox"])
        except sync.Error as error:  # no browser can be installed here: Playwright's download is not reachable
            pytest.skip(f"no Chromium to drive ({executable or 'none on PATH'}): {str(error).splitlines()[0]}")
        try:
            page = browser.new_page(viewport={"width": width, "height": 900})
            page.goto((demo / "report.html").as_uri())
            found = page.evaluate(
                """() => {
                  const broken = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.alt);
                  const width = document.documentElement.clientWidth;
                  const wide = [...document.querySelectorAll('body *')]
                    .filter(e => e.getBoundingClientRect().right > width + 1 && !e.closest('table, pre'))
                    .map(e => e.tagName + ' ' + (e.getAttribute('alt') || e.textContent.slice(0, 40)));
                  return {images: document.images.length, broken, wide, scroll: document.documentElement.scrollWidth, width};
                }"""
            )
        finally:
            browser.close()
    assert found["images"] >= 3 * len(load_models()) + 2 and found["broken"] == [], found
    assert found["wide"] == [] and found["scroll"] <= found["width"], found  # wide tables and code scroll inside themselves
