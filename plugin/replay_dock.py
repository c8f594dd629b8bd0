"""The replay dock: pick a trace and a graph, run the particle filter in the background, then scrub
through the walk on the map with its plots (SPEC §12).

Inputs: trace file (any format PedNav reads), edges layer of a PedNav graph,
optional POI layer + motion model (POI resets), optional reference file,
optional scenes layer (surface-filter baseline), user height, particle count,
seed, and the advanced filter parameters.  Results go to a GeoPackage (a new
name by default; an existing file is only overwritten after asking) loaded
into the project in a group, styled, with time fields for the temporal
controller.
"""

import contextlib
import math
from dataclasses import fields
from pathlib import Path

import numpy as np
from qgis.core import Qgis, QgsApplication, QgsMapLayerProxyModel, QgsMessageLog, QgsProject, QgsRectangle
from qgis.gui import (
    QgsCollapsibleGroupBox,
    QgsDockWidget,
    QgsDoubleSpinBox,
    QgsFileWidget,
    QgsMapLayerComboBox,
    QgsSpinBox,
)
from qgis.PyQt.QtCore import QStandardPaths, Qt, QTimer
from qgis.PyQt.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSlider,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from ..core.filter.params import PARAMETER_HELP, FilterParams
from ..processing.widgets import decimals_for
from . import replay_results, styling
from .replay_canvas import LevelFilter, ReplayOverlay
from .replay_plots import ReplayPlots
from .replay_task import ReplayJob, ReplayTask
from .temporal_link import TemporalLink

SPEEDS = (1, 2, 5, 10, 20, 50)
TICK_MS = 100


def default_poi_radius():
    """R of the POI detection module (core.motion.detection.DetectionParams)."""
    from ..core.motion.detection import DetectionParams

    return DetectionParams().radius_m


def default_output_folder():
    """Where new results go by default: ``<Documents>/PedNav``."""
    docs = QStandardPaths.writableLocation(QStandardPaths.DocumentsLocation) or str(Path.home())
    return Path(docs) / "PedNav"


