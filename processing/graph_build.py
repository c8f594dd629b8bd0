"""The template of the ``build*graph`` algorithms (one per graph type in ``processing/algorithms/``): scene
inputs, profile parameters, the type's own parameters, the core builder, the graph outputs."""

from .algorithms._maps_io import (
    add_graph_outputs,
    add_profile_params,
    add_scene_inputs,
    profiles_from,
    read_scene_set,
    write_graph_outputs,
)
from .base import PedNavAlgorithm, progress_callback

#: The inputs and outputs every graph builder shares (its help lists them around its own parameters).
GRAPH_INPUTS = (
    "Scenes and portals: the outputs of Import OSM, Import CAD plan or Import floor plan "
    "(merge several levels first).",
    "Mobility profiles: comma-separated names from the profile table (default: all of resources/profiles.csv: "
    "pedestrian, wheelchair, rollator, crutches, white_cane, accompanied, stroller). Profile table: your own CSV "
    "with the same columns (profile, label, min_width, penalty_1, penalty_2, then one column per obstacle kind "
    "with its impact 0-3).",
)
GRAPH_OUTPUTS = (
    "Graph nodes: node_id, kind, level, ref.",
    "Graph edges: id, node_a, node_b (oriented A→B), length, azimuth (degrees from grid north, A→B), scene_id, "
    "kind, indoor, level_from, level_to, sigma_heading (deg), sigma_pos (m), graph_type, oneway (+1 only A→B, "
    "-1 only B→A, 0 both: escalators and moving walkways, from the scenes' conveying field), cost_<profile> "
    "(NULL = impassable), width, obstacles.",
    "Both in the project CRS. Save them to a GeoPackage: PedNav's core loads the edge layer without QGIS "
    "(NavGraph.from_edge_features); Replay a walk with the particle filter and Plan accessible route take it.",
)


class GraphBuildAlgorithm(PedNavAlgorithm):
    """A graph builder: a subclass adds its parameters (:meth:`add_graph_params`), reads and checks them
    (:meth:`graph_options`, before any layer is read) and calls its core builder (:meth:`build`)."""

    GROUP = "Graphs"
    GROUP_ID = "graphs"

    def initAlgorithm(self, config=None):
        add_scene_inputs(self)
        add_profile_params(self)
        self.add_graph_params()
        add_graph_outputs(self)

    def add_graph_params(self):
        """The graph type's own parameters (none by default)."""

    def graph_options(self, parameters, context):
        """The keyword arguments of :meth:`build` read from the type's own parameters (checked)."""
        return {}

    def build(self, scene_set, profiles, progress, **options):
        """(graph, extras, issues) of the core builder."""
        raise NotImplementedError

    def process(self, parameters, context, feedback):
        options = self.graph_options(parameters, context)
        profiles = profiles_from(self, parameters, context)
        scene_set = read_scene_set(self, parameters, context, feedback)
        graph, extras, issues = self.build(scene_set, profiles, progress_callback(feedback, 5, 90), **options)
        return write_graph_outputs(self, parameters, context, graph, extras, scene_set.frame, profiles,
                                   scene_set.issues + issues, feedback)
