"""The replay dock driven like a user would: inputs, Run in a QgsTask, slider, plots, level filter,
cancel, never overwriting, errors in the message bar, and the styled GeoPackage layers it adds."""

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "resources" / "sample"
WALK = SAMPLE / "walks" / "campus_tour"


def wait_until(predicate, timeout=120.0):
    from qgis.PyQt.QtCore import QCoreApplication

    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for the replay task")
        QCoreApplication.processEvents()
        time.sleep(0.01)


@pytest.fixture()
def project():
    from qgis.core import QgsProject

    yield QgsProject.instance()
    QgsProject.instance().clear()


@pytest.fixture()
def edges(project, tmp_path_factory):
    import shutil

    from qgis.core import QgsVectorLayer

    gpkg = tmp_path_factory.mktemp("site") / "campus.gpkg"  # QGIS touches the header of what it opens
    shutil.copyfile(SAMPLE / "campus.gpkg", gpkg)
    layer = QgsVectorLayer(f"{gpkg}|layername=edges", "edges", "ogr")
    assert layer.isValid(), "resources/sample/campus.gpkg (make_sample_project.py) is missing"
    project.addMapLayer(layer)
    return layer


@pytest.fixture()
def dock(plugin, qgis_iface):
    d = plugin.show_replay_dock()
    d.stop()
    d.level_check.setChecked(True)  # its default (a test may untick it; the dock lives as long as the plugin)
    yield d
    d.cancel()
    if d.task is not None:
        wait_until(lambda: d.task is None, 30)


def drawn(layer):
    """(id, level_from, level_to) of the features ``layer``'s renderer draws."""
    from qgis.core import QgsExpressionContextUtils, QgsRenderContext

    context = QgsRenderContext()
    context.expressionContext().appendScopes(QgsExpressionContextUtils.globalProjectLayerScopes(layer))
    renderer = layer.renderer().clone()
    renderer.startRender(context, layer.fields())
    shown = {(f.id(), f["level_from"], f["level_to"]) for f in layer.getFeatures()
             if renderer.willRenderFeature(f, context)}
    renderer.stopRender(context)
    return shown


def run_and_wait(dock):
    task = dock.run()
    assert task is not None, dock.status.text()
    wait_until(lambda: dock.task is None)
    return task


def test_replay_adds_styled_temporal_layers_and_scrubs(dock, edges, project, tmp_path):
    from qgis.core import QgsRuleBasedRenderer
    from qgis.PyQt.QtCore import QCoreApplication

    out = tmp_path / "tour.gpkg"
    dock.set_inputs(trace=WALK, edges=edges, output=out, particles=300, seed=3, height=1.75)
    task = run_and_wait(dock)
    assert task.outcome is not None, task.error
    result = task.outcome.result
    n = len(result.t)
    assert n > 200 and out.exists()

    group = project.layerTreeRoot().findGroup(f"PedNav replay — {task.outcome.trace_name} (tour)")
    assert group is not None
    names = {node.layer().name() for node in group.findLayers()}
    assert {"trajectory", "tracks", "pdr", "reference", "errors", "statistics"} <= names
    traj = dock.layers["trajectory"]
    assert traj.featureCount() == n
    assert isinstance(traj.renderer(), QgsRuleBasedRenderer)  # trajectory.qml: graduated error
    assert traj.temporalProperties().isActive()
    errors = np.array([f["error"] for f in traj.getFeatures()], dtype=float)
    np.testing.assert_allclose(errors, result.error["graph"], atol=1e-6)
    kinds = sorted(f["kind"] for f in dock.layers["tracks"].getFeatures())
    assert kinds == ["filtered", "pdr", "reference"]
    stats = {f["run"]: f["mean"] for f in dock.layers["statistics"].getFeatures()}
    assert stats["filtered"] == pytest.approx(result.stats["graph"]["mean"])
    assert stats["pdr"] == pytest.approx(result.stats["pdr"]["mean"])

    # slider → canvas items and plot cursor at that step
    dock.slider.setValue(120)
    QCoreApplication.processEvents()
    from qgis.core import QgsCoordinateTransform, QgsPointXY

    from pednav.plugin.replay_results import crs_of

    to_canvas = QgsCoordinateTransform(crs_of(result), dock.canvas.mapSettings().destinationCrs(), project)
    expected = to_canvas.transform(QgsPointXY(float(result.x[120]), float(result.y[120])))
    centre = dock.overlay.estimate.center()
    assert (centre.x(), centre.y()) == pytest.approx((expected.x(), expected.y()), abs=1e-6)
    assert dock.overlay.cloud.numberOfVertices() > 0
    assert dock.plots.cursors[0].get_xdata()[0] == pytest.approx(result.t[120] - result.t[0])
    assert "step 121/" in dock.step_label.text()

    # a click on the error plot moves the slider to the nearest step
    from matplotlib.backend_bases import MouseEvent

    target = 40
    ax = dock.plots.ax_error
    px, py = ax.transData.transform((result.t[target] - result.t[0], 1.0))
    event = MouseEvent("button_press_event", dock.plots, px, py, button=1)
    dock.plots.callbacks.process("button_press_event", event)
    QCoreApplication.processEvents()
    assert abs(dock.slider.value() - target) <= 1

    # level filter: on the first floor the graph layer draws level 1 only, restored when unticked
    upstairs = int(np.flatnonzero(result.level == 1)[0])
    every_edge = {(f.id(), f["level_from"], f["level_to"]) for f in edges.getFeatures()}
    dock.slider.setValue(upstairs)
    shown = drawn(edges)
    assert shown and all(1.0 in (low, high) for _, low, high in shown) and shown < every_edge
    dock.level_check.setChecked(False)
    assert drawn(edges) == every_edge

    # play advances the slider
    dock.slider.setValue(0)
    dock.speed_combo.setCurrentIndex(dock.speed_combo.count() - 1)
    dock.play_button.setChecked(True)
    wait_until(lambda: dock.slider.value() > 5, 10)
    dock.play_button.setChecked(False)


