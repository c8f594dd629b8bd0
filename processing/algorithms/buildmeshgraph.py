"""pednav:buildmeshgraph – the regular mesh (square or hexagonal grid) baseline graph on the same scenes."""

from qgis.core import QgsProcessingParameterEnum, QgsProcessingParameterNumber

from ...core.graphs.mesh import SHAPES, build_mesh_graph
from ..graph_build import GRAPH_HELP, GraphBuildAlgorithm


class BuildMeshGraph(GraphBuildAlgorithm):
    CELL_SIZE = "CELL_SIZE"
    SHAPE = "SHAPE"

    ALG_ID = "buildmeshgraph"
    DISPLAY_NAME = "Build mesh graph"
    TAGS = ("graph", "mesh", "grid", "hexagonal", "square", "baseline")
    HELP = (
        "Builds a regular mesh network on the same scenes as the portal graph, for comparison (thesis "
        "§III.2.2, Figure 29; §VI.2.2.2): cell centres of a square or hexagonal grid of CELL_SIZE inside each "
        "scene are nodes, joined to their 8 (square) or 6 (hexagonal) neighbours when the segment stays in "
        "the scene; each portal joins the cell centres it sees within 1.5 cells in each of its scenes; scenes "
        "too small for a cell join their portals directly. Vertical edges are those of the portal graph.\n\n"
        "Cell size (m, default 1.0); Shape: square or hex." + GRAPH_HELP
    )

    def add_graph_params(self):
        self.addParameter(QgsProcessingParameterNumber(self.CELL_SIZE, self.tr("Cell size (m)"),
                                                       QgsProcessingParameterNumber.Double, 1.0, minValue=0.05))
        self.addParameter(QgsProcessingParameterEnum(self.SHAPE, self.tr("Cell shape"), list(SHAPES),
                                                     defaultValue=0))

    def graph_options(self, parameters, context):
        return {"cell": self.parameterAsDouble(parameters, self.CELL_SIZE, context),
                "shape": SHAPES[self.parameterAsEnum(parameters, self.SHAPE, context)]}

    def build(self, scene_set, profiles, progress, cell, shape):
        return build_mesh_graph(scene_set, profiles, cell, shape, progress)
