"""pednav:batchreplay – replay many walks with several runs and seeds on all cores (or a Dask cluster)."""

import math
from pathlib import Path

from qgis.core import (
    QgsFeature,
    QgsFeatureSink,
    QgsGeometry,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsProcessingParameterVectorLayer,
    QgsWkbTypes,
)

from ...core.batch import (
    SUMMARY_FIELDS,
    TRAJECTORY_FIELDS,
    CollectingWriter,
    default_workers,
    entries_for_traces,
    find_traces,
    make_run,
    read_manifest,
    read_runs,
    run_batch,
)
from ...core.errors import InputError
from ..base import PedNavAlgorithm, progress_callback, qgis_crs, qgs_fields


def layer_path(layer, parameter):
    """The file path (``file|layername=x``) of a vector layer, for worker processes that read it with OGR."""
    if layer.providerType() != "ogr":
        raise InputError(f"layer '{layer.name()}' is not a file layer (provider {layer.providerType()}): the batch's "
                         "worker processes read graphs without QGIS; save it to a GeoPackage first", field=parameter)
    source = layer.source()
    if "|subset=" in source or layer.subsetString():
        raise InputError(f"layer '{layer.name()}' has a filter (subset); save the selection to a file first",
                         field=parameter)
    return source


def parse_seeds(text):
    """Seeds from '0, 1, 2' or a range '0-9'."""
    seeds = []
    for part in (text or "0").replace(";", ",").split(","):
        part = part.strip()
        if not part:
            continue
        lo, sep, hi = part.partition("-")
        try:
            seeds += list(range(int(lo), int(hi) + 1)) if sep else [int(part)]
        except ValueError as exc:
            raise InputError(f"SEEDS: expected integers like '0, 1, 2' or a range '0-9', got {part!r}",
                             field="SEEDS") from exc
    if not seeds:
        raise InputError("SEEDS: no seed given", field="SEEDS")
    return seeds


class _StreamingSink:
    """A Processing sink written as results arrive (created on the first row when its CRS comes with it)."""

    def __init__(self, alg, parameters, name, context, spec, wkb_type):
        self.args = (alg, parameters, name, context)
        self.spec, self.wkb_type = spec, wkb_type
        self.fields = qgs_fields(spec)
        self.sink = self.dest = None
        self.batch = []

    def open(self, crs):
        alg, parameters, name, context = self.args
        self.sink, self.dest = alg.parameterAsSink(parameters, name, context, self.fields, self.wkb_type,
                                                   qgis_crs(crs))
        if self.sink is None:
            raise QgsProcessingException(alg.invalidSinkError(parameters, name))

    def add(self, values, xy=None):
        """One feature: ``values`` in the order of the field spec."""
        f = QgsFeature(self.fields)
        if xy is not None and math.isfinite(xy[0]) and math.isfinite(xy[1]):
            f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(xy[0], xy[1])))
        f.setAttributes(list(values))
        self.batch.append(f)
        if len(self.batch) >= 5000:
            self.flush()

    def flush(self):
        if self.batch and not self.sink.addFeatures(self.batch, QgsFeatureSink.FastInsert):
            raise QgsProcessingException(f"could not write the features of {self.args[2]}: {self.sink.lastError()}")
        self.batch = []


