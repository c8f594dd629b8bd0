"""pednav:detectpois – online POI detection on a trace with a motion model and a POI layer."""

from pyproj import Transformer
from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)
from shapely.geometry import Point

from ...core.crs import parse_crs
from ...core.errors import InputError
from ...core.feature_sets import Feature
from ...core.motion.detection import (
    CORNER_SOURCES,
    DETECTION_FIELDS,
    DetectionParams,
    POIDatabase,
    detect_pois,
    detection_records,
    trace_positions,
)
from ...core.motion.model import load_model
from ..base import (
    PedNavAlgorithm,
    check_geometry_kind,
    crs_to_wkt,
    feature_set,
    progress_callback,
    write_features,
)
from ..trace_inputs import TraceInputs

POSITION_SOURCES = ["auto", "reference", "pdr"]


def poi_database(source, metric_crs, feedback=None):
    """The POI layer (poi_id, type, level, source, x, y) as a POIDatabase in ``metric_crs``."""
    return POIDatabase.from_feature_set(check_geometry_kind(feature_set(source, "POIS", feedback), "POIS", "point"),
                                        metric_crs)


def detection_features(rows, metric_crs, out_crs):
    """Detection rows as core Features in ``out_crs``."""
    to_out = None
    if out_crs is not None and parse_crs(out_crs) != parse_crs(metric_crs):
        tr = Transformer.from_crs(parse_crs(metric_crs), parse_crs(out_crs), always_xy=True)
        to_out = tr.transform
    return [Feature(i, Point(xy) if xy is not None else None, attrs)
            for i, (attrs, xy) in enumerate(detection_records(rows, to_out))]


MAX_CONFIRM = 1000  # windows to confirm a detection (the default is 3)


