"""pednav:checkgraph – map QA report: what the scenes, portals and graph of a map leave to fix."""

from pathlib import Path

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFileDestination,
    QgsWkbTypes,
)

from ...core.feature_sets import Feature, FeatureSet
from ...core.graphs.qa import map_problems, render_problems_html
from ..base import PedNavAlgorithm, write_features
from ._maps_io import (
    add_graph_inputs,
    add_scene_inputs,
    output_crs,
    read_graph,
    read_scene_set,
    report_issues,
    reproject,
)

PROBLEM_FIELDS = [("fid", int), ("level", float), ("kind", str), ("ref", str), ("reason", str)]


class CheckGraph(PedNavAlgorithm):
    OUTPUT_PROBLEMS = "OUTPUT_PROBLEMS"
    OUTPUT_HTML = "OUTPUT_HTML"

    ALG_ID = "checkgraph"
    DISPLAY_NAME = "Check map and graph (QA report)"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("qa", "check", "quality", "cartographer", "components", "flight", "lift", "portal")
    DOES = ("A QA report for cartographers on an imported map and the graph built from it: one point per "
            "problem, to zoom to and fix. Nothing is modified.")
    GIVE = (
        "Scenes / Portals: layers from Import OSM, Import CAD plan or Import floor plan.",
        "Graph edges / Graph nodes: the graph built from them.",
    )
    GET = (
        "Map problems: one point per problem with fid, level, kind, ref (the portal / scene / node / edge id) and "
        "reason.",
        "QA report: an HTML summary (counts per level and kind, then every problem).",
    )
    NOTES = (
        "kind part: a connected part of a level's horizontal graph other than its largest (its size and the "
        "largest's).",
        "kind unreachable_scene: a scene with no portal and no edge.",
        "kind portal_onto_nothing: a portal opening only onto stairs / a shaft, or onto nothing.",
        "kind flight_end: a two-level flight without one end portal on each level.",
        "kind lift_level: a level of a shaft's range with no door.",
        "kind inferred_opening: a room opening the OSM importer inferred (no door mapped).",
    )

    def initAlgorithm(self, config=None):
        add_scene_inputs(self)
        add_graph_inputs(self)
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_PROBLEMS, self.tr("Map problems")))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT_HTML, self.tr("QA report"), self.tr("HTML files (*.html)")))
        self.addOutput(QgsProcessingOutputNumber("PROBLEM_COUNT", self.tr("Problems")))

    def process(self, parameters, context, feedback):
        scene_set = read_scene_set(self, parameters, context, feedback)
        report_issues(feedback, scene_set.issues)  # e.g. repaired_polygon: a scene used as repaired
        graph, frame, _ = read_graph(self, parameters, context, feedback, frame=scene_set.frame)
        problems = map_problems(scene_set, graph)
        kinds = {}
        for p in problems:
            kinds[p.kind] = kinds.get(p.kind, 0) + 1
        feedback.pushInfo(f"{len(problems)} problem(s): "
                          + (", ".join(f"{n} × {k}" for k, n in sorted(kinds.items())) or "none"))
        target = output_crs(context, frame.source.to_wkt())
        fs = reproject(FeatureSet("problems", frame.metric.to_wkt(), [
            Feature(i, p.point, {"fid": i, "level": p.level, "kind": p.kind, "ref": p.ref, "reason": p.reason})
            for i, p in enumerate(problems)]), frame.metric.to_wkt(), target)
        dest = write_features(self, parameters, self.OUTPUT_PROBLEMS, context, fs.features, PROBLEM_FIELDS,
                              QgsWkbTypes.Point, target)
        html_path = self.parameterAsFileOutput(parameters, self.OUTPUT_HTML, context)
        Path(html_path).write_text(render_problems_html(problems), encoding="utf-8")
        return {self.OUTPUT_PROBLEMS: dest, self.OUTPUT_HTML: html_path, "PROBLEM_COUNT": len(problems)}
