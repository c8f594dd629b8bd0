"""pednav:buildportalgraph – the portal-based navigation graph (A* routes between the portals of a scene)."""

from ...core.graphs.portal import build_portal_graph
from ..graph_build import GRAPH_HELP, GraphBuildAlgorithm


class BuildPortalGraph(GraphBuildAlgorithm):
    ALG_ID = "buildportalgraph"
    DISPLAY_NAME = "Build portal graph"
    TAGS = ("graph", "portal", "a*", "navigation", "visibility")
    HELP = (
        "Builds the portal-based navigation graph of the thesis (§III.3.3): its nodes are the portals; inside "
        "every scene every pair of its portals on a level is joined by the shortest route inside the scene "
        "(the straight segment when they see each other, else A* with the Euclidean heuristic on the "
        "visibility graph of the polygon's reflex vertices, so the edge bends around obstacles and keeps "
        "that polyline). Stairs and elevators join consecutive levels with vertical edges: a stairs/elevator "
        "scene spanning several levels links its portals of each pair of levels through its centre; "
        "single-level stairs/elevator scenes stacked in plan link to the nearest level above/below.\n\n"
        "Scenes and Portals: the outputs of importosm, importcad or importplan (merge several levels first)."
        + GRAPH_HELP
    )

    def build(self, scene_set, profiles, progress):
        return build_portal_graph(scene_set, profiles, progress)
