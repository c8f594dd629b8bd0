"""Real QGIS under Xvfb: scripts/make_screenshots.py opens sample_project.qgz, replays the sample walk in the dock,
links it to the Temporal Controller, runs pednav:replay from Processing and opens its dialog, and saves the
pictures of docs/gui.md.

Skipped when ``xvfb-run`` or ``qgis`` is missing.  ``python3 scripts/make_screenshots.py --home /home/pednav``
refreshes the committed pictures (docs/screenshot.png for the README, docs/img/*.png).
"""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
PICTURES = [REPO / "docs" / "screenshot.png", *sorted((REPO / "docs" / "img").glob("*.png"))]
MAX_BYTES = 300_000


def test_the_committed_pictures_are_small_and_linked_from_the_docs():
    names = {p.name for p in PICTURES}
    assert {"screenshot.png", "toolbox_help.png", "processing_output.png", "temporal.png"} <= names
    for picture in PICTURES:
        assert 20_000 < picture.stat().st_size < MAX_BYTES, picture
    gui = (REPO / "docs" / "gui.md").read_text(encoding="utf-8")
    for picture in PICTURES:
        assert f"]({picture.relative_to(REPO / 'docs').as_posix()})" in gui, f"docs/gui.md does not show {picture}"


@pytest.mark.slow
def test_make_screenshots_drives_the_sample_project(tmp_path):
    if not shutil.which("xvfb-run") or not shutil.which("qgis"):
        pytest.skip("xvfb-run or qgis is not installed")
    out, home = tmp_path / "img", tmp_path / "home"
    done = subprocess.run([sys.executable, str(REPO / "scripts" / "make_screenshots.py"), "--out", str(out),
                           "--home", str(home), "--particles", "500"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    result = json.loads(done.stdout[done.stdout.index("{"):])
    assert result["ok"]
    for name in ("dock", "toolbox_help", "processing_output", "temporal"):
        assert 20_000 < (out / f"{name}.png").stat().st_size < MAX_BYTES, name
    # the dock wrote where it writes by default, in QGIS's home: the path the pictures show
    assert Path(result["dock_output"]).parent == home.resolve() / "Documents" / "PedNav"
    assert {"trajectory", "tracks", "reference"} <= set(result["layers"])
    assert any(name.startswith("PedNav replay") for name in result["groups"])
    assert {"Sample walks", "Portal graph", "Campus site"} <= set(result["groups"])
    # the dock moved, the Temporal Controller followed to the frame holding that step's time
    begin, end = result["frame_ms"]
    assert begin <= result["linked_step_ms"] <= end
    # pednav:replay's outputs loaded by Processing, styled and temporal through the layer post-processor
    layers = result["processing_layers"]
    assert layers["Filtered trajectory"] == {"renderer": "RuleRenderer", "temporal": True}
    assert layers["Trajectory lines"]["renderer"] == "categorizedSymbol"