class ReplayDock(QgsDockWidget):
    """Inputs, Run/Cancel, then playback controls and plots of the last replay."""

    def __init__(self, iface, parent=None):
        super().__init__("PedNav replay", parent)
        self.setObjectName("PedNavReplayDock")
        self.iface = iface
        self.canvas = iface.mapCanvas()
        self.temporal = TemporalLink(self.canvas, self.show_step)
        self.task = None
        self.outcome = None
        self.layers = {}
        self.output_auto = True
        self.overlay = ReplayOverlay(self.canvas)
        self.level_filter = LevelFilter()
        self.play_time = 0.0
        self.timer = QTimer(self)
        self.timer.setInterval(TICK_MS)
        self.timer.timeout.connect(self._tick)
        self._build()
        QgsProject.instance().cleared.connect(self._project_cleared)
        QgsProject.instance().readProject.connect(lambda *_: self.prefill_from_project())
        self.prefill_from_project()

    # ---------------------------------------------------------------- UI
    def _build(self):
        """The dock's panels, top to bottom: inputs, filter parameters, output and run, playback."""
        body = QWidget()
        layout = QVBoxLayout(body)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self._inputs_panel())
        layout.addWidget(self._parameters_panel())
        self._add_run_panel(layout)
        layout.addWidget(self._playback_panel(), 1)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        scroll.setMinimumWidth(440)
        self.setWidget(scroll)
        self.reset_parameters()

    def _inputs_panel(self):
        """Trace, graph, POIs, model, reference, scenes, then walker and run size."""
        self.inputs_box = QgsCollapsibleGroupBox(self.tr("Inputs"))
        form = QFormLayout(self.inputs_box)
        self.trace_widget = QgsFileWidget()
        self.trace_widget.setFilter("Traces (*.csv *.txt *.json *.gpx *.log);;All files (*)")
        self.trace_widget.setToolTip(self.tr("A walk in any format PedNav reads: PedNav CSV (file, or trace.json of a "
                                     "folder), IPIN logfile, Microsoft indoor competition, per-sensor CSV "
                                     "folder, GPX."))
        self.trace_widget.fileChanged.connect(self._trace_changed)
        form.addRow(self.tr("Trace"), self.trace_widget)
        self.edges_combo = QgsMapLayerComboBox()
        self.edges_combo.setFilters(QgsMapLayerProxyModel.LineLayer)
        self.edges_combo.setToolTip(self.tr("Edges of a PedNav navigation graph (portal, centerline or mesh): "
                                    "fields node_a, node_b, kind, level_from, level_to..."))
        form.addRow(self.tr("Graph edges"), self.edges_combo)
        self.pois_combo = QgsMapLayerComboBox()
        self.pois_combo.setFilters(QgsMapLayerProxyModel.PointLayer)
        self.pois_combo.setAllowEmptyLayer(True)
        self.pois_combo.setLayer(None)
        self.pois_combo.setToolTip(self.tr(
            "POI layer (type Co/US/DS/E/Do) for the POI resets (§V.3.5); needs a motion model."))
        form.addRow(self.tr("POIs"), self.pois_combo)
        self.model_widget = QgsFileWidget()
        self.model_widget.setFilter("Motion models (*.skops);;All files (*)")
        self.model_widget.setToolTip(self.tr(
            "Motion-recognition model (pednav:trainmotionmodel) that detects POIs online."))
        form.addRow(self.tr("Motion model"), self.model_widget)
        self.radius_spin = QgsDoubleSpinBox()
        self.radius_spin.setRange(0.5, 100.0)
        self.radius_spin.setDecimals(1)
        self.radius_spin.setSuffix(" m")
        self.radius_spin.setToolTip(self.tr(
            "R: a detected POI is searched within this radius of the propagated position "
                                    "(§V.3.5); farther detections are rejected."))
        form.addRow(self.tr("POI search radius R"), self.radius_spin)
        self.reference_widget = QgsFileWidget()
        self.reference_widget.setToolTip(self.tr(
            "Ground truth (a trace or GPX file with a reference). Empty: the trace's "
                                         "own reference when it has one."))
        form.addRow(self.tr("Reference"), self.reference_widget)
        self.scenes_combo = QgsMapLayerComboBox()
        self.scenes_combo.setFilters(QgsMapLayerProxyModel.PolygonLayer)
        self.scenes_combo.setAllowEmptyLayer(True)
        self.scenes_combo.setLayer(None)
        self.scenes_combo.setToolTip(self.tr("Walkable scenes (with a level field) for the surface particle filter "
                                             "baseline (§V.2.4); empty: no surface filter."))
        form.addRow(self.tr("Scenes (surface PF)"), self.scenes_combo)
        self._add_run_size_rows(form)
        return self.inputs_box

    def _add_run_size_rows(self, form):
        """Walker height, particles and seed."""
        self.height_spin = QgsDoubleSpinBox()
        self.height_spin.setRange(0.5, 2.5)
        self.height_spin.setDecimals(2)
        self.height_spin.setSingleStep(0.01)
        self.height_spin.setSuffix(" m")
        self.height_spin.setToolTip(self.tr("User height h of the step-length model s = h·(a·f + b) + c (E. 15)."))
        form.addRow(self.tr("User height"), self.height_spin)
        self.particles_spin = QgsSpinBox()
        self.particles_spin.setRange(10, 200_000)
        self.particles_spin.setSingleStep(500)
        self.particles_spin.setToolTip(self.tr("Np, the number of particles."))
        form.addRow(self.tr("Particles"), self.particles_spin)
        self.seed_spin = QgsSpinBox()
        self.seed_spin.setRange(0, 2**31 - 1)
        self.seed_spin.setToolTip(self.tr(
            "Seed of the random generator: the same inputs and seed give the same result."))
        form.addRow(self.tr("Seed"), self.seed_spin)

    def _parameters_panel(self):
        """The filter parameters (advanced, collapsed)."""
        self.advanced_box = QgsCollapsibleGroupBox(self.tr("Filter parameters (advanced)"))
        self.advanced_box.setCollapsed(True)
        self.param_widgets = {}
        self._build_params(QFormLayout(self.advanced_box))
        return self.advanced_box

    def _add_run_panel(self, layout):
        """The output file, the run / cancel buttons with the progress bar, and the status line."""
        out_row = QFormLayout()
        self.output_widget = QgsFileWidget()
        self.output_widget.setStorageMode(QgsFileWidget.SaveFile)
        self.output_widget.setFilter("GeoPackage (*.gpkg)")
        self.output_widget.setToolTip(self.tr("GeoPackage of the results. A new name is proposed after every run; an "
                                      "existing file is only overwritten after asking."))
        self.output_widget.fileChanged.connect(self._output_edited)
        out_row.addRow(self.tr("Save results to"), self.output_widget)
        layout.addLayout(out_row)

        run_row = QHBoxLayout()
        self.run_button = QPushButton(self.tr("Run replay"))
        self.run_button.clicked.connect(self.run)
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel)
        self.progress = QProgressBar()
        self.progress.setRange(0, 100)
        self.progress.setValue(0)
        run_row.addWidget(self.run_button)
        run_row.addWidget(self.cancel_button)
        run_row.addWidget(self.progress, 1)
        layout.addLayout(run_row)
        self.status = QLabel("")
        self.status.setWordWrap(True)
        layout.addWidget(self.status)

    def _playback_panel(self):
        """The step slider, play / speed, follow / level options, the step text and the plots."""
        self.playback_box = QgsCollapsibleGroupBox(self.tr("Playback"))
        play = QVBoxLayout(self.playback_box)
        self.slider = QSlider(Qt.Horizontal)
        self.slider.setRange(0, 0)
        self.slider.valueChanged.connect(self.show_step)
        self.play_button = QToolButton()
        self.play_button.setCheckable(True)
        self.play_button.setIcon(QgsApplication.getThemeIcon("/mActionPlay.svg"))
        self.play_button.setToolTip(self.tr("Play / pause"))
        self.play_button.toggled.connect(self._play_toggled)
        self.speed_combo = QComboBox()
        for s in SPEEDS:
            self.speed_combo.addItem(f"{s}×", s)
        self.speed_combo.setCurrentIndex(2)
        self.speed_combo.setToolTip(self.tr("Playback speed (× real time)"))
        scrub = QHBoxLayout()
        scrub.addWidget(self.play_button)
        scrub.addWidget(self.slider, 1)
        scrub.addWidget(self.speed_combo)
        play.addLayout(scrub)
        self.follow_check = QCheckBox(self.tr("Follow walker"))
        self.follow_check.setChecked(True)
        self.level_check = QCheckBox(self.tr("Current level only"))
        self.level_check.setChecked(True)
        self.level_check.setToolTip(self.tr(
            "Draw the scenes, portals, POIs and graph layers on the estimated level only (their data stay whole)."))
        self.level_check.toggled.connect(self._level_toggled)
        options = QHBoxLayout()
        options.addWidget(self.follow_check)
        options.addWidget(self.level_check)
        options.addStretch(1)
        play.addLayout(options)
        self.step_label = QLabel("")
        self.step_label.setWordWrap(True)
        self.step_label.setTextFormat(Qt.RichText)
        play.addWidget(self.step_label)
        self.plots = ReplayPlots()
        self.plots.step_clicked.connect(self.slider.setValue)
        play.addWidget(self.plots, 1)
        self.playback_box.setEnabled(False)
        return self.playback_box

    def _build_params(self, form):
        for f in fields(FilterParams):
            label, tip = PARAMETER_HELP.get(f.name, (f.name.replace("_", " "), f.name))
            if isinstance(f.default, bool):
                widget = QCheckBox()
            elif isinstance(f.default, int):
                widget = QgsSpinBox()
                widget.setRange(-1_000_000, 1_000_000)
            elif isinstance(f.default, float):
                widget = QgsDoubleSpinBox()
                widget.setDecimals(decimals_for(f.default))
                widget.setRange(-1e6, 1e6)
                widget.setSingleStep(0.01 if abs(f.default) < 1 else 0.5)
            elif isinstance(f.default, tuple):
                widget = QLineEdit()
            else:
                continue
            widget.setToolTip(f"{tip}\n[{f.name}]")
            lab = QLabel(label)
            lab.setToolTip(widget.toolTip())
            form.addRow(lab, widget)
            self.param_widgets[f.name] = (widget, f.default)
        reset = QPushButton(self.tr("Reset to defaults"))
        reset.clicked.connect(self.reset_parameters)
        form.addRow(reset)

    def reset_parameters(self):
        """Every setting back to its default (ReplayConfig's)."""
        from ..core.replay import ReplayConfig

        defaults = ReplayConfig()
        self.height_spin.setValue(defaults.height)
        self.particles_spin.setValue(defaults.particles)
        self.seed_spin.setValue(defaults.seed)
        self.radius_spin.setValue(default_poi_radius())
        for widget, default in self.param_widgets.values():
            if isinstance(widget, QCheckBox):
                widget.setChecked(bool(default))
            elif isinstance(widget, QLineEdit):
                widget.setText(", ".join(f"{v:g}" for v in default))
            else:
                widget.setClearValue(default)
                widget.setValue(default)

    # ---------------------------------------------------------------- inputs
    def set_inputs(self, trace=None, edges=None, pois=None, model=None, reference=None, scenes=None, output=None,
                   **settings):
        """Fill the form (for scripts and tests): paths, layers, and any setting/parameter by name."""
        if trace is not None:
            self.trace_widget.setFilePath(str(trace))
        if edges is not None:
            self.edges_combo.setLayer(edges)
        if pois is not None:
            self.pois_combo.setLayer(pois)
        if model is not None:
            self.model_widget.setFilePath(str(model))
        if reference is not None:
            self.reference_widget.setFilePath(str(reference))
        if scenes is not None:
            self.scenes_combo.setLayer(scenes)
        if output is not None:
            self.output_widget.setFilePath(str(output))
            self.output_auto = False
        main = {"height": self.height_spin, "particles": self.particles_spin, "seed": self.seed_spin,
                "poi_radius": self.radius_spin}
        for name, value in settings.items():
            if name in main:
                main[name].setValue(value)
            elif name in self.param_widgets:
                widget = self.param_widgets[name][0]
                if isinstance(widget, QLineEdit):
                    widget.setText(", ".join(f"{v:g}" for v in value))
                elif isinstance(widget, QCheckBox):
                    widget.setChecked(bool(value))
                else:
                    widget.setValue(value)
            else:
                raise KeyError(f"unknown replay setting '{name}'")

    def prefill_from_project(self):
        """Propose the project's walk (project variable ``pednav_trace``, relative to the project) and its
        graph (the first layer with PedNav edge fields) when the form has none yet."""
        from qgis.core import QgsExpressionContextUtils

        project = QgsProject.instance()
        edges = self.edges_combo.currentLayer()
        if edges is None or styling.guess_style(edges) != "edges":
            graph = next((lyr for lyr in project.mapLayers().values() if styling.guess_style(lyr) == "edges"), None)
            if graph is not None:
                self.edges_combo.setLayer(graph)
        trace = QgsExpressionContextUtils.projectScope(project).variable("pednav_trace")
        if trace and not self.trace_widget.filePath():
            path = Path(trace)
            if not path.is_absolute() and project.homePath():
                path = Path(project.homePath()) / path
            if path.exists():
                self.trace_widget.setFilePath(str(path))

    def _trace_changed(self, path):
        if self.output_auto and path:
            self._propose_output()

    def _output_edited(self, path):
        if path and path != getattr(self, "_proposed", None):
            self.output_auto = False

    def _propose_output(self):
        stem = Path(self.trace_widget.filePath() or "replay").name
        stem = Path(stem).stem if stem != "trace.json" else Path(self.trace_widget.filePath()).parent.name
        folder = default_output_folder()
        self._proposed = str(replay_results.unique_path(folder, f"replay_{stem}"))
        self.output_widget.setFilePath(self._proposed)
        self.output_auto = True

    def config(self):
        """The ReplayConfig of the form (raises ValueError naming a malformed parameter)."""
        from ..core.replay import ReplayConfig

        values = {"height": self.height_spin.value(), "particles": self.particles_spin.value(),
                  "seed": self.seed_spin.value()}
        for name, (widget, default) in self.param_widgets.items():
            if isinstance(widget, QCheckBox):
                values[name] = widget.isChecked()
            elif isinstance(widget, QLineEdit):
                try:
                    parts = tuple(float(v) for v in widget.text().replace(";", ",").split(",") if v.strip())
                except ValueError as exc:
                    raise ValueError(f"{name}: expected {len(default)} numbers separated by commas") from exc
                if len(parts) != len(default):
                    raise ValueError(f"{name}: expected {len(default)} numbers separated by commas")
                values[name] = parts
            else:
                values[name] = type(default)(widget.value())
        return ReplayConfig.of(**values)

    def _job(self):
        from ..processing.base import feature_set

        trace = self.trace_widget.filePath().strip()
        if not trace:
            raise ValueError("choose a trace file")
        if not Path(trace).exists():
            raise ValueError(f"trace not found: {trace}")
        edges = self.edges_combo.currentLayer()
        if edges is None:
            raise ValueError("choose the edges layer of a PedNav graph")
        output = self.output_widget.filePath().strip()
        if not output:
            self._propose_output()
            output = self.output_widget.filePath()
        if not output.lower().endswith(".gpkg"):
            output += ".gpkg"
        output = self._confirm_output(Path(output))
        if output is None:
            return None
        pois = self.pois_combo.currentLayer()
        scenes = self.scenes_combo.currentLayer()
        config = self.config()
        return ReplayJob(
            trace_path=trace, edges=feature_set(edges), output=str(output), config=config,
            pois=feature_set(pois) if pois is not None else None,
            model_path=self.model_widget.filePath().strip(),
            reference_path=self.reference_widget.filePath().strip(),
            walkable=feature_set(scenes) if scenes is not None else None, poi_radius=self.radius_spin.value())

    def _confirm_output(self, path):
        """``path``, a new name, or None (the user cancelled) when ``path`` exists already."""
        if not path.exists():
            path.parent.mkdir(parents=True, exist_ok=True)
            return path
        fresh = replay_results.unique_path(path.parent, path.stem)
        answer = self._ask_overwrite(path, fresh)
        if answer == "overwrite":
            self._release(path)
            return path
        if answer == "new":
            self.output_widget.setFilePath(str(fresh))
            return fresh
        self.status.setText(self.tr("Not run: the results file exists already."))
        return None

    def _ask_overwrite(self, path, fresh):
        """Ask what to do with an existing results file: "overwrite", "new" (save as ``fresh``) or None."""
        box = QMessageBox(QMessageBox.Question, "PedNav replay",
                          f"{path.name} exists already (earlier results?).\n\nOverwrite it, or save the new "
                          f"results as {fresh.name}?", parent=self)
        overwrite = box.addButton("Overwrite", QMessageBox.DestructiveRole)
        new_name = box.addButton(f"Save as {fresh.name}", QMessageBox.AcceptRole)
        box.addButton(QMessageBox.Cancel)
        box.setDefaultButton(new_name)
        box.exec_()
        return {id(overwrite): "overwrite", id(new_name): "new"}.get(id(box.clickedButton()))

    def _release(self, path):
        """Remove the project's layers reading ``path`` (it is about to be overwritten)."""
        project = QgsProject.instance()
        target = str(Path(path).resolve())
        for layer in list(project.mapLayers().values()):
            source = layer.source().split("|")[0]
            if source and Path(source).exists() and str(Path(source).resolve()) == target:
                project.removeMapLayer(layer.id())

    # ---------------------------------------------------------------- run
    def run(self):
        """Start a replay with the form's inputs (returns the task, or None when nothing started)."""
        if self.task is not None:
            return None
        try:
            job = self._job()
        except Exception as exc:  # noqa: BLE001 - shown to the user
            self._error(str(exc))
            return None
        if job is None:
            return None
        self.stop()
        self.task = ReplayTask(job)
        self.task.progressChanged.connect(lambda v: self.progress.setValue(int(v)))
        self.task.done.connect(self._finished)
        self.run_button.setEnabled(False)
        self.cancel_button.setEnabled(True)
        self.progress.setValue(0)
        self.status.setText(f"Replaying {Path(job.trace_path).name} with {job.config.particles} particles…")
        QgsApplication.taskManager().addTask(self.task)
        return self.task

    def cancel(self):
        """Cancel the running replay (it stops at the next step and writes nothing)."""
        if self.task is not None:
            self.status.setText(self.tr("Cancelling…"))
            self.task.cancel()

    def _finished(self, task):
        if task is not self.task:
            return
        self.task = None
        self.run_button.setEnabled(True)
        self.cancel_button.setEnabled(False)
        if task.was_cancelled:
            self.progress.setValue(0)
            self.status.setText(self.tr("Replay cancelled; nothing was written."))
            return
        if task.outcome is None:
            self.progress.setValue(0)
            self._error(task.error or "the replay failed", task.details)
            return
        self.progress.setValue(100)
        self._show_outcome(task.outcome)

    def _error(self, message, details=None):
        self.status.setText(f"<span style='color:#c62828'>{message}</span>")
        QgsMessageLog.logMessage(f"{message}\n{details}" if details else message, "PedNav", Qgis.Critical)
        if self.iface is not None and self.iface.messageBar() is not None:
            self.iface.messageBar().pushMessage("PedNav replay", message, level=Qgis.Critical, duration=10)

    def _show_outcome(self, outcome):
        self.outcome = outcome
        result = outcome.result
        group = f"PedNav replay — {outcome.trace_name} ({Path(outcome.output).stem})"
        try:
            self.layers = replay_results.load_geopackage(outcome.output, group, outcome.layer_names)
        except OSError as exc:
            self._error(str(exc))
            self.layers = {}
        crs = replay_results.crs_of(result)
        self.overlay.set_result(result, crs, outcome.detections)
        self.plots.set_result(result)
        self.playback_box.setEnabled(True)
        self.slider.blockSignals(True)
        self.slider.setRange(0, max(len(result.t) - 1, 0))
        self.slider.setValue(0)
        self.slider.blockSignals(False)
        self.status.setText(self._summary(outcome))
        self.inputs_box.setCollapsed(True)
        self._zoom_to_walk()
        self.temporal.set_steps(replay_results.step_datetimes(result.t, outcome.t0_unix))
        self.show_step(0)
        self._propose_next_output(outcome.output)
        if self.iface is not None and self.iface.messageBar() is not None:
            self.iface.messageBar().pushMessage("PedNav replay", f"results saved to {outcome.output}",
                                                level=Qgis.Success, duration=5)

    def _propose_next_output(self, written):
        """After a run the output field proposes a fresh name, so the next run never overwrites."""
        path = Path(written)
        stem = path.stem
        base = stem.rsplit("_", 1)[0] if stem.rsplit("_", 1)[-1].isdigit() else stem
        self._proposed = str(replay_results.unique_path(path.parent, base))
        self.output_widget.setFilePath(self._proposed)

    @staticmethod
    def _summary(outcome):
        r = outcome.result
        parts = [f"{len(r.t)} steps, start from {r.start_source}."]
        names = {"graph": "filtered", "pdr": "PDR only", "surface": "surface filter"}
        for run, stats in r.stats.items():
            if stats.get("mean") is not None:
                parts.append(f"{names.get(run, run)}: mean {stats['mean']:.1f} m, p75 {stats['p75']:.1f} m")
        if outcome.detections:
            acc = sum(1 for d in outcome.detections if d["accepted"])
            parts.append(f"POI detections: {acc} accepted, {len(outcome.detections) - acc} rejected")
        parts.append(f"Saved to {outcome.output}")
        return "<br>".join(parts)

    def _zoom_to_walk(self):
        r = self.outcome.result
        xy = np.column_stack([r.filtered["x"], r.filtered["y"]])
        xy = xy[np.isfinite(xy).all(axis=1)]
        if not len(xy):
            return
        from qgis.core import QgsCoordinateTransform

        tr = QgsCoordinateTransform(replay_results.crs_of(r), self.canvas.mapSettings().destinationCrs(),
                                    QgsProject.instance())
        rect = tr.transformBoundingBox(QgsRectangle(*xy.min(axis=0), *xy.max(axis=0)))
        rect.scale(1.15)
        self.canvas.setExtent(rect)
        self.canvas.refresh()

    # ---------------------------------------------------------------- playback
    def show_step(self, i):
        """Draw step ``i`` on the map and in the plots."""
        if self.outcome is None:
            return
        r = self.outcome.result
        i = int(min(max(i, 0), len(r.t) - 1))
        if self.slider.value() != i:
            self.slider.blockSignals(True)
            self.slider.setValue(i)
            self.slider.blockSignals(False)
        point = self.overlay.show_step(i)
        self.plots.set_step(i)
        self.temporal.step_shown(i)
        f = r.filtered
        level = float(f["level"][i])
        if self.level_check.isChecked():
            self.level_filter.apply(level)
        if point is not None and self.follow_check.isChecked():
            extent = self.canvas.extent()
            inner = QgsRectangle(extent)
            inner.scale(0.7)
            if not inner.contains(point):
                self.canvas.setCenter(point)
                self.canvas.refresh()
        self.step_label.setText(self._step_text(i, level))

    def _step_text(self, i, level):
        r = self.outcome.result
        f = r.filtered
        t = float(r.t[i] - r.t[0])
        bits = [f"<b>step {i + 1}/{len(r.t)}</b> t = {t:.1f} s",
                f"level <b>{level:g}</b>" if math.isfinite(level) else "level ?",
                f"k̂ {float(f['k'][i]):.2f}", f"β̂ {math.degrees(float(f['beta'][i])):+.1f}°",
                f"Neff {float(f['neff'][i]):.0f}"]
        err = r.error.get("graph")
        if err is not None and math.isfinite(float(err[i])):
            pdr = r.error.get("pdr")
            bits.append(f"error <b>{float(err[i]):.1f} m</b>"
                        + (f" (PDR {float(pdr[i]):.1f} m)" if pdr is not None and math.isfinite(float(pdr[i])) else ""))
        if bool(f["recovered"][i]):
            bits.append("<span style='color:#c62828'>recovered</span>")
        return " · ".join(bits)

    def _play_toggled(self, playing):
        self.play_button.setIcon(QgsApplication.getThemeIcon("/mActionPause.svg" if playing else "/mActionPlay.svg"))
        if playing and self.outcome is not None:
            r = self.outcome.result
            if self.slider.value() >= len(r.t) - 1:
                self.slider.setValue(0)
            self.play_time = float(r.t[self.slider.value()])
            self.timer.start()
        else:
            self.timer.stop()

    def _tick(self):
        r = self.outcome.result if self.outcome is not None else None
        if r is None:
            self.play_button.setChecked(False)
            return
        self.play_time += TICK_MS / 1000.0 * float(self.speed_combo.currentData())
        i = int(np.searchsorted(r.t, self.play_time, side="right") - 1)
        if i >= len(r.t) - 1:
            self.slider.setValue(len(r.t) - 1)
            self.play_button.setChecked(False)
            return
        if i > self.slider.value():
            self.slider.setValue(i)

    def _level_toggled(self, on):
        if on and self.outcome is not None:
            self.show_step(self.slider.value())
        else:
            self.level_filter.restore()

    def stop(self):
        """Stop playing and take the replay off the map."""
        self.play_button.setChecked(False)
        self.timer.stop()
        self.level_filter.restore()
        self.overlay.clear()
        self.plots.set_result(None)
        self.outcome = None
        self.playback_box.setEnabled(False)

    # ---------------------------------------------------------------- life cycle
    def _project_cleared(self):
        """The project is closing: cancel a run, forget the results (their layers are gone)."""
        self.cancel()
        self.level_filter.forget()
        self.stop()
        self.layers = {}

    def closeEvent(self, event):
        self.cancel()
        self.stop()
        super().closeEvent(event)

    def shutdown(self):
        """Called when the plugin unloads: cancel, wait briefly for the task, remove the canvas items."""
        task = self.task
        self.cancel()
        if task is not None:
            task.waitForFinished(5000)
        self.stop()
        self.temporal.disconnect()
        self.overlay.remove()
        with contextlib.suppress(TypeError):  # already disconnected
            QgsProject.instance().cleared.disconnect(self._project_cleared)
