"""pednav:evaluate – compare trajectory layers against a reference."""

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterString,
    QgsWkbTypes,
)

from ...core.crs import LocalFrame
from ...core.errors import InputError
from ...core.feature_sets import Feature
from ...core.report import TraceReport, write_report
from ...core.traces.model import Reference
from ...core.traces.reference import load_reference
from ...core.trajectory_evaluation import (
    COUNT_KEYS,
    STAT_KEYS,
    MetricReference,
    error_stats,
    errors_at_steps,
    evaluate,
    trajectory_from_features,
)
from ..base import PedNavAlgorithm, check_cancelled, feature_set, write_features

TABLE_FIELDS = [("layer", str)] + [(k, int if k in COUNT_KEYS else float) for k in STAT_KEYS]


DEFAULT_LEVEL_FIELD = "level"


def floor_note(stats, layer_level, level_field):
    """What was said about floors for one layer (log and report)."""
    if not layer_level:
        return f"no field '{level_field}': floors not checked" if level_field else "floors not checked (no LEVEL_FIELD)"
    if not stats["floor_checked"]:
        return "floors not checked: no point has a floor on both the layer and the reference"
    return f"{stats['wrong_floor']} of {stats['floor_checked']} points with a floor on both sides on a wrong floor"


class Evaluate(PedNavAlgorithm):
    INPUT = "INPUT"
    TIME_FIELD = "TIME_FIELD"
    LEVEL_FIELD = "LEVEL_FIELD"
    REFERENCE = "REFERENCE"
    REFERENCE_LAYER = "REFERENCE_LAYER"
    REFERENCE_TIME_FIELD = "REFERENCE_TIME_FIELD"
    OUTPUT_TABLE = "OUTPUT_TABLE"
    OUTPUT_REPORT = "OUTPUT_REPORT"

    ALG_ID = "evaluate"
    DISPLAY_NAME = "Evaluate trajectories against a reference"
    GROUP = "Navigation"
    GROUP_ID = "navigation"
    TAGS = ("error", "ground truth", "statistics", "ipin", "trajectory")
    DOES = ("Measures how far trajectories are from a reference (error statistics, wrong floors, IPIN score), to "
            "compare graphs, traces or settings, e.g. the filtered trajectories of several replays.")
    GIVE = (
        "Trajectory layers: point layers with a time field (seconds on the trace's clock) and optionally a level "
        "field, e.g. the Filtered trajectory of Replay a walk.",
        "Time field / Level field: their names (default 'time' and 'level'; an empty level field: no floors). A "
        "layer without the default 'level' field (e.g. the PDR steps of a walk with no known start level) is "
        "evaluated without floors; the log and report say so.",
        "Reference file: reference positions (a trace with its reference, e.g. IPIN POSI, or GPX); or Reference "
        "point layer with its Reference time field (and 'level' when present).",
    )
    GET = (
        "Error statistics: one row per layer: n, mean, median, RMSE, 75th and 95th percentile and max of the "
        "planimetric error (m), floor_checked (points with a floor on both sides), wrong_floor (those of them on "
        "another floor) and the IPIN score (75th percentile of the error + 15 m per wrong floor).",
        "Report: HTML with the error histograms, box plots, errors over time and the map.",
    )
    NOTES = (
        "A dense reference is interpolated at the trajectory times; landmarks (IPIN POSI) are matched at their own "
        "times.",
        "Layers are reprojected to the reference's metric CRS.",
    )
    METHOD = "Thesis §VI.2; the report's histograms and box plots are those of Figures 98 and 104."

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterMultipleLayers(
            self.INPUT, self.tr("Trajectory layers"), QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterString(self.TIME_FIELD, self.tr("Time field"), "time"))
        self.addParameter(QgsProcessingParameterString(self.LEVEL_FIELD, self.tr("Level field"),
                                                       DEFAULT_LEVEL_FIELD, optional=True))
        self.addParameter(QgsProcessingParameterFile(self.REFERENCE, self.tr("Reference file"), optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.REFERENCE_LAYER, self.tr("Reference point layer"), [QgsProcessing.TypeVectorPoint],
            optional=True))
        self.addParameter(QgsProcessingParameterField(
            self.REFERENCE_TIME_FIELD, self.tr("Reference time field"), "time", self.REFERENCE_LAYER,
            optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TABLE, self.tr("Error statistics"), QgsProcessing.TypeVector))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_REPORT, self.tr("Report"), self.tr("HTML files (*.html)"), optional=True))

    def _reference(self, parameters, context, feedback):
        path = self.parameterAsFile(parameters, self.REFERENCE, context)
        if path:
            return load_reference(path)  # any reference format (core.traces.reference)
        src = self.parameterAsSource(parameters, self.REFERENCE_LAYER, context)
        if src is None:
            raise InputError("give a REFERENCE file or a REFERENCE_LAYER")
        fs = feature_set(src, feedback=feedback)
        tf = self.parameterAsString(parameters, self.REFERENCE_TIME_FIELD, context) or "time"
        level = "level" if fs.features and "level" in fs.features[0].attributes else None
        t, x, y, lv = trajectory_from_features(fs, fs.crs, tf, level)
        return Reference(t=t, x=x, y=y, level=lv, crs=fs.crs)

    def process(self, parameters, context, feedback):
        layers = self.parameterAsLayerList(parameters, self.INPUT, context)
        if not layers:
            raise InputError("no trajectory layer given (parameter INPUT)")
        reference = self._reference(parameters, context, feedback)
        frame = LocalFrame.for_data(reference.crs, reference.x, reference.y, what="reference")
        ref = MetricReference.from_reference(reference, frame.metric)
        time_field = self.parameterAsString(parameters, self.TIME_FIELD, context) or "time"
        level_field = self.parameterAsString(parameters, self.LEVEL_FIELD, context) or None
        rows, traces = [], []
        for i, layer in enumerate(layers):
            check_cancelled(feedback)
            fs = feature_set(layer, layer.name(), feedback)
            layer_level = level_field
            if level_field and fs.features and level_field not in fs.features[0].attributes:
                if level_field != DEFAULT_LEVEL_FIELD:
                    raise InputError(f"no field '{level_field}'", source=layer.name(), field=level_field)
                layer_level = None  # e.g. an older pednav:pdr step layer
            t, x, y, lv = trajectory_from_features(fs, frame.metric, time_field, layer_level)
            series = evaluate(t, x, y, lv, ref)
            st = error_stats(series)
            rows.append(Feature(i, None, {"layer": layer.name(), **st}))
            mean = "–" if st["mean"] is None else f"{st['mean']:.2f} m"
            floors = floor_note(st, layer_level, level_field)
            feedback.pushInfo(f"{layer.name()}: {st['n']} points evaluated, mean error {mean}; {floors}")
            per_step = errors_at_steps(t, x, y, lv, ref).error
            traces.append(TraceReport(layer.name(), {layer.name(): (t, x, y, lv)},
                                      {layer.name(): (t, per_step)}, {layer.name(): st}, {}, (ref.x, ref.y, ref.level),
                                      [floors]))
            feedback.setProgress(100.0 * (i + 1) / len(layers))
        table = write_features(self, parameters, self.OUTPUT_TABLE, context, rows, TABLE_FIELDS,
                           QgsWkbTypes.NoGeometry, None)
        outputs = {self.OUTPUT_TABLE: table}
        report = self.parameterAsFileOutput(parameters, self.OUTPUT_REPORT, context)
        if report:
            write_report(report, traces, title="PedNav trajectory evaluation",
                         context=self.report_context(parameters, context))
            outputs[self.OUTPUT_REPORT] = report
        return outputs

