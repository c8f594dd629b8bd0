"""Map-quality figures of the OSM import + portal graph on an OSM file, optionally side by side with another
copy of PedNav (e.g. the code before a change: ``git archive main | tar -x -C /tmp/old``).

Prints, per code tree: import and graph build CPU time (process time: the machine is shared), scene / portal /
node / edge counts, portals opening onto nothing but their flight or shaft, horizontal edges running along a
two-level flight for more than half its length, edges crossing an ``indoor=wall`` / ``barrier=*`` obstacle
(the obstacles as read by this tree's importer, for both), inferred room openings, rooms with no portal,
flights without exactly one end portal on each of their levels, lift shafts (assumed boxes around elevator nodes),
lift doors opening onto nothing, lift levels without a door, entrances touching no scene, and connected parts per
level.
Usage: .venv/bin/python bench/osm_graph_qa.py FILE.osm [--other /tmp/old] [--repeat 1]
"""

import argparse
import importlib
import time
from pathlib import Path

import numpy as np
import shapely
from _paths import PARENT, REPO  # the bench bootstrap: pednav (this checkout) on sys.path

from pednav.core.graphs.validate import check_graph  # noqa: E402


def load_tree(path, name):
    """Import the PedNav copy at ``path`` as package ``name``."""
    (PARENT / name).symlink_to(Path(path).resolve(), target_is_directory=True)
    return {m: importlib.import_module(f"{name}.core.{m}") for m in ("maps.osm", "graphs.portal", "profiles")}


def flight_length(geometry):
    c = np.asarray(shapely.minimum_rotated_rectangle(geometry).exterior.coords)[:3, :2]
    return float(max(np.hypot(*(c[1] - c[0])), np.hypot(*(c[2] - c[1]))))


def figures(mods, path, walls, repeat):
    osm, portal, profiles = mods["maps.osm"], mods["graphs.portal"], mods["profiles"]
    t_import, t_graph = [], []
    for _ in range(repeat):
        t0 = time.process_time()
        ss = osm.scenes_from_osm(osm.read_osm(path))
        t1 = time.process_time()
        graph, _, _ = portal.build_portal_graph(ss, profiles.load_profiles())
        t_import.append(t1 - t0)
        t_graph.append(time.process_time() - t1)
    index = ss.scene_index()
    onto_nothing = sum(1 for p in ss.portals if p.scenes and all(index[s].kind in ("stairs", "elevator")
                                                                 for s in p.scenes if s in index))
    flights = [s for s in ss.scenes if s.kind == "stairs" and len(s.levels) == 2]
    horizontal = np.flatnonzero(graph.edge_level_from == graph.edge_level_to)
    geoms = np.asarray(graph.edge_geometry, dtype=object)[horizontal]
    along = set()
    bad_ends = 0
    for f in flights:
        inside = shapely.length(shapely.intersection(geoms, f.geometry.buffer(-0.05)))  # beside it is fine
        along |= set(horizontal[inside > 0.5 * flight_length(f.geometry)].tolist())
        ends = [p for p in ss.portals if f.scene_id in p.scenes]
        bad_ends += sorted(p.level for p in ends) != sorted(f.levels)
    check = check_graph(graph, ss, walls=walls)
    counts = ss.portal_counts()
    shafts = [s for s in ss.scenes if s.kind == "elevator"]
    lift_doors = [p for p in ss.portals if any(index[s].kind == "elevator" for s in p.scenes if s in index)]
    served = {(s, p.level) for p in lift_doors for s in p.scenes}
    boxes = [s for s in shafts if s.source.startswith("osm:node")]
    opening = [p for p in lift_doors if not all(index[s].is_vertical for s in p.scenes)]
    return {
        "import CPU s": f"{np.median(t_import):.2f}", "graph CPU s": f"{np.median(t_graph):.2f}",
        "scenes / portals": f"{len(ss.scenes)} / {len(ss.portals)}",
        "nodes / edges": f"{graph.n_nodes} / {graph.n_edges}",
        "portals onto nothing but a flight/shaft": onto_nothing,
        "horizontal edges along a flight (> 1/2)": len(along),
        "flights (2 levels) / without one end per level": f"{len(flights)} / {bad_ends}",
        "edges crossing walls": len(check.edges_crossing_walls),
        "inferred openings": sum(p.source == "inferred" for p in ss.portals),
        "rooms with no portal": sum(1 for s in ss.scenes if s.kind == "room" and counts[s.scene_id] == 0),
        "edges outside scenes": len(check.edges_outside),
        "lift shafts (of them assumed 1.5 m boxes)": f"{len(shafts)} ({len(boxes)})",
        "lift doors / onto nothing but the shaft": f"{len(lift_doors)} / {len(lift_doors) - len(opening)}",
        "lift levels with no door": sum((s.scene_id, lv) not in served for s in shafts for lv in s.levels),
        "entrances touching no scene (reported)": sum(i.kind == "portal_without_scene" and
                                                      i.message.startswith("building_entrance") for i in ss.issues),
        "parts per level (sizes)": "; ".join(f"{lv:g}: {len(c)} ({', '.join(map(str, c[:4]))}"
                                             f"{'…' if len(c) > 4 else ''})"
                                             for lv, c in sorted(check.components_per_level.items())),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("osm")
    ap.add_argument("--other", help="another PedNav tree to compare with (e.g. the code before a change)")
    ap.add_argument("--repeat", type=int, default=1, help="timing runs (median printed)")
    args = ap.parse_args()
    this = load_tree(REPO, "pednav_this")
    walls = this["maps.osm"].scenes_from_osm(this["maps.osm"].read_osm(args.osm)).walls
    columns = {}
    if args.other:
        columns["other"] = figures(load_tree(args.other, "pednav_other"), args.osm, walls, args.repeat)
    columns["this"] = figures(this, args.osm, walls, args.repeat)
    for key in columns["this"]:
        print(f"{key:50s} " + " | ".join(str(c[key]) for c in columns.values()))


if __name__ == "__main__":
    main()
