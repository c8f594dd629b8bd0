"""pednav:labelsegments – derive motion labels from a trace's reference and the map."""

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

from ...core.errors import InputError
from ...core.feature_sets import Feature
from ...core.motion.labels import LabelParams, derive_labels, write_labels_csv
from ..base import PedNavAlgorithm, feature_set, repaired_polygons, write_features
from ..trace_inputs import TraceInputs

TABLE_FIELDS = [("trace_id", str), ("t_start", float), ("t_end", float), ("class", str), ("simulated", bool),
                ("source", str), ("reason", str)]


class LabelSegments(TraceInputs, PedNavAlgorithm):
    INPUT = TRACE = "INPUT"
    BUILDINGS = "BUILDINGS"
    DOORS = "DOORS"
    TURN_DEG = "TURN_DEG"
    STRAIGHT_DEG = "STRAIGHT_DEG"
    STATIC_SPEED = "STATIC_SPEED"
    DOOR_TOLERANCE = "DOOR_TOLERANCE"
    OUTPUT = "OUTPUT"
    OUTPUT_TABLE = "OUTPUT_TABLE"

    ALG_ID = "labelsegments"
    DISPLAY_NAME = "Label motion segments from ground truth"
    GROUP = "Motion recognition"
    GROUP_ID = "motion"
    TAGS = ("labels", "motion", "classes", "stairs", "elevator", "door", "corner", "training")
    DOES = ("Labels a trace's motion (corners, stairs up/down, walking, standing, lift up/down, door entry/exit) "
            "from its reference trajectory and the map, instead of labelling by hand: training data for Train "
            "motion model.")
    GIVE = (
        "Trace: a file (INPUT) or a folder (INPUT_FOLDER), with a reference, in any format PedNav reads.",
        "Building outlines (optional): polygons, for door entries and exits.",
        "Doors (optional): door points/lines/polygons; a layer with a 'type' field (e.g. the POI layer) "
        "contributes only its 'Do' features.",
        "Corner threshold (°), straight walking tolerance (°), static below speed (m/s), door tolerance (m): see "
        "Method.",
    )
    GET = (
        "Labels CSV: trace_id, t_start, t_end, class, simulated, source: the input of Train motion model.",
        "Labelled segments: the same segments plus the stretches it could not decide (class NULL, with the "
        "reason).",
        "The log gives the count and duration per class.",
    )
    METHOD = (
        "Thesis Table 4 (classes Co, US, DS, NW, Static, EU, ED, Do_Entry, Do_Exit), §IV.4.4.2. Static where the "
        "reference stops (speed below STATIC_SPEED for ≥ 1.5 s; with landmark references only where a landmark "
        "repeats); NW on straight stretches (heading change over ±1.5 s below STRAIGHT_DEG); Co where the "
        "reference turns by more than TURN_DEG; stairs (US/DS) or lift (EU/ED) where the level changes, told "
        "apart by the barometric vertical speed (> 0.6 m/s: lift) and the horizontal speed (lift < 0.3 m/s); "
        "Do_Entry / Do_Exit where the reference crosses a building outline within DOOR_TOLERANCE of a door "
        "(3.5 s centred on the crossing)."
    )

    def initAlgorithm(self, config=None):
        self.add_trace_file_or_folder()
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.BUILDINGS, self.tr("Building outlines"), [QgsProcessing.TypeVectorPolygon], optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.DOORS, self.tr("Doors"), [QgsProcessing.TypeVectorAnyGeometry], optional=True))
        d = LabelParams()
        for name, label, value in ((self.TURN_DEG, "Corner threshold (°)", d.turn_deg),
                                   (self.STRAIGHT_DEG, "Straight walking tolerance (°)", d.straight_deg),
                                   (self.STATIC_SPEED, "Static below speed (m/s)", d.static_speed),
                                   (self.DOOR_TOLERANCE, "Door tolerance (m)", d.door_tolerance_m)):
            self.addParameter(QgsProcessingParameterNumber(name, self.tr(label), QgsProcessingParameterNumber.Double,
                                                           value, minValue=0.0))
        self.addParameter(QgsProcessingParameterFileDestination(self.OUTPUT, self.tr("Labels CSV"),
                                                                self.tr("CSV files (*.csv)")))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_TABLE, self.tr("Labelled segments"),
                                                            QgsProcessing.TypeVector, optional=True))

    def _geometries(self, parameters, name, context, feedback, door_filter=False):
        src = self.parameterAsSource(parameters, name, context)
        if src is None:
            return None, None
        fs = repaired_polygons(feature_set(src, feedback=feedback), name, feedback)
        feats = [f for f in fs.features if f.geometry is not None]
        if door_filter and feats and "type" in feats[0].attributes:
            feats = [f for f in feats if f.attributes.get("type") == "Do"]
        return [f.geometry for f in feats], fs.crs

    def process(self, parameters, context, feedback):
        from ...core.traces import load_trace

        path = self.trace_path(parameters, context)
        trace = load_trace(path)
        params = LabelParams(turn_deg=self.parameterAsDouble(parameters, self.TURN_DEG, context),
                             straight_deg=self.parameterAsDouble(parameters, self.STRAIGHT_DEG, context),
                             static_speed=self.parameterAsDouble(parameters, self.STATIC_SPEED, context),
                             door_tolerance_m=self.parameterAsDouble(parameters, self.DOOR_TOLERANCE, context))
        if params.straight_deg >= params.turn_deg:
            raise InputError(f"STRAIGHT_DEG ({params.straight_deg}) must be below TURN_DEG ({params.turn_deg})",
                             field="STRAIGHT_DEG")
        buildings, b_crs = self._geometries(parameters, self.BUILDINGS, context, feedback)
        doors, d_crs = self._geometries(parameters, self.DOORS, context, feedback, door_filter=True)
        if buildings and doors and b_crs != d_crs:
            raise InputError("BUILDINGS and DOORS must share one CRS", field="DOORS")
        segments, report = derive_labels(trace, buildings, doors, params, map_crs=b_crs or d_crs)
        feedback.pushInfo(("SIMULATED trace — " if trace.simulated else "") + report.summary())
        for note in report.notes:
            feedback.pushWarning(note)
        out_csv = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        write_labels_csv(segments, out_csv)
        outputs = {self.OUTPUT: out_csv}
        rows = [Feature(i, None, {"trace_id": s.trace_id, "t_start": s.t_start, "t_end": s.t_end, "class": s.label,
                                  "simulated": s.simulated, "source": s.source, "reason": None})
                for i, s in enumerate(segments)]
        rows += [Feature(len(rows) + i, None, {"trace_id": trace.name, "t_start": a, "t_end": b, "class": None,
                                               "simulated": trace.simulated, "source": "derived", "reason": why})
                 for i, (a, b, why) in enumerate(report.undecided)]
        rows.sort(key=lambda f: f.attributes["t_start"])
        if parameters.get(self.OUTPUT_TABLE) is not None:
            outputs[self.OUTPUT_TABLE] = write_features(self, parameters, self.OUTPUT_TABLE, context, rows,
                                                        TABLE_FIELDS, QgsWkbTypes.NoGeometry, None)
        return outputs
