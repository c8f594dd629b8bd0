"""pednav:replay – replay a recorded walk with the map-aided particle filter on a navigation graph."""

from dataclasses import fields
from pathlib import Path

import numpy as np
from pyproj import Transformer
from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
)

from ...core.crs import parse_crs
from ...core.errors import InputError
from ...core.filter.params import PARAMETER_HELP, FilterParams
from ...core.graphs.navgraph import NavGraph
from ...core.replay import MODELS, ReplayConfig, metric_graph, replay_crs, replay_steps, run_replay, transform_point
from ...core.replay_tables import replay_tables
from ...core.report import from_replay, level_map, write_report
from ...core.vocabulary import BRANCH_PROPOSALS
from ..base import (
    PedNavAlgorithm,
    check_cancelled,
    crs_to_wkt,
    feature_set,
    progress_callback,
    repaired_polygons,
    write_table,
)
from ..trace_inputs import TraceInputs

# filter parameters exposed as advanced numbers (name → Processing parameter name)
EXPOSED = [f.name for f in fields(FilterParams) if f.type in (float, int, "float", "int")]
# Co events of the POI resets: the classifier's (turns of the PDR heading made the HCU replay worse on its floor
# plans' corners, 4.55 → 4.86 m over 10 seeds: docs/motion.md, Corners)
REPLAY_CORNERS = "classifier"


def optional_number(alg, parameters, name, context):
    """An optional number parameter of ``alg``: None when not given."""
    return alg.parameterAsDouble(parameters, name, context) if parameters.get(name) not in (None, "") else None


