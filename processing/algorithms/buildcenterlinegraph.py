"""pednav:buildcenterlinegraph – the centerline (skeleton) baseline graph on the same scenes."""

from qgis.core import QgsProcessingParameterNumber

from ...core.errors import InputError
from ...core.graphs.centerline import build_centerline_graph
from ..graph_build import GRAPH_INPUTS, GRAPH_OUTPUTS, GraphBuildAlgorithm


class BuildCenterlineGraph(GraphBuildAlgorithm):
    SPACING = "SPACING"
    PRUNE = "PRUNE"

    ALG_ID = "buildcenterlinegraph"
    DISPLAY_NAME = "Build centerline graph"
    TAGS = ("graph", "centerline", "skeleton", "medial axis", "kernel", "baseline")
    DOES = ("Builds the classic centerline (skeleton) network on the same scenes as the portal graph, to compare "
            "the two graphs in a replay.")
    GIVE = GRAPH_INPUTS + (
        "Outline sample spacing (m, default 0.25): the finer, the closer the skeleton to the medial axis (and "
        "the slower).",
        "Shortest spur kept (m, default 1.0): shorter dead-end branches of the skeleton are removed.",
    )
    GET = GRAPH_OUTPUTS
    NOTES = ("A scene too small for a skeleton joins its portals through its centre. Vertical edges (stairs, "
             "elevators) are those of the portal graph.",)
    METHOD = (
        "Thesis §III.2, §VI.2.2.2. The skeleton of each scene is its approximate medial axis: the Voronoi edges of "
        "points spaced SPACING along the outline that lie inside the scene, spurs shorter than PRUNE removed; "
        "junctions and ends are nodes, the chains between them edges. Each portal joins the nearest skeleton node "
        "it reaches; a scene without a skeleton joins its portals through its centre (the kernel)."
    )

    def add_graph_params(self):
        self.addParameter(QgsProcessingParameterNumber(self.SPACING, self.tr("Outline sample spacing (m)"),
                                                       QgsProcessingParameterNumber.Double, 0.25))
        self.addParameter(QgsProcessingParameterNumber(self.PRUNE, self.tr("Shortest spur kept (m)"),
                                                       QgsProcessingParameterNumber.Double, 1.0))

    def graph_options(self, parameters, context):
        spacing = self.parameterAsDouble(parameters, self.SPACING, context)
        prune = self.parameterAsDouble(parameters, self.PRUNE, context)
        if not spacing > 0 or prune < 0:
            raise InputError("SPACING must be > 0 and PRUNE ≥ 0 (metres)", field="SPACING")
        return {"spacing": spacing, "prune": prune}

    def build(self, scene_set, profiles, progress, spacing, prune):
        return build_centerline_graph(scene_set, profiles, spacing, prune, progress)
