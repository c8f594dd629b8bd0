"""Pieces shared by the graph builders: shortest paths inside a scene polygon,
vertical links between levels, and assembling the public :class:`NavGraph`.

Shortest paths in a polygon bend only at its reflex vertices, so a scene's
visibility graph holds those vertices and the terminals (portals, link
points); :meth:`ScenePaths.route` runs ``networkx.astar_path`` on it with the
Euclidean heuristic, after trying the straight segment.
"""

from dataclasses import dataclass, field

import numpy as np
import shapely
import shapely.ops
from shapely.geometry import LineString, Point
from shapely.geometry.polygon import orient

from ..angles import azimuth_deg
from ..errors import InputError
from ..maps.scenes import MapIssue
from ..profiles import NARROW_WIDTH, edge_costs
from .navgraph import NavGraph

INSIDE_TOLERANCE = 0.005  # m: a path may graze a scene outline by this much (tests allow 1 cm)
#: σθ (degrees) and σp (m) of edges: tighter indoors than outdoors, looser in open spaces
SIGMA_HEADING = {True: 10.0, False: 20.0}
SIGMA_POS = {True: 1.0, False: 3.0}
OPEN_SPACE_FACTOR = 1.5
OPEN_SPACES = ("hall", "square", "open_area")


def grow(geometry, tolerance=INSIDE_TOLERANCE):
    """``geometry`` grown by ``tolerance`` (after a 1/5-tolerance simplification: GEOS buffers a drawing with
    thousands of near-duplicate vertices much faster once they are gone)."""
    return geometry.simplify(tolerance / 5).buffer(tolerance)


def _reflex_vertices(polygon):
    """Vertices where the free space turns right (concave corners), from every ring of every part,
    with their previous and next ring vertices: arrays (n, 2), (n, 2), (n, 2)."""
    out = []
    for part in shapely.get_parts(polygon):
        part = orient(part, 1.0)
        for ring in [part.exterior, *part.interiors]:
            c = np.asarray(ring.coords)[:-1, :2]
            if len(c) < 3:
                continue
            prev, nxt = np.roll(c, 1, axis=0), np.roll(c, -1, axis=0)
            cross = (c[:, 0] - prev[:, 0]) * (nxt[:, 1] - c[:, 1]) - (c[:, 1] - prev[:, 1]) * (nxt[:, 0] - c[:, 0])
            keep = cross < -1e-9
            out.append((c[keep], prev[keep], nxt[keep]))
    if not out:
        return np.empty((0, 2)), np.empty((0, 2)), np.empty((0, 2))
    return tuple(np.vstack([o[k] for o in out]) for k in range(3))


def _cross(o, a, b):
    return (a[:, 0] - o[:, 0]) * (b[:, 1] - o[:, 1]) - (a[:, 1] - o[:, 1]) * (b[:, 0] - o[:, 0])


def _tangent(u, w, prev, nxt, eps=1e-9):
    """Whether the line u→w leaves both ring neighbours of u on one side: only such segments can be on a
    shortest path bending at u (reduced visibility graph).  Compared as sines (a point on a wall through u,
    a few nm off it in float, is on it)."""
    def sine(p):
        return _cross(u, w, p) / np.maximum(np.hypot(*(w - u).T) * np.hypot(*(p - u).T), 1e-300)
    return sine(prev) * sine(nxt) >= -eps