class DetectPois(TraceInputs, PedNavAlgorithm):
    INPUT = TRACE = "INPUT"
    MODEL = "MODEL"
    POIS = "POIS"
    POSITIONS = "POSITIONS"
    RADIUS = "RADIUS"
    RHO_BAND = "RHO_BAND"
    HOP = "HOP"
    CONFIRM = "CONFIRM"
    CORNERS = "CORNERS"
    OUTPUT_DETECTIONS = "OUTPUT_DETECTIONS"

    ALG_ID = "detectpois"
    DISPLAY_NAME = "Detect POIs along a trace"
    GROUP = "Motion recognition"
    GROUP_ID = "motion"
    TAGS = ("poi", "stairs", "elevator", "door", "corner", "detection", "motion")
    DOES = ("Finds where a walk passes points of interest (corners, stairs ends, elevators, doors) from its sensor "
            "signal and the POI layer, over the whole trace and without the particle filter: to see what the POI "
            "resets of a replay would use, false positives included.")
    GIVE = (
        "Trace: a file (INPUT) or a folder (INPUT_FOLDER).",
        "Motion model: a .skops model from Train motion model (the trace must carry the model's sensors); optional "
        "when corners come from turns (corners only).",
        "POI layer: from Extract POIs from the map (fields poi_id, type Co/US/DS/E/Do, level, source, x, y; for "
        "corners angle, arm_a, arm_b).",
        "Searched positions: where to search: the trace's reference, a PDR track launched from the first GNSS "
        "fix, or auto (the reference when present). In a replay the filter's position is used instead.",
        "Search radius R (m): the nearest POI of the detected type within it is taken.",
        "Window-length tolerance ρ, hop between windows (s), windows to confirm: see Method.",
        "Corners from: turns (default): the turns of the PDR heading (a change of 50° or more within seconds, "
        "walking before and after, not on stairs or in a lift), matched only to a map corner whose angle is within "
        "35° of the turn, turning to the same side (fields arm_a / arm_b) when the direction of travel is known; "
        "classifier: the model's Co class (it found no corner on the real walks: docs/motion.md, Corners); both: "
        "the two, a classifier corner near a turn being that turn.",
    )
    GET = (
        "POI detections: one point per candidate, accepted or rejected (at the POI when one was found, else at the "
        "searched position): time, class, type, ρ, window length, searched position, POI found, poi_id, distance, "
        "accepted, jump size and the reason; for turns their signed angle (+ right), confidence and the matched "
        "corner's angle.",
    )
    METHOD = (
        "Thesis §IV.4.6, §V.3.5, Figure 56. The signal is cut into windows of each length the model was trained "
        "with (1.5 s) and of the mean duration of its variable classes (corners, doors), every HOP s; each window "
        "is classified and weighed by ρ = t_window / t_mean(class) (E. 76), rejected outside "
        "[1 − RHO_BAND, 1 + RHO_BAND]. A class names a POI directly (Co → Co, EU/ED → E, Do_Entry/Do_Exit → Do) "
        "after CONFIRM consecutive windows, or a sequence does (NW then US = bottom of stairs DS, US then NW = top "
        "US, NW then DS = top US, DS then NW = bottom DS); Static gives nothing. The nearest POI of that type "
        "within RADIUS (R) of the searched position is then looked up."
    )

    def initAlgorithm(self, config=None):
        d = DetectionParams()
        self.add_trace_file_or_folder()
        self.addParameter(QgsProcessingParameterFile(self.MODEL, self.tr("Motion model (optional with corners "
                                                                         "from turns)"), extension="skops",
                                                     optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(self.POIS, self.tr("POI layer"),
                                                              [QgsProcessing.TypeVectorPoint]))
        self.addParameter(QgsProcessingParameterEnum(self.POSITIONS, self.tr("Searched positions"),
                                                     POSITION_SOURCES, defaultValue=0))
        for name, label, value, kind in (
                (self.RADIUS, "Search radius R (m)", d.radius_m, QgsProcessingParameterNumber.Double),
                (self.RHO_BAND, "Window-length tolerance ρ (±)", d.rho_band, QgsProcessingParameterNumber.Double),
                (self.HOP, "Hop between windows (s)", d.hop_s, QgsProcessingParameterNumber.Double),
                (self.CONFIRM, "Windows to confirm", d.confirm, QgsProcessingParameterNumber.Integer)):
            limit = {"maxValue": MAX_CONFIRM} if name == self.CONFIRM else {}  # an Integer beyond 2^31 reads as 0
            self.addParameter(QgsProcessingParameterNumber(name, self.tr(label), kind, value, minValue=0, **limit))
        self.addParameter(QgsProcessingParameterEnum(self.CORNERS, self.tr("Corners from"), list(CORNER_SOURCES),
                                                     defaultValue=CORNER_SOURCES.index(d.corners)))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_DETECTIONS, self.tr("POI detections"),
                                                            QgsProcessing.TypeVectorPoint))

    def process(self, parameters, context, feedback):
        from ...core.traces import load_trace

        trace = load_trace(self.trace_path(parameters, context))
        model_path = self.parameterAsFile(parameters, self.MODEL, context)
        params = DetectionParams(hop_s=self.parameterAsDouble(parameters, self.HOP, context),
                                 rho_band=self.parameterAsDouble(parameters, self.RHO_BAND, context),
                                 confirm=self.parameterAsInt(parameters, self.CONFIRM, context),
                                 radius_m=self.parameterAsDouble(parameters, self.RADIUS, context),
                                 corners=CORNER_SOURCES[self.parameterAsEnum(parameters, self.CORNERS, context)])
        if not model_path and params.corners != "turns":
            raise InputError(f"CORNERS={params.corners} needs a MODEL (without one: CORNERS=turns, corners only)",
                             field="MODEL")
        model = load_model(model_path) if model_path else None
        source = POSITION_SOURCES[self.parameterAsEnum(parameters, self.POSITIONS, context)]
        positions, metric, used = trace_positions(trace, source)
        feedback.pushInfo(f"searching POIs around the {used} positions" +
                          (" (SIMULATED trace)" if trace.simulated else ""))
        pois_src = self.parameterAsSource(parameters, self.POIS, context)
        if pois_src is None:
            raise InputError("no POI layer given", field="POIS")
        pois = poi_database(pois_src, metric, feedback)
        rows = detect_pois(trace, model, pois, positions, params, progress_callback(feedback, 0, 90))
        n_acc = sum(r["accepted"] for r in rows)
        feedback.pushInfo(f"{len(rows)} candidates, {n_acc} accepted")
        out_wkt = crs_to_wkt(pois_src.sourceCrs())
        feats = detection_features(rows, metric, out_wkt)
        return {self.OUTPUT_DETECTIONS: write_features(self, parameters, self.OUTPUT_DETECTIONS, context, feats,
                                                       DETECTION_FIELDS, QgsWkbTypes.Point, out_wkt or metric)}
