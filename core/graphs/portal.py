"""Portal-based navigation graph (SPEC §3; thesis §III.3.3, Figure 35).

Nodes are the portals.  Inside every scene, every pair of its portals on a
level is joined by the shortest route inside the scene polygon (straight
when the portals see each other, else A* on the visibility graph of the
polygon's reflex vertices).  Open scenes (corridors, halls, squares...) also
get interior nodes where their portal links leave part of them uncovered
(:func:`interior_points`: a dead-end hall, the middle of a wide concourse),
joined like portals.  Stairs and elevators add vertical edges between
consecutive levels (:func:`~pednav.core.graphs.common.vertical_links`), routed
through the shaft or flight.  Each edge gets per-profile costs from the
profile table.
"""

import numpy as np
import shapely
from shapely.geometry import MultiLineString

from ..maps.scenes import MapIssue
from ..progress import no_progress
from .common import (
    ScenePaths,
    add_vertical_edges,
    each_scene,
    edge_obstacles,
    edge_width,
    finish_graph,
    grow,
    start_graph,
    vertical_links,
)

COVER_RADIUS = 4.5  # m: every point of an open scene lies this close to one of its links (else an interior node)
COVER_SPACING = 1.0  # m: grid of the points checked
COVER_KINDS = ("corridor", "hall", "footway", "sidewalk", "crossing", "square", "open_area")


def build_portal_graph(scene_set, profiles, progress=None):
    """Build the portal graph of a :class:`~pednav.core.maps.scenes.SceneSet`.

    Returns ``(graph, extras, issues)``: the :class:`NavGraph` (metric CRS of
    the scene set), per-edge ``width``/``obstacles`` and a list of
    :class:`MapIssue` (scenes with ≤ 1 portal, portal pairs with no route
    inside their scene, portals in no scene)."""
    progress = progress or no_progress
    asm, issues, node_of, in_scene = start_graph(scene_set, "portal")
    links = vertical_links(scene_set)
    link_points = {}
    for k, link in enumerate(links):
        link_points.setdefault(link.lower.scene_id, []).append(("link", k))
        if link.upper is not link.lower:
            link_points.setdefault(link.upper.scene_id, []).append(("link", k))
    paths = {}
    for scene in each_scene(scene_set, progress):
        members = in_scene[scene.scene_id]
        extra = sorted(set(link_points.get(scene.scene_id, [])))
        cover = scene.kind in COVER_KINDS and len(scene.levels) == 1 and len(members) > 0
        if len(members) < 2 and not extra and not cover:
            issues.append(MapIssue("few_portals", f"{scene.kind} scene has {len(members)} portal(s): no edge",
                                   scene.scene_id))
            continue
        terminals = [scene_set.portals[i].point.coords[0] for i in members] + \
                    [links[k].point.coords[0] for _, k in extra]
        sp = ScenePaths(scene.geometry, terminals)
        paths[scene.scene_id] = (sp, {i: t for t, i in enumerate(members)},
                                 {k: len(members) + t for t, (_, k) in enumerate(extra)})
        # (terminal, node, level, portal or None) of every portal of the scene, then of its interior points
        ends = [(t, node_of[i], scene_set.portals[i].level, scene_set.portals[i]) for t, i in enumerate(members)]
        routes = _join_pairs(asm, scene, sp, ends, range(len(ends)), issues)
        if cover:
            level = next(iter(scene.levels))
            interior = interior_points(scene.geometry, terminals[:len(members)], routes)
            if interior:
                sp = ScenePaths(scene.geometry, terminals + interior)
                ends += [(len(terminals) + t, asm.add_node(xy, level, "interior", scene.scene_id), level, None)
                         for t, xy in enumerate(interior)]
                _join_pairs(asm, scene, sp, ends, range(len(members), len(ends)), issues)
        if len(ends) < 2 and not extra:
            issues.append(MapIssue("few_portals", f"{scene.kind} scene has {len(members)} portal(s): no edge",
                                   scene.scene_id))
    progress(0.9, "vertical links")
    for k, link in enumerate(links):
        add_vertical_edges(asm, scene_set, link, k, paths, node_of, issues)
    return finish_graph(asm, profiles, issues, progress)


