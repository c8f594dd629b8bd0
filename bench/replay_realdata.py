"""Replay the real walks and print the error table of every run (PDR only, surface filter, graph filter
on each graph type), the figures of docs/filter.md.

    .venv/bin/python bench/replay_realdata.py [--particles 2000] [--seeds 1 2 3]

HCU Zero2four (IPIN21Data): graphs built from the floor plans (PlanEG/1OG/4OG.geojson) by the plan importer
and the graph builders; the reference is the dense per-step ground truth (GroundTruthZero2Four.csv), with the
floors of the waypoints.  Microsoft site1 F1: the two sample traces on the mall map (walkable = floor minus
shops, one hall scene: the map has no doors, so no portal graph; centerline and mesh graphs of the hall);
reference = their waypoints (landmarks).  A graph builder that is missing is reported so.  Needs
../shared/data.
"""

import argparse
import importlib
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if "pednav" not in sys.modules:  # run as a script, not imported: bench/_paths.py puts pednav on sys.path
    import _paths  # noqa: F401

import shapely  # noqa: E402
from shapely.geometry import shape  # noqa: E402

from pednav.core.feature_sets import Feature, FeatureSet, read_ogr  # noqa: E402
from pednav.core.pdr import run_pdr  # noqa: E402
from pednav.core.replay import ReplayConfig, run_replay  # noqa: E402
from pednav.core.traces import load_trace  # noqa: E402

DATA = HERE.parent.parent / "shared" / "data"
HCU = DATA / "ipin21data-hcu-hamburg"
MS = DATA / "indoor-location-competition-20-site1-F1"
HCU_LEVELS = (("EG", 0.0), ("1OG", 1.0), ("4OG", 4.0))
# (module, function) of each graph builder taking a SceneSet; the first found is used
BUILDERS = {
    "portal": [("pednav.core.graphs.portal", "build_portal_graph")],
    "centerline": [("pednav.core.graphs.centerline", "build_centerline_graph"),
                   ("pednav.core.graphs.skeleton", "build_centerline_graph")],
    "mesh": [("pednav.core.graphs.mesh", "build_mesh_graph")],
}


def builder(kind):
    for module, name in BUILDERS[kind]:
        try:
            return getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError):
            continue
    return None


def hcu_scenes():
    """The HCU floor plans (one FeatureSet, level per file) → SceneSet."""
    from pednav.core.maps.plan import scenes_from_plan

    feats = []
    for name, level in HCU_LEVELS:
        for f in read_ogr(HCU / "MapMaterial" / f"Plan{name}.geojson"):
            feats.append(Feature(len(feats), f.geometry, dict(f.attributes, level=level), f.layer))
    return scenes_from_plan(FeatureSet("hcu_plans", "EPSG:32632", feats), "Type", level_field="level")


def build_graph(kind, scenes):
    from pednav.core.profiles import load_profiles

    fn = builder(kind)
    if fn is None:
        return None
    out = fn(scenes, load_profiles())
    return out[0] if isinstance(out, tuple) else out


def hcu_portal_graph(_data=None):
    """The HCU portal graph (used by bench/particle_filter.py)."""
    return build_graph("portal", hcu_scenes())


def walkable_of(scenes):
    """Level → union of the scene polygons on that level (stairs/lifts count on every level they span)."""
    by_level = {}
    for s in scenes.scenes:
        for lv in s.levels or {0.0}:
            by_level.setdefault(float(lv), []).append(s.geometry)
    return {lv: shapely.union_all(gs) for lv, gs in by_level.items()}


def ms_walkable():
    """(LocalFrame, walkable polygon) of the mall: the floor minus the shops, in metres.

    Read as plain JSON: GDAL's GeoJSON driver tries to fetch every feature's legacy ``crs`` link
    (SOURCE.md), which costs 30 s offline."""
    from pednav.core.crs import LocalFrame

    with open(MS / "geojson_map.json", encoding="utf-8") as fh:
        geoms = [shape(f["geometry"]) for f in json.load(fh)["features"]]
    frame = LocalFrame.for_geometries("EPSG:4326", geoms, what="mall map")
    floor = shapely.union_all([frame.geometry_to_metric(g).buffer(0) for g in geoms if g.geom_type == "MultiPolygon"])
    shops = shapely.union_all([frame.geometry_to_metric(g).buffer(0) for g in geoms if g.geom_type == "Polygon"])
    return frame, shapely.make_valid(floor.difference(shops))


