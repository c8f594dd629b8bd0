"""Accessible route planning on a navigation graph (SPEC §5; thesis §I.1.1, §III.1.1.3).

Both points are snapped to the nearest edge passable for the profile within
``tolerance`` (optionally on a given level); the route is the A* optimum of
the profile's cost (heuristic: straight-line distance, admissible because a
cost is never below the length).  The result says which levels it crosses,
the obstacles it meets (cost penalties) and which obstacles made the shorter
routes impassable (those on the unconstrained shortest route that the
profile cannot take).  One-way edges (escalators, moving walkways: the
graph's ``edge_oneway``) are only travelled in their direction.
"""

from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import LineString, Point
from shapely.ops import substring

from .errors import InputError

START, END = "start", "end"


@dataclass
class Route:
    """A planned route (metric CRS)."""

    geometry: LineString
    length: float
    cost: float
    levels: list  # levels in walking order (consecutive repeats merged)
    edges: list  # edge ids in travel order
    obstacles: dict = field(default_factory=dict)  # obstacle -> edges met (passable, penalised)
    blocked: dict = field(default_factory=dict)  # obstacle -> edges of shorter routes impassable here

    @property
    def level_changes(self):
        return max(len(self.levels) - 1, 0)

    def levels_text(self):
        """The levels in walking order, ``2;1;0`` (not sorted: a route may go down then up)."""
        return ";".join(f"{lv:g}" for lv in self.levels)


def _snap(graph, costs, xy, level, tolerance, what):
    pt = Point(xy)
    cand = np.arange(graph.n_edges)
    if level is not None:
        cand = cand[(graph.edge_level_from == level) | (graph.edge_level_to == level)]
    if not len(cand):
        raise InputError(f"{what}: the graph has no edge on level {level:g}")
    geoms = np.asarray(graph.edge_geometry, dtype=object)[cand]
    dist = shapely.distance(geoms, pt)
    order = np.argsort(dist)
    if dist[order[0]] > tolerance:
        raise InputError(f"{what} point ({xy[0]:.1f}, {xy[1]:.1f}) is {dist[order[0]]:.1f} m from the nearest edge, "
                         f"more than the snapping tolerance {tolerance:g} m")
    for k in order:
        if dist[k] > tolerance:
            break
        j = int(cand[k])
        if np.isfinite(costs[j]):
            return j, float(geoms[k].project(pt))
    raise InputError(f"{what}: every edge within {tolerance:g} m is impassable for this profile")


def _attach(g, graph, costs, j, along, name):
    """Add node ``name`` on edge ``j`` at curvilinear abscissa ``along``, joined to both ends (leaving it
    towards them for the start, arriving from them for the end, in the edge's direction if one-way)."""
    geom = graph.edge_geometry[j]
    length = max(geom.length, 1e-9)
    point = geom.interpolate(along)
    level = graph.edge_level_from[j] if along < geom.length / 2 else graph.edge_level_to[j]
    g.add_node(name, xy=(point.x, point.y), level=float(level))
    a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
    way = int(graph.edge_oneway[j])
    for node, part, frac, forward in ((a, (0.0, along), along / length, False),
                                      (b, (along, geom.length), 1 - along / length, True)):
        u, v = (name, node) if name == START else (node, name)
        if way == 0 or (way > 0) == (forward == (name == START)):
            g.add_edge(u, v, weight=float(costs[j]) * frac, index=j, part=part)


