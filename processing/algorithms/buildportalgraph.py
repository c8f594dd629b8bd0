"""pednav:buildportalgraph – the portal-based navigation graph (A* routes between the portals of a scene)."""

from ...core.graphs.portal import build_portal_graph
from ..graph_build import GRAPH_INPUTS, GRAPH_OUTPUTS, GraphBuildAlgorithm


class BuildPortalGraph(GraphBuildAlgorithm):
    ALG_ID = "buildportalgraph"
    DISPLAY_NAME = "Build portal graph"
    TAGS = ("graph", "portal", "a*", "navigation", "visibility")
    DOES = ("Builds PedNav's navigation graph from imported scenes and portals: the graph Replay a walk and Plan "
            "accessible route work on.")
    GIVE = GRAPH_INPUTS
    GET = GRAPH_OUTPUTS
    NOTES = ("The graph's nodes are the portals (doors, openings, stairs ends); an edge inside a scene bends around "
             "its obstacles. Stairs and elevators join consecutive levels.",)
    METHOD = (
        "Thesis §III.3.3 (portal-based graph). Inside every scene every pair of its portals on a level is joined by "
        "the shortest route inside the scene: the straight segment when they see each other, else A* with the "
        "Euclidean heuristic on the visibility graph of the polygon's reflex vertices (the edge keeps that "
        "polyline). A stairs/elevator scene spanning several levels links its portals of each pair of levels "
        "through its centre; single-level stairs/elevator scenes stacked in plan link to the nearest level "
        "above/below."
    )

    def build(self, scene_set, profiles, progress):
        return build_portal_graph(scene_set, profiles, progress)
