"""pednav:importtrace – read a sensor trace; GNSS fixes and reference as point layers, plus a summary."""

from pathlib import Path

from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsWkbTypes,
)

from ...core.traces.summary import (
    GNSS_FIELDS,
    REFERENCE_FIELDS,
    gnss_features,
    reference_features,
    summary_html,
    summary_text,
)
from ..base import PedNavAlgorithm, check_cancelled, write_features
from ..trace_inputs import TraceInputs


class ImportTrace(TraceInputs, PedNavAlgorithm):
    INPUT = TRACE = "INPUT"
    SKIP_BAD_LINES = "SKIP_BAD_LINES"
    OUTPUT_GNSS = "OUTPUT_GNSS"
    OUTPUT_REFERENCE = "OUTPUT_REFERENCE"
    OUTPUT_SUMMARY = "OUTPUT_SUMMARY"

    ALG_ID = "importtrace"
    DISPLAY_NAME = "Import sensor trace"
    GROUP = "Traces and PDR"
    GROUP_ID = "traces"
    TAGS = ("trace", "imu", "gnss", "ipin", "gpx", "csv", "import")
    DOES = ("Reads a recorded (or simulated) handheld walk and shows what it holds: sensors, rates, gaps, GNSS "
            "fixes and reference positions, as layers and a summary. The input is never modified.")
    GIVE = (
        "Trace file (INPUT) or Trace folder (INPUT_FOLDER; a folder given as the file is accepted too), in any "
        "format PedNav reads, recognised from its content: IPIN logfiles, Microsoft Indoor Location Competition "
        "2.0 files, per-sensor CSV folders, Oxford step-counter CSVs, PedNav's own CSV schema, GPX and "
        "ground-truth tables (see Method; docs/formats.md lists every variant accepted and what is refused).",
        "Reference file (optional): a ground truth put on the trace's clock: a dense ground-truth table (e.g. "
        "GroundTruthZero2Four.csv) or any trace file carrying a reference; levels come from the trace's own "
        "landmarks.",
        "Reference CRS (optional): the CRS of reference positions that name none (tables, per-sensor folders: "
        "default EPSG:32632).",
        "Floor map / floor info (optional, Microsoft traces): geojson_map.json and floor_info.json; default: found "
        "beside the trace or one folder up.",
        "Skip malformed lines: off = the first malformed line stops the import with its file and line number; on = "
        "such lines are skipped, counted and reported in the summary.",
    )
    GET = (
        "GNSS fixes: WGS84 points with t (s from the trace start), time (a UTC date-time for the Temporal "
        "Controller), accuracy, hdop, snr, satellites, altitude; NULL where the log has no value.",
        "Reference positions: points in the reference CRS with t, time, level, height, kind.",
        "Summary: an HTML file (also as text in the log and the SUMMARY output): duration, samples and rate per "
        "sensor, gaps, duplicate and out-of-order timestamps, unit fixes (e.g. acceleration in g), missing sensors "
        "and skipped lines.",
    )
    METHOD = (
        "Formats: IPIN GetSensorData logfiles (ACCE;/GYRO;/MAGN;/PRES;/GNSS;/POSI; lines, POSI = reference "
        "landmarks); Microsoft Indoor Location Competition 2.0 files (TYPE_* lines, waypoints converted to WGS84 "
        "with the floor map); per-sensor CSV folders (acc.csv, gyr.csv, mag.csv, bar.csv, ref.csv; the folder or "
        "one file in it; tab, semicolon, comma or blank separators, times in s/ms/µs/ns since the epoch); Oxford "
        "step-counter CSVs; PedNav's own CSV schema (folder or single file); GPX (as GNSS fixes); ground-truth "
        "tables (time E N [height], any separator, the time unit told from the range)."
    )

    def initAlgorithm(self, config=None):
        self.add_trace_parameters()
        self.addParameter(QgsProcessingParameterBoolean(self.SKIP_BAD_LINES, self.tr("Skip malformed lines"), False))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_GNSS, self.tr("GNSS fixes"), QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_REFERENCE, self.tr("Reference positions"), QgsProcessing.TypeVectorPoint))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_SUMMARY, self.tr("Summary"), self.tr("HTML files (*.html)")))
        self.addOutput(QgsProcessingOutputString("SUMMARY", self.tr("Summary text")))
        self.addOutput(QgsProcessingOutputNumber("ISSUES", self.tr("Problems found")))

    def process(self, parameters, context, feedback):
        skip = self.parameterAsBool(parameters, self.SKIP_BAD_LINES, context)
        trace = self.read_trace(parameters, context, feedback, skip_bad_lines=skip)
        check_cancelled(feedback)
        text = summary_text(trace)
        for line in text.splitlines():
            feedback.pushInfo(line)
        gnss, gnss_crs = gnss_features(trace)
        ref, ref_crs = reference_features(trace)
        results = {"SUMMARY": text, "ISSUES": len(trace.issues)}
        results[self.OUTPUT_GNSS] = write_features(self, parameters, self.OUTPUT_GNSS, context, gnss, GNSS_FIELDS,
                                                   QgsWkbTypes.Point, gnss_crs)
        results[self.OUTPUT_REFERENCE] = write_features(self, parameters, self.OUTPUT_REFERENCE, context, ref,
                                                        REFERENCE_FIELDS, QgsWkbTypes.Point, ref_crs)
        html_path = self.parameterAsFileOutput(parameters, self.OUTPUT_SUMMARY, context)
        Path(html_path).write_text(summary_html(trace), encoding="utf-8")
        results[self.OUTPUT_SUMMARY] = html_path
        return results
