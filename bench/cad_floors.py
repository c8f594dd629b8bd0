"""Import figures of DXF floor plans (``scenes_from_cad`` + the portal graph), optionally side by side with another
copy of PedNav (e.g. the code before a change: ``git archive main | tar -x -C /tmp/old``).

Prints, per file and code tree: import and graph CPU time, scenes per kind, the largest scene (m², share of the
walkable floor), the halls (> 300 m²), doors, building entrances, nodes / edges and the connected parts of the
horizontal graph.  Usage: .venv/bin/python bench/cad_floors.py F1.dxf [F2.dxf ...] [--levels 0 1 ...] [--other
/tmp/old] [--crs EPSG:32651]
"""

import argparse
import importlib
import time
from pathlib import Path

import numpy as np
from _paths import PARENT, REPO  # the bench bootstrap: the folder on sys.path other checkouts are linked into


def load_tree(path, name):
    """Import the PedNav copy at ``path`` as package ``name``."""
    (PARENT / name).symlink_to(Path(path).resolve(), target_is_directory=True)
    return {m: importlib.import_module(f"{name}.core.{m}") for m in ("maps.cad", "graphs.portal", "profiles")}


def figures(mods, path, level, crs):
    cad, portal, profiles = mods["maps.cad"], mods["graphs.portal"], mods["profiles"]
    entities, scale = cad.read_cad(path)
    t0 = time.process_time()
    ss = cad.scenes_from_cad(entities, scale=scale, level=level, crs=crs)
    t1 = time.process_time()
    graph, _, _ = portal.build_portal_graph(ss, profiles.load_profiles())
    t2 = time.process_time()
    kinds = {}
    for s in ss.scenes:
        kinds[s.kind] = kinds.get(s.kind, 0) + 1
    areas = np.array([s.geometry.area for s in ss.scenes])
    big = int(np.argmax(areas))
    halls = sorted((round(a) for s, a in zip(ss.scenes, areas) if s.kind == "hall"), reverse=True)
    horizontal = graph.edge_level_from == graph.edge_level_to
    import networkx as nx

    g = nx.Graph()
    g.add_nodes_from(graph.node_id.tolist())
    g.add_edges_from(zip(graph.edge_a[horizontal].tolist(), graph.edge_b[horizontal].tolist()))
    parts = sorted((len(c) for c in nx.connected_components(g)), reverse=True)
    ports = {}
    for p in ss.portals:
        ports[p.kind] = ports.get(p.kind, 0) + 1
    return {
        "import / graph CPU s": f"{t1 - t0:.1f} / {t2 - t1:.1f}",
        "scenes (kinds)": f"{len(ss.scenes)} ({', '.join(f'{n} {k}' for k, n in sorted(kinds.items()))})",
        "walkable m²": f"{areas.sum():.0f}",
        "largest scene m² (share, kind)": f"{areas[big]:.0f} ({100 * areas[big] / areas.sum():.0f} %, "
                                          f"{ss.scenes[big].kind})",
        "halls m²": ", ".join(map(str, halls)) or "none",
        "portals (kinds)": f"{len(ss.portals)} ({', '.join(f'{n} {k}' for k, n in sorted(ports.items()))})",
        "nodes / edges": f"{graph.n_nodes} / {graph.n_edges}",
        "parts (sizes)": f"{len(parts)} ({', '.join(map(str, parts[:6]))}{'…' if len(parts) > 6 else ''})",
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dxf", nargs="+")
    ap.add_argument("--levels", nargs="*", type=float, help="level of each file (default 0, 1, 2, ...)")
    ap.add_argument("--other", help="another PedNav tree to compare with (e.g. the code before a change)")
    ap.add_argument("--crs", default="EPSG:32651", help="projected CRS naming the drawing frame")
    args = ap.parse_args()
    levels = args.levels or list(range(len(args.dxf)))
    trees = {"this": load_tree(REPO, "pednav_this")}
    if args.other:
        trees = {"other": load_tree(args.other, "pednav_other"), **trees}
    for path, level in zip(args.dxf, levels):
        columns = {name: figures(mods, path, level, args.crs) for name, mods in trees.items()}
        print(f"== {Path(path).name} (level {level:g})")
        for key in columns["this"]:
            print(f"{key:34s} " + " | ".join(str(c[key]) for c in columns.values()))


if __name__ == "__main__":
    main()
