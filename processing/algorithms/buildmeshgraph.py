"""pednav:buildmeshgraph – the regular mesh (square or hexagonal grid) baseline graph on the same scenes."""

from qgis.core import QgsProcessingParameterEnum, QgsProcessingParameterNumber

from ...core.graphs.mesh import SHAPES, build_mesh_graph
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


class BuildMeshGraph(PedNavAlgorithm):
    CELL_SIZE = "CELL_SIZE"
    SHAPE = "SHAPE"

    ALG_ID = "buildmeshgraph"
    DISPLAY_NAME = "Build mesh graph"
    GROUP = "Graphs"
    GROUP_ID = "graphs"
    TAGS = ("graph", "mesh", "grid", "hexagonal", "square", "baseline")
    HELP = (
        "Builds a regular mesh network on the same scenes as the portal graph, for comparison (thesis "
        "§III.2.2, Figure 29; §VI.2.2.2): cell centres of a square or hexagonal grid of CELL_SIZE inside each "
        "scene are nodes, joined to their 8 (square) or 6 (hexagonal) neighbours when the segment stays in "
        "the scene; each portal joins the cell centres it sees within 1.5 cells in each of its scenes; scenes "
        "too small for a cell join their portals directly. Vertical edges are those of the portal graph.\n\n"
        "Cell size (m, default 1.0); Shape: square or hex." + GRAPH_HELP
    )

    def initAlgorithm(self, config=None):
        add_scene_inputs(self)
        add_profile_params(self)
        self.addParameter(QgsProcessingParameterNumber(self.CELL_SIZE, self.tr("Cell size (m)"),
                                                       QgsProcessingParameterNumber.Double, 1.0, minValue=0.05))
        self.addParameter(QgsProcessingParameterEnum(self.SHAPE, self.tr("Cell shape"), list(SHAPES),
                                                     defaultValue=0))
        add_graph_outputs(self)

    def process(self, parameters, context, feedback):
        cell = self.parameterAsDouble(parameters, self.CELL_SIZE, context)
        shape = SHAPES[self.parameterAsEnum(parameters, self.SHAPE, context)]
        profiles = profiles_from(self, parameters, context)
        scene_set = read_scene_set(self, parameters, context, feedback)
        graph, extras, issues = build_mesh_graph(scene_set, profiles, cell, shape, progress_callback(feedback, 5, 90))
        return write_graph_outputs(self, parameters, context, graph, extras, scene_set.frame, profiles,
                                   scene_set.issues + issues, feedback)
