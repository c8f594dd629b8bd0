"""pednav:simulatewalk – simulate a handheld walk along a route; PedNav CSV trace + ground truth."""

from dataclasses import replace

from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputFile,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

from ...core.crs import LocalFrame
from ...core.simulate import SimParams, route_parts_from_features, simulate_walk
from ...core.traces import write_pednav_csv
from ...core.traces.summary import REFERENCE_FIELDS, reference_features
from ..base import REPLACE, PedNavAlgorithm, check_cancelled, check_geometry_kind, feature_set, write_features

DEFAULTS = SimParams()
NUMBERS = (  # parameter, SimParams field, label, min, max
    ("SEED", None, "Random seed", 0, 2 ** 31 - 1),
    ("CADENCE", "cadence", "Cadence (steps/s)", 0.5, 3.0),
    ("STEP_SCALE", "step_scale", "Step-length scale of this user", 0.5, 1.5),
    ("HEIGHT", "user_height", "User height (m)", 0.5, 2.5),
    ("RATE", "rate", "IMU rate (Hz)", 20.0, 500.0),
    ("MISALIGNMENT", "misalignment_deg", "Mean hand misalignment (degrees)", -90.0, 90.0),
    ("DECLINATION", "declination_deg", "Magnetic declination (degrees)", -90.0, 90.0),
    ("STOREY_HEIGHT", "storey_height", "Height of one level (m)", 1.0, 20.0),
    ("P_MISSED", "p_missed", "Probability of a missed step", 0.0, 0.5),
    ("P_EXTRA", "p_extra", "Probability of an extra step", 0.0, 0.5),
)


class SimulateWalk(PedNavAlgorithm):
    INPUT = "INPUT"
    LEVEL_FIELD = "LEVEL_FIELD"
    INDOOR_FIELD = "INDOOR_FIELD"
    KIND_FIELD = "KIND_FIELD"
    OUTPUT = "OUTPUT"
    OUTPUT_REFERENCE = "OUTPUT_REFERENCE"

    ALG_ID = "simulatewalk"
    DISPLAY_NAME = "Simulate a handheld walk"
    GROUP = "Traces and PDR"
    GROUP_ID = "traces"
    TAGS = ("simulate", "trace", "synthetic", "imu", "gnss", "ground truth")
    DOES = ("Simulates what a phone held in front of the chest records along a route, with exact ground truth: "
            "test walks for PDR, replays and motion models where no recording exists.")
    GIVE = (
        "Route: a line layer (e.g. from Plan accessible route, or drawn by hand), walked feature after feature (a "
        "feature is reversed when that joins it to the previous one).",
        "Level field: the level(s) of each feature (0, 1, or 0;1 for stairs/elevators between two levels).",
        "Indoor field: 1/true/yes/indoor or 0/false/no/outdoor (default indoor).",
        "Kind field: walk, stairs (or steps) or elevator (or lift; the ride happens at the feature's first "
        "vertex).",
        "Random seed: the same route, parameters and seed give the same output.",
        "Cadence, step-length scale, user height, IMU rate, hand misalignment, declination, height of one level, "
        "missed and extra step probabilities: the walker and the phone.",
    )
    GET = (
        "Trace folder in PedNav's CSV schema: acc/gyro/mag/pressure/gnss.csv, reference.csv, labels.csv (the "
        "events Co, US, DS, NW, Static, EU, ED, Do_Entry, Do_Exit), true_steps.csv, trace.json (docs/traces.md).",
        "Ground truth: points (10 Hz) with time fields.",
    )
    NOTES = ("A trace folder that is not empty is refused unless Replace is set; then it is replaced whole (no "
             "file of an earlier trace is left beside the new one).",)
    METHOD = (
        "Steps at the cadence (a little irregular) with E. 15 step lengths times the "
        "user's scale (0.30 m treads on stairs), accelerometer with step impacts, gyroscope with bias and noise, "
        "magnetometer with declination and spatially correlated indoor disturbances, a slowly wandering hand "
        "misalignment, missed and extra steps, barometer on stairs and in elevators, GNSS fixes outdoors only "
        "(correlated noise, HDOP up and SNR down near the indoor parts), a pause at each indoor/outdoor door."
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFeatureSource(
            self.INPUT, self.tr("Route"), [QgsProcessing.TypeVectorLine]))
        for name, label in ((self.LEVEL_FIELD, "Level field"), (self.INDOOR_FIELD, "Indoor field"),
                            (self.KIND_FIELD, "Kind field (walk / stairs / elevator)")):
            self.addParameter(QgsProcessingParameterField(name, self.tr(label), parentLayerParameterName=self.INPUT,
                                                          optional=True))
        for name, attr, label, lo, hi in NUMBERS:
            kind = QgsProcessingParameterNumber.Integer if attr is None else QgsProcessingParameterNumber.Double
            default = 0 if attr is None else getattr(DEFAULTS, attr)
            self.addParameter(QgsProcessingParameterNumber(name, self.tr(label), kind, default, minValue=lo,
                                                           maxValue=hi))
        self.addParameter(QgsProcessingParameterFolderDestination(self.OUTPUT, self.tr("Trace folder")))
        self.addParameter(QgsProcessingParameterBoolean(
            REPLACE, self.tr("Replace the trace folder when it is not empty (its whole content)"), False))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_REFERENCE, self.tr("Ground truth"), QgsProcessing.TypeVectorPoint))
        self.addOutput(QgsProcessingOutputFile("TRACE", self.tr("trace.json of the simulated trace")))

    def process(self, parameters, context, feedback):
        source = self.parameterAsSource(parameters, self.INPUT, context)
        route = check_geometry_kind(feature_set(source, "route", feedback), self.INPUT, "line")
        frame = LocalFrame.for_geometries(route.crs, [f.geometry for f in route], what="route layer")
        for f in route:
            f.geometry = frame.geometry_to_metric(f.geometry)
        fields = {name: self.parameterAsString(parameters, name, context) or None
                  for name in (self.LEVEL_FIELD, self.INDOOR_FIELD, self.KIND_FIELD)}
        parts = route_parts_from_features(route, fields[self.LEVEL_FIELD], fields[self.INDOOR_FIELD],
                                          fields[self.KIND_FIELD], what="route layer")
        values = {attr: self.parameterAsDouble(parameters, name, context) for name, attr, *_ in NUMBERS if attr}
        seed = self.parameterAsInt(parameters, "SEED", context)
        check_cancelled(feedback)
        trace = simulate_walk(parts, replace(DEFAULTS, **values), seed=seed,
                              crs=frame.metric.to_wkt())
        feedback.pushInfo(f"{trace.time_span()[1]:.1f} s, {len(trace.meta['true_steps']['t'])} steps, "
                          f"{len(trace.gnss) if trace.gnss is not None else 0} GNSS fixes, "
                          f"{len(trace.meta['labels'])} labelled events")
        check_cancelled(feedback)
        folder = self.parameterAsString(parameters, self.OUTPUT, context)
        write_pednav_csv(trace, folder)
        ref, ref_crs = reference_features(trace)
        dest = write_features(self, parameters, self.OUTPUT_REFERENCE, context, ref, REFERENCE_FIELDS,
                              QgsWkbTypes.Point, ref_crs)
        return {self.OUTPUT: folder, self.OUTPUT_REFERENCE: dest, "TRACE": f"{folder}/trace.json"}
