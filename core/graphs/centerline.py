"""Centerline (skeleton) graph (SPEC §3 baselines; thesis §III.2.1, §III.3.2 Figure 33 "kernel" /
"skeleton representation").

The skeleton of each scene is its approximate medial axis: the Voronoi edges
of points spaced ``spacing`` along the outline that lie inside the scene,
with spurs shorter than ``prune`` removed.  Skeleton junctions and ends are
nodes, the chains between them edges (polylines).  Each portal joins the
nearest skeleton node it reaches inside the scene (a scene too small to have
a skeleton joins its portals through its centre: the "kernel").  Vertical
edges are those of the portal graph.  Same schema as the portal graph.
"""

import math

import numpy as np
import shapely
from shapely.geometry import MultiPoint, Point

from ..errors import InputError
from ..maps.scenes import MapIssue
from ..progress import no_progress
from ..sizes import check_skeleton_size
from .common import (
    ScenePaths,
    each_scene,
    edge_obstacles,
    finish_baseline,
    grow,
    portals_on_level,
    scene_centre,
    start_graph,
)


def skeleton(polygon, spacing=0.25, prune=1.0):
    """Medial-axis graph of a polygon: ``networkx.Graph`` of rounded (x, y) nodes with ``length`` weights."""
    import networkx as nx

    polygon = polygon.simplify(spacing / 5)  # curved walls drawn with hundreds of vertices
    outline = shapely.segmentize(polygon.boundary, spacing)
    pts = shapely.get_coordinates(outline)
    if len(pts) < 4:
        return nx.Graph()
    edges = shapely.get_parts(shapely.voronoi_polygons(MultiPoint(pts), only_edges=True))
    inner = polygon.buffer(-spacing / 2)
    if inner.is_empty:
        return nx.Graph()
    shapely.prepare(inner)
    edges = edges[shapely.covers(inner, edges)]
    coords, index = shapely.get_coordinates(edges, return_index=True)
    coords = np.round(coords, 3)
    same = index[1:] == index[:-1]  # consecutive vertices of one Voronoi edge
    a, b = coords[:-1][same], coords[1:][same]
    length = np.hypot(*(b - a).T)
    g = nx.Graph()
    g.add_weighted_edges_from(((tuple(p), tuple(q), w) for p, q, w in zip(a, b, length) if w > 0), weight="length")
    for _ in range(3):  # spurs run to the corners; drop the short ones, again for forks
        _prune(g, prune, polygon.boundary)
    return g


def _prune(g, prune, outline):
    """Remove leaf chains shorter than ``prune`` plus 1.5 × the clearance of the node they hang from (a spur
    from the medial axis to a right-angled corner is √2 × that clearance long).  All chains are measured
    before any is removed, so both spurs of a corridor end go together."""
    doomed = []
    for leaf in [n for n in g if g.degree(n) == 1]:
        chain, length, node = [leaf], 0.0, leaf
        while True:
            nbrs = [m for m in g[node] if m not in chain]
            if len(nbrs) != 1:
                break
            length += g[node][nbrs[0]]["length"]
            node = nbrs[0]
            chain.append(node)
            if g.degree(node) != 2:
                break
        if g.degree(node) > 2 and length < prune + 1.5 * outline.distance(Point(node)):
            doomed.extend(chain[:-1])
    g.remove_nodes_from(doomed)


def _chains(g):
    """Split a skeleton into chains between nodes of degree ≠ 2 (cycles get one break node)."""
    import networkx as nx

    keys = {n for n in g if g.degree(n) != 2}
    for comp in nx.connected_components(g):
        if not keys & comp:
            keys.add(next(iter(comp)))
    seen, out = set(), []
    for k in keys:
        for nb in g[k]:
            if (k, nb) in seen:
                continue
            path = [k, nb]
            while path[-1] not in keys:
                nxt = [m for m in g[path[-1]] if m != path[-2]]
                path.append(nxt[0])
            for a, b in zip(path[:-1], path[1:]):
                seen.add((a, b))
                seen.add((b, a))
            out.append(path)
    return keys, out


def build_centerline_graph(scene_set, profiles, spacing=0.25, prune=1.0, progress=None):
    """Centerline graph of a scene set; returns ``(graph, extras, issues)`` like the portal graph."""
    import networkx as nx

    progress = progress or no_progress
    if not (spacing > 0 and math.isfinite(spacing)):
        raise InputError(f"SPACING must be a positive number of metres, got {spacing}", field="SPACING")
    check_skeleton_size(scene_set, spacing)
    asm, issues, node_of, in_scene = start_graph(scene_set, "centerline")
    for scene in each_scene(scene_set, progress):
        skel = nx.Graph()
        for part in shapely.get_parts(scene.geometry):
            skel = nx.union(skel, skeleton(part, spacing, prune))
        obstacles = edge_obstacles(scene, (), True)
        for level in sorted(scene.levels):
            members = portals_on_level(scene_set, in_scene[scene.scene_id], level)
            _scene_centerline(asm, scene, level, members, scene_set.portals, node_of, skel, obstacles, issues)
    return finish_baseline(asm, scene_set, node_of, in_scene, issues, profiles, progress)


def _scene_centerline(asm, scene, level, members, portals, node_of, skel, obstacles, issues):
    def edge(a, b, coords):
        asm.add_edge(a, b, coords, scene.scene_id, scene.kind, scene.indoor, level, level, scene.width, obstacles,
                     scene.conveying)

    if skel.number_of_nodes() == 0:  # no skeleton: the kernel (scene centre) joins the portals
        if len(members) < 2:
            return
        centre = scene_centre(scene.geometry)
        hub = asm.add_node(centre.coords[0], level, "kernel", scene.scene_id)
        sp = ScenePaths(scene.geometry, [portals[i].point.coords[0] for i in members] + [centre.coords[0]])
        for t, i in enumerate(members):
            coords = sp.route(t, len(members))
            if coords is not None:
                edge(node_of[i], hub, coords)
        return
    keys, chains = _chains(skel)
    ids = {k: asm.add_node(k, level, "skeleton", scene.scene_id) for k in keys}
    for path in chains:
        edge(ids[path[0]], ids[path[-1]], path)
    if not members:
        return
    # each portal joins the nearest skeleton node it reaches inside the scene
    nodes = np.array(list(ids))
    free = grow(scene.geometry)
    shapely.prepare(free)
    for i in members:
        p = np.asarray(portals[i].point.coords[0])
        order = np.argsort(np.hypot(*(nodes - p).T))
        ok = np.flatnonzero(shapely.covers(free, shapely.linestrings([[p, nodes[k]] for k in order[:8]])))
        if not len(ok):
            ok = np.flatnonzero(shapely.covers(free, shapely.linestrings([[p, nodes[k]] for k in order])))
        if len(ok):
            k = order[ok[0]]
            edge(node_of[i], ids[tuple(nodes[k])], [p, nodes[k]])
            continue
        sp = ScenePaths(scene.geometry, [p, nodes[order[0]]])
        coords = sp.route(0, 1)
        if coords is None:
            issues.append(MapIssue("portal_not_joined", "portal reaches no skeleton node of its scene",
                                   portals[i].portal_id))
            continue
        edge(node_of[i], ids[tuple(nodes[order[0]])], coords)