class Replay(TraceInputs, PedNavAlgorithm):
    TRACE = "TRACE"
    EDGES = "EDGES"
    WALKABLE = "WALKABLE"
    HEIGHT = "HEIGHT"
    PARTICLES = "PARTICLES"
    SEED = "SEED"
    OUTPUT_TRAJECTORY = "OUTPUT_TRAJECTORY"
    OUTPUT_LINES = "OUTPUT_LINES"
    OUTPUT_REPORT = "OUTPUT_REPORT"

    ALG_ID = "replay"
    DISPLAY_NAME = "Replay a walk with the particle filter"
    GROUP = "Navigation"
    GROUP_ID = "navigation"
    TAGS = ("particle filter", "pdr", "map matching", "replay", "trajectory", "evaluation")
    DOES = ("Replays a recorded walk on a navigation graph with the map-aided particle filter, compared with dead "
            "reckoning and, with walkable polygons, a surface filter: trajectories, errors and a report.")
    GIVE = (
        "Trace: a file (TRACE) or a folder (TRACE_FOLDER) in any format PedNav reads (docs/formats.md).",
        "Reference file (optional; default: the trace's own, e.g. IPIN POSI): a ground-truth table (time E N "
        "[height]) or a trace carrying a reference; Reference CRS: its CRS when it names none. Floor map / info: "
        "for Microsoft traces (default: found beside the trace).",
        "Graph edges (optional): a PedNav graph's edge layer (without it, only the baselines); an edge field "
        "floor_elevation (m) gives the storey heights.",
        "Start point (with its σ), start time (earlier steps left out), start level: optional; else the reference "
        "or the first good GNSS fix gives the start (see Method).",
        "Walkable polygons (optional, 'level' field; e.g. the graph's scenes): the default filter is then the map "
        "model, and the surface filter runs as a baseline.",
        "Walker height (m), particles (default 2000), random seed (same seed, same output).",
        "Advanced: the filter parameters (docs/filter.md); the branch taken at graph nodes (heading, default, or "
        "uniform); the filter model: auto (default: map with walkable polygons, else graph), graph or map.",
        "POI resets (optional): a POI layer (Extract POIs) and a motion model (Train motion model): the filter "
        "restarts at the POI a detection names within R of its estimate. Corners from: classifier (default), "
        "turns (no model: corner resets only) or both.",
    )
    GET = (
        "Filtered trajectory: a point per step: time (s, trace clock), position and spread, level, the filter's "
        "state, GNSS use, PDR and reference positions, errors (m) (without graph edges: the PDR positions).",
        "Optional: trajectory lines (filtered, PDR, surface, reference, with their error statistics), an HTML "
        "report, the POI detections.",
    )
    METHOD = (
        "The filter (thesis §V.3): PDR steps propagate particles along the graph edges; the PDR heading (E. 126), "
        "accepted GNSS fixes (E. 129) and the barometer weight them. Baselines on the same inputs: the PDR-only "
        "track and the surface filter, which kills particles crossing walls (§V.2.4).",
        "Inputs: traces from IPIN logfiles, Microsoft competition files, HCU-style per-sensor CSV folders, PedNav "
        "CSV, GPX. A reference table (e.g. GroundTruthZero2Four.csv: any separator, the time unit told from the "
        "range) is put on the trace's clock, its levels from the trace's own landmarks. Floor map / info: a "
        "Microsoft trace's geojson_map.json / floor_info.json, found beside the trace or one folder up. "
        "Barometric level changes are counted against the edges' floor_elevation when given.",
        "Start, in this order: the start point (σ default: the filter's init_sigma); else the reference at the "
        "start time (σ init_sigma: the graph's edges lie off the walker's path); else the first GNSS fix near the "
        "first step that passes the GNSS test and states its accuracy (σ = that accuracy; 0 satellites in use or "
        "no accuracy: never a start). Start time default: the first landmark's time of a landmark reference such "
        "as IPIN POSI (a dense track starts at the first step); steps before it, e.g. the phone's calibration "
        "motions, are not integrated. Start level: else the reference's level when absolute, else the graph's "
        "level at the start when all edges near it are on one level (levels derived from heights, e.g. HCU "
        "waypoints, are relative and are then shifted onto the map's numbering).",
        "Branch taken at graph nodes: heading, in proportion to how well the branch fits the PDR heading (a "
        "PedNav addition); uniform, the thesis' Figure 80.",
        "Filter model map (the default auto with walkable polygons): particles move freely inside the walkable "
        "polygons (opened at the graph's nodes: doors), killed at walls, weighted by their distance to the graph, "
        "the graph as a prior; started anywhere it is at least as accurate as the better of PDR only and the "
        "surface filter on every real walk measured (docs/evaluation.md, docs/filter.md).",
        "POI resets (§V.3.5): turns of the PDR heading are matched only to a map corner of the same angle and "
        "side; they find the corners of real walks, but on the HCU floor plans resets at those corners made the "
        "replay worse, the map's corners lying 2–6 m from where walkers turn (docs/motion.md, Corners).",
        "Filtered trajectory: the weighted position and spread, the best-edge position and edge, k, β, α, heading "
        "offset, Neff, resampled / recovered flags, GNSS use and the indicators of its quality test; without "
        "graph edges the filter fields are NULL.",
    )

    def initAlgorithm(self, config=None):
        self.add_trace_parameters()
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.EDGES, self.tr("Graph edges (none: PDR baseline only)"), [QgsProcessing.TypeVectorLine],
            optional=True))
        self.add_start_parameters()
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.WALKABLE, self.tr("Walkable polygons (surface-filter baseline)"),
            [QgsProcessing.TypeVectorPolygon], optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            self.HEIGHT, self.tr("Walker height (m)"), QgsProcessingParameterNumber.Double, 1.75, minValue=0.5,
            maxValue=2.5))
        self.addParameter(QgsProcessingParameterNumber(
            self.PARTICLES, self.tr("Particles"), QgsProcessingParameterNumber.Integer, 2000, minValue=1,
            maxValue=1_000_000))
        self.addParameter(QgsProcessingParameterNumber(
            self.SEED, self.tr("Random seed"), QgsProcessingParameterNumber.Integer, 0, minValue=0))
        defaults = FilterParams()
        for name in EXPOSED:
            value = getattr(defaults, name)
            kind = QgsProcessingParameterNumber.Integer if isinstance(value, int) else \
                QgsProcessingParameterNumber.Double
            label, help_text = PARAMETER_HELP[name]
            p = QgsProcessingParameterNumber(name.upper(), self.tr(label), kind, value)
            p.setHelp(self.tr(help_text))
            p.setFlags(p.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
            self.addParameter(p)
        branch = QgsProcessingParameterEnum("BRANCH_PROPOSAL", self.tr("Branch taken at graph nodes"),
                                            options=list(BRANCH_PROPOSALS), defaultValue=0)
        branch.setFlags(branch.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        self.addParameter(branch)
        model = QgsProcessingParameterEnum("FILTER_MODEL", self.tr("Filter model"), options=list(MODELS),
                                           defaultValue=MODELS.index(ReplayConfig().model))
        model.setFlags(model.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        self.addParameter(model)
        self.add_extra_inputs()
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TRAJECTORY, self.tr("Filtered trajectory"), QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_LINES, self.tr("Trajectory lines"), QgsProcessing.TypeVectorLine, optional=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_REPORT, self.tr("Report"), self.tr("HTML files (*.html)"), optional=True))
        self.add_extra_outputs()

    # motion-recognition inputs (MODEL, POIS) and OUTPUT_DETECTIONS: POI resets (§V.3.5)
    MODEL = "MODEL"
    POIS = "POIS"
    POI_RADIUS = "POI_RADIUS"
    CORNERS = "CORNERS"
    OUTPUT_DETECTIONS = "OUTPUT_DETECTIONS"

    def add_extra_inputs(self):
        """MODEL (motion model .skops), POIS (POI layer), POI_RADIUS (R, m), CORNERS (where Co events come
        from): POI resets with POIS and a MODEL, or POIS alone with CORNERS=turns (corner resets only)."""
        from ...core.motion.detection import CORNER_SOURCES, DetectionParams

        self.addParameter(QgsProcessingParameterFile(self.MODEL, self.tr("Motion model (POI resets)"),
                                                     extension="skops", optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(self.POIS, self.tr("POI layer (POI resets)"),
                                                              [QgsProcessing.TypeVectorPoint], optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.POI_RADIUS, self.tr("POI search radius R (m)"),
                                                       QgsProcessingParameterNumber.Double,
                                                       DetectionParams().radius_m, minValue=0.1))
        self.addParameter(QgsProcessingParameterEnum(
            self.CORNERS, self.tr("Corners (POI resets) from"), list(CORNER_SOURCES),
            defaultValue=CORNER_SOURCES.index(REPLAY_CORNERS)))

    def add_extra_outputs(self):
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_DETECTIONS, self.tr("POI detections"),
                                                            QgsProcessing.TypeVectorPoint, optional=True))

    def make_observer(self, parameters, context, feedback, graph, trace, steps):
        """The POI observer (core.motion.detection.replay_observer), or None without MODEL and POIS."""
        from ...core.motion.detection import CORNER_SOURCES, DetectionParams, POIDatabase, replay_observer
        from ...core.motion.model import load_model

        model_path = self.parameterAsFile(parameters, self.MODEL, context)
        pois_src = self.parameterAsSource(parameters, self.POIS, context)
        corners = CORNER_SOURCES[self.parameterAsEnum(parameters, self.CORNERS, context)]
        if not model_path and pois_src is None:
            return None
        if pois_src is None:
            raise InputError("POI resets need a POIS layer (with MODEL)", field="POIS")
        if not model_path and corners != "turns":
            raise InputError(f"POI resets with CORNERS={corners} need a MODEL (without one: CORNERS=turns, "
                             "corner resets only)", field="MODEL")
        if graph is None:
            raise InputError("POI resets (MODEL, POIS) need a graph: give EDGES", field="EDGES")
        params = DetectionParams(radius_m=self.parameterAsDouble(parameters, self.POI_RADIUS, context),
                                 corners=corners)
        pois = POIDatabase.from_feature_set(feature_set(pois_src, feedback=feedback), graph.crs)
        model = load_model(model_path) if model_path else None
        observer, dropped = replay_observer(trace, graph, pois, model, params, steps)
        if dropped:
            feedback.pushWarning(f"{len(dropped)} POI(s) farther than {params.max_match_m:g} m from the graph are "
                                 f"not used: {', '.join(str(i) for i in dropped[:20])}")
        events = sum(not c.reason for c in observer.candidates)
        feedback.pushInfo(f"POI resets: {events} events from {len(observer.candidates)} candidates, "
                          f"{len(observer.pois)} POIs, R = {params.radius_m:g} m, corners from {corners}")
        return observer

    def write_extra_outputs(self, parameters, context, tables, out_crs):
        """The detections layer (one row per candidate, accepted or not), when the replay made any."""
        table = tables.get("detections")
        if table is None or parameters.get(self.OUTPUT_DETECTIONS) is None:
            return {}
        return {self.OUTPUT_DETECTIONS: write_table(self, parameters, self.OUTPUT_DETECTIONS, context, table, out_crs)}

    # ------------------------------------------------------------------ run
    def config(self, parameters, context):
        values = {name: self.parameterAsDouble(parameters, name.upper(), context) for name in EXPOSED}
        for name in EXPOSED:
            if isinstance(getattr(FilterParams(), name), int):
                values[name] = int(values[name])
        branch = BRANCH_PROPOSALS[self.parameterAsEnum(parameters, "BRANCH_PROPOSAL", context)]
        return ReplayConfig(particles=self.parameterAsInt(parameters, self.PARTICLES, context),
                            seed=self.parameterAsInt(parameters, self.SEED, context),
                            height=self.parameterAsDouble(parameters, self.HEIGHT, context),
                            model=MODELS[self.parameterAsEnum(parameters, "FILTER_MODEL", context)],
                            filter=FilterParams(branch_proposal=branch, **values))

    def process(self, parameters, context, feedback):
        trace = self.read_trace(parameters, context, feedback, need_reference_crs=True)
        edges_src = self.parameterAsSource(parameters, self.EDGES, context)
        edges = feature_set(edges_src, self.EDGES, feedback) if edges_src is not None else None
        graph = metric_graph(NavGraph.from_edge_features(edges)) if edges is not None else None  # once per replay
        config = self.config(parameters, context)
        crs = graph.crs if graph is not None else replay_crs(trace, trace.reference)
        if graph is None:
            feedback.pushInfo("no EDGES: PDR baseline" + (" and surface filter" if parameters.get(self.WALKABLE)
                                                          else "") + " only")
        start = None
        if parameters.get(self.START) not in (None, ""):
            pt = self.parameterAsPoint(parameters, self.START, context)
            pt_crs = crs_to_wkt(self.parameterAsPointCrs(parameters, self.START, context)) or \
                (edges.crs if edges is not None else None)
            if pt_crs is None:
                raise InputError("the START point has no CRS", field="START")
            start = transform_point(pt.x(), pt.y(), pt_crs, crs)
        walkable_src = self.parameterAsSource(parameters, self.WALKABLE, context)
        walkable = repaired_polygons(feature_set(walkable_src, feedback=feedback), self.WALKABLE, feedback) \
            if walkable_src is not None else None
        steps = replay_steps(trace, config, progress=progress_callback(feedback, 0, 10))
        observer = self.make_observer(parameters, context, feedback, graph, trace, steps)
        check_cancelled(feedback)
        result = run_replay(trace, graph, config,
                            start=start, start_level=optional_number(self, parameters, self.START_LEVEL, context),
                            observer=observer,
                            walkable=walkable, progress=progress_callback(feedback, 10, 90), steps=steps,
                            start_sigma=optional_number(self, parameters, self.START_SIGMA, context),
                            start_time=optional_number(self, parameters, self.START_TIME, context), crs=crs)
        self._log_summary(result, feedback)
        out_crs = edges.crs if edges is not None else result.crs
        name = trace.name or Path(self.trace_path(parameters, context)).stem
        tables = {t.name: t for t in replay_tables(result, name, trace.meta.get("t0_unix"),
                                                  observer.detections if observer is not None else (),
                                                  self._to_output(result.crs, out_crs))}
        outputs = {self.OUTPUT_TRAJECTORY: write_table(self, parameters, self.OUTPUT_TRAJECTORY, context,
                                                       tables["trajectory"], out_crs)}
        if parameters.get(self.OUTPUT_LINES) is not None:
            outputs[self.OUTPUT_LINES] = write_table(self, parameters, self.OUTPUT_LINES, context, tables["tracks"],
                                                     out_crs)
        report = self.parameterAsFileOutput(parameters, self.OUTPUT_REPORT, context)
        if report:
            write_report(report, [from_replay(name, result, observer.detections if observer is not None else ())],
                         title=f"PedNav replay: {trace.name}",
                         layers=level_map(result.crs, metric_graph(graph) if graph is not None else None, walkable),
                         context=self.report_context(parameters, context))
            outputs[self.OUTPUT_REPORT] = report
        outputs.update(self.write_extra_outputs(parameters, context, tables, out_crs))
        feedback.setProgress(100)
        return outputs

    @staticmethod
    def _to_output(src, dst):
        if dst is None or parse_crs(src) == parse_crs(dst):
            return lambda x, y: (np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        t = Transformer.from_crs(parse_crs(src), parse_crs(dst), always_xy=True)
        return lambda x, y: tuple(np.asarray(v, dtype=float) for v in t.transform(x, y))

    @staticmethod
    def _log_summary(result, feedback):
        skipped = int(result.steps.meta.get("skipped_before_start", 0))
        start = result.start.describe() if result.start is not None else result.start_source
        feedback.pushInfo(f"{len(result)} steps; start: {start}"
                          + (f"; {skipped} step(s) before the start time left out" if skipped else ""))
        feedback.pushInfo(f"start level {result.start_level:g} from {result.level_source}"
                          if np.isfinite(result.start_level) else "start level unknown")
        if result.has_graph:
            f = result.filtered
            feedback.pushInfo(f"{int(f['resampled'].sum())} resamplings, {int(f['recovered'].sum())} recoveries; "
                              f"GNSS: {int(result.gnss.accepted.sum())}/{len(result.gnss)} fixes accepted")
        for run, st in result.stats.items():
            if st["n"]:
                floors = (f"{st['wrong_floor']} of {st['floor_checked']} with a reference floor on a wrong floor"
                          if st["floor_checked"] else "floors not checked (no floor on the reference or the run)")
                feedback.pushInfo(f"{run}: {st['n']} points evaluated, mean {st['mean']:.2f} m, p75 {st['p75']:.2f} "
                                  f"m, max {st['max']:.2f} m; {floors}")
