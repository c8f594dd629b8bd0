"""Real QGIS under Xvfb: open sample_project.qgz, replay the sample walk in the dock, take a screenshot.

Skipped when ``xvfb-run`` or ``qgis`` is missing.  The QGIS profile is a
throwaway one (``--profiles-path``) with the checkout linked and enabled as
plugin ``pednav``.  ``PEDNAV_SCREENSHOT=docs/screenshot.png`` also copies the
picture there (that is how the README's screenshot is made).
"""

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
STARTUP = textwrap.dedent('''
    import json, os, traceback
    from qgis.core import QgsApplication, QgsProject
    from qgis.PyQt.QtCore import QTimer
    from qgis.utils import iface, plugins

    OUT = {out!r}
    STATUS = {status!r}
    state = {{}}

    def finish(status):
        with open(STATUS, "w") as fh:
            json.dump(status, fh)
        os._exit(0)  # QGIS 3.22 may crash while tearing down under Xvfb; everything needed is written

    def guard(fn):
        def run():
            try:
                fn()
            except Exception:
                finish({{"ok": False, "error": traceback.format_exc()}})
        return run

    @guard
    def start():
        from qgis.PyQt.QtCore import Qt
        from qgis.PyQt.QtWidgets import QDockWidget

        win = iface.mainWindow()
        win.resize(1680, 1000)
        for panel in win.findChildren(QDockWidget):
            if panel.objectName() in ("Browser", "Browser2"):
                panel.hide()
        dock = plugins["pednav"].show_replay_dock()
        win.resizeDocks([dock], [560], Qt.Horizontal)
        dock.set_inputs(output={gpkg!r}, particles=1500, seed=1)
        dock.advanced_box.setCollapsed(True)
        state["dock"] = dock
        state["task"] = dock.run()
        if state["task"] is None:
            finish({{"ok": False, "error": dock.status.text()}})
            return
        QTimer.singleShot(200, poll)

    @guard
    def poll():
        dock = state["dock"]
        if dock.task is not None:
            QTimer.singleShot(200, poll)
            return
        task = state["task"]
        if task.outcome is None:
            finish({{"ok": False, "error": (task.error or "cancelled") + chr(10) + (task.details or "")}})
            return
        r = task.outcome.result
        upstairs = [i for i, lv in enumerate(r.level) if lv == 1]
        step = upstairs[len(upstairs) // 2] if upstairs else len(r.t) // 2
        dock.follow_check.setChecked(False)
        site = dock.layers["trajectory"].extent().buffered(4.0)
        dock.slider.setValue(step)
        iface.messageBar().clearWidgets()
        iface.mapCanvas().setExtent(site)
        iface.mapCanvas().refresh()
        state["step"] = step
        QTimer.singleShot(2500, shoot)

    @guard
    def shoot():
        iface.mainWindow().grab().save(OUT)
        dock = state["dock"]
        r = state["task"].outcome.result
        finish({{"ok": True, "step": state["step"], "steps": len(r.t), "groups": [
            n.name() for n in QgsProject.instance().layerTreeRoot().children()],
            "stats": {{k: v.get("mean") for k, v in r.stats.items()}},
            "layers": sorted(dock.layers)}})

    def watchdog():
        QgsApplication.primaryScreen().grabWindow(0).save(OUT)
        finish({{"ok": False, "error": "no result after 150 s (a dialog open?); see the screenshot " + OUT}})

    QTimer.singleShot(150000, watchdog)
    QTimer.singleShot(2000, start)
''')


def _venv_site():
    site = sorted((REPO / ".venv" / "lib").glob("python3*/site-packages"))
    return str(site[0]) if site else ""


@pytest.mark.slow
def test_sample_project_replay_screenshot(tmp_path):
    xvfb, qgis = shutil.which("xvfb-run"), shutil.which("qgis")
    if not xvfb or not qgis:
        pytest.skip("xvfb-run or qgis is not installed")
    profiles = tmp_path / "profiles"
    plugins = profiles / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    (plugins / "pednav").symlink_to(REPO, target_is_directory=True)
    ini = profiles / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    ini.parent.mkdir(parents=True)
    ini.write_text("[PythonPlugins]\npednav=true\n\n[qgis]\ncheckVersion=false\nshowTips=false\n"
                   "showTips322=false\nallowVersionCheck=false\n[core]\nNewsFeed\\httpsfeedqgisorg\\disabled=true\n")
    png, status, gpkg = tmp_path / "screenshot.png", tmp_path / "status.json", tmp_path / "replay.gpkg"
    code = tmp_path / "startup.py"
    code.write_text(STARTUP.format(out=str(png), status=str(status), gpkg=str(gpkg)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in (_venv_site(), os.environ.get("PYTHONPATH")) if p),
               XDG_RUNTIME_DIR=str(tmp_path), QGIS_CUSTOM_CONFIG_PATH=str(profiles),
               OGR_SQLITE_JOURNAL="DELETE")  # no -wal/-shm left beside the sample GeoPackage by os._exit
    env.pop("QT_QPA_PLATFORM", None)
    checkout = tmp_path / "checkout"  # a copy: QGIS touches the GeoPackage header, and paths must be relative
    shutil.copytree(REPO / "resources" / "sample", checkout / "resources" / "sample")
    shutil.copyfile(REPO / "sample_project.qgz", checkout / "sample_project.qgz")
    cmd = [xvfb, "-a", "-s", "-screen 0 1680x1000x24", qgis, "--nologo", "--noversioncheck",
           "--profiles-path", str(profiles), "--project", str(checkout / "sample_project.qgz"), "--code", str(code)]
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=200)
    assert status.exists(), f"QGIS ended without a status ({done.returncode}):\n{done.stderr[-3000:]}"
    result = json.loads(status.read_text())
    assert result["ok"], result.get("error")
    assert png.exists() and png.stat().st_size > 50_000
    assert {"trajectory", "tracks", "reference"} <= set(result["layers"])
    assert any(name.startswith("PedNav replay") for name in result["groups"])
    assert {"Sample walks", "Portal graph", "Campus site"} <= set(result["groups"])
    target = os.environ.get("PEDNAV_SCREENSHOT")
    if target:
        shutil.copyfile(png, REPO / target)
        print(f"screenshot copied to {target}", file=sys.stderr)
