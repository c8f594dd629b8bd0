"""pednav:planroute – accessible A* route between two points on a navigation graph."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterNumber,
    QgsProcessingParameterPoint,
    QgsWkbTypes,
)

from ...core.errors import InputError
from ...core.feature_sets import Feature, FeatureSet
from ...core.route import plan_route
from ..base import PedNavAlgorithm, qgis_crs, write_features
from ._maps_io import add_graph_inputs, output_crs, profile_parameter, read_graph, reproject

ROUTE_FIELDS = [("profile", str), ("length", float), ("cost", float), ("levels", str), ("level_changes", int),
                ("edges", str), ("obstacles_met", str), ("blocked_by", str)]


def _describe(obstacles):
    return "; ".join(f"{o}: {len(e)} edge(s)" for o, e in sorted(obstacles.items())) or None


class PlanRoute(PedNavAlgorithm):
    START = "START"
    END = "END"
    PROFILE = "PROFILE"
    TOLERANCE = "TOLERANCE"
    START_LEVEL = "START_LEVEL"
    END_LEVEL = "END_LEVEL"
    OUTPUT_ROUTE = "OUTPUT_ROUTE"

    ALG_ID = "planroute"
    DISPLAY_NAME = "Plan accessible route"
    GROUP = "Graphs"
    GROUP_ID = "graphs"
    TAGS = ("route", "a*", "accessibility", "wheelchair", "profile", "shortest path")
    DOES = ("Plans the best route between two points on a PedNav graph for a mobility profile (wheelchair, "
            "rollator, ...), and says what blocks it when there is none.")
    GIVE = (
        "Graph edges / Graph nodes: a graph from Build portal graph, Build centerline graph or Build mesh graph.",
        "Start point / End point: points in any CRS.",
        "Mobility profile: one profile of the graph (default pedestrian).",
        "Snapping tolerance (m, default 10): how far from an edge passable for the profile a point may be.",
        "Start level / End level (optional): snap each point to an edge on that level.",
    )
    GET = (
        "Route: the route line with profile, length (m), cost, levels in walking order (2;1;0), the number of "
        "level changes, the edge ids, the obstacles met (penalised) and blocked_by: the obstacles on the "
        "unconstrained shortest route that this profile cannot pass (what made other routes impassable).",
    )
    NOTES = (
        "A clear error says when no edge is within the tolerance or no accessible route exists, and what "
        "blocks it.",
        "One-way edges (oneway = 1: only from node_a to node_b, -1: only back; escalators and moving walkways) are "
        "only used in their direction.",
    )
    METHOD = (
        "Thesis §I.1.1, §III.1.1.3. Both points snap to the nearest edge passable for the profile within the "
        "tolerance, then A* runs on the profile's cost (the cost_<profile> field; NULL = impassable) with the "
        "straight-line heuristic."
    )

    def initAlgorithm(self, config=None):
        add_graph_inputs(self)
        self.addParameter(QgsProcessingParameterPoint(self.START, self.tr("Start point")))
        self.addParameter(QgsProcessingParameterPoint(self.END, self.tr("End point")))
        profile_parameter(self, self.PROFILE, "Mobility profile", False, "pedestrian")
        self.addParameter(QgsProcessingParameterNumber(self.TOLERANCE, self.tr("Snapping tolerance (m)"),
                                                       QgsProcessingParameterNumber.Double, 10.0, minValue=0.0))
        for name, label in ((self.START_LEVEL, "Start level"), (self.END_LEVEL, "End level")):
            self.addParameter(QgsProcessingParameterNumber(name, self.tr(label), QgsProcessingParameterNumber.Double,
                                                           optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_ROUTE, self.tr("Route")))
        self.addOutput(QgsProcessingOutputNumber("LENGTH", self.tr("Route length (m)")))
        self.addOutput(QgsProcessingOutputString("BLOCKED_BY", self.tr("Obstacles that blocked shorter routes")))

    def _point(self, parameters, name, context, frame):
        pt = self.parameterAsPoint(parameters, name, context, qgis_crs(frame.source.to_wkt()))
        if pt is None:
            raise InputError(f"no {name.lower()} point given", field=name)
        x, y = frame.to_metric(pt.x(), pt.y())
        return float(x), float(y)

    def process(self, parameters, context, feedback):
        graph, frame, obstacles = read_graph(self, parameters, context, feedback)
        profile = self.parameterAsEnumString(parameters, self.PROFILE, context) or "pedestrian"
        levels = [self.parameterAsDouble(parameters, n, context) if parameters.get(n) not in (None, "") else None
                  for n in (self.START_LEVEL, self.END_LEVEL)]
        route = plan_route(graph, self._point(parameters, self.START, context, frame),
                           self._point(parameters, self.END, context, frame), profile,
                           self.parameterAsDouble(parameters, self.TOLERANCE, context), levels[0], levels[1],
                           obstacles)
        target = output_crs(context, frame.source.to_wkt())
        changes = route.level_changes
        rec = Feature(0, route.geometry, {
            "profile": profile, "length": route.length, "cost": route.cost,
            "levels": route.levels_text() or None, "level_changes": changes,
            "edges": ",".join(map(str, route.edges)), "obstacles_met": _describe(route.obstacles),
            "blocked_by": _describe(route.blocked)})
        fs = reproject(FeatureSet("route", frame.metric.to_wkt(), [rec]), frame.metric.to_wkt(), target)
        feedback.pushInfo(f"{profile}: {route.length:.1f} m, levels {rec.attributes['levels']}, "
                          f"{changes} level change(s); blocked: {rec.attributes['blocked_by'] or 'nothing'}")
        dest = write_features(self, parameters, self.OUTPUT_ROUTE, context, fs.features, ROUTE_FIELDS,
                              QgsWkbTypes.LineString, target)
        return {self.OUTPUT_ROUTE: dest, "LENGTH": route.length, "BLOCKED_BY": rec.attributes["blocked_by"] or ""}
