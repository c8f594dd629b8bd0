"""pednav:pdr – pedestrian dead reckoning of a trace: one point per step and the PDR track."""

import numpy as np
from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsWkbTypes,
)

from ...core.feature_sets import Feature
from ...core.pdr import PdrParams, run_pdr
from ...core.pdr.output import STEP_FIELDS, TRACK_FIELDS, pdr_frame, resolve_start, step_features
from ..base import PedNavAlgorithm, check_cancelled, crs_to_wkt, progress_callback, write_features
from ..trace_inputs import TraceInputs
from .replay import optional_number

DEFAULTS = PdrParams()


class Pdr(TraceInputs, PedNavAlgorithm):
    TRACE = "TRACE"
    SKIP_BAD_LINES = "SKIP_BAD_LINES"
    HEIGHT = "HEIGHT"
    A = "A"
    B = "B"
    C = "C"
    DECLINATION = "DECLINATION"
    FLOOR_HEIGHT = "FLOOR_HEIGHT"
    OUTPUT_STEPS = "OUTPUT_STEPS"
    OUTPUT_TRACK = "OUTPUT_TRACK"

    ALG_ID = "pdr"
    DISPLAY_NAME = "Pedestrian dead reckoning (PDR)"
    GROUP = "Traces and PDR"
    GROUP_ID = "traces"
    TAGS = ("pdr", "step", "heading", "dead reckoning", "barometer", "imu")
    DOES = ("Turns a recorded handheld walk into its steps (time, length, heading, level) and the track they draw "
            "from a start point, without a map.")
    GIVE = (
        "Trace: a file (TRACE) or a folder (TRACE_FOLDER) in any format PedNav reads (docs/formats.md).",
        "Reference file (optional): a ground truth on the trace's clock (e.g. a table time E N [height]), used for "
        "the start; Reference CRS: its CRS when it names none.",
        "Floor map / floor info: a Microsoft trace's geojson_map.json / floor_info.json (default: found beside the "
        "trace or one folder up).",
        "User height (m): scales the step length.",
        f"Step-length parameters a, b, c (defaults {DEFAULTS.a}, {DEFAULTS.b}, {DEFAULTS.c}).",
        "Magnetic declination (degrees, east positive; default 0): the place's and date's (no geomagnetic model "
        "offline).",
        f"Floor height (m, default {DEFAULTS.floor_height}): the height of one level, to count level changes.",
    )
    GET = (
        "PDR steps: one point per step: step, time (s, trace clock), step_length (m), frequency (Hz), heading "
        "(degrees clockwise from grid north), height (m from the start; NULL without a barometer), level_change "
        "(signed levels at that step), level.",
        "PDR track: one line, with the start's source, σ and time and the number of steps left out before it.",
        "Both in the metric CRS (UTM zone) of the trace's positions or of the start point.",
    )
    NOTES = (
        "Start point (optional, with its uncertainty σ); without it, as in Replay a walk: the reference at the "
        "start time (e.g. the first IPIN POSI landmark), else the first GNSS fix near the first step that passes "
        "the GNSS test and reports its accuracy, else (0, 0) in a local frame.",
        "Start time (s, trace clock; default the first landmark's time of a landmark reference, e.g. IPIN POSI): "
        "earlier steps (e.g. calibration motions before an IPIN walk) are left out.",
        "Start level (default: the reference's level at the start): the steps' level is it plus the barometric "
        "changes (NULL when unknown).",
    )
    METHOD = (
        "Thesis §II.2. Steps are peaks of the low-passed acceleration norm (adaptive threshold, minimum step "
        "period); the step frequency f is estimated separately from a sliding spectrum; the step length is "
        "s = h·(a·f + b) + c (E. 15, h the user height); the heading comes from a gyro/magnetometer/accelerometer "
        "complementary filter (declination added, grid convergence applied); the barometer gives the height and "
        "the level changes (stairs or elevator from the vertical speed). a, b, c were calibrated on the IPIN 2023, "
        "Microsoft competition and HCU landmarks with h = 1.75 m (docs/traces.md). The GNSS test for a start: "
        "accuracy ≤ 15 m and ≥ 4 satellites in use, or SNR/HDOP. A trace without positions starts at (0, 0): its "
        "steps are computed all the same."
    )

    def initAlgorithm(self, config=None):
        self.add_trace_parameters()
        self.addParameter(QgsProcessingParameterBoolean(self.SKIP_BAD_LINES, self.tr("Skip malformed lines"), False))
        self.addParameter(QgsProcessingParameterNumber(
            self.HEIGHT, self.tr("User height (m)"), QgsProcessingParameterNumber.Double, 1.75, minValue=0.5,
            maxValue=2.5))
        self.add_start_parameters()
        for name, value in ((self.A, DEFAULTS.a), (self.B, DEFAULTS.b), (self.C, DEFAULTS.c)):
            self.addParameter(QgsProcessingParameterNumber(
                name, self.tr(f"Step-length parameter {name.lower()}"), QgsProcessingParameterNumber.Double, value))
        self.addParameter(QgsProcessingParameterNumber(
            self.DECLINATION, self.tr("Magnetic declination (degrees, east positive)"),
            QgsProcessingParameterNumber.Double, 0.0, minValue=-90, maxValue=90))
        self.addParameter(QgsProcessingParameterNumber(
            self.FLOOR_HEIGHT, self.tr("Floor height (m)"), QgsProcessingParameterNumber.Double,
            DEFAULTS.floor_height, minValue=1.0, maxValue=20.0))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_STEPS, self.tr("PDR steps"), QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TRACK, self.tr("PDR track"), QgsProcessing.TypeVectorLine))
        self.addOutput(QgsProcessingOutputNumber("STEP_COUNT", self.tr("Steps")))
        self.addOutput(QgsProcessingOutputNumber("DISTANCE", self.tr("Distance (m)")))

    def process(self, parameters, context, feedback):
        trace = self.read_trace(parameters, context, feedback, need_reference_crs=True,
                                skip_bad_lines=self.parameterAsBool(parameters, self.SKIP_BAD_LINES, context))
        params = DEFAULTS.with_(
            a=self.parameterAsDouble(parameters, self.A, context),
            b=self.parameterAsDouble(parameters, self.B, context),
            c=self.parameterAsDouble(parameters, self.C, context),
            declination_deg=self.parameterAsDouble(parameters, self.DECLINATION, context),
            floor_height=self.parameterAsDouble(parameters, self.FLOOR_HEIGHT, context))
        start = start_crs = None
        if parameters.get(self.START) not in (None, ""):
            point = self.parameterAsPoint(parameters, self.START, context)
            start, start_crs = (point.x(), point.y()), crs_to_wkt(self.parameterAsPointCrs(parameters, self.START,
                                                                                         context))
        frame = pdr_frame(trace, start, start_crs)
        check_cancelled(feedback)
        steps = run_pdr(trace, self.parameterAsDouble(parameters, self.HEIGHT, context), params, frame=frame,
                        progress=progress_callback(feedback, 0, 90))
        if trace.step_count:  # a step counter's ground truth (Oxford)
            feedback.pushInfo(f"ground-truth step count {trace.step_count}: {len(steps)} steps detected, "
                              f"{100.0 * (len(steps) - trace.step_count) / trace.step_count:+.2f} %")
        if not len(steps):
            acc = trace.acc
            feedback.pushWarning(f"{trace.source}, field 'acc': no step detected in {acc.t[-1] - acc.t[0]:.0f} s of "
                                 "accelerometer samples: the phone did not move like a walker's (lying still, or the "
                                 "walk is not in this trace); the outputs are empty")
        begin, steps = resolve_start(trace, steps, frame, start, start_crs,
                                     optional_number(self, parameters, self.START_SIGMA, context),
                                     optional_number(self, parameters, self.START_TIME, context),
                                     optional_number(self, parameters, self.START_LEVEL, context))
        skipped = int(steps.meta.get("skipped_before_start", 0))
        feedback.pushInfo(f"start: {begin.describe()}"
                          + (f"; {skipped} step(s) before the start time left out" if skipped else ""))
        feats, line = step_features(steps, (begin.x, begin.y), begin.level)
        crs = frame.metric.to_wkt() if frame is not None else None
        distance = float(steps.length.sum())
        track = [Feature(0, line, {"steps": len(steps), "length": distance, "start": begin.source,
                                   "duration": float(steps.t[-1] - steps.t[0]) if len(steps) else 0.0,
                                   "start_sigma": begin.sigma if np.isfinite(begin.sigma) else None,
                                   "start_time": begin.t if np.isfinite(begin.t) else None,
                                   "skipped_steps": skipped})]
        for seg in steps.meta["vertical_segments"]:
            if seg["t_change"] >= (steps.t[0] if len(steps) else 0.0):
                feedback.pushInfo(f"{seg['mode']} {seg['levels']:+d} level(s), {seg['dh']:+.1f} m, "
                                  f"{seg['t_start']:.1f}–{seg['t_end']:.1f} s")
        check_cancelled(feedback)
        return {
            self.OUTPUT_STEPS: write_features(self, parameters, self.OUTPUT_STEPS, context, feats, STEP_FIELDS,
                                              QgsWkbTypes.Point, crs),
            self.OUTPUT_TRACK: write_features(self, parameters, self.OUTPUT_TRACK, context, track, TRACK_FIELDS,
                                              QgsWkbTypes.LineString, crs),
            "STEP_COUNT": len(steps), "DISTANCE": distance}