def stand_in_graph(trace, frame):
    """A 10 m edge at the first reference position: lets run_replay compute the baselines on a map that
    has no graph yet (its own graph run is not reported)."""
    from pednav.core.filter.synthetic import graph_from_lines

    x, y = frame.to_metric(trace.reference.x[:1], trace.reference.y[:1])
    return graph_from_lines([[(x[0] - 5, y[0]), (x[0] + 5, y[0])]], crs=frame.metric.to_wkt())


def ms_scenes(frame, walk):
    """The mall's walkable area as one hall scene (the map has no doors: no portal graph)."""
    from pednav.core.maps.plan import scenes_from_plan

    return scenes_from_plan(FeatureSet("mall", frame.metric.to_wkt(), [Feature(0, walk, {"Type": "hall"})]),
                            "Type", level=0)


def replay_all(name, trace, steps, graphs, walkable, particles, seeds, rows, stand_in=None):
    """Run every graph with every seed; append (trace, run, mean, p75, wrong_floor, n, seconds)."""
    first = next((g for g in graphs.values() if g is not None), stand_in)
    base = [run_replay(trace, first, ReplayConfig(particles=particles, seed=seed), steps=steps, walkable=walkable)
            for seed in seeds]
    for run in ("pdr", "surface"):  # PDR is deterministic; the surface filter is averaged over the seeds
        stats = [b.stats[run] for b in base]
        rows.append((name, run, float(np.mean([s["mean"] for s in stats])), float(np.mean([s["p75"] for s in stats])),
                     int(max(s["wrong_floor"] for s in stats)), stats[0]["n"], float("nan")))
    for kind, graph in graphs.items():
        if graph is None:
            rows.append((name, f"graph-{kind}", None, None, None, 0, float("nan")))
            continue
        stats, secs = [], []
        for seed in seeds:
            t0 = time.perf_counter()
            r = run_replay(trace, graph, ReplayConfig(particles=particles, seed=seed), steps=steps)
            secs.append(time.perf_counter() - t0)
            stats.append(r.stats["graph"])
        rows.append((name, f"graph-{kind}", float(np.mean([s["mean"] for s in stats])),
                     float(np.mean([s["p75"] for s in stats])), int(max(s["wrong_floor"] for s in stats)),
                     stats[0]["n"], float(np.mean(secs))))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=2000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    args = ap.parse_args()
    if not DATA.is_dir():
        sys.exit(f"no real data at {DATA}")
    rows = []
    t0 = time.perf_counter()
    scenes = hcu_scenes()
    graphs = {kind: build_graph(kind, scenes) for kind in BUILDERS}
    print(f"HCU graphs built in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k}: {'missing' if g is None else f'{g.n_edges} edges'}" for k, g in graphs.items()))
    trace = load_trace(HCU / "SensorLog" / "Zero2fourExperiment", reference=HCU / "GroundTruthZero2Four.csv")
    replay_all("HCU Zero2four", trace, run_pdr(trace, 1.75, None), graphs, walkable_of(scenes), args.particles,
               args.seeds, rows)
    frame, walk = ms_walkable()
    mall = ms_scenes(frame, walk)
    ms_graphs = {kind: (None if kind == "portal" else build_graph(kind, mall)) for kind in BUILDERS}
    for path in sorted((MS / "path_data_files").glob("*.txt")):
        trace = load_trace(path)
        replay_all(f"MS site1 {path.stem[-6:]}", trace, run_pdr(trace, 1.75, None), ms_graphs, {0.0: walk},
                   args.particles, args.seeds, rows, stand_in=stand_in_graph(trace, frame))
    print(f"\n{'trace':<16} {'run':<18} {'mean m':>7} {'p75 m':>7} {'wrong floor':>11} {'n':>4} {'s/run':>6}")
    for tr, run, mean, p75, wf, n, secs in rows:
        def f(v):
            return "  –" if v is None else f"{v:.2f}"
        print(f"{tr:<16} {run:<18} {f(mean):>7} {f(p75):>7} {'–' if wf is None else wf:>11} {n:>4} "
              f"{'' if secs != secs else f'{secs:.1f}':>6}")


if __name__ == "__main__":
    main()
