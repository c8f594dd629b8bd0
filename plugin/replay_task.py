"""The replay as a background ``QgsTask``: read the trace, PDR, particle filter, GeoPackage.

The dock prepares a :class:`ReplayJob` in the main thread (layers are read
into plain ``FeatureSet`` records there, so the worker thread never touches a
QGIS layer), then :class:`ReplayTask` runs :func:`execute` in the task
manager's thread.  Cancelling raises ``CancelledError`` at the next step and
leaves no output file.
"""

import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from qgis.core import QgsTask
from qgis.PyQt.QtCore import pyqtSignal

from ..core.errors import CancelledError, InputError, PedNavError
from ..core.log import get_logger
from ..core.progress import sub_progress
from . import replay_results

LOG = get_logger("replay_dock")


@dataclass
class ReplayJob:
    """Everything a replay needs, with no QGIS object in it."""

    trace_path: str
    edges: object  # core FeatureSet of the graph's edges
    output: str  # GeoPackage to write
    config: object  # core.replay.ReplayConfig
    nodes: object = None  # FeatureSet of the graph's nodes (optional)
    pois: object = None  # FeatureSet of the POI layer (optional)
    model_path: str = ""  # motion model file (optional)
    reference_path: str = ""  # trace/GPX file holding the reference (optional: else the trace's own)
    walkable: object = None  # FeatureSet of scenes for the surface-filter baseline (optional)
    poi_radius: float = 10.0  # R (m): POI search radius around the propagated position (§V.3.5)
    start: Optional[tuple] = None


@dataclass
class ReplayOutcome:
    """What a finished replay hands back to the dock."""

    result: object  # core.replay.ReplayResult
    output: str
    layer_names: list
    trace_name: str
    t0_unix: Optional[float]
    detections: list = field(default_factory=list)  # POIObserver rows (core.motion.detection)
    issues: list = field(default_factory=list)


def _poi_observer(job, trace, graph, steps):
    """The online POI detection hook (core.motion.detection.replay_observer), or None without model and POIs."""
    if not job.model_path and job.pois is None:
        return None
    if not job.model_path or job.pois is None:
        raise InputError("POI resets need both a motion model and a POI layer (give both, or neither)")
    from ..core.motion.detection import DetectionParams, POIDatabase, replay_observer
    from ..core.motion.model import load_model

    pois = POIDatabase.from_feature_set(job.pois, graph.crs)
    params = DetectionParams(radius_m=job.poi_radius)
    observer, _dropped = replay_observer(trace, graph, pois, load_model(job.model_path), params, steps)
    return observer


def _reference(job, trace):
    """The trace's own reference, or the reference file's on the trace's clock (as ``pednav:replay`` reads it)."""
    if not job.reference_path:
        return trace.reference
    from ..core.traces.reference import load_reference

    return load_reference(job.reference_path, trace)


def execute(job, progress, is_cancelled=lambda: False):
    """Run one replay (in any thread) and write its GeoPackage; returns a :class:`ReplayOutcome`."""
    from ..core.graphs.navgraph import NavGraph
    from ..core.replay import metric_graph, replay_steps, run_replay
    from ..core.traces import load_trace

    progress(0.0, "reading the trace")
    trace = load_trace(job.trace_path)
    reference = _reference(job, trace)
    graph = metric_graph(NavGraph.from_edge_features(job.edges, job.nodes))
    progress(0.05, "pedestrian dead reckoning")
    steps = replay_steps(trace, job.config, progress=sub_progress(progress, 0.05, 0.2))
    observer = _poi_observer(job, trace, graph, steps)
    result = run_replay(trace, graph, job.config, reference=reference, start=job.start, observer=observer,
                        walkable=job.walkable, progress=sub_progress(progress, 0.2, 0.9), steps=steps)
    progress(0.9, "writing the GeoPackage")
    detections = list(observer.detections) if observer is not None else []  # POIObserver rows
    t0 = trace.meta.get("t0_unix") if isinstance(trace.meta, dict) else None
    names = replay_results.write_geopackage(result, job.output, trace.name, t0, detections, is_cancelled)
    progress(1.0, f"wrote {job.output}")
    return ReplayOutcome(result, str(job.output), names, trace.name, t0, detections, list(trace.issues))


class ReplayTask(QgsTask):
    """Runs :func:`execute` in the background; ``done`` is emitted in the main thread when it ends."""

    done = pyqtSignal(object)  # the task itself

    def __init__(self, job):
        super().__init__(f"PedNav replay of {Path(job.trace_path).name}", QgsTask.CanCancel)
        self.job = job
        self.outcome = None
        self.error = None  # readable message
        self.details = None  # traceback of an unexpected failure
        self.was_cancelled = False

    def _progress(self, fraction, message=None):
        if self.isCanceled():
            raise CancelledError("cancelled")
        self.setProgress(100.0 * min(max(float(fraction), 0.0), 1.0))
        if message:
            LOG.debug("%s: %s", self.description(), message)

    def run(self):
        try:
            self.outcome = execute(self.job, self._progress, self.isCanceled)
            return True
        except (CancelledError, InterruptedError):
            self.was_cancelled = True
        except PedNavError as exc:
            self.error = str(exc)
        except Exception as exc:  # noqa: BLE001 - reported to the user with its traceback in the log
            self.error = f"internal error: {type(exc).__name__}: {exc}"
            self.details = traceback.format_exc()
        return False

    def finished(self, ok):
        if not ok and self.isCanceled():
            self.was_cancelled = True
        self.done.emit(self)
