"""pednav:buildcenterlinegraph – the centerline (skeleton) baseline graph on the same scenes."""

from qgis.core import QgsProcessingParameterNumber

from ...core.errors import InputError
from ...core.graphs.centerline import build_centerline_graph
from ..base import PedNavAlgorithm, progress_callback
from ._maps_io import (
    add_graph_outputs,
    add_profile_params,
    add_scene_inputs,
    profiles_from,
    read_scene_set,
    write_graph_outputs,
)
from .buildportalgraph import GRAPH_HELP


class BuildCenterlineGraph(PedNavAlgorithm):
    SPACING = "SPACING"
    PRUNE = "PRUNE"

    ALG_ID = "buildcenterlinegraph"
    DISPLAY_NAME = "Build centerline graph"
    GROUP = "Graphs"
    GROUP_ID = "graphs"
    TAGS = ("graph", "centerline", "skeleton", "medial axis", "kernel", "baseline")
    HELP = (
        "Builds the classic centerline (skeleton) network on the same scenes as the portal graph, for "
        "comparison (thesis §III.2, §VI.2.2.2): the skeleton of each scene is its approximate medial axis "
        "(Voronoi edges of points spaced SPACING along the outline that lie inside the scene, spurs shorter "
        "than PRUNE removed); junctions and ends are nodes, the chains between them edges. Each portal joins "
        "the nearest skeleton node it reaches; a scene too small for a skeleton joins its portals through its "
        "centre (the kernel). Vertical edges are those of the portal graph.\n\n"
        "Spacing (m, default 0.25) and Prune (m, default 1.0)." + GRAPH_HELP
    )

    def initAlgorithm(self, config=None):
        add_scene_inputs(self)
        add_profile_params(self)
        self.addParameter(QgsProcessingParameterNumber(self.SPACING, self.tr("Outline sample spacing (m)"),
                                                       QgsProcessingParameterNumber.Double, 0.25))
        self.addParameter(QgsProcessingParameterNumber(self.PRUNE, self.tr("Shortest spur kept (m)"),
                                                       QgsProcessingParameterNumber.Double, 1.0))
        add_graph_outputs(self)

    def process(self, parameters, context, feedback):
        spacing = self.parameterAsDouble(parameters, self.SPACING, context)
        prune = self.parameterAsDouble(parameters, self.PRUNE, context)
        if not spacing > 0 or prune < 0:
            raise InputError("SPACING must be > 0 and PRUNE ≥ 0 (metres)", field="SPACING")
        profiles = profiles_from(self, parameters, context)
        scene_set = read_scene_set(self, parameters, context, feedback)
        graph, extras, issues = build_centerline_graph(scene_set, profiles, spacing, prune,
                                                       progress_callback(feedback, 5, 90))
        return write_graph_outputs(self, parameters, context, graph, extras, scene_set.frame, profiles,
                                   scene_set.issues + issues, feedback)
