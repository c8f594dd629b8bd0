"""Pieces shared by the graph builders: shortest paths inside a scene polygon,
vertical links between levels, and assembling the public :class:`NavGraph`.

Shortest paths in a polygon bend only at its reflex vertices, so a scene's
visibility graph holds those vertices and the terminals (portals, link
points); :meth:`ScenePaths.route` runs ``networkx.astar_path`` on it with the
Euclidean heuristic, after trying the straight segment.
"""

from dataclasses import dataclass, field

import networkx as nx
import numpy as np
import shapely
import shapely.ops
from shapely.geometry import LineString, Point
from shapely.geometry.polygon import orient

from ..angles import azimuth_deg
from ..navgraph import NavGraph
from ..profiles import NARROW_WIDTH, edge_costs

INSIDE_TOLERANCE = 0.005  # m: a path may graze a scene outline by this much (tests allow 1 cm)
#: σθ (degrees) and σp (m) of edges: tighter indoors than outdoors, looser in open spaces
SIGMA_HEADING = {True: 10.0, False: 20.0}
SIGMA_POS = {True: 1.0, False: 3.0}
OPEN_SPACE_FACTOR = 1.5
OPEN_SPACES = ("hall", "square", "open_area")


def _reflex_vertices(polygon):
    """Vertices where the free space turns right (concave corners), from every ring of every part."""
    out = []
    for part in shapely.get_parts(polygon):
        part = orient(part, 1.0)
        for ring in [part.exterior, *part.interiors]:
            c = np.asarray(ring.coords)[:-1, :2]
            if len(c) < 3:
                continue
            prev, nxt = np.roll(c, 1, axis=0), np.roll(c, -1, axis=0)
            cross = (c[:, 0] - prev[:, 0]) * (nxt[:, 1] - c[:, 1]) - (c[:, 1] - prev[:, 1]) * (nxt[:, 0] - c[:, 0])
            out.append(c[cross < -1e-9])
    return np.vstack(out) if out else np.empty((0, 2))


class ScenePaths:
    """Shortest routes between terminal points inside one polygon (visibility graph + A*)."""

    def __init__(self, polygon, terminals, tolerance=INSIDE_TOLERANCE):
        simple = polygon.simplify(tolerance * 0.8)  # keeps original vertices; drops only < 4 mm notches
        self.polygon = simple if not simple.is_empty and simple.is_valid else polygon
        self.free = polygon.buffer(tolerance)
        shapely.prepare(self.free)
        self.tolerance = tolerance
        pts = [np.asarray(t, dtype=float)[:2] for t in terminals]
        # terminals off the polygon enter it at their nearest boundary point
        self.entries = []
        for p in pts:
            pt = Point(p)
            if self.free.covers(pt):
                self.entries.append(None)
            else:
                near = shapely.ops.nearest_points(self.polygon, pt)[0]
                self.entries.append(np.asarray(near.coords[0]))
        inner = [p if e is None else e for p, e in zip(pts, self.entries)]
        self.terminals = pts
        reflex = _reflex_vertices(self.polygon)
        self.pos = np.vstack([np.asarray(inner).reshape(-1, 2), reflex]) if len(reflex) else np.asarray(
            inner).reshape(-1, 2)
        self.n_terminals = len(pts)
        self.graph = None

    def _build(self):
        n = len(self.pos)
        g = nx.Graph()
        g.add_nodes_from(range(n))
        if n >= 2:
            i, j = np.triu_indices(n, 1)
            d = np.hypot(*(self.pos[j] - self.pos[i]).T)
            keep = d > 1e-9
            i, j, d = i[keep], j[keep], d[keep]
            segs = shapely.linestrings(np.stack([self.pos[i], self.pos[j]], axis=1))
            vis = shapely.covers(self.free, segs)
            g.add_weighted_edges_from(zip(i[vis].tolist(), j[vis].tolist(), d[vis].tolist()))
            same = np.flatnonzero(~keep)
            g.add_weighted_edges_from((int(a), int(b), 0.0) for a, b in zip(np.triu_indices(n, 1)[0][same],
                                                                            np.triu_indices(n, 1)[1][same]))
        self.graph = g

    def visible(self, a, b):
        return self.free.covers(LineString([self.pos[a], self.pos[b]]))

    def route(self, a, b):
        """Coordinates of the shortest route from terminal ``a`` to terminal ``b`` (None when unreachable)."""
        if np.hypot(*(self.pos[a] - self.pos[b])) < 1e-9 or (self.graph is None and self.visible(a, b)):
            core = [self.pos[a], self.pos[b]]
        else:
            if self.graph is None:
                self._build()
            pos = self.pos
            try:
                nodes = nx.astar_path(self.graph, a, b, heuristic=lambda u, v: float(np.hypot(*(pos[u] - pos[v]))),
                                      weight="weight")
            except nx.NetworkXNoPath:
                return None
            core = [pos[k] for k in nodes]
        coords = []
        if self.entries[a] is not None:
            coords.append(self.terminals[a])
        coords.extend(core)
        if self.entries[b] is not None:
            coords.append(self.terminals[b])
        return _dedupe(coords)