class ScenePaths:
    """Shortest routes between terminal points inside one polygon (visibility graph + A*).

    Each polygon part is handled on its own (terminals go to the part they
    touch).  The visibility graph first uses the reflex vertices of the part
    simplified by ``COARSE`` (curved walls drawn with hundreds of vertices);
    when that finds no route it is rebuilt on every reflex vertex.  Segments
    are always checked against the exact polygon grown by ``tolerance``."""

    COARSE = 0.05  # m
    MANY = 4  # hidden partners above which one Dijkstra sweep replaces pairwise A*

    def __init__(self, polygon, terminals, tolerance=INSIDE_TOLERANCE):
        self.tolerance = tolerance
        self.parts = [p for p in shapely.get_parts(polygon) if p.area > 0] or [polygon]
        self.free = [grow(p, tolerance) for p in self.parts]
        for f in self.free:
            shapely.prepare(f)
        self.terminals = [np.asarray(t, dtype=float)[:2] for t in terminals]
        self.part_of, self.entries = [], []
        for t in self.terminals:
            pt = Point(t)
            k = int(np.argmin([f.distance(pt) for f in self.free]))
            self.part_of.append(k)
            # a terminal off the polygon (even by less than the tolerance: the reduced visibility graph would
            # drop its links to reflex vertices) enters it at its nearest boundary point
            self.entries.append(None if self.parts[k].covers(pt) else
                                np.asarray(shapely.ops.nearest_points(self.parts[k], pt)[0].coords[0]))
        self.inner = [t if e is None else e for t, e in zip(self.terminals, self.entries)]
        self._graphs = {}

    def _graph(self, k, fine):
        import networkx as nx

        key = (k, fine)
        if key in self._graphs:
            return self._graphs[key]
        part = self.parts[k]
        simple = part.simplify(self.tolerance * 0.8 if fine else self.COARSE)
        reflex, prev, nxt = _reflex_vertices(simple if not simple.is_empty and simple.is_valid else part)
        members = [i for i, p in enumerate(self.part_of) if p == k]
        n_t = len(members)
        pos = np.vstack([np.asarray([self.inner[i] for i in members]).reshape(-1, 2), reflex.reshape(-1, 2)])
        g = nx.Graph()
        g.add_nodes_from(range(len(pos)))
        if len(pos) >= 2:
            i, j = np.triu_indices(len(pos), 1)
            # terminals see anything; a segment from a reflex vertex must be tangent there
            ok = np.ones(len(i), dtype=bool)
            ri, rj = i >= n_t, j >= n_t
            ok[ri] &= _tangent(pos[i[ri]], pos[j[ri]], prev[i[ri] - n_t], nxt[i[ri] - n_t])
            ok[rj] &= _tangent(pos[j[rj]], pos[i[rj]], prev[j[rj] - n_t], nxt[j[rj] - n_t])
            i, j = i[ok], j[ok]
            d = np.hypot(*(pos[j] - pos[i]).T)
            close = d <= 1e-9
            vis = close.copy()
            far = ~close
            vis[far] = shapely.covers(self.free[k], shapely.linestrings(np.stack([pos[i[far]], pos[j[far]]], axis=1)))
            g.add_weighted_edges_from(zip(i[vis].tolist(), j[vis].tolist(), d[vis].tolist()))
        entry = (g, pos, {t: n for n, t in enumerate(members)})
        self._graphs[key] = entry
        return entry

    def visible(self, a, b):
        return self.part_of[a] == self.part_of[b] and \
            self.free[self.part_of[a]].covers(LineString([self.inner[a], self.inner[b]]))

    def _wrap(self, a, b, core):
        coords = []
        if self.entries[a] is not None:
            coords.append(self.terminals[a])
        coords.extend(core)
        if self.entries[b] is not None:
            coords.append(self.terminals[b])
        return _dedupe(coords)

    def route(self, a, b):
        """Coordinates of the shortest route from terminal ``a`` to terminal ``b`` (None when unreachable)."""
        return self.routes_from(a, [b]).get(b)

    def routes_from(self, a, targets):
        """{target: coordinates} of the shortest routes from terminal ``a`` (unreachable targets left out)."""
        import networkx as nx

        out, hidden = {}, []
        for b in targets:
            if np.hypot(*(self.inner[a] - self.inner[b])) < 1e-9 or self.visible(a, b):
                out[b] = self._wrap(a, b, [self.inner[a], self.inner[b]])
            elif self.part_of[a] == self.part_of[b]:
                hidden.append(b)
        for fine in (False, True):
            if not hidden:
                break
            g, pos, node = self._graph(self.part_of[a], fine)
            src = node[a]
            if len(hidden) > self.MANY:  # one sweep gives every optimal route from a (A* with h = 0)
                _, paths = nx.single_source_dijkstra(g, src, weight="weight")
                found = {b: paths.get(node[b]) for b in hidden}
            else:
                found = {}
                for b in hidden:
                    try:
                        found[b] = nx.astar_path(g, src, node[b], weight="weight",
                                                 heuristic=lambda u, v, pos=pos: float(np.hypot(*(pos[u] - pos[v]))))
                    except nx.NetworkXNoPath:
                        found[b] = None
            for b, nodes in found.items():
                if nodes is not None:
                    out[b] = self._wrap(a, b, [pos[n] for n in nodes])
            hidden = [b for b in hidden if b not in out]
        return out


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
    - single-level stairs/elevator scenes stacked in plan (overlap above
      ``min_overlap`` m² and ``min_fraction`` of the smaller) join the
      nearest level with such a scene (see :func:`_stacked_links`; e.g. one
      floor-plan file per level)."""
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
    if singles:
        links.extend(_stacked_links(scene_set, singles, min_overlap, min_fraction))
    return links


def _stacked_links(scene_set, singles, min_overlap, min_fraction, same_shape=0.6):
    """Links between single-level stairs/elevator scenes stacked in plan on the nearest levels above and
    below.  An elevator shaft is the same footprint on every floor, so it also stacks onto a scene of
    another kind with that footprint (intersection over union ≥ ``same_shape``: a mislabelled shaft)."""
    flat = [s for s in scene_set.scenes if len(s.levels) == 1]
    all_levels = sorted({lv for s in scene_set.scenes for lv in s.levels})
    tree = shapely.STRtree([s.geometry for s in flat])
    found = {}
    for s in singles:
        level = next(iter(s.levels))
        near = {}
        for j in tree.query(s.geometry, predicate="intersects").tolist():
            t = flat[j]
            lt = next(iter(t.levels))
            if lt == level or t is s:
                continue
            inter = s.geometry.intersection(t.geometry)
            if inter.area < min_overlap:
                continue
            if t.kind == s.kind:
                ok = inter.area >= min_fraction * min(s.geometry.area, t.geometry.area)
            else:
                ok = s.kind == "elevator" and inter.area >= same_shape * s.geometry.union(t.geometry).area
            if ok:
                near.setdefault(lt, []).append((t, inter))
        k = all_levels.index(level)
        for side in (min((lv for lv in near if lv > level), default=None),
                     max((lv for lv in near if lv < level), default=None)):
            if side is None:
                continue
            if s.kind == "stairs" and abs(all_levels.index(side) - k) != 1:
                continue  # a flight climbs one storey; an elevator may skip floors it does not serve
            for t, inter in near[side]:
                lo, hi = (s, t) if side > level else (t, s)
                key = (lo.scene_id, hi.scene_id)
                if key not in found:
                    found[key] = VerticalLink(s.kind, lo, hi, next(iter(lo.levels)), next(iter(hi.levels)),
                                              scene_centre(inter))
    return list(found.values())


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

    def add_edge(self, a, b, coords, scene, kind, indoor, level_a, level_b, width=None, obstacles=(),
                 conveying=None):
        """Add an edge (reoriented so that A is the lower node id, or the lower level for vertical edges);
        ``conveying``: the scene's (escalator / moving walkway) that makes it one-way."""
        coords = [np.asarray(c, dtype=float)[:2] for c in coords]
        flip = (level_b < level_a) if level_a != level_b else b < a
        if flip:
            a, b, coords, level_a, level_b = b, a, coords[::-1], level_b, level_a
        coords[0], coords[-1] = self.node_xy[a], self.node_xy[b]
        self.edges.append({"a": a, "b": b, "geometry": LineString(coords), "scene": scene, "kind": kind,
                           "indoor": bool(indoor), "level_from": float(level_a), "level_to": float(level_b),
                           "width": np.nan if width is None else float(width),
                           "obstacles": tuple(sorted(set(obstacles))),
                           "oneway": oneway(conveying, coords[-1] - coords[0], level_b - level_a, scene)})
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
            edge_cost=edge_costs(lengths, widths, obstacles, profiles), graph_type=self.graph_type,
            edge_oneway=np.array([x["oneway"] for x in e], dtype=np.int8))
        return graph, {"width": widths, "obstacles": obstacles}