def test_rerun_never_overwrites_and_cancel_leaves_nothing(dock, edges, project, tmp_path):
    first = tmp_path / "walk.gpkg"
    dock.set_inputs(trace=WALK, edges=edges, output=first, particles=200, seed=1)
    run_and_wait(dock)
    stamp = first.stat().st_mtime_ns
    proposed = Path(dock.output_widget.filePath())
    assert proposed != first and not proposed.exists() and proposed.parent == tmp_path

    groups_before = len(project.layerTreeRoot().children())
    task = dock.run()
    assert task is not None
    dock.cancel()
    wait_until(lambda: dock.task is None)
    assert task.was_cancelled and task.outcome is None
    assert "cancelled" in dock.status.text().lower()
    assert not proposed.exists()
    assert not list(tmp_path.glob(".*.part.gpkg"))
    assert len(project.layerTreeRoot().children()) == groups_before
    assert first.stat().st_mtime_ns == stamp

    # an existing file is only replaced after asking; "save as new" writes elsewhere
    dock.output_widget.setFilePath(str(first))
    dock._ask_overwrite = lambda path, fresh: "new"
    run_and_wait(dock)
    assert first.stat().st_mtime_ns == stamp
    assert (tmp_path / "walk_2.gpkg").exists()
    dock.output_widget.setFilePath(str(first))
    dock._ask_overwrite = lambda path, fresh: None
    assert dock.run() is None and first.stat().st_mtime_ns == stamp


def test_closing_the_dock_or_the_project_cancels(dock, edges, project, tmp_path):
    dock.set_inputs(trace=WALK, edges=edges, output=tmp_path / "a.gpkg", particles=2000, seed=1)
    task = dock.run()
    dock.close()
    wait_until(lambda: dock.task is None)
    assert task.was_cancelled and not (tmp_path / "a.gpkg").exists()

    dock.show()
    dock.set_inputs(output=tmp_path / "b.gpkg")
    task = dock.run()
    project.clear()
    wait_until(lambda: dock.task is None)
    assert task.was_cancelled and not (tmp_path / "b.gpkg").exists()


def test_errors_reach_the_message_bar(dock, edges, qgis_iface, tmp_path):
    bad = tmp_path / "not_a_trace.csv"
    bad.write_text("hello,world\n1,2\n")
    dock.set_inputs(trace=bad, edges=edges, output=tmp_path / "x.gpkg")
    task = run_and_wait(dock)
    assert task.outcome is None and not task.was_cancelled
    assert "unknown trace format" in task.error
    assert "unknown trace format" in dock.status.text()
    assert not (tmp_path / "x.gpkg").exists()

    dock.set_inputs(trace=tmp_path / "missing.csv")
    assert dock.run() is None
    assert "trace not found" in dock.status.text()