def _search(graph, costs, start, end, tolerance, start_level, end_level):
    """A* between the snapped points on the edges with finite ``costs``: (networkx graph, node path) or
    (graph, None) when they are not joined."""
    import networkx as nx

    s_edge, s_along = _snap(graph, costs, start, start_level, tolerance, "start")
    e_edge, e_along = _snap(graph, costs, end, end_level, tolerance, "end")
    g = nx.DiGraph()
    for i, n in enumerate(graph.node_id):
        g.add_node(int(n), xy=tuple(graph.node_xy[i]), level=float(graph.node_level[i]))
    for j in range(graph.n_edges):
        w = float(costs[j])
        if not np.isfinite(w):
            continue
        a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
        way = int(graph.edge_oneway[j])
        for u, v in [(a, b)] * (way >= 0) + [(b, a)] * (way <= 0):
            if not (g.has_edge(u, v) and g[u][v]["weight"] <= w):
                g.add_edge(u, v, weight=w, index=j)
    _attach(g, graph, costs, s_edge, s_along, START)
    _attach(g, graph, costs, e_edge, e_along, END)
    way = int(graph.edge_oneway[s_edge])
    if s_edge == e_edge and (way == 0 or (way > 0) == (e_along >= s_along)):
        g.add_edge(START, END, weight=float(costs[s_edge]) * abs(e_along - s_along) /
                   max(graph.edge_geometry[s_edge].length, 1e-9), index=s_edge, part=tuple(sorted((s_along, e_along))))

    def h(u, v):
        return float(np.hypot(*(np.subtract(g.nodes[u]["xy"], g.nodes[v]["xy"]))))

    try:
        return g, nx.astar_path(g, START, END, heuristic=h, weight="weight")
    except nx.NetworkXNoPath:
        return g, None


def plan_route(graph, start, end, profile, tolerance=10.0, start_level=None, end_level=None, obstacles=None):
    """The best route for ``profile`` from ``start`` to ``end`` ((x, y) in the graph CRS).

    ``obstacles``: per-edge obstacle tuples (the edge layer's ``obstacles`` field) used to explain the
    route; raises ``InputError`` when a point is too far from the graph or no accessible route exists."""
    if profile not in graph.edge_cost:
        raise InputError(f"the graph has no cost for profile '{profile}'; profiles: {', '.join(graph.edge_cost)}")
    costs = graph.edge_cost[profile]
    obstacles = obstacles if obstacles is not None else [()] * graph.n_edges
    blocked = _blocked(graph, start, end, costs, obstacles, tolerance, start_level, end_level)
    g, nodes = _search(graph, costs, start, end, tolerance, start_level, end_level)
    if nodes is None:
        why = "; the unconstrained route is blocked by " + ", ".join(
            f"{o} ({len(e)} edge{'s' if len(e) > 1 else ''})" for o, e in sorted(blocked.items())) if blocked \
            else " (the graph does not join them at all)"
        raise InputError(f"no route accessible to profile '{profile}' between the two points{why}")
    return _route(graph, g, nodes, obstacles, blocked)


def _route(graph, g, nodes, obstacles, blocked):
    coords, edges, met, cost = [], [], {}, 0.0
    levels = [g.nodes[nodes[0]]["level"]]
    for u, v in zip(nodes[:-1], nodes[1:]):
        if g.nodes[v]["level"] != levels[-1]:
            levels.append(g.nodes[v]["level"])
        data = g[u][v]
        j = data["index"]
        geom = graph.edge_geometry[j]
        piece = substring(geom, *data["part"]) if "part" in data else geom
        c = list(piece.coords)
        if np.hypot(*np.subtract(c[0], g.nodes[u]["xy"])) > np.hypot(*np.subtract(c[-1], g.nodes[u]["xy"])):
            c = c[::-1]
        coords.extend(c if not coords else c[1:])
        cost += data["weight"]
        if not edges or edges[-1] != int(graph.edge_id[j]):
            edges.append(int(graph.edge_id[j]))
            for o in obstacles[j]:
                met.setdefault(o, []).append(int(graph.edge_id[j]))
    line = LineString(coords if len(coords) > 1 else coords * 2)
    return Route(line, line.length, cost, levels, edges, met, blocked)


def _blocked(graph, start, end, costs, obstacles, tolerance, start_level, end_level):
    """Obstacles on the unconstrained shortest route that are impassable with ``costs``."""
    try:
        g, nodes = _search(graph, graph.edge_length, start, end, tolerance, start_level, end_level)
    except InputError:
        return {}
    out = {}
    for u, v in zip(nodes or [], (nodes or [])[1:]):
        j = g[u][v]["index"]
        if not np.isfinite(costs[j]):
            for o in obstacles[j] or ("narrow or unknown",):
                ids = out.setdefault(o, [])
                if int(graph.edge_id[j]) not in ids:
                    ids.append(int(graph.edge_id[j]))
    return out