def oneway(conveying, chord, rise, scene_id=""):
    """+1 / −1 / 0: an edge of chord ``chord`` (A→B) climbing ``rise`` levels that only runs A→B, only B→A or
    both ways, in a scene whose ``conveying`` is ``up`` / ``down`` (escalator) or ``az=<degrees>`` (moving
    walkway, grid azimuth of its motion); edges across the motion (within 30° of square) run both ways."""
    if not conveying:
        return 0
    if conveying in ("up", "down"):
        return 0 if rise == 0 else int(np.sign(rise)) * (1 if conveying == "up" else -1)
    try:
        az = float(conveying.removeprefix("az="))
    except ValueError:
        az = np.nan
    if not conveying.startswith("az=") or not np.isfinite(az):
        raise InputError(f"conveying '{conveying}' is not up, down or az=<degrees>", feature=scene_id,
                         field="conveying")
    length = float(np.hypot(*chord))
    if length == 0:
        return 0
    along = (chord[0] * np.sin(np.radians(az)) + chord[1] * np.cos(np.radians(az))) / length
    return 0 if abs(along) < 0.5 else int(np.sign(along))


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


def add_vertical_edges(asm, scene_set, link, k, paths, node_of, issues):
    """Edges of vertical link ``k``: each portal of the lower level to each of the upper level through the
    link point (multi-level scene), or the portal pair nearest the overlap of two stacked scenes.

    ``paths``: {scene_id: (ScenePaths, {portal index: terminal}, {link index: terminal})}."""
    lower = paths.get(link.lower.scene_id)
    upper = paths.get(link.upper.scene_id)
    if lower is None or upper is None:
        return
    portals = scene_set.portals
    below = portals_on_level(scene_set, lower[1], link.level_lower)
    above = portals_on_level(scene_set, upper[1], link.level_upper)
    if link.upper is not link.lower:  # stacked scenes: the portals nearest the overlap
        below = sorted(below, key=lambda i: portals[i].point.distance(link.point))[:1]
        above = sorted(above, key=lambda i: portals[i].point.distance(link.point))[:1]
    made = 0
    for i in below:
        first = lower[0].route(lower[1][i], lower[2][k])
        for j in above:
            second = upper[0].route(upper[2][k], upper[1][j])
            if first is None or second is None:
                continue
            pa, pb = portals[i], portals[j]
            scene = link.lower
            asm.add_edge(node_of[i], node_of[j], join_routes(first, second), scene.scene_id, link.kind,
                         scene.indoor, pa.level, pb.level, edge_width(scene, (pa, pb)),
                         edge_obstacles(scene, (pa, pb), False), scene.conveying)
            made += 1
    if not made:
        issues.append(MapIssue("vertical_link_unused", f"{link.kind} between levels {link.level_lower:g} and "
                               f"{link.level_upper:g} has no portal on one side", link.lower.scene_id))


