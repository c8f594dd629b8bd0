"""Replay the real walks and print the error table of every run (PDR only, surface filter, graph filter
on each graph type), the figures of docs/filter.md.

    .venv/bin/python bench/replay_realdata.py [--particles 2000] [--seeds 1 2 3]

The maps go through the core functions of the Processing chain, in its order, so that the figures are those of
``pednav:importplan`` -> ``pednav:build*graph`` -> ``pednav:replay`` with the dataset's own files and no option:
the plan files read as importplan reads them (GDAL, or plain JSON for the Microsoft map's per-feature crs links),
each file's storey from its name or its floor outline, ``scenes_from_plan``; the scene and portal layers written
in the map's CRS and read back (``scene_set_from_features``), the graph built and its edge layer written in that
CRS and read back (``NavGraph.from_edge_features``, EDGES alone, as the replay reads it); the walkable polygons
are the scene layer (WALKABLE).  HCU Zero2four (IPIN21Data): the three floor plans (PlanEG/1OG/4OG.geojson);
the reference is the dense per-step ground truth (GroundTruthZero2Four.csv), with the floors of the waypoints.
Microsoft site1 F1: the two sample traces on the mall map (recognised as a floor outline and its shops: one hall,
the shops cut out, no doors, so no portal graph; centerline and mesh graphs of the hall); reference = their
waypoints (landmarks).  A graph builder that is missing is reported so.  Needs ../shared/data.
"""

import argparse
import importlib
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if "pednav" not in sys.modules:  # run as a script, not imported: bench/_paths.py puts pednav on sys.path
    import _paths  # noqa: F401

import shapely  # noqa: E402

from pednav.core.feature_sets import Feature, FeatureSet, read_ogr  # noqa: E402
from pednav.core.replay import ReplayConfig, replay_steps, run_replay  # noqa: E402
from pednav.core.traces import load_trace  # noqa: E402

DATA = HERE.parent.parent / "shared" / "data"
HCU = DATA / "ipin21data-hcu-hamburg"
MS = DATA / "indoor-location-competition-20-site1-F1"
HCU_PLANS = ("EG", "1OG", "4OG")
LEVEL_FROM_NAME = "level_from_name"  # the field importplan puts each layer's storey in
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


def import_plan(paths):
    """The SceneSet the graph builders read after ``pednav:importplan INPUT=<paths>`` with no option: each file
    read as importplan reads it, its storey from its name or floor outline (``layer_storey``), the files
    imported together in the first one's CRS; the scene and portal layers written in that CRS and read back."""
    from pednav.core.crs import reproject_features
    from pednav.core.maps.geojson import read_feature_crs_geojson
    from pednav.core.maps.plan import layer_storey, scenes_from_plan
    from pednav.core.maps.scenes import scene_set_from_features

    sets = []
    for path in paths:
        fs = read_feature_crs_geojson(path) or read_ogr(path)
        storey, _ = layer_storey(fs, (Path(path).stem, fs.name), "Type")
        for f in fs:
            f.attributes[LEVEL_FROM_NAME] = storey
        sets.append(fs if not sets else reproject_features(fs, sets[0].crs, fs.name)[0])
    units = FeatureSet("INPUT", sets[0].crs, [Feature(i, f.geometry, f.attributes, f.layer)
                                              for i, f in enumerate(f for fs in sets for f in fs)])
    scenes, portals = scenes_from_plan(units, "Type", {}, None, LEVEL_FROM_NAME).to_feature_sets()
    return scene_set_from_features(scenes, portals)


def hcu_scenes():
    """The HCU floor plans (PlanEG, Plan1OG, Plan4OG: levels 0, 1, 4 from the names) → SceneSet."""
    return import_plan([HCU / "MapMaterial" / f"Plan{name}.geojson" for name in HCU_PLANS])


def graph_layers_of(kind, scenes):
    """(nodes, edges) FeatureSets of the ``kind`` graph of ``scenes`` as ``pednav:build<kind>graph`` writes them
    (in the scenes' CRS, every profile); None when the builder is missing."""
    from pednav.core.crs import reproject_features
    from pednav.core.graphs.common import graph_layers
    from pednav.core.profiles import load_profiles

    fn = builder(kind)
    if fn is None:
        return None
    graph, extras, _ = fn(scenes, load_profiles())
    target = scenes.frame.source.to_wkt()
    return tuple(reproject_features(fs, target)[0] for fs in graph_layers(graph, extras))


def build_graph(kind, scenes, nodes=True):
    """The ``kind`` graph of ``scenes`` read back from its layers: with ``nodes`` from both (their kinds and refs,
    as extractpois and planroute read them), else from the edges alone (as ``pednav:replay`` reads EDGES)."""
    from pednav.core.graphs.navgraph import NavGraph

    layers = graph_layers_of(kind, scenes)
    if layers is None:
        return None
    return NavGraph.from_edge_features(layers[1], layers[0] if nodes else None)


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


def walkable_layer(scenes):
    """The scene layer as ``pednav:replay`` reads it as WALKABLE (the importplan output, in the map's CRS)."""
    return scenes.to_feature_sets()[0]


def ms_scenes():
    """The mall map imported with no option: one hall (the floor minus its 172 shops), no portal."""
    return import_plan([MS / "geojson_map.json"])


def ms_walkable():
    """(LocalFrame, walkable polygon in metres) of the mall, from :func:`ms_scenes`."""
    mall = ms_scenes()
    return mall.frame, walkable_of(mall)[0.0]


def stand_in_graph(trace, frame):
    """A 10 m edge at the first reference position: lets run_replay compute the baselines on a map that
    has no graph yet (its own graph run is not reported)."""
    from pednav.core.filter.synthetic import graph_from_lines

    x, y = frame.to_metric(trace.reference.x[:1], trace.reference.y[:1])
    return graph_from_lines([[(x[0] - 5, y[0]), (x[0] + 5, y[0])]], crs=frame.metric.to_wkt())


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
    graphs = {kind: build_graph(kind, scenes, nodes=False) for kind in BUILDERS}
    print(f"HCU graphs built in {time.perf_counter() - t0:.0f} s: "
          + ", ".join(f"{k}: {'missing' if g is None else f'{g.n_edges} edges'}" for k, g in graphs.items()))
    trace = load_trace(HCU / "SensorLog" / "Zero2fourExperiment", reference=HCU / "GroundTruthZero2Four.csv")
    replay_all("HCU Zero2four", trace, replay_steps(trace, ReplayConfig()), graphs, walkable_layer(scenes),
               args.particles, args.seeds, rows)
    mall = ms_scenes()
    ms_graphs = {kind: (None if kind == "portal" else build_graph(kind, mall, nodes=False)) for kind in BUILDERS}
    for path in sorted((MS / "path_data_files").glob("*.txt")):
        trace = load_trace(path)
        replay_all(f"MS site1 {path.stem[-6:]}", trace, replay_steps(trace, ReplayConfig()), ms_graphs,
                   walkable_layer(mall), args.particles, args.seeds, rows, stand_in=stand_in_graph(trace, mall.frame))
    print(f"\n{'trace':<16} {'run':<18} {'mean m':>7} {'p75 m':>7} {'wrong floor':>11} {'n':>4} {'s/run':>6}")
    for tr, run, mean, p75, wf, n, secs in rows:
        def f(v):
            return "  –" if v is None else f"{v:.2f}"
        print(f"{tr:<16} {run:<18} {f(mean):>7} {f(p75):>7} {'–' if wf is None else wf:>11} {n:>4} "
              f"{'' if secs != secs else f'{secs:.1f}':>6}")


if __name__ == "__main__":
    main()
