"""Checks of a built graph against its scenes: the figures the tests and the bench report.

- every edge lies inside walkable space (its scene, or for vertical edges the
  union of the scenes of its levels) within ``tolerance``;
- no edge crosses a wall (optional wall polygons per level);
- every portal belongs to at least one scene;
- every door of a room is reachable from every other door of that room;
- connected components per level (ignoring isolated nodes).
"""

from dataclasses import dataclass, field

import numpy as np
import shapely

from .common import grow


@dataclass
class GraphCheck:
    """Findings of :func:`check_graph` (empty lists = all good)."""

    edges_outside: list = field(default_factory=list)  # edge ids
    edges_crossing_walls: list = field(default_factory=list)
    portals_without_scene: list = field(default_factory=list)
    rooms_with_unreachable_doors: list = field(default_factory=list)
    components_per_level: dict = field(default_factory=dict)  # level -> part sizes (non-interior nodes)
    vertical_levels: set = field(default_factory=set)  # (level_from, level_to) pairs joined by vertical edges


def check_graph(graph, scene_set, walls=None, tolerance=0.01, profile=None):
    """Check ``graph`` (metric, as built from ``scene_set``); ``walls``: optional {level: polygon}."""
    import networkx as nx

    out = GraphCheck()
    scenes = scene_set.scene_index()
    grown = {sid: grow(s.geometry, tolerance) for sid, s in scenes.items()}
    by_level = {}
    for s in scene_set.scenes:
        for lv in s.levels:
            by_level.setdefault(lv, []).append(s.geometry)
    level_union = {lv: grow(shapely.union_all(g), tolerance) for lv, g in by_level.items()}
    inner_walls = {lv: w.buffer(-tolerance) for lv, w in (walls or {}).items()}
    for w in inner_walls.values():
        shapely.prepare(w)
    for j, geom in enumerate(graph.edge_geometry):
        sid = graph.edge_scene[j]
        lf, lt = graph.edge_level_from[j], graph.edge_level_to[j]
        inside = sid in grown and grown[sid].covers(geom)
        if not inside and lf != lt:
            both = [level_union[lv] for lv in (lf, lt) if lv in level_union]
            inside = bool(both) and shapely.union_all(both).covers(geom)
        if not inside:
            out.edges_outside.append(int(graph.edge_id[j]))
        if inner_walls:
            # a vertical edge runs on both levels: only walls standing on both block it
            blocking = [inner_walls.get(lv) for lv in {lf, lt}]
            if all(w is not None for w in blocking) and all(geom.intersects(w) for w in blocking) and \
                    (lf == lt or geom.intersects(shapely.intersection_all(blocking))):
                out.edges_crossing_walls.append(int(graph.edge_id[j]))
    out.portals_without_scene = [p.portal_id for p in scene_set.portals if not p.scenes]
    g = graph.to_networkx(profile)
    node_of = {str(r): int(n) for n, r in zip(graph.node_id, graph.node_ref)}
    for s in scene_set.scenes:
        if s.kind != "room":
            continue
        doors = [node_of[p.portal_id] for p in scene_set.portals if s.scene_id in p.scenes
                 and p.portal_id in node_of]
        if len(doors) >= 2 and not all(nx.has_path(g, doors[0], d) for d in doors[1:] if d in g):
            out.rooms_with_unreachable_doors.append(s.scene_id)
    for level in np.unique(graph.node_level):
        horizontal = [(int(a), int(b)) for a, b, lf, lt in zip(graph.edge_a, graph.edge_b, graph.edge_level_from,
                                                                graph.edge_level_to) if lf == lt == level]
        sub = nx.Graph(horizontal)
        interior = set(np.flatnonzero(graph.node_kind == "interior").tolist())  # coverage points, not places
        out.components_per_level[float(level)] = sorted((len(c - interior) for c in nx.connected_components(sub)),
                                                         reverse=True)
    vertical = graph.edge_level_from != graph.edge_level_to
    out.vertical_levels = {(float(a), float(b)) for a, b in zip(graph.edge_level_from[vertical],
                                                                 graph.edge_level_to[vertical])}
    return out