def each_scene(scene_set, progress, share=0.9):
    """The scenes of ``scene_set``, reporting progress up to ``share`` every 20 scenes."""
    n_scenes = len(scene_set.scenes)
    for n, scene in enumerate(scene_set.scenes):
        if n % 20 == 0:
            progress(share * n / max(n_scenes, 1), None)
        yield scene


def portals_on_level(scene_set, members, level):
    """The portal indices among ``members`` whose portal is on ``level``."""
    return [i for i in members if abs(scene_set.portals[i].level - level) < 1e-6]


def portal_nodes(asm, scene_set, issues):
    """One node per portal joining a scene; returns {portal index: node id} and {scene id: [portal indices]}."""
    node_of, in_scene = {}, {s.scene_id: [] for s in scene_set.scenes}
    for i, p in enumerate(scene_set.portals):
        if not p.scenes:
            issues.append(MapIssue("portal_without_scene", "portal joins no scene: left out of the graph",
                                   p.portal_id))
            continue
        node_of[i] = asm.add_node((p.point.x, p.point.y), p.level, p.kind, p.portal_id)
        for sid in p.scenes:
            if sid in in_scene:
                in_scene[sid].append(i)
    return node_of, in_scene


def vertical_edges_only(asm, scene_set, node_of, in_scene, issues):
    """Vertical links for builders that do not route inside every scene (mesh, centerline)."""
    links = vertical_links(scene_set)
    need = {}
    for k, link in enumerate(links):
        need.setdefault(link.lower.scene_id, []).append(k)
        if link.upper is not link.lower:
            need.setdefault(link.upper.scene_id, []).append(k)
    index = scene_set.scene_index()
    paths = {}
    for sid, ks in need.items():
        members = in_scene.get(sid, [])
        ks = sorted(set(ks))
        terminals = [scene_set.portals[i].point.coords[0] for i in members] + [links[k].point.coords[0] for k in ks]
        paths[sid] = (ScenePaths(index[sid].geometry, terminals), {i: t for t, i in enumerate(members)},
                      {k: len(members) + t for t, k in enumerate(ks)})
    for k, link in enumerate(links):
        add_vertical_edges(asm, scene_set, link, k, paths, node_of, issues)