def _dedupe(coords):
    out = [np.asarray(coords[0], dtype=float)]
    for c in coords[1:]:
        c = np.asarray(c, dtype=float)
        if np.hypot(*(c - out[-1])) > 1e-9:
            out.append(c)
    if len(out) == 1:
        out.append(out[0].copy())
    return out


def join_routes(first, second):
    """Concatenate two coordinate lists that meet at a point."""
    return _dedupe(list(first) + list(second)[1:])


def scene_centre(geometry):
    """A point inside the scene: its centroid when inside, else a representative point."""
    c = geometry.centroid
    return c if geometry.covers(c) else geometry.representative_point()


@dataclass
class VerticalLink:
    """Stairs or elevator joining levels: inside one multi-level scene, or between two stacked scenes."""

    kind: str
    lower: object  # Scene
    upper: object  # Scene (the same object for a multi-level scene)
    level_lower: float
    level_upper: float
    point: Point  # where the link passes (shaft centre / overlap)


def vertical_links(scene_set, min_overlap=1.0, min_fraction=0.2):
    """The vertical links of a scene set.

    - a stairs/elevator scene spanning several levels joins each pair of
      consecutive levels where it has portals, through its centre;
    - single-level stairs/elevator scenes of the same kind that overlap in
      plan (more than ``min_overlap`` m² and ``min_fraction`` of the smaller)
      join the next level up where such a scene exists (e.g. one floor-plan
      file per level)."""
    links = []
    levels_with_portals = {}
    for p in scene_set.portals:
        for sid in p.scenes:
            levels_with_portals.setdefault(sid, set()).add(p.level)
    singles = []
    for s in scene_set.scenes:
        if not s.is_vertical:
            continue
        lv = sorted(levels_with_portals.get(s.scene_id, ()))
        if len(s.levels) > 1 or (len(lv) > 1 and s.on_level(lv[0]) and s.on_level(lv[-1])):
            centre = scene_centre(s.geometry)
            links.extend(VerticalLink(s.kind, s, s, lo, hi, centre) for lo, hi in zip(lv[:-1], lv[1:]))
        elif len(s.levels) == 1:
            singles.append(s)
    if len(singles) >= 2:
        tree = shapely.STRtree([s.geometry for s in singles])
        for s in singles:
            level = next(iter(s.levels))
            above = {}
            for j in tree.query(s.geometry, predicate="intersects").tolist():
                t = singles[j]
                lt = next(iter(t.levels))
                if t.kind != s.kind or lt <= level:
                    continue
                inter = s.geometry.intersection(t.geometry)
                if inter.area >= min_overlap and inter.area >= min_fraction * min(s.geometry.area, t.geometry.area):
                    above.setdefault(lt, []).append((inter.area, j, inter))
            if above:
                next_level = min(above)
                for _, j, inter in sorted(above[next_level], key=lambda r: -r[0]):
                    links.append(VerticalLink(s.kind, s, singles[j], level, next_level, scene_centre(inter)))
    return links


