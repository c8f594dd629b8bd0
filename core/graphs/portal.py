"""Portal-based navigation graph (SPEC §3; thesis §III.3.3, Figure 35).

Nodes are the portals.  Inside every scene, every pair of its portals on a
level is joined by the shortest route inside the scene polygon (straight
when the portals see each other, else A* on the visibility graph of the
polygon's reflex vertices).  Stairs and elevators add vertical edges between
consecutive levels (:func:`~pednav.core.graphs.common.vertical_links`), routed
through the shaft or flight.  Each edge gets per-profile costs from the
profile table.
"""

import networkx as nx
import numpy as np

from ..maps.scenes import MapIssue
from ..progress import no_progress
from .common import (
    GraphAssembly,
    ScenePaths,
    add_vertical_edges,
    edge_obstacles,
    edge_width,
    portal_nodes,
    vertical_links,
)


def build_portal_graph(scene_set, profiles, progress=None):
    """Build the portal graph of a :class:`~pednav.core.maps.scenes.SceneSet`.

    Returns ``(graph, extras, issues)``: the :class:`NavGraph` (metric CRS of
    the scene set), per-edge ``width``/``obstacles`` and a list of
    :class:`MapIssue` (scenes with ≤ 1 portal, portal pairs with no route
    inside their scene, portals in no scene)."""
    progress = progress or no_progress
    asm = GraphAssembly(scene_set.frame.metric.to_wkt(), "portal")
    issues = []
    node_of, in_scene = portal_nodes(asm, scene_set, issues)
    links = vertical_links(scene_set)
    link_points = {}
    for k, link in enumerate(links):
        link_points.setdefault(link.lower.scene_id, []).append(("link", k))
        if link.upper is not link.lower:
            link_points.setdefault(link.upper.scene_id, []).append(("link", k))
    paths = {}
    n_scenes = len(scene_set.scenes)
    for n, scene in enumerate(scene_set.scenes):
        if n % 20 == 0:
            progress(0.9 * n / max(n_scenes, 1), None)
        members = in_scene[scene.scene_id]
        extra = sorted(set(link_points.get(scene.scene_id, [])))
        if len(members) < 2 and not extra:
            issues.append(MapIssue("few_portals", f"{scene.kind} scene has {len(members)} portal(s): no edge",
                                   scene.scene_id))
            continue
        terminals = [scene_set.portals[i].point.coords[0] for i in members] + \
                    [links[k].point.coords[0] for _, k in extra]
        sp = ScenePaths(scene.geometry, terminals)
        paths[scene.scene_id] = (sp, {i: t for t, i in enumerate(members)},
                                 {k: len(members) + t for t, (_, k) in enumerate(extra)})
        for x in range(len(members)):
            pa = scene_set.portals[members[x]]
            partners = [y for y in range(x + 1, len(members))
                        if abs(scene_set.portals[members[y]].level - pa.level) < 1e-6]
            routes = sp.routes_from(x, partners)
            for y in partners:
                pb = scene_set.portals[members[y]]
                coords = routes.get(y)
                if coords is None:
                    issues.append(MapIssue("no_route_in_scene", f"no route inside the scene between "
                                           f"{pa.portal_id} and {pb.portal_id}", scene.scene_id))
                    continue
                asm.add_edge(node_of[members[x]], node_of[members[y]], coords, scene.scene_id, scene.kind,
                             scene.indoor, pa.level, pb.level, edge_width(scene, (pa, pb)),
                             edge_obstacles(scene, (pa, pb), True))
    progress(0.9, "vertical links")
    for k, link in enumerate(links):
        add_vertical_edges(asm, scene_set, link, k, paths, node_of, issues)
    graph, extras = asm.finish(profiles)
    report_levels(graph, issues)
    progress(1.0, f"{graph.n_nodes} nodes, {graph.n_edges} edges")
    return graph, extras, issues


def report_levels(graph, issues):
    """Report levels whose graph falls apart into several components."""
    g = graph.to_networkx()
    for level in np.unique(graph.node_level):
        nodes = [int(n) for n, lv in zip(graph.node_id, graph.node_level) if lv == level]
        sub = g.subgraph(nodes)
        parts = [c for c in nx.connected_components(sub) if len(c) > 1]
        if len(parts) > 1:
            sizes = sorted((len(c) for c in parts), reverse=True)
            issues.append(MapIssue("level_split", f"level {level:g}: {len(parts)} connected parts "
                                   f"(sizes {', '.join(map(str, sizes[:8]))}{'…' if len(sizes) > 8 else ''})"))