def report_levels(graph, issues):
    """Report levels whose graph falls apart into several components."""
    import networkx as nx

    g = graph.to_networkx()
    for level in np.unique(graph.node_level):
        nodes = [int(n) for n, lv in zip(graph.node_id, graph.node_level) if lv == level]
        sub = g.subgraph(nodes)
        parts = [c for c in nx.connected_components(sub) if len(c) > 1]
        if len(parts) > 1:
            sizes = sorted((len(c) for c in parts), reverse=True)
            issues.append(MapIssue("level_split", f"level {level:g}: {len(parts)} connected parts "
                                   f"(sizes {', '.join(map(str, sizes[:8]))}{'…' if len(sizes) > 8 else ''})"))


def finish_graph(asm, profiles, issues, progress):
    """The assembled ``NavGraph`` with its per-profile costs, the level-split report and the last progress:
    (graph, extras, issues), what every builder returns."""
    graph, extras = asm.finish(profiles)
    report_levels(graph, issues)
    progress(1.0, f"{graph.n_nodes} nodes, {graph.n_edges} edges")
    return graph, extras, issues


def start_graph(scene_set, graph_type):
    """(assembly, issues, {portal index: node id}, {scene id: [portal indices]}) of a new graph of
    ``graph_type`` holding one node per portal that joins a scene (:func:`portal_nodes`)."""
    asm = GraphAssembly(scene_set.frame.metric.to_wkt(), graph_type)
    issues = []
    node_of, in_scene = portal_nodes(asm, scene_set, issues)
    return asm, issues, node_of, in_scene


def finish_baseline(asm, scene_set, node_of, in_scene, issues, profiles, progress):
    """:func:`finish_graph` of a baseline graph (mesh, centerline) after the portal graph's vertical edges."""
    progress(0.9, "vertical links")
    vertical_edges_only(asm, scene_set, node_of, in_scene, issues)
    return finish_graph(asm, profiles, issues, progress)