@dataclass
class GraphAssembly:
    """Nodes and edges gathered by a builder, turned into a :class:`NavGraph` by :meth:`finish`."""

    crs: object
    graph_type: str
    node_xy: list = field(default_factory=list)
    node_level: list = field(default_factory=list)
    node_kind: list = field(default_factory=list)
    node_ref: list = field(default_factory=list)
    edges: list = field(default_factory=list)  # dicts

    def add_node(self, xy, level, kind, ref):
        self.node_xy.append(np.asarray(xy, dtype=float)[:2])
        self.node_level.append(float(level))
        self.node_kind.append(kind)
        self.node_ref.append(ref)
        return len(self.node_xy) - 1

    def add_edge(self, a, b, coords, scene, kind, indoor, level_a, level_b, width=None, obstacles=()):
        """Add an edge (reoriented so that A is the lower node id, or the lower level for vertical edges)."""
        coords = [np.asarray(c, dtype=float)[:2] for c in coords]
        flip = (level_b < level_a) if level_a != level_b else b < a
        if flip:
            a, b, coords, level_a, level_b = b, a, coords[::-1], level_b, level_a
        coords[0], coords[-1] = self.node_xy[a], self.node_xy[b]
        self.edges.append({"a": a, "b": b, "geometry": LineString(coords), "scene": scene, "kind": kind,
                           "indoor": bool(indoor), "level_from": float(level_a), "level_to": float(level_b),
                           "width": np.nan if width is None else float(width),
                           "obstacles": tuple(sorted(set(obstacles)))})
        return len(self.edges) - 1

    def finish(self, profiles):
        """The NavGraph, and per-edge extras (``width``, ``obstacles``) for the edge layer."""
        e = self.edges
        geoms = [x["geometry"] for x in e]
        starts = np.array([g.coords[0] for g in geoms]).reshape(-1, 2)
        ends = np.array([g.coords[-1] for g in geoms]).reshape(-1, 2)
        indoor = np.array([x["indoor"] for x in e], dtype=bool)
        kinds = np.array([x["kind"] for x in e], dtype=object)
        spread = np.where(np.isin(kinds, OPEN_SPACES), OPEN_SPACE_FACTOR, 1.0)
        lengths = np.array([g.length for g in geoms])
        widths = np.array([x["width"] for x in e], dtype=float)
        obstacles = [x["obstacles"] for x in e]
        graph = NavGraph(
            crs=self.crs, node_id=np.arange(len(self.node_xy), dtype=np.int64),
            node_xy=np.array(self.node_xy, dtype=float).reshape(-1, 2),
            node_level=np.array(self.node_level, dtype=float), node_kind=np.array(self.node_kind, dtype=object),
            node_ref=np.array(self.node_ref, dtype=object), edge_id=np.arange(len(e), dtype=np.int64),
            edge_a=np.array([x["a"] for x in e], dtype=np.int64), edge_b=np.array([x["b"] for x in e], dtype=np.int64),
            edge_geometry=geoms, edge_length=lengths,
            edge_azimuth=azimuth_deg(ends[:, 0] - starts[:, 0], ends[:, 1] - starts[:, 1]) if len(e) else np.empty(0),
            edge_scene=np.array([x["scene"] for x in e], dtype=object), edge_kind=kinds, edge_indoor=indoor,
            edge_level_from=np.array([x["level_from"] for x in e], dtype=float),
            edge_level_to=np.array([x["level_to"] for x in e], dtype=float),
            edge_sigma_heading=np.array([SIGMA_HEADING[bool(i)] for i in indoor]) * spread,
            edge_sigma_pos=np.array([SIGMA_POS[bool(i)] for i in indoor]) * spread,
            edge_cost=edge_costs(lengths, widths, obstacles, profiles), graph_type=self.graph_type)
        return graph, {"width": widths, "obstacles": obstacles}


def edge_obstacles(scene, portals, same_level):
    """Obstacles of an edge: its scene's (stairs only when it changes level inside a multi-level stairs
    scene), its end portals', and ``narrow`` for passages under 1.20 m."""
    obs = set(scene.obstacles)
    if scene.kind == "stairs" and len(scene.levels) > 1 and same_level:
        obs.discard("stairs")
    if scene.kind == "stairs" and not same_level:
        obs.add("stairs")
    for p in portals:
        obs |= set(p.obstacles)
    if scene.width is not None and scene.width < NARROW_WIDTH:
        obs.add("narrow")
    return obs


def edge_width(scene, portals):
    widths = [w for w in [scene.width, *(p.width for p in portals if p.kind in ("door", "building_entrance",
                                                                                 "elevator_door"))] if w]
    return min(widths) if widths else None


def graph_layers(graph, extras, crs_out=None, frame=None):
    """Node and edge FeatureSets of a graph (in the frame's source CRS when ``frame`` is given), the edge
    records carrying ``width`` (NULL unknown) and ``obstacles`` besides the NavGraph schema."""
    nodes = graph.node_features()
    edges = graph.edge_features()
    for f, w, obs in zip(edges.features, extras["width"], extras["obstacles"]):
        f.attributes["width"] = float(w) if np.isfinite(w) else None
        f.attributes["obstacles"] = ";".join(obs) or None
    if frame is not None:
        for fs in (nodes, edges):
            fs.crs = frame.source.to_wkt() if crs_out is None else crs_out
            for f in fs.features:
                f.geometry = frame.geometry_to_source(f.geometry)
    return nodes, edges