def test_the_dock_and_the_temporal_controller_move_together(dock, edges, project, tmp_path):
    from qgis.core import QgsTemporalNavigationObject
    from qgis.PyQt.QtCore import QCoreApplication

    from pednav.plugin.replay_results import step_datetimes

    navigation = QgsTemporalNavigationObject(dock.canvas)
    dock.canvas.setTemporalController(navigation)  # what QGIS Desktop gives its canvas
    dock.set_inputs(trace=WALK, edges=edges, output=tmp_path / "linked.gpkg", particles=100, seed=1, height=1.75)
    task = run_and_wait(dock)
    result = task.outcome.result
    when = [d.toMSecsSinceEpoch() for d in step_datetimes(result.t, task.outcome.t0_unix)]
    extent = navigation.temporalExtents()
    assert extent.begin().toMSecsSinceEpoch() == when[0] and extent.end().toMSecsSinceEpoch() >= when[-1]
    assert navigation.temporalRangeCumulative()  # the trajectory layer shows the walk so far, as the dock's tracks

    # dock → controller: the current frame holds the step's time
    dock.slider.setValue(120)
    QCoreApplication.processEvents()
    frame = navigation.dateTimeRangeForFrameNumber(navigation.currentFrameNumber())
    assert frame.begin().toMSecsSinceEpoch() <= when[120] <= frame.end().toMSecsSinceEpoch()

    # controller → dock: the slider goes to the last step at or before the end of the controller's range
    navigation.setCurrentFrameNumber(navigation.currentFrameNumber() + 30)
    QCoreApplication.processEvents()
    end = navigation.dateTimeRangeForFrameNumber(navigation.currentFrameNumber()).end().toMSecsSinceEpoch()
    i = dock.slider.value()
    assert when[i] <= end and (i == len(when) - 1 or when[i + 1] > end) and i > 120


# GUI = batch: the dock's run path (form → QgsTask → GeoPackage) and pednav:replay (processing.run, and qgis_process
# on the command line) give the same trajectory for the sample walk with the same seed, every other setting at its
# default — so no widget changes a default (vanish_likelihood 1e-8 once ran as 0 in the GUI).
TRACE = WALK / "trace.json"
PARTICLES, SEED = 300, 5
FIELDS = ("step", "level", "spread", "edge", "k", "beta_deg", "alpha", "neff", "resampled", "recovered",
          "error", "error_pdr")


def trajectory(path, layer=None):
    """Step → (x, y, fields) of a trajectory layer, positions in the sample's UTM 30N (the dock writes its metric
    CRS, the batch the graph layer's: WGS 84 here)."""
    from qgis.core import QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsProject, QgsVectorLayer

    source = f"{path}|layername={layer}" if layer else str(path)
    lyr = QgsVectorLayer(source, "trajectory", "ogr")
    assert lyr.isValid(), source
    to_crs = QgsCoordinateTransform(lyr.crs(), QgsCoordinateReferenceSystem("EPSG:32630"), QgsProject.instance())
    rows = {}
    for f in lyr.getFeatures():
        point = to_crs.transform(f.geometry().asPoint())
        rows[f["step"]] = (point.x(), point.y(), tuple(f[n] for n in FIELDS))
    return rows


def batch_replay(how, edges, out):
    if how == "processing.run":
        import processing
        from qgis.core import QgsProcessingContext, QgsProcessingFeedback

        processing.run("pednav:replay", {"TRACE": str(TRACE), "EDGES": edges.source(), "PARTICLES": PARTICLES,
                                         "SEED": SEED, "OUTPUT_TRAJECTORY": str(out)},
                       context=QgsProcessingContext(), feedback=QgsProcessingFeedback())
    else:
        env = dict(os.environ, PEDNAV_VENV=os.environ.get("PEDNAV_VENV", str(Path(sys.executable).parents[1])))
        done = subprocess.run([str(REPO / "scripts" / "qgis-process"), "run", "pednav:replay", "--",
                               f"TRACE={TRACE}", f"EDGES={edges.source()}", f"PARTICLES={PARTICLES}", f"SEED={SEED}",
                               f"OUTPUT_TRAJECTORY={out}"], capture_output=True, text=True, timeout=300, env=env)
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    return trajectory(out)


