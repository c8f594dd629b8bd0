"""Runs inside QGIS Desktop (``qgis --code``) for scripts/make_screenshots.py: opens nothing itself (QGIS was
started on the sample project), drives PedNav as a user would and grabs the windows.

1. the replay dock after a replay of the sample walk, on the first floor (the README's picture);
2. the same with the Temporal Controller open, both at one time step (the dock moved, the controller followed);
3. ``pednav:replay`` run from Processing (``processing.runAndLoadResults``): its outputs styled by the layer
   post-processor, the dock closed;
4. the ``pednav:replay`` dialog of the toolbox with its help.

Its settings come from the JSON file named by ``PEDNAV_SCREENSHOTS``; it writes there a status (``"ok"``, what was
shown) and exits QGIS.
"""

import json
import os
import traceback
from pathlib import Path

from qgis.core import QgsApplication, QgsProject, QgsTemporalNavigationObject
from qgis.PyQt.QtCore import Qt, QTimer
from qgis.PyQt.QtWidgets import QDockWidget, QSplitter
from qgis.utils import iface, plugins

SETTINGS = json.loads(Path(os.environ["PEDNAV_SCREENSHOTS"]).read_text(encoding="utf-8"))
SHOTS = {name: Path(path) for name, path in SETTINGS["shots"].items()}
STATUS = Path(SETTINGS["status"])
SETTLE_MS = 2500  # canvas rendering and plots after a change
state = {"status": {"ok": False}}


def finish(**status):
    state["status"].update(status)
    STATUS.write_text(json.dumps(state["status"], indent=1), encoding="utf-8")
    os._exit(0)  # QGIS 3.22 may crash while tearing down under Xvfb; everything needed is written


def later(ms, fn):
    """Call ``fn`` after ``ms`` in the event loop; an exception ends the session with its traceback."""
    def run():
        try:
            fn()
        except Exception:  # noqa: BLE001 - reported in the status file
            finish(ok=False, error=traceback.format_exc())
    QTimer.singleShot(ms, run)


def panel(class_name):
    """The main window's dock widget of C++ class ``class_name``."""
    return next((p for p in iface.mainWindow().findChildren(QDockWidget)
                 if p.metaObject().className() == class_name), None)


def start():
    win = iface.mainWindow()
    win.resize(*SETTINGS["size"])
    for browser in win.findChildren(QDockWidget):
        if browser.objectName() in ("Browser", "Browser2"):
            browser.hide()
    dock = plugins["pednav"].show_replay_dock()
    win.resizeDocks([dock], [560], Qt.Horizontal)
    dock.set_inputs(particles=SETTINGS["particles"], seed=SETTINGS["seed"])  # output: the dock's own proposal
    dock.advanced_box.setCollapsed(True)
    state["dock"], state["task"] = dock, dock.run()
    if state["task"] is None:
        finish(ok=False, error=dock.status.text())
    later(200, wait_for_replay)