class BatchReplay(PedNavAlgorithm):
    TRACES = "TRACES"
    TRACE_FILES = "TRACE_FILES"
    MANIFEST = "MANIFEST"
    EDGES = "EDGES"
    WALKABLE = "WALKABLE"
    RUNS = "RUNS"
    PARTICLES = "PARTICLES"
    SEEDS = "SEEDS"
    HEIGHT = "HEIGHT"
    WORKERS = "WORKERS"
    SCHEDULER = "SCHEDULER"
    OUTPUT_SUMMARY = "OUTPUT_SUMMARY"
    OUTPUT_TRAJECTORIES = "OUTPUT_TRAJECTORIES"
    OUTPUT_REPORT = "OUTPUT_REPORT"

    ALG_ID = "batchreplay"
    DISPLAY_NAME = "Batch replay and evaluation"
    GROUP = "Navigation"
    GROUP_ID = "navigation"
    TAGS = ("batch", "replay", "evaluation", "parallel", "dask", "particle filter", "comparison")
    DOES = ("Replays many walks with several runs (filter settings, graphs) and seeds, on all cores, and compares "
            "them: the replay of Replay a walk, in worker processes that need no QGIS.")
    GIVE = (
        "The walks, one of: Trace folder (searched recursively; formats recognised from their content); Trace "
        "files (files or folders, names relative to the folder holding them all); Manifest: a CSV with one trace "
        "per line (columns trace, edges, reference, walkable, start_x, start_y, start_level, height, name; "
        "docs/batch.md).",
        "Graph edges: one or more edge layers saved in files (GeoPackage, GeoJSON): the graph of the traces whose "
        "manifest line has none; with several, every run is made on each graph (instead of the manifest's).",
        "Walkable polygons (optional, with a 'level' field): the surface-filter baseline.",
        "Runs (optional): a CSV or JSON table, one run per row: 'name' and filter parameters (Replay a walk's "
        "advanced parameters, lower case, e.g. p_uturn, particles, branch_proposal); default: one run with the "
        "defaults. Particles: for the runs that do not set it. Seeds: '0, 1, 2' or '0-9'.",
        "Worker processes (default: all cores). Dask scheduler (optional, tcp://host:port): a cluster to send the "
        "replays to instead; its workers need PedNav's core, the traces and graphs on the same paths, and pip "
        "install \"dask[distributed]\".",
    )
    GET = (
        "Summary: one row per trace, run, seed and method (graph, pdr, surface): mean, median, RMSE, p75, p95, max "
        "of the error (m), wrong floors, IPIN score, wall and CPU time, or the failure message of a replay that "
        "failed (the batch goes on).",
        "Trajectories: one point per step of each replay.",
        "Comparison report (optional): HTML with box plots per run across traces, the ranking and the worst "
        "traces.",
    )
    NOTES = ("Cancelling keeps the replays finished so far; a replay that fails is reported in the summary and the "
             "batch goes on.",)
    METHOD = ("The same replay as Replay a walk (graph particle filter, PDR only and, with walkable polygons, the "
              "surface filter; thesis §V.3, §V.2.4).")

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(self.TRACES, self.tr("Trace folder (searched recursively)"),
                                                     behavior=QgsProcessingParameterFile.Folder, optional=True))
        self.addParameter(QgsProcessingParameterMultipleLayers(self.TRACE_FILES, self.tr("Trace files"),
                                                               QgsProcessing.TypeFile, optional=True))
        self.addParameter(QgsProcessingParameterFile(self.MANIFEST, self.tr("Manifest (CSV)"), extension="csv",
                                                     optional=True))
        self.addParameter(QgsProcessingParameterMultipleLayers(self.EDGES, self.tr("Graph edges"),
                                                               QgsProcessing.TypeVectorLine, optional=True))
        self.addParameter(QgsProcessingParameterVectorLayer(
            self.WALKABLE, self.tr("Walkable polygons (surface-filter baseline)"), [QgsProcessing.TypeVectorPolygon],
            optional=True))
        self.addParameter(QgsProcessingParameterFile(self.RUNS, self.tr("Runs (CSV or JSON)"), optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            self.PARTICLES, self.tr("Particles"), QgsProcessingParameterNumber.Integer, 2000, minValue=1,
            maxValue=1_000_000))
        self.addParameter(QgsProcessingParameterString(self.SEEDS, self.tr("Seeds"), "0"))
        height = QgsProcessingParameterNumber(self.HEIGHT, self.tr("Walker height (m), traces of a folder or list"),
                                              QgsProcessingParameterNumber.Double, 1.75, minValue=0.5, maxValue=2.5)
        height.setFlags(height.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        self.addParameter(height)
        self.addParameter(QgsProcessingParameterNumber(
            self.WORKERS, self.tr("Worker processes"), QgsProcessingParameterNumber.Integer, default_workers(),
            minValue=1))
        self.addParameter(QgsProcessingParameterString(self.SCHEDULER, self.tr("Dask scheduler (tcp://host:port)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_SUMMARY, self.tr("Summary"),
                                                            QgsProcessing.TypeVector))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_TRAJECTORIES, self.tr("Trajectories"),
                                                            QgsProcessing.TypeVectorPoint, optional=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_REPORT, self.tr("Comparison report"), self.tr("HTML files (*.html)"), optional=True))

    def entries(self, parameters, context, feedback, edges, walkable):
        folder = self.parameterAsFile(parameters, self.TRACES, context)
        files = [f for f in self.parameterAsFileList(parameters, self.TRACE_FILES, context) if f]  # 3.22: [''] if none
        manifest = self.parameterAsFile(parameters, self.MANIFEST, context)
        if sum(map(bool, (folder, files, manifest))) != 1:
            raise InputError("give one of a trace folder (TRACES), a list of trace files (TRACE_FILES) or a manifest "
                             "(MANIFEST)", field=self.TRACES)
        height = self.parameterAsDouble(parameters, self.HEIGHT, context)
        if manifest:
            return read_manifest(manifest, default_edges=edges)
        if files:
            return entries_for_traces(files, None, edges, walkable, height)
        paths, skipped = find_traces(folder)
        for path, reason in skipped:
            feedback.pushWarning(f"not a trace, skipped: {path} ({reason})")
        if not paths:
            raise InputError("no trace found in the folder", source=folder)
        return entries_for_traces(paths, folder, edges, walkable, height)

    def runs(self, parameters, context, graphs):
        path = self.parameterAsFile(parameters, self.RUNS, context)
        runs = read_runs(path) if path else [make_run("default", {})]
        particles = self.parameterAsInt(parameters, self.PARTICLES, context)
        runs = [make_run(r.name, {"particles": particles, **r.params}, r.edges) for r in runs]
        if len(graphs) > 1:  # every run on every graph
            runs = [make_run(f"{name}:{r.name}", r.params, r.edges or edges) for name, edges in graphs for r in runs]
        return runs

    def process(self, parameters, context, feedback):
        layers = self.parameterAsLayerList(parameters, self.EDGES, context)
        graphs = [(lyr.name(), layer_path(lyr, self.EDGES)) for lyr in layers]
        walkable_layer = self.parameterAsVectorLayer(parameters, self.WALKABLE, context)
        walkable = layer_path(walkable_layer, self.WALKABLE) if walkable_layer is not None else None
        entries = self.entries(parameters, context, feedback, graphs[0][1] if graphs else None, walkable)
        runs = self.runs(parameters, context, graphs)
        seeds = parse_seeds(self.parameterAsString(parameters, self.SEEDS, context))
        scheduler = self.parameterAsString(parameters, self.SCHEDULER, context).strip() or None
        want_traj = parameters.get(self.OUTPUT_TRAJECTORIES) is not None
        traj = _StreamingSink(self, parameters, self.OUTPUT_TRAJECTORIES, context, TRAJECTORY_FIELDS,
                              QgsWkbTypes.Point) if want_traj else None
        rows = CollectingWriter(trajectories=want_traj)

        def write(res):  # as the replays finish: trajectories to their sink, failures to the log
            rows(res)
            if res.error:
                feedback.pushWarning(f"{res.trace} / {res.run} / seed {res.seed}: {res.error}")
            if traj is not None:
                if traj.sink is None and rows.trajectories:
                    traj.open(rows.reproject.crs)
                for x, y, values in rows.trajectories:
                    traj.add(values, (x, y))
                rows.trajectories.clear()

        summary = _StreamingSink(self, parameters, self.OUTPUT_SUMMARY, context, SUMMARY_FIELDS,
                                 QgsWkbTypes.NoGeometry)
        summary.open(None)  # before the batch: a destination it cannot write fails at once
        outcome = run_batch(entries, runs, seeds, self.parameterAsInt(parameters, self.WORKERS, context), scheduler,
                            write, progress_callback(feedback, 0, 95), trajectories=want_traj)
        for row in rows.summary:  # in job order
            summary.add([row.get(n) for n, _ in SUMMARY_FIELDS])
        summary.flush()
        outputs = {self.OUTPUT_SUMMARY: summary.dest}
        if traj is not None:
            if traj.sink is None:
                traj.open(rows.reproject.crs)
            traj.flush()
            outputs[self.OUTPUT_TRAJECTORIES] = traj.dest
        report = self.parameterAsFileOutput(parameters, self.OUTPUT_REPORT, context)
        if report:
            from ...core.batch.report import write_batch_report

            write_batch_report(report, rows.summary, title=f"PedNav batch replay: {Path(report).stem}")
            outputs[self.OUTPUT_REPORT] = report
        message = (f"{outcome.done} of {outcome.jobs} replays in {outcome.wall_s:.1f} s, {outcome.failed} failed"
                   + ("; cancelled: the finished replays are written" if outcome.cancelled else ""))
        (feedback.pushWarning if outcome.cancelled or outcome.failed else feedback.pushInfo)(message)
        feedback.setProgress(100)
        return outputs
