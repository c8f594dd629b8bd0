"""Regular mesh graph (SPEC §3 baselines; thesis §III.2.2, Figure 29): square or hexagonal grid of
``cell_size`` over the walkable space of each level.

Nodes are the cell centres inside each scene plus the portals; edges join
neighbouring cells of a scene (8 neighbours on the square grid, 6 on the
hexagonal one) when the segment stays inside the scene.  Each portal is
joined to the cell centres it sees within 1.5 cells in each of its scenes.  Vertical edges are those of the
portal graph.  Same schema as the portal graph.
"""

import numpy as np
import shapely
from scipy.spatial import cKDTree

from ..errors import InputError
from ..maps.scenes import MapIssue
from ..progress import no_progress
from ..sizes import check_mesh_size
from .common import ScenePaths, each_scene, edge_obstacles, finish_baseline, grow, portals_on_level, start_graph

SHAPES = ("square", "hex")


def grid_points(bounds, cell_size, shape):
    """Cell centres of a square or hexagonal (pointy rows, offset by half a cell) grid over ``bounds``."""
    minx, miny, maxx, maxy = bounds
    if shape == "square":
        xs = np.arange(minx + cell_size / 2, maxx, cell_size)
        ys = np.arange(miny + cell_size / 2, maxy, cell_size)
        gx, gy = np.meshgrid(xs, ys)
        return np.column_stack([gx.ravel(), gy.ravel()])
    dy = cell_size * np.sqrt(3) / 2
    ys = np.arange(miny + dy / 2, maxy, dy)
    rows = []
    for k, y in enumerate(ys):
        xs = np.arange(minx + cell_size / 2 + (k % 2) * cell_size / 2, maxx, cell_size)
        rows.append(np.column_stack([xs, np.full(len(xs), y)]))
    return np.vstack(rows) if rows else np.empty((0, 2))


def build_mesh_graph(scene_set, profiles, cell_size=1.0, shape="square", progress=None):
    """Mesh graph of a scene set; returns ``(graph, extras, issues)`` like the portal graph.

    Cells belong to one scene and their edges never leave it (shared outlines
    are walls unless a portal opens them); portals join the cells of each of
    their scenes.  A scene too small for any cell centre joins its portals
    directly (shortest routes inside it)."""
    progress = progress or no_progress
    if not (cell_size > 0 and np.isfinite(cell_size)):
        raise InputError(f"CELL_SIZE must be a positive number of metres, got {cell_size}", field="CELL_SIZE")
    if shape not in SHAPES:
        raise InputError(f"SHAPE must be one of {', '.join(SHAPES)}, got '{shape}'", field="SHAPE")
    check_mesh_size(scene_set, cell_size)
    asm, issues, node_of, in_scene = start_graph(scene_set, f"mesh_{shape}")
    radius = cell_size * (1.05 if shape == "hex" else 1.45)
    linked = set()
    for scene in each_scene(scene_set, progress):
        for level in sorted(scene.levels):
            members = portals_on_level(scene_set, in_scene[scene.scene_id], level)
            linked |= _mesh_scene(asm, scene, level, members, scene_set.portals, node_of, cell_size, shape, radius)
    for i, p in enumerate(scene_set.portals):
        if p.scenes and node_of[i] not in linked:
            issues.append(MapIssue("portal_not_meshed", f"no cell centre visible within {1.5 * cell_size:g} m",
                                   p.portal_id))
    return finish_baseline(asm, scene_set, node_of, in_scene, issues, profiles, progress)


def _mesh_scene(asm, scene, level, members, portals, node_of, cell_size, shape, radius):
    """Cells, cell edges and portal links of one scene on one level; returns the portal nodes linked."""
    free = grow(scene.geometry)
    shapely.prepare(free)
    obstacles = edge_obstacles(scene, (), True)
    pts = grid_points(scene.geometry.bounds, cell_size, shape)
    pts = pts[shapely.covers(free, shapely.points(pts))] if len(pts) else pts
    if not len(pts):  # too small for a cell: join its portals directly
        sp = ScenePaths(scene.geometry, [portals[i].point.coords[0] for i in members])
        for x in range(len(members)):
            for y, coords in sp.routes_from(x, list(range(x + 1, len(members)))).items():
                asm.add_edge(node_of[members[x]], node_of[members[y]], coords, scene.scene_id, scene.kind,
                             scene.indoor, level, level, scene.width, obstacles,
                             scene.conveying)
        return {node_of[i] for i in members} if len(members) > 1 else set()
    ids = np.array([asm.add_node(xy, level, "cell", scene.scene_id) for xy in pts])
    tree = cKDTree(pts)
    pairs = tree.query_pairs(radius, output_type="ndarray")
    ends, coords = [], []
    if len(pairs):
        ok = shapely.covers(free, shapely.linestrings(np.stack([pts[pairs[:, 0]], pts[pairs[:, 1]]], axis=1)))
        ends += [(int(ids[a]), int(ids[b])) for a, b in pairs[ok]]
        coords += [(pts[a], pts[b]) for a, b in pairs[ok]]
    linked = set()
    if members:
        ppts = np.array([portals[i].point.coords[0] for i in members]).reshape(-1, 2)
        for k, near in enumerate(tree.query_ball_point(ppts, 1.5 * cell_size)):
            if not near:
                continue
            segs = shapely.linestrings([[ppts[k], pts[c]] for c in near])
            for c, good in zip(near, shapely.covers(free, segs)):
                if good:
                    ends.append((node_of[members[k]], int(ids[c])))
                    coords.append((ppts[k], pts[c]))
                    linked.add(node_of[members[k]])
    for (a, b), xy in zip(ends, coords):
        asm.add_edge(a, b, xy, scene.scene_id, scene.kind, scene.indoor, level, level, scene.width, obstacles,
                     scene.conveying)
    return linked


