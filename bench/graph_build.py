"""Build time and size of the portal graph on real data, side by side with a naive baseline.

Baseline: per scene, a fine square grid (CELL m, 8 neighbours, edges kept inside the scene) and one
networkx shortest path per portal pair (what one would write without a visibility graph).  Prints
times, portal / edge counts, the speed-up and the mean ratio of baseline to portal-graph route lengths
(grid paths zig-zag: > 1).  Usage: .venv/bin/python bench/graph_build.py [--cell 0.5] [--skip-baseline]
"""

import argparse
import time

import networkx as nx
import numpy as np
import shapely
from _paths import DATA  # the bench bootstrap: pednav (this checkout) on sys.path
from scipy.spatial import cKDTree

from pednav.core.feature_sets import read_ogr  # noqa: E402
from pednav.core.graphs.centerline import build_centerline_graph  # noqa: E402
from pednav.core.graphs.common import grow  # noqa: E402
from pednav.core.graphs.mesh import build_mesh_graph, grid_points  # noqa: E402
from pednav.core.graphs.portal import build_portal_graph  # noqa: E402
from pednav.core.graphs.validate import check_graph  # noqa: E402
from pednav.core.maps.osm import read_osm, scenes_from_osm  # noqa: E402
from pednav.core.maps.plan import scenes_from_plan  # noqa: E402
from pednav.core.maps.scenes import merge_scene_sets  # noqa: E402
from pednav.core.profiles import load_profiles  # noqa: E402


def naive(scene_set, cell):
    """Grid + one shortest path per portal pair, per scene and level: (seconds, routes, lengths by pair)."""
    t0 = time.perf_counter()
    lengths = {}
    for scene in scene_set.scenes:
        members = [p for p in scene_set.portals if scene.scene_id in p.scenes]
        if len(members) < 2:
            continue
        free = grow(scene.geometry)
        shapely.prepare(free)
        pts = grid_points(scene.geometry.bounds, cell, "square")
        pts = pts[shapely.covers(free, shapely.points(pts))] if len(pts) else pts
        if not len(pts):
            continue
        pairs = cKDTree(pts).query_pairs(cell * 1.45, output_type="ndarray")
        ok = shapely.covers(free, shapely.linestrings(np.stack([pts[pairs[:, 0]], pts[pairs[:, 1]]], axis=1)))
        g = nx.Graph()
        g.add_weighted_edges_from((int(a), int(b), float(np.hypot(*(pts[a] - pts[b])))) for a, b in pairs[ok])
        tree = cKDTree(pts)
        for level in sorted({p.level for p in members}):
            here = [p for p in members if p.level == level]
            near = tree.query(np.array([p.point.coords[0] for p in here]))[1]
            for i in range(len(here)):
                for j in range(i + 1, len(here)):
                    try:
                        d = nx.shortest_path_length(g, int(near[i]), int(near[j]), weight="weight")
                    except (nx.NetworkXNoPath, nx.NodeNotFound):
                        continue
                    lengths[(here[i].portal_id, here[j].portal_id)] = d
    return time.perf_counter() - t0, lengths


def portal_lengths(graph):
    out = {}
    for a, b, lf, lt, length in zip(graph.edge_a, graph.edge_b, graph.edge_level_from, graph.edge_level_to,
                                    graph.edge_length):
        if lf == lt:
            ra, rb = graph.node_ref[a], graph.node_ref[b]
            out[(ra, rb)] = out[(rb, ra)] = min(length, out.get((ra, rb), np.inf))
    return out


def datasets():
    apb = DATA / "osm-indoor-2.5d-indoor-maps" / "APBorig.osm"
    hcu = DATA / "ipin21data-hcu-hamburg" / "MapMaterial"
    if apb.exists():
        yield "APB (OSM, levels -1..3)", lambda: scenes_from_osm(read_osm(apb))
    if hcu.exists():
        yield "HCU (plan EG+1OG+4OG)", lambda: merge_scene_sets(
            [scenes_from_plan(read_ogr(hcu / f"Plan{n}.geojson"), "Type", level=lv)
             for n, lv in (("EG", 0), ("1OG", 1), ("4OG", 4))])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cell", type=float, default=0.5, help="baseline grid cell (m)")
    parser.add_argument("--skip-baseline", action="store_true")
    args = parser.parse_args()
    profiles = load_profiles()
    found = False
    for name, load in datasets():
        found = True
        t0 = time.perf_counter()
        scene_set = load()
        t_import = time.perf_counter() - t0
        t0 = time.perf_counter()
        graph, _, issues = build_portal_graph(scene_set, profiles)
        t_portal = time.perf_counter() - t0
        check = check_graph(graph, scene_set, walls=scene_set.walls)
        vertical = int(np.sum(graph.edge_level_from != graph.edge_level_to))
        print(f"== {name}")
        print(f"import            {t_import:7.2f} s   {len(scene_set.scenes)} scenes, {len(scene_set.portals)} portals")
        print(f"portal graph      {t_portal:7.2f} s   {graph.n_nodes} nodes, {graph.n_edges} edges "
              f"({vertical} vertical); outside {len(check.edges_outside)}, crossing walls "
              f"{len(check.edges_crossing_walls)}; parts per level "
              + ", ".join(f"{lv:g}:{len(c)}" for lv, c in sorted(check.components_per_level.items())))
        for label, build, extra in (("centerline graph", build_centerline_graph, ()),
                                    ("mesh graph 1 m", build_mesh_graph, (1.0, "square"))):
            t0 = time.perf_counter()
            g2, _, _ = build(scene_set, profiles, *extra)
            print(f"{label:17s} {time.perf_counter() - t0:7.2f} s   {g2.n_nodes} nodes, {g2.n_edges} edges")
        if args.skip_baseline:
            continue
        t_naive, lengths = naive(scene_set, args.cell)
        ours = portal_lengths(graph)
        ratio = [lengths[k] / ours[k] for k in lengths if k in ours and ours[k] > 1.0]
        print(f"naive grid {args.cell:g} m  {t_naive:7.2f} s   {len(lengths)} portal pairs "
              f"(one networkx shortest path each)")
        print(f"speed-up          {t_naive / t_portal:7.1f} ×   baseline / portal route length: mean "
              f"{np.mean(ratio):.3f}, median {np.median(ratio):.3f} over {len(ratio)} pairs")
    if not found:
        print(f"no data under {DATA}")


if __name__ == "__main__":
    main()
