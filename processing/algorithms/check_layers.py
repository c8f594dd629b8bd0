"""pednav:checklayers – report CRS, counts, geometry problems and navigation tags of layers."""

from pathlib import Path

from qgis.core import (
    QgsProcessing,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProviderRegistry,
    QgsWkbTypes,
)

from ...core.checks import check_layer, render_html, tag_summary
from ...core.errors import InputError
from ...core.feature_sets import Feature
from ..base import PedNavAlgorithm, check_cancelled, feature_set, write_features

SUMMARY_FIELDS = [("layer", str), ("crs", str), ("features", int), ("geometry_types", str),
                  ("invalid", int), ("empty", int), ("tags", str)]
PROBLEM_FIELDS = [("layer", str), ("fid", int), ("problem", str), ("reason", str)]


def layer_label(layer):
    """The layer name, with the sub-layer of a multi-layer file (``APBorig lines``)."""
    parts = QgsProviderRegistry.instance().decodeUri(layer.providerType(), layer.source())
    sub = parts.get("layerName")
    return f"{layer.name()} {sub}" if sub and sub != layer.name() else layer.name()


class CheckLayers(PedNavAlgorithm):
    INPUT = "INPUT"
    OUTPUT_HTML = "OUTPUT_HTML"
    OUTPUT_TABLE = "OUTPUT_TABLE"
    OUTPUT_PROBLEMS = "OUTPUT_PROBLEMS"

    ALG_ID = "checklayers"
    DISPLAY_NAME = "Check map layers"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("check", "validity", "osm", "indoor", "crs")
    DOES = ("Checks vector layers before a graph is built from them: CRS, geometry problems and the navigation "
            "tags they carry. Nothing is modified.")
    GIVE = (
        "Input layers: any vector layers (for an .osm file add its 'multipolygons', 'lines' and 'points' "
        "sub-layers).",
    )
    GET = (
        "Report: an HTML page. For every layer: the CRS, the number of features and their geometry types, the "
        "invalid geometries (feature id and the GEOS reason), the empty and null geometries, and which navigation "
        "tags it carries (indoor, level, repeat_on, door, entrance, highway, stairs, elevator, building, ...) with "
        "their most common values.",
        "Layer summary: one row per layer.",
        "Geometry problems: one row per invalid, empty or null geometry.",
    )
    NOTES = ("Tags packed by GDAL into the OSM 'other_tags' field are read too.",)

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterMultipleLayers(
            self.INPUT, self.tr("Input layers"), QgsProcessing.TypeVector))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_HTML, self.tr("Report"), self.tr("HTML files (*.html)")))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TABLE, self.tr("Layer summary"), QgsProcessing.TypeVector))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_PROBLEMS, self.tr("Geometry problems"), QgsProcessing.TypeVector))
        self.addOutput(QgsProcessingOutputNumber("INVALID_COUNT", self.tr("Invalid geometries")))

    def process(self, parameters, context, feedback):
        layers = self.parameterAsLayerList(parameters, self.INPUT, context)
        if not layers:
            raise InputError("no input layer given (parameter INPUT)")
        reports = []
        for i, layer in enumerate(layers):
            check_cancelled(feedback)
            if not hasattr(layer, "getFeatures"):
                raise InputError(f"layer '{layer.name()}' is not a vector layer")
            report = check_layer(feature_set(layer, layer_label(layer), feedback))
            reports.append(report)
            feedback.pushInfo(f"{report.name}: {report.feature_count} features, CRS {report.crs}, "
                              f"{len(report.invalid)} invalid, {len(report.empty)} empty/null; "
                              f"tags: {tag_summary(report)}")
            for p in report.invalid[:20]:
                feedback.pushWarning(f"{report.name} feature {p.fid}: invalid geometry: {p.reason}")
            feedback.setProgress(100.0 * (i + 1) / len(layers))
        html_path = self.parameterAsFileOutput(parameters, self.OUTPUT_HTML, context)
        summary = [Feature(i, None, {"layer": r.name, "crs": r.crs, "features": r.feature_count,
                                     "geometry_types": ", ".join(sorted(r.geometry_types)),
                                     "invalid": len(r.invalid), "empty": len(r.empty), "tags": tag_summary(r)})
                   for i, r in enumerate(reports)]
        problems = [Feature(0, None, {"layer": r.name, "fid": p.fid, "problem": p.problem, "reason": p.reason})
                    for r in reports for p in r.problems]
        check_cancelled(feedback)
        table = write_features(self, parameters, self.OUTPUT_TABLE, context, summary, SUMMARY_FIELDS,
                               QgsWkbTypes.NoGeometry, None)
        problem_table = write_features(self, parameters, self.OUTPUT_PROBLEMS, context, problems, PROBLEM_FIELDS,
                                       QgsWkbTypes.NoGeometry, None)
        Path(html_path).write_text(render_html(reports), encoding="utf-8")
        return {self.OUTPUT_HTML: html_path, self.OUTPUT_TABLE: table, self.OUTPUT_PROBLEMS: problem_table,
                "INVALID_COUNT": sum(len(r.invalid) for r in reports)}