def _join_pairs(asm, scene, sp, ends, firsts, issues):
    """Edges between ``ends[x]`` (x in ``firsts``) and every other end of the scene on the same level (each
    pair once: partners of a first are the later ends and the ends before ``firsts`` began); returns the
    route coordinates made."""
    made, lo = [], min(firsts, default=0)
    for x in firsts:
        ta, na, la, pa = ends[x]
        partners = [y for y in [*range(lo), *range(x + 1, len(ends))] if abs(ends[y][2] - la) < 1e-6]
        routes = sp.routes_from(ta, [ends[y][0] for y in partners])
        for y in partners:
            tb, nb, lb, pb = ends[y]
            coords = routes.get(tb)
            if coords is None:
                issues.append(MapIssue("no_route_in_scene", f"no route inside the scene between "
                                       f"{_name(pa, na)} and {_name(pb, nb)}", scene.scene_id))
                continue
            ps = tuple(p for p in (pa, pb) if p is not None)
            asm.add_edge(na, nb, coords, scene.scene_id, scene.kind, scene.indoor, la, lb, edge_width(scene, ps),
                         edge_obstacles(scene, ps, True), scene.conveying)
            made.append(coords)
    return made


def _name(portal, node):
    return portal.portal_id if portal is not None else f"interior node {node}"


def interior_points(polygon, anchors, routes=(), radius=COVER_RADIUS, spacing=COVER_SPACING, max_points=50):
    """Interior points of an open scene, chosen greedily (farthest uncovered grid point first) until every
    point of a ``spacing`` grid inside ``polygon`` lies within ``radius`` of one of the ``anchors`` (portal
    points), of the ``routes`` between them (coordinate lists), or of a chosen point and its straight links
    to the others.  Without them the portal graph
    has no edge in the dead end of a hall nor in the middle of a wide concourse (HCU: the start point of
    the walk lay 6.8 m from every edge)."""
    x0, y0, x1, y1 = polygon.bounds
    gx, gy = np.meshgrid(np.arange(x0 + spacing / 2, x1, spacing), np.arange(y0 + spacing / 2, y1, spacing))
    gx, gy = gx.ravel(), gy.ravel()
    inside = shapely.contains_xy(polygon, gx, gy)
    samples = shapely.points(gx[inside], gy[inside])
    if not len(samples):
        return []
    free = grow(polygon)
    shapely.prepare(free)
    points = [np.asarray(a, dtype=float)[:2] for a in anchors]
    dist = shapely.distance(shapely.multipoints(np.array(points)), samples)
    if len(routes):
        dist = np.minimum(dist, shapely.distance(MultiLineString([np.asarray(r) for r in routes]), samples))
    chosen = []
    while len(chosen) < max_points and dist.max() > radius:
        k = int(np.argmax(dist))
        new = np.array(shapely.get_coordinates(samples[k])[0])
        dist = np.minimum(dist, shapely.distance(samples[k], samples))
        others = np.array(points)
        dist = np.minimum(dist, _link_distance(free, np.vstack([others, new]), np.arange(len(others)),
                                               np.full(len(others), len(others)), samples))
        points.append(new)
        chosen.append((float(new[0]), float(new[1])))
    return chosen


def _link_distance(free, pts, i, j, samples):
    """Distance from ``samples`` to the straight links pts[i]–pts[j] that stay inside ``free`` (inf: none)."""
    lines = shapely.linestrings(np.stack([pts[i], pts[j]], axis=1))
    seen = lines[shapely.covers(free, lines)]
    if not len(seen):
        return np.full(len(samples), np.inf)
    return shapely.distance(shapely.multilinestrings(seen), samples)
