"""pednav:buildmeshgraph – the regular mesh (square or hexagonal grid) baseline graph on the same scenes."""

from qgis.core import QgsProcessingParameterEnum, QgsProcessingParameterNumber

from ...core.graphs.mesh import SHAPES, build_mesh_graph
from ..graph_build import GRAPH_INPUTS, GRAPH_OUTPUTS, GraphBuildAlgorithm


class BuildMeshGraph(GraphBuildAlgorithm):
    CELL_SIZE = "CELL_SIZE"
    SHAPE = "SHAPE"

    ALG_ID = "buildmeshgraph"
    DISPLAY_NAME = "Build mesh graph"
    TAGS = ("graph", "mesh", "grid", "hexagonal", "square", "baseline")
    DOES = ("Builds a regular mesh network (square or hexagonal cells) on the same scenes as the portal graph, to "
            "compare the two graphs in a replay.")
    GIVE = GRAPH_INPUTS + (
        "Cell size (m, default 1.0).",
        "Cell shape: square (8 neighbours) or hex (6 neighbours).",
    )
    GET = GRAPH_OUTPUTS
    NOTES = ("Scenes too small for a cell join their portals directly. Vertical edges (stairs, elevators) are "
             "those of the portal graph.",)
    METHOD = (
        "Thesis §III.2.2, Figure 29; §VI.2.2.2. The cell centres of a grid of CELL_SIZE inside each scene are "
        "nodes, joined to their 8 (square) or 6 (hexagonal) neighbours when the segment stays in the scene; each "
        "portal joins the cell centres it sees within 1.5 cells in each of its scenes."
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