def wait_for_replay():
    dock, task = state["dock"], state["task"]
    if dock.task is not None:
        later(200, wait_for_replay)
        return
    if task.outcome is None:
        finish(ok=False, error=(task.error or "cancelled") + "\n" + (task.details or ""))
    r = task.outcome.result
    upstairs = [i for i, level in enumerate(r.level) if level == 1]
    step = upstairs[len(upstairs) // 2] if upstairs else len(r.t) // 2
    dock.follow_check.setChecked(False)
    dock.slider.setValue(step)
    iface.messageBar().clearWidgets()
    iface.mapCanvas().setExtent(dock.layers["trajectory"].extent().buffered(4.0))  # the dock's metric CRS = the map's
    iface.mapCanvas().refresh()
    state["extent"] = iface.mapCanvas().extent()
    state["status"].update(step=step, steps=len(r.t), dock_output=task.outcome.output, layers=sorted(dock.layers),
                           stats={k: v.get("mean") for k, v in r.stats.items()},
                           groups=[n.name() for n in QgsProject.instance().layerTreeRoot().children()])
    later(SETTLE_MS, shoot_dock)


def shoot_dock():
    iface.mainWindow().grab().save(str(SHOTS["dock"]))
    controller = panel("QgsTemporalControllerDockWidget")
    if controller is None:
        finish(ok=False, error="no Temporal Controller panel in this QGIS")
    controller.show()
    controller.raise_()
    dock = state["dock"]
    step = state["status"]["step"] + 25  # the dock moves, the controller follows
    dock.slider.setValue(step)
    navigation = iface.mapCanvas().temporalController()
    frame = navigation.dateTimeRangeForFrameNumber(navigation.currentFrameNumber())
    step_time = dock.temporal.step_ms[step]
    state["status"].update(linked_step=step, linked_step_ms=int(step_time), frame_ms=[
        frame.begin().toMSecsSinceEpoch(), frame.end().toMSecsSinceEpoch()])
    later(SETTLE_MS, shoot_temporal)


def shoot_temporal():
    iface.mainWindow().grab().save(str(SHOTS["temporal"]))
    import processing

    dock = state["dock"]
    panel("QgsTemporalControllerDockWidget").hide()
    iface.mapCanvas().temporalController().setNavigationMode(QgsTemporalNavigationObject.NavigationOff)
    dock.close()  # takes the replay's canvas items and level filter off the map
    root = QgsProject.instance().layerTreeRoot()
    for group in root.children():
        if group.name().startswith("PedNav replay"):
            group.setItemVisibilityChecked(False)
    edges = next(layer for layer in QgsProject.instance().mapLayers().values() if layer.name() == "graph edges")
    folder = Path(state["status"]["dock_output"]).parent
    outputs = [folder / "toolbox_trajectory.gpkg", folder / "toolbox_lines.gpkg"]
    processing.runAndLoadResults("pednav:replay", {
        "TRACE": dock.trace_widget.filePath(), "EDGES": edges.id(), "PARTICLES": SETTINGS["particles"],
        "SEED": SETTINGS["seed"], "OUTPUT_TRAJECTORY": str(outputs[0]), "OUTPUT_LINES": str(outputs[1])})
    loaded = [layer for layer in QgsProject.instance().mapLayers().values()
              if layer.source().split("|")[0] in {str(path) for path in outputs}]
    if not loaded:
        finish(ok=False, error=f"pednav:replay loaded none of {outputs}")
    state["status"]["processing_layers"] = {
        layer.name(): {"renderer": layer.renderer().type(), "temporal": layer.temporalProperties().isActive()}
        for layer in loaded if layer is not None}
    iface.messageBar().clearWidgets()
    iface.mapCanvas().setExtent(state["extent"])  # the walk, as in the first picture
    iface.mapCanvas().refresh()
    later(SETTLE_MS, shoot_processing_output)


def shoot_processing_output():
    iface.mainWindow().grab().save(str(SHOTS["processing_output"]))
    import processing

    dock = state["dock"]
    dialog = processing.createAlgorithmDialog("pednav:replay", {
        "TRACE": dock.trace_widget.filePath(), "EDGES": dock.edges_combo.currentLayer().id()})
    width, height = SETTINGS["dialog_size"]
    dialog.resize(width, height)
    dialog.show()
    for splitter in dialog.findChildren(QSplitter)[:1]:  # parameters | help: give the help room
        splitter.setSizes([width * 11 // 20, width * 9 // 20])
    state["dialog"] = dialog
    later(SETTLE_MS // 2, shoot_toolbox_help)


def shoot_toolbox_help():
    state["dialog"].grab().save(str(SHOTS["toolbox_help"]))
    state["dialog"].close()
    finish(ok=True)


def watchdog():
    QgsApplication.primaryScreen().grabWindow(0).save(str(STATUS.with_suffix(".png")))
    finish(ok=False, error=f"not done after {SETTINGS['timeout']} s (a dialog open?); see {STATUS.with_suffix('.png')}")


QTimer.singleShot(int(SETTINGS["timeout"] * 1000), watchdog)
later(2000, start)
