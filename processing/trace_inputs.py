"""The trace inputs of pednav:importtrace, pednav:pdr and pednav:replay, defined once: a trace file
*or* folder (also the trace of pednav:detectpois and pednav:labelsegments), a reference file, the CRS of a
reference that names none, and the Microsoft competition's floor map and floor info; read with
:func:`pednav.core.traces.open_trace`.

A folder is a valid trace, but QGIS 3.22 has no widget that picks a file or a folder, and its file
parameter refuses a folder ("Incorrect parameter value"). So the trace is two optional parameters, a
file (``TRACE``) and a folder (``TRACE_FOLDER``), exactly one of which must be given; the check is done
by the algorithm's ``checkParameterValues``, which also lets a folder through as ``TRACE`` itself (what
a ``qgis_process`` or ``processing.run`` user naturally types)."""

from pathlib import Path

from qgis.core import (
    QgsProcessingParameterCrs,
    QgsProcessingParameterFile,
)

from ..core.errors import InputError
from ..core.traces import open_trace
from .base import crs_to_wkt

REFERENCE = "REFERENCE"
REFERENCE_CRS = "REFERENCE_CRS"
FLOOR_MAP = "FLOOR_MAP"
FLOOR_INFO = "FLOOR_INFO"
JSON_FILTER = "JSON files (*.json *.geojson);;All files (*.*)"


class TraceInputs:
    """Mixin for an algorithm reading a trace: ``add_trace_parameters`` in ``initAlgorithm``,
    ``read_trace`` in ``process``.  ``TRACE`` names the file parameter, ``TRACE + "_FOLDER"`` the folder one."""

    TRACE = "TRACE"

    @property
    def trace_folder_name(self):
        return f"{self.TRACE}_FOLDER"

    START, START_SIGMA, START_TIME, START_LEVEL = "START", "START_SIGMA", "START_TIME", "START_LEVEL"

    def add_start_parameters(self):
        """START (point), START_SIGMA, START_TIME and START_LEVEL, all optional (core/start.py's order)."""
        from qgis.core import QgsProcessingParameterNumber, QgsProcessingParameterPoint

        double = QgsProcessingParameterNumber.Double
        self.addParameter(QgsProcessingParameterPoint(self.START, self.tr("Start point"), optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            self.START_SIGMA, self.tr("Start point uncertainty σ (m)"), double, optional=True, minValue=0.01))
        self.addParameter(QgsProcessingParameterNumber(
            self.START_TIME, self.tr("Start time (s, trace clock; steps before it are left out)"), double,
            optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.START_LEVEL, self.tr("Start level"), double,
                                                       optional=True))

    def add_trace_file_or_folder(self):
        """The trace as a file parameter and a folder parameter (exactly one to give; a folder typed as the file
        is let through by ``checkParameterValues``)."""
        self.addParameter(QgsProcessingParameterFile(
            self.TRACE, self.tr("Trace file (or give a trace folder below)"), optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.trace_folder_name, self.tr("Trace folder (per-sensor CSV files), instead of a file"),
            QgsProcessingParameterFile.Folder, optional=True))

    def add_trace_parameters(self, reference_help="Reference file (optional)"):
        """The trace (file or folder), its reference, the reference's CRS and the Microsoft floor files."""
        self.add_trace_file_or_folder()
        self.addParameter(QgsProcessingParameterFile(REFERENCE, self.tr(reference_help), optional=True))
        self.addParameter(QgsProcessingParameterCrs(
            REFERENCE_CRS, self.tr("Reference CRS (where the reference names none)"), optional=True))
        self.addParameter(QgsProcessingParameterFile(
            FLOOR_MAP, self.tr("Floor map geojson_map.json (Microsoft competition traces)"), fileFilter=JSON_FILTER,
            optional=True))
        self.addParameter(QgsProcessingParameterFile(
            FLOOR_INFO, self.tr("Floor info floor_info.json (Microsoft competition traces)"), fileFilter=JSON_FILTER,
            optional=True))

    def checkParameterValues(self, parameters, context):
        params = dict(parameters)
        given = params.get(self.TRACE)
        if isinstance(given, str) and given.strip() and Path(given.strip()).is_dir():
            params[self.TRACE], params[self.trace_folder_name] = None, given.strip()
        ok, message = super().checkParameterValues(params, context)
        if not ok:
            return ok, message
        have = [name for name in (self.TRACE, self.trace_folder_name) if params.get(name) not in (None, "")]
        if not have:
            return False, self.tr(f"Give a trace: a file ({self.TRACE}) or a folder ({self.trace_folder_name}).")
        if len(have) == 2:
            return False, self.tr(f"Give either {self.TRACE} or {self.trace_folder_name}, not both.")
        return True, ""

    def trace_path(self, parameters, context):
        """The trace file or folder given."""
        path = self.parameterAsFile(parameters, self.TRACE, context) or \
            self.parameterAsFile(parameters, self.trace_folder_name, context)
        if not path:
            raise InputError(f"no trace given (parameter {self.TRACE} or {self.trace_folder_name})")
        return path

    def read_trace(self, parameters, context, feedback, skip_bad_lines=False, need_reference_crs=False):
        """The trace with its reference; every problem found is pushed to the log as a warning."""
        path = self.trace_path(parameters, context)
        crs = self.parameterAsCrs(parameters, REFERENCE_CRS, context)
        reference_crs = (crs.authid() or crs_to_wkt(crs)) if crs.isValid() else None
        feedback.pushInfo(f"reading {path}")
        trace = open_trace(path, reference=self.parameterAsFile(parameters, REFERENCE, context) or None,
                           reference_crs=reference_crs,
                           floor_geojson=self.parameterAsFile(parameters, FLOOR_MAP, context) or None,
                           floor_info=self.parameterAsFile(parameters, FLOOR_INFO, context) or None,
                           skip_bad_lines=skip_bad_lines)
        for issue in trace.issues:
            feedback.pushWarning(f"[{issue.kind}] {issue.sensor}: {issue.message}")
        ref = trace.reference
        if need_reference_crs and ref is not None and len(ref) and ref.crs is None:
            raise InputError(f"the reference positions of {trace.meta.get('reference_file') or path} name no "
                             f"coordinate reference system: set {REFERENCE_CRS}"
                             + (f", or give {FLOOR_MAP} (the floor's geojson_map.json)"
                                if trace.meta.get("format") == "msilc" else ""), field=REFERENCE_CRS)
        return trace