@pytest.mark.parametrize("how", ["processing.run", pytest.param("qgis_process", marks=pytest.mark.slow)])
def test_dock_and_batch_replays_are_identical(how, dock, edges, tmp_path):
    dock.set_inputs(trace=TRACE, edges=edges, output=tmp_path / "dock.gpkg", particles=PARTICLES, seed=SEED)
    task = run_and_wait(dock)
    assert task.outcome is not None, task.error
    gui = trajectory(tmp_path / "dock.gpkg", "trajectory")
    batch = batch_replay(how, edges, tmp_path / "batch.gpkg")
    assert len(gui) == len(task.outcome.result.t) > 300
    assert sorted(gui) == sorted(batch)
    for step, (x, y, values) in gui.items():
        bx, by, batch_values = batch[step]
        assert abs(x - bx) < 1e-6 and abs(y - by) < 1e-6, f"step {step}: dock ({x}, {y}) vs {how} ({bx}, {by})"
        assert values == batch_values, f"step {step}: {dict(zip(FIELDS, values))} vs {dict(zip(FIELDS, batch_values))}"


def test_the_level_filter_leaves_the_replay_inputs_whole(dock, edges, tmp_path):
    """The dock's *Current level only* once set the graph layer's subset string: the next dock replay, and
    pednav:replay given that layer, then ran on the shown level's edges only (97 of the sample's 126) and gave
    another trajectory (y .4116 instead of .2898 at step 0) for the same inputs and seed."""
    count, source = edges.featureCount(), edges.source()
    runs = []
    for name in ("first", "second"):
        dock.set_inputs(trace=TRACE, edges=edges, output=tmp_path / f"{name}.gpkg", particles=PARTICLES, seed=SEED)
        task = run_and_wait(dock)
        assert task.outcome is not None, task.error
        assert dock.level_check.isChecked() and dock.level_filter.level is not None  # the filter is on
        assert (edges.featureCount(), edges.source(), edges.subsetString()) == (count, source, "")
        runs.append(trajectory(tmp_path / f"{name}.gpkg", "trajectory"))
    assert runs[0] == runs[1]


def test_the_level_rule_wraps_renderers_and_labels(qgis_app):
    from qgis.core import (
        QgsExpressionContextUtils,
        QgsFeature,
        QgsGeometry,
        QgsPalLayerSettings,
        QgsPointXY,
        QgsProperty,
        QgsRenderContext,
        QgsRuleBasedLabeling,
        QgsVectorLayer,
        QgsVectorLayerSimpleLabeling,
    )

    from pednav.plugin.replay_canvas import labeling_showing, level_expression, renderer_showing

    layer = QgsVectorLayer("Point?field=level:string&field=name:string", "pois", "memory")
    features = []
    for i, level in enumerate(["0", "1", "0;1", "2"]):
        f = QgsFeature(layer.fields())
        f.setAttributes([level, f"p{i}"])
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(i, 0)))
        features.append(f)
    layer.dataProvider().addFeatures(features)
    expression = level_expression(layer, 1.0)
    renderer = renderer_showing(layer.renderer(), expression)
    context = QgsRenderContext()
    context.expressionContext().appendScopes(QgsExpressionContextUtils.globalProjectLayerScopes(layer))
    renderer.startRender(context, layer.fields())
    assert [f["level"] for f in layer.getFeatures() if renderer.willRenderFeature(f, context)] == ["1", "0;1"]
    renderer.stopRender(context)

    settings = QgsPalLayerSettings()
    settings.fieldName = "name"
    shown = labeling_showing(QgsVectorLayerSimpleLabeling(settings), expression)
    assert shown.settings().dataDefinedProperties().property(QgsPalLayerSettings.Show).asExpression() == expression
    properties = settings.dataDefinedProperties()
    properties.setProperty(QgsPalLayerSettings.Show, QgsProperty.fromExpression('"name" <> \'p3\''))
    settings.setDataDefinedProperties(properties)
    both = labeling_showing(QgsVectorLayerSimpleLabeling(settings), expression)
    assert both.settings().dataDefinedProperties().property(QgsPalLayerSettings.Show).asExpression() == \
        f"(\"name\" <> 'p3') AND ({expression})"  # the layer's own rule is kept
    root = QgsRuleBasedLabeling.Rule(None)
    root.appendChild(QgsRuleBasedLabeling.Rule(QgsPalLayerSettings(settings)))
    ruled = labeling_showing(QgsRuleBasedLabeling(root), expression)
    assert [r.filterExpression() for r in ruled.rootRule().children()] == [expression]
